#include "txk/Atlas.h"

#include "AtlasInternal.h" // the pair search alone (ExpectValidAtlas)
#include "ZigzagStrip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

struct Mesh
{
  std::vector<double> Points;
  std::vector<txk::SeamIndex> Triangles;

  txk::SeamIndex AddPoint(double x, double y, double z)
  {
    this->Points.insert(this->Points.end(), { x, y, z });
    return static_cast<txk::SeamIndex>(this->Points.size() / 3) - 1;
  }
  void AddTriangle(txk::SeamIndex a, txk::SeamIndex b, txk::SeamIndex c)
  {
    this->Triangles.insert(this->Triangles.end(), { a, b, c });
  }
  txk::AtlasMesh View() const
  {
    txk::AtlasMesh view;
    view.NumberOfPoints = static_cast<txk::SeamIndex>(this->Points.size() / 3);
    view.Points = this->Points.data();
    view.NumberOfTriangles = static_cast<txk::SeamIndex>(this->Triangles.size() / 3);
    view.Triangles = this->Triangles.data();
    return view;
  }
};

// A grid of columns x rows rectangles (two triangles each) on [0,length] x [0,1] in the plane
// z = 0, moved by `offset` along every axis, counter-clockwise seen from +z.
Mesh PlanarGrid(double length, int columns, int rows, double offset = 0.0)
{
  Mesh mesh;
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i <= columns; ++i)
    {
      mesh.AddPoint(offset + length * i / columns, offset + double(j) / rows, offset);
    }
  }
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const txk::SeamIndex a = j * (columns + 1) + i, b = a + 1, c = a + columns + 1, d = c + 1;
      mesh.AddTriangle(a, b, d);
      mesh.AddTriangle(a, d, c);
    }
  }
  return mesh;
}

// An n x n grid of squares on [0,1]^2 (PlanarGrid).
Mesh PlanarSquare(int n, double offset = 0.0)
{
  return PlanarGrid(1.0, n, n, offset);
}

// A closed unit cube with every face an n x n grid; shared points, outward orientation.
Mesh Cube(int n)
{
  Mesh mesh;
  // Each face: origin corner and two edge directions whose cross product points outwards.
  const double faces[6][9] = {
    { 0, 0, 0, 0, 1, 0, 1, 0, 0 }, // z = 0, normal -z
    { 0, 0, 1, 1, 0, 0, 0, 1, 0 }, // z = 1
    { 0, 0, 0, 1, 0, 0, 0, 0, 1 }, // y = 0, normal -y
    { 0, 1, 0, 0, 0, 1, 1, 0, 0 }, // y = 1
    { 0, 0, 0, 0, 0, 1, 0, 1, 0 }, // x = 0, normal -x
    { 1, 0, 0, 0, 1, 0, 0, 0, 1 }, // x = 1
  };
  std::vector<std::pair<std::array<long, 3>, txk::SeamIndex>> known;
  auto point = [&](double x, double y, double z) {
    const std::array<long, 3> key = { std::lround(x * n), std::lround(y * n), std::lround(z * n) };
    for (const auto& k : known)
    {
      if (k.first == key)
      {
        return k.second;
      }
    }
    const txk::SeamIndex id = mesh.AddPoint(x, y, z);
    known.emplace_back(key, id);
    return id;
  };
  for (const auto& f : faces)
  {
    std::vector<txk::SeamIndex> ids;
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const double s = double(i) / n, t = double(j) / n;
        ids.push_back(point(f[0] + s * f[3] + t * f[6], f[1] + s * f[4] + t * f[7],
          f[2] + s * f[5] + t * f[8]));
      }
    }
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const txk::SeamIndex a = ids[j * (n + 1) + i], b = ids[j * (n + 1) + i + 1],
                             c = ids[(j + 1) * (n + 1) + i], d = ids[(j + 1) * (n + 1) + i + 1];
        mesh.AddTriangle(a, b, d);
        mesh.AddTriangle(a, d, c);
      }
    }
  }
  return mesh;
}

// A closed UV sphere: poles as single points, outward orientation.
Mesh UVSphere(int rings, int segments, double bump = 0.0)
{
  Mesh mesh;
  auto radius = [&](double theta, double phi) {
    return 1.0 + bump * std::sin(6 * theta) * std::sin(6 * phi);
  };
  const txk::SeamIndex north = mesh.AddPoint(0, 0, 1);
  for (int r = 1; r < rings; ++r)
  {
    const double theta = Pi * r / rings;
    for (int s = 0; s < segments; ++s)
    {
      const double phi = 2 * Pi * s / segments;
      const double rad = radius(theta, phi);
      mesh.AddPoint(rad * std::sin(theta) * std::cos(phi), rad * std::sin(theta) * std::sin(phi),
        rad * std::cos(theta));
    }
  }
  const txk::SeamIndex south = mesh.AddPoint(0, 0, -1);
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s)
  {
    mesh.AddTriangle(north, ring(1, s), ring(1, s + 1));
    mesh.AddTriangle(south, ring(rings - 1, s + 1), ring(rings - 1, s));
  }
  for (int r = 1; r + 1 < rings; ++r)
  {
    for (int s = 0; s < segments; ++s)
    {
      mesh.AddTriangle(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
      mesh.AddTriangle(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
  }
  return mesh;
}

// An open cylinder of radius 1 and height 2 around z, outward orientation.
Mesh Cylinder(int rings, int segments)
{
  Mesh mesh;
  for (int r = 0; r <= rings; ++r)
  {
    for (int s = 0; s < segments; ++s)
    {
      const double phi = 2 * Pi * s / segments;
      mesh.AddPoint(std::cos(phi), std::sin(phi), 2.0 * r / rings);
    }
  }
  for (int r = 0; r < rings; ++r)
  {
    for (int s = 0; s < segments; ++s)
    {
      const txk::SeamIndex a = r * segments + s, b = r * segments + (s + 1) % segments,
                           c = a + segments, d = b + segments;
      mesh.AddTriangle(a, b, d);
      mesh.AddTriangle(a, d, c);
    }
  }
  return mesh;
}

// Signed uv area of every output triangle is positive, uv in [0,1], and charts are disks.
// With searchPairs, the pair search alone confirms that no uv triangles overlap (the evaluation
// proves it from the boundaries when it can: see ProvedOverlapFree), unless it would take long.
void ExpectValidAtlas(const Mesh& mesh, const txk::AtlasResult& result, bool searchPairs = true)
{
  ASSERT_TRUE(result.Success) << result.Error;
  EXPECT_EQ(result.Evaluation.Flipped, 0);
  EXPECT_EQ(result.Evaluation.OverlappingPairs, 0);
  if (searchPairs)
  {
    std::vector<txk::SeamIndex> kept;
    for (std::size_t t = 0; t < result.ChartOfTriangle.size(); ++t)
    {
      if (result.ChartOfTriangle[t] >= 0)
      {
        const auto corners = result.Triangles.begin() + 3 * static_cast<std::ptrdiff_t>(t);
        kept.insert(kept.end(), corners, corners + 3);
      }
    }
    EXPECT_EQ(txk::atlas::SearchOverlaps(result.UV.data(),
                static_cast<txk::SeamIndex>(kept.size() / 3), kept.data(), nullptr),
      0);
  }
  for (double value : result.UV)
  {
    EXPECT_GE(value, 0.0);
    EXPECT_LE(value, 1.0);
  }
  // Every output vertex belongs to one chart and copies one input point; per chart the
  // Euler characteristic is 1 with exactly one boundary loop.
  const auto numTriangles = mesh.Triangles.size() / 3;
  std::vector<std::int32_t> chartOfVertex(result.VertexSource.size(), -1);
  std::vector<std::vector<txk::SeamIndex>> chartTriangles(result.NumberOfCharts);
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    const std::int32_t chart = result.ChartOfTriangle[t];
    // Exactly the triangles repair keeps are in a chart.
    EXPECT_EQ(chart >= 0, result.Status[t] == txk::TriangleStatus::Kept) << "triangle " << t;
    if (chart < 0)
    {
      continue;
    }
    chartTriangles[chart].push_back(static_cast<txk::SeamIndex>(t));
    for (int k = 0; k < 3; ++k)
    {
      const txk::SeamIndex v = result.Triangles[3 * t + k];
      ASSERT_GE(v, 0);
      EXPECT_EQ(result.VertexSource[v], mesh.Triangles[3 * t + k]);
      EXPECT_TRUE(chartOfVertex[v] < 0 || chartOfVertex[v] == chart);
      chartOfVertex[v] = chart;
    }
  }
  // A chart's points: its vertices, where those at one position with one uv are one point
  // (MergeCoincidentPoints gives coincident input points vertices of their own with one uv).
  std::map<std::array<double, 5>, txk::SeamIndex> pointOf;
  auto point = [&](txk::SeamIndex v) {
    const double* p = &mesh.Points[3 * static_cast<std::size_t>(result.VertexSource[v])];
    const std::array<double, 5> key{ p[0], p[1], p[2], result.UV[2 * v], result.UV[2 * v + 1] };
    return pointOf.emplace(key, static_cast<txk::SeamIndex>(pointOf.size())).first->second;
  };
  for (std::int32_t c = 0; c < result.NumberOfCharts; ++c)
  {
    std::set<std::pair<txk::SeamIndex, txk::SeamIndex>> directed;
    std::set<txk::SeamIndex> vertices;
    pointOf.clear();
    for (txk::SeamIndex t : chartTriangles[c])
    {
      for (int k = 0; k < 3; ++k)
      {
        const txk::SeamIndex a = point(result.Triangles[3 * t + k]);
        directed.emplace(a, point(result.Triangles[3 * t + (k + 1) % 3]));
        vertices.insert(a);
      }
    }
    std::size_t boundary = 0, interior = 0;
    for (const auto& e : directed)
    {
      (directed.count({ e.second, e.first }) ? interior : boundary) += 1;
    }
    const long long edges = static_cast<long long>(boundary + interior / 2);
    EXPECT_EQ(static_cast<long long>(vertices.size()) - edges +
        static_cast<long long>(chartTriangles[c].size()),
      1)
      << "chart " << c;
    EXPECT_GT(boundary, 0U);
  }
}

} // namespace

TEST(Atlas, PlanarSquareIsOneChartWithoutStretch)
{
  const Mesh mesh = PlanarSquare(8);
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 1);
  // No seams: one output vertex per input point.
  EXPECT_EQ(result.VertexSource.size(), mesh.Points.size() / 3);
  EXPECT_NEAR(result.Evaluation.L2, 1.0, 1e-9);
  EXPECT_NEAR(result.Evaluation.Linf, 1.0, 1e-9);
  EXPECT_NEAR(result.Evaluation.Conformal, 1.0, 1e-9);
  EXPECT_NEAR(result.Evaluation.Area, 1.0, 1e-9);
  // One square chart with a 4-texel gutter (2 mip levels) at 1024: (1024 - 4)^2 / 1024^2 at best.
  EXPECT_EQ(result.GutterTexels, 4.0);
  EXPECT_GT(result.Evaluation.Utilization, 0.97);
  EXPECT_LE(result.Evaluation.Utilization, std::pow(1020.0 / 1024.0, 2) + 1e-9);
}

TEST(Atlas, FarFromOriginSquareKeepsItsShape)
{
  const Mesh mesh = PlanarSquare(4, 1e7);
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 1);
  EXPECT_NEAR(result.Evaluation.L2, 1.0, 1e-6);
}

// A mesh far from unit size is scaled by a power of two first (exact): at 2^400 or 2^-400 (about
// 1e+-120, where squared cross products of edges overflow or vanish and the mesh had "no
// triangle with an area") its atlas is, bit for bit, that of the mesh at the size it is scaled
// to (extent in [1/2, 1)), with the texel density and surface areas back in its own units. A
// mesh at 1e-150 (not a power of two) gets an atlas as good.
TEST(Atlas, MeshesFarFromUnitSizeAreScaledExactly)
{
  const Mesh sphere = UVSphere(16, 32, 0.05); // extent 2.1: kept as it is
  auto scaled = [&sphere](double factor) {
    Mesh mesh = sphere;
    for (double& x : mesh.Points)
    {
      x *= factor;
    }
    return mesh;
  };
  // The extent 2.1 x 2^-2 is in [1/2, 1): the size the others are scaled to.
  const Mesh reference = scaled(0x1p-2);
  const txk::AtlasResult expected = txk::ComputeAtlas(reference.View());
  ExpectValidAtlas(reference, expected);
  for (const int exponent : { 400, -400 })
  {
    SCOPED_TRACE("2^" + std::to_string(exponent));
    const Mesh mesh = scaled(std::ldexp(1.0, exponent));
    const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
    ExpectValidAtlas(mesh, result);
    EXPECT_EQ(result.UV, expected.UV);
    EXPECT_EQ(result.ChartOfTriangle, expected.ChartOfTriangle);
    EXPECT_EQ(result.Evaluation.L2, expected.Evaluation.L2);
    // Lengths are 2^(exponent + 2) times the reference's, areas the square of that.
    EXPECT_EQ(result.TexelsPerUnit, std::ldexp(expected.TexelsPerUnit, -(exponent + 2)));
    EXPECT_EQ(result.Evaluation.SurfaceArea,
      std::ldexp(expected.Evaluation.SurfaceArea, 2 * (exponent + 2)));
    ASSERT_EQ(result.Evaluation.Charts.size(), expected.Evaluation.Charts.size());
    EXPECT_EQ(result.Evaluation.Charts[0].SurfaceArea,
      std::ldexp(expected.Evaluation.Charts[0].SurfaceArea, 2 * (exponent + 2)));
  }
  const Mesh tiny = scaled(1e-150);
  const txk::AtlasResult result = txk::ComputeAtlas(tiny.View());
  ExpectValidAtlas(tiny, result);
  EXPECT_LT(result.Evaluation.L2, 1.1);
  EXPECT_GT(result.Evaluation.Utilization, 0.6);
  EXPECT_NEAR(result.Evaluation.SurfaceArea / (4.0 * Pi * 1e-300), 1.0, 0.05);
}

TEST(Atlas, CubeGivesSixUndistortedCharts)
{
  const Mesh mesh = Cube(4);
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 6);
  EXPECT_NEAR(result.Evaluation.L2, 1.0, 1e-9);
  EXPECT_NEAR(result.Evaluation.Linf, 1.0, 1e-9);
  EXPECT_NEAR(result.Evaluation.Area, 1.0, 1e-9);
  // Each chart is one face: 25 own vertices, so 150 in all.
  EXPECT_EQ(result.VertexSource.size(), 150U);
  for (const auto& chart : result.Evaluation.Charts)
  {
    EXPECT_NEAR(chart.SurfaceArea, 1.0, 1e-9);
    EXPECT_EQ(chart.NumberOfTriangles, 32);
  }
}

TEST(Atlas, SphereChartsAreDisksWithLowStretch)
{
  const Mesh mesh = UVSphere(48, 96);
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_GE(result.NumberOfCharts, 6);
  EXPECT_LE(result.NumberOfCharts, 60);
  EXPECT_LT(result.Evaluation.L2, 1.1);
  EXPECT_GT(result.Evaluation.Utilization, 0.6);
  // A closed surface cannot be one disk: charting must have cut it.
  EXPECT_GT(result.VertexSource.size(), mesh.Points.size() / 3);
}

TEST(Atlas, CylinderChartsAreDisksWithoutStretch)
{
  const Mesh mesh = Cylinder(10, 64);
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  // A cylinder is developable: LSCM flattens its strips almost exactly (chords of a faceted
  // cylinder are flat, so every chart is isometric to the plane).
  EXPECT_LT(result.Evaluation.L2, 1.01);
  EXPECT_LT(result.Evaluation.Conformal, 1.01);
}

TEST(Atlas, BumpySphereHasNoFlipsOrOverlaps)
{
  const Mesh mesh = UVSphere(40, 80, 0.08);
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_LT(result.Evaluation.L2, 1.2);
}

