#include "txk/FrameFit.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

// A rotation taking the world axes to a deliberately skew frame.
glm::dmat3 SkewRotation()
{
  const glm::dvec3 a = glm::normalize(glm::dvec3{ 1.0, 2.0, 0.5 });
  const glm::dvec3 b = glm::normalize(glm::cross(a, glm::dvec3{ 0.3, -0.4, 1.0 }));
  return glm::dmat3(a, b, glm::cross(a, b));
}

void ExpectRightHandedOrthonormal(const glm::dvec3 axes[3])
{
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(glm::length(axes[k]), 1.0, 1e-12);
  }
  EXPECT_NEAR(glm::dot(axes[0], axes[1]), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(axes[0], axes[2]), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(axes[1], axes[2]), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(glm::cross(axes[0], axes[1]), axes[2]), 1.0, 1e-12);
}

// |cos| of the angle between two directions: 1 when parallel, whatever the signs.
double Alignment(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
}

void ExpectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance)
{
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void ExpectNear(const glm::dmat3& a, const glm::dmat3& b, double tolerance)
{
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "entry (" << r << ", " << c << ")";
    }
  }
}

// The points of an n×n×n lattice filling the box [origin, origin + size].
txk::MomentAccumulator BoxLattice(const glm::dvec3& origin, const glm::dvec3& size, int n)
{
  txk::MomentAccumulator acc;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int k = 0; k < n; ++k)
      {
        acc.AddPoint(origin + size * glm::dvec3(i, j, k) / double(n - 1));
      }
    }
  }
  return acc;
}

// The surface of the cube [-1,1]³ as triangles; the +z face is cut into many small triangles
// and every other face into two, so its vertices crowd towards +z.
std::vector<glm::dvec3> UnevenCubeSurface(int fineCuts)
{
  std::vector<glm::dvec3> triangles;
  auto addQuad = [&](const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v, int cuts) {
    for (int a = 0; a < cuts; ++a)
    {
      for (int b = 0; b < cuts; ++b)
      {
        const glm::dvec3 p = o + u * (double(a) / cuts) + v * (double(b) / cuts);
        const glm::dvec3 du = u / double(cuts), dv = v / double(cuts);
        triangles.insert(triangles.end(), { p, p + du, p + du + dv, p, p + du + dv, p + dv });
      }
    }
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double side : { -1.0, 1.0 })
    {
      glm::dvec3 o{ -1.0 }, u{ 0.0 }, v{ 0.0 };
      o[axis] = side;
      u[(axis + 1) % 3] = 2.0;
      v[(axis + 2) % 3] = 2.0;
      addQuad(o, u, v, axis == 2 && side > 0 ? fineCuts : 1);
    }
  }
  return triangles;
}

// ---- the eigen-solver ----

TEST(FrameFit, EigenDecompositionOfRandomSymmetricMatrices)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(-5.0, 5.0);
  for (int trial = 0; trial < 300; ++trial)
  {
    glm::dmat3 m(0.0);
    for (int c = 0; c < 3; ++c)
    {
      for (int r = c; r < 3; ++r)
      {
        m[c][r] = m[r][c] = uni(rng);
      }
    }
    const txk::SymmetricEigen e = txk::DecomposeSymmetric(m);
    EXPECT_GE(e.Values[0], e.Values[1]);
    EXPECT_GE(e.Values[1], e.Values[2]);
    const glm::dvec3 axes[3] = { e.Vectors[0], e.Vectors[1], e.Vectors[2] };
    ExpectRightHandedOrthonormal(axes);
    for (int k = 0; k < 3; ++k)
    {
      ExpectNear(m * axes[k], e.Values[k] * axes[k], 1e-11);
    }
    // Trace and determinant are invariants.
    EXPECT_NEAR(e.Values[0] + e.Values[1] + e.Values[2], m[0][0] + m[1][1] + m[2][2], 1e-11);
    EXPECT_NEAR(e.Values[0] * e.Values[1] * e.Values[2], glm::determinant(m), 1e-9);
  }
}

