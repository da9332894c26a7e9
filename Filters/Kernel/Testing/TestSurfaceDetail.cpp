#include "txk/SurfaceDetail.h"

#include "TextureFromFunction.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using txktest::MakeTexture;

txk::SampleOptions ClampedTrilinear()
{
  txk::SampleOptions options;
  options.Method = txk::FilterMethod::Trilinear;
  options.WrapU = options.WrapV = txk::WrapMode::Clamp;
  return options;
}

void ExpectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance)
{
  EXPECT_NEAR(a.x, b.x, tolerance) << "(" << a.x << ", " << a.y << ", " << a.z << ")";
  EXPECT_NEAR(a.y, b.y, tolerance) << "(" << a.x << ", " << a.y << ", " << a.z << ")";
  EXPECT_NEAR(a.z, b.z, tolerance) << "(" << a.x << ", " << a.y << ", " << a.z << ")";
}

bool IsFinite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The plane P(u, v) = origin + u·a + v·b as one triangle with its texture coordinates.
struct PlaneTriangle
{
  glm::dvec3 P[3];
  glm::dvec2 UV[3];
};

PlaneTriangle MakePlaneTriangle(const glm::dvec3& origin, const glm::dvec3& a, const glm::dvec3& b,
  const glm::dvec2 uv[3])
{
  PlaneTriangle t;
  for (int k = 0; k < 3; ++k)
  {
    t.UV[k] = uv[k];
    t.P[k] = origin + uv[k].x * a + uv[k].y * b;
  }
  return t;
}

TEST(SurfaceDetail, TangentFrameRecoversTheParameterization)
{
  // Skew, non-unit axes, an arbitrary uv triangle, 1e7 away from the origin.
  const glm::dvec3 a{ 2.0, 0.5, -0.25 }, b{ -0.3, 1.5, 0.75 };
  for (const glm::dvec3 origin : { glm::dvec3(0.0), glm::dvec3(1e7, -2e7, 3e7) })
  {
    const glm::dvec2 uv[3] = { { 0.1, 0.2 }, { 0.7, 0.25 }, { 0.3, 0.9 } };
    const PlaneTriangle t = MakePlaneTriangle(origin, a, b, uv);
    const txk::TangentFrame frame =
      txk::TriangleTangentFrame(t.P[0], t.P[1], t.P[2], t.UV[0], t.UV[1], t.UV[2]);
    ASSERT_TRUE(frame.Valid);
    // Positions of 3e7 carry ~4e-9 of rounding; over uv edges of ~0.6 that is ~1e-8 in dP/du.
    const double tolerance = glm::length(origin) > 0.0 ? 1e-7 : 1e-13;
    ExpectNear(frame.dPdu, a, tolerance);
    ExpectNear(frame.dPdv, b, tolerance);
  }
}

TEST(SurfaceDetail, TangentFrameOfDegenerateTrianglesIsInvalidAndZero)
{
  const glm::dvec3 p0{ 0, 0, 0 }, p1{ 1, 0, 0 }, p2{ 0, 1, 0 };
  // Zero-area uv triangle (colinear uvs), all uvs equal, colinear positions, repeated point, NaN.
  const txk::TangentFrame cases[] = {
    txk::TriangleTangentFrame(p0, p1, p2, { 0, 0 }, { 0.5, 0.5 }, { 1, 1 }),
    txk::TriangleTangentFrame(p0, p1, p2, { 0.3, 0.3 }, { 0.3, 0.3 }, { 0.3, 0.3 }),
    txk::TriangleTangentFrame(p0, p1, { 2, 0, 0 }, { 0, 0 }, { 1, 0 }, { 0, 1 }),
    txk::TriangleTangentFrame(p0, p0, p2, { 0, 0 }, { 1, 0 }, { 0, 1 }),
    txk::TriangleTangentFrame(p0, p1, { kNaN, 0, 0 }, { 0, 0 }, { 1, 0 }, { 0, 1 }),
    txk::TriangleTangentFrame(p0, p1, p2, { 0, 0 }, { kInf, 0 }, { 0, 1 }),
  };
  for (const txk::TangentFrame& frame : cases)
  {
    EXPECT_FALSE(frame.Valid);
    EXPECT_EQ(frame.dPdu, glm::dvec3(0.0));
    EXPECT_EQ(frame.dPdv, glm::dvec3(0.0));
  }
}

