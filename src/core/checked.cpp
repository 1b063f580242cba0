#include "terranav/core/checked.hpp"

#include <cmath>
#include <sstream>

#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"

namespace terranav {
namespace {

std::string rangeText(long long lo, long long hi) {
  return "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
}

std::string numberText(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// The --budget key of a description such as "samples (batch_size x time_steps)".
std::string budgetKey(const char* what) {
  const std::string text(what);
  return text.substr(0, text.find(' '));
}

}  // namespace

long long checkedInteger(double value, long long lo, long long hi, const std::string& source,
                         const std::string& key) {
  // Compare in double first: a cast of an out-of-range double is undefined behaviour.
  const bool ok = std::isfinite(value) && value >= static_cast<double>(lo) &&
                  value <= static_cast<double>(hi) && std::floor(value) == value;
  TERRANAV_REQUIRE(ok, source, key, rangeText(lo, hi), numberText(value));
  const auto result = static_cast<long long>(value);
  // hi as a double may round up (e.g. LLONG_MAX); recheck after the cast.
  TERRANAV_REQUIRE(result >= lo && result <= hi, source, key, rangeText(lo, hi), numberText(value));
  return result;
}

long long checkedInteger(const std::string& text, long long lo, long long hi,
                         const std::string& source, const std::string& key) {
  long long exact = 0;
  if (io::parseNumber(text, exact)) {
    TERRANAV_REQUIRE(exact >= lo && exact <= hi, source, key, rangeText(lo, hi), text);
    return exact;
  }
  double value = 0.0;
  TERRANAV_REQUIRE(io::parseNumber(text, value, true), source, key, rangeText(lo, hi), text);
  return checkedInteger(value, lo, hi, source, key);
}

int checkedInt(double value, const std::string& source, const std::string& key, long long lo,
               long long hi) {
  return static_cast<int>(checkedInteger(value, lo, hi, source, key));
}

int checkedIntFrom(long long value, const std::string& source, const std::string& key, long long lo,
                   long long hi) {
  TERRANAV_REQUIRE(value >= lo && value <= hi, source, key, rangeText(lo, hi),
                   std::to_string(value));
  return static_cast<int>(value);
}

std::chrono::nanoseconds checkedDuration(double seconds, const std::string& source,
                                         const std::string& key) {
  TERRANAV_REQUIRE(std::isfinite(seconds) && seconds > 0.0 && seconds <= kMaxDurationS, source, key,
                   "expected a positive number of seconds up to " + numberText(kMaxDurationS),
                   numberText(seconds));
  return std::chrono::nanoseconds(static_cast<long long>(std::ceil(seconds * 1e9)));
}

int clampedIndex(double cells, int lo, int hi) {
  if (!(cells >= lo)) return lo;  // also NaN
  if (cells >= hi) return hi;
  return static_cast<int>(cells);
}

void SizeBudget::require(double count, long long limit, const char* what, const std::string& source,
                         const std::string& key) {
  const bool ok = std::isfinite(count) && count >= 0.0 && count <= static_cast<double>(limit);
  TERRANAV_REQUIRE(ok, source, key,
                   "exceeds the size budget of " + std::to_string(limit) + " " + what +
                       " (raise it with terranav --budget " + budgetKey(what) + "=N)",
                   numberText(count));
}

void SizeBudget::parse(const std::string& text, const std::string& option) {
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    double value = 0.0;
    const std::string key = item.substr(0, eq);
    TERRANAV_REQUIRE(eq != std::string::npos && io::parseNumber(item.substr(eq + 1), value), option,
                     key, "expected KEY=N with KEY one of cells, points, samples, tasks, bumps",
                     item);
    long long* slot = key == "cells"     ? &cells
                      : key == "points"  ? &points
                      : key == "samples" ? &samples
                      : key == "tasks"   ? &tasks
                      : key == "bumps"   ? &bumps
                                         : nullptr;
    TERRANAV_REQUIRE(slot != nullptr, option, key,
                     "unknown budget; valid keys are: cells, points, samples, tasks, bumps", item);
    *slot = checkedInteger(value, 1, 1'000'000'000'000LL, option, key);
  }
}

namespace {
SizeBudget& budgetInForce() {
  static SizeBudget budget;
  return budget;
}
}  // namespace

const SizeBudget& sizeBudget() { return budgetInForce(); }

void setSizeBudget(const SizeBudget& budget) { budgetInForce() = budget; }

}  // namespace terranav
