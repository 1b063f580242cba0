#pragma once
// Checked conversions of numbers read from input (files, YAML, options) to counts, ids, sizes,
// indices and durations, and the size budget that bounds what an input may make us allocate.
// Every failure is an InputError naming the source (file or command) and the key (or option).

#include <chrono>
#include <limits>
#include <string>

namespace terranav {

/// An integer in [lo, hi] from a number; NaN, infinities, fractions and values out of range
/// throw InputError naming `source` and `key`.
long long checkedInteger(double value, long long lo, long long hi, const std::string& source,
                         const std::string& key);

/// An integer in [lo, hi] from text ("42", "-3", "1e6"): exact for whole-number text, else read
/// as a number and checked as above.
long long checkedInteger(const std::string& text, long long lo, long long hi,
                         const std::string& source, const std::string& key);

/// An int in [lo, hi] (default: every non-negative int), checked as checkedInteger.
int checkedInt(double value, const std::string& source, const std::string& key, long long lo = 0,
               long long hi = std::numeric_limits<int>::max());

/// A wide integer narrowed to int in [lo, hi]; out of range throws as checkedInteger.
int checkedIntFrom(long long value, const std::string& source, const std::string& key,
                   long long lo = 0, long long hi = std::numeric_limits<int>::max());

/// Longest duration accepted anywhere: 30 days, far below what std::chrono can hold.
constexpr double kMaxDurationS = 30.0 * 24.0 * 3600.0;

/// A positive, finite duration of at most kMaxDurationS seconds, as std::chrono nanoseconds.
std::chrono::nanoseconds checkedDuration(double seconds, const std::string& source,
                                         const std::string& key);

/// A cell index from a float coordinate (in cells): clamped to [lo, hi] in double before the
/// cast, so a huge or infinite value cannot overflow int; NaN gives lo.
int clampedIndex(double cells, int lo, int hi);

/// Upper bounds on what one input may make the program allocate or loop over; each has a
/// default a user raises with `terranav --budget KEY=N` (keys: cells, points, samples, tasks,
/// bumps).
struct SizeBudget {
  long long cells = 50'000'000;   ///< map cells (4 bytes each per layer)
  long long points = 50'000'000;  ///< points of one cloud, or of one fusion
  long long samples = 1'000'000;  ///< sampler batch sizes, rollouts x steps
  long long tasks = 1'000'000;    ///< generated or listed tasks
  long long bumps = 1'000'000;    ///< primitives drawn by one bumps entry

  /// Throws InputError naming source and key unless 0 <= count <= limit; `what` is the budget's
  /// key (e.g. "cells"), named with the option that raises it.
  static void require(double count, long long limit, const char* what, const std::string& source,
                      const std::string& key);
  /// Parses "KEY=N[,KEY=N...]" into this budget; InputError naming `option` on bad text.
  void parse(const std::string& text, const std::string& option);
};

/// The budget in force for this process: the defaults unless setSizeBudget was called (the CLI
/// sets it once from --budget before any work starts).
const SizeBudget& sizeBudget();
/// Replaces the budget in force; call before loading any input (not thread-safe with loads).
void setSizeBudget(const SizeBudget& budget);

}  // namespace terranav
