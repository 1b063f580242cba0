#pragma once
// Seeded random numbers. Every draw comes from an engine passed in explicitly; bulk normal draws
// are generated as whole arrays (Box-Muller over Eigen arrays, vectorised), because one
// std::normal_distribution call per sample costs more than a rollout step.

#include <cstdint>

#include <Eigen/Core>

namespace terranav {

/// xoshiro256++ engine (Blackman and Vigna), seeded through splitmix64. Satisfies
/// UniformRandomBitGenerator, so std distributions accept it too.
class RandomEngine {
 public:
  using result_type = std::uint64_t;
  explicit RandomEngine(std::uint64_t seed = 0);

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()();

  /// Uniform double in [0, 1).
  double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  /// Fills `out` with independent N(0, 1) draws.
  void fillNormal(Eigen::Ref<Eigen::ArrayXf> out);

 private:
  std::uint64_t state_[4];
  Eigen::ArrayXf scratch_u1_, scratch_u2_;
};

/// Derives an independent seed for a sub-stream (e.g. one task of an experiment) from a base seed.
std::uint64_t deriveSeed(std::uint64_t base_seed, std::uint64_t stream);

}  // namespace terranav
