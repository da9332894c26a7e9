// TriangulatePolygon: every triangulation is checked for what makes it one of the polygon (not
// for the particular triangles): n - 2 triangles turning like the polygon, every polygon edge in
// one triangle with its direction, every other edge in two with opposite directions, and the
// areas adding up to the polygon's. For a simple polygon these mean the triangles tile it.
#include "txk/PolygonTriangulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace
{

using Points = std::vector<std::array<double, 3>>;

std::array<double, 3> Sub(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

std::array<double, 3> Cross(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double Dot(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Twice the vector area of the polygon about its first point.
std::array<double, 3> VectorArea(const Points& p)
{
  std::array<double, 3> sum{ 0.0, 0.0, 0.0 };
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
  {
    const auto c = Cross(Sub(p[i], p[0]), Sub(p[i + 1], p[0]));
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += c[k];
    }
  }
  return sum;
}

std::vector<long long> Triangulate(const Points& p)
{
  std::vector<long long> triangles;
  EXPECT_TRUE(txk::TriangulatePolygon(p[0].data(), p.size(), triangles)) << p.size() << " points";
  return triangles;
}

// The checks of the file comment, for a polygon without repeated points. They are made on the
// points moved to the origin and scaled to about 1, so that extreme sizes do not overflow.
void ExpectTiles(const Points& points, const std::vector<long long>& triangles)
{
  const std::size_t n = points.size();
  double largest = 0.0;
  for (const auto& q : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      largest = std::max(largest, std::abs(q[k] - points[0][k]));
    }
  }
  Points p;
  for (const auto& q : points)
  {
    p.push_back({ (q[0] - points[0][0]) / largest, (q[1] - points[0][1]) / largest,
      (q[2] - points[0][2]) / largest });
  }
  ASSERT_EQ(triangles.size(), 3 * (n - 2));
  const auto normal = VectorArea(p);
  const double twiceArea = std::sqrt(Dot(normal, normal));
  std::map<std::pair<long long, long long>, int> edges; // directed edge -> uses
  double sum = 0.0;
  int wrongTurns = 0;
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_GE(triangles[t + k], 0);
      ASSERT_LT(triangles[t + k], static_cast<long long>(n));
      ++edges[{ triangles[t + k], triangles[t + (k + 1) % 3] }];
    }
    const auto& a = p[triangles[t]];
    const double turn =
      Dot(Cross(Sub(p[triangles[t + 1]], a), Sub(p[triangles[t + 2]], a)), normal) / twiceArea;
    wrongTurns += turn > 0.0 ? 0 : 1;
    sum += turn;
  }
  EXPECT_EQ(wrongTurns, 0);
  EXPECT_NEAR(sum, twiceArea, 1e-9 * twiceArea);
  int badEdges = 0;
  for (const auto& [edge, uses] : edges)
  {
    const long long a = edge.first, b = edge.second;
    const bool polygonEdge = b == (a + 1) % static_cast<long long>(n);
    const auto reverse = edges.find({ b, a });
    const int reverseUses = reverse == edges.end() ? 0 : reverse->second;
    badEdges += uses == 1 && reverseUses == (polygonEdge ? 0 : 1) ? 0 : 1;
  }
  EXPECT_EQ(badEdges, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    EXPECT_EQ(edges.count({ static_cast<long long>(i), static_cast<long long>((i + 1) % n) }), 1u)
      << "polygon edge " << i;
  }
}

Points RegularPolygon(std::size_t n, double radius = 1.0)
{
  Points p(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double t = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    p[i] = { radius * std::cos(t), radius * std::sin(t), 0.0 };
  }
  return p;
}

// A comb with `teeth` teeth up and as many down, offset by half a tooth: every notch is a
// merge (top side) or a split (bottom side) vertex, and its tips share their y.
Points DoubleComb(int teeth)
{
  Points p;
  for (int i = 0; i < teeth; ++i) // bottom side, left to right
  {
    p.push_back({ 2.0 * i, -1.0, 0.0 });
    p.push_back({ 2.0 * i + 0.5, -3.0, 0.0 });
    p.push_back({ 2.0 * i + 1.0, -1.0, 0.0 });
  }
  for (int i = teeth - 1; i >= 0; --i) // top side, right to left
  {
    p.push_back({ 2.0 * i + 2.0, 1.0, 0.0 });
    p.push_back({ 2.0 * i + 1.5, 3.0, 0.0 });
    p.push_back({ 2.0 * i + 1.0, 1.0, 0.0 });
  }
  return p;
}