namespace
{
double SegmentDistance(const double* a, const double* b, const double* c, const double* d)
{
  // Segments that do not cross: the distance is reached at an end point of one of them.
  auto pointToSegment = [](const double* p, const double* s0, const double* s1) {
    const double ex = s1[0] - s0[0], ey = s1[1] - s0[1];
    const double lengthSquared = ex * ex + ey * ey;
    double t = lengthSquared > 0.0 ? ((p[0] - s0[0]) * ex + (p[1] - s0[1]) * ey) / lengthSquared : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(p[0] - s0[0] - t * ex, p[1] - s0[1] - t * ey);
  };
  return std::min({ pointToSegment(a, c, d), pointToSegment(b, c, d), pointToSegment(c, a, b),
    pointToSegment(d, a, b) });
}

// The smallest distance, in texels, between edges of triangles of different charts (charts do
// not overlap, so it is reached between edges); also checks every vertex is half the gutter
// inside the border.
double ClosestChartDistance(const txk::AtlasResult& result, int resolution, double gutter)
{
  std::vector<double> texels(result.UV.size());
  for (std::size_t i = 0; i < texels.size(); ++i)
  {
    texels[i] = result.UV[i] * resolution;
    EXPECT_GE(texels[i], 0.5 * gutter - 1e-6);
    EXPECT_LE(texels[i], resolution - 0.5 * gutter + 1e-6);
  }
  double closest = std::numeric_limits<double>::infinity();
  const std::size_t n = result.Triangles.size() / 3;
  for (std::size_t a = 0; a < n; ++a)
  {
    for (std::size_t b = a + 1; b < n; ++b)
    {
      if (result.ChartOfTriangle[a] < 0 || result.ChartOfTriangle[b] < 0 ||
        result.ChartOfTriangle[a] == result.ChartOfTriangle[b])
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          closest = std::min(closest,
            SegmentDistance(&texels[2 * result.Triangles[3 * a + i]],
              &texels[2 * result.Triangles[3 * a + (i + 1) % 3]],
              &texels[2 * result.Triangles[3 * b + j]],
              &texels[2 * result.Triangles[3 * b + (j + 1) % 3]]));
        }
      }
    }
  }
  return closest;
}

// Appends a copy of `part` moved by (dx, dy, dz): a separate component.
void AppendMoved(Mesh& mesh, const Mesh& part, double dx, double dy, double dz)
{
  const auto base = static_cast<txk::SeamIndex>(mesh.Points.size() / 3);
  for (std::size_t p = 0; p < part.Points.size(); p += 3)
  {
    mesh.AddPoint(part.Points[p] + dx, part.Points[p + 1] + dy, part.Points[p + 2] + dz);
  }
  for (txk::SeamIndex id : part.Triangles)
  {
    mesh.Triangles.push_back(id + base);
  }
}

// `count` copies of an L of three unit squares ((0,0), (1,0), (0,1), counter-clockwise; input
// points 8k .. 8k + 7), copy k turned in the plane z = 0 by k quarter turns plus k·extraTurn
// radians (a turn about z keeps the orientation), scaled by size(k) and moved 10·k along x.
Mesh TurnedLs(int count, double extraTurn, const std::function<double(int)>& size)
{
  Mesh shape;
  const double corners[8][2] = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 0, 1 }, { 1, 1 }, { 2, 1 },
    { 0, 2 }, { 1, 2 } };
  for (const auto& c : corners)
  {
    shape.AddPoint(c[0], c[1], 0.0);
  }
  shape.AddTriangle(0, 1, 4);
  shape.AddTriangle(0, 4, 3);
  shape.AddTriangle(1, 2, 5);
  shape.AddTriangle(1, 5, 4);
  shape.AddTriangle(3, 4, 7);
  shape.AddTriangle(3, 7, 6);
  Mesh mesh;
  for (int k = 0; k < count; ++k)
  {
    const double angle = 0.5 * Pi * (k % 4) + extraTurn * k;
    Mesh turned;
    for (std::size_t p = 0; p < shape.Points.size(); p += 3)
    {
      const double x = size(k) * shape.Points[p], y = size(k) * shape.Points[p + 1];
      turned.AddPoint(std::cos(angle) * x - std::sin(angle) * y, std::sin(angle) * x + std::cos(angle) * y, 0.0);
    }
    turned.Triangles = shape.Triangles;
    AppendMoved(mesh, turned, 10.0 * k, 0.0, 0.0);
  }
  return mesh;
}

// In how many of the four quadrants the atlas directions of the Ls' feet (input point 8k to
// 8k + 2) fall, for the first `count` Ls of TurnedLs.
std::size_t FootQuadrants(const txk::AtlasResult& result, int count)
{
  std::set<int> quadrants;
  for (int k = 0; k < count; ++k)
  {
    double corner[2] = { 0, 0 }, foot[2] = { 0, 0 };
    for (std::size_t v = 0; v < result.VertexSource.size(); ++v)
    {
      if (result.VertexSource[v] == 8 * k || result.VertexSource[v] == 8 * k + 2)
      {
        double* target = result.VertexSource[v] == 8 * k ? corner : foot;
        target[0] = result.UV[2 * v];
        target[1] = result.UV[2 * v + 1];
      }
    }
    const double angle = std::atan2(foot[1] - corner[1], foot[0] - corner[0]);
    quadrants.insert(static_cast<int>(std::floor((angle + Pi / 4) / (Pi / 2))) & 3);
  }
  return quadrants.size();
}
} // namespace

// Round charts nest into each other's holes with the raster packer: every pair of triangles of
// different charts must still be the full gutter apart (not only their bounding boxes), and
// every chart half the gutter from the border.
TEST(Atlas, RasterPackingKeepsTheGutterBetweenNestedCharts)
{
  const Mesh mesh = UVSphere(12, 24, 0.1);
  txk::AtlasOptions options;
  options.Resolution = 256;
  options.MipLevels = 2;
  options.MaxNormalDeviationDegrees = 25.0;
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, result);
  ASSERT_GE(result.NumberOfCharts, 6);
  const double gutter = 4.0;
  const double closest = ClosestChartDistance(result, options.Resolution, gutter);
  EXPECT_GE(closest, gutter - 1e-6);
  // Not much more than the gutter either: the packer nests charts closely.
  EXPECT_LT(closest, 3.0 * gutter);
  // 256 texels with a 4-texel gutter around some 20 charts: the gutter takes a large share.
  EXPECT_GT(result.Evaluation.Utilization, 0.3);
}

// Sixteen equal squares (separate components): the best packing is a 4 x 4 grid, where each
// square is (256 - 4 * 4) / 4 = 60 texels wide, covering 16 * 60^2 / 256^2 = 87.9% of the
// atlas. The coarse-to-fine scale search must get close to it and keep the gutter.
TEST(Atlas, EqualSquaresPackNearlyTight)
{
  const Mesh square = PlanarSquare(2);
  Mesh mesh;
  for (int k = 0; k < 16; ++k)
  {
    AppendMoved(mesh, square, 3.0 * (k % 4), 3.0 * (k / 4), 0.0);
  }
  txk::AtlasOptions options;
  options.Resolution = 256;
  options.MipLevels = 2;
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 16);
  EXPECT_GE(ClosestChartDistance(result, options.Resolution, 4.0), 4.0 - 1e-6);
  EXPECT_LE(result.Evaluation.Utilization, 16.0 * 60.0 * 60.0 / (256.0 * 256.0) + 1e-9);
  EXPECT_GT(result.Evaluation.Utilization, 0.80);
}

// L-shaped strips in four orientations nest only when the packer turns them: every quarter
// turn must keep the gutter (turned masks are the upright mask's bits turned, with the chart
// moved to match), and the packing must be the same on every run (the jittered orders use a
// fixed seed).
TEST(Atlas, TurnedChartsKeepTheGutterAndPackingIsReproducible)
{
  // Twelve Ls, copy k turned by k quarter turns + 0.1·k, every third one twice as large.
  const Mesh mesh = TurnedLs(12, 0.1, [](int k) { return k % 3 == 0 ? 2.0 : 1.0; });
  txk::AtlasOptions options;
  options.Resolution = 256;
  options.MipLevels = 2;
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 12);
  const double closest = ClosestChartDistance(result, options.Resolution, 4.0);
  EXPECT_GE(closest, 4.0 - 1e-6);
  EXPECT_LT(closest, 6.0); // nested closely, not merely apart
  // The packer turned the Ls differently: the direction of each L's foot (input point 0 to 2)
  // in the atlas falls in at least two of the four quadrants.
  EXPECT_GE(FootQuadrants(result, 12), 2U);
  // Twelve Ls of 3 or 12 unit squares with a 4-texel gutter in 256^2: well over half covered.
  EXPECT_GT(result.Evaluation.Utilization, 0.5);
  const txk::AtlasResult again = txk::ComputeAtlas(mesh.View(), options);
  ASSERT_TRUE(again.Success);
  EXPECT_EQ(again.UV, result.UV);
}

// Extremes of the packer: a thousand one-triangle charts far from the origin (no neighbours:
// every chart is a single triangle, each its own boundary) at the smallest resolution that
// holds them, at a resolution above the 1024-cell working grid (4 texels per cell), and the
// smallest resolution allowed, where the charts cannot fit and the error is clean.
TEST(Atlas, ManyTinyChartsAtExtremeResolutions)
{
  Mesh mesh;
  for (int k = 0; k < 1000; ++k)
  {
    const double x = 1e6 + 2.0 * (k % 40), y = -1e6 + 2.0 * (k / 40);
    const txk::SeamIndex a = mesh.AddPoint(x, y, 5e5);
    const txk::SeamIndex b = mesh.AddPoint(x + 1.0 + 0.01 * (k % 7), y, 5e5);
    const txk::SeamIndex c = mesh.AddPoint(x + 0.3, y + 0.8, 5e5);
    mesh.AddTriangle(a, b, c);
  }
  txk::AtlasOptions options;
  options.MipLevels = 1; // a 2-texel gutter
  for (const int resolution : { 4096, 256 })
  {
    options.Resolution = resolution;
    const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
    ExpectValidAtlas(mesh, result);
    EXPECT_EQ(result.NumberOfCharts, 1000) << resolution;
    // Each chart needs its triangle plus the gutter around it: at 256^2 (65 texels per chart,
    // 2 of them gutter on every side) the triangles cover little (measured 20%), at 4096^2
    // they are large against the gutter (measured 77%).
    EXPECT_GT(result.Evaluation.Utilization, resolution == 256 ? 0.15 : 0.7) << resolution;
  }
  options.Resolution = 8;
  const txk::AtlasResult tooSmall = txk::ComputeAtlas(mesh.View(), options);
  EXPECT_FALSE(tooSmall.Success);
  EXPECT_FALSE(tooSmall.Error.empty());
}

namespace
{
// `count` unit right triangles, apart, in rows of 50.
Mesh SeparateTriangles(int count)
{
  Mesh mesh;
  for (int k = 0; k < count; ++k)
  {
    const double x = 3.0 * (k % 50), y = 3.0 * (k / 50);
    mesh.AddTriangle(mesh.AddPoint(x, y, 0), mesh.AddPoint(x + 1, y, 0), mesh.AddPoint(x, y + 1, 0));
  }
  return mesh;
}
} // namespace

// Charts too many for the coarse working grids (each grid of the scale search holds a mask of
// at least the gutter's size per chart, 2,200 x 9 cells against 128^2 at 2 texels per cell) but
// not for the finest: the search starts on the first grid that can hold them. And charts too
// many for any scale give an error saying so.
TEST(Atlas, ChartsTooManyForTheCoarseGridsStillPack)
{
  const Mesh mesh = SeparateTriangles(2200);
  txk::AtlasOptions options;
  options.Resolution = 256; // a 4-texel gutter (2 mip levels)
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 2200);
  EXPECT_GT(result.Evaluation.Utilization, 0.0);

  options.Resolution = 64; // 2,200 charts of at least 4 x 4 texels: more than 64^2
  const txk::AtlasResult tooMany = txk::ComputeAtlas(mesh.View(), options);
  EXPECT_FALSE(tooMany.Success);
  EXPECT_NE(tooMany.Error.find("2200 charts cover at least"), std::string::npos) << tooMany.Error;
}

// The same 2,200 triangles at 248 texels. The scale search came down from 5.2 texels per unit a
// few percent a try while the rows used stayed at 270 (the masks of charts about a texel across,
// mostly their margins, stop shrinking), and gave up at 0.99 with "do not fit at any scale"
// (found by random inputs). Now it tries again from the scale at which the charts are half a
// cell across. At 224 texels they still do not fit.
TEST(Atlas, TinyChartsPackBelowTheScalePlateau)
{
  const Mesh mesh = SeparateTriangles(2200);
  txk::AtlasOptions options;
  options.Resolution = 248;
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 2200);
  options.Resolution = 224;
  const txk::AtlasResult tooSmall = txk::ComputeAtlas(mesh.View(), options);
  EXPECT_FALSE(tooSmall.Success);
  EXPECT_NE(tooSmall.Error.find("at any scale"), std::string::npos) << tooSmall.Error;
}

// 12,000 small charts beside a large square: the small ones keep a footprint of their own at
// any scale, so the rows a packing uses grow like a constant plus the scale squared. The scale
// search models that, and the packing fills the atlas's height (measured: 95% of it, 12.9%
// utilization; with the pure scale-squared model 83% and 11.0%).
TEST(Atlas, ManySmallChartsBesideLargeOnesFillTheAtlas)
{
  Mesh mesh = PlanarSquare(16);
  for (double& x : mesh.Points)
  {
    x *= 40.0;
  }
  for (int k = 0; k < 12000; ++k)
  {
    const double x = 100.0 + 3.0 * (k % 100), y = 3.0 * (k / 100);
    mesh.AddTriangle(mesh.AddPoint(x, y, 0), mesh.AddPoint(x + 1, y, 0), mesh.AddPoint(x, y + 1, 0));
  }
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 12001);
  double top = 0.0;
  for (std::size_t i = 1; i < result.UV.size(); i += 2)
  {
    top = std::max(top, result.UV[i]);
  }
  EXPECT_GT(top, 0.9);
}

// A flat L-shaped strip, 1 wide with arms 20 long: one chart by its normals, but it fills
// 2 x 20 / 20^2 = 10% of its smallest rectangle, so it is split until the pieces fill better.
TEST(Atlas, BentStripIsSplitForPacking)
{
  Mesh mesh;
  auto quad = [&mesh](double x0, double y0, double x1, double y1) {
    const txk::SeamIndex a = mesh.AddPoint(x0, y0, 0), b = mesh.AddPoint(x1, y0, 0),
                         c = mesh.AddPoint(x1, y1, 0), d = mesh.AddPoint(x0, y1, 0);
    mesh.AddTriangle(a, b, c);
    mesh.AddTriangle(a, c, d);
  };
  // Unit squares along x from (0,0) to (20,1) and up along y from (0,1) to (1,20).
  for (int k = 0; k < 20; ++k)
  {
    quad(k, 0, k + 1, 1);
  }
  for (int k = 1; k < 20; ++k)
  {
    quad(0, k, 1, k + 1);
  }
  // Merge the coincident corner points (the quads were made separately).
  std::vector<txk::SeamIndex> canonical(mesh.Points.size() / 3);
  std::vector<double> merged;
  for (std::size_t p = 0; p < canonical.size(); ++p)
  {
    canonical[p] = -1;
    for (std::size_t q = 0; q < merged.size() / 3; ++q)
    {
      if (merged[3 * q] == mesh.Points[3 * p] && merged[3 * q + 1] == mesh.Points[3 * p + 1])
      {
        canonical[p] = static_cast<txk::SeamIndex>(q);
      }
    }
    if (canonical[p] < 0)
    {
      canonical[p] = static_cast<txk::SeamIndex>(merged.size() / 3);
      merged.insert(merged.end(), mesh.Points.begin() + 3 * p, mesh.Points.begin() + 3 * p + 3);
    }
  }
  mesh.Points = merged;
  for (txk::SeamIndex& id : mesh.Triangles)
  {
    id = canonical[id];
  }
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_GE(result.FillSplits, 1);
  EXPECT_GE(result.NumberOfCharts, 2);
  EXPECT_LT(result.Evaluation.L2, 1.0 + 1e-6); // planar pieces: no stretch
}

TEST(Atlas, GutterGrowsWithMipLevelsAndSeparatesCharts)
{
  const Mesh mesh = Cube(2);
  txk::AtlasOptions options;
  options.Resolution = 256;
  for (int levels : { 0, 2, 4 })
  {
    options.MipLevels = levels;
    const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
    ExpectValidAtlas(mesh, result);
    const double gutter = std::ldexp(1.0, levels);
    EXPECT_EQ(result.GutterTexels, gutter);
    // Bounding boxes of different charts, in texels, are at least the gutter apart along x or y
    // (the charts are axis-aligned squares here, so their boxes are the charts), and half of it
    // from the border.
    std::vector<std::array<double, 4>> boxes(result.NumberOfCharts,
      { 1e9, 1e9, -1e9, -1e9 });
    for (std::size_t t = 0; t < result.ChartOfTriangle.size(); ++t)
    {
      auto& box = boxes[result.ChartOfTriangle[t]];
      for (int k = 0; k < 3; ++k)
      {
        const txk::SeamIndex v = result.Triangles[3 * t + k];
        const double u = result.UV[2 * v] * 256, w = result.UV[2 * v + 1] * 256;
        box = { std::min(box[0], u), std::min(box[1], w), std::max(box[2], u), std::max(box[3], w) };
      }
    }
    for (std::size_t a = 0; a < boxes.size(); ++a)
    {
      EXPECT_GE(boxes[a][0], 0.5 * gutter - 1e-6);
      EXPECT_GE(boxes[a][1], 0.5 * gutter - 1e-6);
      EXPECT_LE(boxes[a][2], 256 - 0.5 * gutter + 1e-6);
      EXPECT_LE(boxes[a][3], 256 - 0.5 * gutter + 1e-6);
      for (std::size_t b = a + 1; b < boxes.size(); ++b)
      {
        const double dx = std::max(boxes[b][0] - boxes[a][2], boxes[a][0] - boxes[b][2]);
        const double dy = std::max(boxes[b][1] - boxes[a][3], boxes[a][1] - boxes[b][3]);
        EXPECT_GE(std::max(dx, dy), gutter - 1e-6) << "levels " << levels;
      }
    }
  }
  options.GutterTexels = 3.0;
  EXPECT_EQ(txk::AtlasGutterTexels(options), 3.0);
}

