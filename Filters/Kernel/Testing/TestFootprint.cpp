#include "txk/Footprint.h"
#include "txk/MipPyramid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

txk::Footprint Make(double ux, double vx, double uy, double vy)
{
  txk::Footprint f;
  f.dUVdx = { ux, vx };
  f.dUVdy = { uy, vy };
  return f;
}

TEST(Footprint, LectureRuleIsTheLongerPixelEdgeInTexels)
{
  // 64x32 texture: dx = 2 texels along u, dy = 8 texels along v.
  const auto f = Make(2.0 / 64, 0.0, 0.0, 8.0 / 32);
  EXPECT_DOUBLE_EQ(txk::FootprintWidth(f, 64, 32, txk::LodRule::LectureMaxAxis), 8.0);
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, txk::LodRule::LectureMaxAxis, 0.0), 3.0);
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, txk::LodRule::LectureMaxAxis, -1.5), 1.5);
  // The bias cannot leave [0, levels-1].
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, txk::LodRule::LectureMaxAxis, 20.0), 6.0);
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, txk::LodRule::LectureMaxAxis, -20.0), 0.0);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-0.3, 0.3);
  for (int i = 0; i < 500; ++i)
  {
    const double ux = uni(rng), vx = uni(rng), uy = uni(rng), vy = uni(rng);
    const int w = 128, h = 64;
    const double d = std::max(std::sqrt(ux * w * ux * w + vx * h * vx * h),
      std::sqrt(uy * w * uy * w + vy * h * vy * h));
    const auto fp = Make(ux, vx, uy, vy);
    EXPECT_NEAR(txk::FootprintWidth(fp, w, h, txk::LodRule::LectureMaxAxis), d, 1e-12 * d);
    EXPECT_NEAR(txk::LevelOfDetail(fp, w, h, txk::LodRule::LectureMaxAxis, 0.0),
      std::clamp(std::log2(d), 0.0, 7.0), 1e-12);
    // The other rules: MajorAxis >= lecture >= ... and AreaRoot = sqrt(|det|) <= MajorAxis.
    const double major = txk::FootprintWidth(fp, w, h, txk::LodRule::MajorAxis);
    const double area = txk::FootprintWidth(fp, w, h, txk::LodRule::AreaRoot);
    EXPECT_GE(major, d * (1 - 1e-12));
    EXPECT_NEAR(area * area, std::abs(ux * w * vy * h - vx * h * uy * w), 1e-9);
    EXPECT_LE(area, major * (1 + 1e-12));
  }
}

TEST(Footprint, ZeroInfiniteAndNaNDerivatives)
{
  const int w = 64, h = 64; // 7 levels
  const txk::LodRule rules[] = { txk::LodRule::LectureMaxAxis, txk::LodRule::MajorAxis,
    txk::LodRule::AreaRoot, txk::LodRule::LectureWidthBlend, txk::LodRule::AxisWidthBlend };
  for (txk::LodRule rule : rules)
  {
    EXPECT_EQ(txk::LevelOfDetail(Make(0, 0, 0, 0), w, h, rule, 0.0), 0.0);
    // A bias so large that 2^bias overflows moves neither a zero nor an infinite footprint.
    EXPECT_EQ(txk::LevelOfDetail(Make(0, 0, 0, 0), w, h, rule, 5000.0), 0.0);
    EXPECT_EQ(txk::LevelOfDetail(Make(inf, 0, 0, inf), w, h, rule, -5000.0), 6.0);
    EXPECT_EQ(txk::LevelOfDetail(Make(inf, 0, 0, inf), w, h, rule, 0.0), 6.0);
    EXPECT_EQ(txk::LevelOfDetail(Make(-inf, -inf, -inf, -inf), w, h, rule, 0.0), 6.0);
    EXPECT_EQ(txk::LevelOfDetail(Make(nan, nan, nan, nan), w, h, rule, 0.0), 0.0);
    EXPECT_EQ(txk::LevelOfDetail(Make(1e300, 1e300, -1e300, 1e300), w, h, rule, 0.0), 6.0);
    EXPECT_EQ(txk::LevelOfDetail(Make(1e-300, 0, 0, 1e-300), w, h, rule, 0.0), 0.0);
    // NaN components count as 0; the rest of the footprint still counts.
    EXPECT_DOUBLE_EQ(txk::LevelOfDetail(Make(4.0 / w, nan, nan, 4.0 / h), w, h, rule, 0.0), 2.0);
    // An infinite bias is ignored rather than producing NaN.
    EXPECT_EQ(txk::LevelOfDetail(Make(inf, 0, 0, inf), w, h, rule, -inf), 6.0);
    EXPECT_EQ(txk::LevelOfDetail(Make(0, 0, 0, 0), w, h, rule, inf), 0.0);
  }
  // Whatever the input, the LOD is a number in range.
  const double values[] = { 0.0, -0.0, 1e-3, -0.5, 2.0, inf, -inf, nan, 1e308, -1e-308 };
  for (double a : values)
  {
    for (double b : values)
    {
      for (double c : values)
      {
        const double lod = txk::LevelOfDetail(Make(a, b, c, a), w, h, txk::LodRule::MajorAxis, 0);
        EXPECT_TRUE(lod >= 0.0 && lod <= 6.0) << a << " " << b << " " << c;
        const auto axes = txk::EllipseAxes(Make(a, b, c, a), w, h);
        EXPECT_FALSE(std::isnan(axes.Major));
        EXPECT_FALSE(std::isnan(axes.Minor));
      }
    }
  }
}

