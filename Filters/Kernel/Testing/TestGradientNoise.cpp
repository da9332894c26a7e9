#include "ExtremeInputs.h"

#include "txk/FractalNoise.h"
#include "txk/GradientNoise.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{

std::vector<glm::dvec3> RandomPoints(int n, double range, unsigned seed = 7)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-range, range);
  std::vector<glm::dvec3> points(n);
  for (auto& p : points)
  {
    p = { u(rng), u(rng), u(rng) };
  }
  return points;
}

TEST(GradientNoise, SameSeedSameValuesDifferentSeedDifferentValues)
{
  const txk::GradientNoise a(42), b(42), c(43);
  double differenceAC = 0.0;
  for (const auto& p : RandomPoints(2000, 50.0))
  {
    ASSERT_EQ(a.Evaluate(p), b.Evaluate(p));
    differenceAC += std::abs(a.Evaluate(p) - c.Evaluate(p));
  }
  // Independent fields of standard deviation ~0.22 differ by ~0.25 on average.
  EXPECT_GT(differenceAC / 2000, 0.1);
}

TEST(GradientNoise, AnalyticGradientMatchesCentralDifferences)
{
  const txk::GradientNoise noise(3);
  const double h = 1e-6;
  double worst = 0.0;
  for (const auto& p : RandomPoints(2000, 20.0))
  {
    const txk::NoiseSample s = noise.EvaluateWithGradient(p);
    EXPECT_DOUBLE_EQ(s.Value, noise.Evaluate(p));
    for (int axis = 0; axis < 3; ++axis)
    {
      glm::dvec3 d(0.0);
      d[axis] = h;
      const double numeric = (noise.Evaluate(p + d) - noise.Evaluate(p - d)) / (2 * h);
      worst = std::max(worst, std::abs(numeric - s.Gradient[axis]));
    }
  }
  // Truncation O(h²·f''') ~ 1e-11 plus rounding 1e-16/h ~ 1e-10.
  EXPECT_LT(worst, 1e-7);
}

TEST(GradientNoise, ZeroOnTheLatticeAndContinuousAcrossCellFaces)
{
  const txk::GradientNoise noise(5);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> cell(-600, 600);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k)
  {
    const glm::dvec3 lattice(cell(rng), cell(rng), cell(rng));
    EXPECT_EQ(noise.Evaluate(lattice), 0.0);
    // Just below and above a cell face (x integer) the value and the gradient agree.
    const glm::dvec3 onFace(lattice.x, lattice.y + u(rng), lattice.z + u(rng));
    const glm::dvec3 eps(1e-9, 0.0, 0.0);
    const auto below = noise.EvaluateWithGradient(onFace - eps);
    const auto above = noise.EvaluateWithGradient(onFace + eps);
    EXPECT_NEAR(below.Value, above.Value, 1e-8);
    EXPECT_NEAR(glm::length(below.Gradient - above.Gradient), 0.0, 1e-6);
  }
}

TEST(GradientNoise, PeriodicWithPeriod256IncludingNegativeCoordinates)
{
  const txk::GradientNoise noise(9);
  for (const auto& p : RandomPoints(500, 100.0))
  {
    EXPECT_NEAR(noise.Evaluate(p), noise.Evaluate(p + glm::dvec3(256.0, 0.0, 0.0)), 1e-12);
    EXPECT_NEAR(noise.Evaluate(p), noise.Evaluate(p - glm::dvec3(0.0, 512.0, 256.0)), 1e-12);
  }
}