TEST(Atlas, RepairsDegenerateDuplicateAndBadTriangles)
{
  Mesh mesh = PlanarSquare(2);
  const txk::SeamIndex unused = mesh.AddPoint(5, 5, 5); // unreferenced
  (void)unused;
  const txk::SeamIndex nanPoint = mesh.AddPoint(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  mesh.AddTriangle(0, 1, 0);        // repeated index
  mesh.AddTriangle(0, 1, 2);        // collinear points: no area
  mesh.AddTriangle(0, 4, 8);        // collinear along the diagonal
  mesh.AddTriangle(4, 8, 0);        // collinear again (and a duplicate of the one before)
  mesh.AddTriangle(0, 1, 4);        // duplicate of triangle 0 (0, 1, 4)
  mesh.AddTriangle(4, 1, 0);        // the same points, reversed
  mesh.AddTriangle(0, 1, 99);       // out of range
  mesh.AddTriangle(0, 1, nanPoint); // non-finite point
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ASSERT_TRUE(result.Success) << result.Error;
  EXPECT_EQ(result.DroppedBadIndex, 2);
  EXPECT_EQ(result.DroppedDegenerate, 4);
  EXPECT_EQ(result.DroppedDuplicate, 2);
  EXPECT_EQ(result.UnreferencedPoints, 2);
  EXPECT_EQ(result.NumberOfCharts, 1);
  EXPECT_EQ(result.Evaluation.Flipped, 0);
  EXPECT_EQ(result.Evaluation.OverlappingPairs, 0);
  EXPECT_NEAR(result.Evaluation.L2, 1.0, 1e-9);
  for (std::size_t t = 8; t < result.Status.size(); ++t)
  {
    EXPECT_NE(result.Status[t], txk::TriangleStatus::Kept);
    EXPECT_EQ(result.ChartOfTriangle[t], -1);
    EXPECT_EQ(result.Triangles[3 * t], -1);
  }
}

TEST(Atlas, NonManifoldEdgeAndVertexAreCut)
{
  // Three triangles on one edge (a "book"), plus two triangles touching at one vertex only.
  Mesh mesh;
  const auto a = mesh.AddPoint(0, 0, 0), b = mesh.AddPoint(1, 0, 0);
  const auto c = mesh.AddPoint(0.5, 1, 0), d = mesh.AddPoint(0.5, -1, 0), e = mesh.AddPoint(0.5, 0, 1);
  mesh.AddTriangle(a, b, c);
  mesh.AddTriangle(b, a, d);
  mesh.AddTriangle(b, a, e);
  const auto f = mesh.AddPoint(2, 1, 0), g = mesh.AddPoint(2, -1, 0);
  const auto h = mesh.AddPoint(3, 1, 0), i = mesh.AddPoint(3, -1, 0);
  const auto bow = mesh.AddPoint(2.5, 0, 0);
  mesh.AddTriangle(f, g, bow);
  mesh.AddTriangle(bow, i, h);
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NonManifoldEdges, 1);
  // Every triangle of the book is alone; the bowtie's two triangles are two charts (not
  // neighbours: they share no edge), so the bowtie vertex has two copies.
  EXPECT_EQ(result.NumberOfCharts, 5);
  EXPECT_EQ(result.VertexSource.size(), 15U);
}

TEST(Atlas, InconsistentOrientationIsACut)
{
  Mesh mesh;
  const auto a = mesh.AddPoint(0, 0, 0), b = mesh.AddPoint(1, 0, 0);
  const auto c = mesh.AddPoint(0, 1, 0), d = mesh.AddPoint(1, 1, 0);
  mesh.AddTriangle(a, b, d);
  mesh.AddTriangle(a, c, d); // same direction along a-d as the first: flipped neighbour
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.InconsistentEdges, 1);
  EXPECT_EQ(result.NumberOfCharts, 2);
}

TEST(Atlas, FeatureEdgesAndGroupsSplitCharts)
{
  const Mesh mesh = PlanarSquare(4);
  // The middle column line x = 0.5 as feature edges.
  std::vector<txk::SeamIndex> features;
  for (int j = 0; j < 4; ++j)
  {
    features.push_back(j * 5 + 2);
    features.push_back((j + 1) * 5 + 2);
  }
  txk::AtlasMesh view = mesh.View();
  view.NumberOfFeatureEdges = 4;
  view.FeatureEdges = features.data();
  txk::AtlasResult result = txk::ComputeAtlas(view);
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 2);
  // Groups: the lower and upper halves.
  std::vector<int> group(mesh.Triangles.size() / 3);
  for (std::size_t t = 0; t < group.size(); ++t)
  {
    group[t] = t < group.size() / 2 ? 0 : 1;
  }
  view = mesh.View();
  view.TriangleGroup = group.data();
  result = txk::ComputeAtlas(view);
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 2);
  for (std::size_t t = 0; t < group.size(); ++t)
  {
    EXPECT_EQ(result.ChartOfTriangle[t], result.ChartOfTriangle[group[t] == 0 ? 0 : group.size() - 1]);
  }
}

TEST(Atlas, SharpFeatureAngleSplitsAFold)
{
  // Two squares folded by 60 degrees: one chart at a 70 degree normal limit, two with a 30 degree
  // feature angle.
  Mesh mesh;
  const auto a = mesh.AddPoint(0, 0, 0), b = mesh.AddPoint(1, 0, 0);
  const auto c = mesh.AddPoint(0, 1, 0), d = mesh.AddPoint(1, 1, 0);
  const auto e = mesh.AddPoint(0, 1.5, std::sqrt(0.75)), f = mesh.AddPoint(1, 1.5, std::sqrt(0.75));
  mesh.AddTriangle(a, b, d);
  mesh.AddTriangle(a, d, c);
  mesh.AddTriangle(c, d, f);
  mesh.AddTriangle(c, f, e);
  txk::AtlasOptions options;
  options.MaxNormalDeviationDegrees = 70.0;
  EXPECT_EQ(txk::ComputeAtlas(mesh.View(), options).NumberOfCharts, 1);
  options.FeatureAngleDegrees = 30.0;
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 2);
  EXPECT_NEAR(result.Evaluation.L2, 1.0, 1e-9);
}

TEST(Atlas, SeveralComponentsArePackedApart)
{
  Mesh mesh = Cube(1);
  const Mesh square = PlanarSquare(3, 5.0);
  const auto base = static_cast<txk::SeamIndex>(mesh.Points.size() / 3);
  mesh.Points.insert(mesh.Points.end(), square.Points.begin(), square.Points.end());
  for (txk::SeamIndex id : square.Triangles)
  {
    mesh.Triangles.push_back(id + base);
  }
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 7);
}

namespace
{
// The mesh with every triangle's corners made points of their own (a triangle soup, as a
// reader splitting every point would give).
Mesh Soup(const Mesh& shared)
{
  Mesh soup;
  for (const txk::SeamIndex id : shared.Triangles)
  {
    soup.Triangles.push_back(
      soup.AddPoint(shared.Points[3 * id], shared.Points[3 * id + 1], shared.Points[3 * id + 2]));
  }
  return soup;
}

// Each output vertex copies its triangle corner's input point, and within a chart every
// vertex at one position has the same uv.
void ExpectCornersKeptAndUVShared(const Mesh& mesh, const txk::AtlasResult& result)
{
  ASSERT_TRUE(result.Success) << result.Error;
  EXPECT_EQ(result.Evaluation.Flipped, 0);
  EXPECT_EQ(result.Evaluation.OverlappingPairs, 0);
  std::map<std::tuple<std::int32_t, double, double, double>, std::pair<double, double>> uvAt;
  for (std::size_t t = 0; t < mesh.Triangles.size() / 3; ++t)
  {
    for (int k = 0; k < 3 && result.ChartOfTriangle[t] >= 0; ++k)
    {
      const txk::SeamIndex v = result.Triangles[3 * t + k], p = mesh.Triangles[3 * t + k];
      ASSERT_GE(v, 0);
      EXPECT_EQ(result.VertexSource[v], p);
      const auto key = std::make_tuple(result.ChartOfTriangle[t], mesh.Points[3 * p],
        mesh.Points[3 * p + 1], mesh.Points[3 * p + 2]);
      const std::pair<double, double> uv{ result.UV[2 * v], result.UV[2 * v + 1] };
      const auto found = uvAt.emplace(key, uv);
      EXPECT_EQ(found.first->second, uv) << "triangle " << t << " corner " << k;
    }
  }
  // No output vertex is left without a triangle.
  std::vector<char> used(result.VertexSource.size(), 0);
  for (const txk::SeamIndex v : result.Triangles)
  {
    if (v >= 0)
    {
      used[v] = 1;
    }
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);
}
} // namespace

TEST(Atlas, CoincidentPointsAreOnePointForCharting)
{
  // A triangle soup of a planar grid is one chart, as the grid with shared points is.
  const Mesh shared = PlanarSquare(4);
  const Mesh soup = Soup(shared);
  const txk::AtlasResult result = txk::ComputeAtlas(soup.View());
  ExpectCornersKeptAndUVShared(soup, result);
  EXPECT_EQ(result.NumberOfCharts, 1);
  EXPECT_EQ(result.MergedPoints, 3 * 32 - 25);
  EXPECT_EQ(result.UnreferencedPoints, 0);
  EXPECT_EQ(result.VertexSource.size(), soup.Points.size() / 3); // one vertex per input point
  EXPECT_NEAR(result.Evaluation.L2, 1.0, 1e-9);
  const txk::AtlasResult sharedResult = txk::ComputeAtlas(shared.View());
  EXPECT_NEAR(result.Evaluation.Utilization, sharedResult.Evaluation.Utilization, 1e-12);
  EXPECT_EQ(sharedResult.MergedPoints, 0);

  // Off, the soup's connectivity is what it says: every triangle alone.
  txk::AtlasOptions options;
  options.MergeCoincidentPoints = false;
  const txk::AtlasResult apart = txk::ComputeAtlas(soup.View(), options);
  ExpectValidAtlas(soup, apart);
  EXPECT_EQ(apart.NumberOfCharts, 32);
  EXPECT_EQ(apart.MergedPoints, 0);
}

TEST(Atlas, CubeOfSplitPointsChartsLikeTheSharedCube)
{
  // A cube whose triangles have points of their own (an OBJ with face normals reads with each
  // face's points split off), plus a triangle with two corners at one position (they merge:
  // it has no area) and one with a non-finite point twice (never merged: dropped as well).
  const Mesh shared = Cube(3);
  Mesh split = Soup(shared);
  const txk::SeamIndex a = split.AddPoint(7, 7, 7), b = split.AddPoint(7, 7, 7);
  split.AddTriangle(a, b, split.AddPoint(8, 7, 7));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  split.AddTriangle(split.AddPoint(nan, 0, 0), split.AddPoint(nan, 0, 0), split.AddPoint(9, 9, 9));
  const txk::AtlasResult result = txk::ComputeAtlas(split.View());
  ExpectCornersKeptAndUVShared(split, result);
  const txk::AtlasResult expected = txk::ComputeAtlas(shared.View());
  EXPECT_EQ(result.NumberOfCharts, expected.NumberOfCharts);
  EXPECT_EQ(result.NumberOfCharts, 6);
  EXPECT_EQ(result.DroppedDegenerate, 2);
  EXPECT_EQ(result.MergedPoints, static_cast<txk::SeamIndex>(shared.Triangles.size()) -
      static_cast<txk::SeamIndex>(shared.Points.size() / 3) + 1);
  EXPECT_EQ(result.UnreferencedPoints, 6);
  EXPECT_NEAR(result.Evaluation.L2, expected.Evaluation.L2, 1e-9);
  EXPECT_NEAR(result.Evaluation.Utilization, expected.Evaluation.Utilization, 1e-9);
}

TEST(Atlas, MaxChartsWidensTheNormalLimit)
{
  const Mesh mesh = UVSphere(24, 48);
  txk::AtlasOptions options;
  options.MaxNormalDeviationDegrees = 10.0;
  const txk::AtlasResult many = txk::ComputeAtlas(mesh.View(), options);
  options.MaxCharts = 12;
  const txk::AtlasResult few = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, many);
  ExpectValidAtlas(mesh, few);
  EXPECT_GT(many.NumberOfCharts, 12);
  EXPECT_LT(few.NumberOfCharts, many.NumberOfCharts);
}

// A sphere without its north cap is a disk but far from flat. Grown as one chart (a normal
// limit of 179 degrees), its conformal map shrinks the southern half to a speck: without the
// stretch limit it stays one chart with a large L2 stretch. With it, the chart is split until
// every piece is within the limit.
TEST(Atlas, ChartsStretchedPastTheLimitAreSplit)
{
  Mesh mesh = UVSphere(24, 48);
  Mesh capless;
  capless.Points = mesh.Points;
  for (std::size_t t = 0; t < mesh.Triangles.size(); t += 3)
  {
    if (mesh.Triangles[t] != 0 && mesh.Triangles[t + 1] != 0 && mesh.Triangles[t + 2] != 0)
    {
      capless.AddTriangle(mesh.Triangles[t], mesh.Triangles[t + 1], mesh.Triangles[t + 2]);
    }
  }
  txk::AtlasOptions options;
  options.MaxNormalDeviationDegrees = 179.0;
  options.TryTighterCharts = false; // one chart set: the one grown with 179 degrees
  options.MaxChartStretch = 0.0;
  const txk::AtlasResult loose = txk::ComputeAtlas(capless.View(), options);
  ExpectValidAtlas(capless, loose);
  EXPECT_EQ(loose.StretchSplits, 0);
  EXPECT_EQ(loose.NumberOfCharts, 1);
  EXPECT_GT(loose.Evaluation.L2, 3.0);
  options.MaxChartStretch = 1.5;
  const txk::AtlasResult split = txk::ComputeAtlas(capless.View(), options);
  ExpectValidAtlas(capless, split);
  EXPECT_GE(split.StretchSplits, 1);
  EXPECT_GT(split.NumberOfCharts, 1);
  ASSERT_EQ(split.Evaluation.Charts.size(), static_cast<std::size_t>(split.NumberOfCharts));
  for (const auto& chart : split.Evaluation.Charts)
  {
    EXPECT_LE(chart.L2, 1.5);
  }
  EXPECT_LT(split.Evaluation.L2, 1.1);
  std::printf("capless sphere: one chart L2 %.3f Linf %.1f; split %d times into %d charts, L2 %.3f "
              "Linf %.2f\n",
    loose.Evaluation.L2, loose.Evaluation.Linf, static_cast<int>(split.StretchSplits),
    static_cast<int>(split.NumberOfCharts), split.Evaluation.L2, split.Evaluation.Linf);
}

// Merges with limits far above MaxChartStretch (MergeMaxStretch 100) stay within it, as every
// merged or attached chart is held to it: on a bumpy sphere the largest chart's L2 is 1.71 to
// 2.37 without MaxChartStretch and 1.08 to 1.13 with 1.2 (measured). The merges on this
// symmetric sphere choose between charts of equal cost, so the rounding picks which: the bumps
// are large enough for the loose merges to pass 1.2 whichever are picked.
TEST(Atlas, MergesStayWithinTheChartStretchLimit)
{
  const Mesh mesh = UVSphere(24, 48, 0.15);
  txk::AtlasOptions options;
  options.Resolution = 128;
  options.MaxNormalDeviationDegrees = 30.0;
  options.MergeMaxStretch = 100.0;
  options.MergeMaxLinf = 1000.0;
  options.MaxChartStretch = 0.0;
  const txk::AtlasResult loose = txk::ComputeAtlas(mesh.View(), options);
  options.MaxChartStretch = 1.2;
  const txk::AtlasResult bounded = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, loose);
  ExpectValidAtlas(mesh, bounded);
  double looseLargest = 0.0, boundedLargest = 0.0;
  for (const auto& chart : loose.Evaluation.Charts)
  {
    looseLargest = std::max(looseLargest, chart.L2);
  }
  for (const auto& chart : bounded.Evaluation.Charts)
  {
    boundedLargest = std::max(boundedLargest, chart.L2);
  }
  EXPECT_GT(looseLargest, 1.2);
  EXPECT_LE(boundedLargest, 1.2);
  EXPECT_GT(bounded.FlatMerges, 0);
  std::printf("merge limits 100: largest chart L2 %.3f (%d charts) without MaxChartStretch, "
              "%.3f (%d charts) with 1.2\n",
    looseLargest, static_cast<int>(loose.NumberOfCharts), boundedLargest,
    static_cast<int>(bounded.NumberOfCharts));
}

