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
  result_type operator()() { return state_.next(); }

  /// Uniform double in [0, 1).
  double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  /// Fills `out` with independent N(0, 1) draws.
  void fillNormal(Eigen::Ref<Eigen::ArrayXf> out);

 private:
  /// xoshiro256++'s state and step, inline so that bulk draws keep the state in registers.
  struct State {
    std::uint64_t s[4];
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t next() {
      const std::uint64_t result = rotl(s[0] + s[3], 23) + s[0];
      const std::uint64_t t = s[1] << 17;
      s[2] ^= s[0];
      s[3] ^= s[1];
      s[1] ^= s[2];
      s[0] ^= s[3];
      s[2] ^= t;
      s[3] = rotl(s[3], 45);
      return result;
    }
  };

  State state_;
  Eigen::ArrayXf scratch_u1_, scratch_u2_;
};

/// Derives an independent seed for a sub-stream (e.g. one task of an experiment) from a base seed.
std::uint64_t deriveSeed(std::uint64_t base_seed, std::uint64_t stream);

}  // namespace terranav
