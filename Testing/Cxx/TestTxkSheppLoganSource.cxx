// vtkTxkSheppLoganSource: densities at points worked out by hand from Kak & Slaney's table,
// the rotation convention, geometry of the sampled grid, sub-extents, sub-sampling and bad input.
#include "TxkMessageCatcher.h"

#include "vtkTxkSheppLoganSource.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
double KakSlaney(double x, double y, double z)
{
  const double p[3] = { x, y, z };
  return vtkTxkSheppLoganSource::EvaluateDensity(p, vtkTxkSheppLoganSource::KAK_SLANEY);
}
double YuYeWang(double x, double y, double z)
{
  const double p[3] = { x, y, z };
  return vtkTxkSheppLoganSource::EvaluateDensity(p, vtkTxkSheppLoganSource::YU_YE_WANG);
}
} // namespace

TEST(SheppLoganSource, DensitiesAtKnownPoints)
{
  // Outside the skull; in the skull only (2.0); brain = skull + brain ellipsoid (2 - 0.98).
  EXPECT_DOUBLE_EQ(KakSlaney(0.95, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(KakSlaney(0.0, 0.9, 0.0), 2.0);
  EXPECT_NEAR(KakSlaney(0.0, 0.0, 0.0), 1.02, 1e-12);
  // Ventricle centres: brain - 0.02; the tumour at (0, 0.35, -0.25): brain + 0.02.
  EXPECT_NEAR(KakSlaney(-0.22, 0.0, -0.25), 1.00, 1e-12);
  EXPECT_NEAR(KakSlaney(0.22, 0.0, -0.25), 1.00, 1e-12);
  EXPECT_NEAR(KakSlaney(0.0, 0.35, -0.25), 1.04, 1e-12);
  // The two small ellipsoids at z = 0.625: +0.02 and -0.02.
  EXPECT_NEAR(KakSlaney(0.06, -0.105, 0.625), 1.04, 1e-12);
  EXPECT_NEAR(KakSlaney(0.0, 0.1, 0.625), 1.00, 1e-12);
  // The same points in Yu, Ye & Wang's contrast: brain 0.2, ventricles 0.0, tumour 0.4.
  EXPECT_DOUBLE_EQ(YuYeWang(0.0, 0.9, 0.0), 1.0);
  EXPECT_NEAR(YuYeWang(0.0, 0.0, 0.0), 0.2, 1e-12);
  EXPECT_NEAR(YuYeWang(-0.22, 0.0, -0.25), 0.0, 1e-12);
  EXPECT_NEAR(YuYeWang(0.0, 0.35, -0.25), 0.4, 1e-12);
}

TEST(SheppLoganSource, RotationTurnsTheFirstSemiAxisFromXTowardsY)
{
  // The left ventricle (semi-axes 0.41, 0.16 turned by 108 degrees) reaches 0.35 along the
  // direction (cos 108, sin 108) from its centre, but only 0.16 along the perpendicular.
  const double c = std::cos(108.0 * M_PI / 180.0), s = std::sin(108.0 * M_PI / 180.0);
  EXPECT_NEAR(KakSlaney(-0.22 + 0.35 * c, 0.35 * s, -0.25), 1.00, 1e-12);
  EXPECT_NEAR(KakSlaney(-0.22 - 0.2 * s, 0.2 * c, -0.25), 1.02, 1e-12);
  // The ellipsoid at (0.06, -0.65, -0.25) turned by 90 degrees: its 0.046 axis lies along y.
  EXPECT_NEAR(KakSlaney(0.06, -0.65 + 0.04, -0.25), 1.03, 1e-12);
  EXPECT_NEAR(KakSlaney(0.06 + 0.04, -0.65, -0.25), 1.02, 1e-12);
}

TEST(SheppLoganSource, GridSpansTheScaledCube)
{
  vtkNew<vtkTxkSheppLoganSource> source;
  source->SetDimensions(5, 9, 3);
  source->SetScale(100.0);
  source->Update();
  vtkImageData* image = source->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 5);
  EXPECT_EQ(dims[1], 9);
  EXPECT_EQ(dims[2], 3);
  double bounds[6];
  image->GetBounds(bounds);
  for (int axis = 0; axis < 3; ++axis)
  {
    EXPECT_DOUBLE_EQ(bounds[2 * axis], -100.0);
    EXPECT_DOUBLE_EQ(bounds[2 * axis + 1], 100.0);
  }
  vtkFloatArray* density = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  ASSERT_NE(density, nullptr);
  EXPECT_STREQ(density->GetName(), "Density");
  // Every voxel equals the analytic density at its (unscaled) centre.
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double p[3];
    image->GetPoint(id, p);
    EXPECT_FLOAT_EQ(density->GetValue(id), static_cast<float>(KakSlaney(p[0] / 100, p[1] / 100, p[2] / 100)));
  }
  // Centre voxel (2, 4, 1) is the brain.
  EXPECT_NEAR(density->GetValue(2 + 5 * (4 + 9 * 1)), 1.02, 1e-6);
}