// MaxCharts 1 on a sphere: every wider normal limit is tried (82.5, 123.75, 179 degrees) and the
// fewest charts are kept (measured: 2 charts at 123.75 degrees, against 11 without the limit),
// each within the stretch limit; the widest limit is not the one kept. A MaxCharts the charts
// already meet gives the same atlas as none.
TEST(Atlas, MaxChartsKeepsTheFewestChartsFound)
{
  const Mesh mesh = UVSphere(24, 48);
  txk::AtlasOptions options;
  const txk::AtlasResult plain = txk::ComputeAtlas(mesh.View(), options);
  options.MaxCharts = 1;
  const txk::AtlasResult few = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, plain);
  ExpectValidAtlas(mesh, few);
  EXPECT_LT(few.NumberOfCharts, plain.NumberOfCharts);
  EXPECT_GT(few.NormalDeviationDegrees, options.MaxNormalDeviationDegrees);
  EXPECT_LT(few.NormalDeviationDegrees, 179.0);
  for (const auto& chart : few.Evaluation.Charts)
  {
    EXPECT_LE(chart.L2, options.MaxChartStretch);
  }
  std::printf("sphere: %d charts at %.2f degrees, L2 %.3f; MaxCharts 1: %d charts at %.2f "
              "degrees, L2 %.3f\n",
    static_cast<int>(plain.NumberOfCharts), plain.NormalDeviationDegrees, plain.Evaluation.L2,
    static_cast<int>(few.NumberOfCharts), few.NormalDeviationDegrees, few.Evaluation.L2);
  // A MaxCharts the charts already meet changes nothing: here the tighter charts (40 degrees)
  // pack denser, and they are still tried.
  EXPECT_LT(plain.NormalDeviationDegrees, options.MaxNormalDeviationDegrees);
  options.MaxCharts = plain.NumberOfCharts;
  const txk::AtlasResult met = txk::ComputeAtlas(mesh.View(), options);
  EXPECT_EQ(met.NumberOfCharts, plain.NumberOfCharts);
  EXPECT_EQ(met.NormalDeviationDegrees, plain.NormalDeviationDegrees);
  EXPECT_EQ(met.TexelsPerUnit, plain.TexelsPerUnit);
  EXPECT_EQ(met.UV, plain.UV);
}

TEST(Atlas, BadInputIsAnError)
{
  Mesh empty;
  txk::AtlasResult result = txk::ComputeAtlas(empty.View());
  EXPECT_FALSE(result.Success);
  EXPECT_FALSE(result.Error.empty());
  Mesh onlyDegenerate = PlanarSquare(1);
  onlyDegenerate.Triangles = { 0, 1, 1 };
  result = txk::ComputeAtlas(onlyDegenerate.View());
  EXPECT_FALSE(result.Success);
  txk::AtlasOptions options;
  options.MaxNormalDeviationDegrees = 0.0;
  EXPECT_FALSE(txk::ComputeAtlas(PlanarSquare(1).View(), options).Success);
  options = {};
  options.Resolution = 2;
  EXPECT_FALSE(txk::ComputeAtlas(PlanarSquare(1).View(), options).Success);
  // Every L2 stretch is at least 1: a smaller limit would be met by no chart.
  options = {};
  options.MaxChartStretch = 0.5;
  result = txk::ComputeAtlas(PlanarSquare(1).View(), options);
  EXPECT_FALSE(result.Success);
  EXPECT_NE(result.Error.find("stretch"), std::string::npos) << result.Error;
  options.MaxChartStretch = std::nan("");
  EXPECT_FALSE(txk::ComputeAtlas(PlanarSquare(1).View(), options).Success);
  // A gutter larger than the atlas leaves no room for any chart.
  options = {};
  options.Resolution = 16;
  options.GutterTexels = 40;
  result = txk::ComputeAtlas(PlanarSquare(1).View(), options);
  EXPECT_FALSE(result.Success);
  EXPECT_FALSE(result.Error.empty());
  // Finite but astronomic gutters: the texels the charts would cover, in the message, are too
  // many for an integer (converted, they read -9223372036854775808 and the conversion was
  // undefined).
  for (const double gutter : { 1e20, 1e300 })
  {
    options.GutterTexels = gutter;
    result = txk::ComputeAtlas(PlanarSquare(4).View(), options);
    EXPECT_FALSE(result.Success);
    EXPECT_NE(result.Error.find("cover at least"), std::string::npos) << result.Error;
    EXPECT_EQ(result.Error.find('-'), std::string::npos) << result.Error;
  }
}

TEST(AtlasEvaluation, KnownStretchOfAnAffineMap)
{
  // One right triangle (legs 1) mapped to uv with u scaled by 2: singular values of uv -> 3D are
  // 1/2 and 1; after normalization by sqrt(uvArea / area) = sqrt(2): Linf = sqrt(2),
  // L2 = sqrt((1/4 + 1) / 2) * sqrt(2), conformal 2, area 1.
  const double points[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  const double uv[6] = { 0, 0, 0.5, 0, 0, 0.25 };
  const txk::SeamIndex tri[3] = { 0, 1, 2 };
  // Scale uv so that the map is u = 0.5 x, v = 0.25 y: singular values (of uv -> 3D) 2 and 4.
  const txk::AtlasEvaluation eval = txk::EvaluateAtlas(3, points, uv, 1, tri, nullptr);
  const double norm = std::sqrt(0.0625 / 0.5);
  EXPECT_NEAR(eval.Linf, 4.0 * norm, 1e-12);
  EXPECT_NEAR(eval.L2, std::sqrt((4.0 + 16.0) / 2.0) * norm, 1e-12);
  EXPECT_NEAR(eval.Conformal, 2.0, 1e-12);
  EXPECT_NEAR(eval.Area, 1.0, 1e-12);
  EXPECT_NEAR(eval.Utilization, 0.0625, 1e-12);
  EXPECT_EQ(eval.Flipped, 0);
}

TEST(AtlasEvaluation, CountsFlipsOverlapsAndClipsUtilization)
{
  // Two triangles overlapping in uv and one flipped.
  const double points[18] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1 };
  const double uv[12] = { 0, 0, 0.5, 0, 0, 0.5, 0.1, 0.1, 0.6, 0.1, 0.1, 0.6 };
  const txk::SeamIndex tris[9] = { 0, 1, 2, 3, 4, 5, 0, 2, 1 };
  const std::int32_t charts[3] = { 0, 1, 2 };
  const txk::AtlasEvaluation eval = txk::EvaluateAtlas(6, points, uv, 3, tris, charts);
  EXPECT_EQ(eval.Flipped, 1);
  // 0-1 overlap, 0-2 coincide (interiors intersect), 1-2 overlap.
  EXPECT_EQ(eval.OverlappingPairs, 3);
  EXPECT_EQ(eval.OverlappingCharts, 3);
  EXPECT_TRUE(std::isinf(eval.Triangles[2].L2));
  // Triangles sharing only an edge do not overlap.
  const double uv2[8] = { 0, 0, 1, 0, 1, 1, 0, 1 };
  const double points2[12] = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
  const txk::SeamIndex tris2[6] = { 0, 1, 2, 0, 2, 3 };
  const txk::AtlasEvaluation square = txk::EvaluateAtlas(4, points2, uv2, 2, tris2, nullptr);
  EXPECT_EQ(square.OverlappingPairs, 0);
  EXPECT_NEAR(square.Utilization, 1.0, 1e-12);
  // Half of this triangle is outside the unit square.
  const double uv3[6] = { 0.5, 0, 1.5, 0, 0.5, 1 };
  const txk::AtlasEvaluation clipped = txk::EvaluateAtlas(3, points2, uv3, 1, tris2, nullptr);
  EXPECT_NEAR(clipped.Utilization, 0.5 - 0.125, 1e-12);
}

// EvaluateAtlas takes any parameterization: a triangle with an index out of range or a
// non-finite corner (3D or uv) is not evaluated. It counts as flipped (it has no usable uv
// area), gets infinite distortion, and is left out of every sum and of the overlap search,
// which must not read past the arrays (the sanitizer build checks that).
TEST(AtlasEvaluation, TrianglesWithBadIndicesOrNonFiniteCornersAreLeftOut)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Vertices 0-5 as in CountsFlipsOverlapsAndClipsUtilization; 6 has a NaN u, 7 an infinite u,
  // 8 a NaN 3D point.
  const double points[27] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0, 0, 0, 0,
    0, nan, 0, 0 };
  const double uv[18] = { 0, 0, 0.5, 0, 0, 0.5, 0.1, 0.1, 0.6, 0.1, 0.1, 0.6, nan, 0.2, inf, 0.3,
    0.05, 0.05 };
  // Triangles 0 and 1 overlap. Then: an index past the vertices, a negative one, the NaN u, the
  // infinite u, the NaN point; where their corners are usable, each overlaps triangle 0.
  const txk::SeamIndex triangles[21] = { 0, 1, 2, 3, 4, 5, 0, 1, 99, -1, 1, 2, 6, 1, 2, 0, 7, 2,
    8, 1, 2 };
  const std::int32_t charts[7] = { 0, 1, 2, 3, 4, 5, 6 };
  const txk::AtlasEvaluation eval = txk::EvaluateAtlas(9, points, uv, 7, triangles, charts);
  EXPECT_EQ(eval.Flipped, 5);
  EXPECT_EQ(eval.OverlappingPairs, 1);
  EXPECT_EQ(eval.OverlappingCharts, 1);
  for (int t = 2; t < 7; ++t)
  {
    EXPECT_TRUE(std::isinf(eval.Triangles[t].L2)) << t;
  }
  // Only triangles 0 and 1 count: each covers 0.125 of the square.
  EXPECT_NEAR(eval.UVArea, 0.25, 1e-12);
  EXPECT_NEAR(eval.Utilization, 0.25, 1e-12);
  EXPECT_NEAR(eval.SurfaceArea, 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(eval.L2) && std::isfinite(eval.Linf) && std::isfinite(eval.Area));
}

// The distortions depend on the triangle's shape, not on where it is: far from the origin, in
// 3D or in uv, they equal those of the same triangle moved to the origin. (The copy is exact:
// the differences of nearby doubles are. Computed from the corners instead of the edges, the
// conformal distortion at 1e12 was 0.4% off.)
TEST(AtlasEvaluation, FarFromTheOriginMeasuresAsAtTheOrigin)
{
  const double shape[9] = { 0.1234567, 0.2345678, 0.3456789, 0.1434567, 0.2355678, 0.3476789,
    0.1244567, 0.2545678, 0.3406789 };
  const double shapeUV[6] = { 0.1113, 0.2117, 0.1339, 0.2151, 0.1171, 0.2397 };
  const txk::SeamIndex tri[3] = { 0, 1, 2 };
  for (const double offset : { 1e4, 1e8, 1e12 })
  {
    for (const double uvOffset : { 0.0, 1e7 })
    {
      double points[9], uv[6], movedPoints[9], movedUV[6];
      for (int i = 0; i < 9; ++i)
      {
        points[i] = shape[i] + offset * (1.0 + 0.1 * (i % 3));
      }
      for (int i = 0; i < 6; ++i)
      {
        uv[i] = shapeUV[i] + uvOffset;
      }
      for (int i = 0; i < 9; ++i)
      {
        movedPoints[i] = points[i] - points[i % 3];
      }
      for (int i = 0; i < 6; ++i)
      {
        movedUV[i] = uv[i] - uv[i % 2];
      }
      SCOPED_TRACE(
        "3D offset " + std::to_string(offset) + ", uv offset " + std::to_string(uvOffset));
      const txk::AtlasEvaluation far = txk::EvaluateAtlas(3, points, uv, 1, tri, nullptr);
      const txk::AtlasEvaluation moved =
        txk::EvaluateAtlas(3, movedPoints, movedUV, 1, tri, nullptr);
      ASSERT_EQ(far.Flipped, 0);
      ASSERT_GT(moved.Conformal, 1.01); // a distorted triangle: the comparison means something
      EXPECT_NEAR(far.L2, moved.L2, 1e-12 * moved.L2);
      EXPECT_NEAR(far.Linf, moved.Linf, 1e-12 * moved.Linf);
      EXPECT_NEAR(far.Conformal, moved.Conformal, 1e-12 * moved.Conformal);
      EXPECT_NEAR(far.Area, moved.Area, 1e-12);
    }
  }
}

// Overlaps are found as deep far from the origin as near it: the touching tolerance is relative
// to the triangles' size, not to their distance from the origin (at uv 1e7 overlaps 1e-2 deep
// were taken for touching). Triangles sharing an edge or touching along a line still do not
// overlap there.
TEST(AtlasEvaluation, OverlapsFarFromTheOriginAreFoundAsNearIt)
{
  // Triangle 0: (0,0), (1,0), (0,1). Triangle 1 overlaps its corner at the origin `depth` deep
  // (u + v < depth); 2 shares its edge from (1,0) to (0,1); 3 touches its bottom edge from below.
  const double points[36] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0, 2, 1, 0,
    2, 0, 1, 2, 0, 0, 3, 1, 0, 3, 0, 1, 3 };
  const txk::SeamIndex triangles[12] = { 0, 1, 2, 3, 4, 5, 1, 6, 2, 9, 10, 11 };
  for (const double offset : { 0.0, 1e3, 1e7 })
  {
    for (const double depth : { 1e-2, 1e-6 })
    {
      SCOPED_TRACE("offset " + std::to_string(offset) + ", depth " + std::to_string(depth));
      const double corners[24] = { 0, 0, 1, 0, 0, 1, depth - 1, 0, depth, 0, depth - 1, 1, 1, 1,
        0, 0, 0, 0, 0.2, 0, 0.5, -1, 0.8, 0 };
      double uv[24];
      for (int i = 0; i < 24; ++i)
      {
        uv[i] = corners[i] + offset;
      }
      const txk::AtlasEvaluation eval = txk::EvaluateAtlas(12, points, uv, 4, triangles, nullptr);
      EXPECT_EQ(eval.Flipped, 0);
      EXPECT_EQ(eval.OverlappingPairs, 1);
    }
  }
}

