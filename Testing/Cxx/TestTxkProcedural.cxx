// Texkit::FiltersProcedural: the solid-texture interface (transform, footprints, array API,
// thread-safe evaluation), the procedural and hypertexture materials, sampling into images
// (requested extent only) and colouring meshes, and one error for every kind of bad input.
#include "TxkBadInput.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkApplySolidTexture.h"
#include "vtkTxkHypertexture.h"
#include "vtkTxkProceduralTexture.h"
#include "vtkTxkSolidTextureSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

namespace
{

double EncodeSRGB(double linear)
{
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

vtkSmartPointer<vtkDoubleArray> RandomPoints(int n, double range, unsigned seed = 1)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-range, range);
  auto points = vtkSmartPointer<vtkDoubleArray>::New();
  points->SetNumberOfComponents(3);
  points->SetNumberOfTuples(n);
  for (int i = 0; i < n; ++i)
  {
    points->SetTuple3(i, u(rng), u(rng), u(rng));
  }
  return points;
}

// ---------------------------------------------------------------- the textures

TEST(ProceduralTexture, DefaultsAreValidAndEveryPatternEvaluates)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  EXPECT_EQ(texture->GetPattern(), vtkTxkProceduralTexture::MARBLE);
  for (int pattern = 0; pattern <= 4; ++pattern)
  {
    texture->SetPattern(pattern);
    EXPECT_EQ(texture->GetParameterError(), "") << pattern;
    double range[2];
    texture->GetScalarRange(range);
    auto points = RandomPoints(500, 3.0);
    for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
    {
      const double* p = points->GetTuple3(i);
      float rgba[4];
      texture->EvaluateRGBA(p, 0.0, rgba);
      for (float c : rgba)
      {
        ASSERT_GE(c, 0.0f);
        ASSERT_LE(c, 1.0f);
      }
      const double s = texture->EvaluateScalar(p, 0.0);
      ASSERT_GE(s, range[0]);
      ASSERT_LE(s, range[1]);
    }
  }
}

TEST(ProceduralTexture, ParameterErrorsNameTheParameter)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  texture->SetPatternToFBm();
  texture->SetOctaves(0);
  EXPECT_NE(texture->GetParameterError().find("Octaves"), std::string::npos);
  texture->SetOctaves(17);
  EXPECT_NE(texture->GetParameterError().find("Octaves"), std::string::npos);
  texture->SetOctaves(16);
  EXPECT_EQ(texture->GetParameterError(), "");
  texture->SetLacunarity(1.0);
  EXPECT_NE(texture->GetParameterError().find("Lacunarity"), std::string::npos);
  texture->SetLacunarity(2.0);
  texture->SetPattern(9);
  EXPECT_NE(texture->GetParameterError().find("Pattern"), std::string::npos);
  texture->SetPatternToWood();
  texture->SetWoodAxis(0, 0, 0);
  EXPECT_NE(texture->GetParameterError().find("Axis"), std::string::npos);
  texture->SetWoodAxis(0, 1, 0);
  texture->AddColorPoint(0.5, 1.5, 0, 0);
  EXPECT_NE(texture->GetParameterError().find("olour"), std::string::npos);
  texture->RemoveAllColorPoints();
  EXPECT_EQ(texture->GetParameterError(), "");
  const double singular[16] = { 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  texture->SetTextureTransform(singular);
  EXPECT_NE(texture->GetParameterError().find("singular"), std::string::npos);
  // Invalid parameters still evaluate to finite colours (clamped), never NaN.
  texture->SetTextureTransform(static_cast<vtkMatrix4x4*>(nullptr));
  texture->SetOctaves(-5);
  texture->SetFrequency(std::numeric_limits<double>::quiet_NaN());
  const double p[3] = { 0.2, 0.3, 0.4 };
  EXPECT_TRUE(std::isfinite(texture->EvaluateScalar(p, 0.01)));
}

