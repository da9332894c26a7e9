#include "txk/TextureSampler.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <thread>
#include <vector>

namespace
{

using txk::FilterMethod;
using txk::WrapMode;
using Value = std::array<float, 4>;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

const FilterMethod AllMethods[] = { FilterMethod::Point, FilterMethod::Bilinear,
  FilterMethod::MipNearestLevelPoint, FilterMethod::MipBothLevelsPoint,
  FilterMethod::MipNearestLevelBilinear, FilterMethod::Trilinear, FilterMethod::Anisotropic,
  FilterMethod::EWA, FilterMethod::Area };
const WrapMode AllWraps[] = { WrapMode::Clamp, WrapMode::Repeat, WrapMode::Mirror,
  WrapMode::Border };

const char* Name(FilterMethod m)
{
  static const char* names[] = { "Point", "Bilinear", "MipNearestLevelPoint",
    "MipBothLevelsPoint", "MipNearestLevelBilinear", "Trilinear", "Anisotropic", "EWA", "Area" };
  return names[static_cast<int>(m)];
}

txk::TextureImage Image(int w, int h, int c, const std::function<float(int, int, int)>& f)
{
  txk::TextureImage image(w, h, c);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int ch = 0; ch < c; ++ch)
      {
        image.Texel(x, y)[ch] = f(x, y, ch);
      }
    }
  }
  return image;
}

txk::TextureImage Random(int w, int h, int c, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  return Image(w, h, c, [&](int, int, int) { return uni(rng); });
}

txk::TextureImage Checker(int w, int h, int cell)
{
  return Image(w, h, 1, [cell](int x, int y, int) { return float((x / cell + y / cell) % 2); });
}

txk::Footprint Fp(double ux, double vx, double uy, double vy)
{
  txk::Footprint f;
  f.dUVdx = { ux, vx };
  f.dUVdy = { uy, vy };
  return f;
}

txk::SampleOptions Options(FilterMethod method, WrapMode wrap = WrapMode::Repeat)
{
  txk::SampleOptions o;
  o.Method = method;
  o.WrapU = o.WrapV = wrap;
  return o;
}

Value Sample(const txk::MipPyramid& p, const txk::SampleOptions& o, glm::dvec2 uv,
  const txk::Footprint& f = {})
{
  Value out{ -7, -7, -7, -7 }; // untouched channels stay -7
  txk::Sample(p, o, uv, f, out.data());
  return out;
}

double Mean(const txk::TextureImage& image, int ch)
{
  double sum = 0;
  for (int y = 0; y < image.Height(); ++y)
  {
    for (int x = 0; x < image.Width(); ++x)
    {
      sum += image.Texel(x, y)[ch];
    }
  }
  return sum / (double(image.Width()) * image.Height());
}

// ---- wrap modes ----

TEST(WrapMode, TexelIndicesForNegativeAndLargeIndices)
{
  const int repeat[] = { 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0 };
  const int mirror[] = { 0, 1, 2, 2, 1, 0, 0, 1, 2, 2, 1, 0, 0 };
  const int clamp[] = { 0, 0, 0, 0, 0, 0, 0, 1, 2, 2, 2, 2, 2 };
  const int border[] = { -1, -1, -1, -1, -1, -1, 0, 1, 2, -1, -1, -1, -1 };
  for (int i = -6; i <= 6; ++i)
  {
    EXPECT_EQ(txk::WrapTexel(i, 3, WrapMode::Repeat), repeat[i + 6]) << i;
    EXPECT_EQ(txk::WrapTexel(i, 3, WrapMode::Mirror), mirror[i + 6]) << i;
    EXPECT_EQ(txk::WrapTexel(i, 3, WrapMode::Clamp), clamp[i + 6]) << i;
    EXPECT_EQ(txk::WrapTexel(i, 3, WrapMode::Border), border[i + 6]) << i;
  }
  const std::int64_t big = 3000000000000000000LL; // divisible by 3 and by 6
  EXPECT_EQ(txk::WrapTexel(big + 1, 3, WrapMode::Repeat), 1);
  EXPECT_EQ(txk::WrapTexel(-big - 1, 3, WrapMode::Repeat), 2);
  EXPECT_EQ(txk::WrapTexel(big + 4, 3, WrapMode::Mirror), 1);
  EXPECT_EQ(txk::WrapTexel(-big - 1, 3, WrapMode::Mirror), 0);
  EXPECT_EQ(txk::WrapTexel(big, 3, WrapMode::Clamp), 2);
  EXPECT_EQ(txk::WrapTexel(-big, 3, WrapMode::Clamp), 0);
  EXPECT_EQ(txk::WrapTexel(big, 3, WrapMode::Border), -1);
  const std::int64_t lowest = std::numeric_limits<std::int64_t>::min();
  const std::int64_t highest = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(txk::WrapTexel(lowest, 3, WrapMode::Repeat), 1);  // -2^63 = -3·3074457345618258603 + 1
  EXPECT_EQ(txk::WrapTexel(highest, 3, WrapMode::Repeat), 1); // 2^63-1 = 3·3074457345618258602 + 1
  EXPECT_EQ(txk::WrapTexel(lowest, 3, WrapMode::Clamp), 0);
  // A side of 1: everything is texel 0 except outside a border.
  for (std::int64_t i : { -5LL, -1LL, 0LL, 1LL, 7LL })
  {
    EXPECT_EQ(txk::WrapTexel(i, 1, WrapMode::Repeat), 0);
    EXPECT_EQ(txk::WrapTexel(i, 1, WrapMode::Mirror), 0);
    EXPECT_EQ(txk::WrapTexel(i, 1, WrapMode::Clamp), 0);
    EXPECT_EQ(txk::WrapTexel(i, 1, WrapMode::Border), i == 0 ? 0 : -1);
  }
}

// ---- the lecture's methods ----

TEST(TextureSampler, PointAndBilinearAtTexelCentresGiveTheTexel)
{
  const txk::MipPyramid p(Random(5, 3, 3, 1));
  const auto& image = p.Level(0);
  for (WrapMode wrap : AllWraps)
  {
    for (int y = 0; y < 3; ++y)
    {
      for (int x = 0; x < 5; ++x)
      {
        const glm::dvec2 uv{ (x + 0.5) / 5, (y + 0.5) / 3 };
        for (FilterMethod m : { FilterMethod::Point, FilterMethod::Bilinear })
        {
          const Value v = Sample(p, Options(m, wrap), uv);
          for (int ch = 0; ch < 3; ++ch)
          {
            EXPECT_EQ(v[ch], image.Texel(x, y)[ch]) << Name(m);
          }
          EXPECT_EQ(v[3], -7.0f); // only Channels() floats are written
        }
      }
    }
  }
}

