#include "ExtremeInputs.h"

#include "txk/ColorSpline.h"
#include "txk/Hypertexture.h"
#include "txk/SolidPatterns.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

namespace
{

double Distance(const glm::dvec4& a, const glm::dvec4& b)
{
  return glm::length(a - b);
}

bool InUnitInterval(double v)
{
  return v >= 0.0 && v <= 1.0; // false for NaN
}

// A colour and pattern parameter in [0, 1], so neither is NaN.
::testing::AssertionResult IsValidSample(const txk::PatternSample& s)
{
  if (InUnitInterval(s.Parameter) && InUnitInterval(s.Color.r) && InUnitInterval(s.Color.g) &&
    InUnitInterval(s.Color.b) && InUnitInterval(s.Color.a))
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "parameter " << s.Parameter << ", colour (" << s.Color.r
                                       << ", " << s.Color.g << ", " << s.Color.b << ", "
                                       << s.Color.a << ")";
}

std::string Describe(const glm::dvec3& v)
{
  std::ostringstream text;
  text << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return text.str();
}

// Every 7th extreme point: enough to meet every magnitude on every axis, for the sweeps that build
// a pattern per parameter value.
std::vector<glm::dvec3> SomeExtremePoints()
{
  const std::vector<glm::dvec3> all = txktest::ExtremeFinitePoints();
  std::vector<glm::dvec3> some;
  for (std::size_t i = 0; i < all.size(); i += 7)
  {
    some.push_back(all[i]);
  }
  return some;
}

// Parameters of type P with one field set to each extreme value in turn (scalar fields) or each
// extreme vector (vector fields), with a label saying which.
template <typename P>
struct ParameterVariant
{
  P Parameters;
  std::string Label;
};

template <typename P>
std::vector<ParameterVariant<P>> ExtremeVariants(const P& base,
  const std::vector<std::pair<std::string, std::function<void(P&, double)>>>& scalars,
  const std::vector<std::pair<std::string, std::function<void(P&, const glm::dvec3&)>>>& vectors)
{
  std::vector<ParameterVariant<P>> variants;
  for (const auto& field : scalars)
  {
    for (double v : txktest::ExtremeParameterValues())
    {
      P p = base;
      field.second(p, v);
      std::ostringstream label;
      label << field.first << " = " << v;
      variants.push_back({ p, label.str() });
    }
  }
  for (const auto& field : vectors)
  {
    for (const glm::dvec3& v : txktest::ExtremeParameterVectors())
    {
      P p = base;
      field.second(p, v);
      variants.push_back({ p, field.first + " = " + Describe(v) });
    }
  }
  return variants;
}

template <typename P>
void SetNoiseFields(std::vector<std::pair<std::string, std::function<void(P&, double)>>>& scalars)
{
  scalars.push_back({ "Noise.Lacunarity", [](P& p, double v) { p.Noise.Lacunarity = v; } });
  scalars.push_back({ "Noise.Gain", [](P& p, double v) { p.Noise.Gain = v; } });
  scalars.push_back({ "Noise.Frequency", [](P& p, double v) { p.Noise.Frequency = v; } });
}

TEST(ColorSpline, PassesThroughItsPointsAndClamps)
{
  const txk::ColorSpline spline({ { 1.0, { 1, 1, 1, 1 } }, { 0.0, { 0, 0, 0, 1 } },
    { 0.5, { 1, 0, 0, 0.5 } } }); // given out of order
  EXPECT_EQ(spline.Points().front().T, 0.0);
  EXPECT_LT(Distance(spline.Evaluate(0.5), { 1, 0, 0, 0.5 }), 1e-12);
  EXPECT_LT(Distance(spline.Evaluate(0.0), { 0, 0, 0, 1 }), 1e-12);
  EXPECT_LT(Distance(spline.Evaluate(-3.0), { 0, 0, 0, 1 }), 1e-12);
  EXPECT_LT(Distance(spline.Evaluate(7.0), { 1, 1, 1, 1 }), 1e-12);
  EXPECT_LT(Distance(spline.Evaluate(std::nan("")), { 0, 0, 0, 1 }), 1e-12);
  for (double t = -0.1; t <= 1.1; t += 0.001)
  {
    const glm::dvec4 c = spline.Evaluate(t);
    for (int k = 0; k < 4; ++k)
    {
      ASSERT_GE(c[k], 0.0);
      ASSERT_LE(c[k], 1.0);
    }
    // C0: no jumps between neighbouring parameters.
    ASSERT_LT(Distance(c, spline.Evaluate(t + 1e-6)), 1e-4) << t;
  }
  EXPECT_EQ(txk::ColorSpline().Evaluate(0.3), glm::dvec4(0, 0, 0, 1));
}

TEST(ColorSpline, AverageAndValidation)
{
  const txk::ColorSpline ramp = txk::GreyRamp();
  EXPECT_NEAR(ramp.Average(0.0, 1.0).r, 0.5, 1e-9); // a straight line averages to its middle
  EXPECT_EQ(ramp.Validate(), "");
  EXPECT_NE(txk::ColorSpline().Validate(), "");
  EXPECT_NE(txk::ColorSpline({ { 0.0, { 2.0, 0, 0, 1 } } }).Validate(), "");
  EXPECT_NE(txk::ColorSpline({ { std::nan(""), { 0, 0, 0, 1 } } }).Validate(), "");
}

TEST(WoodPattern, RingsRepeatEveryRingSpacingWithoutNoise)
{
  txk::WoodParameters params;
  params.RingNoise = 0.0;
  params.Grain = 0.0;
  params.RingSpacing = 0.2;
  const txk::WoodPattern wood(1, params, txk::DefaultWoodColors());
  for (double r = 0.013; r < 2.0; r += 0.037)
  {
    const double a = wood.Evaluate({ r, 0.0, 0.5 }).Parameter;
    const double b = wood.Evaluate({ 0.0, r + 0.2, -3.0 }).Parameter; // another direction, height
    EXPECT_NEAR(a, b, 1e-9);
    EXPECT_NEAR(a, txk::WoodPattern::RingProfile(std::fmod(r / 0.2, 1.0)), 1e-9);
  }
  // Exactly on the axis: a valid colour.
  const auto onAxis = wood.Evaluate({ 0.0, 0.0, 4.0 }, 0.01);
  EXPECT_TRUE(std::isfinite(onAxis.Color.r) && std::isfinite(onAxis.Parameter));
}

TEST(WoodPattern, DeterministicBoundedAndBandLimited)
{
  const txk::WoodParameters params;
  const txk::WoodPattern a(3, params, txk::DefaultWoodColors());
  const txk::WoodPattern b(3, params, txk::DefaultWoodColors());
  const txk::WoodPattern c(4, params, txk::DefaultWoodColors());
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double differenceAC = 0.0;
  for (int i = 0; i < 2000; ++i)
  {
    const glm::dvec3 p(u(rng), u(rng), u(rng));
    const auto sa = a.Evaluate(p);
    EXPECT_EQ(sa.Color, b.Evaluate(p).Color);
    differenceAC += Distance(sa.Color, c.Evaluate(p).Color);
    for (int k = 0; k < 4; ++k)
    {
      ASSERT_GE(sa.Color[k], 0.0);
      ASSERT_LE(sa.Color[k], 1.0);
    }
    // A footprint of ten rings: the rings fade to their mean; only the (fading) grain is left.
    const auto far = a.Evaluate(p, 1.0);
    EXPECT_EQ(far.Parameter, 0.5);
    EXPECT_LT(glm::length(glm::dvec3(far.Color) / (1.0 - 0.5 * params.Grain) - glm::dvec3(a.MeanColor())), 1e-9);
  }
  EXPECT_GT(differenceAC / 2000, 0.02);
  // Far from the origin: no NaN.
  for (double x : { 1e7, -1e7, 1e12 })
  {
    const auto s = a.Evaluate({ x, 0.5 * x, 0.1 }, 0.001);
    EXPECT_TRUE(std::isfinite(s.Color.r) && std::isfinite(s.Color.g) && std::isfinite(s.Parameter));
  }
}

// Radii whose squares overflow (1e155 and more) or vanish still give the right ring.
TEST(WoodPattern, RingsAtRadiiWhoseSquaresOverflowOrVanish)
{
  for (int exponent : { 514, 900, -540, -900 })
  {
    txk::WoodParameters params;
    params.RingNoise = 0.0;
    params.Grain = 0.0;
    params.RingSpacing = std::ldexp(1.0, exponent);
    const txk::WoodPattern wood(1, params, txk::DefaultWoodColors());
    // 2.25 rings out along x, and 2.5 rings out at (3, 4)/5 of the way: radius 5·2^(e−1).
    const glm::dvec3 alongX(std::ldexp(2.25, exponent), 0.0, 0.5);
    const glm::dvec3 diagonal(std::ldexp(1.5, exponent), std::ldexp(2.0, exponent), -7.0);
    EXPECT_NEAR(wood.Evaluate(alongX).Parameter, txk::WoodPattern::RingProfile(0.25), 1e-12) << exponent;
    EXPECT_NEAR(wood.Evaluate(diagonal).Parameter, txk::WoodPattern::RingProfile(0.5), 1e-12) << exponent;
  }
}

TEST(WoodPattern, NeverNaNAtAnyPoint)
{
  const txk::WoodPattern wood(5, txk::WoodParameters{}, txk::DefaultWoodColors());
  for (const glm::dvec3& p : txktest::ExtremeFinitePoints())
  {
    for (double footprint : { 0.0, 0.01, 1e300 })
    {
      ASSERT_TRUE(IsValidSample(wood.Evaluate(p, footprint))) << Describe(p) << " footprint " << footprint;
    }
  }
  // A point that is not finite gets the faded sample.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const glm::dvec3& p : { glm::dvec3(nan, 0, 0), glm::dvec3(0, inf, 0), glm::dvec3(0, 0, -inf) })
  {
    const auto s = wood.Evaluate(p);
    EXPECT_EQ(s.Parameter, 0.5);
    EXPECT_EQ(s.Color, wood.MeanColor());
  }
}

TEST(WoodPattern, NeverNaNForNaNInfiniteOrExtremeParameters)
{
  using P = txk::WoodParameters;
  std::vector<std::pair<std::string, std::function<void(P&, double)>>> scalars = {
    { "RingSpacing", [](P& p, double v) { p.RingSpacing = v; } },
    { "RingNoise", [](P& p, double v) { p.RingNoise = v; } },
    { "Grain", [](P& p, double v) { p.Grain = v; } },
    { "GrainFrequency", [](P& p, double v) { p.GrainFrequency = v; } },
    { "GrainStretch", [](P& p, double v) { p.GrainStretch = v; } },
  };
  SetNoiseFields(scalars);
  const std::vector<std::pair<std::string, std::function<void(P&, const glm::dvec3&)>>> vectors = {
    { "Center", [](P& p, const glm::dvec3& v) { p.Center = v; } },
    { "Axis", [](P& p, const glm::dvec3& v) { p.Axis = v; } },
  };
  const std::vector<glm::dvec3> points = SomeExtremePoints();
  for (const auto& variant : ExtremeVariants(P{}, scalars, vectors))
  {
    const txk::WoodPattern wood(2, variant.Parameters, txk::DefaultWoodColors());
    for (const glm::dvec3& p : points)
    {
      for (double footprint : { 0.0, 0.05 })
      {
        ASSERT_TRUE(IsValidSample(wood.Evaluate(p, footprint)))
          << variant.Label << " at " << Describe(p) << " footprint " << footprint;
      }
    }
  }
}

TEST(MarblePattern, PlainStripesWithoutTurbulence)
{
  txk::MarbleParameters params;
  params.Strength = 0.0;
  params.StripeFrequency = 3.0;
  params.Direction = { 0.0, 2.0, 0.0 }; // any length
  const txk::MarblePattern marble(1, params, txk::DefaultMarbleColors());
  for (double y = -1.0; y <= 1.0; y += 0.01)
  {
    EXPECT_NEAR(marble.Evaluate({ 0.7, y, -0.2 }).Parameter, 0.5 + 0.5 * std::sin(6.283185307179586 * 3.0 * y), 1e-9);
  }
  // Stripes of wavelength 1/3: a footprint of 1/6 (2 per wavelength) fades them completely,
  // 1/12 (4 per wavelength) keeps them.
  EXPECT_EQ(marble.Evaluate({ 0, 0.1, 0 }, 1.0 / 6).Parameter, 0.5);
  EXPECT_EQ(Distance(marble.Evaluate({ 0, 0.1, 0 }, 1.0 / 6).Color, marble.MeanColor()), 0.0);
  EXPECT_EQ(marble.Evaluate({ 0, 0.1, 0 }, 1.0 / 12.01).Parameter, marble.Evaluate({ 0, 0.1, 0 }).Parameter);
}

TEST(MarblePattern, FarCoordinatesAndValidation)
{
  const txk::MarblePattern marble(2, txk::MarbleParameters{}, txk::DefaultMarbleColors());
  for (double x : { 1e7, -3e7, 1e10 })
  {
    const auto s = marble.Evaluate({ x, 1.0, 2.0 });
    EXPECT_TRUE(std::isfinite(s.Color.r) && s.Parameter >= 0.0 && s.Parameter <= 1.0);
  }
  txk::MarbleParameters bad;
  bad.Direction = glm::dvec3(0.0);
  EXPECT_NE(bad.Validate(), "");
  bad = {};
  bad.Noise.Octaves = 0;
  EXPECT_NE(bad.Validate().find("Octaves"), std::string::npos);
  txk::WoodParameters badWood;
  badWood.RingSpacing = 0.0;
  EXPECT_NE(badWood.Validate().find("RingSpacing"), std::string::npos);
}

TEST(MarblePattern, StripesFarAwayAndWhereTheirCountOverflows)
{
  txk::MarbleParameters params;
  params.Strength = 0.0;
  const txk::MarblePattern marble(1, params, txk::DefaultMarbleColors());
  // An eighth of a stripe past 2^40 stripes: the phase is reduced before it is scaled by 2π.
  EXPECT_NEAR(marble.Evaluate({ std::ldexp(1.0, 40) + 0.125, 0, 0 }).Parameter,
    0.5 + 0.5 * std::sin(6.283185307179586 / 8), 1e-9);
  // Past 2^53 every double is a whole number of stripes, and past 1.8e308 the count overflows.
  for (double x : { 1e20, 1e308, -1e308, std::numeric_limits<double>::max() })
  {
    EXPECT_EQ(marble.Evaluate({ x, 0, 0 }).Parameter, 0.5) << x;
  }
}

TEST(MarblePattern, NeverNaNAtAnyPoint)
{
  const txk::MarblePattern marble(5, txk::MarbleParameters{}, txk::DefaultMarbleColors());
  for (const glm::dvec3& p : txktest::ExtremeFinitePoints())
  {
    for (double footprint : { 0.0, 0.01, 1e300 })
    {
      ASSERT_TRUE(IsValidSample(marble.Evaluate(p, footprint))) << Describe(p) << " footprint " << footprint;
    }
  }
  const auto s = marble.Evaluate({ 0, std::numeric_limits<double>::quiet_NaN(), 0 });
  EXPECT_EQ(s.Parameter, 0.5);
  EXPECT_EQ(s.Color, marble.MeanColor());
}

TEST(MarblePattern, NeverNaNForNaNInfiniteOrExtremeParameters)
{
  using P = txk::MarbleParameters;
  std::vector<std::pair<std::string, std::function<void(P&, double)>>> scalars = {
    { "StripeFrequency", [](P& p, double v) { p.StripeFrequency = v; } },
    { "Strength", [](P& p, double v) { p.Strength = v; } },
  };
  SetNoiseFields(scalars);
  const std::vector<std::pair<std::string, std::function<void(P&, const glm::dvec3&)>>> vectors = {
    { "Direction", [](P& p, const glm::dvec3& v) { p.Direction = v; } },
  };
  const std::vector<glm::dvec3> points = SomeExtremePoints();
  for (const auto& variant : ExtremeVariants(P{}, scalars, vectors))
  {
    const txk::MarblePattern marble(2, variant.Parameters, txk::DefaultMarbleColors());
    for (const glm::dvec3& p : points)
    {
      for (double footprint : { 0.0, 0.05 })
      {
        ASSERT_TRUE(IsValidSample(marble.Evaluate(p, footprint)))
          << variant.Label << " at " << Describe(p) << " footprint " << footprint;
      }
    }
  }
}

TEST(Hypertexture, BiasAndGainIdentities)
{
  for (double t = 0.0; t <= 1.0; t += 0.05)
  {
    EXPECT_NEAR(txk::Bias(0.5, t), t, 1e-12);
    EXPECT_NEAR(txk::Gain(0.5, t), t, 1e-12);
  }
  for (int k = 1; k <= 9; ++k)
  {
    const double b = 0.1 * k;
    EXPECT_NEAR(txk::Bias(b, 0.5), b, 1e-12);
    EXPECT_NEAR(txk::Gain(b, 0.5), 0.5, 1e-12);
    EXPECT_EQ(txk::Bias(b, 0.0), 0.0);
    EXPECT_NEAR(txk::Bias(b, 1.0), 1.0, 1e-12);
  }
}

TEST(Hypertexture, SoftSphereShapeWithoutNoise)
{
  txk::HypertextureParameters params;
  params.NoiseAmplitude = 0.0;
  params.Radius = 2.0;
  params.Softness = 0.5;
  const txk::Hypertexture hyper(1, params);
  EXPECT_EQ(hyper.Density({ 0, 0, 0 }), 1.0);
  EXPECT_EQ(hyper.Density({ 0.9, 0, 0 }), 1.0); // inside (1 − Softness)·Radius
  EXPECT_NEAR(hyper.Density({ 0, 1.5, 0 }), 0.5, 1e-12);
  EXPECT_EQ(hyper.Density({ 0, 0, 2.0 }), 0.0);
  EXPECT_EQ(hyper.Density({ 5, 5, 5 }), 0.0);
}

TEST(Hypertexture, PresetsAreValidBoundedAndShaped)
{
  for (const auto& params : { txk::CloudPreset(), txk::FogPreset(), txk::FirePreset() })
  {
    EXPECT_EQ(params.Validate(), "");
    const txk::Hypertexture hyper(7, params);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    double inside = 0.0, total = 0.0;
    for (int i = 0; i < 5000; ++i)
    {
      const glm::dvec3 p(u(rng), u(rng), u(rng));
      const double d = hyper.Density(p, 0.02);
      ASSERT_GE(d, 0.0);
      ASSERT_LE(d, 1.0);
      total += d;
      if (glm::length(p) < 0.3)
      {
        inside += d;
      }
    }
    EXPECT_GT(total, 0.0);
    if (params.Shape == txk::HypertextureShape::SoftSphere)
    {
      EXPECT_EQ(hyper.Density({ 0, 0, -3.0 }), 0.0); // well outside and below the ball
      EXPECT_GT(hyper.Density({ 0, 0, 0 }), 0.3);
    }
  }
}

TEST(Hypertexture, ModulateCallerDensity)
{
  const txk::Hypertexture hyper(2, txk::FogPreset());
  const glm::dvec3 p(0.3, -0.4, 0.2);
  EXPECT_EQ(hyper.Modulate(p, std::nan(""), 0.0), hyper.Modulate(p, 0.0, 0.0));
  EXPECT_EQ(hyper.Modulate(p, 7.0, 0.0), hyper.Modulate(p, 1.0, 0.0));
  // More base density never gives less density (the modulation is monotone in the base).
  double previous = -1.0;
  for (double base = 0.0; base <= 1.0; base += 0.1)
  {
    const double d = hyper.Modulate(p, base, 0.0);
    EXPECT_GE(d, previous);
    previous = d;
  }
  EXPECT_EQ(hyper.Density({ std::nan(""), 0, 0 }), 0.0);
  txk::HypertextureParameters bad = txk::CloudPreset();
  bad.DensityBias = 1.0;
  EXPECT_NE(bad.Validate().find("DensityBias"), std::string::npos);
  bad = txk::CloudPreset();
  bad.Radius = -1.0;
  EXPECT_NE(bad.Validate().find("Radius"), std::string::npos);
}

TEST(Hypertexture, BiasAndGainOfNaN)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double t : { 0.0, 0.3, 0.5, 1.0 })
  {
    EXPECT_NEAR(txk::Bias(nan, t), t, 1e-12); // a NaN bias or gain counts as ½: the identity
    EXPECT_NEAR(txk::Gain(nan, t), t, 1e-12);
  }
  EXPECT_EQ(txk::Bias(0.3, nan), 0.0); // a NaN density counts as 0
  EXPECT_EQ(txk::Gain(0.7, nan), 0.0);
}

