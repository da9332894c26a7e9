#include "txk/SphereMapping.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{

constexpr double Pi = 3.1415926535897932384626433832795;
constexpr double TwoPi = 2.0 * Pi;

double PeriodicDistance(double a, double b, double period)
{
  const double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

struct TestFrame
{
  txk::SphereFrame Frame;
  glm::dvec3 W, E1, E2; // the test's own orthonormal frame, built independently
};

TestFrame RandomFrame(std::mt19937& rng, double originScale)
{
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  TestFrame t;
  for (;;)
  {
    t.Frame.Center = originScale * glm::dvec3{ uni(rng), uni(rng), uni(rng) };
    t.Frame.PolarAxis = 2.0 * glm::dvec3{ uni(rng), uni(rng), uni(rng) };
    t.Frame.Reference = 0.5 * glm::dvec3{ uni(rng), uni(rng), uni(rng) };
    const double axisLength = glm::length(t.Frame.PolarAxis);
    const double refLength = glm::length(t.Frame.Reference);
    if (axisLength < 0.1 || refLength < 0.05 ||
      glm::length(glm::cross(t.Frame.PolarAxis, t.Frame.Reference)) < 0.1 * axisLength * refLength)
    {
      continue;
    }
    t.W = t.Frame.PolarAxis / axisLength;
    const glm::dvec3 perp = t.Frame.Reference - glm::dot(t.Frame.Reference, t.W) * t.W;
    t.E1 = perp / glm::length(perp);
    t.E2 = glm::cross(t.W, t.E1);
    return t;
  }
}

glm::dvec3 PointAt(const TestFrame& t, double r, double theta, double phi)
{
  return t.Frame.Center +
    r * (std::cos(theta) * std::sin(phi) * t.E1 + std::sin(theta) * std::sin(phi) * t.E2 +
          std::cos(phi) * t.W);
}

txk::SphereMapping MakeMapping(const txk::SphereFrame& frame, const txk::SphereCover& cover)
{
  txk::FrameError error = txk::FrameError::BadCover;
  auto m = txk::SphereMapping::Create(frame, cover, &error);
  EXPECT_TRUE(m.has_value()) << txk::Describe(error);
  EXPECT_EQ(error, txk::FrameError::None);
  return *m;
}

TEST(SphereMapping, AxesMapToTheirLatitudeAndLongitude)
{
  const auto m = MakeMapping({}, {});
  EXPECT_EQ(m.Map({ 0, 0, 3 }), glm::dvec2(0.0, 0.0));
  EXPECT_EQ(m.Map({ 0, 0, -3 }), glm::dvec2(0.0, 1.0));
  EXPECT_NEAR(m.Map({ 3, 0, 0 }).y, 0.5, 1e-15);
  EXPECT_EQ(m.Map({ 3, 0, 0 }).x, 0.0);
  EXPECT_NEAR(m.Map({ 0, 3, 0 }).x, 0.25, 1e-15);
  EXPECT_NEAR(m.Map({ -3, 0, 0 }).x, 0.5, 1e-15);
  EXPECT_NEAR(m.Map({ 0, -3, 0 }).x, 0.75, 1e-15);
  EXPECT_NEAR(m.Map({ 1, 0, 1 }).y, 0.25, 1e-15);
}

// p = C + r (cos(theta) sin(phi) E1 + sin(theta) sin(phi) E2 + cos(phi) W) must map to the
// lecture's (u, v), including partial covers and theta0/phi0 offsets.
TEST(SphereMapping, MatchesTheLectureFormulaOnRandomFramesAndCovers)
{
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial)
  {
    const TestFrame t = RandomFrame(rng, 10.0);
    txk::SphereCover cover;
    if (trial % 2 == 1)
    {
      cover.A = 0.1 + 1.9 * uni(rng);
      cover.Theta0 = -20.0 + 40.0 * uni(rng);
      cover.B = -3.0 + 6.0 * uni(rng);
      cover.Phi0 = -1.0 + 4.0 * uni(rng);
    }
    const auto m = MakeMapping(t.Frame, cover);
    EXPECT_EQ(m.UPeriod(), cover.A);
    for (int k = 0; k < 50; ++k)
    {
      const double theta = TwoPi * uni(rng);
      const double phi = 1e-3 + (Pi - 2e-3) * uni(rng);
      const double r = 0.01 + 5.0 * uni(rng);
      const glm::dvec2 uv = m.Map(PointAt(t, r, theta, phi));
      double wrapped = std::fmod(theta - cover.Theta0, TwoPi);
      wrapped += wrapped < 0.0 ? TwoPi : 0.0;
      const double u = cover.A * wrapped / TwoPi;
      const double v = cover.B * (phi - cover.Phi0) / Pi;
      EXPECT_GE(uv.x, 0.0);
      EXPECT_LT(uv.x, cover.A);
      EXPECT_LE(PeriodicDistance(uv.x, u, cover.A), 1e-12) << uv.x << " vs " << u;
      EXPECT_NEAR(uv.y, v, 1e-12 * (1.0 + std::abs(v)));
    }
  }
}

