#include "terranav/core/random.hpp"

#include <cmath>

#include "terranav/core/exact_math.hpp"
#include "terranav/core/sincos.hpp"

namespace terranav {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

RandomEngine::RandomEngine(std::uint64_t seed) {
  for (auto& s : state_.s) s = splitmix64(seed);
}

void RandomEngine::fillNormal(Eigen::Ref<Eigen::ArrayXf> out) {
  const Eigen::Index n = out.size();
  const Eigen::Index pairs = (n + 1) / 2;
  if (scratch_u1_.size() < pairs) {
    scratch_u1_.resize(pairs);
    scratch_u2_.resize(pairs);
  }
  // Two 24-bit uniforms per 64-bit draw; u1 in (0, 1] so log(u1) is finite. The engine's state
  // lives in locals for the loop, so that it stays in registers.
  State local = state_;
  float* u1_out = scratch_u1_.data();
  float* u2_out = scratch_u2_.data();
  for (Eigen::Index i = 0; i < pairs; ++i) {
    const std::uint64_t bits = local.next();
    u1_out[i] = (static_cast<float>(bits >> 40) + 1.0f) * 0x1.0p-24f;
    u2_out[i] = static_cast<float>((bits >> 16) & 0xFFFFFF) * 0x1.0p-24f;
  }
  state_ = local;
  auto u1 = scratch_u1_.head(pairs);
  auto u2 = scratch_u2_.head(pairs);
  u1 = -2.0f * u1.log();
  sqrtInPlace(u1.data(), pairs);         // radius, exact on every CPU (exact_math.hpp)
  u2 *= static_cast<float>(2.0 * M_PI);  // angle
  // The first half takes the cosines, the second the sines (one fused pass: sincos.hpp).
  const Eigen::Index half = n / 2;
  float* sines = out.data() + half;
  sinCosLikeEigen(u2.data(), pairs, sines, eigenPacketSpan(sines, pairs), u2.data(),
                  eigenPacketSpan(out.data(), half));
  out.head(half) = u1.head(half) * u2.head(half);
  out.segment(half, pairs) *= u1;
}

std::uint64_t deriveSeed(std::uint64_t base_seed, std::uint64_t stream) {
  std::uint64_t x = base_seed ^ (0xd1b54a32d192ed03ULL * (stream + 1));
  return splitmix64(x);
}

}  // namespace terranav