TEST(TextureSampler, BilinearIsTheLerpOfLerps)
{
  const txk::MipPyramid p(Random(4, 4, 1, 2));
  const auto& t = p.Level(0);
  // Between the centres of texels (1,2), (2,2), (1,3), (2,3) at fractions 0.3, 0.8.
  const double fx = 0.3, fy = 0.8;
  const glm::dvec2 uv{ (1.5 + fx) / 4, (2.5 + fy) / 4 };
  const float bottom = t.Texel(1, 2)[0] + float(fx) * (t.Texel(2, 2)[0] - t.Texel(1, 2)[0]);
  const float top = t.Texel(1, 3)[0] + float(fx) * (t.Texel(2, 3)[0] - t.Texel(1, 3)[0]);
  EXPECT_NEAR(Sample(p, Options(FilterMethod::Bilinear), uv)[0], bottom + float(fy) * (top - bottom),
    1e-6);
  // Across the edge with Repeat: texel 3 blends with texel 0.
  const glm::dvec2 edge{ 4.0 / 4, 0.5 / 4 };
  EXPECT_NEAR(Sample(p, Options(FilterMethod::Bilinear), edge)[0],
    0.5f * (t.Texel(3, 0)[0] + t.Texel(0, 0)[0]), 1e-6);
  // With Border: half the border colour.
  auto border = Options(FilterMethod::Bilinear, WrapMode::Border);
  border.Border[0] = 2.0f;
  EXPECT_NEAR(Sample(p, border, { 0.0, 0.5 / 4 })[0], 0.5f * (2.0f + t.Texel(0, 0)[0]), 1e-6);
}

TEST(TextureSampler, MipMethodsFollowTheirLevels)
{
  const txk::MipPyramid p(Random(32, 32, 2, 3));
  const glm::dvec2 uv{ 0.3712, 0.6121 };
  // d = 2^1.25 texels -> LOD 1.25: levels 1 and 2, weight 0.25 on level 2.
  const double d = std::pow(2.0, 1.25);
  const auto f = Fp(d / 32, 0, 0, d / 32);
  auto at = [&](int k, FilterMethod m) {
    const txk::MipPyramid level(txk::TextureImage(p.Level(k)));
    return Sample(level, Options(m), uv);
  };
  const Value point1 = at(1, FilterMethod::Point), point2 = at(2, FilterMethod::Point);
  const Value bil1 = at(1, FilterMethod::Bilinear), bil2 = at(2, FilterMethod::Bilinear);
  const Value nearestPoint = Sample(p, Options(FilterMethod::MipNearestLevelPoint), uv, f);
  const Value bothPoint = Sample(p, Options(FilterMethod::MipBothLevelsPoint), uv, f);
  const Value nearestBilinear = Sample(p, Options(FilterMethod::MipNearestLevelBilinear), uv, f);
  const Value trilinear = Sample(p, Options(FilterMethod::Trilinear), uv, f);
  for (int ch = 0; ch < 2; ++ch)
  {
    EXPECT_EQ(nearestPoint[ch], point1[ch]);
    EXPECT_EQ(nearestBilinear[ch], bil1[ch]);
    EXPECT_NEAR(bothPoint[ch], 0.75f * point1[ch] + 0.25f * point2[ch], 1e-6);
    EXPECT_NEAR(trilinear[ch], 0.75f * bil1[ch] + 0.25f * bil2[ch], 1e-6);
  }
  // LOD 1.75 rounds to level 2.
  const double d2 = std::pow(2.0, 1.75);
  const auto f2 = Fp(d2 / 32, 0, 0, d2 / 32);
  EXPECT_EQ(Sample(p, Options(FilterMethod::MipNearestLevelPoint), uv, f2)[0], point2[0]);
  // The bias shifts the LOD: 1.75 - 0.5 = 1.25.
  auto biased = Options(FilterMethod::Trilinear);
  biased.LodBias = -0.5;
  EXPECT_NEAR(Sample(p, biased, uv, f2)[0], trilinear[0], 1e-6);
  // Magnification: level 0.
  const Value bil0 = Sample(p, Options(FilterMethod::Bilinear), uv);
  EXPECT_EQ(Sample(p, Options(FilterMethod::Trilinear), uv, Fp(0.1 / 32, 0, 0, 0.1 / 32))[0],
    bil0[0]);
}

TEST(TextureSampler, WidthBlendRulesLerpTheLevelsLinearlyInTheWidth)
{
  const txk::MipPyramid p(Random(32, 32, 3, 8));
  const glm::dvec2 uv{ 0.2913, 0.7705 };
  auto at = [&](int k, FilterMethod m) {
    const txk::MipPyramid level(txk::TextureImage(p.Level(k)));
    return Sample(level, Options(m), uv);
  };
  const Value bil1 = at(1, FilterMethod::Bilinear), bil2 = at(2, FilterMethod::Bilinear);
  // d = 2.5 texels = 1.25·2^1: levels 1 and 2, weight 0.25 on level 2 (log2 would give 0.32).
  const auto lecture = Fp(2.5 / 32, 0, 0, 2.5 / 32);
  // Rotated by 45° with components of 2.5 texels: the axis rule's d is 2.5 as well.
  const auto rotated = Fp(2.5 / 32, 2.5 / 32, -2.5 / 32, 2.5 / 32);
  for (auto [rule, f] : { std::pair{ txk::LodRule::LectureWidthBlend, lecture },
         std::pair{ txk::LodRule::AxisWidthBlend, rotated }, std::pair{ txk::LodRule::AxisWidthBlend, lecture } })
  {
    auto o = Options(FilterMethod::Trilinear);
    o.Rule = rule;
    const Value trilinear = Sample(p, o, uv, f);
    o.Method = FilterMethod::MipNearestLevelBilinear;
    const Value nearest = Sample(p, o, uv, f);
    for (int ch = 0; ch < 3; ++ch)
    {
      EXPECT_NEAR(trilinear[ch], 0.75f * bil1[ch] + 0.25f * bil2[ch], 1e-6);
      EXPECT_EQ(nearest[ch], bil1[ch]); // weight 0.25 < 0.5: the finer level
    }
  }
  // The nearest level switches where the weight reaches 0.5 (d = 3), not at d = 2^1.5 = 2.83.
  auto o = Options(FilterMethod::MipNearestLevelBilinear);
  o.Rule = txk::LodRule::AxisWidthBlend;
  EXPECT_EQ(Sample(p, o, uv, Fp(2.9 / 32, 0, 0, 2.9 / 32))[0], bil1[0]);
  EXPECT_EQ(Sample(p, o, uv, Fp(3.0 / 32, 0, 0, 3.0 / 32))[0], bil2[0]);
  o.Rule = txk::LodRule::LectureMaxAxis;
  EXPECT_EQ(Sample(p, o, uv, Fp(2.9 / 32, 0, 0, 2.9 / 32))[0], bil2[0]);
  // The sampler's own LOD paths agree with LevelOfDetail (Footprint.h) for every fast rule,
  // also with a bias: trilinear equals the lerp of the two bilinear levels it names.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uni(-0.4, 0.4);
  for (txk::LodRule rule : { txk::LodRule::LectureMaxAxis, txk::LodRule::MajorAxis, txk::LodRule::AreaRoot,
         txk::LodRule::LectureWidthBlend, txk::LodRule::AxisWidthBlend })
  {
    for (int i = 0; i < 200; ++i)
    {
      const auto f = Fp(uni(rng), uni(rng), uni(rng), uni(rng));
      const double bias = i % 3 == 0 ? 0.0 : uni(rng) * 4;
      auto t = Options(FilterMethod::Trilinear);
      t.Rule = rule;
      t.LodBias = bias;
      const double lod = txk::LevelOfDetail(f, 32, 32, rule, bias);
      const int k = static_cast<int>(lod);
      const float w = static_cast<float>(lod - k);
      const Value fine = at(k, FilterMethod::Bilinear);
      const Value coarse = at(std::min(k + 1, 5), FilterMethod::Bilinear);
      const Value got = Sample(p, t, uv, f);
      for (int ch = 0; ch < 3; ++ch)
      {
        EXPECT_NEAR(got[ch], fine[ch] + w * (coarse[ch] - fine[ch]), 2e-6) << i;
      }
    }
  }
}

