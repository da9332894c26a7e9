#include "txk/EnvironmentMap.h"

#include "TextureFromFunction.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.1415926535897932384626433832795;

using txktest::MakeTexture;

// An environment whose colour is 0.5 + 0.5·(its direction): a lookup tells the direction it read.
txk::MipPyramid DirectionColours(int width, int height)
{
  return MakeTexture(width, height, 3, [](double u, double v, float* out) {
    const glm::dvec3 d = txk::LatLongDirection({ u, v });
    for (int c = 0; c < 3; ++c)
    {
      out[c] = static_cast<float>(0.5 + 0.5 * d[c]);
    }
  });
}

void ExpectUV(const glm::dvec3& direction, double u, double v)
{
  const std::optional<glm::dvec2> uv = txk::LatLongUV(direction);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x, u, 1e-12) << direction.x << " " << direction.y << " " << direction.z;
  EXPECT_NEAR(uv->y, v, 1e-12) << direction.x << " " << direction.y << " " << direction.z;
}

TEST(EnvironmentMap, ReflectMirrorsAboutThePlaneOfTheNormal)
{
  const glm::dvec3 r = txk::Reflect({ 1.0, -2.0, 3.0 }, { 0.0, 5.0, 0.0 }); // n need not be unit
  EXPECT_DOUBLE_EQ(r.x, 1.0);
  EXPECT_DOUBLE_EQ(r.y, 2.0);
  EXPECT_DOUBLE_EQ(r.z, 3.0);
  // Head-on: straight back.
  const glm::dvec3 back = txk::Reflect({ 0.0, 0.0, -1.0 }, { 0.0, 0.0, 1.0 });
  EXPECT_DOUBLE_EQ(back.z, 1.0);
  // General: the tangential part stays, the normal part flips, the length is kept.
  const glm::dvec3 n = glm::normalize(glm::dvec3(1.0, 2.0, -0.5));
  const glm::dvec3 d(0.3, -0.7, 0.2);
  const glm::dvec3 m = txk::Reflect(d, n);
  EXPECT_NEAR(glm::dot(m, n), -glm::dot(d, n), 1e-15);
  EXPECT_NEAR(glm::length(m - glm::dot(m, n) * n), glm::length(d - glm::dot(d, n) * n), 1e-15);
  EXPECT_NEAR(glm::length(m), glm::length(d), 1e-15);
}

TEST(EnvironmentMap, ReflectOfBadInputIsZero)
{
  for (const glm::dvec3& bad : { glm::dvec3(0.0), glm::dvec3(kNaN, 0, 1), glm::dvec3(0, kInf, 0) })
  {
    EXPECT_EQ(txk::Reflect({ 0, 0, -1 }, bad), glm::dvec3(0.0));
    EXPECT_EQ(txk::Reflect(bad, { 0, 0, 1 }), glm::dvec3(0.0));
  }
  // Tiny but non-zero normals still define a plane.
  const glm::dvec3 r = txk::Reflect({ 0, 0, -1 }, { 0, 0, 1e-310 });
  EXPECT_DOUBLE_EQ(r.z, 1.0);
}

