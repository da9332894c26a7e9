#include "txk/FastMath.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

namespace
{

constexpr double Inf = std::numeric_limits<double>::infinity();
constexpr double TanPiOver8 = 0.41421356237309503; // nearest double to tan(pi/8)

// Position of a double on the number line of all doubles (-0 and +0 adjacent), so that the
// difference of two positions is their distance in ulp.
std::int64_t OrderedBits(double value)
{
  std::int64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits < 0 ? std::numeric_limits<std::int64_t>::min() - bits : bits;
}

std::uint64_t UlpDistance(double a, double b)
{
  const std::int64_t ia = OrderedBits(a), ib = OrderedBits(b);
  return ia > ib ? static_cast<std::uint64_t>(ia) - static_cast<std::uint64_t>(ib)
                 : static_cast<std::uint64_t>(ib) - static_cast<std::uint64_t>(ia);
}

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Compares txk::Atan2 with std::atan2 on every pair given, tracking the worst ulp distance.
class Atan2Checker
{
public:
  void Check(double y, double x)
  {
    const double expected = std::atan2(y, x);
    const double actual = txk::Atan2(y, x);
    ++this->Count;
    if (std::isnan(expected))
    {
      EXPECT_TRUE(std::isnan(actual)) << "atan2(" << y << ", " << x << ")";
      return;
    }
    // The sign (which half-plane, hence which side of a seam) must always agree, and the
    // result must stay in [-pi, pi].
    ASSERT_EQ(std::signbit(actual), std::signbit(expected))
      << std::hexfloat << "atan2(" << y << ", " << x << ") = " << actual << ", std " << expected;
    ASSERT_LE(std::abs(actual), std::abs(std::atan2(0.0, -1.0)));
    const std::uint64_t ulps = UlpDistance(actual, expected);
    if (ulps > this->MaxUlps)
    {
      this->MaxUlps = ulps;
      this->WorstY = y;
      this->WorstX = x;
    }
  }

  void Report(const char* what) const
  {
    std::cout << what << ": " << this->Count << " pairs, max error " << this->MaxUlps
              << " ulp (at y = " << std::hexfloat << this->WorstY << ", x = " << this->WorstX
              << std::defaultfloat << ")\n";
  }

  std::uint64_t MaxUlps = 0;
  std::uint64_t Count = 0;
  double WorstY = 0.0, WorstX = 0.0;
};

// Values where atan2 has exact, defined results, or where the reduction changes formula.
std::vector<double> SpecialValues()
{
  std::vector<double> values = { 0.0, DBL_TRUE_MIN, 2 * DBL_TRUE_MIN, 3 * DBL_TRUE_MIN,
    DBL_MIN / 3, DBL_MIN - DBL_TRUE_MIN, DBL_MIN, 1e-300, 1e-200, 1e-20, 1e-8, 0.5, 1.0,
    TanPiOver8, 1.0 / TanPiOver8, 2.0, 3.0, 1e8, 1e20, 1e200, 1e300, DBL_MAX / 2, DBL_MAX, Inf,
    std::numeric_limits<double>::quiet_NaN() };
  const std::size_t n = values.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    values.push_back(-values[i]);
    if (std::isfinite(values[i]) && values[i] != 0.0)
    {
      values.push_back(std::nextafter(values[i], 0.0));
      values.push_back(std::nextafter(values[i], Inf));
    }
  }
  return values;
}

TEST(FastMath, Atan2SpecialValuesAreBitExact)
{
  // Signed zeros, infinities, NaN, the axes and the diagonals: the values that decide on which
  // side of a seam a point falls. Every pair of them gives exactly std::atan2's result.
  const std::vector<double> values = SpecialValues();
  for (double y : values)
  {
    for (double x : values)
    {
      const bool exactCase = y == 0.0 || x == 0.0 || std::isinf(x) || std::isinf(y) ||
        std::isnan(x) || std::isnan(y) || std::abs(x) == std::abs(y);
      if (!exactCase)
      {
        continue;
      }
      const double expected = std::atan2(y, x);
      const double actual = txk::Atan2(y, x);
      if (std::isnan(expected))
      {
        EXPECT_TRUE(std::isnan(actual)) << "atan2(" << y << ", " << x << ")";
      }
      else
      {
        EXPECT_TRUE(SameBits(actual, expected)) << std::hexfloat << "atan2(" << y << ", " << x
                                                << ") = " << actual << ", std " << expected;
      }
    }
  }
  // The named cases spelled out.
  EXPECT_TRUE(SameBits(txk::Atan2(0.0, 1.0), 0.0));
  EXPECT_TRUE(SameBits(txk::Atan2(-0.0, 1.0), -0.0));
  EXPECT_TRUE(SameBits(txk::Atan2(0.0, 0.0), 0.0));
  EXPECT_TRUE(SameBits(txk::Atan2(-0.0, 0.0), -0.0));
  EXPECT_EQ(txk::Atan2(0.0, -1.0), std::atan2(0.0, -1.0));
  EXPECT_EQ(txk::Atan2(-0.0, -1.0), -std::atan2(0.0, -1.0));
  EXPECT_EQ(txk::Atan2(0.0, -0.0), std::atan2(0.0, -1.0));
  EXPECT_EQ(txk::Atan2(1.0, 0.0), std::atan2(1.0, 0.0));
  EXPECT_EQ(txk::Atan2(-1.0, -0.0), -std::atan2(1.0, 0.0));
}