const txk::LodRule AllRules[] = { txk::LodRule::LectureMaxAxis, txk::LodRule::MajorAxis,
  txk::LodRule::AreaRoot, txk::LodRule::LectureWidthBlend, txk::LodRule::AxisWidthBlend };

TEST(TextureSampler, NearestLevelIsTheRoundedLevelOfDetailForEveryRule)
{
  const txk::MipPyramid p(Random(64, 32, 1, 31));
  const glm::dvec2 uv{ 0.3141, 0.5926 };
  std::vector<Value> bilinear, point;
  for (int k = 0; k < p.NumberOfLevels(); ++k)
  {
    const txk::MipPyramid level(txk::TextureImage(p.Level(k)));
    bilinear.push_back(Sample(level, Options(FilterMethod::Bilinear), uv));
    point.push_back(Sample(level, Options(FilterMethod::Point), uv));
  }
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> uni(-0.3, 0.3);
  for (txk::LodRule rule : AllRules)
  {
    for (int i = 0; i < 300; ++i)
    {
      const auto f = Fp(uni(rng), uni(rng), uni(rng), uni(rng));
      const double bias = i % 2 == 0 ? 0.0 : uni(rng) * 6;
      const int expected =
        static_cast<int>(std::floor(txk::LevelOfDetail(f, 64, 32, rule, bias) + 0.5));
      auto o = Options(FilterMethod::MipNearestLevelBilinear);
      o.Rule = rule;
      o.LodBias = bias;
      EXPECT_EQ(Sample(p, o, uv, f)[0], bilinear[expected][0]) << static_cast<int>(rule) << " " << i;
      o.Method = FilterMethod::MipNearestLevelPoint;
      EXPECT_EQ(Sample(p, o, uv, f)[0], point[expected][0]) << static_cast<int>(rule) << " " << i;
    }
  }
}

TEST(TextureSampler, NaNComponentsCountAsZeroAndInfiniteOnesGiveTheAverageForEveryRule)
{
  const txk::MipPyramid p(Random(32, 32, 1, 33));
  const double mean = Mean(p.Level(0), 0);
  const glm::dvec2 uv{ 0.62, 0.27 };
  for (txk::LodRule rule : AllRules)
  {
    for (FilterMethod m : { FilterMethod::MipNearestLevelPoint, FilterMethod::MipBothLevelsPoint,
           FilterMethod::MipNearestLevelBilinear, FilterMethod::Trilinear, FilterMethod::Anisotropic,
           FilterMethod::EWA })
    {
      auto o = Options(m);
      o.Rule = rule;
      EXPECT_EQ(Sample(p, o, uv, Fp(nan, 3.0 / 32, 2.0 / 32, nan))[0],
        Sample(p, o, uv, Fp(0, 3.0 / 32, 2.0 / 32, 0))[0])
        << Name(m) << " " << static_cast<int>(rule);
      EXPECT_EQ(Sample(p, o, uv, Fp(nan, nan, nan, nan))[0], Sample(p, o, uv, Fp(0, 0, 0, 0))[0])
        << Name(m) << " " << static_cast<int>(rule);
      // Zero derivatives: level 0 (EWA: the Gaussian of the texel square around uv).
      if (m != FilterMethod::EWA)
      {
        const FilterMethod level0 = m == FilterMethod::MipNearestLevelPoint || m == FilterMethod::MipBothLevelsPoint
          ? FilterMethod::Point
          : FilterMethod::Bilinear;
        EXPECT_EQ(Sample(p, o, uv, Fp(0, 0, 0, 0))[0], Sample(p, Options(level0), uv)[0]) << Name(m);
      }
      // One infinite component, even next to zeros (inf·0 and inf - inf inside the rules).
      for (const auto& f : { Fp(inf, 0, 0, 0), Fp(0, 0, 0, -inf), Fp(inf, inf, inf, inf),
             Fp(inf, 0, nan, 1.0 / 32) })
      {
        EXPECT_NEAR(Sample(p, o, uv, f)[0], mean, 1e-6) << Name(m) << " " << static_cast<int>(rule);
      }
    }
  }
}

TEST(TextureSampler, IntegerLodTouchesOneLevel)
{
  const txk::MipPyramid p(Random(64, 64, 1, 4));
  Sample(p, Options(FilterMethod::Trilinear), { 0.5, 0.5 }, Fp(4.0 / 64, 0, 0, 4.0 / 64));
  EXPECT_EQ(p.NumberOfLevelsBuilt(), 3); // levels 0, 1, 2 (LOD exactly 2)
  Sample(p, Options(FilterMethod::Point), { 0.5, 0.5 }, Fp(1, 0, 0, 1));
  EXPECT_EQ(p.NumberOfLevelsBuilt(), 3);
}

// ---- precision far from the origin ----

TEST(TextureSampler, HugeCoordinatesRepeatAndMirrorExactly)
{
  // u = 0.375 on 5 texels is texel 1 (1.875); v = 0.625 on 4 texels is texel 2 (2.5, its centre).
  const txk::MipPyramid p(Random(5, 4, 1, 5));
  const float expected = p.Level(0).Texel(1, 2)[0];
  const double offsets[] = { 0.0, 1e7, -1e7, 4e7, -2e7 }; // even: also periods of Mirror
  for (WrapMode wrap : { WrapMode::Repeat, WrapMode::Mirror })
  {
    const Value small = Sample(p, Options(FilterMethod::Bilinear, wrap), { 0.375, 0.625 });
    for (double du : offsets)
    {
      for (double dv : offsets)
      {
        const glm::dvec2 uv{ 0.375 + du, 0.625 + dv };
        EXPECT_EQ(Sample(p, Options(FilterMethod::Point, wrap), uv)[0], expected) << du << " " << dv;
        // Bilinear at x = 1.375 (between texels 1 and 2), y on a centre: bit-identical.
        EXPECT_EQ(Sample(p, Options(FilterMethod::Bilinear, wrap), uv)[0], small[0]);
        // Every other method: the same footprint away from the origin gives the same value.
        const auto f = Fp(0.3, 0.05, -0.02, 0.1);
        for (FilterMethod m : AllMethods)
        {
          const Value near = Sample(p, Options(m, wrap), { 0.375, 0.625 }, f);
          const Value far = Sample(p, Options(m, wrap), uv, f);
          EXPECT_NEAR(far[0], near[0], 2e-5) << Name(m) << " " << du << " " << dv;
        }
      }
    }
  }
  // Mirror of an odd period flips: u + 1 samples the reflected texel 5-1-1 = 3.
  EXPECT_EQ(Sample(p, Options(FilterMethod::Point, WrapMode::Mirror), { 1e7 + 1.375, 0.625 })[0],
    p.Level(0).Texel(3, 2)[0]);
  // Far beyond double's integer precision the result is still a texel, never NaN.
  for (FilterMethod m : AllMethods)
  {
    const Value v = Sample(p, Options(m), { 1e300, -1e300 }, Fp(1e-3, 0, 0, 1e-3));
    EXPECT_TRUE(std::isfinite(v[0])) << Name(m);
  }
}

