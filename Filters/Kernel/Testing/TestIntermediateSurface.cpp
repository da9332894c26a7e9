// Two-stage mapping kernel: ray hits on the intermediate surfaces (analytic rays, inside/outside,
// tangent and missing rays, far from the origin), the box atlas, and the four projections.
#include "txk/IntermediateSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{

constexpr double Pi = 3.14159265358979323846;

txk::IntermediateSurface UnitSphere(const glm::dvec3& center = glm::dvec3(0.0), double radius = 1.0)
{
  txk::SphereFrame frame;
  frame.Center = center;
  auto mapping = txk::SphereMapping::Create(frame, txk::SphereCover{});
  EXPECT_TRUE(mapping.has_value());
  return *txk::IntermediateSurface::FromSphere(*mapping, radius);
}

txk::IntermediateSurface ZCylinder(const glm::dvec3& base = glm::dvec3(0.0), double radius = 1.0,
  double height = 1.0)
{
  txk::CylinderFrame frame;
  frame.Base = base;
  txk::CylinderCover cover;
  cover.Height = height;
  auto mapping = txk::CylinderMapping::Create(frame, cover);
  EXPECT_TRUE(mapping.has_value());
  return *txk::IntermediateSurface::FromCylinder(*mapping, radius);
}

txk::IntermediateSurface XYPlane(double z = 0.0, double size = 1.0)
{
  auto mapping = txk::PlaneMapping::Create({ 0, 0, z }, { size, 0, 0 }, { 0, size, 0 });
  EXPECT_TRUE(mapping.has_value());
  return txk::IntermediateSurface::FromPlane(*mapping);
}

txk::IntermediateSurface Box(const glm::dvec3& center, const glm::dvec3& size)
{
  txk::BoxFrame frame;
  frame.Center = center;
  frame.Size = size;
  auto mapping = txk::BoxMapping::Create(frame);
  EXPECT_TRUE(mapping.has_value());
  return txk::IntermediateSurface::FromBox(*mapping);
}

void ExpectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance)
{
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// ---- sphere ----

TEST(IntermediateSphere, RayFromOutsideHitsTheNearSide)
{
  const auto s = UnitSphere({ 0, 0, 0 }, 2.0);
  const auto hit = s.Intersect({ -5, 0, 0 }, { 3, 0, 0 }); // direction length does not matter
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->T, 3.0, 1e-14);
  ExpectNear(hit->Point, { -2, 0, 0 }, 1e-14);
  ExpectNear(s.Normal(*hit), { -1, 0, 0 }, 1e-14);
}

TEST(IntermediateSphere, RayFromInsideLeavesThroughTheFarSide)
{
  const auto s = UnitSphere({ 1, 2, 3 }, 2.0);
  const glm::dvec3 origin{ 1.5, 2, 3 };
  const glm::dvec3 direction = glm::normalize(glm::dvec3{ 0, 1, 1 });
  const auto hit = s.Intersect(origin, direction);
  ASSERT_TRUE(hit);
  // |(0.5, t/√2, t/√2)| = 2  =>  t = √(4 - 0.25)
  EXPECT_NEAR(hit->T, std::sqrt(3.75), 1e-14);
  EXPECT_NEAR(glm::length(hit->Point - glm::dvec3(1, 2, 3)), 2.0, 1e-14);
  EXPECT_GT(glm::dot(hit->Point - origin, direction), 0.0);
}

TEST(IntermediateSphere, TangentRayTouchesAndOffsetRayMisses)
{
  const auto s = UnitSphere();
  const auto touch = s.Intersect({ -5, 1, 0 }, { 1, 0, 0 });
  ASSERT_TRUE(touch);
  // A tangent hit is only determined to about sqrt(machine epsilon) along the ray.
  ExpectNear(touch->Point, { 0, 1, 0 }, 1e-7);
  EXPECT_FALSE(s.Intersect({ -5, 1.0 + 1e-9, 0 }, { 1, 0, 0 }));
  // Pointing away from the sphere: both roots are behind.
  EXPECT_FALSE(s.Intersect({ -5, 0, 0 }, { -1, 0, 0 }));
  // Zero and NaN directions cannot be cast.
  EXPECT_FALSE(s.Intersect({ -5, 0, 0 }, { 0, 0, 0 }));
  EXPECT_FALSE(s.Intersect({ -5, 0, 0 }, { std::numeric_limits<double>::quiet_NaN(), 1, 0 }));
}