// acos(z/r) would lose half the digits here; atan2 keeps phi to full relative precision.
TEST(SphereMapping, ColatitudeIsAccurateNearThePoles)
{
  const auto m = MakeMapping({}, {});
  for (double phi : { 1e-12, 1e-9, 1e-6 })
  {
    const double v = m.Map({ std::sin(phi), 0.0, std::cos(phi) }).y;
    EXPECT_NEAR(v * Pi / phi, 1.0, 1e-10);
    const double vSouth = m.Map({ std::sin(phi), 0.0, -std::cos(phi) }).y;
    EXPECT_NEAR((1.0 - vSouth) * Pi / phi, 1.0, 1e-3); // 1 - v cancels; still far better than acos
  }
}

TEST(SphereMapping, JacobianMatchesFiniteDifferences)
{
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial)
  {
    const TestFrame t = RandomFrame(rng, 5.0);
    const txk::SphereCover cover{ 0.3 + uni(rng), 6.0 * uni(rng), 0.5 + uni(rng), uni(rng) };
    const auto m = MakeMapping(t.Frame, cover);
    const double r = 0.2 + uni(rng), theta = TwoPi * uni(rng), phi = 0.1 + 2.9 * uni(rng);
    const glm::dvec3 p = PointAt(t, r, theta, phi);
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
      du -= cover.A * std::round(du / cover.A);
      EXPECT_NEAR(du / (2 * h), gradU[axis], 1e-6 * (1.0 + glm::length(gradU)));
      EXPECT_NEAR((plus.y - minus.y) / (2 * h), gradV[axis], 1e-6 * (1.0 + glm::length(gradV)));
    }
    // |du/dp| = A / (2 pi r sin(phi)), |dv/dp| = |B| / (pi r), and they are orthogonal.
    EXPECT_NEAR(glm::length(gradU) * TwoPi * r * std::sin(phi) / cover.A, 1.0, 1e-10);
    EXPECT_NEAR(glm::length(gradV) * Pi * r / std::abs(cover.B), 1.0, 1e-10);
    EXPECT_NEAR(glm::dot(gradU, gradV), 0.0, 1e-10 * glm::length(gradU) * glm::length(gradV));
  }
}

TEST(SphereMapping, PolesAndCentreGiveFiniteDocumentedValues)
{
  std::mt19937 rng(31);
  const TestFrame t = RandomFrame(rng, 3.0);
  const txk::SphereCover cover{ 0.5, 1.0, 2.0, 0.25 };
  const auto m = MakeMapping(t.Frame, cover);
  struct Case
  {
    glm::dvec3 P;
    double Phi;
  };
  for (const Case& c : { Case{ t.Frame.Center + 2.0 * t.W, 0.0 },
         Case{ t.Frame.Center - 0.5 * t.W, Pi }, Case{ t.Frame.Center, 0.0 } })
  {
    EXPECT_TRUE(m.IsAtPole(c.P));
    glm::dvec3 gradU{ 1.0 }, gradV{ 1.0 };
    const glm::dvec2 uv = m.Map(c.P, &gradU, &gradV);
    EXPECT_EQ(uv.x, 0.0);
    EXPECT_NEAR(uv.y, cover.B * (c.Phi - cover.Phi0) / Pi, 1e-12);
    EXPECT_EQ(gradU, glm::dvec3(0.0));
    EXPECT_EQ(gradV, glm::dvec3(0.0));
  }
  EXPECT_FALSE(m.IsAtPole(PointAt(t, 1.0, 0.3, 1e-6)));

  // A pole that went through float storage is off the axis by ~1e-7 relative; the raised
  // tolerance recognises it, the default one does not.
  auto coarse = m;
  const glm::dvec3 floatPole = t.Frame.Center + 1e-8 * t.E1 + t.W;
  EXPECT_FALSE(coarse.IsAtPole(floatPole));
  coarse.SetOnAxisTolerance(1e-6);
  EXPECT_TRUE(coarse.IsAtPole(floatPole));
  EXPECT_EQ(coarse.Map(floatPole).x, 0.0);
}