// The overlap search against every pair tested alone, on triangle sets it treats specially: fans
// around hubs (a vertex of 32 or more triangles: their pairs come from sorting their cones)
// whose wedges overlap at random, cross the half turn, are flipped, repeated or without area;
// triangles of two hubs; long slivers (entered in the cells they touch, not their boxes); and a
// random soup. Each triangle is its own chart, so OverlappingCharts counts the distinct pairs.
TEST(AtlasEvaluation, OverlapSearchFindsThePairsEveryPairTestFinds)
{
  std::mt19937_64 random(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Soup
  {
    std::vector<double> UV;
    std::vector<txk::SeamIndex> Triangles;
    txk::SeamIndex Add(double u, double v)
    {
      this->UV.insert(this->UV.end(), { u, v });
      return static_cast<txk::SeamIndex>(this->UV.size() / 2) - 1;
    }
  };
  auto fan = [&](Soup& soup, txk::SeamIndex hub, int count, double spread, double turnShare) {
    const double hu = soup.UV[2 * hub], hv = soup.UV[2 * hub + 1];
    for (int k = 0; k < count; ++k)
    {
      // Mostly a clean fan (wedges side by side), some wedges anywhere and wide.
      const double start = unit(random) < turnShare ? 2.0 * Pi * k / count - Pi
                                                    : 2.0 * Pi * unit(random) - Pi;
      const double width = unit(random) < turnShare ? 2.0 * Pi / count : spread * unit(random);
      const double r1 = 0.1 + 0.3 * unit(random), r2 = 0.1 + 0.3 * unit(random);
      const txk::SeamIndex p = soup.Add(hu + r1 * std::cos(start), hv + r1 * std::sin(start));
      const txk::SeamIndex q =
        soup.Add(hu + r2 * std::cos(start + width), hv + r2 * std::sin(start + width));
      const double pick = unit(random);
      if (pick < 0.1)
      {
        soup.Triangles.insert(soup.Triangles.end(), { hub, q, p }); // flipped
      }
      else if (pick < 0.13)
      {
        soup.Triangles.insert(soup.Triangles.end(), { hub, p, q });
        soup.Triangles.insert(soup.Triangles.end(), { p, q, hub }); // the same, repeated
      }
      else if (pick < 0.15)
      {
        const txk::SeamIndex middle =
          soup.Add(0.5 * (hu + soup.UV[2 * p]), 0.5 * (hv + soup.UV[2 * p + 1]));
        soup.Triangles.insert(soup.Triangles.end(), { hub, middle, p }); // no area
      }
      else
      {
        soup.Triangles.insert(soup.Triangles.end(), { hub, p, q });
      }
    }
  };
  std::vector<std::pair<std::string, Soup>> soups;
  for (const double turnShare : { 1.0, 0.9, 0.5, 0.0 })
  {
    Soup soup;
    fan(soup, soup.Add(0.5, 0.5), 120, 1.5, turnShare);
    soups.emplace_back("one hub, clean share " + std::to_string(turnShare), soup);
  }
  {
    Soup soup; // two hubs close enough for their fans to overlap, and triangles joining them
    const txk::SeamIndex a = soup.Add(0.4, 0.5), b = soup.Add(0.7, 0.5);
    fan(soup, a, 80, 1.0, 0.8);
    fan(soup, b, 80, 1.0, 0.8);
    for (int k = 0; k < 40; ++k)
    {
      const txk::SeamIndex c = soup.Add(0.55 + 0.1 * (unit(random) - 0.5), unit(random));
      soup.Triangles.insert(soup.Triangles.end(), { a, b, c });
    }
    soups.emplace_back("two hubs", soup);
  }
  {
    Soup soup; // slivers across the square, some crossing each other
    for (int k = 0; k < 150; ++k)
    {
      const double u0 = unit(random), v0 = unit(random), u1 = unit(random), v1 = unit(random);
      const double w = 1e-3 * unit(random);
      const txk::SeamIndex p = soup.Add(u0, v0), q = soup.Add(u1, v1), r = soup.Add(u1 + w, v1 + w);
      soup.Triangles.insert(soup.Triangles.end(), { p, q, r });
    }
    soups.emplace_back("slivers", soup);
  }
  {
    Soup soup; // small triangles anywhere
    for (int k = 0; k < 300; ++k)
    {
      const double u = unit(random), v = unit(random), size = 0.1 * unit(random);
      const txk::SeamIndex p = soup.Add(u, v), q = soup.Add(u + size * unit(random), v);
      const txk::SeamIndex r = soup.Add(u + size * (unit(random) - 0.5), v + size * unit(random));
      soup.Triangles.insert(soup.Triangles.end(), { p, q, r });
    }
    soups.emplace_back("soup", soup);
  }
  for (const auto& [name, soup] : soups)
  {
    SCOPED_TRACE(name);
    const auto numVertices = static_cast<txk::SeamIndex>(soup.UV.size() / 2);
    const auto numTriangles = static_cast<txk::SeamIndex>(soup.Triangles.size() / 3);
    std::vector<double> points(3 * static_cast<std::size_t>(numVertices), 0.0);
    for (txk::SeamIndex v = 0; v < numVertices; ++v)
    {
      points[3 * v] = soup.UV[2 * v];
      points[3 * v + 1] = soup.UV[2 * v + 1];
    }
    std::vector<std::int32_t> charts(static_cast<std::size_t>(numTriangles));
    std::iota(charts.begin(), charts.end(), 0);
    const txk::AtlasEvaluation eval = txk::EvaluateAtlas(numVertices, points.data(),
      soup.UV.data(), numTriangles, soup.Triangles.data(), charts.data());
    txk::SeamIndex expected = 0;
    for (txk::SeamIndex a = 0; a < numTriangles; ++a)
    {
      for (txk::SeamIndex b = a + 1; b < numTriangles; ++b)
      {
        txk::SeamIndex pair[6];
        std::copy_n(soup.Triangles.begin() + 3 * a, 3, pair);
        std::copy_n(soup.Triangles.begin() + 3 * b, 3, pair + 3);
        expected += txk::EvaluateAtlas(numVertices, points.data(), soup.UV.data(), 2, pair, nullptr)
                      .OverlappingPairs;
      }
    }
    EXPECT_EQ(eval.OverlappingPairs, expected);
    EXPECT_EQ(eval.OverlappingCharts, expected);
    if (name == "one hub, clean share 1.000000")
    {
      EXPECT_LT(expected, 60); // mostly a clean fan: the repeats and flips overlap
    }
    else
    {
      EXPECT_GT(expected, 0);
    }
  }
}

// Finite corners near both ends of the double range: the overlap search's grid spans a box wider
// than the range (it crashed, asking for a grid of a NaN size), and a triangle whose own uv
// extent overflows, though its area does not, is not evaluated, like one whose area overflows.
TEST(AtlasEvaluation, CornersNearTheEndOfTheDoubleRange)
{
  const double far = 1.5e308, thin = 1e294; // thin: about 50 ulps at far
  // Triangle 0 (vertices 0-2) and 1 (3-5) overlap near the origin; 2 (6-8) and 3 (9-11) are
  // slivers near +far and -far; 4 (0, 12, 13) reaches from -far to +far with an area of 2e8.
  const double uv[28] = { 0, 0, 0.5, 0, 0, 0.5, 0.1, 0.1, 0.6, 0.1, 0.1, 0.6, far, 0, far + thin, 0,
    far, 1, -far - thin, 0, -far, 0, -far, 1, far, 1e-300, -far, 2e-300 };
  const double points[42] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0, 0, 1, 0,
    0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 1, 0, 1, 1 };
  const txk::SeamIndex triangles[15] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0, 12, 13 };
  const std::int32_t charts[5] = { 0, 1, 2, 3, 4 };
  const txk::AtlasEvaluation eval = txk::EvaluateAtlas(14, points, uv, 5, triangles, charts);
  // Triangle 4 alone is left out; the slivers are evaluated, each with about thin / 2 of uv area
  // (far + thin rounds to a multiple of 2^971).
  EXPECT_EQ(eval.Flipped, 1);
  EXPECT_TRUE(std::isinf(eval.Triangles[4].L2));
  ASSERT_EQ(eval.Charts.size(), 5U);
  EXPECT_NEAR(eval.Charts[2].UVArea, 0.5 * thin, 0.02 * thin);
  EXPECT_NEAR(eval.Charts[3].UVArea, 0.5 * thin, 0.02 * thin);
  EXPECT_EQ(eval.Charts[4].UVArea, 0.0);
  EXPECT_EQ(eval.OverlappingPairs, 1);
  EXPECT_EQ(eval.OverlappingCharts, 1);
  // The slivers lie outside the square: only triangles 0 and 1 cover it, 0.125 each.
  EXPECT_NEAR(eval.Utilization, 0.25, 1e-12);
}

// Chart ids index AtlasEvaluation::Charts: an id past the triangle count (here the largest
// int32) or negative counts as no chart, rather than sizing the array by it or writing past it.
TEST(AtlasEvaluation, ChartIdsOutsideTheTriangleCountAreNoChart)
{
  const double points[18] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1 };
  const double uv[12] = { 0, 0, 0.5, 0, 0, 0.5, 0.6, 0.6, 0.9, 0.6, 0.6, 0.9 };
  const txk::SeamIndex triangles[9] = { 0, 1, 2, 3, 4, 5, 0, 1, 2 };
  const std::int32_t charts[3] = { 1, std::numeric_limits<std::int32_t>::max(), -5 };
  const txk::AtlasEvaluation eval = txk::EvaluateAtlas(6, points, uv, 3, triangles, charts);
  ASSERT_EQ(eval.Charts.size(), 2U);
  EXPECT_EQ(eval.Charts[0].NumberOfTriangles, 0);
  EXPECT_EQ(eval.Charts[1].NumberOfTriangles, 1);
  EXPECT_NEAR(eval.Charts[1].UVArea, 0.125, 1e-12);
  // Triangles 0 and 2 coincide: their ids still name the pair.
  EXPECT_EQ(eval.OverlappingPairs, 1);
  EXPECT_EQ(eval.OverlappingCharts, 1);
}

namespace
{
// An open prism of `sides` flat sides (a low-poly leg) along z, `rings` rows of quads long.
Mesh Prism(int sides, int rings, double radius, double length)
{
  Mesh mesh;
  for (int r = 0; r <= rings; ++r)
  {
    for (int s = 0; s < sides; ++s)
    {
      const double phi = 2 * Pi * s / sides;
      mesh.AddPoint(radius * std::cos(phi), radius * std::sin(phi), length * r / rings);
    }
  }
  for (int r = 0; r < rings; ++r)
  {
    for (int s = 0; s < sides; ++s)
    {
      const txk::SeamIndex a = r * sides + s, b = r * sides + (s + 1) % sides, c = a + sides,
                           d = b + sides;
      mesh.AddTriangle(a, b, d);
      mesh.AddTriangle(a, d, c);
    }
  }
  return mesh;
}
} // namespace

// Eight thin hexagonal legs: region growing gives one strip per side (their normals are 60
// degrees apart), each only a few texels wide against a 4-texel gutter. Merging neighbouring
// strips unrolls part of each leg into one wider strip (a prism is developable, so without
// stretch); it must never flip or overlap a triangle and never close a leg into a ring (not a
// disk). Here the merged charts pack much denser (measured: 16 charts covering 73% against 26
// covering 58%), so the coarse comparison must pick them.
TEST(Atlas, ThinStripsMergeIntoWiderChartsWithoutFlips)
{
  const Mesh leg = Prism(6, 8, 0.05, 2.0);
  Mesh mesh;
  for (int k = 0; k < 8; ++k)
  {
    AppendMoved(mesh, leg, 1.0 * k, 0.0, 0.0);
  }
  txk::AtlasOptions options;
  options.Resolution = 256;
  // 40: under the sides' 60 degrees, and MergeSmallCharts' cone (1.5 x 40) does not exceed them.
  options.MaxNormalDeviationDegrees = 40.0;
  options.MergeFlattenedCharts = false;
  const txk::AtlasResult apart = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, apart);
  EXPECT_EQ(apart.FlatMerges, 0);
  options.MergeFlattenedCharts = true;
  const txk::AtlasResult merged = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, merged);
  EXPECT_GT(merged.FlatMerges, 0);
  EXPECT_LT(merged.NumberOfCharts, apart.NumberOfCharts);
  // At most five of a leg's six sides in one chart: all six would be a ring.
  EXPECT_GE(merged.NumberOfCharts, 2 * 8);
  EXPECT_GE(merged.Evaluation.Utilization, apart.Evaluation.Utilization);
  EXPECT_GE(merged.TexelsPerUnit, apart.TexelsPerUnit);
  // Flat sides unrolled: no stretch in any chart.
  EXPECT_LT(merged.Evaluation.L2, 1.0 + 1e-6);
  for (const auto& chart : merged.Evaluation.Charts)
  {
    EXPECT_LE(chart.L2, options.MergeMaxStretch);
    EXPECT_LE(chart.Linf, options.MergeMaxLinf);
  }
  EXPECT_GE(ClosestChartDistance(merged, options.Resolution, 4.0), 4.0 - 1e-6);
}

// A curved, bumpy surface at a resolution where its charts are small against the gutter:
// merges are tried on curved unions; every union kept must be free of flips and overlaps and
// within the stretch limits.
TEST(Atlas, MergingCurvedChartsNeverFlipsOrStretches)
{
  const Mesh mesh = UVSphere(24, 48, 0.1);
  txk::AtlasOptions options;
  options.Resolution = 128;
  options.MaxNormalDeviationDegrees = 25.0;
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, result);
  options.MergeFlattenedCharts = false;
  const txk::AtlasResult apart = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, apart);
  // Measured: 90 charts covering 29% apart, 12 covering 43% merged.
  EXPECT_GT(result.FlatMerges, 0);
  EXPECT_LT(result.NumberOfCharts, apart.NumberOfCharts);
  EXPECT_GT(result.TexelsPerUnit, apart.TexelsPerUnit);
  EXPECT_GT(result.Evaluation.Utilization, apart.Evaluation.Utilization);
  for (const auto& chart : result.Evaluation.Charts)
  {
    EXPECT_LE(chart.Linf, options.MergeMaxLinf + 1e-9);
  }
  EXPECT_LT(result.Evaluation.L2, 1.1);
}

// A flat chevron of two long quads (4 triangles, under the 8 of the general low-fill rule):
// large enough in texels, so it is split into its two straight arms, and the arms are not
// merged back (their union's rectangle costs more than the two thin ones).
TEST(Atlas, SmallBentStripIsSplitWhenLargeInTexels)
{
  Mesh mesh;
  const txk::SeamIndex o = mesh.AddPoint(0, 0, 0), a = mesh.AddPoint(10, 0, 0),
                       b = mesh.AddPoint(10, 1, 0), c = mesh.AddPoint(1, 1, 0),
                       d = mesh.AddPoint(1, 10, 0), e = mesh.AddPoint(0, 10, 0);
  mesh.AddTriangle(o, a, b);
  mesh.AddTriangle(o, b, c);
  mesh.AddTriangle(o, c, d);
  mesh.AddTriangle(o, d, e);
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View());
  ExpectValidAtlas(mesh, result);
  EXPECT_GE(result.FillSplits, 1);
  EXPECT_EQ(result.NumberOfCharts, 2);
  EXPECT_LT(result.Evaluation.L2, 1.0 + 1e-6);
  // The same chevron a thousand times smaller in a mesh with a large square: a few texels
  // at most, where a split would only add gutter, so it stays whole.
  Mesh tiny = PlanarSquare(4);
  Mesh chevron = mesh;
  for (double& x : chevron.Points)
  {
    x *= 1e-3;
  }
  AppendMoved(tiny, chevron, 5.0, 0.0, 0.0);
  const txk::AtlasResult small = txk::ComputeAtlas(tiny.View());
  ExpectValidAtlas(tiny, small);
  EXPECT_EQ(small.FillSplits, 0);
  EXPECT_EQ(small.NumberOfCharts, 2);
}

// L-shaped charts at a resolution where their masks span several 64-cell words and rows of
// 64 (the quarter turns are made by 64 x 64 bit-block transposes): every turn keeps the
// gutter, the turns are used, and the packing is reproducible.
TEST(Atlas, TurnedMasksWiderThanAWordKeepTheGutter)
{
  const Mesh mesh = TurnedLs(6, 0.05, [](int) { return 1.0; });
  txk::AtlasOptions options;
  options.Resolution = 1024;
  options.MipLevels = 3; // an 8-texel gutter
  const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, result);
  EXPECT_EQ(result.NumberOfCharts, 6);
  // Each L is some 400 texels across (measured): its masks span several words and 64-row
  // blocks.
  EXPECT_GT(result.TexelsPerUnit * 2.0, 128.0);
  const double closest = ClosestChartDistance(result, options.Resolution, 8.0);
  EXPECT_GE(closest, 8.0 - 1e-6);
  EXPECT_LT(closest, 12.0);
  EXPECT_GE(FootQuadrants(result, 6), 2U);
  EXPECT_GT(result.Evaluation.Utilization, 0.4);
  const txk::AtlasResult again = txk::ComputeAtlas(mesh.View(), options);
  ASSERT_TRUE(again.Success);
  EXPECT_EQ(again.UV, result.UV);
}

// A chart so long that it alone bounds the packing (whole, a strip 20 times longer than wide
// covered 4.9% of the atlas) is cut across its length into disks that pack side by side
// (measured: 4 to 1000 times longer than wide, 78-98% covered).
TEST(Atlas, LongChartsAreCutToPackDenser)
{
  for (const double length : { 4.0, 8.0, 20.0, 100.0, 1000.0 })
  {
    SCOPED_TRACE(length);
    // Up to 250 columns (the distance check below compares every pair of charts' triangles).
    const Mesh strip = PlanarGrid(length, static_cast<int>(std::min(250.0, 5.0 * length)), 4);
    txk::AtlasOptions options;
    const txk::AtlasResult result = txk::ComputeAtlas(strip.View(), options);
    ExpectValidAtlas(strip, result);
    EXPECT_GT(result.LongChartCuts, 0);
    EXPECT_GT(result.NumberOfCharts, 1);
    EXPECT_GT(result.Evaluation.Utilization, 0.65);
    EXPECT_LT(result.Evaluation.L2, 1.0 + 1e-6);
    EXPECT_GE(ClosestChartDistance(result, options.Resolution, 4.0), 4.0 - 1e-6);
    // With MaxCharts, no more charts than it allows: fewer, longer pieces, or the chart whole.
    options.MaxCharts = 1;
    const txk::AtlasResult one = txk::ComputeAtlas(strip.View(), options);
    ExpectValidAtlas(strip, one);
    EXPECT_EQ(one.NumberOfCharts, 1);
    EXPECT_EQ(one.LongChartCuts, 0);
    if (result.NumberOfCharts > 3)
    {
      options.MaxCharts = 3;
      const txk::AtlasResult three = txk::ComputeAtlas(strip.View(), options);
      ExpectValidAtlas(strip, three);
      EXPECT_LE(three.NumberOfCharts, 3);
      EXPECT_EQ(three.LongChartCuts, 1);
      // Measured: 20, 100 and 1000 times longer than wide: 42.6%, 8.7%, 0.87% (whole: 4.9%, 1%,
      // 0.1%).
      EXPECT_GT(three.Evaluation.Utilization, 2.0 * one.Evaluation.Utilization);
    }
  }
  // A flat half ring 10 units across and 1 wide: its pieces are arcs, cut again while they
  // fill little of their rectangles.
  Mesh arc;
  const int segments = 120;
  for (int s = 0; s <= segments; ++s)
  {
    const double a = Pi * s / segments;
    for (const double r : { 9.5, 10.0, 10.5 })
    {
      arc.AddPoint(r * std::cos(a), r * std::sin(a), 0.0);
    }
  }
  for (int s = 0; s < segments; ++s)
  {
    for (int k = 0; k < 2; ++k)
    {
      const txk::SeamIndex a = 3 * s + k, b = a + 3;
      arc.AddTriangle(a, b, b + 1);
      arc.AddTriangle(a, b + 1, a + 1);
    }
  }
  const txk::AtlasResult arcAtlas = txk::ComputeAtlas(arc.View(), txk::AtlasOptions{});
  ExpectValidAtlas(arc, arcAtlas);
  EXPECT_GT(arcAtlas.LongChartCuts, 0);
  EXPECT_GT(arcAtlas.Evaluation.Utilization, 0.6); // measured: 7 charts, 68%
  // Twice as long as wide: halves side by side are as long again, so the cut is not kept.
  const Mesh twoByOne = PlanarGrid(2.0, 20, 10);
  const txk::AtlasResult whole = txk::ComputeAtlas(twoByOne.View(), txk::AtlasOptions{});
  ExpectValidAtlas(twoByOne, whole);
  EXPECT_EQ(whole.NumberOfCharts, 1);
  EXPECT_EQ(whole.LongChartCuts, 0);
  EXPECT_GT(whole.Evaluation.Utilization, 0.48);
}

