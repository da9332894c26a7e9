// vtkTxkImageSolidTexture: a 3D image as a solid texture (issue 6), its use by the carving and
// apply filters, and the acquisition of a procedural texture into an OpenVDB grid.
#include "TxkMessageCatcher.h"

#include "vtkTxkApplySolidTexture.h"
#include "vtkTxkCarveVolume.h"
#include "vtkTxkHypertexture.h"
#include "vtkTxkImageSolidTexture.h"
#include "vtkTxkOpenVDBReader.h"
#include "vtkTxkOpenVDBWriter.h"
#include "vtkTxkProceduralTexture.h"
#include "vtkTxkSolidTextureSource.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageInterpolator.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

namespace
{

// A float image of n[0] x n[1] x n[2] random values in [0, 1), away from the origin, anisotropic.
vtkSmartPointer<vtkImageData> RandomImage(int nx, int ny, int nz, int components = 1,
  unsigned seed = 7)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetOrigin(10.0, -3.0, 2.0);
  image->SetSpacing(0.5, 0.25, 1.0);
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  values->SetNumberOfComponents(components);
  values->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny * nz);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
  {
    values->SetValue(i, u(rng));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

double SRGBDecode(double e)
{
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

} // namespace

TEST(ImageSolidTexture, FootprintZeroIsTrilinearOfTheImage)
{
  auto image = RandomImage(5, 6, 7);
  vtkNew<vtkTxkImageSolidTexture> texture;
  texture->SetImage(image);
  texture->SetWrap(vtkTxkImageSolidTexture::CLAMP);
  ASSERT_EQ(texture->GetParameterError(), "");
  EXPECT_EQ(texture->GetNumberOfChannels(), 1);

  vtkNew<vtkImageInterpolator> reference;
  reference->SetInterpolationModeToLinear();
  reference->SetBorderModeToClamp();
  reference->Initialize(image);

  std::mt19937 rng(3);
  // Inside the bounds (vtkImageInterpolator gives its OutValue outside them).
  std::uniform_real_distribution<double> x(10.0, 12.0), y(-3.0, -1.75), z(2.0, 8.0);
  double maxError = 0.0;
  for (int n = 0; n < 2000; ++n)
  {
    const double p[3] = { x(rng), y(rng), z(rng) };
    double expected = 0.0;
    reference->Interpolate(p, &expected);
    maxError = std::max(maxError, std::fabs(texture->EvaluateScalar(p, 0.0) - expected));
  }
  EXPECT_LT(maxError, 1e-5);
  // Outside, CLAMP repeats the face: beyond the corner voxel (4, 5, 6) is its value.
  vtkDataArray* values = image->GetPointData()->GetScalars();
  const double beyond[3] = { 14.0, 0.0, 20.0 };
  EXPECT_NEAR(texture->EvaluateScalar(beyond, 0.0), values->GetComponent(4 + 5 * (5 + 6 * 6), 0), 1e-6);
  // MIP_TRILINEAR (the default) at footprint 0 is level 0, i.e. the same trilinear value.
  EXPECT_EQ(texture->GetFilter(), vtkTxkImageSolidTexture::MIP_TRILINEAR);

  // At a voxel centre the value itself; its grey colour is the value mapped by the image's range.
  double range[2];
  texture->GetScalarRange(range);
  double imageRange[2];
  image->GetPointData()->GetScalars()->GetRange(imageRange, 0);
  texture->GetScalarRange(range);
  EXPECT_DOUBLE_EQ(range[0], imageRange[0]);
  EXPECT_DOUBLE_EQ(range[1], imageRange[1]);
  const int ijk[3] = { 2, 3, 4 };
  double p[3];
  image->GetPoint(image->ComputePointId(const_cast<int*>(ijk)), p);
  const double v = image->GetPointData()->GetScalars()->GetComponent(
    image->ComputePointId(const_cast<int*>(ijk)), 0);
  EXPECT_NEAR(texture->EvaluateScalar(p, 0.0), v, 1e-6);
  float rgba[4];
  texture->EvaluateRGBA(p, 0.0, rgba);
  const double t = (v - range[0]) / (range[1] - range[0]);
  EXPECT_NEAR(rgba[0], t, 1e-5);
  EXPECT_NEAR(rgba[2], t, 1e-5);
  EXPECT_FLOAT_EQ(rgba[3], 1.0f);

  // The texture transform maps data points into the image's space first.
  texture->SetTextureTransformToScale(2.0, 0.0, 0.0, 0.0); // texture = 2 * data
  const double half[3] = { p[0] / 2, p[1] / 2, p[2] / 2 };
  EXPECT_NEAR(texture->EvaluateScalar(half, 0.0), v, 1e-6);
}

TEST(ImageSolidTexture, RepeatTilesSpace)
{
  auto image = RandomImage(4, 5, 3);
  vtkNew<vtkTxkImageSolidTexture> texture; // REPEAT is the default
  texture->SetImage(image);
  EXPECT_EQ(texture->GetWrapX(), vtkTxkImageSolidTexture::REPEAT);
  ASSERT_EQ(texture->GetParameterError(), "");
  const double period[3] = { 4 * 0.5, 5 * 0.25, 3 * 1.0 };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double maxError = 0.0, maxFiltered = 0.0, spread = 0.0;
  for (int n = 0; n < 500; ++n)
  {
    const double p[3] = { 10 + 2 * u(rng), -3 + 1.25 * u(rng), 2 + 3 * u(rng) };
    const int shift[3] = { static_cast<int>(u(rng) * 7) - 3, -5, 40000 }; // far copies too
    const double q[3] = { p[0] + shift[0] * period[0], p[1] + shift[1] * period[1],
      p[2] + shift[2] * period[2] };
    const double a = texture->EvaluateScalar(p, 0.0);
    maxError = std::max(maxError, std::fabs(a - texture->EvaluateScalar(q, 0.0)));
    maxFiltered =
      std::max(maxFiltered, std::fabs(texture->EvaluateScalar(p, 0.6) - texture->EvaluateScalar(q, 0.6)));
    spread = std::max(spread, std::fabs(a - 0.5));
  }
  // 40000 periods away (z = 120002): the index loses ~1e-11 of a voxel, far below float.
  EXPECT_LT(maxError, 1e-4);
  EXPECT_LT(maxFiltered, 1e-4);
  EXPECT_GT(spread, 0.2); // the values do vary: the comparison is not trivially true

  // Across the seam the lookup blends the last and the first voxel (no clamp at the tile edge).
  const double seam[3] = { 10.0 + 3.5 * 0.5, -3.0, 2.0 }; // halfway between i = 3 and i = 4 == 0
  vtkDataArray* s = image->GetPointData()->GetScalars();
  const double expected = 0.5 * (s->GetComponent(3, 0) + s->GetComponent(0, 0));
  EXPECT_NEAR(texture->EvaluateScalar(seam, 0.0), expected, 1e-6);
}

TEST(ImageSolidTexture, LargeFootprintGivesTheMean)
{
  auto image = RandomImage(8, 8, 8, 1, 11);
  image->SetSpacing(0.5, 0.5, 0.5);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  double mean = 0.0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    mean += s->GetComponent(i, 0) / s->GetNumberOfTuples();
  }
  vtkNew<vtkTxkImageSolidTexture> texture;
  texture->SetImage(image);
  ASSERT_EQ(texture->GetParameterError(), "");
  const double p[3] = { 11.3, -1.1, 3.7 };
  // Footprint of the whole tile (8 voxels * 0.5) and beyond: the coarsest level, 1 voxel = mean.
  EXPECT_NEAR(texture->EvaluateScalar(p, 4.0), mean, 1e-5);
  EXPECT_NEAR(texture->EvaluateScalar(p, 1e6), mean, 1e-5);
  // A footprint of 2 voxels averages 2^3 voxels: the variance falls well below the image's 1/12.
  double variance0 = 0.0, variance2 = 0.0;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  for (int n = 0; n < 400; ++n)
  {
    const double q[3] = { 10 + u(rng), -3 + u(rng), 2 + u(rng) };
    variance0 += std::pow(texture->EvaluateScalar(q, 0.0) - mean, 2) / 400;
    variance2 += std::pow(texture->EvaluateScalar(q, 1.0) - mean, 2) / 400;
  }
  EXPECT_LT(variance2, 0.4 * variance0);
  // Lazy: at footprint 0 nothing was built beyond level 0 ... then levels only on demand.
  vtkNew<vtkTxkImageSolidTexture> lazy;
  lazy->SetImage(image);
  ASSERT_EQ(lazy->GetParameterError(), "");
  lazy->EvaluateScalar(p, 0.0);
  EXPECT_EQ(lazy->GetPyramidBuiltBytes(), 0u);
  lazy->EvaluateScalar(p, 1.0);
  EXPECT_GT(lazy->GetPyramidBuiltBytes(), 0u);
}