// A two-armed spiral band of `turns` turns: nearly every ear is a thin sliver.
Points Spiral(int pointsPerTurn, int turns)
{
  Points outer, inner;
  const int n = pointsPerTurn * turns;
  for (int i = 0; i <= n; ++i)
  {
    const double t = 2.0 * M_PI * i / pointsPerTurn;
    // The arms are 3 apart, and a turn is 2 pi apart: the band never touches itself.
    const double r = 1.0 + t;
    inner.push_back({ r * std::cos(t), r * std::sin(t), 0.0 });
    outer.push_back({ (r + 3.0) * std::cos(t), (r + 3.0) * std::sin(t), 0.0 });
  }
  Points p = inner; // out along the inner arm, back in along the outer one
  p.insert(p.end(), outer.rbegin(), outer.rend());
  return p;
}

// An orthogonal polygon: a strip whose top and bottom follow random integer steps, so that
// most edges are horizontal or vertical and many vertices share a y or an x.
Points Staircase(int columns, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> height(1, 6);
  Points p;
  for (int i = 0; i < columns; ++i) // bottom, left to right
  {
    const double y = -height(random);
    p.push_back({ double(i), y, 0.0 });
    p.push_back({ double(i + 1), y, 0.0 });
  }
  for (int i = columns; i > 0; --i) // top, right to left
  {
    const double y = height(random);
    p.push_back({ double(i), y, 0.0 });
    p.push_back({ double(i - 1), y, 0.0 });
  }
  // Columns of equal height leave collinear points: kept, as VTK meshes have them too; equal
  // steps leave repeated points, which are not part of this test.
  Points distinct;
  for (const auto& q : p)
  {
    if (distinct.empty() || q != distinct.back())
    {
      distinct.push_back(q);
    }
  }
  if (distinct.back() == distinct.front())
  {
    distinct.pop_back();
  }
  return distinct;
}

Points Transformed(Points p, double scale, const std::array<double, 3>& offset)
{
  // A tilted plane: rotated about x by 0.7 rad and about z by 0.3 rad.
  const double c1 = std::cos(0.7), s1 = std::sin(0.7), c2 = std::cos(0.3), s2 = std::sin(0.3);
  for (auto& q : p)
  {
    const double y = c1 * q[1] - s1 * q[2], z = s1 * q[1] + c1 * q[2];
    const double x = c2 * q[0] - s2 * y, y2 = s2 * q[0] + c2 * y;
    q = { x * scale + offset[0], y2 * scale + offset[1], z * scale + offset[2] };
  }
  return p;
}

// The sum of the triangles' perimeters over the polygon's: about log2(n) for triangles fat at
// every scale, about n / pi for a fan or a zigzag across a disc.
double PerimeterRatio(const Points& p, const std::vector<long long>& triangles)
{
  auto distance = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const auto d = Sub(a, b);
    return std::sqrt(Dot(d, d));
  };
  double polygon = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    polygon += distance(p[i], p[(i + 1) % p.size()]);
  }
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum += distance(p[triangles[t + k]], p[triangles[t + (k + 1) % 3]]);
    }
  }
  return sum / polygon;
}

// Whether a polygon in the z = 0 plane is simple, exactly (the points are on a 1/8 grid or
// given): no two sides meet but neighbours at their shared point, and no side folds back onto
// its neighbour. O(n^2), for the small random polygons.
bool IsSimple(Points p)
{
  Points q;
  for (const auto& x : p)
  {
    if (q.empty() || q.back() != x)
    {
      q.push_back(x);
    }
  }
  while (q.size() > 1 && q.back() == q.front())
  {
    q.pop_back();
  }
  const std::size_t m = q.size();
  if (m < 3)
  {
    return false;
  }
  auto orient = [](const std::array<double, 3>& a, const std::array<double, 3>& b,
                  const std::array<double, 3>& c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  };
  auto within = [](const std::array<double, 3>& a, const std::array<double, 3>& b,
                  const std::array<double, 3>& c) { // c in the box of a, b
    return std::min(a[0], b[0]) <= c[0] && c[0] <= std::max(a[0], b[0]) &&
      std::min(a[1], b[1]) <= c[1] && c[1] <= std::max(a[1], b[1]);
  };
  for (std::size_t i = 0; i < m; ++i)
  {
    const auto &a = q[i], &b = q[(i + 1) % m], &c = q[(i + 2) % m];
    const double back = (a[0] - b[0]) * (c[0] - b[0]) + (a[1] - b[1]) * (c[1] - b[1]);
    if (orient(a, b, c) == 0.0 && back > 0.0)
    {
      return false; // folds back along itself
    }
    for (std::size_t j = i + 2; j < m; ++j)
    {
      if (i == 0 && j == m - 1)
      {
        continue; // neighbours across the closing side
      }
      const auto &d = q[j], &e = q[(j + 1) % m];
      const double o1 = orient(a, b, d), o2 = orient(a, b, e), o3 = orient(d, e, a),
                   o4 = orient(d, e, b);
      if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
      {
        return false;
      }
      if ((o1 == 0 && within(a, b, d)) || (o2 == 0 && within(a, b, e)) ||
        (o3 == 0 && within(d, e, a)) || (o4 == 0 && within(d, e, b)))
      {
        return false;
      }
    }
  }
  return true;
}

} // namespace