TEST(FrameFit, EigenDecompositionOfRepeatedAndTinyEigenvalues)
{
  const glm::dmat3 r = SkewRotation();
  for (double scale : { 1e-200, 1.0, 1e200 })
  {
    // Eigenvalues 2, 2, -1 in a skew frame.
    const glm::dmat3 m = r * glm::dmat3(2.0 * scale, 0, 0, 0, 2.0 * scale, 0, 0, 0, -scale) *
      glm::transpose(r);
    const txk::SymmetricEigen e = txk::DecomposeSymmetric(m);
    EXPECT_NEAR(e.Values[0] / scale, 2.0, 1e-12);
    EXPECT_NEAR(e.Values[1] / scale, 2.0, 1e-12);
    EXPECT_NEAR(e.Values[2] / scale, -1.0, 1e-12);
    EXPECT_NEAR(Alignment(e.Vectors[2], r[2]), 1.0, 1e-12);
  }
  const txk::SymmetricEigen zero = txk::DecomposeSymmetric(glm::dmat3(0.0));
  ExpectNear(zero.Values, glm::dvec3(0.0), 0.0);
  ExpectNear(zero.Vectors, glm::dmat3(1.0), 0.0);
  glm::dmat3 bad(1.0);
  bad[1][0] = bad[0][1] = std::nan("");
  const txk::SymmetricEigen nan = txk::DecomposeSymmetric(bad);
  ExpectNear(nan.Values, glm::dvec3(0.0), 0.0);
}

// ---- analytic shapes ----

TEST(FrameFit, BoxLatticeGivesItsCentreAndAxes)
{
  const glm::dvec3 origin{ -1.0, 2.0, 0.5 }, size{ 6.0, 4.0, 2.0 };
  const int n = 9;
  const txk::MomentAccumulator acc = BoxLattice(origin, size, n);
  EXPECT_EQ(acc.SampleCount(), std::size_t(n * n * n));
  EXPECT_DOUBLE_EQ(acc.Weight(), n * n * n);
  ExpectNear(acc.Centroid(), origin + 0.5 * size, 1e-13);
  ExpectNear(acc.BoundsMin(), origin, 0.0);
  ExpectNear(acc.BoundsMax(), origin + size, 1e-15);
  const txk::PrincipalFrame frame = acc.Principal();
  ASSERT_TRUE(frame.Valid);
  EXPECT_EQ(frame.Rank, 3);
  // Variance of n evenly spaced values over a length L: L²(n+1)/(12(n-1)).
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(frame.Variances[k], size[k] * size[k] * (n + 1) / (12.0 * (n - 1)), 1e-12);
    glm::dvec3 world{ 0.0 };
    world[k] = 1.0;
    ExpectNear(frame.Axes[k], world, 1e-12); // canonical signs: the positive world axes
  }
}

TEST(FrameFit, TiltedPlanePointsGiveTheirNormal)
{
  const glm::dmat3 r = SkewRotation();
  const glm::dvec3 centre{ 3.0, -7.0, 12.0 };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  txk::MomentAccumulator acc;
  for (int k = 0; k < 500; ++k)
  {
    acc.AddPoint(centre + r[0] * (4.0 * uni(rng)) + r[1] * (1.5 * uni(rng)));
  }
  const txk::PlaneFit plane = acc.Plane();
  ASSERT_TRUE(plane.Valid);
  EXPECT_NEAR(Alignment(plane.Normal, r[2]), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(plane.Point - centre, r[2]), 0.0, 1e-12);
  const txk::PrincipalFrame frame = acc.Principal();
  EXPECT_EQ(frame.Rank, 2);
  EXPECT_GT(Alignment(frame.Axes[0], r[0]), 0.99); // the long in-plane direction comes first
  EXPECT_NEAR(frame.Variances[2], 0.0, 0.0);
  ExpectRightHandedOrthonormal(frame.Axes);
}