// Points whose squares or products overflow (wood's radius at 1e155, marble's stripe count at
// 1e308) gave NaN.
TEST(ProceduralTexture, FarPointsNeverGiveNaN)
{
  const double largest = std::numeric_limits<double>::max();
  const double points[][3] = { { 1e155, 0, 0 }, { 1e300, 1e300, 1e300 }, { 1e308, 0, 0 },
    { -largest, largest, -largest } };
  for (int pattern = vtkTxkProceduralTexture::NOISE; pattern <= vtkTxkProceduralTexture::MARBLE; ++pattern)
  {
    vtkNew<vtkTxkProceduralTexture> texture;
    texture->SetPattern(pattern);
    for (const auto& p : points)
    {
      for (double footprint : { 0.0, 0.01 })
      {
        EXPECT_TRUE(std::isfinite(texture->EvaluateScalar(p, footprint))) << "pattern " << pattern << " at " << p[0];
        float rgba[4];
        texture->EvaluateRGBA(p, footprint, rgba);
        for (float c : rgba)
        {
          EXPECT_TRUE(c >= 0.0f && c <= 1.0f) << "pattern " << pattern << " at " << p[0];
        }
      }
    }
  }
  // Sampled into an image far from the origin: every sample a number.
  vtkNew<vtkTxkProceduralTexture> wood;
  wood->SetPatternToWood();
  vtkNew<vtkTxkSolidTextureSource> source;
  source->SetTexture(wood);
  source->SetWholeExtent(0, 3, 0, 3, 0, 3);
  source->SetOrigin(1e300, 0.0, 0.0);
  source->SetSpacing(0.1, 0.1, 0.1);
  source->SetOutputMode(vtkTxkSolidTextureSource::SCALAR_FLOAT);
  source->Update();
  vtkDataArray* scalars = source->GetOutput()->GetPointData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  ASSERT_EQ(scalars->GetNumberOfTuples(), 64);
  for (vtkIdType id = 0; id < scalars->GetNumberOfTuples(); ++id)
  {
    EXPECT_TRUE(std::isfinite(scalars->GetComponent(id, 0))) << id;
  }
}

TEST(ProceduralTexture, SeedsAndParametersRebuildTheTexture)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  texture->SetPatternToNoise();
  const double p[3] = { 0.37, 1.21, -0.55 };
  const double seed0 = texture->EvaluateScalar(p, 0.0);
  const vtkMTimeType before = texture->GetMTime();
  texture->SetSeed(1);
  EXPECT_GT(texture->GetMTime(), before);
  const double seed1 = texture->EvaluateScalar(p, 0.0);
  EXPECT_NE(seed0, seed1);
  texture->SetSeed(0);
  EXPECT_EQ(texture->EvaluateScalar(p, 0.0), seed0);
  vtkNew<vtkTxkProceduralTexture> other;
  other->SetPatternToNoise();
  EXPECT_EQ(other->EvaluateScalar(p, 0.0), seed0); // deterministic across instances
}

TEST(ProceduralTexture, TransformMapsDataToTextureSpaceAndScalesFootprints)
{
  vtkNew<vtkTxkProceduralTexture> plain, scaled;
  plain->SetPatternToFBm();
  scaled->SetPatternToFBm();
  scaled->SetTextureTransformToScale(4.0, 1.0, 2.0, 3.0);
  EXPECT_DOUBLE_EQ(scaled->GetFootprintScale(), 4.0);
  auto points = RandomPoints(200, 2.0);
  for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
  {
    const double* p = points->GetTuple3(i);
    const double q[3] = { 4.0 * (p[0] - 1.0), 4.0 * (p[1] - 2.0), 4.0 * (p[2] - 3.0) };
    EXPECT_NEAR(scaled->EvaluateScalar(p, 0.01), plain->EvaluateScalar(q, 0.04), 1e-12);
  }
  // A rotation and anisotropic scale: the footprint scale is the largest stretch.
  vtkNew<vtkMatrix4x4> m;
  m->SetElement(0, 0, 0.0);
  m->SetElement(0, 1, -3.0);
  m->SetElement(1, 0, 0.5);
  m->SetElement(1, 1, 0.0);
  scaled->SetTextureTransform(m);
  EXPECT_NEAR(scaled->GetFootprintScale(), 3.0, 1e-12);
  double elements[16];
  scaled->GetTextureTransform(elements);
  EXPECT_EQ(elements[1], -3.0);
}

