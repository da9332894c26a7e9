#include "txk/PlaneMapping.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{

txk::PlaneMapping MakeMapping(const glm::dvec3& o, const glm::dvec3& i, const glm::dvec3& j)
{
  txk::PlaneFrameError error = txk::PlaneFrameError::None;
  auto m = txk::PlaneMapping::Create(o, i, j, &error);
  EXPECT_TRUE(m.has_value()) << txk::Describe(error);
  EXPECT_EQ(error, txk::PlaneFrameError::None);
  return *m;
}

TEST(PlaneMapping, IdentityFrameGivesXY)
{
  const auto m = MakeMapping({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 });
  const glm::dvec2 st = m.Map({ 0.25, -3.5, 7.0 });
  EXPECT_EQ(st.x, 0.25);
  EXPECT_EQ(st.y, -3.5);
}

// The lecture's parameterization: p = O + s·i + t·j must map back to (s, t),
// for axes that are neither orthogonal nor unit length.
TEST(PlaneMapping, InvertsTheLectureFormulaForSkewAxes)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-10.0, 10.0);
  for (int trial = 0; trial < 200; ++trial)
  {
    const glm::dvec3 o{ uni(rng), uni(rng), uni(rng) };
    const glm::dvec3 i{ uni(rng), uni(rng), uni(rng) };
    const glm::dvec3 j{ uni(rng), uni(rng), uni(rng) };
    txk::PlaneFrameError error;
    auto m = txk::PlaneMapping::Create(o, i, j, &error);
    ASSERT_TRUE(m.has_value());
    const glm::dvec3 n = glm::cross(i, j);
    for (int k = 0; k < 20; ++k)
    {
      const double s = uni(rng), t = uni(rng), w = uni(rng);
      const glm::dvec3 p = o + s * i + t * j;
      const glm::dvec2 st = m->Map(p);
      const double scale = 1e-12 * (1.0 + std::abs(s) + std::abs(t)) * glm::length(i) *
        glm::length(j) / glm::length(n) * 10.0;
      EXPECT_NEAR(st.x, s, scale);
      EXPECT_NEAR(st.y, t, scale);
      // Points off the plane project along the normal.
      const glm::dvec2 off = m->Map(p + w * n);
      EXPECT_NEAR(off.x, s, scale * (1.0 + std::abs(w) * glm::length(n)));
      EXPECT_NEAR(off.y, t, scale * (1.0 + std::abs(w) * glm::length(n)));
      // And Position is the exact inverse on the plane.
      const glm::dvec3 back = m->Position(st);
      EXPECT_NEAR(glm::length(back - p), 0.0, 1e-9 * (1.0 + glm::length(p)));
    }
  }
}

TEST(PlaneMapping, GradientsAreTheJacobian)
{
  const glm::dvec3 o{ 1, 2, 3 }, i{ 2, 0.5, 0 }, j{ 0.3, 1, 0.2 };
  const auto m = MakeMapping(o, i, j);
  // Map is linear, so a central difference with any step is exact up to rounding.
  const glm::dvec3 p{ 0.7, -1.1, 4.0 };
  const double h = 1e-3;
  for (int axis = 0; axis < 3; ++axis)
  {
    glm::dvec3 e{ 0.0 };
    e[axis] = h;
    const glm::dvec2 d = (m.Map(p + e) - m.Map(p - e)) / (2.0 * h);
    EXPECT_NEAR(d.x, m.GradientS()[axis], 1e-12);
    EXPECT_NEAR(d.y, m.GradientT()[axis], 1e-12);
  }
  EXPECT_NEAR(glm::dot(m.GradientS(), i), 1.0, 1e-15);
  EXPECT_NEAR(glm::dot(m.GradientS(), j), 0.0, 1e-15);
  EXPECT_NEAR(glm::dot(m.GradientT(), i), 0.0, 1e-15);
  EXPECT_NEAR(glm::dot(m.GradientT(), j), 1.0, 1e-15);
}

// Far from the world origin the mapping subtracts O first, so nothing is lost
// when the plane travels with the points.
TEST(PlaneMapping, KeepsPrecisionFarFromTheOrigin)
{
  const glm::dvec3 o{ 1e8, -1e8, 1e8 };
  const auto m = MakeMapping(o, { 1, 0, 0 }, { 0.5, 1, 0 });
  const glm::dvec2 st = m.Map(o + 0.125 * glm::dvec3{ 1, 0, 0 } + 0.375 * glm::dvec3{ 0.5, 1, 0 });
  EXPECT_NEAR(st.x, 0.125, 1e-8);
  EXPECT_NEAR(st.y, 0.375, 1e-8);
}

TEST(PlaneMapping, TinyAndHugeAxesAreNotColinear)
{
  EXPECT_TRUE(txk::PlaneMapping::Create({ 0, 0, 0 }, { 1e-9, 0, 0 }, { 0, 1e-9, 0 }).has_value());
  EXPECT_TRUE(txk::PlaneMapping::Create({ 0, 0, 0 }, { 1e9, 0, 0 }, { 0, 1e9, 0 }).has_value());
  const auto m = MakeMapping({ 0, 0, 0 }, { 1e-9, 0, 0 }, { 0, 1e-9, 0 });
  EXPECT_NEAR(m.Map({ 3e-9, 2e-9, 0 }).x, 3.0, 1e-12);
}