TEST(SurfaceDetail, OrthonormalBasisFollowsTheUVOrientation)
{
  const glm::dvec3 n{ 0, 0, 1 };
  // Right-handed layout: T = x, B = y. dP/du not perpendicular to n is projected.
  txk::TangentBasis basis = txk::OrthonormalTangentBasis(n, { 2, 0, 1 }, { 0.3, 3, 0 });
  ASSERT_TRUE(basis.Valid);
  ExpectNear(basis.T, { 1, 0, 0 }, 1e-15);
  ExpectNear(basis.B, { 0, 1, 0 }, 1e-15);
  ExpectNear(basis.N, n, 0.0);
  // Mirrored layout (v runs down): B flips, T stays.
  basis = txk::OrthonormalTangentBasis(n, { 2, 0, 0 }, { 0, -3, 0 });
  ASSERT_TRUE(basis.Valid);
  ExpectNear(basis.T, { 1, 0, 0 }, 1e-15);
  ExpectNear(basis.B, { 0, -1, 0 }, 1e-15);
  EXPECT_EQ(txk::Handedness(n, { 2, 0, 0 }, { 0, -3, 0 }), -1.0);
  // Orthonormal for a skew frame and a slanted normal.
  basis = txk::OrthonormalTangentBasis({ 0.2, -0.4, 1.1 }, { 1, 0.6, 0.1 }, { -0.5, 1, 0.3 });
  ASSERT_TRUE(basis.Valid);
  EXPECT_NEAR(glm::length(basis.T), 1.0, 1e-14);
  EXPECT_NEAR(glm::length(basis.B), 1.0, 1e-14);
  EXPECT_NEAR(glm::dot(basis.T, basis.N), 0.0, 1e-14);
  EXPECT_NEAR(glm::dot(basis.B, basis.N), 0.0, 1e-14);
  EXPECT_NEAR(glm::dot(basis.T, basis.B), 0.0, 1e-14);
  EXPECT_GT(glm::dot(glm::cross(basis.T, basis.B), basis.N), 0.999);
  // dP/du parallel to n, zero or NaN: no frame, but still an orthonormal pair and the normal.
  for (const glm::dvec3 dPdu : { glm::dvec3(0, 0, 2), glm::dvec3(0.0), glm::dvec3(kNaN, 0, 0) })
  {
    basis = txk::OrthonormalTangentBasis(n, dPdu, { 0, 1, 0 });
    EXPECT_FALSE(basis.Valid);
    EXPECT_NEAR(glm::dot(basis.T, basis.N), 0.0, 1e-15);
    EXPECT_NEAR(glm::dot(basis.B, basis.N), 0.0, 1e-15);
    ExpectNear(basis.N, n, 0.0);
  }
}

