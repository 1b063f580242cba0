#pragma once
// A fixture for tests that must hold at both widths of the exact packet kernels
// (core/eigen_packet_math.hpp): parameter false runs them four lanes wide, true eight where the
// CPU has AVX2. Use: `using MySuite = PacketWidthTest;` then TEST_P(MySuite, ...) and
// INSTANTIATE_TEST_SUITE_P(PacketWidths, MySuite, ::testing::Values(false, true),
// packetWidthName).

#include <string>

#include <gtest/gtest.h>

#include "terranav/core/eigen_packet_math.hpp"

namespace terranav {

class PacketWidthTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override { previous_ = useAvx2PacketMath(GetParam()); }
  void TearDown() override { useAvx2PacketMath(previous_); }

 private:
  bool previous_ = false;
};

inline std::string packetWidthName(const ::testing::TestParamInfo<bool>& p) {
  return p.param ? "Avx2WhereAvailable" : "Sse2";
}

}  // namespace terranav