// ---- bad input ----

TEST(TextureSampler, BadCoordinatesGiveTheBorderColour)
{
  const txk::MipPyramid p(Random(8, 8, 3, 6));
  for (FilterMethod m : AllMethods)
  {
    for (WrapMode wrap : AllWraps)
    {
      auto o = Options(m, wrap);
      o.Border[0] = 0.25f;
      o.Border[1] = 0.5f;
      o.Border[2] = 0.75f;
      for (glm::dvec2 uv : { glm::dvec2{ nan, 0.5 }, glm::dvec2{ 0.5, nan }, glm::dvec2{ inf, 0.5 },
             glm::dvec2{ 0.5, -inf } })
      {
        const Value v = Sample(p, o, uv, Fp(0.1, 0, 0, 0.1));
        EXPECT_EQ(v[0], 0.25f) << Name(m);
        EXPECT_EQ(v[1], 0.5f);
        EXPECT_EQ(v[2], 0.75f);
        EXPECT_EQ(v[3], -7.0f);
      }
    }
  }
}

TEST(TextureSampler, ZeroInfiniteAndNaNDerivativesNeverGiveNaN)
{
  const txk::MipPyramid p(Random(16, 8, 2, 7));
  const double mean0 = Mean(p.Level(0), 0);
  const double values[] = { 0.0, 0.01, -0.2, 3.0, inf, -inf, nan, 1e300, 1e-300 };
  for (FilterMethod m : AllMethods)
  {
    for (WrapMode wrap : AllWraps)
    {
      for (double a : values)
      {
        for (double b : values)
        {
          for (const auto& f : { Fp(a, b, 0, a), Fp(a, 0, b, 0), Fp(b, a, a, b) })
          {
            const Value v = Sample(p, Options(m, wrap), { 0.4, 0.3 }, f);
            EXPECT_TRUE(std::isfinite(v[0]) && std::isfinite(v[1]))
              << Name(m) << " " << a << " " << b;
            EXPECT_GE(v[0], -1e-6f);
            EXPECT_LE(v[0], 1.0f + 1e-6f);
          }
        }
      }
      // A NaN footprint is a zero footprint.
      const Value zero = Sample(p, Options(m, wrap), { 0.4, 0.3 }, Fp(0, 0, 0, 0));
      const Value nanFp = Sample(p, Options(m, wrap), { 0.4, 0.3 }, Fp(nan, nan, nan, nan));
      EXPECT_EQ(zero[0], nanFp[0]) << Name(m);
      // An infinite footprint is the whole texture's average (except for the border mode,
      // which mixes in the border colour, and Point/Bilinear, which ignore footprints).
      if (wrap != WrapMode::Border && m != FilterMethod::Point && m != FilterMethod::Bilinear)
      {
        const Value all = Sample(p, Options(m, wrap), { 0.4, 0.3 }, Fp(inf, 0, 0, -inf));
        EXPECT_NEAR(all[0], mean0, 1e-6) << Name(m);
      }
    }
  }
}

// ---- degenerate textures ----

TEST(TextureSampler, OneByOneAndOneByNTexturesWorkForEveryMethod)
{
  const float one[] = { 0.25f, 0.75f };
  const txk::MipPyramid single(txk::TextureImage::FromFloat(one, 1, 1, 2));
  const txk::MipPyramid row(Random(9, 1, 1, 8));
  const txk::MipPyramid column(Random(1, 6, 1, 9));
  const txk::Footprint footprints[] = { Fp(0, 0, 0, 0), Fp(1e-3, 0, 0, 1e-3), Fp(0.3, 0.1, 0, 0.02),
    Fp(0.01, 0.01, -0.3, 0.3), Fp(5, 0, 0, 5), Fp(inf, inf, 0, 0) };
  const glm::dvec2 points[] = { { 0.5, 0.5 }, { 0.01, 0.99 }, { -3.3, 7.1 }, { 1e7, -1e7 } };
  for (FilterMethod m : AllMethods)
  {
    for (WrapMode wrap : { WrapMode::Clamp, WrapMode::Repeat, WrapMode::Mirror })
    {
      for (const auto& f : footprints)
      {
        for (const auto& uv : points)
        {
          const Value s = Sample(single, Options(m, wrap), uv, f);
          EXPECT_NEAR(s[0], 0.25f, 1e-6) << Name(m);
          EXPECT_NEAR(s[1], 0.75f, 1e-6) << Name(m);
          for (const txk::MipPyramid* p : { &row, &column })
          {
            const Value v = Sample(*p, Options(m, wrap), uv, f);
            EXPECT_TRUE(std::isfinite(v[0])) << Name(m);
            EXPECT_GE(v[0], -1e-6f);
            EXPECT_LE(v[0], 1.0f + 1e-6f);
          }
        }
      }
    }
    // Border on a 1x1 texture: inside the texel it is the texel, far outside the border colour.
    auto o = Options(m, WrapMode::Border);
    o.Border[0] = 1.0f;
    o.Border[1] = 1.0f;
    EXPECT_NEAR(Sample(single, o, { 5.5, 0.5 }, Fp(1e-3, 0, 0, 1e-3))[0], 1.0f, 1e-6) << Name(m);
    if (m == FilterMethod::Point || m == FilterMethod::Area)
    {
      EXPECT_NEAR(Sample(single, o, { 0.5, 0.5 }, Fp(1e-3, 0, 0, 1e-3))[0], 0.25f, 1e-6);
    }
  }
  // The row texture point-sampled at its texel centres.
  for (int x = 0; x < 9; ++x)
  {
    EXPECT_EQ(Sample(row, Options(FilterMethod::Point), { (x + 0.5) / 9, 0.5 })[0],
      row.Level(0).Texel(x, 0)[0]);
  }
}

// ---- large footprints ----