TEST(IntermediateSphere, RayStartingOnTheSurfaceHitsAtItsStart)
{
  const auto s = UnitSphere();
  const auto hit = s.Intersect({ 0, 0, 1 }, { 0, 0, 1 });
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->T, 0.0);
  ExpectNear(hit->Point, { 0, 0, 1 }, 1e-15);
}

TEST(IntermediateSphere, FarFromTheOriginKeepsPrecision)
{
  const glm::dvec3 c{ 1e8, -1e8, 1e8 };
  const auto s = UnitSphere(c, 1.0);
  const auto hit = s.Intersect(c + glm::dvec3(0.25, 0.5, -0.25), { 0, 1, 0 });
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->T, std::sqrt(1.0 - 0.125) - 0.5, 1e-7);
  // The hit maps to the same (u,v) as the unit direction seen from the centre.
  const glm::dvec3 local = hit->Point - c;
  const glm::dvec2 uv = s.Map(*hit);
  EXPECT_NEAR(uv.x, std::atan2(local.y, local.x) / (2 * Pi), 1e-7);
  EXPECT_NEAR(uv.y, std::acos(local.z / glm::length(local)) / Pi, 1e-7);
}

TEST(IntermediateSphere, ClosestPointIsTheCentralProjection)
{
  const auto s = UnitSphere({ 0, 0, 0 }, 3.0);
  const auto hit = s.ClosestPoint({ 1, 1, 1 });
  ExpectNear(hit.Point, glm::dvec3(3.0 / std::sqrt(3.0)), 1e-14);
  // The centre goes to the Reference direction (documented), never NaN.
  const auto centre = s.ClosestPoint({ 0, 0, 0 });
  ExpectNear(centre.Point, { 3, 0, 0 }, 0.0);
  EXPECT_NEAR(s.Map(centre).y, 0.5, 1e-15);
  // The poles are flagged.
  EXPECT_TRUE(s.IsPole(s.ClosestPoint({ 0, 0, 5 })));
  EXPECT_FALSE(s.IsPole(hit));
}

// ---- cylinder ----

TEST(IntermediateCylinder, HitsFromOutsideAndInside)
{
  const auto c = ZCylinder({ 0, 0, 0 }, 2.0, 4.0);
  const auto outside = c.Intersect({ 5, 0, 1 }, { -1, 0, 0 });
  ASSERT_TRUE(outside);
  EXPECT_NEAR(outside->T, 3.0, 1e-14);
  ExpectNear(outside->Point, { 2, 0, 1 }, 1e-14);
  ExpectNear(c.Normal(*outside), { 1, 0, 0 }, 1e-14);
  // From the axis, upward at 45 degrees: exits at radius 2, height 2 + 2.
  const auto inside = c.Intersect({ 0, 0, 2 }, { 0, 1, 1 });
  ASSERT_TRUE(inside);
  ExpectNear(inside->Point, { 0, 2, 4 }, 1e-14);
  EXPECT_NEAR(inside->T, 2.0 * std::sqrt(2.0), 1e-14);
  const glm::dvec2 uv = c.Map(*inside);
  EXPECT_NEAR(uv.x, 0.25, 1e-15);
  EXPECT_NEAR(uv.y, 1.0, 1e-15);
}

TEST(IntermediateCylinder, ParallelTangentAndMissingRays)
{
  const auto c = ZCylinder({ 0, 0, 0 }, 1.0);
  EXPECT_FALSE(c.Intersect({ 0.5, 0, 0 }, { 0, 0, 1 })); // along the axis: never reaches the wall
  // Off parallel by rounding noise only (as p - centroid along the axis gives): still parallel,
  // not a hit 1e17 away.
  EXPECT_FALSE(c.Intersect({ 0, 0, 0 }, { 1e-17, 0, 1 }));
  // Clearly tilted, however steeply: a genuine far hit.
  const auto steep = c.Intersect({ 0, 0, 0 }, { 1e-6, 0, 1 });
  ASSERT_TRUE(steep);
  EXPECT_NEAR(steep->Point.z, 1e6, 1e-3);
  const auto touch = c.Intersect({ -3, 1, 7 }, { 1, 0, 0 });
  ASSERT_TRUE(touch);
  ExpectNear(touch->Point, { 0, 1, 7 }, 1e-7);
  EXPECT_FALSE(c.Intersect({ -3, 1.001, 7 }, { 1, 0, 0 }));
  EXPECT_FALSE(c.Intersect({ -3, 0, 0 }, { -1, 0, 0.5 }));
}