TEST(ImageSolidTexture, ColourImagesAreNormalisedAndDecoded)
{
  // An unsigned char RGB image (what vtkTxkSolidTextureSource writes by default: sRGB).
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(2, 2, 2);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(8);
  for (vtkIdType i = 0; i < 8; ++i)
  {
    rgb->SetTypedTuple(i, std::array<unsigned char, 3>{ static_cast<unsigned char>(30 * i),
                             static_cast<unsigned char>(255 - 20 * i), 128 }.data());
  }
  image->GetPointData()->SetScalars(rgb);
  vtkNew<vtkTxkImageSolidTexture> texture;
  texture->SetImage(image);
  texture->SetWrap(vtkTxkImageSolidTexture::CLAMP);
  ASSERT_EQ(texture->GetParameterError(), "");
  EXPECT_EQ(texture->GetNumberOfChannels(), 3);
  const double p[3] = { 1.0, 0.0, 1.0 }; // point 5
  float rgba[4];
  texture->EvaluateRGBA(p, 0.0, rgba);
  EXPECT_NEAR(rgba[0], SRGBDecode(150 / 255.0), 1e-5);
  EXPECT_NEAR(rgba[1], SRGBDecode(155 / 255.0), 1e-5);
  EXPECT_NEAR(rgba[2], SRGBDecode(128 / 255.0), 1e-5);
  EXPECT_FLOAT_EQ(rgba[3], 1.0f);
  EXPECT_NEAR(texture->EvaluateScalar(p, 0.0),
    0.2126 * rgba[0] + 0.7152 * rgba[1] + 0.0722 * rgba[2], 1e-6);
  // Filtering happens in linear light: halfway between points 4 and 5 is the mean of the decoded.
  const double mid[3] = { 0.5, 0.0, 1.0 };
  texture->EvaluateRGBA(mid, 0.0, rgba);
  EXPECT_NEAR(rgba[0], 0.5 * (SRGBDecode(120 / 255.0) + SRGBDecode(150 / 255.0)), 1e-5);
  texture->SetColorEncoding(vtkTxkImageSolidTexture::LINEAR);
  texture->EvaluateRGBA(p, 0.0, rgba);
  EXPECT_NEAR(rgba[0], 150 / 255.0, 1e-5);

  // 1 component through a colour ramp over ValueRange.
  auto scalar = RandomImage(3, 3, 3);
  vtkNew<vtkTxkImageSolidTexture> ramp;
  ramp->SetImage(scalar);
  ramp->SetValueRange(0.0, 2.0);
  ramp->AddColorPoint(0.0, 1.0, 0.0, 0.0, 1.0);
  ramp->AddColorPoint(1.0, 0.0, 0.0, 1.0, 0.5);
  ASSERT_EQ(ramp->GetParameterError(), "");
  double q[3];
  scalar->GetPoint(13, q);
  const double v = scalar->GetPointData()->GetScalars()->GetComponent(13, 0);
  ramp->EvaluateRGBA(q, 0.0, rgba);
  EXPECT_NEAR(rgba[0], 1.0 - v / 2.0, 1e-5);
  EXPECT_NEAR(rgba[2], v / 2.0, 1e-5);
  EXPECT_NEAR(rgba[3], 1.0 - 0.5 * v / 2.0, 1e-5);
}