TEST(ProceduralTexture, BandLimitFadesDetailAndOffIgnoresTheFootprint)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  texture->SetPatternToFBm();
  texture->SetOctaves(8);
  auto points = RandomPoints(3000, 10.0);
  auto variance = [&](double footprint) {
    double sum = 0.0, sum2 = 0.0;
    for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
    {
      const double v = texture->EvaluateScalar(points->GetTuple3(i), footprint);
      sum += v;
      sum2 += v * v;
    }
    const double n = double(points->GetNumberOfTuples());
    return sum2 / n - (sum / n) * (sum / n);
  };
  const double v0 = variance(0.0), v1 = variance(0.05), v2 = variance(0.5), v3 = variance(5.0);
  EXPECT_GT(v0, v1);
  EXPECT_GT(v1, v2);
  EXPECT_GT(v2, v3);
  EXPECT_EQ(v3, 0.0); // every octave unresolved: the mean, 0
  texture->BandLimitOff();
  EXPECT_NEAR(variance(5.0), v0, 1e-15);
}

TEST(ProceduralTexture, ArrayEvaluationMatchesPointEvaluation)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  texture->SetPatternToWood();
  auto points = RandomPoints(20000, 1.5);
  vtkNew<vtkFloatArray> rgba, scalars;
  vtkNew<vtkDoubleArray> footprints;
  footprints->SetNumberOfTuples(points->GetNumberOfTuples());
  for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
  {
    footprints->SetValue(i, 0.001 * (i % 50));
  }
  ASSERT_TRUE(texture->EvaluateRGBA(points, footprints, rgba));
  ASSERT_TRUE(texture->EvaluateScalar(points, nullptr, scalars));
  ASSERT_EQ(rgba->GetNumberOfTuples(), points->GetNumberOfTuples());
  ASSERT_EQ(rgba->GetNumberOfComponents(), 4);
  for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
  {
    float expected[4];
    texture->EvaluateRGBA(points->GetTuple3(i), 0.001 * (i % 50), expected);
    for (int c = 0; c < 4; ++c)
    {
      ASSERT_EQ(rgba->GetTypedComponent(i, c), expected[c]) << i;
    }
    ASSERT_EQ(scalars->GetValue(i), static_cast<float>(texture->EvaluateScalar(points->GetTuple3(i), 0.0)));
  }
  // One shared footprint.
  vtkNew<vtkDoubleArray> one;
  one->InsertNextValue(0.02);
  ASSERT_TRUE(texture->EvaluateScalar(points, one, scalars));
  EXPECT_EQ(scalars->GetValue(7), static_cast<float>(texture->EvaluateScalar(points->GetTuple3(7), 0.02)));
}

TEST(ProceduralTexture, ArrayEvaluationRejectsBadInputWithOneError)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  auto points = RandomPoints(10, 1.0);
  vtkNew<vtkFloatArray> out;
  auto expectOneError = [&](vtkDataArray* p, vtkDataArray* f, const char* what) {
    TxkMessageCatcher catcher;
    EXPECT_FALSE(texture->EvaluateRGBA(p, f, out)) << what;
    EXPECT_EQ(catcher.Errors().size(), 1u) << what << '\n' << catcher.AllErrors();
    EXPECT_EQ(out->GetNumberOfTuples(), 0) << what;
  };
  expectOneError(nullptr, nullptr, "no points");
  vtkNew<vtkDoubleArray> twoComponents;
  twoComponents->SetNumberOfComponents(2);
  twoComponents->SetNumberOfTuples(3);
  expectOneError(twoComponents, nullptr, "2 components");
  auto withNaN = RandomPoints(10, 1.0);
  withNaN->SetComponent(4, 1, std::numeric_limits<double>::quiet_NaN());
  expectOneError(withNaN, nullptr, "NaN point");
  vtkNew<vtkDoubleArray> wrongCount;
  wrongCount->SetNumberOfTuples(3);
  expectOneError(points, wrongCount, "footprint count");
  vtkNew<vtkDoubleArray> negative;
  negative->InsertNextValue(-1.0);
  expectOneError(points, negative, "negative footprint");
  texture->SetOctaves(40);
  expectOneError(points, nullptr, "octaves out of range");
  // Non-finite single points: transparent black, scalar 0.
  const double nanPoint[3] = { 0.0, std::numeric_limits<double>::infinity(), 0.0 };
  float rgba[4] = { 1, 1, 1, 1 };
  texture->EvaluateRGBA(nanPoint, 0.0, rgba);
  EXPECT_EQ(rgba[0] + rgba[1] + rgba[2] + rgba[3], 0.0f);
  EXPECT_EQ(texture->EvaluateScalar(nanPoint, 0.0), 0.0);
}