TEST(GradientNoise, MeanZeroBoundedAndFillsItsRange)
{
  for (std::uint64_t seed : { 0u, 1u, 77u })
  {
    const txk::GradientNoise noise(seed);
    double sum = 0.0, sum2 = 0.0, largest = 0.0;
    const int n = 200000;
    for (const auto& p : RandomPoints(n, 128.0, static_cast<unsigned>(seed + 1)))
    {
      const double v = noise.Evaluate(p);
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_LE(std::abs(v), 1.0);
      sum += v;
      sum2 += v * v;
      largest = std::max(largest, std::abs(v));
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    // The standard error of the mean is sd/sqrt(n) ~ 5e-4 (neighbouring samples are nearly
    // independent at this density): 6 of them.
    EXPECT_LT(std::abs(mean), 6.0 * sd / std::sqrt(double(n))) << "seed " << seed;
    EXPECT_GT(sd, 0.15);
    EXPECT_LT(sd, 0.3);
    EXPECT_GT(largest, 0.6); // not squeezed into a small part of [-1, 1]
    // E|n| estimated by the constructor agrees with these samples.
    double sumAbs = 0.0;
    for (const auto& p : RandomPoints(20000, 128.0, 99))
    {
      sumAbs += std::abs(noise.Evaluate(p));
    }
    EXPECT_NEAR(noise.MeanAbsoluteValue(), sumAbs / 20000, 0.01);
  }
}

TEST(GradientNoise, BoundIsTheCellCentreDistance)
{
  EXPECT_NEAR(txk::GradientNoise::Bound(), std::sqrt(3.0) / 2.0, 1e-12);
}

TEST(GradientNoise, FarFromTheOriginStillVariesAndNeverNaN)
{
  const txk::GradientNoise noise(1);
  for (double centre : { 1e7, -1e7, 3.3e9, 1e15, -4e18, 1e300 })
  {
    double sum2 = 0.0;
    for (const auto& p : RandomPoints(2000, 100.0, 3))
    {
      const txk::NoiseSample s = noise.EvaluateWithGradient(p + glm::dvec3(centre));
      ASSERT_TRUE(std::isfinite(s.Value)) << centre;
      ASSERT_TRUE(std::isfinite(s.Gradient.x) && std::isfinite(s.Gradient.y) && std::isfinite(s.Gradient.z));
      ASSERT_LE(std::abs(s.Value), 1.0);
      sum2 += s.Value * s.Value;
    }
    if (std::abs(centre) <= 1e7)
    {
      // 1e7 has a resolution of 2e-9: the field keeps its full variation.
      EXPECT_GT(std::sqrt(sum2 / 2000), 0.15) << centre;
    }
  }
}

TEST(GradientNoise, NonFiniteCoordinatesGiveZero)
{
  const txk::GradientNoise noise(2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const glm::dvec3& p : { glm::dvec3(nan, 0, 0), glm::dvec3(0, inf, 0), glm::dvec3(0, 0, -inf) })
  {
    const auto s = noise.EvaluateWithGradient(p);
    EXPECT_EQ(s.Value, 0.0);
    EXPECT_EQ(glm::length(s.Gradient), 0.0);
  }
}

// An isotropic field has the same mean squared directional derivative in every direction;
// axis-aligned artefacts (e.g. few lattice gradients along the axes) show as a mismatch between
// the axes and the diagonals.
TEST(GradientNoise, NoAxisAlignedArtefacts)
{
  const txk::GradientNoise noise(4);
  const std::vector<glm::dvec3> directions = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    glm::normalize(glm::dvec3(1, 1, 1)), glm::normalize(glm::dvec3(1, -1, 0)),
    glm::normalize(glm::dvec3(0, 1, -1)), glm::normalize(glm::dvec3(-1, 1, 1)) };
  std::vector<double> meanSquare(directions.size(), 0.0);
  const auto points = RandomPoints(200000, 128.0, 5);
  for (const auto& p : points)
  {
    const glm::dvec3 g = noise.EvaluateWithGradient(p).Gradient;
    for (std::size_t d = 0; d < directions.size(); ++d)
    {
      const double dd = glm::dot(g, directions[d]);
      meanSquare[d] += dd * dd;
    }
  }
  const double reference = meanSquare[0];
  for (std::size_t d = 1; d < directions.size(); ++d)
  {
    EXPECT_NEAR(meanSquare[d] / reference, 1.0, 0.05) << "direction " << d;
  }
  // Variance of the values along lines: axis-parallel and diagonal lines at lag 0.5 decorrelate alike.
  auto correlation = [&](const glm::dvec3& direction) {
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t k = 0; k < 50000; ++k)
    {
      const double a = noise.Evaluate(points[k]), b = noise.Evaluate(points[k] + 0.5 * direction);
      sxy += a * b;
      sxx += a * a;
    }
    return sxy / sxx;
  };
  const double axis = correlation({ 1, 0, 0 });
  const double diagonal = correlation(glm::normalize(glm::dvec3(1, 1, 1)));
  EXPECT_NEAR(axis, diagonal, 0.05);
}

TEST(GradientNoise, LatticePlanesAreNotConstant)
{
  const txk::GradientNoise noise(6);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  std::uniform_int_distribution<int> k(-100, 100);
  double sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i)
  {
    const double v = noise.Evaluate({ u(rng), u(rng), double(k(rng)) }); // on a plane z = integer
    sum2 += v * v;
  }
  // On a lattice plane the noise is that of the plane's 2D gradients: smaller than in 3D but
  // far from zero (a value-free plane would show as a grid of flat lines in slices).
  EXPECT_GT(std::sqrt(sum2 / n), 0.1);
}

// ---- fractal sums ----