// TryTighterCharts: a smooth sphere's few large charts cost little in gutters, so charts grown
// with a deviation 1.375 times smaller are tried too; under 64 charts both sets are packed in
// full, so the kept one packs at least as densely as the looser one alone, and its deviation is
// one of the two. With MaxCharts (which may widen the deviation) nothing is retried.
TEST(Atlas, TighterChartsAreKeptOnlyWhereTheyPackDenser)
{
  const Mesh mesh = UVSphere(40, 80, 0.0);
  txk::AtlasOptions options;
  options.TryTighterCharts = false;
  const txk::AtlasResult loose = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, loose);
  EXPECT_EQ(loose.NormalDeviationDegrees, options.MaxNormalDeviationDegrees);
  options.TryTighterCharts = true;
  const txk::AtlasResult best = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, best);
  ASSERT_LT(best.NumberOfCharts, 64);
  EXPECT_GE(best.TexelsPerUnit, loose.TexelsPerUnit);
  EXPECT_TRUE(best.NormalDeviationDegrees == options.MaxNormalDeviationDegrees ||
    std::abs(best.NormalDeviationDegrees - options.MaxNormalDeviationDegrees / 1.375) < 1e-12);
  EXPECT_LT(best.Evaluation.L2, 1.1);
  options.MaxCharts = 1000;
  const txk::AtlasResult limited = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, limited);
  EXPECT_EQ(limited.NormalDeviationDegrees, options.MaxNormalDeviationDegrees);
}

namespace
{
// A ParallelFor on `threads` std::threads, each given one contiguous piece of [0, n).
txk::ParallelFor ThreadedLoop(int threads, int* calls = nullptr)
{
  return [threads, calls](txk::SeamIndex n,
           const std::function<void(txk::SeamIndex, txk::SeamIndex)>& body) {
    if (calls)
    {
      ++*calls;
    }
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k)
    {
      const txk::SeamIndex begin = n * k / threads, end = n * (k + 1) / threads;
      if (begin < end)
      {
        pool.emplace_back(body, begin, end);
      }
    }
    for (std::thread& thread : pool)
    {
      thread.join();
    }
  };
}

// Thin flat rings side by side: each is one chart that is not a disk, and its halves and
// quarters fill little of their rectangles, so they keep being split for the packing.
Mesh ThinRings(int rings, int segments)
{
  Mesh mesh;
  for (int r = 0; r < rings; ++r)
  {
    const double cx = 3.0 * r;
    std::vector<txk::SeamIndex> inner, outer;
    for (int s = 0; s < segments; ++s)
    {
      const double a = 2.0 * Pi * s / segments;
      inner.push_back(mesh.AddPoint(cx + 0.95 * std::cos(a), 0.95 * std::sin(a), 0.0));
      outer.push_back(mesh.AddPoint(cx + std::cos(a), std::sin(a), 0.0));
    }
    for (int s = 0; s < segments; ++s)
    {
      const int n = (s + 1) % segments;
      mesh.AddTriangle(inner[s], outer[s], outer[n]);
      mesh.AddTriangle(inner[s], outer[n], inner[n]);
    }
  }
  return mesh;
}

void ExpectSameAtlas(const txk::AtlasResult& a, const txk::AtlasResult& b)
{
  ASSERT_EQ(a.Success, b.Success);
  EXPECT_EQ(a.NumberOfCharts, b.NumberOfCharts);
  EXPECT_EQ(a.DiskSplits, b.DiskSplits);
  EXPECT_EQ(a.FlipSplits, b.FlipSplits);
  EXPECT_EQ(a.PlanarFallbacks, b.PlanarFallbacks);
  EXPECT_EQ(a.FillSplits, b.FillSplits);
  EXPECT_EQ(a.FlatMerges, b.FlatMerges);
  EXPECT_EQ(a.TexelsPerUnit, b.TexelsPerUnit);
  EXPECT_EQ(a.ChartOfTriangle, b.ChartOfTriangle);
  EXPECT_EQ(a.Triangles, b.Triangles);
  EXPECT_EQ(a.VertexSource, b.VertexSource);
  EXPECT_EQ(a.UV, b.UV); // bit for bit
}
} // namespace

TEST(Atlas, ParallelFlatteningGivesTheSameAtlas)
{
  // Disk splits (open cylinders), flip fallbacks and splits (the bumpy sphere), fill splits
  // (the bent strip of rings), on 1 to 5 threads.
  Mesh mesh = UVSphere(30, 60, 0.12);
  const Mesh tube = Cylinder(12, 48);
  const txk::SeamIndex offset = static_cast<txk::SeamIndex>(mesh.Points.size() / 3);
  for (std::size_t i = 0; i < tube.Points.size(); i += 3)
  {
    mesh.AddPoint(tube.Points[i] + 4.0, tube.Points[i + 1], tube.Points[i + 2]);
  }
  for (std::size_t i = 0; i < tube.Triangles.size(); i += 3)
  {
    mesh.AddTriangle(
      tube.Triangles[i] + offset, tube.Triangles[i + 1] + offset, tube.Triangles[i + 2] + offset);
  }
  txk::AtlasOptions options;
  const txk::AtlasResult serial = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, serial);
  EXPECT_GT(serial.DiskSplits, 0);
  for (int threads = 1; threads <= 5; threads += 2)
  {
    SCOPED_TRACE(threads);
    int calls = 0;
    options.Parallel = ThreadedLoop(threads, &calls);
    const txk::AtlasResult parallel = txk::ComputeAtlas(mesh.View(), options);
    EXPECT_GE(calls, 1);
    ExpectSameAtlas(serial, parallel);
  }
  // With the rigid refinement too.
  options.Parallel = nullptr;
  options.RigidIterations = 5;
  const txk::AtlasResult rigidSerial = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, rigidSerial);
  options.Parallel = ThreadedLoop(3);
  ExpectSameAtlas(rigidSerial, txk::ComputeAtlas(mesh.View(), options));
}

// The chart sets that are both packed (tighter and looser charts, merged and unmerged ones:
// estimates and full packings) are packed at the same time when there are threads, with the
// same atlas as one after the other.
TEST(Atlas, ParallelPackingGivesTheSameAtlas)
{
  const Mesh sphere = UVSphere(40, 80, 0.0); // few large charts: tighter ones are tried
  const Mesh leg = Prism(6, 8, 0.05, 2.0);
  Mesh legs; // thin sides that merge: merged and unmerged charts are estimated
  for (int k = 0; k < 8; ++k)
  {
    AppendMoved(legs, leg, 1.0 * k, 0.0, 0.0);
  }
  for (const Mesh* mesh : std::array<const Mesh*, 2>{ &sphere, &legs })
  {
    SCOPED_TRACE(mesh == &sphere ? "sphere" : "legs");
    txk::AtlasOptions options;
    if (mesh == &legs)
    {
      options.Resolution = 256;
      options.MaxNormalDeviationDegrees = 40.0; // as in ThinStripsMergeIntoWiderChartsWithoutFlips
    }
    const txk::AtlasResult serial = txk::ComputeAtlas(mesh->View(), options);
    ExpectValidAtlas(*mesh, serial);
    std::mutex sizesMutex;
    std::vector<txk::SeamIndex> sizes;
    const txk::ParallelFor threads = ThreadedLoop(2);
    options.Parallel = [&](txk::SeamIndex n,
                         const std::function<void(txk::SeamIndex, txk::SeamIndex)>& body) {
      {
        const std::lock_guard<std::mutex> lock(sizesMutex);
        sizes.push_back(n);
      }
      threads(n, body);
    };
    const txk::AtlasResult parallel = txk::ComputeAtlas(mesh->View(), options);
    // Two chart sets packed side by side (flattening spreads 1 or 8 connected parts).
    EXPECT_NE(std::find(sizes.begin(), sizes.end(), 2), sizes.end());
    ExpectSameAtlas(serial, parallel);
  }
}

TEST(Atlas, ParallelFlatteningKeepsTheSharedFillSplitBudget)
{
  // Rings split into ever thinner arcs use up the fill-split budget (twice the charts), which
  // the parallel pass cannot share: it flattens again one chart after another, to the same end.
  const Mesh mesh = ThinRings(6, 96);
  txk::AtlasOptions options;
  const txk::AtlasResult serial = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, serial);
  EXPECT_EQ(serial.FillSplits, 2 * 6); // the budget: one chart per ring
  options.Parallel = ThreadedLoop(3);
  ExpectSameAtlas(serial, txk::ComputeAtlas(mesh.View(), options));
}

TEST(Atlas, ProgressRisesToOneAndChangesNothing)
{
  // A bumpy sphere of 12,800 triangles: six flattening slices of 2,000 triangles or more,
  // on one thread and on three, and with MaxCharts (more flattenings, each with its own span).
  const Mesh mesh = UVSphere(80, 80, 0.12);
  for (const int threads : { 0, 3 })
  {
    for (const int maxCharts : { 0, 20 })
    {
      SCOPED_TRACE(testing::Message() << threads << " threads, MaxCharts " << maxCharts);
      txk::AtlasOptions options;
      options.MaxCharts = maxCharts;
      if (threads > 0)
      {
        options.Parallel = ThreadedLoop(threads);
      }
      const txk::AtlasResult quiet = txk::ComputeAtlas(mesh.View(), options);
      ExpectValidAtlas(mesh, quiet);
      std::vector<double> fractions;
      const std::thread::id caller = std::this_thread::get_id();
      bool otherThread = false;
      options.Progress = [&](double fraction) {
        fractions.push_back(fraction);
        otherThread |= std::this_thread::get_id() != caller;
        return true;
      };
      const txk::AtlasResult reported = txk::ComputeAtlas(mesh.View(), options);
      ExpectSameAtlas(quiet, reported);
      EXPECT_FALSE(otherThread);
      ASSERT_FALSE(fractions.empty());
      EXPECT_EQ(fractions.front(), 0.0);
      EXPECT_EQ(fractions.back(), 1.0);
      EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
      // Flattening reports as it goes: several reports between the charting's 0.12 and 0.65.
      const auto during = std::count_if(fractions.begin(), fractions.end(),
        [](double f) { return f > 0.12 && f < 0.65; });
      EXPECT_GE(during, 5);
    }
  }
}

TEST(Atlas, ProgressCanStopTheAtlas)
{
  // Stopped at the first report at or past each fraction: at the start, during flattening, at
  // packing, before the evaluation. The result then says so and holds nothing else, and the
  // callback is not called again.
  const Mesh mesh = UVSphere(80, 80, 0.12);
  for (const double at : { 0.0, 0.3, 0.8, 0.9 })
  {
    SCOPED_TRACE(at);
    txk::AtlasOptions options;
    options.Parallel = ThreadedLoop(2);
    std::vector<double> fractions;
    options.Progress = [&](double fraction) {
      fractions.push_back(fraction);
      return fraction < at;
    };
    const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
    EXPECT_FALSE(result.Success);
    EXPECT_EQ(result.Error, "stopped by the caller");
    EXPECT_EQ(result.NumberOfCharts, 0);
    EXPECT_TRUE(result.UV.empty());
    EXPECT_TRUE(result.Triangles.empty());
    EXPECT_TRUE(result.ChartOfTriangle.empty());
    ASSERT_FALSE(fractions.empty());
    EXPECT_GE(fractions.back(), at);
    EXPECT_LT(fractions.back(), 1.0);
    EXPECT_EQ(std::count_if(fractions.begin(), fractions.end(), [at](double f) { return f >= at; }), 1);
  }
  // And during MaxCharts' merges (a bumpy sphere: 260 charts, 22 with MaxCharts 20; the
  // merges report between the wider limits' tries, which end by 0.72, and 0.75).
  {
    const Mesh bumpy = UVSphere(40, 80, 0.3);
    txk::AtlasOptions few;
    few.MaxCharts = 20;
    std::vector<double> fractions;
    few.Progress = [&](double fraction) {
      fractions.push_back(fraction);
      return fraction < 0.73;
    };
    const txk::AtlasResult result = txk::ComputeAtlas(bumpy.View(), few);
    EXPECT_EQ(result.Error, "stopped by the caller");
    ASSERT_FALSE(fractions.empty());
    EXPECT_GE(fractions.back(), 0.73);
    EXPECT_LT(fractions.back(), 0.75);
  }
  // A stop asked at the very end (the atlas is done) changes nothing.
  txk::AtlasOptions options;
  const txk::AtlasResult quiet = txk::ComputeAtlas(mesh.View(), options);
  options.Progress = [](double fraction) { return fraction < 1.0; };
  ExpectSameAtlas(quiet, txk::ComputeAtlas(mesh.View(), options));
}

// The triangles of a unit UV sphere (40 rings, 80 segments) at z >= 0.5: a cap of 60 degrees
// (its points are the whole sphere's; those outside are unreferenced).
Mesh SphericalCap()
{
  const Mesh sphere = UVSphere(40, 80);
  Mesh cap;
  cap.Points = sphere.Points;
  for (std::size_t i = 0; i < sphere.Triangles.size(); i += 3)
  {
    bool inside = true;
    for (int k = 0; k < 3; ++k)
    {
      inside = inside && sphere.Points[3 * sphere.Triangles[i + k] + 2] >= 0.5;
    }
    if (inside)
    {
      cap.AddTriangle(sphere.Triangles[i], sphere.Triangles[i + 1], sphere.Triangles[i + 2]);
    }
  }
  return cap;
}

TEST(Atlas, RigidRefinementTradesAnglesForAreas)
{
  // A spherical cap of 60 degrees, one chart: no flattening keeps both angles and areas; the
  // conformal map keeps angles, the rigid refinement moves toward keeping lengths.
  const Mesh cap = SphericalCap();
  txk::AtlasOptions options;
  options.MaxNormalDeviationDegrees = 80.0;
  const txk::AtlasResult conformal = txk::ComputeAtlas(cap.View(), options);
  ExpectValidAtlas(cap, conformal);
  options.RigidIterations = 10;
  const txk::AtlasResult rigid = txk::ComputeAtlas(cap.View(), options);
  ExpectValidAtlas(cap, rigid);
  ASSERT_EQ(conformal.NumberOfCharts, 1);
  ASSERT_EQ(rigid.NumberOfCharts, 1);
  const txk::AtlasEvaluation& c = conformal.Evaluation;
  const txk::AtlasEvaluation& r = rigid.Evaluation;
  // Measured: conformal L2 1.0125, Linf 1.146, angles 1.017, areas 1.150; rigid 1.0044, 1.066,
  // 1.070, 1.070.
  EXPECT_LT(r.Area, c.Area - 0.05);
  EXPECT_LT(r.L2, c.L2 - 0.005);
  EXPECT_LT(r.Linf, c.Linf - 0.05);
  EXPECT_GT(r.Conformal, c.Conformal + 0.03);
  // More iterations keep lowering the stretch (the local/global steps never raise the energy).
  options.RigidIterations = 40;
  const txk::AtlasResult longer = txk::ComputeAtlas(cap.View(), options);
  ExpectValidAtlas(cap, longer);
  EXPECT_LE(longer.Evaluation.L2, r.L2 + 1e-6);
}