TEST(ProceduralTexture, ColorPointsReplaceTheDefaultSpline)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  texture->SetPatternToTurbulence();
  float rgba[4];
  texture->EvaluateColorSpline(1.0, rgba);
  EXPECT_FLOAT_EQ(rgba[0], 1.0f); // grey ramp
  texture->AddColorPoint(0.0, 0.0, 0.0, 1.0);
  texture->AddColorPoint(1.0, 1.0, 0.0, 0.0, 0.5);
  EXPECT_EQ(texture->GetNumberOfColorPoints(), 2);
  texture->EvaluateColorSpline(1.0, rgba);
  EXPECT_FLOAT_EQ(rgba[0], 1.0f);
  EXPECT_FLOAT_EQ(rgba[2], 0.0f);
  EXPECT_FLOAT_EQ(rgba[3], 0.5f);
  const double p[3] = { 0.1, 0.2, 0.3 };
  texture->EvaluateRGBA(p, 0.0, rgba);
  EXPECT_EQ(rgba[1], 0.0f); // no green anywhere on this spline
}

TEST(Hypertexture, PresetsDensitiesAndModulation)
{
  vtkNew<vtkTxkHypertexture> cloud;
  EXPECT_EQ(cloud->GetPreset(), vtkTxkHypertexture::CLOUD);
  EXPECT_EQ(cloud->GetParameterError(), "");
  const double centre[3] = { 0.0, 0.0, 0.0 }, far[3] = { 0.0, 0.0, 5.0 };
  EXPECT_GT(cloud->EvaluateScalar(centre, 0.0), 0.3);
  EXPECT_EQ(cloud->EvaluateScalar(far, 0.0), 0.0);
  float rgba[4];
  cloud->EvaluateRGBA(far, 0.0, rgba);
  EXPECT_EQ(rgba[3], 0.0f); // alpha = density
  cloud->EvaluateRGBA(centre, 0.0, rgba);
  EXPECT_NEAR(rgba[3], cloud->EvaluateScalar(centre, 0.0), 1e-6);

  vtkNew<vtkTxkHypertexture> fire;
  fire->SetPresetToFire();
  fire->EvaluateRGBA(centre, 0.0, rgba);
  EXPECT_GT(rgba[0], rgba[2]); // hot colours: more red than blue
  vtkNew<vtkTxkHypertexture> fog;
  fog->SetPresetToFog();
  EXPECT_GT(fog->EvaluateScalar(far, 0.0) + fog->EvaluateScalar(centre, 0.0), 0.0); // fills space
  EXPECT_EQ(fog->ModulateDensity(centre, std::numeric_limits<double>::quiet_NaN(), 0.0),
    fog->ModulateDensity(centre, 0.0, 0.0));
  EXPECT_GE(fog->ModulateDensity(centre, 0.9, 0.0), fog->ModulateDensity(centre, 0.1, 0.0));

  fire->SetDensityBias(0.0);
  EXPECT_NE(fire->GetParameterError().find("DensityBias"), std::string::npos);
  // A NaN DensityGain is reported, and clamped: the densities stay numbers.
  cloud->SetDensityGain(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(cloud->GetParameterError().find("DensityGain"), std::string::npos);
  const double inside[3] = { 0.1, 0.2, 0.3 };
  EXPECT_TRUE(std::isfinite(cloud->EvaluateScalar(inside, 0.0)));
  cloud->EvaluateRGBA(inside, 0.0, rgba);
  for (float c : rgba)
  {
    EXPECT_TRUE(std::isfinite(c));
  }
  TxkMessageCatcher catcher;
  fire->SetPreset(7);
  EXPECT_EQ(catcher.Errors().size(), 1u);
  EXPECT_EQ(fire->GetPreset(), vtkTxkHypertexture::FIRE);
}

// ---------------------------------------------------------------- sampling into an image

TEST(SolidTextureSource, SamplesTheTextureAtTheVoxels)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  vtkNew<vtkTxkSolidTextureSource> source;
  source->SetTexture(texture);
  source->SetWholeExtent(0, 9, 0, 7, 0, 5);
  source->SetOrigin(-1.0, 0.5, 2.0);
  source->SetSpacing(0.1, 0.2, 0.05);
  source->Update();
  vtkImageData* image = source->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0] * dims[1] * dims[2], 10 * 8 * 6);
  EXPECT_EQ(source->GetNumberOfEvaluatedSamples(), 480);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  EXPECT_STREQ(scalars->GetName(), "SolidTexture");
  EXPECT_EQ(scalars->GetDataType(), VTK_UNSIGNED_CHAR);
  ASSERT_EQ(scalars->GetNumberOfComponents(), 4);
  for (vtkIdType id : { 0, 17, 233, 479 })
  {
    double p[3];
    image->GetPoint(id, p);
    float rgba[4];
    texture->EvaluateRGBA(p, 0.2, rgba); // footprint: the largest spacing
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(scalars->GetComponent(id, c), 255.0 * EncodeSRGB(rgba[c]), 0.51) << id;
    }
    EXPECT_NEAR(scalars->GetComponent(id, 3), 255.0 * rgba[3], 0.51);
  }
}