TEST(TextureSampler, FootprintsLargerThanTheTextureGiveItsAverage)
{
  for (const auto& size : { std::array<int, 2>{ 16, 16 }, std::array<int, 2>{ 6, 5 },
         std::array<int, 2>{ 7, 1 } })
  {
    const txk::MipPyramid p(Random(size[0], size[1], 3, 10));
    for (FilterMethod m : AllMethods)
    {
      if (m == FilterMethod::Point || m == FilterMethod::Bilinear)
      {
        continue;
      }
      for (WrapMode wrap : { WrapMode::Repeat, WrapMode::Mirror })
      {
        // Four whole periods on each side (Mirror's period is 2, so use even counts).
        const Value v = Sample(p, Options(m, wrap), { 0.37, 0.81 }, Fp(4, 0, 0, 4));
        for (int ch = 0; ch < 3; ++ch)
        {
          EXPECT_NEAR(v[ch], Mean(p.Level(0), ch), 1e-5) << Name(m) << " " << size[0];
        }
      }
    }
  }
}

// ---- Area: the reference ----

TEST(TextureSampler, AreaOfAConstantIsTheConstant)
{
  const txk::MipPyramid p(Image(7, 5, 2, [](int, int, int ch) { return ch ? 0.3f : 0.6f; }));
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int i = 0; i < 300; ++i)
  {
    const auto f = Fp(uni(rng), uni(rng), uni(rng), uni(rng));
    const glm::dvec2 uv{ 3 * uni(rng) + (i % 3 ? 0.0 : 1e7), 3 * uni(rng) };
    for (WrapMode wrap : { WrapMode::Clamp, WrapMode::Repeat, WrapMode::Mirror })
    {
      const Value v = Sample(p, Options(FilterMethod::Area, wrap), uv, f);
      EXPECT_FLOAT_EQ(v[0], 0.6f);
      EXPECT_FLOAT_EQ(v[1], 0.3f);
    }
  }
}

TEST(TextureSampler, AreaOfACheckerIsTheCoveredFraction)
{
  const txk::MipPyramid p(Checker(8, 8, 1));
  const auto area = Options(FilterMethod::Area);
  const double t = 1.0 / 8; // one texel in uv
  // 3 x 1 cells from texel (0, 0): values 0, 1, 0.
  EXPECT_FLOAT_EQ(Sample(p, area, { 1.5 * t, 0.5 * t }, Fp(3 * t, 0, 0, t))[0], float(1.0 / 3));
  // 3 x 3 cells from (0, 0): 4 of 9 are 1.
  EXPECT_FLOAT_EQ(Sample(p, area, { 1.5 * t, 1.5 * t }, Fp(3 * t, 0, 0, 3 * t))[0], float(4.0 / 9));
  // 5 x 2 cells: half.
  EXPECT_FLOAT_EQ(Sample(p, area, { 4.5 * t, 3 * t }, Fp(5 * t, 0, 0, 2 * t))[0], float(0.5));
  // Crossing the texture edge with Repeat: cells -1..1 of row 0 are 1, 0, 1.
  EXPECT_FLOAT_EQ(Sample(p, area, { 0.5 * t, 0.5 * t }, Fp(3 * t, 0, 0, t))[0], float(2.0 / 3));
  // A diamond centred on a cell corner covers 4 cells equally: half.
  EXPECT_FLOAT_EQ(Sample(p, area, { 2 * t, 3 * t }, Fp(t, t, -t, t))[0], float(0.5));
  // Half a cell: box reconstruction gives the texel.
  EXPECT_FLOAT_EQ(Sample(p, area, { 1.25 * t, 0.5 * t }, Fp(0.5 * t, 0, 0, 0.5 * t))[0], float(1.0));
}

TEST(TextureSampler, AreaIntegratesPartialCellsExactly)
{
  // Value = column index; an axis-aligned footprint from x = 0.3 to 3.2 texels, one row tall:
  // (0·0.7 + 1 + 2 + 3·0.2) / 2.9.
  const txk::MipPyramid p(Image(8, 4, 1, [](int x, int, int) { return float(x); }));
  const double t = 1.0 / 8;
  const double x0 = 0.3, x1 = 3.2;
  const Value v = Sample(p, Options(FilterMethod::Area), { 0.5 * (x0 + x1) * t, 0.5 / 4 },
    Fp((x1 - x0) * t, 0, 0, 0.25));
  EXPECT_NEAR(v[0], 3.6 / 2.9, 1e-6);
  // A sheared footprint (edges (2, 0) and (1, 1) texels) centred at x = 3: the texel value is
  // floor(x) = x - frac(x), and the point symmetry x -> 6 - x of the parallelogram makes the mean
  // of x exactly 3 and the mean of frac(x) exactly 1/2.
  const Value sheared = Sample(p, Options(FilterMethod::Area), { 3.0 / 8, 2.0 / 4 },
    Fp(2.0 / 8, 0, 1.0 / 8, 1.0 / 4));
  EXPECT_NEAR(sheared[0], 2.5, 1e-9);
  // Zero area falls back to bilinear.
  const Value line = Sample(p, Options(FilterMethod::Area), { 0.3, 0.4 }, Fp(0.2, 0, 0.4, 0));
  const Value bilinear = Sample(p, Options(FilterMethod::Bilinear), { 0.3, 0.4 });
  EXPECT_EQ(line[0], bilinear[0]);
}

TEST(TextureSampler, AreaWithBorderMixesInTheBorderColour)
{
  const txk::MipPyramid p(Image(4, 4, 1, [](int, int, int) { return 1.0f; }));
  auto o = Options(FilterMethod::Area, WrapMode::Border);
  o.Border[0] = 0.0f;
  // A footprint of 2 x 1 texels half outside the left edge.
  EXPECT_NEAR(Sample(p, o, { 0.0, 0.5 }, Fp(0.5, 0, 0, 0.25))[0], 0.5, 1e-12);
  // Far larger than the texture (16 x 16 texture areas): 1/256 of it is the texture.
  EXPECT_NEAR(Sample(p, o, { 0.5, 0.5 }, Fp(16, 0, 0, 16))[0], 1.0 / 256, 1e-9);
}

// ---- Anisotropic ----

TEST(TextureSampler, AnisotropicIsTheMeanOfTrilinearProbesAlongTheMajorAxis)
{
  const txk::MipPyramid p(Random(64, 64, 1, 13));
  const glm::dvec2 uv{ 0.41, 0.57 };
  // Isotropic: one probe, plain trilinear.
  const auto iso = Fp(3.0 / 64, 0, 0, 3.0 / 64);
  EXPECT_NEAR(Sample(p, Options(FilterMethod::Anisotropic), uv, iso)[0],
    Sample(p, Options(FilterMethod::Trilinear), uv, iso)[0], 1e-6);
  // Major 12 texels along u, minor 3 along v: 4 probes 3 texels apart, each trilinear of width 3.
  const auto aniso = Fp(12.0 / 64, 0, 0, 3.0 / 64);
  double expected = 0;
  for (int i = 0; i < 4; ++i)
  {
    const glm::dvec2 probe{ uv.x + (i - 1.5) * 3.0 / 64, uv.y };
    expected += 0.25 * Sample(p, Options(FilterMethod::Trilinear), probe, iso)[0];
  }
  EXPECT_NEAR(Sample(p, Options(FilterMethod::Anisotropic), uv, aniso)[0], expected, 1e-6);
  // Clamped: major 64 texels, minor 1, MaxAnisotropy 8 -> 8 probes of width 64/8 = 8 texels.
  auto clamped = Options(FilterMethod::Anisotropic);
  clamped.MaxAnisotropy = 8;
  expected = 0;
  const auto wide = Fp(8.0 / 64, 0, 0, 8.0 / 64);
  for (int i = 0; i < 8; ++i)
  {
    const glm::dvec2 probe{ uv.x, uv.y + (i - 3.5) * 8.0 / 64 };
    expected += Sample(p, Options(FilterMethod::Trilinear), probe, wide)[0] / 8;
  }
  EXPECT_NEAR(Sample(p, clamped, uv, Fp(1.0 / 64, 0, 0, 1.0))[0], expected, 1e-6);
}