TEST(Atlas, RigidRefinementOfManyChartsStaysValid)
{
  const Mesh mesh = UVSphere(40, 80, 0.08);
  txk::AtlasOptions options;
  const txk::AtlasResult conformal = txk::ComputeAtlas(mesh.View(), options);
  options.RigidIterations = 10;
  const txk::AtlasResult rigid = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, rigid);
  const txk::AtlasEvaluation& c = conformal.Evaluation;
  const txk::AtlasEvaluation& r = rigid.Evaluation;
  // Measured: 51 charts either way; conformal L2 1.0031, areas 1.054; rigid 1.0007, 1.019.
  EXPECT_LT(r.Area, c.Area - 0.02);
  EXPECT_LT(r.L2, c.L2);
  EXPECT_GT(r.Utilization, 0.65);
}

TEST(Atlas, MergesAreKeptWhenTheCoarseGridHasNoRoomForEither)
{
  // 7000 hinges (two right triangles folded at 90 degrees along a leg), far apart: each
  // triangle is a chart, and each hinge's two merge into one flat chart (saving a gutter).
  // Neither 14000 nor 7000 charts pack on the coarsest estimate grid, where each costs at
  // least a cell of 8 x 8 texels: the estimates move to a finer grid, and the merged charts,
  // which pack denser, are kept (they were dropped when both estimates failed).
  Mesh mesh;
  const int hinges = 17000;
  for (int k = 0; k < hinges; ++k)
  {
    const double x = 3.0 * (k % 100), y = 3.0 * (k / 100);
    const txk::SeamIndex a = mesh.AddPoint(x, y, 0), b = mesh.AddPoint(x + 1, y, 0),
                         c = mesh.AddPoint(x, y + 1, 0), d = mesh.AddPoint(x, y, 1);
    mesh.AddTriangle(a, b, c);
    mesh.AddTriangle(a, c, d);
  }
  txk::AtlasOptions options;
  options.MaxNormalDeviationDegrees = 25.0; // MergeSmallCharts' cone (37.5) stays under 45
  options.MergeFlattenedCharts = false;
  const txk::AtlasResult apart = txk::ComputeAtlas(mesh.View(), options);
  options.MergeFlattenedCharts = true;
  const txk::AtlasResult merged = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, apart);
  ExpectValidAtlas(mesh, merged);
  EXPECT_EQ(apart.NumberOfCharts, 2 * hinges);
  EXPECT_EQ(merged.FlatMerges, hinges);
  EXPECT_EQ(merged.NumberOfCharts, hinges);
  // Measured: 0.9% and 6.4% of the atlas covered (the gutters take the rest).
  EXPECT_GT(merged.TexelsPerUnit, 2.0 * apart.TexelsPerUnit);
  EXPECT_GT(merged.Evaluation.Utilization, 4.0 * apart.Evaluation.Utilization);
  EXPECT_LT(merged.Evaluation.L2, 1.0 + 1e-6); // each hinge unfolds flat
}

TEST(Atlas, FinerPackingGridPacksDenserAtHighResolutions)
{
  // At 2048 texels the default packer places charts on cells of 2 x 2 texels; a 2048-cell grid
  // places them to the texel, still with the gutter between them.
  const Mesh mesh = UVSphere(20, 40, 0.08);
  txk::AtlasOptions options;
  options.Resolution = 2048;
  const txk::AtlasResult cells = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, cells);
  options.MaxPackingGrid = 2048;
  const txk::AtlasResult texels = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, texels);
  // Measured: 70.7% and 72.0%.
  EXPECT_GT(texels.Evaluation.Utilization, cells.Evaluation.Utilization + 0.005);
  EXPECT_GE(ClosestChartDistance(texels, options.Resolution, AtlasGutterTexels(options)),
    AtlasGutterTexels(options) - 1e-6);
  options.MaxPackingGrid = 64;
  const txk::AtlasResult bad = txk::ComputeAtlas(mesh.View(), options);
  EXPECT_FALSE(bad.Success);
  EXPECT_NE(bad.Error.find("packing grid"), std::string::npos) << bad.Error;
}

TEST(Atlas, RigidRefinementNeverStretchesAChartFurther)
{
  // The refinement is kept per chart only when neither the chart's L2 nor its Linf stretch
  // grows. Without merging and the tighter-chart try, the charts are the same with and without
  // it (splits follow the conformal maps), in the same order, and a chart's normalized stretch
  // does not depend on the packing's scale: chart by chart, nothing may get worse.
  const Mesh mesh = UVSphere(40, 80, 0.08);
  txk::AtlasOptions options;
  options.MergeFlattenedCharts = false;
  options.TryTighterCharts = false;
  const txk::AtlasResult conformal = txk::ComputeAtlas(mesh.View(), options);
  options.RigidIterations = 10;
  const txk::AtlasResult rigid = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, conformal);
  ExpectValidAtlas(mesh, rigid);
  ASSERT_EQ(conformal.NumberOfCharts, rigid.NumberOfCharts);
  int lowered = 0; // charts of more than two triangles whose L2 the refinement lowered
  for (std::int32_t c = 0; c < rigid.NumberOfCharts; ++c)
  {
    SCOPED_TRACE(c);
    const auto& before = conformal.Evaluation.Charts[c];
    const auto& after = rigid.Evaluation.Charts[c];
    ASSERT_EQ(before.NumberOfTriangles, after.NumberOfTriangles);
    EXPECT_LE(after.Linf, before.Linf * (1.0 + 1e-9));
    EXPECT_LE(after.L2, before.L2 * (1.0 + 1e-9));
    lowered += after.NumberOfTriangles > 2 && after.L2 < before.L2 * (1.0 - 1e-6) ? 1 : 0;
  }
  // Measured: 51 charts, 32 lowered. Without the check 34 were, and three charts' Linf rose
  // (1.0366 -> 1.0418 the most): these Linf checks failed.
  EXPECT_GE(lowered, 25);
}

// A 24 x 24 grid of unit squares in z = 0 (1056 triangles, too many to flatten again with a
// neighbour) with a notch cut into its top side (columns 10-13, rows 12-23); a fin (one triangle
// standing at 90 degrees) on each of its 24 bottom edges and a long one in the notch; and a wall
// (48 triangles, also at 90 degrees) along its whole top side, which meets the grid on both
// sides of the notch.
Mesh NotchedGridWithFinsAndWall()
{
  const int n = 24;
  Mesh mesh;
  std::vector<txk::SeamIndex> grid;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      grid.push_back(mesh.AddPoint(i, j, 0));
    }
  }
  auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j) * (n + 1) + i]; };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      if (i >= 10 && i < 14 && j >= 12)
      {
        continue; // the notch
      }
      mesh.AddTriangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.AddTriangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  for (int i = 0; i < n; ++i)
  {
    // The grid runs along its bottom edges left to right, so the fin runs right to left.
    mesh.AddTriangle(at(i + 1, 0), at(i, 0), mesh.AddPoint(i + 0.5, 0, 0.5));
  }
  // A long fin on the notch's left side (x = 10, rows 16-17), leaning up to 12 above and 12
  // beyond: unfolded it would cross the 4-wide notch into the grid beyond, and its box spans
  // more cells of the attacher's grid than a triangle is filed under (so it is compared with
  // every triangle of the grid instead).
  mesh.AddTriangle(at(10, 17), at(10, 16), mesh.AddPoint(10, 28, 12));
  std::vector<txk::SeamIndex> top;
  for (int i = 0; i <= n; ++i)
  {
    top.push_back(mesh.AddPoint(i, n, 1));
  }
  for (int i = 0; i < n; ++i)
  {
    mesh.AddTriangle(at(i, n), at(i + 1, n), top[i + 1]);
    mesh.AddTriangle(at(i, n), top[i + 1], top[i]);
  }
  return mesh;
}

TEST(Atlas, SmallChartsAreAttachedToALargeNeighbour)
{
  // Each fin shares one edge with the grid: its conformal map with those two points held
  // unfolds it flat next to the grid, and it is attached; but the long fin would overlap the
  // grid there and stays a chart of its own. The wall shares two runs of edges with the grid
  // (the notch between them): their union would enclose the notch, not a disk, and the wall
  // stays a chart of its own too. A 32-texel gutter (5 mip levels) makes the fins'
  // gutters worth saving.
  const Mesh mesh = NotchedGridWithFinsAndWall();
  txk::AtlasOptions options;
  options.MipLevels = 5;
  const txk::AtlasResult attached = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, attached);
  EXPECT_EQ(attached.Attached, 24);
  EXPECT_EQ(attached.FlatMerges, 24);
  EXPECT_EQ(attached.NumberOfCharts, 3);
  // Folded flat, with nothing stretched.
  EXPECT_LT(attached.Evaluation.L2, 1.0 + 1e-9);
  EXPECT_LT(attached.Evaluation.Linf, 1.0 + 1e-9);
  const std::int32_t gridChart = attached.ChartOfTriangle[0];
  for (std::size_t fin = 1056; fin < 1056 + 24; ++fin)
  {
    EXPECT_EQ(attached.ChartOfTriangle[fin], gridChart);
  }
  for (std::size_t other = 1056 + 24; other < mesh.Triangles.size() / 3; ++other)
  {
    EXPECT_NE(attached.ChartOfTriangle[other], gridChart); // the long fin and the wall
  }
  // The attachments honour the merge limits: the fins unfold with an Linf of exactly 1, so
  // they pass 1.001 and fail 0.999.
  options.MergeMaxLinf = 1.001;
  EXPECT_EQ(txk::ComputeAtlas(mesh.View(), options).Attached, 24);
  options.MergeMaxLinf = 0.999;
  const txk::AtlasResult strict = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, strict);
  EXPECT_EQ(strict.Attached, 0);
  EXPECT_EQ(strict.NumberOfCharts, 27);
  options.MergeMaxLinf = txk::AtlasOptions().MergeMaxLinf;
  // Without merging the 25 fins are charts of their own (measured: the same texel density to
  // 0.03%, the packer fits the fins into gaps either way).
  options.MergeFlattenedCharts = false;
  const txk::AtlasResult apart = txk::ComputeAtlas(mesh.View(), options);
  ExpectValidAtlas(mesh, apart);
  EXPECT_EQ(apart.Attached, 0);
  EXPECT_EQ(apart.NumberOfCharts, 27);
  EXPECT_GE(attached.TexelsPerUnit, apart.TexelsPerUnit);
}

// A 60-degree spherical cap (one chart) with a skirt hanging one row deep from 24 of the 80
// edges of its rim (a chart of its own: it faces 90 degrees away from the cap's middle).
Mesh CapWithSkirt()
{
  Mesh mesh = SphericalCap();
  // The rim: the points of the lowest ring kept, by angle.
  double rimZ = 2.0;
  for (std::size_t p = 0; p < mesh.Points.size() / 3; ++p)
  {
    if (mesh.Points[3 * p + 2] >= 0.5)
    {
      rimZ = std::min(rimZ, mesh.Points[3 * p + 2]);
    }
  }
  std::vector<std::pair<double, txk::SeamIndex>> rim;
  for (std::size_t p = 0; p < mesh.Points.size() / 3; ++p)
  {
    if (mesh.Points[3 * p + 2] == rimZ)
    {
      rim.emplace_back(std::atan2(mesh.Points[3 * p + 1], mesh.Points[3 * p]), static_cast<txk::SeamIndex>(p));
    }
  }
  std::sort(rim.begin(), rim.end());
  const int edges = 24;
  std::vector<txk::SeamIndex> below;
  for (int i = 0; i <= edges; ++i)
  {
    const double* p = &mesh.Points[3 * rim[i].second];
    below.push_back(mesh.AddPoint(p[0], p[1], rimZ - 0.01));
  }
  for (int i = 0; i < edges; ++i)
  {
    mesh.AddTriangle(rim[i + 1].second, rim[i].second, below[i]);
    mesh.AddTriangle(rim[i + 1].second, below[i], below[i + 1]);
  }
  return mesh;
}

// The uv area of the triangles from `first` on over their surface area, relative to the whole
// atlas's: 1 where they get the atlas's texel density. EvaluateAtlas sums the areas, with those
// triangles as chart 1 and the others as chart 0.
double RelativeDensity(const Mesh& mesh, const txk::AtlasResult& result, std::size_t first)
{
  std::vector<double> points;
  for (const txk::SeamIndex source : result.VertexSource)
  {
    points.insert(points.end(), &mesh.Points[3 * source], &mesh.Points[3 * source] + 3);
  }
  const std::size_t numTriangles = mesh.Triangles.size() / 3;
  std::vector<std::int32_t> part(numTriangles, 0);
  std::fill(part.begin() + static_cast<std::ptrdiff_t>(first), part.end(), 1);
  const txk::AtlasEvaluation e = txk::EvaluateAtlas(static_cast<txk::SeamIndex>(result.VertexSource.size()),
    points.data(), result.UV.data(), static_cast<txk::SeamIndex>(numTriangles), result.Triangles.data(),
    part.data());
  return (e.Charts[1].UVArea / e.Charts[1].SurfaceArea) / (e.UVArea / e.SurfaceArea);
}

// An attached chart grows by no more than MaxChartStretch. The cap's conformal map widens its
// rim, and the skirt, mapped with the rim points held, grows with it: L2 stretch 0.876 (stretch
// measures shrinking, and passes the merges' 1.04) but grown 1.142 times along (the same L2 of
// the surface-to-uv map; measured), 1.30 times in area. With MaxChartStretch 1.1 it stays a
// chart of its own, at the atlas's texel density; with 1.15 it is attached (before the growth
// bound it was attached under any MaxChartStretch).
TEST(Atlas, AttachedChartsGrowWithinMaxChartStretch)
{
  const Mesh mesh = CapWithSkirt();
  const std::size_t numTriangles = mesh.Triangles.size() / 3, firstSkirt = numTriangles - 48;
  txk::AtlasOptions options;
  options.MaxNormalDeviationDegrees = 80.0;
  options.Resolution = 256;
  options.MipLevels = 4; // gutters worth saving
  // The atlas under one MaxChartStretch, checked for its chart and attachment counts; returns
  // the skirt's relative density.
  auto skirtDensity = [&](double maxChartStretch, int charts, int attachments) {
    SCOPED_TRACE(testing::Message() << "MaxChartStretch " << maxChartStretch);
    options.MaxChartStretch = maxChartStretch;
    const txk::AtlasResult result = txk::ComputeAtlas(mesh.View(), options);
    ExpectValidAtlas(mesh, result);
    EXPECT_EQ(result.NumberOfCharts, charts);
    EXPECT_EQ(result.Attached, attachments);
    return RelativeDensity(mesh, result, firstSkirt);
  };
  const double apartDensity = skirtDensity(1.1, 2, 0);
  EXPECT_NEAR(apartDensity, 1.0, 0.01);
  const double grown = skirtDensity(1.15, 1, 1);
  EXPECT_GT(grown, 1.25);
  EXPECT_LT(grown, 1.15 * 1.15);
  std::printf("skirt: apart at density %.4f (MaxChartStretch 1.1); attached at %.4f (1.15)\n",
    apartDensity, grown);
}

// Where wider normal limits do not reach MaxCharts, charts merge, the smallest first, whatever
// the gutters cost, while each union is a disk that flattens without flips and within
// MaxChartStretch. Six flat rings of 4 charts each (the widest limits change nothing: measured,
// the kept deviation stays 55 degrees): MaxCharts 20 gives 20, by 4 merges. A ring is not a
// disk, so it keeps 2 charts at least: MaxCharts 10 gives 12. A bumpy sphere's 260 charts come
// down to 22 with MaxCharts 20 (L2 1.32); with MaxChartStretch 1.1, every chart stays within it.
TEST(Atlas, MaxChartsMergesChartsWhereWiderLimitsDoNotReachIt)
{
  const Mesh rings = ThinRings(6, 96);
  txk::AtlasOptions options;
  const txk::AtlasResult plain = txk::ComputeAtlas(rings.View(), options);
  ExpectValidAtlas(rings, plain);
  // 24 arcs, 10 of them cut across their length for the packing, and their pieces that fill
  // little of their rectangles in two again: 94 charts (66% covered; 15% uncut).
  EXPECT_EQ(plain.NumberOfCharts, 94);
  EXPECT_EQ(plain.LongChartCuts, 10);
  EXPECT_GT(plain.Evaluation.Utilization, 0.6);
  options.MaxCharts = 20;
  const txk::AtlasResult twenty = txk::ComputeAtlas(rings.View(), options);
  ExpectValidAtlas(rings, twenty);
  EXPECT_EQ(twenty.NumberOfCharts, 20);
  EXPECT_EQ(twenty.FlatMerges, 4);
  EXPECT_EQ(twenty.NormalDeviationDegrees, options.MaxNormalDeviationDegrees);
  options.MaxCharts = 10;
  const txk::AtlasResult ten = txk::ComputeAtlas(rings.View(), options);
  ExpectValidAtlas(rings, ten);
  EXPECT_EQ(ten.NumberOfCharts, 12);

  const Mesh bumpy = UVSphere(40, 80, 0.3);
  txk::AtlasOptions few;
  few.MaxCharts = 20;
  const txk::AtlasResult merged = txk::ComputeAtlas(bumpy.View(), few);
  ExpectValidAtlas(bumpy, merged);
  EXPECT_LE(merged.NumberOfCharts, 30);
  for (const auto& chart : merged.Evaluation.Charts)
  {
    EXPECT_LE(chart.L2, few.MaxChartStretch);
  }
  few.MaxChartStretch = 1.1;
  const txk::AtlasResult strict = txk::ComputeAtlas(bumpy.View(), few);
  ExpectValidAtlas(bumpy, strict);
  EXPECT_GT(strict.NumberOfCharts, merged.NumberOfCharts);
  for (const auto& chart : strict.Evaluation.Charts)
  {
    EXPECT_LE(chart.L2, few.MaxChartStretch);
  }
  std::printf("bumpy sphere, MaxCharts 20: %d charts (L2 %.3f); MaxChartStretch 1.1: %d (L2 %.3f)\n",
    static_cast<int>(merged.NumberOfCharts), merged.Evaluation.L2,
    static_cast<int>(strict.NumberOfCharts), strict.Evaluation.L2);
}