// A view ray from a camera 1.7e308 away (2(d·n) overflowed: no uv, the border colour) or 1e-320
// away (subnormal: the products lost their bits) mirrors as the same ray scaled by a power of two
// to about 1 does.
TEST(EnvironmentMap, ReflectOfExtremeRaysKeepsTheDirection)
{
  const glm::dvec3 n = glm::normalize(glm::dvec3(1.0, 2.0, -0.5));
  for (const double scale : { 1e308, 1.7e308, 1e-308, 1e-320 })
  {
    const glm::dvec3 d = scale * glm::dvec3(-0.6, -0.7, -0.8);
    const int exponent = -std::ilogb(std::abs(d.z));
    const glm::dvec3 unitD(std::ldexp(d.x, exponent), std::ldexp(d.y, exponent), std::ldexp(d.z, exponent));
    const glm::dvec3 expected = glm::normalize(txk::Reflect(unitD, n));
    const glm::dvec3 r = txk::Reflect(d, 1e300 * n);
    ASSERT_TRUE(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z)) << scale;
    const double largest = std::max({ std::abs(r.x), std::abs(r.y), std::abs(r.z) });
    ASSERT_GT(largest, 0.0) << scale;
    const glm::dvec3 direction = glm::normalize(r / largest);
    EXPECT_NEAR(direction.x, expected.x, 1e-15) << scale;
    EXPECT_NEAR(direction.y, expected.y, 1e-15) << scale;
    EXPECT_NEAR(direction.z, expected.z, 1e-15) << scale;
    EXPECT_TRUE(txk::LatLongUV(r).has_value()) << scale;
  }
  // A mirror image longer than any double: the direction, shortened by a power of two.
  const glm::dvec3 turned = txk::Reflect({ 1.7e308, 1.7e308, 0.0 }, { 1.0 - std::sqrt(2.0), 1.0, 0.0 });
  EXPECT_NEAR(turned.x, 1.7e308 / 4 * std::sqrt(2.0), 1e293); // 2^1021 / 2^1023
  EXPECT_NEAR(turned.y / turned.x, 0.0, 1e-15);
  EXPECT_EQ(turned.z, 0.0);
  // Between 2^-1021 and 2^1022 the length is kept.
  const glm::dvec3 d(-0.6, -0.7, -0.8);
  const glm::dvec3 far = txk::Reflect(1e307 * d, n);
  EXPECT_NEAR(glm::length(far / 1e307), glm::length(d), 1e-15);
  const glm::dvec3 near = txk::Reflect(1e-300 * d, n);
  EXPECT_NEAR(glm::length(near * 1e300), glm::length(d), 1e-15);
}

TEST(EnvironmentMap, AxisDirectionsLandWhereTheConventionSays)
{
  ExpectUV({ 0, 0, -1 }, 0.5, 0.5);  // forward: the image's centre
  ExpectUV({ 1, 0, 0 }, 0.75, 0.5);  // right
  ExpectUV({ -1, 0, 0 }, 0.25, 0.5); // left
  ExpectUV({ 0, 0, 1 }, 1.0, 0.5);   // behind: on the seam (x = +0 gives u = 1)
  ExpectUV({ -0.0, 0, 1 }, 0.0, 0.5); // the seam's other side
  ExpectUV({ 0, 1, 0 }, 0.5, 1.0);   // zenith: the top edge, u defined as 0.5
  ExpectUV({ 0, -1, 0 }, 0.5, 0.0);  // nadir: the bottom edge
  // Lengths do not matter, even extreme ones.
  ExpectUV({ 1e300, 0, 0 }, 0.75, 0.5);
  ExpectUV({ 0, 0, -1e-310 }, 0.5, 0.5);
  // Latitude 45° up, facing +X.
  ExpectUV({ 1, 1, 0 }, 0.75, 0.75);
}

TEST(EnvironmentMap, LatLongDirectionInvertsLatLongUV)
{
  for (double u = 0.01; u < 1.0; u += 0.07)
  {
    for (double v = 0.02; v < 1.0; v += 0.09)
    {
      const glm::dvec3 d = txk::LatLongDirection({ u, v });
      EXPECT_NEAR(glm::length(d), 1.0, 1e-14);
      ExpectUV(d, u, v);
    }
  }
  EXPECT_EQ(txk::LatLongDirection({ kNaN, 0.5 }), glm::dvec3(0.0));
}

TEST(EnvironmentMap, BadDirectionsHaveNoUVAndGiveTheBorderColour)
{
  const txk::MipPyramid env = DirectionColours(16, 8);
  txk::SampleOptions options;
  options.Border[0] = 0.25f;
  options.Border[1] = 0.5f;
  options.Border[2] = 0.75f;
  for (const glm::dvec3& bad :
    { glm::dvec3(0.0), glm::dvec3(kNaN, 0, 1), glm::dvec3(0, -kInf, 0), glm::dvec3(kNaN) })
  {
    EXPECT_FALSE(txk::LatLongUV(bad).has_value());
    float out[3] = { -1, -1, -1 };
    txk::SampleEnvironment(env, options, bad, txk::Footprint{}, out);
    EXPECT_EQ(out[0], 0.25f);
    EXPECT_EQ(out[1], 0.5f);
    EXPECT_EQ(out[2], 0.75f);
  }
}

