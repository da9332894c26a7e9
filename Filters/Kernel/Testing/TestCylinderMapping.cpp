#include "txk/CylinderMapping.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{

constexpr double Pi = 3.1415926535897932384626433832795;
constexpr double TwoPi = 2.0 * Pi;

// Distance between two u values on a circle of circumference period.
double PeriodicDistance(double a, double b, double period)
{
  const double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

struct TestFrame
{
  txk::CylinderFrame Frame;
  glm::dvec3 W, E1, E2; // the test's own orthonormal frame, built independently
};

TestFrame RandomFrame(std::mt19937& rng, double originScale)
{
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  TestFrame t;
  for (;;)
  {
    t.Frame.Base = originScale * glm::dvec3{ uni(rng), uni(rng), uni(rng) };
    t.Frame.Axis = 3.0 * glm::dvec3{ uni(rng), uni(rng), uni(rng) };
    t.Frame.Reference = glm::dvec3{ uni(rng), uni(rng), uni(rng) };
    const double axisLength = glm::length(t.Frame.Axis);
    const double refLength = glm::length(t.Frame.Reference);
    if (axisLength < 0.1 || refLength < 0.1 ||
      glm::length(glm::cross(t.Frame.Axis, t.Frame.Reference)) < 0.1 * axisLength * refLength)
    {
      continue;
    }
    t.W = t.Frame.Axis / axisLength;
    const glm::dvec3 perp = t.Frame.Reference - glm::dot(t.Frame.Reference, t.W) * t.W;
    t.E1 = perp / glm::length(perp);
    t.E2 = glm::cross(t.W, t.E1);
    return t;
  }
}

txk::CylinderMapping MakeMapping(const txk::CylinderFrame& frame, const txk::CylinderCover& cover)
{
  txk::FrameError error = txk::FrameError::BadCover;
  auto m = txk::CylinderMapping::Create(frame, cover, &error);
  EXPECT_TRUE(m.has_value()) << txk::Describe(error);
  EXPECT_EQ(error, txk::FrameError::None);
  return *m;
}

TEST(CylinderMapping, ThetaIsRightHandedFromTheReference)
{
  const auto m = MakeMapping({}, {});
  EXPECT_EQ(m.Map({ 2, 0, 0.5 }).x, 0.0);
  EXPECT_NEAR(m.Map({ 0, 2, 0.5 }).x, 0.25, 1e-15);
  EXPECT_NEAR(m.Map({ -2, 0, 0.5 }).x, 0.5, 1e-15);
  EXPECT_NEAR(m.Map({ 0, -2, 0.5 }).x, 0.75, 1e-15);
  EXPECT_NEAR(m.Map({ 0, -2, 0.5 }).y, 0.5, 1e-15);
  // Just below theta = 0 wraps to just below u = 1, never to 1 itself.
  const double below = m.Map({ 1, -1e-300, 0 }).x;
  EXPECT_TRUE(below == 0.0 || (below > 0.999 && below < 1.0)) << below;
}

// p = Base + r (cos(theta) E1 + sin(theta) E2) + z W must map to the lecture's (u, v).
TEST(CylinderMapping, MatchesTheLectureFormulaOnRandomFramesAndCovers)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial)
  {
    const TestFrame t = RandomFrame(rng, 10.0);
    txk::CylinderCover cover;
    const bool partial = trial % 2 == 1;
    if (partial)
    {
      cover.A = 0.1 + 1.9 * uni(rng);
      cover.Theta0 = -20.0 + 40.0 * uni(rng);
      cover.B = -3.0 + 6.0 * uni(rng);
      cover.Z0 = -5.0 + 10.0 * uni(rng);
      cover.Height = 0.5 + 5.0 * uni(rng);
    }
    const auto m = MakeMapping(t.Frame, cover);
    EXPECT_EQ(m.UPeriod(), cover.A);
    for (int k = 0; k < 50; ++k)
    {
      const double theta = TwoPi * uni(rng);
      const double r = 0.01 + 5.0 * uni(rng);
      const double z = -10.0 + 20.0 * uni(rng);
      const glm::dvec3 p =
        t.Frame.Base + r * (std::cos(theta) * t.E1 + std::sin(theta) * t.E2) + z * t.W;
      const glm::dvec2 uv = m.Map(p);
      double wrapped = std::fmod(theta - cover.Theta0, TwoPi);
      wrapped += wrapped < 0.0 ? TwoPi : 0.0;
      const double u = cover.A * wrapped / TwoPi;
      const double v = cover.B * (z - cover.Z0) / cover.Height;
      EXPECT_GE(uv.x, 0.0);
      EXPECT_LT(uv.x, cover.A);
      EXPECT_LE(PeriodicDistance(uv.x, u, cover.A), 1e-12) << uv.x << " vs " << u;
      EXPECT_NEAR(uv.y, v, 1e-12 * (1.0 + std::abs(v)));
    }
  }
}