// MaxCharts' merges start from the flattened charts. Where MergeFlattenedCharts undid its
// merges (they saved under 5%), it restored the charts but not their triangle lists, and the
// merges that followed lost triangles: 114 of this sphere's 528 were in no chart, with
// MaxCharts anywhere from 4 to 23 (found by random inputs).
TEST(Atlas, MaxChartsAfterUndoneMergesKeepsEveryTriangle)
{
  const Mesh bumpy = UVSphere(12, 24, 0.3);
  txk::AtlasOptions options;
  options.MipLevels = 4;
  options.MaxChartTriangles = 27;
  for (const txk::SeamIndex maxCharts : { 4, 16, 23 })
  {
    options.MaxCharts = maxCharts;
    const txk::AtlasResult result = txk::ComputeAtlas(bumpy.View(), options);
    ExpectValidAtlas(bumpy, result);
    EXPECT_EQ(std::count(result.ChartOfTriangle.begin(), result.ChartOfTriangle.end(), -1), 0);
  }
}

// MaxChartArea and MaxChartTriangles bound every chart, merged and attached ones too, and
// MaxCharts' merges as well. Measured on this bumpy sphere with a 40th of its area as the limit:
// before, merges made charts of up to 0.72 (limit 0.61) and MaxCharts 20 one of 4.48.
TEST(Atlas, MergesKeepTheChartAreaAndTriangleLimits)
{
  const Mesh bumpy = UVSphere(40, 80, 0.3);
  txk::AtlasOptions options;
  const txk::AtlasResult plain = txk::ComputeAtlas(bumpy.View(), options);
  double total = 0.0;
  for (const auto& chart : plain.Evaluation.Charts)
  {
    total += chart.SurfaceArea;
  }
  for (const int resolution : { 1024, 128 })
  {
    for (const int maxCharts : { 0, 20 })
    {
      SCOPED_TRACE(testing::Message() << resolution << " texels, MaxCharts " << maxCharts);
      txk::AtlasOptions limited;
      limited.Resolution = resolution;
      limited.MaxCharts = maxCharts;
      limited.MaxChartArea = total / 40.0;
      const txk::AtlasResult byArea = txk::ComputeAtlas(bumpy.View(), limited);
      ExpectValidAtlas(bumpy, byArea);
      EXPECT_GT(byArea.FlatMerges, 0);
      for (const auto& chart : byArea.Evaluation.Charts)
      {
        EXPECT_LE(chart.SurfaceArea, limited.MaxChartArea * (1.0 + 1e-12));
      }
      limited.MaxChartArea = 0.0;
      limited.MaxChartTriangles = 150;
      const txk::AtlasResult byCount = txk::ComputeAtlas(bumpy.View(), limited);
      ExpectValidAtlas(bumpy, byCount);
      if (resolution == 128 || maxCharts > 0)
      {
        EXPECT_GT(byCount.FlatMerges, 0); // at 1024 texels the charts pack denser apart
      }
      for (const auto& chart : byCount.Evaluation.Charts)
      {
        EXPECT_LE(chart.NumberOfTriangles, limited.MaxChartTriangles);
      }
    }
  }
}

// A sliver: its area alone would allow a scale 100 times larger than the one at which its
// length spans the atlas, and the scale search gave up before coming down that far ("the
// charts do not fit into the atlas at any scale", found by random inputs). The longest chart
// now bounds the search too.
TEST(Atlas, ThinSliverPacks)
{
  for (const double width : { 1e-2, 1e-4, 1e-8 })
  {
    SCOPED_TRACE(testing::Message() << "width " << width);
    Mesh strip;
    const txk::SeamIndex a = strip.AddPoint(0, 0, 0), b = strip.AddPoint(1, 0, 0);
    const txk::SeamIndex c = strip.AddPoint(1, width, 0), d = strip.AddPoint(0, width, 0);
    strip.AddTriangle(a, b, c);
    strip.AddTriangle(a, c, d);
    txk::AtlasOptions options;
    options.Resolution = 2048;
    const txk::AtlasResult result = txk::ComputeAtlas(strip.View(), options);
    ExpectValidAtlas(strip, result);
    EXPECT_EQ(result.NumberOfCharts, 1);
    // The strip's length spans the atlas but for the gutter.
    EXPECT_GT(result.TexelsPerUnit, 0.95 * (options.Resolution - result.GutterTexels));
  }
}

// A disc given as a strip of long slivers side by side, zigzagging across a regular polygon, flat
// or with a wavy rim (which splits it into strips of slivers, attached to one another again):
// slivers crowd every point of the uv plane, which made the overlap search and the attach checks
// grow with the square of the triangles (a flat 160,000-triangle disc took 32 s). All get valid
// atlases; the wavy ones keep their attachments (the boundary check past the budget of the
// triangle comparisons takes the same decisions as comparing every triangle nearby: with a
// budget that refused the attach instead, 20,000 slivers left 82 charts at 62% of the texture,
// against 7 at 72%).
TEST(Atlas, SliverDiscsGetValidAtlases)
{
  constexpr double Pi = 3.14159265358979323846;
  struct Disc
  {
    int Slivers;
    double Wave;
    int Waves;
    bool SearchPairs; // the pair search grows with the square of the slivers
    txk::SeamIndex MinAttached, MaxCharts;
  };
  for (const Disc& c : { Disc{ 20000, 0.0, 0, false, 0, 1 }, Disc{ 20000, 0.3, 3, false, 5000, 10 },
         Disc{ 6000, 0.6, 5, true, 2000, 15 } })
  {
    SCOPED_TRACE(testing::Message() << c.Slivers << " slivers, wave " << c.Wave << " x" << c.Waves);
    const int n = c.Slivers + 2;
    Mesh disc;
    for (int k = 0; k < n; ++k)
    {
      const double angle = 2.0 * Pi * k / n;
      const double height = c.Wave * std::sin(c.Waves * angle);
      disc.AddPoint(0.5 * std::cos(angle), 0.5 * std::sin(angle), height);
    }
    for (const auto& t : txktest::ZigzagStrip(n))
    {
      disc.AddTriangle(t[0], t[1], t[2]);
    }
    ASSERT_EQ(disc.Triangles.size(), 3u * static_cast<std::size_t>(c.Slivers));
    const txk::AtlasResult result = txk::ComputeAtlas(disc.View(), txk::AtlasOptions());
    ExpectValidAtlas(disc, result, c.SearchPairs);
    EXPECT_GE(result.Attached, c.MinAttached);
    EXPECT_LE(result.NumberOfCharts, c.MaxCharts);
    EXPECT_GT(result.Evaluation.Utilization, 0.6);
  }
}

namespace
{
// A random input for RandomInputsGiveValidAtlasesOrErrors: a triangle soup with indices out of
// range, or a bent grid (plane, open cylinder, sphere or torus: its seams not shared, the
// sphere's poles rows of coincident points) with holes, duplicate and flipped triangles, fins
// on its edges (non-manifold), stray triangles, now and then a NaN or infinite point, at
// scales from 1e-30 to 1e30 and offsets up to 1e12. And random options.
struct RandomCase
{
  Mesh Input;
  std::vector<int> Groups;
  txk::AtlasOptions Options;
};

RandomCase MakeRandomCase(unsigned seed)
{
  std::mt19937_64 random(seed);
  auto uniform = [&](double low, double high) {
    return low + (high - low) * static_cast<double>(random() >> 11) * 0x1.0p-53;
  };
  auto pick = [&](int n) { return static_cast<int>(random() % static_cast<unsigned>(n)); };
  RandomCase c;
  Mesh& mesh = c.Input;
  if (pick(6) == 0)
  {
    const int points = 3 + pick(200);
    for (int i = 0; i < points; ++i)
    {
      const double x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1);
      mesh.AddPoint(x, y, z);
    }
    for (int t = 1 + pick(300); t > 0; --t)
    {
      auto index = [&] { return static_cast<txk::SeamIndex>(pick(points + 2) - (pick(20) == 0)); };
      const txk::SeamIndex a = index(), b = index(), d = index();
      mesh.AddTriangle(a, b, d);
    }
  }
  else
  {
    const int nx = 2 + pick(40), ny = 2 + pick(40);
    const double bend = pick(3) == 0 ? uniform(0, 3) : uniform(0, 0.3);
    const int shape = pick(4);
    for (int j = 0; j <= ny; ++j)
    {
      for (int i = 0; i <= nx; ++i)
      {
        const double u = static_cast<double>(i) / nx, v = static_cast<double>(j) / ny;
        double x = u, y = v, z = bend * std::sin(7 * u + 3 * v) * std::cos(5 * v);
        if (shape == 1)
        {
          x = std::cos(2 * Pi * u), y = std::sin(2 * Pi * u), z = v;
        }
        else if (shape == 2)
        {
          x = std::sin(Pi * v) * std::cos(2 * Pi * u), y = std::sin(Pi * v) * std::sin(2 * Pi * u);
          z = std::cos(Pi * v);
        }
        else if (shape == 3)
        {
          const double r = 2 + std::cos(2 * Pi * v);
          x = r * std::cos(2 * Pi * u), y = r * std::sin(2 * Pi * u), z = std::sin(2 * Pi * v);
        }
        // One call after another (argument order is unspecified): a seed gives one mesh.
        const double dx = 0.01 * uniform(-1, 1) * pick(2);
        const double dy = 0.01 * uniform(-1, 1) * pick(2);
        mesh.AddPoint(x + dx, y + dy, z);
      }
    }
    auto id = [&](int i, int j) { return static_cast<txk::SeamIndex>(j * (nx + 1) + i); };
    const double holes = pick(3) == 0 ? uniform(0, 0.4) : 0.0;
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        if (uniform(0, 1) < holes)
        {
          continue;
        }
        const txk::SeamIndex a = id(i, j), b = id(i + 1, j), d = id(i + 1, j + 1), e = id(i, j + 1);
        if (pick(2))
        {
          mesh.AddTriangle(a, b, d), mesh.AddTriangle(a, d, e);
        }
        else
        {
          mesh.AddTriangle(a, b, e), mesh.AddTriangle(b, d, e);
        }
      }
    }
    const auto points = static_cast<int>(mesh.Points.size() / 3);
    for (int extra = pick(4) == 0 ? pick(30) : 0; extra > 0 && !mesh.Triangles.empty(); --extra)
    {
      const std::size_t t = 3 * static_cast<std::size_t>(pick(static_cast<int>(mesh.Triangles.size() / 3)));
      const txk::SeamIndex a = mesh.Triangles[t], b = mesh.Triangles[t + 1], d = mesh.Triangles[t + 2];
      switch (pick(4))
      {
        case 0:
          mesh.AddTriangle(a, b, d);
          break;
        case 1:
          mesh.AddTriangle(b, a, d);
          break;
        case 2:
        {
          const double x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1);
          mesh.AddTriangle(a, b, mesh.AddPoint(x, y, z));
          break;
        }
        default:
        {
          const txk::SeamIndex p = pick(points), q = pick(points), r = pick(points);
          mesh.AddTriangle(p, q, r);
          break;
        }
      }
    }
    if (pick(10) == 0)
    {
      mesh.Points[3 * static_cast<std::size_t>(pick(points))] = std::numeric_limits<double>::quiet_NaN();
    }
    if (pick(10) == 0)
    {
      mesh.Points[3 * static_cast<std::size_t>(pick(points)) + 1] = std::numeric_limits<double>::infinity();
    }
    const double scale = pick(5) == 0 ? std::pow(10.0, uniform(-30, 30)) : 1.0;
    const double offset = pick(5) == 0 ? std::pow(10.0, uniform(0, 12)) : 0.0;
    for (double& p : mesh.Points)
    {
      p = p * scale + offset;
    }
  }
  if (pick(4) == 0)
  {
    c.Groups.resize(mesh.Triangles.size() / 3);
    for (int& group : c.Groups)
    {
      group = pick(3);
    }
  }
  txk::AtlasOptions& options = c.Options;
  options.Resolution = 8 << pick(9);
  options.MipLevels = pick(6);
  options.GutterTexels = pick(4) == 0 ? uniform(0, 10) : -1.0;
  options.MaxCharts = pick(3) == 0 ? 1 + pick(50) : 0;
  options.MaxChartTriangles = pick(4) == 0 ? 1 + pick(100) : options.MaxChartTriangles;
  options.MaxChartArea = pick(5) == 0 ? uniform(0.001, 0.5) : 0.0;
  options.RigidIterations = pick(4) == 0 ? 1 + pick(5) : 0;
  options.MaxNormalDeviationDegrees = pick(4) == 0 ? uniform(1, 179) : 55.0;
  options.FeatureAngleDegrees = pick(4) == 0 ? uniform(1, 120) : -1.0;
  options.MergeCoincidentPoints = pick(4) != 0;
  options.MergeSmallCharts = pick(5) != 0;
  options.MergeFlattenedCharts = pick(5) != 0;
  options.RotateCharts = pick(5) != 0;
  options.TryTighterCharts = pick(5) != 0;
  options.MaxChartStretch = pick(4) == 0 ? (pick(2) ? 0.0 : uniform(1, 3)) : 1.5;
  options.MaxPackingGrid = pick(6) == 0 ? 128 << pick(4) : 1024;
  return c;
}
} // namespace

// No crash, hang or partial result on random inputs (run under the sanitizers in CI): an atlas
// that passes every check of ExpectValidAtlas (every kept triangle charted, no flips or
// overlaps, uv in the square, charts that are disks), the same on three threads as on one, or
// an error and nothing else. TXK_ATLAS_RANDOM_SEEDS=N runs N seeds instead of 48, from
// TXK_ATLAS_RANDOM_FIRST (default 0): 1500 seeds (979 atlases, 521 errors) passed under
// AddressSanitizer and UndefinedBehaviorSanitizer. A first version of these inputs found
// MaxChartsAfterUndoneMergesKeepsEveryTriangle's bug (in 36 of 2000 seeds: too rare for these
// 48 to find it again).
TEST(Atlas, RandomInputsGiveValidAtlasesOrErrors)
{
  const char* seedsVariable = std::getenv("TXK_ATLAS_RANDOM_SEEDS");
  const unsigned seeds = seedsVariable ? static_cast<unsigned>(std::atoi(seedsVariable)) : 48U;
  int atlases = 0;
  const char* firstVariable = std::getenv("TXK_ATLAS_RANDOM_FIRST");
  const unsigned first = firstVariable ? static_cast<unsigned>(std::atoi(firstVariable)) : 0U;
  for (unsigned seed = first; seed < first + seeds; ++seed)
  {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    RandomCase c = MakeRandomCase(seed);
    txk::AtlasMesh mesh = c.Input.View();
    mesh.TriangleGroup = c.Groups.empty() ? nullptr : c.Groups.data();
    const txk::AtlasResult serial = txk::ComputeAtlas(mesh, c.Options);
    c.Options.Parallel = ThreadedLoop(3);
    const txk::AtlasResult threaded = txk::ComputeAtlas(mesh, c.Options);
    EXPECT_EQ(threaded.Success, serial.Success);
    EXPECT_EQ(threaded.UV, serial.UV);
    EXPECT_EQ(threaded.Triangles, serial.Triangles);
    if (!serial.Success)
    {
      EXPECT_FALSE(serial.Error.empty());
      EXPECT_TRUE(serial.UV.empty());
      EXPECT_EQ(serial.NumberOfCharts, 0);
      continue;
    }
    ++atlases;
    ExpectValidAtlas(c.Input, serial);
  }
  std::printf("random inputs: %d atlases, %d errors\n", atlases, static_cast<int>(seeds) - atlases);
  EXPECT_GE(atlases, static_cast<int>(seeds) / 3); // the cases are not mostly errors
}