// The plane z = 0 with P = (a·u, b·v, 0) and the height h = scale·(cu·u + cv·v): Blinn's normal must
// be the exact normal of the displaced plane z = scale·(cu·x/a + cv·y/b).
TEST(SurfaceDetail, LinearRampOnAPlaneGivesTheAnalyticTiltedNormal)
{
  const double cu = 0.6, cv = -0.3, scale = 0.5, a = 2.0, b = 3.0;
  // Heights stay inside [0, 1] over the texture.
  const txk::MipPyramid ramp = MakeTexture(64, 32, 1, [&](double u, double v, float* out) {
    out[0] = static_cast<float>(0.4 + cu * u + cv * v);
  });
  const glm::dvec3 expected =
    glm::normalize(glm::dvec3(-scale * cu / a, -scale * cv / b, 1.0));
  const glm::dvec3 n{ 0, 0, 1 }, dPdu{ a, 0, 0 }, dPdv{ 0, b, 0 };
  // Magnified (no footprint) and minified by 4 and 8 texels: the mip levels of a linear ramp are
  // the same ramp, so the interior gives the same normal.
  for (const double footprint : { 0.0, 4.0 / 64.0, 8.0 / 64.0 })
  {
    txk::Footprint fp;
    fp.dUVdx = { footprint, 0.0 };
    fp.dUVdy = { 0.0, footprint };
    for (const glm::dvec2 uv : { glm::dvec2(0.5, 0.5), glm::dvec2(0.37, 0.61) })
    {
      const glm::dvec3 bumped =
        txk::BumpMappedNormal(ramp, ClampedTrilinear(), uv, fp, n, dPdu, dPdv, scale);
      // float texels: 1e-6 of relative rounding in the differences.
      ExpectNear(bumped, expected, 2e-5);
    }
  }
  // The height gradient itself, per unit of u and v.
  const txk::HeightGradient g = txk::SampleHeightGradient(ramp, ClampedTrilinear(), { 0.5, 0.5 }, {});
  EXPECT_NEAR(g.dHdu, cu, 1e-5);
  EXPECT_NEAR(g.dHdv, cv, 1e-5);
  // Height up = outward: a ramp rising along +u tilts the normal towards −u.
  const glm::dvec3 up = txk::BumpNormal(n, dPdu, dPdv, 1.0, 0.0);
  EXPECT_LT(up.x, 0.0);
  EXPECT_GT(up.z, 0.0);
  // Vertex normals are unit, dP/du and dP/dv need not be perpendicular to them: their normal
  // components do not change the result.
  ExpectNear(txk::BumpNormal(n, dPdu + glm::dvec3(0, 0, 5), dPdv - glm::dvec3(0, 0, 2), 0.3, -0.2),
    txk::BumpNormal(n, dPdu, dPdv, 0.3, -0.2), 1e-15);
}

// The same surface and height, parameterized by uv rotated by θ: the normal in world space must
// be the same, i.e. the perturbation rotates with the layout. Also for a mirrored layout.
TEST(SurfaceDetail, RotatedUVLayoutRotatesThePerturbation)
{
  // World height field H(x, y) = gx·x + gy·y over the plane z = 0: analytic normal (−gx, −gy, 1).
  const double gx = 0.25, gy = -0.4;
  const glm::dvec3 expected = glm::normalize(glm::dvec3(-gx, -gy, 1.0));
  const glm::dvec3 n{ 0, 0, 1 };
  for (const double degrees : { 0.0, 30.0, 90.0, 135.0, 200.0 })
  {
    for (const double mirror : { 1.0, -1.0 })
    {
      const double theta = degrees * M_PI / 180.0;
      // u along (cos, sin), v along mirror·(−sin, cos), both of length s (world units per uv unit).
      const double s = 1.5;
      const glm::dvec3 dPdu = s * glm::dvec3(std::cos(theta), std::sin(theta), 0);
      const glm::dvec3 dPdv = mirror * s * glm::dvec3(-std::sin(theta), std::cos(theta), 0);
      // The height in uv: H(P(u, v)), so h_u = ∇H·dP/du, h_v = ∇H·dP/dv.
      const glm::dvec3 gradH{ gx, gy, 0 };
      const double hu = glm::dot(gradH, dPdu), hv = glm::dot(gradH, dPdv);
      ExpectNear(txk::BumpNormal(n, dPdu, dPdv, hu, hv), expected, 1e-14);

      // Through a texture: a ramp sampled at the centre, with the frame from a triangle.
      const glm::dvec2 uv[3] = { { 0.2, 0.2 }, { 0.8, 0.3 }, { 0.4, 0.7 } };
      const PlaneTriangle t = MakePlaneTriangle({ 5, -7, 0 }, dPdu, dPdv, uv);
      const txk::TangentFrame frame =
        txk::TriangleTangentFrame(t.P[0], t.P[1], t.P[2], t.UV[0], t.UV[1], t.UV[2]);
      ASSERT_TRUE(frame.Valid);
      const txk::MipPyramid ramp = MakeTexture(32, 32, 1, [&](double u, double v, float* out) {
        out[0] = static_cast<float>(0.5 + 0.2 * (u - 0.5) - 0.1 * (v - 0.5));
      });
      const double scale = 2.0;
      const glm::dvec3 worldGrad =
        scale * (0.2 * glm::cross(frame.dPdv, n) - 0.1 * glm::cross(n, frame.dPdu)) /
        glm::dot(glm::cross(frame.dPdu, frame.dPdv), n);
      const glm::dvec3 textured = txk::BumpMappedNormal(
        ramp, ClampedTrilinear(), { 0.5, 0.5 }, {}, n, frame.dPdu, frame.dPdv, scale);
      ExpectNear(textured, glm::normalize(n - worldGrad), 1e-5);
      // The world gradient of h(u, v) = 0.2u − 0.1v: ∇u and ∇v are the dual basis of dP/du, dP/dv.
      EXPECT_NEAR(glm::dot(worldGrad, frame.dPdu), scale * 0.2, 1e-12);
      EXPECT_NEAR(glm::dot(worldGrad, frame.dPdv), -scale * 0.1, 1e-12);
    }
  }
}