TEST(Hypertexture, NeverNaNAtAnyPoint)
{
  for (const auto& params : { txk::CloudPreset(), txk::FogPreset(), txk::FirePreset() })
  {
    const txk::Hypertexture hyper(7, params);
    for (const glm::dvec3& p : txktest::ExtremeFinitePoints())
    {
      for (double footprint : { 0.0, 0.02, 1e300 })
      {
        ASSERT_TRUE(InUnitInterval(hyper.Density(p, footprint))) << Describe(p) << " footprint " << footprint;
      }
      ASSERT_TRUE(InUnitInterval(hyper.ShapeDensity(p))) << Describe(p);
      ASSERT_TRUE(InUnitInterval(hyper.Modulate(p, 0.5, 0.0))) << Describe(p);
    }
    const glm::dvec3 nanPoint(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    EXPECT_EQ(hyper.ShapeDensity(nanPoint), 0.0);
    EXPECT_EQ(hyper.Modulate(nanPoint, 0.5, 0.0), 0.0);
  }
}

TEST(Hypertexture, NeverNaNForNaNInfiniteOrExtremeParameters)
{
  using P = txk::HypertextureParameters;
  std::vector<std::pair<std::string, std::function<void(P&, double)>>> scalars = {
    { "Radius", [](P& p, double v) { p.Radius = v; } },
    { "Softness", [](P& p, double v) { p.Softness = v; } },
    { "BaseDensity", [](P& p, double v) { p.BaseDensity = v; } },
    { "NoiseAmplitude", [](P& p, double v) { p.NoiseAmplitude = v; } },
    { "DensityGain", [](P& p, double v) { p.DensityGain = v; } },
    { "DensityBias", [](P& p, double v) { p.DensityBias = v; } },
  };
  SetNoiseFields(scalars);
  const std::vector<std::pair<std::string, std::function<void(P&, const glm::dvec3&)>>> vectors = {
    { "Center", [](P& p, const glm::dvec3& v) { p.Center = v; } },
    { "Scale", [](P& p, const glm::dvec3& v) { p.Scale = v; } },
    { "Displacement", [](P& p, const glm::dvec3& v) { p.Displacement = v; } },
  };
  const std::vector<glm::dvec3> points = SomeExtremePoints();
  for (const auto& preset : { txk::CloudPreset(), txk::FogPreset(), txk::FirePreset() })
  {
    for (const auto& variant : ExtremeVariants(preset, scalars, vectors))
    {
      const txk::Hypertexture hyper(3, variant.Parameters);
      for (const glm::dvec3& p : points)
      {
        ASSERT_TRUE(InUnitInterval(hyper.Density(p, 0.0))) << variant.Label << " at " << Describe(p);
        ASSERT_TRUE(InUnitInterval(hyper.Density(p, 0.05))) << variant.Label << " at " << Describe(p);
        ASSERT_TRUE(InUnitInterval(hyper.Modulate(p, 0.4, 0.0))) << variant.Label << " at " << Describe(p);
      }
    }
  }
  // A NaN DensityGain or DensityBias is clamped to the default ½, as the parameters say.
  P nanGain = txk::CloudPreset();
  nanGain.DensityGain = std::numeric_limits<double>::quiet_NaN();
  P halfGain = txk::CloudPreset();
  halfGain.DensityGain = 0.5;
  const txk::Hypertexture a(4, nanGain), b(4, halfGain);
  EXPECT_EQ(a.Density({ 0.1, 0.2, 0.3 }), b.Density({ 0.1, 0.2, 0.3 }));
}

} // namespace