TEST(IntermediateCylinder, TiltedAxisFarFromTheOrigin)
{
  const glm::dvec3 base{ 5e7, 5e7, -5e7 };
  const glm::dvec3 axis = glm::normalize(glm::dvec3{ 1, 1, 0 });
  txk::CylinderFrame frame{ base, axis, { 0, 0, 1 } };
  auto mapping = txk::CylinderMapping::Create(frame, txk::CylinderCover{});
  ASSERT_TRUE(mapping);
  const auto c = *txk::IntermediateSurface::FromCylinder(*mapping, 0.5);
  // From a point on the axis, straight along the reference direction.
  const auto hit = c.Intersect(base + 3.0 * axis, { 0, 0, 1 });
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->T, 0.5, 1e-7);
  const glm::dvec2 uv = c.Map(*hit);
  EXPECT_NEAR(std::min(uv.x, 1.0 - uv.x), 0.0, 1e-7); // theta = 0, up to the wrap
  EXPECT_NEAR(uv.y, 3.0, 1e-7);
}

TEST(IntermediateCylinder, ClosestPointIsRadialAtTheSameHeight)
{
  const auto c = ZCylinder({ 0, 0, 1 }, 2.0);
  ExpectNear(c.ClosestPoint({ 0.5, 0.5, 3 }).Point, { std::sqrt(2.0), std::sqrt(2.0), 3 }, 1e-14);
  ExpectNear(c.ClosestPoint({ 10, 0, -1 }).Point, { 2, 0, -1 }, 1e-14);
  // On the axis: the Reference side (documented).
  ExpectNear(c.ClosestPoint({ 0, 0, 5 }).Point, { 2, 0, 5 }, 0.0);
}

// Cylinders and spheres of radius 2^-900 to 2^1000 (about 1e-271 to 1e301), and the rays
// scaled with them: the hits are those of radius 1 scaled by the same power of two. The ray
// quadratics square the coordinates, which overflowed beyond about 1e154 (no hit) and lost
// every digit below about 1e-154.
TEST(IntermediateSurfaces, CylinderAndSphereHitsScaleWithTheirRadius)
{
  auto scaled = [](const glm::dvec3& v, int e) {
    return glm::dvec3(std::ldexp(v.x, e), std::ldexp(v.y, e), std::ldexp(v.z, e));
  };
  const glm::dvec3 centre{ 0.25, -0.5, 0.75 };
  // From outside towards the axis, and from inside.
  const glm::dvec3 from[] = { centre + glm::dvec3{ 3, 0.5, 0.25 }, centre + glm::dvec3{ 0.25, -0.25, 0.125 } };
  const glm::dvec3 direction{ -1, -0.125, 0.0625 };
  for (const bool sphere : { false, true })
  {
    const auto unit = sphere ? UnitSphere(centre, 1.5) : ZCylinder(centre, 1.5, 2.0);
    for (const int e : { -900, -600, -300, 300, 600, 1000 })
    {
      const auto big = sphere ? UnitSphere(scaled(centre, e), std::ldexp(1.5, e))
                              : ZCylinder(scaled(centre, e), std::ldexp(1.5, e), std::ldexp(2.0, e));
      for (const glm::dvec3& origin : from)
      {
        const auto expected = unit.Intersect(origin, direction);
        const auto hit = big.Intersect(scaled(origin, e), direction);
        ASSERT_TRUE(expected);
        ASSERT_TRUE(hit) << (sphere ? "sphere" : "cylinder") << " at 2^" << e;
        ExpectNear(scaled(hit->Point, -e), expected->Point, 1e-14);
        EXPECT_NEAR(std::ldexp(hit->T, -e), expected->T, 1e-14);
        const glm::dvec2 uv = big.Map(*hit), uvExpected = unit.Map(*expected);
        EXPECT_NEAR(uv.x, uvExpected.x, 1e-14);
        EXPECT_NEAR(uv.y, uvExpected.y, 1e-14);
        const glm::dvec3 p = scaled(origin, e);
        ExpectNear(scaled(big.ClosestPoint(p).Point, -e), unit.ClosestPoint(origin).Point, 1e-14);
      }
    }
  }
}