TEST(ImageSolidTexture, ConcurrentArrayEvaluationMatchesPointEvaluation)
{
  auto image = RandomImage(16, 16, 16, 4, 9);
  vtkNew<vtkTxkImageSolidTexture> texture;
  texture->SetImage(image);
  ASSERT_EQ(texture->GetParameterError(), "");
  vtkNew<vtkDoubleArray> points;
  points->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> footprints;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-20.0, 20.0), f(0.0, 3.0);
  const int n = 20000;
  for (int i = 0; i < n; ++i)
  {
    points->InsertNextTuple3(u(rng), u(rng), u(rng));
    footprints->InsertNextValue(f(rng));
  }
  vtkNew<vtkFloatArray> rgba;
  ASSERT_TRUE(texture->EvaluateRGBA(points, footprints, rgba)); // vtkSMPTools inside
  ASSERT_EQ(rgba->GetNumberOfTuples(), n);
  double maxError = 0.0;
  for (int i = 0; i < n; ++i)
  {
    float expected[4];
    texture->EvaluateRGBA(points->GetTuple3(i), footprints->GetValue(i), expected);
    for (int c = 0; c < 4; ++c)
    {
      maxError = std::max(maxError, std::fabs(double(expected[c]) - rgba->GetComponent(i, c)));
    }
  }
  EXPECT_EQ(maxError, 0.0);
}

