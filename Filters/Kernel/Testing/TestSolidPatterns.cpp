#include "txk/ColorSpline.h"
#include "txk/Hypertexture.h"
#include "txk/SolidPatterns.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{

double Distance(const glm::dvec4& a, const glm::dvec4& b)
{
  return glm::length(a - b);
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

} // namespace