TEST(FractalNoise, OctaveWeightFadesFromFourToTwoFootprints)
{
  EXPECT_EQ(txk::OctaveWeight(1.0), 0.0);
  EXPECT_EQ(txk::OctaveWeight(2.0), 0.0);
  EXPECT_EQ(txk::OctaveWeight(3.0), 0.5);
  EXPECT_EQ(txk::OctaveWeight(4.0), 1.0);
  EXPECT_EQ(txk::OctaveWeight(1e9), 1.0);
  EXPECT_EQ(txk::OctaveWeight(std::numeric_limits<double>::infinity()), 1.0);
  EXPECT_EQ(txk::OctaveWeight(std::numeric_limits<double>::quiet_NaN()), 0.0);
  double previous = 0.0;
  for (double r = 2.0; r <= 4.0; r += 0.01)
  {
    const double w = txk::OctaveWeight(r);
    EXPECT_GE(w, previous);
    EXPECT_LT(w - previous, 0.02); // continuous: no step larger than the slope allows
    previous = w;
  }
  EXPECT_EQ(txk::BandLimitWeight(0.1, 0.0), 1.0);
  EXPECT_EQ(txk::BandLimitWeight(0.1, -1.0), 1.0);
}

TEST(FractalNoise, FootprintZeroIsPointSampling)
{
  const txk::FractalNoise fbm(12, { 8, 2.0, 0.5, 1.0 });
  for (const auto& p : RandomPoints(1000, 30.0))
  {
    const double a = fbm.FBm(p), b = fbm.FBm(p, 0.0);
    EXPECT_EQ(a, b);
    // A footprint far below the finest wavelength (2/128) changes nothing either.
    EXPECT_EQ(a, fbm.FBm(p, 1e-6));
    EXPECT_EQ(fbm.Turbulence(p), fbm.Turbulence(p, 1e-6));
  }
  EXPECT_EQ(fbm.OctavesEvaluated(0.0), 8);
}

TEST(FractalNoise, AHugeFootprintGivesTheMean)
{
  const txk::FractalNoise fbm(12, { 6, 2.0, 0.5, 1.0 });
  for (const auto& p : RandomPoints(100, 30.0))
  {
    EXPECT_EQ(fbm.FBm(p, 1e3), 0.0);
    EXPECT_NEAR(fbm.Turbulence(p, 1e3), fbm.TurbulenceMean(), 1e-12);
  }
  EXPECT_EQ(fbm.OctavesEvaluated(1e3), 0);
  // Octave k has wavelength 2·2^-k: a footprint of 1/16 keeps octaves with wavelength > 2/16.
  EXPECT_EQ(fbm.OctavesEvaluated(1.0 / 16), 4);
}

TEST(FractalNoise, RangesAndGradients)
{
  const txk::FractalNoise fbm(21, { 5, 2.17, 0.6, 0.7 });
  const double h = 1e-6;
  double worst = 0.0;
  for (const auto& p : RandomPoints(3000, 40.0))
  {
    for (double footprint : { 0.0, 0.3 })
    {
      const auto f = fbm.FBmWithGradient(p, footprint);
      const auto t = fbm.TurbulenceWithGradient(p, footprint);
      ASSERT_LE(std::abs(f.Value), 1.0);
      ASSERT_GE(t.Value, 0.0);
      ASSERT_LE(t.Value, 1.0);
      EXPECT_DOUBLE_EQ(f.Value, fbm.FBm(p, footprint));
      EXPECT_DOUBLE_EQ(t.Value, fbm.Turbulence(p, footprint));
      for (int axis = 0; axis < 3; ++axis)
      {
        glm::dvec3 d(0.0);
        d[axis] = h;
        const double numeric = (fbm.FBm(p + d, footprint) - fbm.FBm(p - d, footprint)) / (2 * h);
        worst = std::max(worst, std::abs(numeric - f.Gradient[axis]));
      }
    }
  }
  EXPECT_LT(worst, 1e-6);
}

// The reason for band limiting: the band-limited value at a footprint is closer to the true
// average of the point-sampled noise over that footprint than the point sample is.
TEST(FractalNoise, BandLimitedValueApproximatesTheFootprintAverage)
{
  const txk::FractalNoise fbm(33, { 8, 2.0, 0.7, 1.0 });
  const double footprint = 0.25; // octaves 0, 1 kept, 2 fading, the rest dropped
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  double errorPoint = 0.0, errorBand = 0.0;
  const auto points = RandomPoints(400, 30.0);
  for (const auto& p : points)
  {
    // Reference: the average over a footprint-sized box, 512 jittered samples.
    double average = 0.0;
    for (int s = 0; s < 512; ++s)
    {
      average += fbm.FBm(p + footprint * glm::dvec3(jitter(rng), jitter(rng), jitter(rng)));
    }
    average /= 512;
    errorPoint += std::pow(fbm.FBm(p) - average, 2);
    errorBand += std::pow(fbm.FBm(p, footprint) - average, 2);
  }
  EXPECT_LT(errorBand, 0.6 * errorPoint) << "rms point " << std::sqrt(errorPoint / 400)
                                          << " band " << std::sqrt(errorBand / 400);
}