TEST(ImageSolidTexture, ImageChangesAndImageSourceAreFollowed)
{
  auto image = RandomImage(3, 3, 3);
  vtkNew<vtkTxkImageSolidTexture> texture;
  texture->SetImage(image);
  double p[3];
  image->GetPoint(4, p);
  ASSERT_EQ(texture->GetParameterError(), "");
  const vtkMTimeType before = texture->GetMTime();
  image->GetPointData()->GetScalars()->SetComponent(4, 0, 42.0);
  image->GetPointData()->GetScalars()->Modified();
  image->Modified();
  EXPECT_GT(texture->GetMTime(), before); // consumers re-execute
  ASSERT_EQ(texture->GetParameterError(), ""); // ... and refresh the cached volume here
  EXPECT_NEAR(texture->EvaluateScalar(p, 0.0), 42.0, 1e-6);

  vtkNew<vtkTxkProceduralTexture> noise;
  vtkNew<vtkTxkSolidTextureSource> source;
  source->SetTexture(noise);
  source->SetWholeExtent(0, 7, 0, 7, 0, 7);
  source->SetSpacing(1.0, 1.0, 1.0);
  source->SetOutputMode(vtkTxkSolidTextureSource::SCALAR_FLOAT);
  vtkNew<vtkTxkImageSolidTexture> fromSource;
  fromSource->SetImageSource(source);
  ASSERT_EQ(fromSource->GetParameterError(), "");
  const double q[3] = { 3.0, 4.0, 5.0 };
  EXPECT_NEAR(fromSource->EvaluateScalar(q, 0.0), noise->EvaluateScalar(q, 1.0), 1e-6);
  const double r[3] = { 3.0, 4.5, 5.0 }; // halfway between two samples
  const double r0[3] = { 3.0, 4.0, 5.0 }, r1[3] = { 3.0, 5.0, 5.0 };
  EXPECT_NEAR(fromSource->EvaluateScalar(r, 0.0),
    0.5 * (noise->EvaluateScalar(r0, 1.0) + noise->EvaluateScalar(r1, 1.0)), 1e-6);
  // The source's change reaches the texture through GetParameterError.
  source->SetOrigin(0.25, 0.0, 0.0);
  ASSERT_EQ(fromSource->GetParameterError(), "");
  const double s0[3] = { 3.25, 4.0, 5.0 };
  EXPECT_NEAR(fromSource->EvaluateScalar(s0, 0.0), noise->EvaluateScalar(s0, 1.0), 1e-6);
}

