#pragma once
// The packet kernels of eigen_packet_math.cpp, written once for any lane width: Eigen 3.4's
// packet sine-and-cosine and logarithm without FMA, operation for operation (pmadd is a rounded
// product, then a sum). `P` supplies the lanes' operations: the SSE2 ones in
// eigen_packet_math.cpp, the AVX2 ones in eigen_packet_math_avx2.cpp, whose translation unit is
// built -mavx2 and shares nothing else with the library.

namespace terranav {
namespace packet_kernels {

/// Whether a lane of `in` needs Eigen's huge-argument reduction (|x| >= 18838, the cosine's
/// threshold, the lower of the two).
template <class P>
bool anyHugeAngle(typename P::F in) {
  return P::movemask(P::cmple(P::set1(18838.f), P::abs(in))) != 0;
}

/// Eigen's psincos_float for both results; no lane may be a huge angle.
template <class P>
void sinCos(typename P::F in, typename P::F& s, typename P::F& c) {
  using F = typename P::F;
  using I = typename P::I;
  const auto madd = [](F a, F b, F d) { return P::add(P::mul(a, b), d); };
  const F x_abs = P::abs(in);
  const F magic = P::set1(12582912.f);
  const F y_round = P::add(P::mul(x_abs, P::set1(0.636619746685028076171875f)), magic);
  const I y_int = P::asInt(y_round);
  const F y = P::sub(y_round, magic);
  F r = madd(y, P::set1(-1.5703125f), x_abs);
  r = madd(y, P::set1(-0.000483989715576171875f), r);
  r = madd(y, P::set1(1.62865035235881805419921875e-07f), r);
  r = madd(y, P::set1(5.5644315544167710640977020375430583953857421875e-11f), r);

  const F sign_mask = P::fromBits(0x80000000u);
  const I one = P::set1I(1);
  const F sin_sign = P::and_(P::xor_(in, P::asFloat(P::template shiftLeft<30>(y_int))), sign_mask);
  const F cos_sign = P::and_(P::asFloat(P::template shiftLeft<30>(P::addI(y_int, one))), sign_mask);
  const F poly_mask = P::asFloat(P::cmpeqI(P::andI(y_int, one), P::zeroI()));

  const F r2 = P::mul(r, r);
  F y1 = P::set1(2.4372266125283204019069671630859375e-05f);
  y1 = madd(y1, r2, P::set1(-0.00138865201734006404876708984375f));
  y1 = madd(y1, r2, P::set1(0.041666619479656219482421875f));
  y1 = madd(y1, r2, P::set1(-0.5f));
  y1 = madd(y1, r2, P::set1(1.f));
  F y2 = P::set1(-0.0001959234114083702898469196984621021329076029360294342041015625f);
  y2 = madd(y2, r2, P::set1(0.0083326873655616851693794799871284340042620897293090820312500000f));
  y2 = madd(y2, r2, P::set1(-0.1666666203982298255503735617821803316473960876464843750000000000f));
  y2 = P::mul(y2, r2);
  y2 = madd(y2, r, r);

  s = P::xor_(P::select(poly_mask, y2, y1), sin_sign);
  c = P::xor_(P::select(poly_mask, y1, y2), cos_sign);
}

/// Whether every lane is a normal, positive, finite float (ordered comparisons: NaN is not).
template <class P>
bool allNormalPositive(typename P::F in) {
  const auto normal =
      P::and_(P::cmple(P::fromBits(0x00800000u), in), P::cmplt(in, P::fromBits(0x7f800000u)));
  return P::movemask(normal) == P::kAllLanes;
}

/// Eigen's plog_float for lanes that are all normal, positive and finite, where its clamping,
/// frexp's denormal path and the final special-value selects leave every lane as is.
template <class P>
typename P::F logOfNormalPositive(typename P::F in) {
  using F = typename P::F;
  const auto madd = [](F a, F b, F d) { return P::add(P::mul(a, b), d); };
  // frexp: mantissa in [0.5, 1), exponent + 126 as a float.
  const F biased = P::toFloat(P::template shiftRight<23>(P::asInt(P::abs(in))));
  const F m = P::or_(P::and_(in, P::fromBits(~0x7f800000u)), P::set1(0.5f));
  F e = P::add(biased, P::set1(-126.0f));
  const F one = P::set1(1.0f);
  const F mask = P::cmplt(m, P::set1(0.707106781186547524f));
  const F tmp = P::and_(m, mask);
  F r = P::sub(m, one);
  e = P::sub(e, P::and_(one, mask));
  r = P::add(r, tmp);

  const F r2 = P::mul(r, r);
  const F r3 = P::mul(r2, r);
  F y = madd(P::set1(7.0376836292E-2f), r, P::set1(-1.1514610310E-1f));
  F y1 = madd(P::set1(-1.2420140846E-1f), r, P::set1(+1.4249322787E-1f));
  F y2 = madd(P::set1(+2.0000714765E-1f), r, P::set1(-2.4999993993E-1f));
  y = madd(y, r, P::set1(1.1676998740E-1f));
  y1 = madd(y1, r, P::set1(-1.6668057665E-1f));
  y2 = madd(y2, r, P::set1(+3.3333331174E-1f));
  y = madd(y, r3, y1);
  y = madd(y, r3, y2);
  y = P::mul(y, r3);
  y = madd(P::set1(-0.5f), r2, y);
  r = P::add(r, y);
  return madd(e, P::set1(0.693147180559945309417232121458176568f), r);  // ln 2, as Eigen rounds it
}

}  // namespace packet_kernels
}  // namespace terranav