TEST(Footprint, WidthBlendRulesAreLinearInTheWidth)
{
  using txk::LodRule;
  // 64x32 texture, dx = 6 texels along u, dy = 2 texels along v: d = 6 = 1.5·2^2.
  const auto f = Make(6.0 / 64, 0.0, 0.0, 2.0 / 32);
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, LodRule::LectureWidthBlend, 0.0), 2.5);
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, LodRule::AxisWidthBlend, 0.0), 2.5);
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, LodRule::LectureMaxAxis, 0.0), std::log2(6.0));
  // A bias of b scales d by 2^b: whole steps keep the fraction.
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, LodRule::LectureWidthBlend, 1.0), 3.5);
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(f, 64, 32, LodRule::AxisWidthBlend, -2.0), 0.5);
  // Half a step: d = 6·√2 = 8.49 = 1.06·2^3.
  EXPECT_NEAR(txk::LevelOfDetail(f, 64, 32, LodRule::AxisWidthBlend, 0.5),
    3.0 + (6.0 * std::sqrt(2.0) / 8.0 - 1.0), 1e-15);
  // Rotated by 45°: the lecture's d is the edge length 3·√2, the axis rule's the component 3.
  const auto r = Make(3.0 / 64, 3.0 / 32, -1.0 / 64, 1.0 / 32);
  EXPECT_DOUBLE_EQ(txk::FootprintWidth(r, 64, 32, LodRule::LectureWidthBlend), std::sqrt(18.0));
  EXPECT_DOUBLE_EQ(txk::FootprintWidth(r, 64, 32, LodRule::AxisWidthBlend), 3.0);
  EXPECT_DOUBLE_EQ(txk::LevelOfDetail(r, 64, 32, LodRule::AxisWidthBlend, 0.0), 1.5);
  EXPECT_NEAR(txk::LevelOfDetail(r, 64, 32, LodRule::LectureWidthBlend, 0.0),
    2.0 + (std::sqrt(18.0) / 4.0 - 1.0), 1e-15);
  // Powers of two give the lecture's integer LODs; in between the LOD is never above log2(d),
  // and the axis rule's d lies in [d/√2, d].
  for (int k = 0; k <= 6; ++k)
  {
    const auto p = Make(std::ldexp(1.0, k) / 64, 0.0, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(txk::LevelOfDetail(p, 64, 64, LodRule::LectureWidthBlend, 0.0), k);
    EXPECT_DOUBLE_EQ(txk::LevelOfDetail(p, 64, 64, LodRule::AxisWidthBlend, 0.0), k);
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-0.3, 0.3);
  for (int i = 0; i < 500; ++i)
  {
    const auto p = Make(uni(rng), uni(rng), uni(rng), uni(rng));
    const double d = txk::FootprintWidth(p, 128, 64, LodRule::LectureMaxAxis);
    EXPECT_LE(txk::LevelOfDetail(p, 128, 64, LodRule::LectureWidthBlend, 0.0),
      txk::LevelOfDetail(p, 128, 64, LodRule::LectureMaxAxis, 0.0) + 1e-12);
    EXPECT_LE(txk::FootprintWidth(p, 128, 64, LodRule::AxisWidthBlend), d * (1 + 1e-12));
    EXPECT_GE(txk::FootprintWidth(p, 128, 64, LodRule::AxisWidthBlend), d / std::sqrt(2.0) * (1 - 1e-12));
  }
}

TEST(Footprint, EllipseAxesAreTheSingularValues)
{
  const auto aligned = txk::EllipseAxes(Make(3.0 / 16, 0, 0, 1.0 / 16), 16, 16);
  EXPECT_DOUBLE_EQ(aligned.Major, 3.0);
  EXPECT_DOUBLE_EQ(aligned.Minor, 1.0);
  EXPECT_DOUBLE_EQ(std::abs(aligned.MajorDirection.x), 1.0);
  const auto tall = txk::EllipseAxes(Make(1.0 / 16, 0, 0, 5.0 / 16), 16, 16);
  EXPECT_DOUBLE_EQ(tall.Major, 5.0);
  EXPECT_DOUBLE_EQ(std::abs(tall.MajorDirection.y), 1.0);
  const auto none = txk::EllipseAxes(Make(0, 0, 0, 0), 16, 16);
  EXPECT_EQ(none.Major, 0.0);
  EXPECT_EQ(none.Minor, 0.0);

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(-4.0, 4.0);
  for (int i = 0; i < 500; ++i)
  {
    const glm::dvec2 ex{ uni(rng), uni(rng) }, ey{ uni(rng), uni(rng) };
    const auto axes = txk::EllipseAxes(ex, ey);
    const double frobenius = ex.x * ex.x + ex.y * ex.y + ey.x * ey.x + ey.y * ey.y;
    const double det = std::abs(ex.x * ey.y - ex.y * ey.x);
    EXPECT_NEAR(axes.Major * axes.Major + axes.Minor * axes.Minor, frobenius, 1e-9 * frobenius);
    EXPECT_NEAR(axes.Major * axes.Minor, det, 1e-9 * frobenius);
    EXPECT_GE(axes.Major, axes.Minor);
    // (J Jᵀ) e = Major² e.
    const glm::dvec2 e = axes.MajorDirection;
    EXPECT_NEAR(e.x * e.x + e.y * e.y, 1.0, 1e-12);
    const double m00 = ex.x * ex.x + ey.x * ey.x, m01 = ex.x * ex.y + ey.x * ey.y,
                 m11 = ex.y * ex.y + ey.y * ey.y;
    const double major2 = axes.Major * axes.Major;
    EXPECT_NEAR(m00 * e.x + m01 * e.y, major2 * e.x, 1e-9 * frobenius);
    EXPECT_NEAR(m01 * e.x + m11 * e.y, major2 * e.y, 1e-9 * frobenius);
  }
}

} // namespace