TEST(SheppLoganSource, OneSampleAxisSitsAtTheCentre)
{
  vtkNew<vtkTxkSheppLoganSource> source;
  source->SetDimensions(1, 1, 1);
  source->Update();
  vtkImageData* image = source->GetOutput();
  ASSERT_EQ(image->GetNumberOfPoints(), 1);
  double p[3];
  image->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 0.0);
  EXPECT_DOUBLE_EQ(p[1], 0.0);
  EXPECT_DOUBLE_EQ(p[2], 0.0);
  EXPECT_NEAR(image->GetPointData()->GetScalars()->GetComponent(0, 0), 1.02, 1e-6);
}

TEST(SheppLoganSource, ComputesOnlyTheRequestedExtent)
{
  vtkNew<vtkTxkSheppLoganSource> full;
  full->SetDimensions(32, 32, 32);
  full->Update();

  vtkNew<vtkTxkSheppLoganSource> part;
  part->SetDimensions(32, 32, 32);
  const int sub[6] = { 4, 11, 16, 16, 20, 29 };
  part->UpdateExtent(sub);
  vtkImageData* image = part->GetOutput();
  int extent[6];
  image->GetExtent(extent);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(extent[i], sub[i]);
  }
  ASSERT_EQ(image->GetPointData()->GetScalars()->GetNumberOfTuples(), 8 * 1 * 10);
  for (int k = sub[4]; k <= sub[5]; ++k)
  {
    for (int j = sub[2]; j <= sub[3]; ++j)
    {
      for (int i = sub[0]; i <= sub[1]; ++i)
      {
        EXPECT_EQ(*static_cast<float*>(image->GetScalarPointer(i, j, k)),
          *static_cast<float*>(full->GetOutput()->GetScalarPointer(i, j, k)));
      }
    }
  }
}

TEST(SheppLoganSource, SubSamplingAveragesThePartialVolume)
{
  // A voxel of the 3-sample axis covers a whole phantom half-cube edge; with 16^3 sub-samples the
  // centre voxel (side 1 around the origin) holds the mean density over [-0.5, 0.5]^3.
  vtkNew<vtkTxkSheppLoganSource> source;
  source->SetDimensions(3, 3, 3);
  source->SetSamplesPerAxis(16);
  source->Update();
  double expected = 0.0;
  for (int k = 0; k < 16; ++k)
  {
    for (int j = 0; j < 16; ++j)
    {
      for (int i = 0; i < 16; ++i)
      {
        expected += KakSlaney((i + 0.5) / 16 - 0.5, (j + 0.5) / 16 - 0.5, (k + 0.5) / 16 - 0.5);
      }
    }
  }
  expected /= 16 * 16 * 16;
  const double centre = source->GetOutput()->GetPointData()->GetScalars()->GetComponent(13, 0);
  EXPECT_NEAR(centre, expected, 1e-6);
  // The partial volume differs from the point sample at the centre (the cube's corners lie
  // outside the skull, the ventricles inside).
  EXPECT_GT(std::abs(centre - 1.02), 1e-3);
  // The voxel (1, 1, 0) around (0, 0, -1) covers the skull's lower edge: between empty space and bone.
  const double edge = source->GetOutput()->GetPointData()->GetScalars()->GetComponent(4, 0);
  EXPECT_GT(edge, 0.0);
  EXPECT_LT(edge, 2.0);
}

TEST(SheppLoganSource, BadParametersGiveOneErrorAndAnEmptyOutput)
{
  for (int which = 0; which < 3; ++which)
  {
    vtkNew<vtkTxkSheppLoganSource> source;
    if (which == 0)
    {
      source->SetWholeExtent(0, 9, 0, -1, 0, 9);
    }
    else if (which == 1)
    {
      source->SetScale(0.0);
    }
    else
    {
      source->SetScale(std::nan(""));
    }
    TxkMessageCatcher catcher;
    source->Update();
    ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
    EXPECT_NE(catcher.Errors()[0].find("phantom"), std::string::npos);
    EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(source->GetOutput()->GetPointData()->GetScalars(), nullptr);
  }
}