TEST(SphereMapping, ExtremeOffsetsAndRadii)
{
  struct Case
  {
    double Offset, Radius, Tolerance;
  };
  for (const Case& c : { Case{ 1e8, 1.0, 1e-7 }, Case{ 0.0, 1e-9, 1e-12 }, Case{ 0.0, 1e9, 1e-12 },
         Case{ 1e8, 1e3, 1e-10 } })
  {
    std::mt19937 rng(37);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    TestFrame t = RandomFrame(rng, 1.0);
    t.Frame.Center = glm::dvec3{ -c.Offset, c.Offset, 0.25 * c.Offset } + c.Radius * t.Frame.Center;
    const auto m = MakeMapping(t.Frame, {});
    for (int k = 0; k < 100; ++k)
    {
      const double theta = TwoPi * uni(rng), phi = 0.05 + 3.0 * uni(rng);
      glm::dvec3 gradU, gradV;
      const glm::dvec2 uv = m.Map(PointAt(t, c.Radius, theta, phi), &gradU, &gradV);
      EXPECT_LE(PeriodicDistance(uv.x, theta / TwoPi, 1.0), c.Tolerance);
      EXPECT_NEAR(uv.y, phi / Pi, c.Tolerance);
      EXPECT_NEAR(glm::length(gradV) * c.Radius * Pi, 1.0, 1e-6);
      EXPECT_NEAR(glm::length(gradU) * c.Radius * TwoPi * std::sin(phi), 1.0, 1e-6);
    }
    // The poles of a translated sphere are still recognised.
    EXPECT_TRUE(m.IsAtPole(t.Frame.Center + c.Radius * t.W));
    EXPECT_EQ(m.Map(t.Frame.Center - c.Radius * t.W).x, 0.0);
  }
}

TEST(SphereMapping, RefusesBadFrames)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto errorOf = [](const txk::SphereFrame& f, const txk::SphereCover& c) {
    txk::FrameError error = txk::FrameError::None;
    EXPECT_FALSE(txk::SphereMapping::Create(f, c, &error).has_value());
    EXPECT_FALSE(txk::SphereMapping::Create(f, c).has_value());
    return error;
  };
  using E = txk::FrameError;
  EXPECT_EQ(errorOf({ { 0, inf, 0 }, { 0, 0, 1 }, { 1, 0, 0 } }, {}), E::NotFinite);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { nan, 0, 1 }, { 1, 0, 0 } }, {}), E::NotFinite);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 0, 0, 0 }, { 1, 0, 0 } }, {}), E::ZeroAxis);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 0, 1, 0 }, { 0, 3, 0 } }, {}), E::ReferenceAlongAxis);
  EXPECT_EQ(errorOf({ { 0, 0, 0 }, { 0, 1, 0 }, { 0, 0, 0 } }, {}), E::ReferenceAlongAxis);
  const txk::SphereFrame ok;
  EXPECT_EQ(errorOf(ok, { 0.0, 0, 1, 0 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { 1.0, 0, 0.0, 0 }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { 1.0, 0, 1, nan }), E::BadCover);
  EXPECT_EQ(errorOf(ok, { inf, 0, 1, 0 }), E::BadCover);
}

} // namespace