TEST(TextureSampler, AnisotropicProbeLinesAtTheEdgesWrapLikeSingleProbes)
{
  // Probe lines wholly inside a level skip the wrapping; lines that cross an edge do not. Both
  // must equal the mean of the probes taken one by one, for every wrap mode and a side that is
  // not a power of two.
  const txk::MipPyramid p(Random(48, 40, 2, 41));
  const auto aniso = Fp(9.0 / 48, 0, 0, 3.0 / 40); // 3 probes 3 texels apart along u
  const auto iso = Fp(3.0 / 48, 0, 0, 3.0 / 40);
  for (WrapMode wrap : { WrapMode::Clamp, WrapMode::Repeat, WrapMode::Mirror, WrapMode::Border })
  {
    auto o = Options(FilterMethod::Anisotropic, wrap);
    o.Border[0] = 0.25f;
    o.Border[1] = 0.75f;
    auto tri = Options(FilterMethod::Trilinear, wrap);
    std::copy(o.Border, o.Border + 4, tri.Border);
    for (double u : { 0.5, 0.02, 0.98, -0.01, 1.3 })
    {
      const glm::dvec2 uv{ u, 0.45 };
      Value expected{};
      for (int i = 0; i < 3; ++i)
      {
        const Value probe = Sample(p, tri, { u + (i - 1) * 3.0 / 48, 0.45 }, iso);
        for (int ch = 0; ch < 2; ++ch)
        {
          expected[ch] += probe[ch] / 3;
        }
      }
      const Value got = Sample(p, o, uv, aniso);
      for (int ch = 0; ch < 2; ++ch)
      {
        EXPECT_NEAR(got[ch], expected[ch], 1e-6) << static_cast<int>(wrap) << " u " << u;
      }
    }
  }
}

TEST(TextureSampler, AnisotropicGaussianProbesOfLowAnisotropyAreTwoProbesAtPlusMinusSigma)
{
  const txk::MipPyramid p(Random(64, 64, 1, 43));
  auto gauss = Options(FilterMethod::Anisotropic);
  gauss.ProbeWeights = txk::ProbeWeighting::Gaussian;
  const glm::dvec2 uv{ 0.43, 0.52 };
  // Major 1.5 x Minor (Minor 3.3 texels, along v): width = Minor, sigma'² = Major²/12 -
  // 0.15·Minor² = 0.408 texel²; probes at ±sigma' along u, equal weights, each a trilinear
  // probe of width 3.3 (levels 1 and 2 blended).
  const double minor = 3.3, major = 1.5 * minor;
  const double sigma = std::sqrt(major * major / 12 - 0.15 * minor * minor);
  const auto iso = Fp(minor / 64, 0, 0, minor / 64);
  const double expected = 0.5 *
    (Sample(p, Options(FilterMethod::Trilinear), { uv.x - sigma / 64, uv.y }, iso)[0] +
      Sample(p, Options(FilterMethod::Trilinear), { uv.x + sigma / 64, uv.y }, iso)[0]);
  EXPECT_NEAR(Sample(p, gauss, uv, Fp(major / 64, 0, 0, minor / 64))[0], expected, 1e-6);
  // Major 1.2 x Minor: nothing is left to the probe positions (1.44/12 < 0.15), one trilinear
  // probe of width Minor, where the box weighting takes two.
  const auto low = Fp(1.2 * minor / 64, 0, 0, minor / 64);
  EXPECT_NEAR(Sample(p, gauss, uv, low)[0], Sample(p, Options(FilterMethod::Trilinear), uv, iso)[0], 1e-6);
  EXPECT_GT(std::abs(Sample(p, Options(FilterMethod::Anisotropic), uv, low)[0] -
              Sample(p, Options(FilterMethod::Trilinear), uv, iso)[0]),
    1e-4);
}

TEST(TextureSampler, AnisotropicOnAnIsotropicFootprintIsExactlyOneTrilinearProbe)
{
  const txk::MipPyramid p(Random(128, 128, 2, 34));
  std::mt19937 rng(35);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), scale(0.0, 6.0), uni(0.0, 1.0);
  // Rotated and scaled squares: Major = Minor exactly in theory, within rounding in practice.
  // Every rule whose d is the footprint's radius there (AxisWidthBlend's d is not: it is the
  // largest component) gives the probe's LOD, with the probe's level blend.
  for (txk::LodRule rule : { txk::LodRule::LectureMaxAxis, txk::LodRule::MajorAxis,
         txk::LodRule::AreaRoot, txk::LodRule::LectureWidthBlend })
  {
    for (int i = 0; i < 100; ++i)
    {
      const double a = std::exp2(scale(rng) - 1.0) / 128, t = angle(rng);
      const auto f = Fp(a * std::cos(t), a * std::sin(t), -a * std::sin(t), a * std::cos(t));
      const glm::dvec2 uv{ uni(rng), uni(rng) };
      auto tri = Options(FilterMethod::Trilinear);
      tri.Rule = rule;
      const Value expected = Sample(p, tri, uv, f);
      for (txk::ProbeWeighting weights : { txk::ProbeWeighting::Box, txk::ProbeWeighting::Gaussian })
      {
        auto o = Options(FilterMethod::Anisotropic);
        o.Rule = rule;
        o.ProbeWeights = weights;
        const Value got = Sample(p, o, uv, f);
        for (int ch = 0; ch < 2; ++ch)
        {
          EXPECT_NEAR(got[ch], expected[ch], 1e-6) << static_cast<int>(rule) << " " << i;
        }
      }
    }
  }
}