// ---- plane ----

TEST(IntermediatePlane, HitsFromEitherSideAndMissesWhenParallelOrBehind)
{
  const auto p = XYPlane(2.0, 4.0);
  const auto below = p.Intersect({ 1, 1, 0 }, { 0, 0, 1 });
  ASSERT_TRUE(below);
  EXPECT_NEAR(below->T, 2.0, 1e-15);
  const glm::dvec2 uv = p.Map(*below);
  EXPECT_NEAR(uv.x, 0.25, 1e-15);
  EXPECT_NEAR(uv.y, 0.25, 1e-15);
  const auto above = p.Intersect({ 0, 0, 5 }, { 1, 0, -1 });
  ASSERT_TRUE(above);
  ExpectNear(above->Point, { 3, 0, 2 }, 1e-14);
  EXPECT_FALSE(p.Intersect({ 0, 0, 0 }, { 1, 1, 0 }));  // parallel
  EXPECT_FALSE(p.Intersect({ 0, 0, 0 }, { 0, 0, -1 })); // facing away
  ExpectNear(p.ClosestPoint({ 7, -3, 11 }).Point, { 7, -3, 2 }, 1e-14);
}

// ---- box ----

TEST(IntermediateBox, EntryFaceFromOutsideExitFaceFromInside)
{
  const auto b = Box({ 1, 1, 1 }, { 2, 4, 6 }); // spans [0,2] x [-1,3] x [-2,4]
  const auto entry = b.Intersect({ -3, 1, 1 }, { 1, 0, 0 });
  ASSERT_TRUE(entry);
  EXPECT_EQ(entry->Face, txk::BoxFace::MinusX);
  EXPECT_NEAR(entry->T, 3.0, 1e-14);
  ExpectNear(entry->Point, { 0, 1, 1 }, 1e-14);
  ExpectNear(b.Normal(*entry), { -1, 0, 0 }, 0.0);

  const auto exit = b.Intersect({ 1, 1, 1 }, { 0, 0, 1 });
  ASSERT_TRUE(exit);
  EXPECT_EQ(exit->Face, txk::BoxFace::PlusZ);
  ExpectNear(exit->Point, { 1, 1, 4 }, 1e-14);

  // Diagonal from inside: leaves through the nearer slab (x reaches 2 before y reaches 3).
  const auto diagonal = b.Intersect({ 1, 1, 1 }, { 1, 1, 0 });
  ASSERT_TRUE(diagonal);
  EXPECT_EQ(diagonal->Face, txk::BoxFace::PlusX);
  ExpectNear(diagonal->Point, { 2, 2, 1 }, 1e-14);
}

TEST(IntermediateBox, MissesAndGrazes)
{
  const auto b = Box({ 0, 0, 0 }, { 2, 2, 2 });
  EXPECT_FALSE(b.Intersect({ -3, 2, 0 }, { 1, 0, 0 }));   // parallel, outside the y slab
  EXPECT_FALSE(b.Intersect({ -3, 0, 0 }, { -1, 0, 0 }));  // facing away
  EXPECT_FALSE(b.Intersect({ -3, 0, 0 }, { 1, 2.5, 0 })); // passes beside
  // Through an edge exactly: a hit on the edge, never NaN.
  const auto edge = b.Intersect({ -2, -2, 0 }, { 1, 1, 0 });
  ASSERT_TRUE(edge);
  ExpectNear(edge->Point, { -1, -1, 0 }, 1e-14);
}