TEST(CylinderMapping, JacobianMatchesFiniteDifferences)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial)
  {
    const TestFrame t = RandomFrame(rng, 5.0);
    const txk::CylinderCover cover{ 0.3 + uni(rng), 6.0 * uni(rng), 0.5 + uni(rng),
      uni(rng), 0.5 + uni(rng) };
    const auto m = MakeMapping(t.Frame, cover);
    const double theta = TwoPi * uni(rng), r = 0.2 + uni(rng), z = uni(rng);
    const glm::dvec3 p =
      t.Frame.Base + r * (std::cos(theta) * t.E1 + std::sin(theta) * t.E2) + z * t.W;
    glm::dvec3 gradU, gradV;
    const glm::dvec2 uv = m.Map(p, &gradU, &gradV);
    EXPECT_EQ(uv, m.Map(p));
    const double h = 1e-6;
    for (int axis = 0; axis < 3; ++axis)
    {
      glm::dvec3 e{ 0.0 };
      e[axis] = h;
      const glm::dvec2 plus = m.Map(p + e), minus = m.Map(p - e);
      double du = plus.x - minus.x;
      // Differences across the seam are one period off.
      du -= cover.A * std::round(du / cover.A);
      EXPECT_NEAR(du / (2 * h), gradU[axis], 1e-6 * (1.0 + glm::length(gradU)));
      EXPECT_NEAR((plus.y - minus.y) / (2 * h), gradV[axis], 1e-7);
    }
    // du/dp is tangential with magnitude A/(2 pi r); dv/dp is along the axis.
    EXPECT_NEAR(glm::length(gradU), cover.A / (TwoPi * r), 1e-10 / r);
    EXPECT_NEAR(glm::dot(gradU, t.W), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(gradV, t.W)), 0.0, 1e-12);
  }
}

TEST(CylinderMapping, PointsOnTheAxisGiveFiniteDocumentedValues)
{
  const TestFrame t = [] {
    std::mt19937 rng(3);
    return RandomFrame(rng, 3.0);
  }();
  const txk::CylinderCover cover{ 0.5, 1.0, 2.0, 0.25, 3.0 };
  const auto m = MakeMapping(t.Frame, cover);
  for (double z : { -2.0, 0.0, 0.25, 7.5 })
  {
    const glm::dvec3 p = t.Frame.Base + z * t.W;
    EXPECT_TRUE(m.IsOnAxis(p));
    glm::dvec3 gradU{ 1.0 }, gradV{ 0.0 };
    const glm::dvec2 uv = m.Map(p, &gradU, &gradV);
    EXPECT_EQ(uv.x, 0.0);
    EXPECT_NEAR(uv.y, cover.B * (z - cover.Z0) / cover.Height, 1e-12);
    EXPECT_EQ(gradU, glm::dvec3(0.0));
    EXPECT_TRUE(std::isfinite(gradV.x) && std::isfinite(gradV.y) && std::isfinite(gradV.z));
  }
  EXPECT_FALSE(m.IsOnAxis(t.Frame.Base + 1e-6 * t.E1));
}

// The on-axis test relative to the offset from the base (AxisFrame::OnAxisRelativeToOffset):
// at 4e6 from the world origin, a point 2 from the axis is within 16 float roundings of the
// coordinates (the default for float points puts it on the axis), but not within rounding of
// its offset; points on the axis up to double rounding stay on it either way.
TEST(CylinderMapping, OnAxisRelativeToTheOffsetIsAThinCone)
{
  txk::CylinderFrame frame;
  frame.Base = { 5e5, 4e6, 100.0 };
  frame.Axis = { 0, 0, 1 };
  frame.Reference = { 1, 0, 0 };
  auto m = MakeMapping(frame, txk::CylinderCover{});
  m.SetOnAxisTolerance(16.0 * 1.1920928955078125e-07); // FLT_EPSILON
  const glm::dvec3 near = frame.Base + glm::dvec3{ 2.0, 0.0, 7.0 };
  const glm::dvec3 on = frame.Base + glm::dvec3{ 0.0, 0.0, 7.0 };
  EXPECT_TRUE(m.IsOnAxis(near));
  m.SetOnAxisTolerance(txk::AxisFrame::DefaultOnAxisTolerance);
  m.SetOnAxisRelativeToOffset(true);
  EXPECT_FALSE(m.IsOnAxis(near));
  EXPECT_TRUE(m.IsOnAxis(on));
  EXPECT_TRUE(m.IsOnAxis(frame.Base)); // the base itself: offset 0
  EXPECT_FALSE(m.IsOnAxis(frame.Base + glm::dvec3{ 1e-3, 0.0, 7.0 }));
  const glm::dvec2 uv = m.Map(near);
  EXPECT_NEAR(uv.x, 0.0, 1e-12); // theta = 0: the reference side
}