TEST(ImageSolidTexture, BadImagesGiveOneErrorInTheConsumers)
{
  auto nan = RandomImage(3, 3, 3);
  nan->GetPointData()->GetScalars()->SetComponent(5, 0, std::numeric_limits<double>::quiet_NaN());
  auto five = RandomImage(3, 3, 3, 5);
  auto two = RandomImage(3, 3, 3, 2);
  vtkNew<vtkImageData> empty;
  auto noScalars = vtkSmartPointer<vtkImageData>::New();
  noScalars->SetDimensions(3, 3, 3);
  auto zeroSpacing = RandomImage(3, 3, 3);
  zeroSpacing->SetSpacing(0.0, 1.0, 1.0);
  struct Case
  {
    vtkImageData* Image;
    const char* What;
  };
  const Case cases[] = { { nullptr, "no image" }, { empty, "empty image" },
    { noScalars, "no scalars" }, { five, "5 components" }, { two, "2 components" },
    { nan, "NaN value" }, { zeroSpacing, "zero spacing" } };

  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  auto ball = RandomImage(6, 6, 6);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 1.0);
  opacity->AddPoint(1.0, 1.0);
  for (const Case& c : cases)
  {
    vtkNew<vtkTxkImageSolidTexture> texture;
    texture->SetImage(c.Image);
    EXPECT_NE(texture->GetParameterError(), "") << c.What;
    double range[2];
    texture->GetScalarRange(range);
    EXPECT_EQ(range[0], 0.0);
    const double p[3] = { 0.1, 0.2, 0.3 };
    float rgba[4] = { 1, 1, 1, 1 };
    texture->EvaluateRGBA(p, 0.5, rgba); // no crash, no NaN: transparent black
    EXPECT_EQ(rgba[3], 0.0f) << c.What;
    EXPECT_EQ(texture->EvaluateScalar(p, 0.5), 0.0) << c.What;

    vtkNew<vtkTxkApplySolidTexture> apply;
    apply->SetInputData(sphere->GetOutput());
    apply->SetTexture(texture);
    {
      TxkMessageCatcher catcher;
      apply->Update();
      EXPECT_EQ(catcher.Errors().size(), 1u) << c.What << '\n' << catcher.AllErrors();
      EXPECT_EQ(apply->GetOutput()->GetNumberOfPoints(), 0) << c.What;
    }
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(ball);
    carve->SetOpacityFunction(opacity);
    carve->SetSolidTexture(texture);
    {
      TxkMessageCatcher catcher;
      carve->Update();
      EXPECT_EQ(catcher.Errors().size(), 1u) << c.What << '\n' << catcher.AllErrors();
      EXPECT_EQ(carve->GetOutput()->GetNumberOfPoints(), 0) << c.What;
    }
  }
}