TEST(FrameFit, EllipsoidSurfacePointsGiveItsAxes)
{
  const glm::dmat3 r = SkewRotation();
  const glm::dvec3 centre{ -2.0, 0.5, 4.0 }, semi{ 3.0, 2.0, 1.0 };
  txk::MomentAccumulator acc;
  const int rings = 24, sectors = 36;
  for (int i = 0; i < rings; ++i)
  {
    const double phi = Pi * (i + 0.5) / rings; // symmetric about the equator
    for (int j = 0; j < sectors; ++j)
    {
      const double theta = 2.0 * Pi * j / sectors;
      const glm::dvec3 local{ semi.x * std::sin(phi) * std::cos(theta),
        semi.y * std::sin(phi) * std::sin(theta), semi.z * std::cos(phi) };
      acc.AddPoint(centre + r * local);
    }
  }
  ExpectNear(acc.Centroid(), centre, 1e-13);
  const txk::PrincipalFrame frame = acc.Principal();
  ASSERT_TRUE(frame.Valid);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(Alignment(frame.Axes[k], r[k]), 1.0, 1e-12) << "axis " << k;
  }
  EXPECT_GT(frame.Variances[0], frame.Variances[1]);
  EXPECT_GT(frame.Variances[1], frame.Variances[2]);
  ExpectRightHandedOrthonormal(frame.Axes);
}

TEST(FrameFit, ExactMomentsOfOneTriangle)
{
  // The right triangle (0,0), (1,0), (0,1): area 1/2, centroid (1/3, 1/3),
  // var x = var y = 1/18, cov xy = -1/36 (from ∫x² = 1/12 and ∫xy = 1/24).
  txk::MomentAccumulator acc;
  acc.AddTriangle({ 0, 0, 5 }, { 1, 0, 5 }, { 0, 1, 5 });
  EXPECT_DOUBLE_EQ(acc.Weight(), 0.5);
  ExpectNear(acc.Centroid(), { 1.0 / 3.0, 1.0 / 3.0, 5.0 }, 1e-15);
  const glm::dmat3 c = acc.Covariance();
  EXPECT_NEAR(c[0][0], 1.0 / 18.0, 1e-15);
  EXPECT_NEAR(c[1][1], 1.0 / 18.0, 1e-15);
  EXPECT_NEAR(c[0][1], -1.0 / 36.0, 1e-15);
  EXPECT_NEAR(c[1][0], -1.0 / 36.0, 1e-15);
  EXPECT_NEAR(c[2][2], 0.0, 1e-15);
  // Exact moments do not change when the triangle is cut into its four midpoint triangles.
  const glm::dvec3 a{ 0.3, -1.0, 2.0 }, b{ 4.0, 0.5, -1.0 }, d{ -0.5, 3.0, 1.0 };
  txk::MomentAccumulator whole, parts;
  whole.AddTriangle(a, b, d);
  const glm::dvec3 ab = 0.5 * (a + b), bd = 0.5 * (b + d), da = 0.5 * (d + a);
  parts.AddTriangle(a, ab, da);
  parts.AddTriangle(ab, b, bd);
  parts.AddTriangle(da, bd, d);
  parts.AddTriangle(ab, bd, da);
  EXPECT_NEAR(parts.Weight(), whole.Weight(), 1e-13);
  ExpectNear(parts.Centroid(), whole.Centroid(), 1e-13);
  ExpectNear(parts.Covariance(), whole.Covariance(), 1e-13);
}