TEST(SurfaceDetail, FlatNormalMapLeavesTheNormalUnchanged)
{
  const txk::MipPyramid flat = MakeTexture(8, 8, 3, [](double, double, float* out) {
    out[0] = 0.5f;
    out[1] = 0.5f;
    out[2] = 1.0f;
  });
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  const glm::dvec3 dPdu{ 1, 0.2, 0 }, dPdv{ -0.1, 1, 0.4 };
  txk::Footprint fp;
  fp.dUVdx = { 0.3, 0.0 };
  const glm::dvec3 mapped =
    txk::SampleNormalMap(flat, ClampedTrilinear(), { 0.3, 0.6 }, fp, n, dPdu, dPdv);
  ExpectNear(mapped, n, 1e-15);
}

// A normal map tilted towards +u in tangent space tilts the world normal towards dP/du, and
// towards ±dP/dv for +v depending on the layout's handedness.
TEST(SurfaceDetail, NormalMapFollowsTheTangentFrame)
{
  const float tiltU[3] = { 0.75f, 0.5f, 0.933012702f }; // (0.5, 0, 0.866)
  const glm::dvec3 decodedU = txk::DecodeTangentNormal(tiltU);
  ExpectNear(decodedU, { 0.5, 0.0, std::sqrt(0.75) }, 1e-6);
  const float tiltV[3] = { 0.5f, 0.75f, 0.933012702f };
  const glm::dvec3 decodedV = txk::DecodeTangentNormal(tiltV);
  const glm::dvec3 n{ 0, 0, 1 };
  for (const double degrees : { 0.0, 60.0, 180.0 })
  {
    const double theta = degrees * M_PI / 180.0;
    const glm::dvec3 u{ std::cos(theta), std::sin(theta), 0 }, v{ -std::sin(theta), std::cos(theta), 0 };
    ExpectNear(txk::NormalMappedNormal(n, 3.0 * u, 2.0 * v, decodedU),
      0.5 * u + std::sqrt(0.75) * n, 1e-6);
    ExpectNear(txk::NormalMappedNormal(n, 3.0 * u, 2.0 * v, decodedV),
      0.5 * v + std::sqrt(0.75) * n, 1e-6);
    // Mirrored layout: dP/dv = −v, so B = −(N × T) = −v; tangent-space +v still means "towards
    // increasing v", which is now world −v.
    ExpectNear(txk::NormalMappedNormal(n, 3.0 * u, -2.0 * v, decodedV),
      -0.5 * v + std::sqrt(0.75) * n, 1e-6);
  }
  // Unnormalized texels are renormalized; a zero or NaN texel means "no perturbation".
  const float longer[3] = { 1.0f, 0.5f, 1.0f };
  ExpectNear(txk::DecodeTangentNormal(longer), glm::normalize(glm::dvec3(1, 0, 1)), 1e-15);
  const float zero[3] = { 0.5f, 0.5f, 0.5f };
  ExpectNear(txk::DecodeTangentNormal(zero), { 0, 0, 1 }, 0.0);
  const float nan[3] = { static_cast<float>(kNaN), 0.5f, 1.0f };
  ExpectNear(txk::DecodeTangentNormal(nan), { 0, 0, 1 }, 0.0);
}