TEST(IntermediateBox, FarFromTheOriginAndRotated)
{
  txk::BoxFrame frame;
  frame.Center = { -3e8, 2e8, 1e8 };
  frame.AxisX = { 0, 1, 0 };
  frame.AxisY = { -1, 0, 0 }; // Z = X × Y = +z
  frame.Size = { 1, 2, 3 };
  auto mapping = txk::BoxMapping::Create(frame);
  ASSERT_TRUE(mapping);
  const auto b = txk::IntermediateSurface::FromBox(*mapping);
  const auto hit = b.Intersect(frame.Center + glm::dvec3(0, 10, 0), { 0, -1, 0 });
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->Face, txk::BoxFace::PlusX); // world +y is the box's +X
  EXPECT_NEAR(hit->T, 9.5, 1e-7);
  const glm::dvec2 uv = b.Map(*hit);
  EXPECT_NEAR(uv.x, 0.5 / 3.0, 1e-7); // centre of the +X cell
  EXPECT_NEAR(uv.y, 0.25, 1e-7);
}

TEST(IntermediateBox, ClosestPointIsTheNearestFacePoint)
{
  const auto b = Box({ 0, 0, 0 }, { 2, 4, 6 });
  const auto inside = b.ClosestPoint({ 0.8, 0.5, 0.5 }); // 0.2 from +X, 1.5 from +Y, 2.5 from +Z
  EXPECT_EQ(inside.Face, txk::BoxFace::PlusX);
  ExpectNear(inside.Point, { 1, 0.5, 0.5 }, 1e-15);
  const auto outside = b.ClosestPoint({ 0.5, -7, 1 });
  EXPECT_EQ(outside.Face, txk::BoxFace::MinusY);
  ExpectNear(outside.Point, { 0.5, -2, 1 }, 1e-15);
  const auto corner = b.ClosestPoint({ 5, 5, 5 }); // clamped to the corner region
  ExpectNear(corner.Point, { 1, 2, 3 }, 1e-15);
}

TEST(BoxMapping, AtlasCellsAndOrientation)
{
  txk::BoxFrame frame;
  frame.Size = { 2, 2, 2 };
  auto m = txk::BoxMapping::Create(frame);
  ASSERT_TRUE(m);
  const struct
  {
    glm::dvec3 Centre;
    txk::BoxFace Face;
    double U, V;
  } faces[] = {
    { { 1, 0, 0 }, txk::BoxFace::PlusX, 0.5 / 3, 0.25 },
    { { -1, 0, 0 }, txk::BoxFace::MinusX, 0.5 / 3, 0.75 },
    { { 0, 1, 0 }, txk::BoxFace::PlusY, 1.5 / 3, 0.25 },
    { { 0, -1, 0 }, txk::BoxFace::MinusY, 1.5 / 3, 0.75 },
    { { 0, 0, 1 }, txk::BoxFace::PlusZ, 2.5 / 3, 0.25 },
    { { 0, 0, -1 }, txk::BoxFace::MinusZ, 2.5 / 3, 0.75 },
  };
  for (const auto& f : faces)
  {
    EXPECT_EQ(m->FaceOf(f.Centre), f.Face);
    const glm::dvec2 uv = m->Map(f.Centre);
    EXPECT_NEAR(uv.x, f.U, 1e-15);
    EXPECT_NEAR(uv.y, f.V, 1e-15);
    ExpectNear(m->Normal(f.Face), f.Centre, 0.0);
    // Not mirrored when seen from outside: du × dv along the face points outward.
    const double h = 1e-3;
    glm::dvec3 t1(0.0), t2(0.0);
    for (int k = 0; k < 3; ++k)
    {
      glm::dvec3 step(0.0);
      step[k] = h;
      const glm::dvec2 d = m->Map(f.Centre + step, f.Face) - m->Map(f.Centre - step, f.Face);
      t1[k] = d.x;
      t2[k] = d.y;
    }
    EXPECT_GT(glm::dot(glm::cross(t1, t2), f.Centre), 0.0);
  }
  // Corners of a face land on the corners of its cell.
  const glm::dvec2 corner = m->Map({ 1, -1, -1 }, txk::BoxFace::PlusX);
  EXPECT_NEAR(corner.x, 0.0, 1e-15);
  EXPECT_NEAR(corner.y, 0.0, 1e-15);
}