// Carving with the wood acquired into a fine image looks like carving with the procedural wood.
TEST(ImageSolidTexture, CarvingWithAnAcquiredWoodMatchesTheProceduralWood)
{
  // The density: a ball of radius 4.5 in a 20^3 volume of spacing 0.5 away from the origin.
  const int n = 20;
  auto ball = vtkSmartPointer<vtkImageData>::New();
  ball->SetDimensions(n, n, n);
  ball->SetSpacing(0.5, 0.5, 0.5);
  ball->SetOrigin(10.0, -3.0, 2.0);
  vtkNew<vtkFloatArray> density;
  density->SetNumberOfTuples(n * n * n);
  const double c = (n - 1) / 2.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        density->SetValue(i + n * (j + n * k), r <= 9.0 ? 1.0f : 0.0f);
      }
  ball->GetPointData()->SetScalars(density);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.499, 0.0);
  opacity->AddPoint(0.5, 1.0);
  opacity->AddPoint(1.0, 1.0);

  vtkNew<vtkTxkProceduralTexture> wood;
  wood->SetPatternToWood();
  // RingSpacing 0.1 texture units = 2 data units = 4 carving voxels: rings survive the band limit.
  wood->SetTextureTransformToScale(1.0 / 20.0, 14.75, 1.75, 6.75);

  // Acquire it at a quarter of the carving spacing over the ball's bounds (+1 fine voxel).
  const double h = 0.125;
  vtkNew<vtkTxkSolidTextureSource> acquire;
  acquire->SetTexture(wood);
  acquire->SetOrigin(10.0 - h, -3.0 - h, 2.0 - h);
  acquire->SetSpacing(h, h, h);
  const int m = static_cast<int>(std::lround(9.5 / h)) + 2;
  acquire->SetWholeExtent(0, m, 0, m, 0, m);
  acquire->SetOutputMode(vtkTxkSolidTextureSource::RGBA_LINEAR_FLOAT);
  acquire->Update();
  vtkNew<vtkTxkImageSolidTexture> image;
  image->SetImage(acquire->GetOutput());
  image->SetWrap(vtkTxkImageSolidTexture::CLAMP);
  ASSERT_EQ(image->GetParameterError(), "");

  auto carveWith = [&](vtkTxkSolidTexture* texture) {
    auto carve = vtkSmartPointer<vtkTxkCarveVolume>::New();
    carve->SetInputData(ball);
    carve->SetOpacityFunction(opacity);
    carve->SetSolidTexture(texture);
    carve->Update();
    return carve;
  };
  auto direct = carveWith(wood);
  auto acquired = carveWith(image);
  vtkDataArray* a = direct->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = acquired->GetOutput()->GetPointData()->GetScalars();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  double sum = 0.0, maxDiff = 0.0, contrast = 0.0;
  int visible = 0;
  double lo = 255, hi = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    if (a->GetComponent(i, 3) == 0)
    {
      continue;
    }
    ++visible;
    EXPECT_EQ(a->GetComponent(i, 3), b->GetComponent(i, 3));
    for (int ch = 0; ch < 3; ++ch)
    {
      const double d = std::fabs(a->GetComponent(i, ch) - b->GetComponent(i, ch));
      sum += d;
      maxDiff = std::max(maxDiff, d);
    }
    const double grey = (a->GetComponent(i, 0) + a->GetComponent(i, 1) + a->GetComponent(i, 2)) / 3;
    lo = std::min(lo, grey);
    hi = std::max(hi, grey);
  }
  contrast = hi - lo;
  // Between the acquisition's samples (half a fine voxel off on every axis) and at its footprint,
  // the image is the trilinear reconstruction of the wood: only the interpolation error is left.
  double interpolationMax = 0.0, interpolationSum = 0.0;
  int count = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); i += 5)
  {
    if (a->GetComponent(i, 3) == 0)
    {
      continue;
    }
    double p[3];
    ball->GetPoint(i, p);
    for (double& x : p)
    {
      x += 0.5 * h;
    }
    float x[4], y[4];
    wood->EvaluateRGBA(p, h, x);
    image->EvaluateRGBA(p, 0.0, y);
    for (int ch = 0; ch < 3; ++ch)
    {
      const double d = 255 * std::fabs(x[ch] - y[ch]);
      interpolationSum += d;
      interpolationMax = std::max(interpolationMax, d);
      ++count;
    }
  }
  std::printf("wood between samples (linear x255): mean |diff| %.3f, max %.2f over %d values\n",
    interpolationSum / count, interpolationMax, count);
  // The wood at footprint h keeps detail down to ~2h (the acquisition's Nyquist limit), which
  // trilinear reconstruction misses by up to a few per cent (measured: mean 1.5, max 11.9 of 255).
  EXPECT_LT(interpolationSum / count, 2.0);
  EXPECT_LT(interpolationMax, 16.0);
  const double meanDiff = sum / (3.0 * visible);
  std::printf("wood carve: %d visible voxels, grey range %g..%g, mean |diff| %.3f, max %.0f (of 255)\n",
    visible, lo, hi, meanDiff, maxDiff);
  EXPECT_GT(visible, 2000);
  EXPECT_GT(contrast, 40.0); // the rings are visible, so a match is not trivial
  // Carving filters both at the carving footprint (0.5 = 4 fine voxels). The procedural wood fades
  // its rings analytically; the image's 2x2x2 box mip pyramid at lod 2 blurs more (measured: mean
  // 11.0, max 43 sRGB levels; with LodBias -1, about half the mean difference). The bound is the
  // filter-shape difference, not an interpolation error (see the check above).
  EXPECT_LT(meanDiff, 14.0);
  EXPECT_LT(maxDiff, 56.0);
  image->SetLodBias(-1.0);
  auto sharper = carveWith(image);
  vtkDataArray* c2 = sharper->GetOutput()->GetPointData()->GetScalars();
  double sharperSum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int ch = 0; ch < 3 && a->GetComponent(i, 3) != 0; ++ch)
    {
      sharperSum += std::fabs(a->GetComponent(i, ch) - c2->GetComponent(i, ch));
    }
  }
  std::printf("wood carve with LodBias -1: mean |diff| %.3f\n", sharperSum / (3.0 * visible));
  EXPECT_LT(sharperSum / (3.0 * visible), meanDiff);
}