TEST(SurfaceDetail, NonFiniteInputGivesTheUnperturbedNormal)
{
  const txk::MipPyramid bumps = MakeTexture(16, 16, 3, [](double u, double v, float* out) {
    out[0] = static_cast<float>(0.5 + 0.4 * std::sin(20 * u) * std::cos(13 * v));
    out[1] = 0.8f;
    out[2] = 0.7f;
  });
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.1, 0.2, 1.0));
  const glm::dvec3 dPdu{ 1, 0, 0 }, dPdv{ 0, 1, 0 };
  const txk::SampleOptions options = ClampedTrilinear();
  txk::Footprint infinite;
  infinite.dUVdx = { kInf, 0.0 };
  txk::Footprint nanFootprint;
  nanFootprint.dUVdy = { kNaN, kNaN }; // NaN components count as 0: a finite footprint
  const glm::dvec2 goodUV{ 0.4, 0.4 };
  for (const glm::dvec2 uv : { glm::dvec2(kNaN, 0.5), glm::dvec2(0.5, kInf), glm::dvec2(-kInf, kNaN) })
  {
    ExpectNear(txk::BumpMappedNormal(bumps, options, uv, {}, n, dPdu, dPdv, 1.0), n, 1e-15);
    ExpectNear(txk::SampleNormalMap(bumps, options, uv, {}, n, dPdu, dPdv), n, 1e-15);
    EXPECT_EQ(txk::SampleHeight(bumps, options, uv, {}), 0.0);
  }
  ExpectNear(txk::BumpMappedNormal(bumps, options, goodUV, infinite, n, dPdu, dPdv, 1.0), n, 1e-15);
  ExpectNear(txk::SampleNormalMap(bumps, options, goodUV, infinite, n, dPdu, dPdv), n, 1e-15);
  EXPECT_TRUE(IsFinite(txk::BumpMappedNormal(bumps, options, goodUV, nanFootprint, n, dPdu, dPdv, 1.0)));
  ExpectNear(txk::BumpMappedNormal(bumps, options, goodUV, {}, n, dPdu, dPdv, kNaN), n, 1e-15);
  ExpectNear(txk::BumpMappedNormal(bumps, options, goodUV, {}, n, dPdu, dPdv, kInf), n, 1e-15);
  const glm::dvec3 badFrame{ kNaN, 0, 0 };
  ExpectNear(txk::BumpNormal(n, badFrame, dPdv, 0.5, 0.5), n, 1e-15);
  ExpectNear(txk::BumpNormal(n, dPdu, { kInf, 0, 0 }, 0.5, 0.5), n, 1e-15);
  ExpectNear(txk::BumpNormal(n, dPdu, dPdv, kNaN, 0.5), n, 1e-15);
  ExpectNear(txk::BumpNormal(n, dPdu, dPdv, 0.5, -kInf), n, 1e-15);
  ExpectNear(txk::NormalMappedNormal(n, badFrame, dPdv, { 0.6, 0, 0.8 }), n, 1e-15);
  ExpectNear(txk::NormalMappedNormal(n, dPdu, dPdv, { kNaN, 0, 1 }), n, 1e-15);
  // Degenerate frames (parallel or zero tangents) give the unperturbed normal too.
  ExpectNear(txk::BumpNormal(n, dPdu, 2.0 * dPdu, 0.5, 0.5), n, 1e-15);
  ExpectNear(txk::BumpNormal(n, glm::dvec3(0.0), dPdv, 0.5, 0.5), n, 1e-15);
  // Huge but finite height slopes tilt the normal to (nearly) the tangent plane, never NaN.
  const glm::dvec3 steep = txk::BumpNormal(n, dPdu, dPdv, 1e300, 1e300);
  EXPECT_TRUE(IsFinite(steep));
  EXPECT_NEAR(glm::length(steep), 1.0, 1e-12);
  // A NaN or zero normal has no unperturbed direction: (0, 0, 0), never NaN.
  for (const glm::dvec3 bad : { glm::dvec3(kNaN, 0, 1), glm::dvec3(0.0) })
  {
    EXPECT_EQ(txk::BumpNormal(bad, dPdu, dPdv, 0.5, 0.5), glm::dvec3(0.0));
    EXPECT_EQ(txk::NormalMappedNormal(bad, dPdu, dPdv, { 0, 0, 1 }), glm::dvec3(0.0));
  }
  // Tiny normals are normalized, not lost to underflow.
  ExpectNear(txk::BumpNormal({ 0, 0, 1e-200 }, dPdu, dPdv, 0.0, 0.0), { 0, 0, 1 }, 1e-15);
}