TEST(SolidTextureSource, ComputesOnlyTheRequestedExtent)
{
  vtkNew<vtkTxkHypertexture> texture;
  vtkNew<vtkTxkSolidTextureSource> source;
  source->SetTexture(texture);
  source->SetWholeExtent(0, 31, 0, 31, 0, 31);
  source->SetOutputModeToScalarFloat();
  source->UpdateInformation();
  const int sub[6] = { 4, 11, 0, 31, 20, 20 };
  source->UpdateExtent(sub);
  vtkImageData* image = source->GetOutput();
  EXPECT_EQ(source->GetNumberOfEvaluatedSamples(), 8 * 32 * 1);
  int extent[6];
  image->GetExtent(extent);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_EQ(extent[k], sub[k]);
  }
  // The values are those of the full volume at the same voxels (same footprint: a slice of a
  // volume is filtered like the volume).
  const int voxel[3] = { 6, 13, 20 };
  const double p[3] = { voxel[0] / 63.0, voxel[1] / 63.0, voxel[2] / 63.0 };
  const float value = image->GetScalarComponentAsFloat(voxel[0], voxel[1], voxel[2], 0);
  EXPECT_FLOAT_EQ(value, static_cast<float>(texture->EvaluateScalar(p, 1.0 / 63)));
}

TEST(SolidTextureSource, TwoDimensionalImageUsesThePlaneSpacing)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  texture->SetPatternToFBm();
  vtkNew<vtkTxkSolidTextureSource> source;
  source->SetTexture(texture);
  source->SetWholeExtent(0, 15, 0, 15, 0, 0);
  source->SetSpacing(0.25, 0.25, 100.0); // the z spacing of a single slice does not count
  source->SetOutputModeToRGBALinearFloat();
  source->Update();
  vtkImageData* image = source->GetOutput();
  EXPECT_EQ(image->GetNumberOfPoints(), 256);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetDataType(), VTK_FLOAT);
  double p[3];
  image->GetPoint(37, p);
  float rgba[4];
  texture->EvaluateRGBA(p, 0.25, rgba);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(37, 0), rgba[0]);
}