// Axes of 1e-301 to 1e301, and of two different sizes: |i|², |i x j|² and their products
// overflow or vanish there, so each axis is scaled by a power of two first (exact). Before,
// 1e-90 axes were refused as colinear and 1e120 ones mapped every point to infinity.
TEST(PlaneMapping, AxesOfAnyLengthInvertTheFormula)
{
  const glm::dvec3 i{ 1.0, 0.25, -0.5 }, j{ 0.5, 1.0, 0.75 }, o{ 0.125, -3.0, 2.0 };
  const glm::dvec3 n = glm::normalize(glm::cross(i, j));
  auto scaled = [](const glm::dvec3& v, int e) {
    return glm::dvec3(std::ldexp(v.x, e), std::ldexp(v.y, e), std::ldexp(v.z, e));
  };
  for (const int ei : { -1000, -700, -300, 0, 300, 700, 1000 })
  {
    for (const int ej : { -1000, -300, 0, 300, 1000 })
    {
      const glm::dvec3 bigI = std::ldexp(1.0, ei) * i, bigJ = std::ldexp(1.0, ej) * j;
      const auto m = MakeMapping(o, bigI, bigJ);
      // The dual basis, whatever the two lengths: ds/dp . i = 1, ds/dp . j = 0, and so on.
      const glm::dvec3 gs = m.GradientS(), gt = m.GradientT();
      EXPECT_NEAR(glm::dot(gs, bigI), 1.0, 1e-14) << ei << " " << ej;
      EXPECT_NEAR(glm::dot(gt, bigJ), 1.0, 1e-14) << ei << " " << ej;
      // ds/dp has the size of 1/|i|: the products with j taken at unit size.
      EXPECT_NEAR(glm::dot(scaled(gs, ei), j), 0.0, 1e-14) << ei << " " << ej;
      EXPECT_NEAR(glm::dot(scaled(gt, ej), i), 0.0, 1e-14) << ei << " " << ej;
      EXPECT_NEAR(glm::length(m.Normal() - n), 0.0, 1e-15) << ei << " " << ej;
      if (ei == ej)
      {
        // Axes of one size, the origin and points with them: the lecture's formula inverted.
        const glm::dvec3 origin = std::ldexp(1.0, ei) * o;
        const auto same = MakeMapping(origin, bigI, bigJ);
        const glm::dvec2 st = same.Map(origin + 0.375 * bigI - 1.25 * bigJ);
        EXPECT_NEAR(st.x, 0.375, 1e-14) << ei;
        EXPECT_NEAR(st.y, -1.25, 1e-14) << ei;
      }
    }
  }
  // Between, the same bits as without the scaling: powers of two commute with rounding.
  const auto unit = MakeMapping(o, i, j);
  const double k = std::ldexp(1.0, 200);
  const auto big = MakeMapping(k * o, k * i, k * j);
  const glm::dvec3 p{ 0.3, 0.7, -0.2 };
  EXPECT_EQ(big.Map(k * p).x, unit.Map(p).x);
  EXPECT_EQ(big.Map(k * p).y, unit.Map(p).y);
}

TEST(PlaneMapping, RefusesColinearAxes)
{
  txk::PlaneFrameError error = txk::PlaneFrameError::None;
  EXPECT_FALSE(txk::PlaneMapping::Create({ 0, 0, 0 }, { 1, 2, 3 }, { -2, -4, -6 }, &error));
  EXPECT_EQ(error, txk::PlaneFrameError::ColinearAxes);
  EXPECT_FALSE(txk::PlaneMapping::Create({ 0, 0, 0 }, { 1, 0, 0 }, { 1, 1e-14, 0 }, &error));
  EXPECT_EQ(error, txk::PlaneFrameError::ColinearAxes);
  EXPECT_NE(txk::Describe(error).find("colinear"), std::string::npos);
}

TEST(PlaneMapping, RefusesZeroAndNonFiniteFrames)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  txk::PlaneFrameError error = txk::PlaneFrameError::None;
  EXPECT_FALSE(txk::PlaneMapping::Create({ 0, 0, 0 }, { 0, 0, 0 }, { 0, 1, 0 }, &error));
  EXPECT_EQ(error, txk::PlaneFrameError::ZeroAxis);
  EXPECT_FALSE(txk::PlaneMapping::Create({ nan, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, &error));
  EXPECT_EQ(error, txk::PlaneFrameError::NotFinite);
  EXPECT_FALSE(txk::PlaneMapping::Create({ 0, 0, 0 }, { 1, inf, 0 }, { 0, 1, 0 }, &error));
  EXPECT_EQ(error, txk::PlaneFrameError::NotFinite);
}

} // namespace