TEST(FractalNoise, ValidationNamesTheBadParameter)
{
  EXPECT_EQ(txk::FractalParameters{}.Validate(), "");
  EXPECT_NE(txk::FractalParameters({ 0, 2.0, 0.5, 1.0 }).Validate().find("Octaves"), std::string::npos);
  EXPECT_NE(txk::FractalParameters({ 17, 2.0, 0.5, 1.0 }).Validate().find("Octaves"), std::string::npos);
  EXPECT_NE(txk::FractalParameters({ 4, 1.0, 0.5, 1.0 }).Validate().find("Lacunarity"), std::string::npos);
  EXPECT_NE(txk::FractalParameters({ 4, 2.0, 0.0, 1.0 }).Validate().find("Gain"), std::string::npos);
  EXPECT_NE(txk::FractalParameters({ 4, 2.0, 0.5, std::nan("") }).Validate().find("Frequency"),
    std::string::npos);
  // A highest octave above 1e300 (here 1.7e308) would overflow the gradient it scales.
  EXPECT_NE(txk::FractalParameters({ 4, 553.0, 0.5, 1e300 }).Validate().find("Lacunarity^"),
    std::string::npos);
  // Clamped parameters evaluate without NaN.
  const txk::FractalNoise clamped(1, { 99, std::nan(""), -3.0, 0.0 });
  EXPECT_EQ(clamped.Parameters().Octaves, txk::FractalParameters::MaxOctaves);
  EXPECT_TRUE(std::isfinite(clamped.FBm({ 0.3, 0.2, 0.1 })));
}

TEST(FractalNoise, OctavesDoNotShareLatticeZeros)
{
  // Without per-octave offsets every octave would vanish at the integer lattice points.
  const txk::FractalNoise fbm(5, { 4, 2.0, 0.5, 1.0 });
  double sumAbs = 0.0;
  for (int i = 0; i < 100; ++i)
  {
    sumAbs += std::abs(fbm.FBm({ double(i), double(2 * i), double(-i) }));
  }
  EXPECT_GT(sumAbs / 100, 0.02);
}

// Every sum at every finite point up to the largest double, with parameters that are NaN,
// infinite or extreme (the constructor clamps them): values in range, gradients finite.
TEST(FractalNoise, NeverNaNForExtremePointsOrParameters)
{
  std::vector<txk::FractalParameters> parameters = { {}, { 16, 1e3, 1.0, 1e300 },
    { 4, 553.0, 1.0, 1e300 }, // a highest octave of 1.7e308 before clamping
    { 16, 1.0 + 1e-9, 1.0, 1e-300 } };
  for (double v : txktest::ExtremeParameterValues())
  {
    parameters.push_back({ 5, v, 0.5, 1.0 });
    parameters.push_back({ 5, 2.0, v, 1.0 });
    parameters.push_back({ 5, 2.0, 0.5, v });
  }
  const auto finite = [](const txk::NoiseSample& s) {
    return std::isfinite(s.Value) && std::isfinite(s.Gradient.x) && std::isfinite(s.Gradient.y) &&
      std::isfinite(s.Gradient.z);
  };
  const std::vector<glm::dvec3> points = txktest::ExtremeFinitePoints();
  for (const auto& p : parameters)
  {
    const txk::FractalNoise noise(8, p);
    for (std::size_t i = 0; i < points.size(); i += 3)
    {
      for (double footprint : { 0.0, 0.3 })
      {
        const auto f = noise.FBmWithGradient(points[i], footprint);
        const auto t = noise.TurbulenceWithGradient(points[i], footprint);
        ASSERT_TRUE(finite(f) && std::abs(f.Value) <= 1.0)
          << "Lacunarity " << p.Lacunarity << " Gain " << p.Gain << " Frequency " << p.Frequency
          << " at " << points[i].x << ", " << points[i].y << ", " << points[i].z;
        ASSERT_TRUE(finite(t) && t.Value >= 0.0 && t.Value <= 1.0)
          << "Lacunarity " << p.Lacunarity << " Gain " << p.Gain << " Frequency " << p.Frequency
          << " at " << points[i].x << ", " << points[i].y << ", " << points[i].z;
      }
    }
  }
}

} // namespace