// Meshes far from the origin and tiny or huge radii keep full relative precision,
// because the base is subtracted before anything else.
TEST(CylinderMapping, ExtremeOffsetsAndRadii)
{
  struct Case
  {
    double Offset, Radius, Tolerance;
  };
  // At 1e8 from the origin the coordinates themselves carry ~1e-8 absolute rounding.
  for (const Case& c : { Case{ 1e8, 1.0, 1e-7 }, Case{ 0.0, 1e-9, 1e-12 }, Case{ 0.0, 1e9, 1e-12 },
         Case{ 1e8, 1e3, 1e-10 } })
  {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    TestFrame t = RandomFrame(rng, 1.0);
    t.Frame.Base = glm::dvec3{ c.Offset, -c.Offset, 0.5 * c.Offset } + c.Radius * t.Frame.Base;
    const txk::CylinderCover cover{ 1.0, 0.0, 1.0, 0.0, c.Radius };
    const auto m = MakeMapping(t.Frame, cover);
    for (int k = 0; k < 100; ++k)
    {
      const double theta = TwoPi * uni(rng), z = c.Radius * (2.0 * uni(rng) - 1.0);
      const glm::dvec3 p = t.Frame.Base +
        c.Radius * (std::cos(theta) * t.E1 + std::sin(theta) * t.E2) + z * t.W;
      glm::dvec3 gradU, gradV;
      const glm::dvec2 uv = m.Map(p, &gradU, &gradV);
      EXPECT_LE(PeriodicDistance(uv.x, theta / TwoPi, 1.0), c.Tolerance);
      EXPECT_NEAR(uv.y, z / c.Radius, c.Tolerance);
      EXPECT_NEAR(glm::length(gradU) * c.Radius, 1.0 / TwoPi, 1e-6);
      EXPECT_NEAR(glm::length(gradV) * c.Radius, 1.0, 1e-12);
    }
  }
}

TEST(CylinderMapping, AxisAndReferenceOfAnyLength)
{
  for (double length : { 1e-300, 1e-9, 1.0, 1e9, 1e300 })
  {
    const auto m = MakeMapping({ { 0, 0, 0 }, { 0, 0, length }, { length, 0, length } }, {});
    EXPECT_NEAR(glm::length(m.UnitAxis() - glm::dvec3(0, 0, 1)), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(m.UnitReference() - glm::dvec3(1, 0, 0)), 0.0, 1e-15);
    EXPECT_NEAR(m.Map({ 0, 1, 0 }).x, 0.25, 1e-15);
  }
}

TEST(CylinderMapping, RefusesBadFrames)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto errorOf = [](const txk::CylinderFrame& f, const txk::CylinderCover& c) {
    txk::FrameError error = txk::FrameError::None;
    EXPECT_FALSE(txk::CylinderMapping::Create(f, c, &error).has_value());
    // Refusal must never crash without the out-parameter either.
    EXPECT_FALSE(txk::CylinderMapping::Create(f, c).has_value());
    return error;
  };
  using E = txk::FrameError;
  EXPECT_EQ(errorOf({ { nan, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0 } }, {}), E::NotFinite);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 0, inf, 1 }, { 1, 0, 0 } }, {}), E::NotFinite);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 0, 0, 1 }, { 1, nan, 0 } }, {}), E::NotFinite);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 0, 0, 0 }, { 1, 0, 0 } }, {}), E::ZeroAxis);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 0 } }, {}), E::ReferenceAlongAxis);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, -5 } }, {}), E::ReferenceAlongAxis);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 } }, {}), E::ReferenceAlongAxis);
  const txk::CylinderFrame ok;
  EXPECT_EQ(errorOf(ok, { 0.0, 0, 1, 0, 1 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { -1.0, 0, 1, 0, 1 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { 1.0, 0, 0.0, 0, 1 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { 1.0, 0, 1, 0, 0.0 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { 1.0, 0, 1, 0, -2.0 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { 1.0, nan, 1, 0, 1 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { 1.0, 0, 1, inf, 1 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { 1.0, 0, 1, 0, 1e-320 }), E::HeightTooSmall);
  EXPECT_TRUE(txk::CylinderMapping::Create(ok, { 1.0, 0, 1e-20, 0, 1e-320 }).has_value()); // 1e300
  for (E e : { E::None, E::NotFinite, E::ZeroAxis, E::ReferenceAlongAxis, E::BadCover,
         E::HeightTooSmall })
  {
    EXPECT_FALSE(txk::Describe(e).empty());
  }
}

} // namespace