TEST(PolygonTriangulation, ConvexPolygonsOfAnySize)
{
  for (const std::size_t n : { 3u, 4u, 5u, 7u, 100u, 40000u, 200000u })
  {
    const Points p = RegularPolygon(n);
    const std::vector<long long> triangles = Triangulate(p);
    ExpectTiles(p, triangles);
    EXPECT_LT(PerimeterRatio(p, triangles), 2.0 * std::log2(double(n)) + 2.0) << n;
  }
}

// A disc's outline in float coordinates (as vtkRegularPolygonSource makes it): at 200,000
// points the rounding (about 3e-8 there) bends consecutive sides by up to about 2e-3 rad,
// against 3e-5 rad of the circle, so that 37 % of the points turn the wrong way (15 % at
// 40,000).
TEST(PolygonTriangulation, FloatRoundedDiscsGetLocalTriangles)
{
  for (const std::size_t n : { 1000u, 40000u, 200000u })
  {
    Points p = RegularPolygon(n, 0.5);
    std::size_t reflex = 0;
    for (auto& q : p)
    {
      q = { double(float(q[0])), double(float(q[1])), 0.0 };
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const auto& a = p[(i + n - 1) % n];
      const auto& c = p[(i + 1) % n];
      reflex += Cross(Sub(p[i], a), Sub(c, p[i]))[2] < 0.0 ? 1 : 0;
    }
    const std::vector<long long> triangles = Triangulate(p);
    ExpectTiles(p, triangles);
    EXPECT_LT(PerimeterRatio(p, triangles), 2.0 * std::log2(double(n)))
      << n << " points, " << reflex << " turning the wrong way";
    if (n == 200000u)
    {
      EXPECT_GT(reflex, n / 10); // the case this test is about
    }
  }
}

// Points along straight sides make flat ears: none may be taken.
TEST(PolygonTriangulation, PointsAlongStraightSidesMakeNoFlatTriangle)
{
  for (const int perSide : { 1, 2, 50, 1000 })
  {
    for (const int sides : { 3, 4 })
    {
      const Points corners = RegularPolygon(static_cast<std::size_t>(sides));
      Points p;
      for (int s = 0; s < sides; ++s)
      {
        const auto& a = corners[s];
        const auto& b = corners[(s + 1) % sides];
        for (int k = 0; k < perSide; ++k)
        {
          const double t = double(k) / perSide;
          p.push_back({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), 0.0 });
        }
      }
      ExpectTiles(p, Triangulate(p)); // a flat triangle's turn is 0 or rounding: not > 0
      const Points far = Transformed(p, 1.0, { 5e5, 4e6, 100.0 });
      ExpectTiles(far, Triangulate(far));
    }
  }
}

TEST(PolygonTriangulation, SplitAndMergeVerticesWithSharedHeights)
{
  for (const int teeth : { 1, 2, 10, 500 })
  {
    const Points p = DoubleComb(teeth);
    ExpectTiles(p, Triangulate(p));
  }
}

TEST(PolygonTriangulation, SpiralBands)
{
  for (const int turns : { 1, 3, 10 })
  {
    const Points p = Spiral(200, turns);
    ExpectTiles(p, Triangulate(p));
  }
}

TEST(PolygonTriangulation, OrthogonalPolygonsWithCollinearPoints)
{
  for (unsigned seed = 1; seed <= 50; ++seed)
  {
    const Points p = Staircase(3 + static_cast<int>(seed) * 7, seed);
    ExpectTiles(p, Triangulate(p));
  }
}

