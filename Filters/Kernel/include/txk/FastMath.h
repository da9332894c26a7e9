// Inline replacements for libm functions on the per-point hot paths of the mappings.
//
// txk::Atan2 agrees with std::atan2 to within a couple of ulp everywhere (TestFastMath measures
// it), and exactly on the special values that decide where a seam lies: signed zeros, the axes,
// infinities and NaN give std::atan2's own result, and the sign of the result is always that of
// y. It is several times cheaper than glibc's atan2, which is correctly rounded but takes about
// a hundred instructions per call and cannot be inlined.
#ifndef txk_FastMath_h
#define txk_FastMath_h

#include <cmath>
#include <limits>

namespace txk
{

namespace detail
{
// atan(z) - z for |z| <= tan(pi/8) (slightly beyond), as z^3 P(z^2): kept apart from z so
// callers can add it to other small terms before the last rounding. P is a degree-10 Chebyshev
// fit of (atan(z) - z) / z^3 over z^2 in [0, 0.41422^2], relative error of z + z^3 P(z^2)
// below 1e-17 before rounding (fitted for Texkit with mpmath).
inline double AtanMinusIdentity(double z)
{
  const double s = z * z;
  const double s2 = s * s;
  // Even and odd halves evaluated side by side (Estrin-like) to shorten the dependency chain.
  double even = -0x1.3a2fc2f8488a9p-6;   // c10
  even = even * s2 - 0x1.a0995676322e6p-5; // c8
  even = even * s2 - 0x1.10fa76ecc1368p-4; // c6
  even = even * s2 - 0x1.745d0b280dd9ap-4; // c4
  even = even * s2 - 0x1.24924924361a1p-3; // c2
  even = even * s2 - 0x1.5555555555555p-2; // c0
  double odd = 0x1.4161f628b54a6p-5;      // c9
  odd = odd * s2 + 0x1.dfe63c21bdb04p-5;  // c7
  odd = odd * s2 + 0x1.3b1262f854f3bp-4;  // c5
  odd = odd * s2 + 0x1.c71c718539b52p-4;  // c3
  odd = odd * s2 + 0x1.999999999934bp-3;  // c1
  const double p = even + s * odd;
  return z * (s * p);
}

// atan(z) for |z| <= tan(pi/8).
inline double AtanReduced(double z)
{
  return z + AtanMinusIdentity(z);
}

// Offsets k * pi/4 (split into a double and its remainder) and signs of the reduced angle:
// index octantCase + 3 * (x is negative), see Atan2.
constexpr double Atan2OffsetHi[6] = { 0.0, 0x1.921fb54442d18p+0, 0x1.921fb54442d18p-1,
  0x1.921fb54442d18p+1, 0x1.921fb54442d18p+0, 0x1.2d97c7f3321d2p+1 };
constexpr double Atan2OffsetLo[6] = { 0.0, 0x1.1a62633145c07p-54, 0x1.1a62633145c07p-55,
  0x1.1a62633145c07p-53, 0x1.1a62633145c07p-54, 0x1.a79394c9e8a0ap-54 };
constexpr double Atan2Sign[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
} // namespace detail

// atan2(y, x) in (-pi, pi], within a couple of ulp of std::atan2 and equal to it on the special
// values (see the file comment).
inline double Atan2(double y, double x)
{
  const double ax = std::abs(x), ay = std::abs(y);
  const double sum = ax + ay;
  // Both zero, an infinity, a NaN, or a sum that overflows: rare, and std::atan2 defines them.
  if (!(sum > 0.0 && sum <= std::numeric_limits<double>::max()))
  {
    return std::atan2(y, x);
  }
  // Reduce the first-quadrant angle atan(ay / ax) to atan(z) with |z| <= tan(pi/8):
  //   case 0, ay <= tan(pi/8) ax:  atan(ay / ax)
  //   case 1, ax <= tan(pi/8) ay:  pi/2 - atan(ax / ay)
  //   case 2, otherwise:           pi/4 + atan((ay - ax) / (ay + ax))
  // and for x < 0 (including -0) the angle is pi minus that. One division in every case.
  constexpr double tanPiOver8 = 0x1.a827999fcef32p-2;
  const bool nearXAxis = ay <= tanPiOver8 * ax;
  const bool nearYAxis = ax <= tanPiOver8 * ay;
  const double num = nearXAxis ? ay : (nearYAxis ? ax : ay - ax);
  const double den = nearXAxis ? ax : (nearYAxis ? ay : sum);
  const int index = (nearXAxis ? 0 : (nearYAxis ? 1 : 2)) + (std::signbit(x) ? 3 : 0);
  const double z = num / den;
  const double sign = detail::Atan2Sign[index];
  // Small terms first, the offset's remainder with them, so only the last addition rounds at
  // the size of the result.
  const double small = sign * z + (sign * detail::AtanMinusIdentity(z) + detail::Atan2OffsetLo[index]);
  const double angle = detail::Atan2OffsetHi[index] + small;
  return std::copysign(angle, y);
}

} // namespace txk

#endif