TEST(EnvironmentMap, LookupsReadTheirDirection)
{
  const txk::MipPyramid env = DirectionColours(256, 128);
  txk::SampleOptions options;
  options.Method = txk::FilterMethod::Bilinear;
  for (const glm::dvec3& d : { glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1),
         glm::dvec3(-0.0, 0, 1), glm::normalize(glm::dvec3(0.3, 0.6, -0.2)),
         glm::normalize(glm::dvec3(-0.1, -0.8, 0.5)) })
  {
    float out[3];
    txk::SampleEnvironment(env, options, d, txk::Footprint{}, out);
    for (int c = 0; c < 3; ++c)
    {
      // One texel is 1.4° of longitude: bilinear interpolation of the chord errs < 1e-3.
      EXPECT_NEAR(out[c], 0.5 + 0.5 * d[c], 2e-3) << c << ": " << d.x << " " << d.y << " " << d.z;
    }
  }
}

TEST(EnvironmentMap, NoSeamArtefact)
{
  // A texture repeating in u (continuous across u = 0 ≡ 1) with sharp features elsewhere.
  const txk::MipPyramid env = MakeTexture(64, 32, 1, [](double u, double v, float* out) {
    out[0] = static_cast<float>(0.5 + 0.4 * std::cos(2 * kPi * u) * std::sin(kPi * v));
  });
  for (const txk::FilterMethod method : { txk::FilterMethod::Bilinear, txk::FilterMethod::Trilinear,
         txk::FilterMethod::Anisotropic, txk::FilterMethod::EWA })
  {
    txk::SampleOptions options;
    options.Method = method;
    options.WrapU = txk::WrapMode::Clamp; // must be overridden: u always repeats
    const double e = 1e-4;
    const glm::dvec3 left(-e, 0.1, 1.0), right(e, 0.1, 1.0);
    const glm::dvec2 uvLeft = *txk::LatLongUV(left), uvRight = *txk::LatLongUV(right);
    EXPECT_LT(uvLeft.x, 0.01);
    EXPECT_GT(uvRight.x, 0.99);
    const glm::dvec2 ring[2] = { uvLeft, uvRight };
    const txk::Footprint footprint = txk::LatLongFootprint(uvRight, ring, 2);
    float a = 0, b = 0;
    txk::SampleEnvironment(env, options, left, footprint, &a);
    txk::SampleEnvironment(env, options, right, footprint, &b);
    EXPECT_NEAR(a, b, 1e-3) << static_cast<int>(method);
    // And both are the value there (cos(0) = 1 at the seam), not a blur of the whole row.
    const double expected = 0.5 + 0.4 * std::sin(kPi * uvLeft.y);
    EXPECT_NEAR(a, expected, 0.01) << static_cast<int>(method);
  }
}

TEST(EnvironmentMap, FootprintAcrossTheSeamIsSmall)
{
  const glm::dvec2 uv(0.999, 0.5); // on the equator, where cos(latitude) = 1
  const glm::dvec2 ring[3] = { { 0.001, 0.5 }, { 0.997, 0.52 }, { 0.0005, 0.49 } };
  const txk::Footprint footprint = txk::LatLongFootprint(uv, ring, 3);
  // Offsets in u: +0.002, −0.002, +0.0015 → extent 0.004; in v: extent 0.03.
  EXPECT_NEAR(footprint.dUVdx.x, 0.002, 1e-12);
  EXPECT_NEAR(footprint.dUVdy.y, 0.015, 1e-12);
  EXPECT_EQ(footprint.dUVdx.y, 0.0);
  EXPECT_EQ(footprint.dUVdy.x, 0.0);
  // Non-finite neighbours are skipped; no neighbours give a zero footprint.
  const glm::dvec2 bad[2] = { { kNaN, 0.5 }, { 0.5, kInf } };
  const txk::Footprint none = txk::LatLongFootprint(uv, bad, 2);
  EXPECT_EQ(none.dUVdx.x, 0.0);
  EXPECT_EQ(none.dUVdy.y, 0.0);
  EXPECT_EQ(txk::LatLongFootprint({ kNaN, 0.5 }, ring, 3).dUVdx.x, 0.0);
  // At latitude 60° a row is half as wide as the equator: so is the footprint's u extent.
  const glm::dvec2 high(0.999, 0.5 + 60.0 / 180.0);
  const glm::dvec2 highRing[1] = { { 0.003, high.y } };
  EXPECT_NEAR(txk::LatLongFootprint(high, highRing, 1).dUVdx.x, 0.5 * 0.004 * 0.5, 1e-12);
}