TEST(SurfaceDetail, OneTexelTexturesGiveNoPerturbation)
{
  const txk::MipPyramid single = MakeTexture(1, 1, 1, [](double, double, float* out) { out[0] = 0.8f; });
  const glm::dvec3 n{ 0, 0, 1 }, dPdu{ 1, 0, 0 }, dPdv{ 0, 1, 0 };
  for (const txk::FilterMethod method : { txk::FilterMethod::Point, txk::FilterMethod::Bilinear,
         txk::FilterMethod::Trilinear, txk::FilterMethod::Anisotropic, txk::FilterMethod::EWA,
         txk::FilterMethod::Area })
  {
    txk::SampleOptions options;
    options.Method = method;
    txk::Footprint fp;
    fp.dUVdx = { 0.5, 0.1 };
    fp.dUVdy = { -0.05, 0.02 };
    for (const glm::dvec2 uv : { glm::dvec2(0.5, 0.5), glm::dvec2(0.0, 0.999), glm::dvec2(-3e6, 7.25) })
    {
      const txk::HeightGradient g = txk::SampleHeightGradient(single, options, uv, fp);
      EXPECT_EQ(g.dHdu, 0.0);
      EXPECT_EQ(g.dHdv, 0.0);
      EXPECT_EQ(txk::BumpMappedNormal(single, options, uv, fp, n, dPdu, dPdv, 10.0), n);
    }
  }
  // Along one axis of a 1 x N texture there is nothing to differentiate either.
  const txk::MipPyramid column = MakeTexture(1, 16, 1, [](double, double v, float* out) {
    out[0] = static_cast<float>(v);
  });
  const txk::HeightGradient g = txk::SampleHeightGradient(column, ClampedTrilinear(), { 0.5, 0.5 }, {});
  EXPECT_EQ(g.dHdu, 0.0);
  EXPECT_NEAR(g.dHdv, 1.0, 1e-5);
}

// A checker of 2-texel squares: seen at 1 texel per pixel its bumps are steep; seen with a
// footprint of 16 texels they are finer than the footprint and must fade (mip-mapped differences)
// instead of aliasing into random steep normals.
TEST(SurfaceDetail, MinifiedBumpsFade)
{
  const int size = 256;
  const txk::MipPyramid checker = MakeTexture(size, size, 1, [&](double u, double v, float* out) {
    const int i = static_cast<int>(std::floor(u * size / 2)), j = static_cast<int>(std::floor(v * size / 2));
    out[0] = ((i + j) % 2) ? 1.0f : 0.0f;
  });
  txk::SampleOptions options;
  options.Method = txk::FilterMethod::Trilinear;
  double sharpSum = 0.0, minifiedMax = 0.0;
  int count = 0;
  for (int k = 0; k < 64; ++k)
  {
    const glm::dvec2 uv{ 0.1 + 0.0123 * k, 0.2 + 0.0077 * k };
    const txk::HeightGradient sharp = txk::SampleHeightGradient(checker, options, uv, {});
    txk::Footprint fp;
    fp.dUVdx = { 16.0 / size, 0.0 };
    fp.dUVdy = { 0.0, 16.0 / size };
    const txk::HeightGradient minified = txk::SampleHeightGradient(checker, options, uv, fp);
    sharpSum += std::hypot(sharp.dHdu, sharp.dHdv);
    minifiedMax = std::max(minifiedMax, std::hypot(minified.dHdu, minified.dHdv));
    ++count;
  }
  const double sharpMean = sharpSum / count;
  // One texel step over a 0→1 edge: slopes of order size/2 per unit u.
  EXPECT_GT(sharpMean, 0.1 * size);
  // At the 16-texel level the checker is its mean 0.5 everywhere: no slope at all.
  EXPECT_LT(minifiedMax, 1e-3 * sharpMean);
}