// A procedural density acquired into a sparse OpenVDB grid and read back.
TEST(ImageSolidTexture, HypertextureAcquiredIntoASparseOpenVDBGrid)
{
  vtkNew<vtkTxkHypertexture> cloud;
  cloud->SetPresetToCloud();
  vtkNew<vtkTxkSolidTextureSource> acquire;
  acquire->SetTexture(cloud);
  const int n = 48;
  const double h = 3.0 / (n - 1);
  acquire->SetOrigin(-1.5, -1.5, -1.5);
  acquire->SetSpacing(h, h, h);
  acquire->SetWholeExtent(0, n - 1, 0, n - 1, 0, n - 1);
  acquire->SetOutputMode(vtkTxkSolidTextureSource::SCALAR_FLOAT);
  acquire->Update();
  vtkImageData* dense = acquire->GetOutput();

  const double tolerance = 1e-3;
  const std::string file = std::string(TEXKIT_TEST_TEMP_DIR) + "/solid3d-cloud.vdb";
  std::remove(file.c_str());
  vtkNew<vtkTxkOpenVDBWriter> writer;
  writer->SetInputData(dense);
  writer->SetFileName(file.c_str());
  writer->SetGridName("density");
  writer->SetBackground(0.0);
  writer->SetTolerance(tolerance);
  {
    TxkMessageCatcher catcher;
    writer->Write();
    ASSERT_EQ(catcher.Errors().size(), 0u) << catcher.AllErrors();
  }
  const vtkIdType total = static_cast<vtkIdType>(n) * n * n;
  std::printf("cloud: %lld of %lld voxels active\n", static_cast<long long>(writer->GetActiveVoxelCount()),
    static_cast<long long>(total));
  EXPECT_GT(writer->GetActiveVoxelCount(), 0);
  EXPECT_LT(writer->GetActiveVoxelCount(), total / 2); // sparse: most of the box is empty air

  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetUseRegion(true);
  reader->SetRegion(0, n - 1, 0, n - 1, 0, n - 1); // the whole acquired box, not just the active bbox
  reader->Update();
  ASSERT_EQ(reader->GetNumberOfGrids(), 1);
  EXPECT_EQ(reader->GetGridActiveVoxelCount(0), writer->GetActiveVoxelCount());
  vtkImageData* back = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(back, nullptr);
  ASSERT_EQ(back->GetNumberOfPoints(), total);
  double maxError = 0.0, maxValue = 0.0;
  vtkDataArray* original = dense->GetPointData()->GetScalars();
  vtkDataArray* read = back->GetPointData()->GetScalars();
  ASSERT_NE(read, nullptr);
  for (vtkIdType i = 0; i < total; ++i)
  {
    double p[3], q[3];
    dense->GetPoint(i, p);
    back->GetPoint(i, q);
    ASSERT_NEAR(p[0], q[0], 1e-9);
    ASSERT_NEAR(p[2], q[2], 1e-9);
    maxError = std::max(maxError, std::fabs(original->GetComponent(i, 0) - read->GetComponent(i, 0)));
    maxValue = std::max(maxValue, original->GetComponent(i, 0));
  }
  EXPECT_GT(maxValue, 0.5);
  EXPECT_LE(maxError, tolerance);

  // The grid read back serves as a solid texture again.
  vtkNew<vtkTxkImageSolidTexture> texture;
  texture->SetImage(back);
  ASSERT_EQ(texture->GetParameterError(), "");
  const double centre[3] = { 0.0, 0.0, 0.0 };
  EXPECT_NEAR(texture->EvaluateScalar(centre, 0.0), cloud->EvaluateScalar(centre, h), 0.02);
}