TEST(FastMath, Atan2ExactOnAxesAndDiagonalsAtEveryScale)
{
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 200000; ++i)
  {
    // Any finite positive double, subnormals included.
    double t;
    const std::uint64_t b = bits(rng) & 0x7fefffffffffffffULL;
    std::memcpy(&t, &b, sizeof t);
    if (t == 0.0)
    {
      continue;
    }
    for (double sy : { 1.0, -1.0 })
    {
      for (double sx : { 1.0, -1.0 })
      {
        const double y = sy * t, x = sx * t;
        ASSERT_TRUE(SameBits(txk::Atan2(y, x), std::atan2(y, x))) << std::hexfloat << y;
        ASSERT_TRUE(SameBits(txk::Atan2(sy * 0.0, x), std::atan2(sy * 0.0, x)))
          << std::hexfloat << x;
        ASSERT_TRUE(SameBits(txk::Atan2(y, sx * 0.0), std::atan2(y, sx * 0.0)))
          << std::hexfloat << y;
      }
    }
  }
}

TEST(FastMath, Atan2WithinAFewUlpOfStdOnRandomInputs)
{
  std::mt19937_64 rng(12345);
  Atan2Checker unit, anyDouble, nearSeam;

  // Uniform in the square [-1, 1]^2: typical mesh coordinates.
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int i = 0; i < 4000000; ++i)
  {
    unit.Check(uni(rng), uni(rng));
  }

  // Random bit patterns: every exponent equally likely, subnormals, huge ratios, both signs.
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 4000000; ++i)
  {
    double y, x;
    const std::uint64_t by = bits(rng) & 0xffefffffffffffffULL; // finite
    const std::uint64_t bx = bits(rng) & 0xffefffffffffffffULL;
    std::memcpy(&y, &by, sizeof y);
    std::memcpy(&x, &bx, sizeof x);
    anyDouble.Check(y, x);
    // Nearby exponents too, where the angle is not simply 0 or pi/2.
    int exponent;
    std::frexp(x, &exponent);
    anyDouble.Check(std::ldexp(std::frexp(y, &exponent), std::max(exponent - 60, -1074) +
                      static_cast<int>(bits(rng) % 120)),
      x);
  }

  // Close to the seam (y = 0 with x < 0, where theta wraps), the axes, and the thresholds where
  // the reduction switches formula (|y| / |x| = tan(pi/8), 1, 1 / tan(pi/8)).
  const double ratios[] = { 0.0, TanPiOver8, 1.0, 1.0 / TanPiOver8 };
  for (int i = 0; i < 1000000; ++i)
  {
    const double x = std::ldexp(uni(rng), static_cast<int>(bits(rng) % 200) - 100);
    for (double ratio : ratios)
    {
      double y = ratio * x;
      if (ratio == 0.0)
      {
        y = std::ldexp(uni(rng), static_cast<int>(bits(rng) % 1000) - 1000) * x;
      }
      else
      {
        const int steps = static_cast<int>(bits(rng) % 64);
        for (int k = 0; k < steps; ++k)
        {
          y = std::nextafter(y, (bits(rng) & 1) ? Inf : -Inf);
        }
      }
      nearSeam.Check(y, x);
      nearSeam.Check(x, y);
      nearSeam.Check(-y, x);
    }
  }

  unit.Report("txk::Atan2 vs std::atan2, uniform in [-1,1]^2");
  anyDouble.Report("txk::Atan2 vs std::atan2, random finite doubles");
  nearSeam.Report("txk::Atan2 vs std::atan2, near axes, seam and reduction thresholds");
  // 2 ulp measured with GCC 12 on x86-64 (the reduction's num / den rounds before atan); one
  // ulp of slack for compilers that contract the polynomial into FMAs.
  EXPECT_LE(unit.MaxUlps, 3u);
  EXPECT_LE(anyDouble.MaxUlps, 3u);
  EXPECT_LE(nearSeam.MaxUlps, 3u);
}

TEST(FastMath, Atan2IsMonotonicAcrossTheReductionThresholds)
{
  // Walking y up by single ulps across a formula switch, the angle must never step back.
  for (double ratio : { TanPiOver8, 1.0, 1.0 / TanPiOver8 })
  {
    for (double x : { 1.0, 3.7e-5, 6.1e12, -1.0, -2.3e-7 })
    {
      double y = ratio * std::abs(x);
      for (int k = 0; k < 100; ++k)
      {
        y = std::nextafter(y, 0.0);
      }
      double previous = txk::Atan2(y, x);
      for (int k = 0; k < 200; ++k)
      {
        y = std::nextafter(y, Inf);
        const double current = txk::Atan2(y, x);
        if (x > 0)
        {
          ASSERT_GE(current, previous) << std::hexfloat << y << ' ' << x;
        }
        else
        {
          ASSERT_LE(current, previous) << std::hexfloat << y << ' ' << x;
        }
        previous = current;
      }
    }
  }
}

} // namespace