// A periodic height with Repeat wrap: the slope just left and right of the u = 0 = 1 seam is the
// analytic one (the central difference reaches across the seam), and u + 1e7 gives the slope of u.
TEST(SurfaceDetail, SlopesAcrossTheSeamAndFarFromTheOrigin)
{
  const int size = 128;
  const txk::MipPyramid wave = MakeTexture(size, size, 1, [](double u, double v, float* out) {
    out[0] = static_cast<float>(0.5 + 0.25 * std::sin(2 * M_PI * u) + 0.1 * std::cos(2 * M_PI * v));
  });
  txk::SampleOptions options;
  options.Method = txk::FilterMethod::Bilinear;
  // Bilinear central differences over one texel of a sine sampled at texel centres: off by the
  // interpolation error (≤ f''·h²/8 = 7.5e-5 in height) over 2h, i.e. about 5e-3 in slope, of
  // slopes up to 1.57; a broken seam would be off by a whole jump over 2h.
  const double tolerance = 1e-2;
  for (const double u : { 0.0, 1.0 / (4 * size), 1.0 - 1.0 / (4 * size), 0.3 })
  {
    const txk::HeightGradient g = txk::SampleHeightGradient(wave, options, { u, 0.25 }, {});
    EXPECT_NEAR(g.dHdu, 0.25 * 2 * M_PI * std::cos(2 * M_PI * u), tolerance) << "u = " << u;
    EXPECT_NEAR(g.dHdv, -0.1 * 2 * M_PI * std::sin(2 * M_PI * 0.25), tolerance) << "u = " << u;
    const txk::HeightGradient far = txk::SampleHeightGradient(wave, options, { u + 1e7, 0.25 - 3e6 }, {});
    EXPECT_NEAR(far.dHdu, g.dHdu, 1e-3) << "u = " << u;
    EXPECT_NEAR(far.dHdv, g.dHdv, 1e-3) << "u = " << u;
  }
}

TEST(SurfaceDetail, DisplacementMovesAlongTheUnitNormal)
{
  const glm::dvec3 p{ 1e7, -2.5, 3.0 }, n{ 0, 0, 2 };
  ExpectNear(txk::Displace(p, n, 0.75, 0.4, 0.5), p + glm::dvec3(0, 0, 0.1), 1e-9);
  ExpectNear(txk::Displace(p, n, 0.25, 0.4, 0.5), p - glm::dvec3(0, 0, 0.1), 1e-9);
  EXPECT_EQ(txk::Displace(p, n, 0.5, 0.4, 0.5), p);
  // Bad input leaves the point where it was.
  EXPECT_EQ(txk::Displace(p, { kNaN, 0, 1 }, 0.75, 0.4, 0.5), p);
  EXPECT_EQ(txk::Displace(p, glm::dvec3(0.0), 0.75, 0.4, 0.5), p);
  EXPECT_EQ(txk::Displace(p, n, kNaN, 0.4, 0.5), p);
  EXPECT_EQ(txk::Displace(p, n, 0.75, kInf, 0.5), p);
  // A height texture sampled at uv displaces by the filtered height.
  const txk::MipPyramid ramp = MakeTexture(16, 16, 1, [](double u, double, float* out) {
    out[0] = static_cast<float>(u);
  });
  const double h = txk::SampleHeight(ramp, ClampedTrilinear(), { 0.75, 0.5 }, {});
  EXPECT_NEAR(h, 0.75, 1e-6);
  ExpectNear(txk::Displace({ 0, 0, 0 }, { 0, 1, 0 }, h, 2.0, 0.5), { 0, 0.5, 0 }, 1e-6);
}

} // namespace