TEST(BoxMapping, RejectsBadFrames)
{
  std::string error;
  txk::BoxFrame frame;
  frame.Size = { 1, 0, 1 };
  EXPECT_FALSE(txk::BoxMapping::Create(frame, &error));
  EXPECT_NE(error.find("positive"), std::string::npos);
  frame = txk::BoxFrame{};
  frame.AxisY = { 2, 0, 0 };
  EXPECT_FALSE(txk::BoxMapping::Create(frame, &error));
  EXPECT_NE(error.find("parallel"), std::string::npos);
  frame = txk::BoxFrame{};
  frame.Center.x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(txk::BoxMapping::Create(frame, &error));
  EXPECT_NE(error.find("NaN or infinite"), std::string::npos);
}

TEST(IntermediateSurface, RejectsBadRadius)
{
  auto sphere = txk::SphereMapping::Create(txk::SphereFrame{}, txk::SphereCover{});
  auto cylinder = txk::CylinderMapping::Create(txk::CylinderFrame{}, txk::CylinderCover{});
  std::string error;
  EXPECT_FALSE(txk::IntermediateSurface::FromSphere(*sphere, 0.0, &error));
  EXPECT_NE(error.find("radius"), std::string::npos);
  EXPECT_FALSE(txk::IntermediateSurface::FromCylinder(*cylinder, -1.0, &error));
  EXPECT_FALSE(txk::IntermediateSurface::FromCylinder(
    *cylinder, std::numeric_limits<double>::quiet_NaN(), &error));
}

// ---- the four projections ----

TEST(TwoStageProjector, ObjectNormalTakesTheNearerOfBothDirections)
{
  const auto plane = XYPlane(0.0);
  const txk::TwoStageProjector projector(plane, txk::TwoStageProjection::ObjectNormal);
  // Normal pointing away from the plane: the backward ray hits.
  auto r = projector.Project({ 1, 2, 3 }, { 0, 0, 5 });
  EXPECT_FALSE(r.Missed);
  ExpectNear(r.Hit.Point, { 1, 2, 0 }, 1e-15);
  // Tilted normal: hits where the normal line crosses the plane, not the foot of the perpendicular.
  r = projector.Project({ 0, 0, 2 }, { 1, 0, 1 });
  ExpectNear(r.Hit.Point, { -2, 0, 0 }, 1e-14);
  // Inside a sphere both ways hit; the nearer one wins.
  const auto sphere = UnitSphere({ 0, 0, 0 }, 2.0);
  const txk::TwoStageProjector onSphere(sphere, txk::TwoStageProjection::ObjectNormal);
  r = onSphere.Project({ 0, 0, -1.5 }, { 0, 0, 1 });
  ExpectNear(r.Hit.Point, { 0, 0, -2 }, 1e-14);
  EXPECT_TRUE(r.Pole);
}

TEST(TwoStageProjector, MissesFallBackToTheIntermediateNormal)
{
  const auto plane = XYPlane(0.0);
  const txk::TwoStageProjector projector(plane, txk::TwoStageProjection::ObjectNormal);
  const auto parallel = projector.Project({ 1, 2, 3 }, { 1, 0, 0 });
  EXPECT_TRUE(parallel.Missed);
  ExpectNear(parallel.Hit.Point, { 1, 2, 0 }, 1e-15);
  const auto zeroNormal = projector.Project({ 1, 2, 3 }, { 0, 0, 0 });
  EXPECT_TRUE(zeroNormal.Missed);
  EXPECT_TRUE(std::isfinite(zeroNormal.UV.x) && std::isfinite(zeroNormal.UV.y));
}

TEST(TwoStageProjector, CentroidRayScalesAlongTheLineFromTheCentroid)
{
  const auto cylinder = ZCylinder({ 0, 0, 0 }, 2.0, 1.0);
  const txk::TwoStageProjector projector(
    cylinder, txk::TwoStageProjection::CentroidRay, { 0, 0, 0 });
  const auto r = projector.Project({ 0.5, 0.0, 0.25 }, { 0, 0, 0 });
  EXPECT_FALSE(r.Missed);
  ExpectNear(r.Hit.Point, { 2.0, 0.0, 1.0 }, 1e-14); // (0.5, 0, 0.25) scaled by 4
  // The centroid itself has no direction.
  EXPECT_TRUE(projector.Project({ 0, 0, 0 }, { 0, 0, 1 }).Missed);
}