TEST(SolidTextureSource, BadInputGivesOneErrorAndAnEmptyImage)
{
  auto run = [](vtkTxkSolidTextureSource* source, const char* what) {
    TxkMessageCatcher catcher;
    source->Update();
    EXPECT_EQ(catcher.Errors().size(), 1u) << what << '\n' << catcher.AllErrors();
    EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 0) << what;
    EXPECT_EQ(source->GetNumberOfEvaluatedSamples(), 0) << what;
  };
  {
    vtkNew<vtkTxkSolidTextureSource> source;
    run(source, "no texture");
  }
  vtkNew<vtkTxkProceduralTexture> texture;
  {
    vtkNew<vtkTxkSolidTextureSource> source;
    source->SetTexture(texture);
    source->SetWholeExtent(0, 9, 5, 4, 0, 0);
    run(source, "empty extent");
  }
  {
    vtkNew<vtkTxkSolidTextureSource> source;
    source->SetTexture(texture);
    source->SetSpacing(0.1, 0.0, 0.1);
    run(source, "zero spacing");
  }
  {
    vtkNew<vtkTxkSolidTextureSource> source;
    source->SetTexture(texture);
    source->SetWholeExtent(0, 3, 0, 3, 0, 3);
    source->Update();
    EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 64);
    texture->SetOctaves(0); // the texture's MTime re-executes the source
    run(source, "octaves 0");
    texture->SetOctaves(5);
    source->Update();
    EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 64); // recovers
  }
}

// ---------------------------------------------------------------- colouring meshes

vtkSmartPointer<vtkPolyData> Triangle(double scale)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(3 * scale, 0, 0);
  points->InsertNextPoint(0, 4 * scale, 0);
  points->InsertNextPoint(9, 9, 9); // on no cell
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, ids);
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

TEST(ApplySolidTexture, FootprintIsTheMeanAdjacentEdgeLength)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  texture->SetPatternToFBm();
  texture->SetOctaves(10);
  vtkNew<vtkTxkApplySolidTexture> apply;
  apply->SetTexture(texture);
  apply->SetInputData(Triangle(0.01));
  apply->SetOutputEncoding(vtkTxkApplySolidTexture::LINEAR_FLOAT);
  apply->ComputeScalarOn();
  apply->Update();
  vtkDataSet* output = apply->GetOutput();
  vtkDataArray* scalar = output->GetPointData()->GetArray("SolidTextureScalar");
  ASSERT_NE(scalar, nullptr);
  ASSERT_NE(output->GetPointData()->GetScalars(), nullptr);
  EXPECT_STREQ(output->GetPointData()->GetScalars()->GetName(), "SolidTextureColor");
  // Edges 0.03, 0.04, 0.05: point 0 touches 0.03 and 0.04, point 1 0.03 and 0.05, point 2 0.04
  // and 0.05; point 3 is on no edge and gets the mean edge length 0.04.
  const double expected[4] = { 0.035, 0.04, 0.045, 0.04 };
  for (vtkIdType id = 0; id < 4; ++id)
  {
    EXPECT_FLOAT_EQ(scalar->GetComponent(id, 0),
      static_cast<float>(texture->EvaluateScalar(output->GetPoint(id), expected[id])))
      << id;
  }
}

// Output names of input arrays replace those arrays, without their roles (with the name of the
// input's normals, the colours took the place of the normals and the scalar was added twice).
TEST(ApplySolidTexture, OutputsNamedAsInputArraysReplaceThemWithoutTheirRoles)
{
  auto mesh = Triangle(1.0);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(4);
  normals->FillValue(0.5f);
  mesh->GetPointData()->SetNormals(normals);
  vtkNew<vtkFloatArray> scalarNamed;
  scalarNamed->SetName("SolidTextureScalar");
  scalarNamed->SetNumberOfTuples(4);
  mesh->GetPointData()->AddArray(scalarNamed);
  vtkNew<vtkTxkProceduralTexture> texture;
  vtkNew<vtkTxkApplySolidTexture> apply;
  apply->SetTexture(texture);
  apply->SetInputData(mesh);
  apply->SetOutputArrayName("Normals");
  apply->ComputeScalarOn();
  apply->Update();
  vtkPointData* out = apply->GetOutput()->GetPointData();
  EXPECT_EQ(out->GetNormals(), nullptr);
  ASSERT_NE(out->GetScalars(), nullptr);
  EXPECT_STREQ(out->GetScalars()->GetName(), "Normals");
  EXPECT_EQ(out->GetScalars()->GetNumberOfComponents(), 4);
  EXPECT_EQ(out->GetNumberOfArrays(), 2);
  int scalarArrays = 0;
  for (int a = 0; a < out->GetNumberOfArrays(); ++a)
  {
    scalarArrays += std::string(out->GetArrayName(a)) == "SolidTextureScalar" ? 1 : 0;
  }
  EXPECT_EQ(scalarArrays, 1);
}

