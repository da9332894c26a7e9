// RectangleExtents, the smallest rectangle around a chart (an internal piece of the packer).
#include "AtlasInternal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

// The smallest area of a rectangle with a side along one of the convex polygon's edges (the
// smallest of all has one: Freeman and Shapira), trying every edge against every point.
double SmallestRectangleArea(const std::vector<double>& polygon)
{
  const std::size_t n = polygon.size() / 2;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < n; ++e)
  {
    const std::size_t f = (e + 1) % n;
    const double dx = polygon[2 * f] - polygon[2 * e], dy = polygon[2 * f + 1] - polygon[2 * e + 1];
    const double length = std::hypot(dx, dy);
    const double c = dx / length, s = dy / length;
    txk::atlas::PlaneBox box;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double x = polygon[2 * i], y = polygon[2 * i + 1];
      box.Add(c * x + s * y, -s * x + c * y);
    }
    best = std::min(best, box.Width() * box.Height());
  }
  return best;
}

// Convex outlines of up to 5,000 points (ellipses and rounded rectangles, turned at random, with
// points inside them too): the rectangle found is the smallest one, to rounding. Trying every
// k-th edge of hulls over 256 points (as before rotating calipers) missed it by 1.3e-5 of its
// area on the 5,000-point ellipse.
TEST(AtlasRectangle, SmallestRectangleOfLongHulls)
{
  std::mt19937_64 random(20261225);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const int n : { 7, 100, 1000, 5000 })
  {
    for (const bool rounded : { false, true })
    {
      SCOPED_TRACE(testing::Message() << n << (rounded ? " rounded rectangle" : " ellipse"));
      const double turn = 2.0 * Pi * unit(random);
      std::vector<double> outline;
      for (int k = 0; k < n; ++k)
      {
        const double t = 2.0 * Pi * k / n;
        // A superellipse of exponent 4 is a rounded rectangle, still strictly convex.
        const double c = std::cos(t), s = std::sin(t);
        const double x = rounded ? std::copysign(std::sqrt(std::abs(c)), c) : c;
        const double y = 0.3 * (rounded ? std::copysign(std::sqrt(std::abs(s)), s) : s);
        outline.push_back(std::cos(turn) * x - std::sin(turn) * y + 5.0);
        outline.push_back(std::sin(turn) * x + std::cos(turn) * y - 2.0);
      }
      txk::atlas::FlatChart chart;
      chart.UV = outline;
      for (int k = 0; k < n / 2; ++k)
      {
        const double a = 0.5 * unit(random), b = 0.5 * unit(random);
        const std::size_t i = static_cast<std::size_t>(k) % static_cast<std::size_t>(n);
        chart.UV.push_back(5.0 + a * (outline[2 * i] - 5.0));
        chart.UV.push_back(-2.0 + b * (outline[2 * i + 1] + 2.0));
      }
      const std::array<double, 2> sides = txk::atlas::RectangleExtents(chart);
      const double smallest = SmallestRectangleArea(outline);
      EXPECT_NEAR(sides[0] * sides[1], smallest, 1e-12 * smallest);
    }
  }
}

// Degenerate charts: all points on a line give a rectangle of no area along it; one point none.
TEST(AtlasRectangle, DegenerateCharts)
{
  txk::atlas::FlatChart line;
  line.UV = { 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0 };
  const std::array<double, 2> sides = txk::atlas::RectangleExtents(line);
  EXPECT_NEAR(std::max(sides[0], sides[1]), 3.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::min(sides[0], sides[1]), 0.0, 1e-12);
  txk::atlas::FlatChart point;
  point.UV = { 1.0, 2.0, 1.0, 2.0, 1.0, 2.0 };
  const std::array<double, 2> none = txk::atlas::RectangleExtents(point);
  EXPECT_EQ(none[0], 0.0);
  EXPECT_EQ(none[1], 0.0);
}

} // namespace