TEST(TwoStageProjector, ReflectedRayMirrorsTheViewDirection)
{
  const auto plane = XYPlane(5.0, 10.0);
  const txk::TwoStageProjector projector(
    plane, txk::TwoStageProjection::ReflectedRay, glm::dvec3(0.0), { -3, 0, 3 });
  // View (3,0,-3) reflected about +z is (3,0,3): from the origin it meets z = 5 at x = 5.
  const auto r = projector.Project({ 0, 0, 0 }, { 0, 0, 2 });
  EXPECT_FALSE(r.Missed);
  ExpectNear(r.Hit.Point, { 5, 0, 5 }, 1e-14);
  EXPECT_NEAR(r.UV.x, 0.5, 1e-15);
  // Reflecting about -n is the same as about n.
  ExpectNear(projector.Project({ 0, 0, 0 }, { 0, 0, -1 }).Hit.Point, { 5, 0, 5 }, 1e-14);
  // Seen from below, the reflection goes down, away from the plane: a miss, flagged, and the
  // point falls back to the foot of its perpendicular.
  const txk::TwoStageProjector below(
    plane, txk::TwoStageProjection::ReflectedRay, glm::dvec3(0.0), { -3, 0, -3 });
  const auto away = below.Project({ 1, 2, 0 }, { 0, 0, 1 });
  EXPECT_TRUE(away.Missed);
  ExpectNear(away.Hit.Point, { 1, 2, 5 }, 1e-14);
  // A view along the surface (grazing, parallel to the plane) misses.
  const txk::TwoStageProjector grazing(
    plane, txk::TwoStageProjection::ReflectedRay, glm::dvec3(0.0), { -3, 0, 0 });
  EXPECT_TRUE(grazing.Project({ 0, 0, 0 }, { 0, 0, 1 }).Missed);
}

TEST(TwoStageProjector, SphereMeshAgreesWithTheDirectMappings)
{
  // Points of a sphere of radius 0.7 inside a cylinder and a sphere of radius 2, same centre.
  const glm::dvec3 centre{ 0.3, -0.2, 0.1 };
  txk::CylinderFrame cframe;
  cframe.Base = centre;
  txk::CylinderCover ccover;
  ccover.Height = 2.0;
  auto cmap = txk::CylinderMapping::Create(cframe, ccover);
  txk::SphereFrame sframe;
  sframe.Center = centre;
  auto smap = txk::SphereMapping::Create(sframe, txk::SphereCover{});
  ASSERT_TRUE(cmap && smap);
  const auto cylinder = *txk::IntermediateSurface::FromCylinder(*cmap, 2.0);
  const auto sphere = *txk::IntermediateSurface::FromSphere(*smap, 2.0);
  const txk::TwoStageProjector radial(cylinder, txk::TwoStageProjection::IntermediateNormal);
  const txk::TwoStageProjector normal(sphere, txk::TwoStageProjection::ObjectNormal);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int k = 0; k < 200; ++k)
  {
    const glm::dvec3 direction = glm::normalize(glm::dvec3(uni(rng), uni(rng), uni(rng)));
    const glm::dvec3 p = centre + 0.7 * direction;
    const glm::dvec2 direct = cmap->Map(p);
    const auto viaCylinder = radial.Project(p, direction);
    EXPECT_NEAR(viaCylinder.UV.x, direct.x, 1e-12);
    EXPECT_NEAR(viaCylinder.UV.y, direct.y, 1e-12);
    const glm::dvec2 directSphere = smap->Map(p);
    const auto viaSphere = normal.Project(p, direction);
    EXPECT_FALSE(viaSphere.Missed);
    EXPECT_NEAR(viaSphere.UV.x, directSphere.x, 1e-12);
    EXPECT_NEAR(viaSphere.UV.y, directSphere.y, 1e-12);
  }
}

} // namespace