TEST(TextureSampler, AnisotropicWidthBlendRulesBlendTheProbeLevelsLinearlyInWidth)
{
  const txk::MipPyramid p(Random(64, 64, 1, 21));
  const glm::dvec2 uv{ 0.37, 0.61 };
  // Axis-aligned isotropic footprints: one probe of width d, the width-blend rules' trilinear.
  for (double d : { 0.5, 1.0, 1.5, 3.0, 5.5, 8.0, 40.0 })
  {
    const auto iso = Fp(d / 64, 0, 0, d / 64);
    for (txk::LodRule rule : { txk::LodRule::LectureWidthBlend, txk::LodRule::AxisWidthBlend })
    {
      auto aniso = Options(FilterMethod::Anisotropic);
      aniso.Rule = rule;
      auto tri = Options(FilterMethod::Trilinear);
      tri.Rule = txk::LodRule::LectureWidthBlend;
      EXPECT_EQ(Sample(p, aniso, uv, iso)[0], Sample(p, tri, uv, iso)[0]) << d;
      aniso.LodBias = tri.LodBias = -0.5;
      EXPECT_EQ(Sample(p, aniso, uv, iso)[0], Sample(p, tri, uv, iso)[0]) << d;
    }
  }
  // The other rules keep the log2 blend: width 3 lerps levels 1 and 2 by log2(1.5) (not 0.5).
  const auto iso3 = Fp(3.0 / 64, 0, 0, 3.0 / 64);
  auto logBlend = Options(FilterMethod::Anisotropic);
  logBlend.Rule = txk::LodRule::MajorAxis;
  EXPECT_EQ(Sample(p, logBlend, uv, iso3)[0], Sample(p, Options(FilterMethod::Trilinear), uv, iso3)[0]);
}

TEST(TextureSampler, AnisotropicGaussianProbesHaveTheGaussianPixelsResponse)
{
  // A sinusoid of period P = 64 texels along u; a footprint whose major axis is P along u. The
  // box-weighted probes average a whole period away (their response is sinc(Major/P) = 0); the
  // Gaussian-weighted ones are a Gaussian of sigma = Major/sqrt(12), whose response to the
  // period is exp(-2 pi^2 sigma^2 / P^2) = exp(-pi^2/6) = 0.193 (times the probes' own small
  // blur of width 64/16 = 4 texels: sinc(4/64)·sinc²(4/64) = 0.98).
  const double period = 64;
  const txk::MipPyramid p(Image(256, 16, 1, [&](int x, int, int) {
    return float(0.5 + 0.5 * std::cos(2 * M_PI * (x + 0.5) / period));
  }));
  auto box = Options(FilterMethod::Anisotropic);
  auto gauss = box;
  gauss.ProbeWeights = txk::ProbeWeighting::Gaussian;
  const double expectedGain = std::exp(-M_PI * M_PI / 6) * 0.98;
  for (int shift = 0; shift < 8; ++shift)
  {
    const double u = (shift * 8.0) / 256; // texel edge at shift·8: cos phase 2 pi shift/8
    const auto major = Fp(period / 256, 0, 0, 1.0 / 16 / 16);
    const double phase = 2 * M_PI * (u * 256) / period;
    EXPECT_NEAR(Sample(p, box, { u, 0.5 }, major)[0], 0.5, 0.01) << shift;
    EXPECT_NEAR(Sample(p, gauss, { u, 0.5 }, major)[0], 0.5 + 0.5 * expectedGain * std::cos(phase), 0.01)
      << shift;
  }
  // Constant textures stay constant (the weights sum to 1), for all orientations and clamps.
  const txk::MipPyramid flat(Image(33, 20, 2, [](int, int, int ch) { return 0.25f + 0.5f * ch; }));
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> uni(-0.5, 0.5);
  for (int i = 0; i < 300; ++i)
  {
    auto o = gauss;
    o.MaxAnisotropy = 1 + i % 64;
    const Value v = Sample(flat, o, { 3 * uni(rng), 3 * uni(rng) },
      Fp(uni(rng), uni(rng) * 1e-2, uni(rng) * 1e-3, uni(rng)));
    EXPECT_NEAR(v[0], 0.25f, 1e-5);
    EXPECT_NEAR(v[1], 0.75f, 1e-5);
  }
}

TEST(TextureSampler, AnisotropicGaussianProbesAgreeWithBoxWhereOneProbeIsEnough)
{
  const txk::MipPyramid p(Random(64, 64, 3, 23));
  auto gauss = Options(FilterMethod::Anisotropic, WrapMode::Mirror);
  gauss.ProbeWeights = txk::ProbeWeighting::Gaussian;
  const auto box = Options(FilterMethod::Anisotropic, WrapMode::Mirror);
  const glm::dvec2 uv{ 0.3, -7.2 };
  // Isotropic and magnified footprints, zero, NaN and infinite derivatives: one probe, the same
  // as the box weighting (exactly).
  const txk::Footprint cases[] = { Fp(3.0 / 64, 0, 0, 3.0 / 64), Fp(0.2 / 64, 0, 0, 0.2 / 64),
    Fp(0, 0, 0, 0), Fp(nan, nan, nan, nan), Fp(inf, 0, 0, 1.0 / 64), Fp(1.0 / 64, nan, -inf, 0) };
  for (const auto& f : cases)
  {
    const Value g = Sample(p, gauss, uv, f), b = Sample(p, box, uv, f);
    for (int ch = 0; ch < 3; ++ch)
    {
      EXPECT_TRUE(std::isfinite(g[ch]));
      EXPECT_EQ(g[ch], b[ch]);
    }
  }
  // Far from the origin (u = 1e7) the Gaussian probes see the texels a small u sees.
  const auto aniso = Fp(20.0 / 64, 5.0 / 64, 0, 1.0 / 64);
  const Value nearOrigin = Sample(p, gauss, { 0.25, 0.5 }, aniso);
  const Value far = Sample(p, gauss, { 0.25 + 1e7, 0.5 }, aniso);
  for (int ch = 0; ch < 3; ++ch)
  {
    EXPECT_NEAR(far[ch], nearOrigin[ch], 1e-5);
  }
}

TEST(TextureSampler, AnisotropicAndEWAAverageAWholeCheckerPeriod)
{
  for (int cell : { 1, 2 })
  {
    const txk::MipPyramid p(Checker(16, 16, cell));
    const double t = 1.0 / 16;
    const txk::Footprint footprints[] = {
      Fp(1.0, 0, 0, t),                        // along u over the whole texture, 1 texel wide
      Fp(0, 1.0, 2 * t, 0),                    // along v
      Fp(1.0, 0.5, -t, 2 * t),                 // slanted, whole periods along u and v
      Fp(4 * cell * t, 0, 0, 4 * cell * t),   // isotropic, two periods
    };
    for (FilterMethod m : { FilterMethod::Anisotropic, FilterMethod::EWA })
    {
      for (int i = 0; i < 4; ++i)
      {
        for (const glm::dvec2 uv : { glm::dvec2{ 0.5, 0.5 }, glm::dvec2{ 0.13, 0.71 } })
        {
          const float v = Sample(p, Options(m), uv, footprints[i])[0];
          EXPECT_NEAR(v, 0.5f, 0.05f) << Name(m) << " cell " << cell << " footprint " << i
                                      << " at " << uv.x;
        }
      }
    }
  }
}

// ---- EWA ----

