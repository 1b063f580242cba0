#include "terranav/core/random.hpp"

#include <cmath>

#include "terranav/core/exact_math.hpp"

namespace terranav {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

RandomEngine::RandomEngine(std::uint64_t seed) {
  for (auto& s : state_) s = splitmix64(seed);
}

RandomEngine::result_type RandomEngine::operator()() {
  const std::uint64_t result = rotl(state_[0] + state_[3], 23) + state_[0];
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotl(state_[3], 45);
  return result;
}

void RandomEngine::fillNormal(Eigen::Ref<Eigen::ArrayXf> out) {
  const Eigen::Index n = out.size();
  const Eigen::Index pairs = (n + 1) / 2;
  if (scratch_u1_.size() < pairs) {
    scratch_u1_.resize(pairs);
    scratch_u2_.resize(pairs);
  }
  // Two 24-bit uniforms per 64-bit draw; u1 in (0, 1] so log(u1) is finite.
  for (Eigen::Index i = 0; i < pairs; ++i) {
    const std::uint64_t bits = (*this)();
    scratch_u1_[i] = (static_cast<float>(bits >> 40) + 1.0f) * 0x1.0p-24f;
    scratch_u2_[i] = static_cast<float>((bits >> 16) & 0xFFFFFF) * 0x1.0p-24f;
  }
  auto u1 = scratch_u1_.head(pairs);
  auto u2 = scratch_u2_.head(pairs);
  u1 = -2.0f * u1.log();
  sqrtInPlace(u1.data(), pairs);         // radius, exact on every CPU (exact_math.hpp)
  u2 *= static_cast<float>(2.0 * M_PI);  // angle
  const Eigen::Index half = n / 2;
  out.head(half) = u1.head(half) * u2.head(half).cos();
  out.segment(half, pairs) = u1 * u2.sin();
}

std::uint64_t deriveSeed(std::uint64_t base_seed, std::uint64_t stream) {
  std::uint64_t x = base_seed ^ (0xd1b54a32d192ed03ULL * (stream + 1));
  return splitmix64(x);
}

}  // namespace terranav