TEST(PolygonTriangulation, StarShapedPolygons)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial)
  {
    const int n = 3 + static_cast<int>(unit(random) * 300);
    std::vector<double> angles(n);
    for (double& a : angles)
    {
      a = 2.0 * M_PI * unit(random);
    }
    std::sort(angles.begin(), angles.end());
    Points p;
    for (const double a : angles)
    {
      const double r = 0.05 + unit(random);
      p.push_back({ r * std::cos(a), r * std::sin(a), 0.0 });
    }
    if (std::abs(VectorArea(p)[2]) < 1e-12)
    {
      continue;
    }
    ExpectTiles(p, Triangulate(p));
  }
}

TEST(PolygonTriangulation, ClockwiseTiltedFarAndAtExtremeScales)
{
  Points clockwise = DoubleComb(20);
  std::reverse(clockwise.begin(), clockwise.end());
  for (const double scale : { 1.0, 1e-200, 1e200 })
  {
    for (const std::array<double, 3>& offset :
      { std::array<double, 3>{ 0.0, 0.0, 0.0 },
        std::array<double, 3>{ 5e5 * scale, 4e6 * scale, 100.0 * scale } })
    {
      for (const Points& shape : { clockwise, Spiral(100, 3), RegularPolygon(1000) })
      {
        const Points p = Transformed(shape, scale, offset);
        ExpectTiles(p, Triangulate(p));
      }
    }
  }
}

TEST(PolygonTriangulation, RepeatedPointsAreSkipped)
{
  Points p = RegularPolygon(6);
  Points repeated;
  for (const auto& q : p)
  {
    repeated.push_back(q);
    repeated.push_back(q);
  }
  repeated.push_back(p[0]);
  const std::vector<long long> triangles = Triangulate(repeated);
  ASSERT_EQ(triangles.size(), 3u * 4u);
  // The triangles of the hexagon, whichever copy of a point they name.
  std::vector<long long> hexagon;
  for (const long long i : triangles)
  {
    ASSERT_LT(i, static_cast<long long>(repeated.size()));
    hexagon.push_back(i / 2 % 6);
  }
  ExpectTiles(p, hexagon);
}