TEST(TextureSampler, EWAMagnificationIsSmoothWithNoHoles)
{
  // One bright row (row 3) on black, magnified 64x.
  const txk::MipPyramid p(Image(8, 8, 1, [](int, int y, int) { return y == 3 ? 1.0f : 0.0f; }));
  const auto o = Options(FilterMethod::EWA);
  const auto f = Fp(1.0 / 512, 0, 0, 1.0 / 512);
  // Along the line: no stippling, the same value everywhere.
  float lowest = 2.0f, highest = -1.0f;
  for (int i = 0; i <= 2000; ++i)
  {
    const float v = Sample(p, o, { i / 2000.0, 3.5 / 8 }, f)[0];
    lowest = std::min(lowest, v);
    highest = std::max(highest, v);
  }
  EXPECT_GT(lowest, 0.9f);
  EXPECT_LT(highest - lowest, 0.02f);
  // Across the line: continuous (small steps for small moves) and never a hole (0 weight -> NaN).
  const txk::MipPyramid noise(Random(8, 8, 1, 14));
  for (const txk::MipPyramid* tex : { &p, &noise })
  {
    float previous = Sample(*tex, o, { 0.3, 0.0 }, f)[0];
    for (int i = 1; i <= 4000; ++i)
    {
      const glm::dvec2 uv{ 0.3 + 0.1 * i / 4000.0, i / 4000.0 };
      const float v = Sample(*tex, o, uv, f)[0];
      ASSERT_TRUE(std::isfinite(v));
      EXPECT_LT(std::abs(v - previous), 0.02f) << i; // steps of 1/500 texel
      previous = v;
    }
  }
}

TEST(TextureSampler, EWAOfAConstantIsTheConstant)
{
  const txk::MipPyramid p(Image(9, 7, 3, [](int, int, int ch) { return 0.1f * (ch + 1); }));
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> uni(-0.5, 0.5);
  for (int i = 0; i < 200; ++i)
  {
    const auto f = Fp(uni(rng), uni(rng), uni(rng), uni(rng));
    for (FilterMethod m : { FilterMethod::EWA, FilterMethod::Anisotropic, FilterMethod::Trilinear })
    {
      const Value v = Sample(p, Options(m), { 4 * uni(rng), 4 * uni(rng) }, f);
      for (int ch = 0; ch < 3; ++ch)
      {
        EXPECT_NEAR(v[ch], 0.1f * (ch + 1), 1e-6) << Name(m);
      }
    }
  }
}

// The exact Gaussian-weighted average (sigma in texels, along u) of a texture of constant texel
// squares whose values depend on the column only: what TxkTextureBenchmark's Gaussian reference
// computes, here in closed form with erf.
double GaussianOfTexelSquares(const std::function<double(int)>& column, double centre, double sigma)
{
  double sum = 0;
  for (int i = static_cast<int>(centre - 12 * sigma) - 2; i <= static_cast<int>(centre + 12 * sigma) + 2; ++i)
  {
    const double a = (i - centre) / (sigma * std::sqrt(2.0)), b = (i + 1 - centre) / (sigma * std::sqrt(2.0));
    sum += column(i) * 0.5 * (std::erf(b) - std::erf(a));
  }
  return sum;
}

TEST(TextureSampler, EWAHasThePixelGaussiansVarianceInTexelSpace)
{
  // A cosine along u, period 16 texels, constant along v: the Gaussian pixel filter of sigma
  // 1/sqrt(12) pixel mapped through the footprint attenuates it by a known amount.
  constexpr double Period = 16;
  auto column = [](int i) { return 0.5 + 0.5 * std::cos(6.283185307179586 * (i + 0.5) / Period); };
  const txk::MipPyramid p(Image(64, 64, 1, [&](int x, int, int) { return float(column(x)); }));
  for (double pixelTexels : { 1.0, 2.0, 6.0 })
  {
    // pixelTexels texels per pixel along u (sigma = pixelTexels/sqrt(12)), one along v.
    const auto f = Fp(pixelTexels / 64, 0, 0, 1.0 / 64);
    for (double centre : { 0.0, 2.0, 5.3, 8.0 })
    {
      const double exact = GaussianOfTexelSquares(
        [&](int i) { return column(((i % 64) + 64) % 64); }, centre, pixelTexels / std::sqrt(12.0));
      const float got = Sample(p, Options(FilterMethod::EWA), { centre / 64, 32.5 / 64 }, f)[0];
      // Within 2e-3 of the exact value (the cut-off at 3 sigma and the texel squares' Gaussian
      // approximation); at 2 and 6 texels per pixel a Gaussian of twice the variance would miss
      // the exact values by 6e-3 to 8e-2.
      EXPECT_NEAR(got, exact, 2e-3) << pixelTexels << " " << centre;
    }
  }
}

TEST(TextureSampler, EWAFollowsTheFootprintOrientation)
{
  // Vertical stripes (period 2 texels): a footprint long along v and thin along u keeps them;
  // one long along u averages them away.
  const txk::MipPyramid p(Image(32, 32, 1, [](int x, int, int) { return float(x % 2); }));
  const double t = 1.0 / 32;
  const glm::dvec2 onStripe{ 1.5 * t, 0.5 };
  const float along = Sample(p, Options(FilterMethod::EWA), onStripe, Fp(0.25 * t, 0, 0, 8 * t))[0];
  const float across = Sample(p, Options(FilterMethod::EWA), onStripe, Fp(8 * t, 0, 0, 0.25 * t))[0];
  EXPECT_GT(along, 0.75f);
  EXPECT_NEAR(across, 0.5f, 0.05f);
}

// ---- threads ----

TEST(TextureSampler, ConcurrentFirstUseGivesIdenticalResults)
{
  const auto makeImage = [] { return Random(45, 33, 4, 16); };
  std::vector<glm::dvec2> uvs;
  std::vector<txk::Footprint> fps;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int i = 0; i < 400; ++i)
  {
    uvs.push_back({ 2 * uni(rng), 2 * uni(rng) });
    const double s = std::pow(2.0, 6 * uni(rng)) / 45;
    fps.push_back(Fp(s * uni(rng), s * uni(rng), s * uni(rng), s * uni(rng)));
  }
  const txk::MipPyramid serial(makeImage());
  for (FilterMethod m : { FilterMethod::Trilinear, FilterMethod::Anisotropic, FilterMethod::EWA,
         FilterMethod::MipBothLevelsPoint })
  {
    std::vector<Value> expected;
    for (std::size_t i = 0; i < uvs.size(); ++i)
    {
      expected.push_back(Sample(serial, Options(m), uvs[i], fps[i]));
    }
    const txk::MipPyramid shared(makeImage());
    constexpr int threads = 4;
    std::vector<std::vector<Value>> got(threads);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
    {
      pool.emplace_back([&, t] {
        for (std::size_t i = 0; i < uvs.size(); ++i)
        {
          const std::size_t j = (i + t * 97) % uvs.size();
          got[t].resize(uvs.size());
          got[t][j] = Sample(shared, Options(m), uvs[j], fps[j]);
        }
      });
    }
    for (auto& thread : pool)
    {
      thread.join();
    }
    for (int t = 0; t < threads; ++t)
    {
      EXPECT_EQ(got[t], expected) << Name(m) << " thread " << t;
    }
  }
}

} // namespace