TEST(EnvironmentMap, FootprintOfASpreadAroundThePoleIsTheSpreadsAngle)
{
  // Directions 0.01 rad around the zenith in four longitudes, the centre 0.005 rad off it.
  const glm::dvec3 centre(0.005, 1.0, 0.0);
  glm::dvec2 ring[4];
  for (int k = 0; k < 4; ++k)
  {
    ring[k] = *txk::LatLongUV({ 0.01 * std::sin(k * kPi / 2), 1.0, 0.01 * std::cos(k * kPi / 2) });
  }
  const txk::Footprint footprint = txk::LatLongFootprint(*txk::LatLongUV(centre), ring, 4);
  // Their longitudes span 3/4 of the map, but no direction is more than 0.015 rad from the
  // centre: the half extent in u, as an angle at the equator (2 pi · du), stays within that (the
  // unscaled one would be 0.375 · 2 pi = 2.4 rad); v spans 0.005 / pi.
  EXPECT_LT(footprint.dUVdx.x * 2 * kPi, 0.015);
  EXPECT_GT(footprint.dUVdx.x * 2 * kPi, 0.005);
  EXPECT_NEAR(footprint.dUVdy.y, 0.5 * 0.005 / kPi, 1e-4);
}

TEST(EnvironmentMap, LongitudeDifferenceGoesTheShorterWay)
{
  EXPECT_NEAR(txk::LongitudeDifference(0.01, 0.99), 0.02, 1e-12);
  EXPECT_NEAR(txk::LongitudeDifference(0.99, 0.01), -0.02, 1e-12);
  EXPECT_NEAR(txk::LongitudeDifference(0.3, 0.1), 0.2, 1e-12);
  EXPECT_NEAR(txk::LongitudeDifference(2.3, 0.1), 0.2, 1e-12);
  EXPECT_LE(std::abs(txk::LongitudeDifference(0.75, 0.25)), 0.5);
  EXPECT_EQ(txk::LongitudeDifference(kNaN, 0.1), 0.0);
  EXPECT_EQ(txk::LongitudeDifference(kInf, 0.1), 0.0);
}

TEST(EnvironmentMap, PolesAreFiniteForAnyLongitude)
{
  const txk::MipPyramid env = DirectionColours(64, 32);
  for (const txk::FilterMethod method : { txk::FilterMethod::Bilinear, txk::FilterMethod::Trilinear,
         txk::FilterMethod::Anisotropic, txk::FilterMethod::EWA, txk::FilterMethod::Area })
  {
    txk::SampleOptions options;
    options.Method = method;
    for (const double y : { 1.0, -1.0 })
    {
      for (double longitude = 0.0; longitude < 2 * kPi; longitude += 0.3)
      {
        // Exactly at the pole and 1e-9 rad away from it in every direction.
        for (const double off : { 0.0, 1e-9 })
        {
          const glm::dvec3 d(off * std::sin(longitude), y, off * std::cos(longitude));
          const glm::dvec2 uv = *txk::LatLongUV(d);
          // A ring of directions around the pole spans all longitudes: wide in u, not NaN.
          glm::dvec2 ring[4];
          for (int k = 0; k < 4; ++k)
          {
            ring[k] =
              *txk::LatLongUV({ 0.01 * std::sin(k * kPi / 2), y, 0.01 * std::cos(k * kPi / 2) });
          }
          const txk::Footprint footprint = txk::LatLongFootprint(uv, ring, 4);
          EXPECT_LE(footprint.dUVdx.x, 0.5);
          float out[3];
          txk::SampleEnvironment(env, options, d, footprint, out);
          for (int c = 0; c < 3; ++c)
          {
            ASSERT_TRUE(std::isfinite(out[c]));
          }
          // The polar rows all point (nearly) to the pole: y's colour is close to 0.5 + 0.5·y.
          EXPECT_NEAR(out[1], 0.5 + 0.5 * y, 0.05) << static_cast<int>(method);
        }
      }
    }
  }
}