TEST(PolygonTriangulation, PolygonsWithoutATilingFailAndAppendNothing)
{
  const std::vector<long long> before{ 7, 8, 9 };
  auto fails = [&before](const Points& p) {
    std::vector<long long> triangles = before;
    const bool ok = txk::TriangulatePolygon(p.empty() ? nullptr : p[0].data(), p.size(), triangles);
    EXPECT_EQ(triangles, before);
    return !ok;
  };
  EXPECT_TRUE(fails({}));
  EXPECT_TRUE(fails({ { 0, 0, 0 }, { 1, 0, 0 } }));
  EXPECT_TRUE(fails({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } }));      // colinear
  EXPECT_TRUE(fails({ { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 } }));                   // one point
  EXPECT_TRUE(fails({ { 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));      // a bow tie
  EXPECT_TRUE(fails({ { 0, 0, 0 }, { 1, 0, 0 }, { NAN, 1, 0 }, { 0, 1, 0 } }));    // NaN
  EXPECT_TRUE(fails({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, INFINITY, 0 }, { 0, 1, 0 } })); // infinite
  // A figure eight with one lobe larger: its area is positive, but no triangles tile it.
  EXPECT_TRUE(
    fails({ { 0, 0, 0 }, { 2, 2, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { -3, 3, 0 }, { -3, -1, 0 } }));
  // A pentagram: its points wind twice around its centre.
  Points star;
  for (int i = 0; i < 5; ++i)
  {
    const double t = 2.0 * M_PI * (2 * i) / 5.0;
    star.push_back({ std::cos(t), std::sin(t), 0.0 });
  }
  EXPECT_TRUE(fails(star));
}

// Random polygons: points anywhere (most cross themselves), points on a 4 x 4 grid (repeated
// and colinear points too), and star-shaped ones snapped to a 1/8 grid (many colinear points,
// some touching or crossing). Each call ends (the sanitizer build runs this too); a result has
// n - 2 triangles (n without consecutive repeats) of valid indices, all turning like the
// polygon; and every snapped star that is simple (checked exactly) gets one.
TEST(PolygonTriangulation, RandomPolygonsEndWithTrianglesTurningRightOrFail)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int tiled = 0, failed = 0, simples = 0;
  for (int trial = 0; trial < 600; ++trial)
  {
    const int n = 3 + static_cast<int>(unit(random) * 150);
    const int kind = trial % 3;
    Points p;
    std::vector<double> angles(n);
    for (double& a : angles)
    {
      a = 2.0 * M_PI * unit(random);
    }
    std::sort(angles.begin(), angles.end());
    for (int i = 0; i < n; ++i)
    {
      const double x = unit(random), y = unit(random);
      if (kind == 0)
      {
        p.push_back({ x, y, 0.1 * x * y });
      }
      else if (kind == 1)
      {
        p.push_back({ std::floor(4 * x), std::floor(4 * y), 0.0 });
      }
      else
      {
        const double r = 1.0 + 3.0 * x;
        p.push_back({ std::round(8 * r * std::cos(angles[i])) / 8,
          std::round(8 * r * std::sin(angles[i])) / 8, 0.0 });
      }
    }
    if (p[0] == p.back() && p.size() > 3)
    {
      p.pop_back(); // the repeat of the first point is skipped too: keep the count below simple
    }
    std::vector<long long> triangles;
    const bool simple = kind == 2 && IsSimple(p);
    simples += simple ? 1 : 0;
    if (!txk::TriangulatePolygon(p[0].data(), p.size(), triangles))
    {
      EXPECT_TRUE(triangles.empty());
      EXPECT_FALSE(simple) << "trial " << trial << ": a simple polygon of " << p.size()
                           << " points";
      ++failed;
      continue;
    }
    ++tiled;
    std::size_t distinct = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      distinct += p[i] != p[(i + 1) % p.size()] ? 1 : 0;
    }
    EXPECT_EQ(triangles.size(), 3 * (distinct - 2)) << "trial " << trial;
    const auto normal = VectorArea(p);
    for (std::size_t t = 0; t < triangles.size(); t += 3)
    {
      for (int k = 0; k < 3; ++k)
      {
        ASSERT_GE(triangles[t + k], 0);
        ASSERT_LT(triangles[t + k], static_cast<long long>(p.size()));
      }
      const auto& a = p[triangles[t]];
      EXPECT_GT(Dot(Cross(Sub(p[triangles[t + 1]], a), Sub(p[triangles[t + 2]], a)), normal), 0.0)
        << "trial " << trial;
    }
  }
  EXPECT_GT(failed, 100);
  EXPECT_GT(simples, 50); // the snapped stars that stay simple: each must tile
  RecordProperty("tiled", tiled);
  RecordProperty("simple", simples);
  RecordProperty("failed", failed);
}

// QuadDiagonal: the diagonal inside the quad, and of two inside, the fatter split.
TEST(QuadDiagonal, ConvexQuadsSplitAlongTheFatterDiagonal)
{
  auto diagonal = [](const Points& p) { return txk::QuadDiagonal(p[0].data()); };
  // A parallelogram: 1-3 is the shorter diagonal; from another start point it is 0-2.
  const Points slanted{ { 0, 0, 0 }, { 3, 0, 0 }, { 4, 1, 0 }, { 1, 1, 0 } };
  EXPECT_EQ(diagonal(slanted), 1);
  EXPECT_EQ(diagonal({ slanted[1], slanted[2], slanted[3], slanted[0] }), 0);
  // Clockwise (seen from +z): the same diagonal, 0-2 in the reversed order.
  EXPECT_EQ(diagonal({ slanted[3], slanted[2], slanted[1], slanted[0] }), 0);
  // A square: either; the first.
  EXPECT_EQ(diagonal({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }), 0);
  // Far from the origin, tiny and huge, tilted out of every coordinate plane.
  for (const double scale : { 1e-200, 1e-3, 1.0, 1e200 })
  {
    for (const double offset : { 0.0, 1e7 * std::min(1.0, scale) })
    {
      Points p;
      for (const auto& q : slanted)
      {
        const double x = q[0] * scale + offset, y = q[1] * scale + offset;
        p.push_back({ x, 0.6 * y + offset, 0.8 * y - 0.3 * x + offset });
      }
      EXPECT_EQ(diagonal(p), 1) << scale << " " << offset;
    }
  }
}