TEST(FrameFit, NonConvexPolygonEqualsItsTriangles)
{
  // An L-shaped hexagon in a tilted plane, and the same region as four proper triangles.
  const glm::dmat3 r = SkewRotation();
  const glm::dvec3 o{ 10.0, -3.0, 2.0 };
  auto at = [&](double x, double y) { return o + r[0] * x + r[1] * y; };
  const glm::dvec3 polygon[6] = { at(0, 0), at(2, 0), at(2, 1), at(1, 1), at(1, 3), at(0, 3) };
  txk::MomentAccumulator fan, triangles;
  fan.AddPolygon(polygon, 6);
  triangles.AddTriangle(at(0, 0), at(2, 0), at(2, 1));
  triangles.AddTriangle(at(0, 0), at(2, 1), at(1, 1));
  triangles.AddTriangle(at(0, 0), at(1, 1), at(0, 3));
  triangles.AddTriangle(at(1, 1), at(1, 3), at(0, 3));
  EXPECT_NEAR(fan.Weight(), 4.0, 1e-13);
  EXPECT_NEAR(triangles.Weight(), 4.0, 1e-13);
  ExpectNear(fan.Centroid(), triangles.Centroid(), 1e-13);
  ExpectNear(fan.Covariance(), triangles.Covariance(), 1e-13);
  EXPECT_EQ(fan.SampleCount(), 1u);
}

TEST(FrameFit, AreaWeightingIgnoresHowFinelyTheSurfaceIsCut)
{
  const glm::dvec3 centre{ 5.0, -4.0, 2.0 };
  const std::vector<glm::dvec3> triangles = UnevenCubeSurface(20);
  txk::MomentAccumulator surface, vertices;
  for (std::size_t k = 0; k < triangles.size(); k += 3)
  {
    surface.AddTriangle(centre + triangles[k], centre + triangles[k + 1], centre + triangles[k + 2]);
    for (int v = 0; v < 3; ++v)
    {
      vertices.AddPoint(centre + triangles[k + v]);
    }
  }
  EXPECT_NEAR(surface.Weight(), 24.0, 1e-12);
  ExpectNear(surface.Centroid(), centre, 1e-13);
  // The surface of [-1,1]³ is isotropic: each variance is (2·4·1 + 4·4·(1/3)) / 24 = 5/9.
  const txk::PrincipalFrame frame = surface.Principal();
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(frame.Variances[k], 5.0 / 9.0, 1e-13);
  }
  // The plain average of the vertices is dragged towards the finely cut +z face.
  EXPECT_GT(vertices.Centroid().z - centre.z, 0.5);
}

// ---- precision, merging ----

TEST(FrameFit, TranslationBy1e8KeepsPrecision)
{
  // Lattice spacings 1, 1/2, 1/4 are exact at 1e8 (whose ulp is 2^-26), so the points themselves
  // carry no rounding and any loss would be the accumulator's. Summing raw x² instead would lose
  // every digit here: (1e8)² needs 53 bits before the variance of about 1 even starts.
  const glm::dvec3 size{ 8.0, 4.0, 2.0 };
  const glm::dvec3 far{ 1e8, -1e8, 1e8 };
  const txk::MomentAccumulator near = BoxLattice({ 0.0, 0.0, 0.0 }, size, 9);
  const txk::MomentAccumulator away = BoxLattice(far, size, 9);
  ExpectNear(away.Centroid() - far, near.Centroid(), 1e-8);
  ExpectNear(away.Covariance(), near.Covariance(), 1e-12);
  const txk::PrincipalFrame a = away.Principal(), b = near.Principal();
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(Alignment(a.Axes[k], b.Axes[k]), 1.0, 1e-12);
    EXPECT_NEAR(a.Variances[k] / b.Variances[k], 1.0, 1e-12);
  }
  // Triangles far away: the exact triangle moments survive too.
  txk::MomentAccumulator t0, t1;
  t0.AddTriangle({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 });
  t1.AddTriangle(far, far + glm::dvec3{ 1, 0, 0 }, far + glm::dvec3{ 0, 1, 0 });
  EXPECT_NEAR(t1.Weight(), 0.5, 1e-15);
  ExpectNear(t1.Covariance(), t0.Covariance(), 1e-12);
  const txk::PlaneFit plane = away.Plane();
  EXPECT_TRUE(plane.Valid);
}