TEST(ApplySolidTexture, ObjectCoordinatesKeepTheMaterialOnAMovedObject)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  vtkNew<vtkPolyData> moved;
  moved->DeepCopy(sphere->GetOutput());
  vtkNew<vtkFloatArray> object;
  object->DeepCopy(moved->GetPoints()->GetData());
  object->SetName("ObjectCoordinates");
  moved->GetPointData()->AddArray(object);
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    moved->GetPoints()->SetPoint(i, p[0] + 10.0, p[1], p[2]);
  }
  vtkNew<vtkTxkProceduralTexture> texture;
  vtkNew<vtkTxkApplySolidTexture> atRest, atObject;
  atRest->SetTexture(texture);
  atRest->SetInputConnection(sphere->GetOutputPort());
  atRest->Update();
  atObject->SetTexture(texture);
  atObject->SetInputData(moved);
  atObject->SetObjectCoordinatesArrayName("ObjectCoordinates");
  atObject->Update();
  vtkDataArray* a = atRest->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = atObject->GetOutput()->GetPointData()->GetScalars();
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  EXPECT_EQ(a->GetDataType(), VTK_UNSIGNED_CHAR);
  int different = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      different += std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)) > 1.0; // float rounding of the copy
    }
  }
  EXPECT_EQ(different, 0);
  // Cells: one colour per cell.
  atRest->SetOutputAssociation(vtkTxkApplySolidTexture::CELLS);
  atRest->Update();
  ASSERT_NE(atRest->GetOutput()->GetCellData()->GetScalars(), nullptr);
  EXPECT_EQ(atRest->GetOutput()->GetCellData()->GetScalars()->GetNumberOfTuples(),
    sphere->GetOutput()->GetNumberOfCells());
}

TEST(ApplySolidTexture, BadInputGivesOneErrorAndAnEmptyOutput)
{
  vtkNew<vtkTxkProceduralTexture> texture;
  auto run = [&](vtkDataSet* input, const std::function<void(vtkTxkApplySolidTexture*)>& setup,
               const char* what) {
    vtkNew<vtkTxkApplySolidTexture> apply;
    apply->SetTexture(texture);
    apply->SetInputData(input);
    setup(apply);
    TxkMessageCatcher catcher;
    apply->Update();
    EXPECT_EQ(catcher.Errors().size(), 1u) << what << '\n' << catcher.AllErrors();
    EXPECT_EQ(apply->GetOutput()->GetNumberOfPoints(), 0) << what;
  };
  auto mesh = Triangle(1.0);
  run(mesh, [](vtkTxkApplySolidTexture* a) { a->SetTexture(nullptr); }, "no texture");
  vtkNew<vtkPolyData> empty;
  run(empty, [](vtkTxkApplySolidTexture*) {}, "empty input");
  auto withNaN = Triangle(1.0);
  withNaN->GetPoints()->SetPoint(1, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  run(withNaN, [](vtkTxkApplySolidTexture*) {}, "NaN point");
  auto longCellArray = Triangle(1.0);
  txktest::AddArrayOfLength(longCellArray->GetCellData(), "Long", 2);
  run(longCellArray, [](vtkTxkApplySolidTexture*) {}, "cell array of 2 tuples for 1 cell");
  run(mesh, [](vtkTxkApplySolidTexture* a) { a->SetObjectCoordinatesArrayName("Missing"); }, "missing array");
  run(mesh,
    [](vtkTxkApplySolidTexture* a) {
      a->SetFootprintModeToGlobal();
      a->SetSampleSpacing(-1.0);
    },
    "negative spacing");
  run(mesh, [&](vtkTxkApplySolidTexture*) { texture->SetGain(0.0); }, "gain 0");
}

} // namespace