TEST(QuadDiagonal, ConcaveQuadsSplitAtTheirReflexPoint)
{
  // An arrowhead with its reflex point at 3: 0-2, the shorter diagonal, lies outside it.
  const Points arrow{ { 0, 0, 0 }, { 3, 1, 0 }, { 0, 2, 0 }, { 1, 1, 0 } };
  EXPECT_EQ(txk::QuadDiagonal(arrow[0].data()), 1);
  const Points turned{ arrow[3], arrow[0], arrow[1], arrow[2] }; // reflex point first
  EXPECT_EQ(txk::QuadDiagonal(turned[0].data()), 0);
}

TEST(QuadDiagonal, QuadsWithoutTwoTrianglesGetNone)
{
  auto diagonal = [](const Points& p) { return txk::QuadDiagonal(p[0].data()); };
  EXPECT_EQ(diagonal({ { 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }), -1); // a bow tie
  EXPECT_EQ(diagonal({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }), -1); // a triangle
  EXPECT_EQ(diagonal({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } }), -1); // colinear
  EXPECT_EQ(diagonal({ { 0, 0, 0 }, { 1, 0, 0 }, { NAN, 1, 0 }, { 0, 1, 0 } }), -1);
  EXPECT_EQ(diagonal({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, INFINITY, 0 }, { 0, 1, 0 } }), -1);
  EXPECT_EQ(diagonal({ { 2, 2, 2 }, { 2, 2, 2 }, { 2, 2, 2 }, { 2, 2, 2 } }), -1);
  // A triangle with a point on a side is split at that point.
  EXPECT_EQ(diagonal({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 1, 1, 0 } }), 1);
}

// Random quads: planar ones in general position (convex, concave or crossed) against an exact
// classification, and twisted ones (points off one plane), whose split must turn like the quad.
TEST(QuadDiagonal, RandomQuadsAgainstTheirShape)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int convex = 0, concave = 0, crossed = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    Points p(4);
    for (auto& q : p)
    {
      q = { unit(random), unit(random), trial % 2 ? 0.0 : 0.3 * unit(random) };
    }
    const int got = txk::QuadDiagonal(p[0].data());
    const auto normal = [&p]() {
      std::array<double, 3> n{ 0, 0, 0 };
      for (int i = 0; i < 4; ++i)
      {
        const auto c = Cross(p[i], p[(i + 1) % 4]);
        for (int k = 0; k < 3; ++k)
        {
          n[k] += c[k];
        }
      }
      return n;
    }();
    auto turns = [&](int a, int b, int c) {
      const auto x = Cross(Sub(p[b], p[a]), Sub(p[c], p[a]));
      return x[0] * normal[0] + x[1] * normal[1] + x[2] * normal[2] > 0.0;
    };
    const bool ok02 = turns(0, 1, 2) && turns(0, 2, 3);
    const bool ok13 = turns(0, 1, 3) && turns(1, 2, 3);
    if (got >= 0)
    {
      EXPECT_TRUE(got == 0 ? ok02 : ok13) << trial;
    }
    if (trial % 2 == 1) // planar: exactly one of the three shapes
    {
      if (ok02 && ok13)
      {
        ++convex;
        // The split whose thinner triangle is fatter (area over squared sides), unless the
        // two are equal to rounding.
        auto fatness = [&p](int a, int b, int c) {
          const auto x = Cross(Sub(p[b], p[a]), Sub(p[c], p[a]));
          double sides = 0.0;
          for (const auto& [from, to] : { std::pair{ a, b }, std::pair{ b, c }, std::pair{ c, a } })
          {
            const auto d = Sub(p[to], p[from]);
            sides += d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
          }
          return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) / sides;
        };
        const double fat02 = std::min(fatness(0, 1, 2), fatness(0, 2, 3));
        const double fat13 = std::min(fatness(0, 1, 3), fatness(1, 2, 3));
        if (std::abs(fat02 - fat13) > 1e-9 * (fat02 + fat13))
        {
          EXPECT_EQ(got, fat13 > fat02 ? 1 : 0) << trial;
        }
        else
        {
          EXPECT_GE(got, 0) << trial;
        }
      }
      else if (ok02 || ok13)
      {
        ++concave;
        EXPECT_EQ(got, ok02 ? 0 : 1) << trial;
      }
      else
      {
        ++crossed;
        EXPECT_EQ(got, -1) << trial;
      }
    }
    else
    {
      EXPECT_EQ(got >= 0, ok02 || ok13) << trial;
    }
  }
  // Every shape occurs often.
  EXPECT_GT(convex, 300);
  EXPECT_GT(concave, 300);
  EXPECT_GT(crossed, 300);
}