TEST(FrameFit, MergingTwoHalvesEqualsTheWhole)
{
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<glm::dvec3> points;
  for (int k = 0; k < 1000; ++k)
  {
    points.push_back({ 3.0 * gauss(rng) + 20.0, gauss(rng) - 4.0, 0.2 * gauss(rng) + 1.0 });
  }
  txk::MomentAccumulator whole, first, second, empty;
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    whole.AddPoint(points[k]);
    (k < 300 ? first : second).AddPoint(points[k]);
  }
  // Triangles too, split the same way.
  for (std::size_t k = 0; k + 2 < 60; k += 3)
  {
    whole.AddTriangle(points[k], points[k + 1], points[k + 2]);
    (k < 30 ? first : second).AddTriangle(points[k], points[k + 1], points[k + 2]);
  }
  txk::MomentAccumulator merged = first;
  merged += second;
  merged += empty;
  txk::MomentAccumulator reversed = empty;
  reversed += second;
  reversed += first;
  for (const txk::MomentAccumulator* m : { &merged, &reversed })
  {
    EXPECT_EQ(m->SampleCount(), whole.SampleCount());
    EXPECT_NEAR(m->Weight(), whole.Weight(), 1e-9);
    ExpectNear(m->Centroid(), whole.Centroid(), 1e-12);
    ExpectNear(m->Covariance(), whole.Covariance(), 1e-11);
    ExpectNear(m->BoundsMin(), whole.BoundsMin(), 0.0);
    ExpectNear(m->BoundsMax(), whole.BoundsMax(), 0.0);
  }
}

TEST(FrameFit, SavedStateRestoresTheAccumulatorBitForBit)
{
  // Far from the origin, with points and a triangle: the exchange between MPI ranks loses nothing.
  txk::MomentAccumulator acc;
  acc.AddPoint({ 1e8 + 0.25, -3.0, 7.5 });
  acc.AddPoint({ 1e8 - 1.5, 2.0, 7.0 }, 2.5);
  acc.AddTriangle({ 1e8, 0.0, 0.0 }, { 1e8 + 1.0, 0.0, 0.0 }, { 1e8, 1.0, 0.5 });
  double state[txk::MomentAccumulator::StateSize];
  acc.SaveState(state);
  const txk::MomentAccumulator copy = txk::MomentAccumulator::FromState(state);
  double again[txk::MomentAccumulator::StateSize];
  copy.SaveState(again);
  for (std::size_t k = 0; k < txk::MomentAccumulator::StateSize; ++k)
  {
    EXPECT_EQ(state[k], again[k]) << "state value " << k;
  }
  EXPECT_EQ(copy.SampleCount(), 3u);
  EXPECT_EQ(copy.Weight(), acc.Weight());
  ExpectNear(copy.Centroid(), acc.Centroid(), 0.0);
  ExpectNear(copy.Covariance(), acc.Covariance(), 0.0);
  // An empty accumulator survives the trip as empty (merging it adds nothing).
  txk::MomentAccumulator empty;
  empty.SaveState(state);
  txk::MomentAccumulator merged = acc;
  merged += txk::MomentAccumulator::FromState(state);
  EXPECT_TRUE(txk::MomentAccumulator::FromState(state).Empty());
  EXPECT_EQ(merged.SampleCount(), acc.SampleCount());
  ExpectNear(merged.Centroid(), acc.Centroid(), 0.0);
}

TEST(FrameFit, AxisRangesMeasureTheBoxInItsFrame)
{
  const glm::dmat3 r = SkewRotation();
  const glm::dvec3 o{ 1.0, 2.0, 3.0 };
  txk::AxisRangeAccumulator left(o, r[0], r[1], r[2]), right = left;
  EXPECT_TRUE(left.Empty());
  left.Add(o + r * glm::dvec3(-1.0, 0.5, 2.0));
  right.Add(o + r * glm::dvec3(3.0, -0.5, 0.0));
  left += right;
  ExpectNear(left.Lowest(), { -1.0, -0.5, 0.0 }, 1e-14);
  ExpectNear(left.Highest(), { 3.0, 0.5, 2.0 }, 1e-14);
}