TEST(EnvironmentMap, ConstantEnvironmentGivesTheConstant)
{
  const txk::MipPyramid env = MakeTexture(32, 16, 4, [](double, double, float* out) {
    out[0] = 0.2f;
    out[1] = 0.4f;
    out[2] = 0.6f;
    out[3] = 1.0f;
  });
  const txk::Footprint wide{ { 0.3, 0.0 }, { 0.0, 0.2 } };
  const txk::Footprint infinite{ { kInf, 0.0 }, { 0.0, 0.0 } };
  for (const txk::FilterMethod method : { txk::FilterMethod::Point, txk::FilterMethod::Bilinear,
         txk::FilterMethod::Trilinear, txk::FilterMethod::Anisotropic, txk::FilterMethod::EWA,
         txk::FilterMethod::Area })
  {
    txk::SampleOptions options;
    options.Method = method;
    for (const glm::dvec3& d : { glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0),
           glm::dvec3(0.3, -0.2, 0.9), glm::dvec3(-1e-12, 0.0, 1.0) })
    {
      for (const txk::Footprint& footprint : { txk::Footprint{}, wide, infinite })
      {
        float out[4];
        txk::SampleEnvironment(env, options, d, footprint, out);
        EXPECT_NEAR(out[0], 0.2f, 1e-6);
        EXPECT_NEAR(out[1], 0.4f, 1e-6);
        EXPECT_NEAR(out[2], 0.6f, 1e-6);
        EXPECT_NEAR(out[3], 1.0f, 1e-6);
      }
    }
  }
}

TEST(EnvironmentMap, OneTexelEnvironment)
{
  const txk::MipPyramid env = MakeTexture(1, 1, 3, [](double, double, float* out) {
    out[0] = 1.0f;
    out[1] = 0.5f;
    out[2] = 0.0f;
  });
  txk::SampleOptions options;
  options.Method = txk::FilterMethod::EWA;
  float out[3];
  const txk::Footprint wholeMap{ { 0.5, 0 }, { 0, 0.5 } };
  txk::SampleEnvironment(env, options, { 0.0, 1.0, 0.0 }, wholeMap, out);
  EXPECT_FLOAT_EQ(out[0], 1.0f);
  EXPECT_FLOAT_EQ(out[1], 0.5f);
  EXPECT_FLOAT_EQ(out[2], 0.0f);
}

TEST(EnvironmentMap, MinifiedLookupsAreMipFiltered)
{
  // A fine checker of 2-texel squares: a footprint of many texels reads its average 0.5.
  const txk::MipPyramid env = MakeTexture(256, 128, 1, [](double u, double v, float* out) {
    out[0] = ((static_cast<int>(u * 128) + static_cast<int>(v * 64)) % 2) ? 1.0f : 0.0f;
  });
  txk::SampleOptions options;
  options.Method = txk::FilterMethod::Trilinear;
  // A texel centre, so that the magnified lookup is that texel's value.
  const glm::dvec2 uv((140 + 0.5) / 256, (70 + 0.5) / 128);
  const glm::dvec3 d = txk::LatLongDirection(uv);
  const glm::dvec2 ring[2] = { uv + glm::dvec2(0.05, 0.1), uv - glm::dvec2(0.05, 0.1) };
  float minified = -1;
  txk::SampleEnvironment(env, options, d, txk::LatLongFootprint(uv, ring, 2), &minified);
  EXPECT_NEAR(minified, 0.5, 0.02);
  float magnified = -1;
  txk::SampleEnvironment(env, options, d, txk::Footprint{}, &magnified);
  EXPECT_NEAR(magnified, 1.0f, 1e-4); // texel (140, 70): (70 + 35) is odd
}

} // namespace