// ---- degenerate input: defined results, Valid == false ----

TEST(FrameFitDegenerate, NothingAdded)
{
  const txk::MomentAccumulator acc;
  EXPECT_TRUE(acc.Empty());
  EXPECT_FALSE(acc.HasBounds());
  const txk::PrincipalFrame frame = acc.Principal();
  EXPECT_FALSE(frame.Valid);
  EXPECT_EQ(frame.Rank, 0);
  ExpectNear(frame.Center, glm::dvec3(0.0), 0.0);
  ExpectNear(frame.Axes[0], { 1, 0, 0 }, 0.0);
  ExpectNear(frame.Axes[2], { 0, 0, 1 }, 0.0);
  EXPECT_FALSE(acc.Plane().Valid);
}

TEST(FrameFitDegenerate, OnePointAndCoincidentPoints)
{
  for (int count : { 1, 50 })
  {
    txk::MomentAccumulator acc;
    const glm::dvec3 p{ 1e8 + 0.25, -3.0, 7.0 };
    for (int k = 0; k < count; ++k)
    {
      acc.AddPoint(p);
    }
    const txk::PrincipalFrame frame = acc.Principal();
    EXPECT_FALSE(frame.Valid);
    EXPECT_EQ(frame.Rank, 0);
    ExpectNear(frame.Center, p, 0.0);
    ExpectNear(frame.Variances, glm::dvec3(0.0), 0.0);
    ExpectNear(frame.Axes[1], { 0, 1, 0 }, 0.0);
  }
}

TEST(FrameFitDegenerate, ColinearPointsGiveTheLineAndACompletedFrame)
{
  const glm::dvec3 direction = glm::normalize(glm::dvec3{ 1.0, -2.0, 0.5 });
  const glm::dvec3 start{ 1e8, 4.0, -2.0 };
  txk::MomentAccumulator acc;
  for (int k = 0; k < 40; ++k)
  {
    acc.AddPoint(start + direction * (0.1 * k * k));
  }
  const txk::PrincipalFrame frame = acc.Principal();
  EXPECT_FALSE(frame.Valid);
  EXPECT_EQ(frame.Rank, 1);
  EXPECT_NEAR(Alignment(frame.Axes[0], direction), 1.0, 1e-12);
  ExpectRightHandedOrthonormal(frame.Axes);
  EXPECT_GT(frame.Variances[0], 0.0);
  EXPECT_EQ(frame.Variances[1], 0.0);
  EXPECT_FALSE(acc.Plane().Valid);
}

TEST(FrameFitDegenerate, ZeroAreaTrianglesKeepOnlyTheirBounds)
{
  txk::MomentAccumulator acc;
  acc.AddTriangle({ 0, 0, 0 }, { 2, 2, 2 }, { 1, 1, 1 });  // colinear
  acc.AddTriangle({ 4, 0, 0 }, { 4, 0, 0 }, { 4, 0, 0 });  // a point
  const glm::dvec3 line[2] = { { 0, 0, 0 }, { 1, 0, 0 } };
  acc.AddPolygon(line, 2);
  EXPECT_EQ(acc.Weight(), 0.0);
  EXPECT_EQ(acc.SampleCount(), 3u);
  ExpectNear(acc.BoundsMin(), { 0, 0, 0 }, 0.0);
  ExpectNear(acc.BoundsMax(), { 4, 2, 2 }, 0.0);
  ExpectNear(acc.Centroid(), { 2, 1, 1 }, 0.0); // the bounds' centre
  ExpectNear(acc.Covariance(), glm::dmat3(0.0), 0.0);
  EXPECT_FALSE(acc.Principal().Valid);
  // A real triangle added afterwards takes over the moments.
  acc.AddTriangle({ 0, 0, 0 }, { 3, 0, 0 }, { 0, 3, 0 });
  ExpectNear(acc.Centroid(), { 1, 1, 0 }, 1e-15);
  EXPECT_TRUE(acc.Principal().Valid);
}

} // namespace
