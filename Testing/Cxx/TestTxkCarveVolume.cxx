// vtkTxkCarveVolume: colours equal the solid texture at the voxels' physical positions, alpha
// follows the transfer function and the carving tools, only the needed voxels are evaluated,
// sub-extents, and bad input (one error and an empty output each).
#include "TxkMessageCatcher.h"

#include "vtkTxkCarveVolume.h"
#include "vtkTxkSheppLoganSource.h"
#include "vtkTxkSolidTexture.h"

#include "vtkBox.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

namespace
{
// A texture whose colour is a known function of position, counting its evaluations.
class GradientTexture : public vtkTxkSolidTexture
{
public:
  static GradientTexture* New();
  vtkTypeMacro(GradientTexture, vtkTxkSolidTexture);
  void GetScalarRange(double range[2]) const override
  {
    range[0] = 0.0;
    range[1] = 1.0;
  }
  static float Channel(double x) { return static_cast<float>(0.5 + 0.5 * std::sin(x)); }
  mutable std::atomic<long> Evaluations{ 0 };
  double LastFootprint = -1.0;
  float Alpha = 1.0f;

protected:
  void EvaluateTextureRGBA(const double p[3], double footprint, float rgba[4]) const override
  {
    ++this->Evaluations;
    const_cast<GradientTexture*>(this)->LastFootprint = footprint;
    rgba[0] = Channel(p[0]);
    rgba[1] = Channel(p[1]);
    rgba[2] = Channel(p[2]);
    rgba[3] = this->Alpha;
  }
  double EvaluateTextureScalar(const double p[3], double) const override { return Channel(p[0]); }
};
vtkStandardNewMacro(GradientTexture);

// The sRGB encoding written out independently of the kernel.
int EncodeSRGB(double linear)
{
  const double e = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::lround(e * 255.0));
}

// A 2-level float volume: density 1 inside a sphere of radius 6 around the centre, 0 outside.
vtkSmartPointer<vtkImageData> Ball(int n = 20, double spacing = 0.5)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(10.0, -3.0, 2.0); // away from the origin: physical positions must be used
  vtkNew<vtkFloatArray> density;
  density->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  const double c = (n - 1) / 2.0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        density->SetValue(i + n * (j + n * k), r <= 6.0 ? 1.0f : 0.0f);
      }
    }
  }
  image->GetPointData()->SetScalars(density);
  return image;
}

vtkSmartPointer<vtkPiecewiseFunction> Step(double at = 0.5, double opacity = 1.0)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(0.0, 0.0);
  f->AddPoint(at - 1e-3, 0.0);
  f->AddPoint(at, opacity);
  f->AddPoint(1.0, opacity);
  return f;
}

const unsigned char* Voxel(vtkImageData* image, int i, int j, int k)
{
  return static_cast<unsigned char*>(image->GetScalarPointer(i, j, k));
}
} // namespace

TEST(CarveVolume, ColourIsTheTextureAtThePhysicalPositionAndAlphaTheTransferFunction)
{
  vtkNew<GradientTexture> texture;
  vtkNew<vtkTxkCarveVolume> carve;
  carve->SetInputData(Ball());
  carve->SetSolidTexture(texture);
  carve->SetOpacityFunction(Step(0.5, 0.6));
  carve->Update();
  vtkImageData* out = carve->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 20 * 20 * 20);
  vtkUnsignedCharArray* rgba = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetScalars());
  ASSERT_NE(rgba, nullptr);
  EXPECT_EQ(rgba->GetNumberOfComponents(), 4);
  EXPECT_STREQ(rgba->GetName(), "RGBA");
  double origin[3];
  out->GetOrigin(origin);
  EXPECT_DOUBLE_EQ(origin[0], 10.0);
  // Footprint = voxel spacing.
  EXPECT_DOUBLE_EQ(texture->LastFootprint, 0.5);

  // Centre voxel: inside, alpha = 0.6 * 255; colour = sRGB(texture(physical point)).
  const int ijk[3] = { 9, 10, 11 };
  double p[3];
  out->GetPoint(out->ComputePointId(const_cast<int*>(ijk)), p);
  const unsigned char* v = Voxel(out, 9, 10, 11);
  EXPECT_EQ(v[3], 153);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(v[c], EncodeSRGB(GradientTexture::Channel(p[c])), 1) << c;
  }
  // A corner is empty and far from every visible voxel: (0, 0, 0, 0), never evaluated.
  const unsigned char* corner = Voxel(out, 0, 0, 0);
  EXPECT_EQ(corner[0] + corner[1] + corner[2] + corner[3], 0);
}

TEST(CarveVolume, EvaluatesOnlyVisibleVoxelsAndTheirNeighbours)
{
  vtkSmartPointer<vtkImageData> ball = Ball();
  vtkNew<GradientTexture> texture;
  vtkNew<vtkTxkCarveVolume> carve;
  carve->SetInputData(ball);
  carve->SetSolidTexture(texture);
  carve->SetOpacityFunction(Step());
  carve->Update();

  // Count by brute force: visible = density 1; needed = any of the 27 neighbours visible.
  vtkDataArray* density = ball->GetPointData()->GetScalars();
  long visible = 0, needed = 0;
  for (int k = 0; k < 20; ++k)
  {
    for (int j = 0; j < 20; ++j)
    {
      for (int i = 0; i < 20; ++i)
      {
        visible += density->GetComponent(i + 20 * (j + 20 * k), 0) > 0.5 ? 1 : 0;
        bool any = false;
        for (int dk = -1; dk <= 1; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
            {
              const int a = i + di, b = j + dj, c = k + dk;
              if (a >= 0 && a < 20 && b >= 0 && b < 20 && c >= 0 && c < 20 &&
                density->GetComponent(a + 20 * (b + 20 * c), 0) > 0.5)
              {
                any = true;
              }
            }
        needed += any ? 1 : 0;
      }
    }
  }
  EXPECT_GT(visible, 500);
  EXPECT_EQ(carve->GetNumberOfVoxels(), 8000);
  EXPECT_EQ(carve->GetNumberOfVisibleVoxels(), visible);
  EXPECT_EQ(carve->GetNumberOfEvaluatedVoxels(), needed);
  EXPECT_EQ(texture->Evaluations.load(), needed);
  EXPECT_LT(needed, 8000);
  EXPECT_GE(carve->GetTextureSeconds(), 0.0);
  EXPECT_GE(carve->GetTotalSeconds(), carve->GetTextureSeconds());

  vtkIdTypeArray* counts =
    vtkIdTypeArray::SafeDownCast(carve->GetOutput()->GetFieldData()->GetArray("CarveVoxelCounts"));
  ASSERT_NE(counts, nullptr);
  EXPECT_EQ(counts->GetValue(0), 8000);
  EXPECT_EQ(counts->GetValue(1), visible);
  EXPECT_EQ(counts->GetValue(2), needed);
  EXPECT_NE(carve->GetOutput()->GetFieldData()->GetArray("CarveSeconds"), nullptr);

  // The reference evaluates every voxel and agrees wherever the sparse result is not (0,0,0,0).
  vtkNew<GradientTexture> texture2;
  vtkNew<vtkTxkCarveVolume> reference;
  reference->SetInputData(ball);
  reference->SetSolidTexture(texture2);
  reference->SetOpacityFunction(Step());
  reference->EvaluateEverywhereOn();
  reference->Update();
  EXPECT_EQ(reference->GetNumberOfEvaluatedVoxels(), 8000);
  EXPECT_EQ(texture2->Evaluations.load(), 8000);
  vtkDataArray* sparse = carve->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* full = reference->GetOutput()->GetPointData()->GetScalars();
  long compared = 0;
  for (vtkIdType id = 0; id < 8000; ++id)
  {
    EXPECT_EQ(sparse->GetComponent(id, 3), full->GetComponent(id, 3));
    if (sparse->GetComponent(id, 0) + sparse->GetComponent(id, 1) + sparse->GetComponent(id, 2) > 0)
    {
      ++compared;
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_EQ(sparse->GetComponent(id, c), full->GetComponent(id, c));
      }
    }
  }
  EXPECT_GT(compared, visible);
}

TEST(CarveVolume, PlaneCutsAwayItsNegativeSideWithAOneVoxelRamp)
{
  vtkNew<GradientTexture> texture;
  vtkNew<vtkPlane> plane; // keeps x >= 14.75 (between voxel columns 9 and 10, spacing 0.5)
  plane->SetOrigin(14.75, 0.0, 0.0);
  plane->SetNormal(1.0, 0.0, 0.0);
  vtkNew<vtkTxkCarveVolume> carve;
  carve->SetInputData(Ball());
  carve->SetSolidTexture(texture);
  carve->SetOpacityFunction(Step());
  carve->SetCarvingFunction(plane);
  carve->Update();
  vtkImageData* out = carve->GetOutput();
  // Voxel column i is at x = 10 + 0.5 i; distance to the cut in voxels = i - 9.5;
  // coverage = clamp(0.5 + distance, 0, 1): columns <= 9 gone, column 10 fully kept.
  EXPECT_EQ(Voxel(out, 8, 10, 10)[3], 0);
  EXPECT_EQ(Voxel(out, 9, 10, 10)[3], 0);
  EXPECT_EQ(Voxel(out, 10, 10, 10)[3], 255);
  EXPECT_EQ(Voxel(out, 12, 10, 10)[3], 255);
  // The cut face shows the texture of the interior (the grain continues through the cut).
  double p[3];
  const int ijk[3] = { 10, 10, 10 };
  out->GetPoint(out->ComputePointId(const_cast<int*>(ijk)), p);
  EXPECT_NEAR(Voxel(out, 10, 10, 10)[0], EncodeSRGB(GradientTexture::Channel(p[0])), 1);

  // A cut through a voxel centre gives it half coverage; a wider ramp softens further.
  plane->SetOrigin(15.0, 0.0, 0.0); // column 10 exactly on the cut
  carve->Update();
  EXPECT_EQ(Voxel(out = carve->GetOutput(), 10, 10, 10)[3], 128);
  carve->SetCarvingEdgeWidth(4.0);
  carve->Update();
  EXPECT_EQ(Voxel(carve->GetOutput(), 11, 10, 10)[3], static_cast<int>(255 * 0.75 + 0.5));
  carve->SetCarvingEdgeWidth(0.0);
  carve->Update();
  EXPECT_EQ(Voxel(carve->GetOutput(), 10, 10, 10)[3], 255); // hard cut keeps F >= 0
  EXPECT_EQ(Voxel(carve->GetOutput(), 9, 10, 10)[3], 0);
  // Fewer voxels are evaluated than without the cut.
  vtkIdType carved = carve->GetNumberOfEvaluatedVoxels();
  carve->SetCarvingFunction(nullptr);
  carve->Update();
  EXPECT_LT(carved, carve->GetNumberOfEvaluatedVoxels());
}

TEST(CarveVolume, BoxRemovesItsInsideAndMaskRemovesZeros)
{
  vtkNew<GradientTexture> texture;
  vtkNew<vtkBox> box; // voxels i, j, k >= 10 (x >= 15, y >= 2, z >= 7)
  box->SetBounds(14.9, 100.0, 1.9, 100.0, 6.9, 100.0);
  vtkNew<vtkTxkCarveVolume> carve;
  carve->SetInputData(Ball());
  carve->SetSolidTexture(texture);
  carve->SetOpacityFunction(Step());
  carve->SetCarvingFunction(box);
  carve->SetCarvingEdgeWidth(0.0);
  carve->Update();
  EXPECT_EQ(Voxel(carve->GetOutput(), 11, 11, 11)[3], 0);
  EXPECT_EQ(Voxel(carve->GetOutput(), 8, 11, 11)[3], 255);
  EXPECT_EQ(Voxel(carve->GetOutput(), 11, 8, 11)[3], 255);

  // A mask of the same geometry, zero for k < 10.
  vtkSmartPointer<vtkImageData> ball = Ball();
  vtkNew<vtkImageData> mask;
  mask->CopyStructure(ball);
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetNumberOfTuples(8000);
  for (vtkIdType id = 0; id < 8000; ++id)
  {
    flags->SetValue(id, id / 400 >= 10 ? 1 : 0);
  }
  mask->GetPointData()->SetScalars(flags);
  carve->SetCarvingFunction(nullptr);
  carve->SetMaskData(mask);
  carve->Update();
  EXPECT_EQ(Voxel(carve->GetOutput(), 10, 10, 9)[3], 0);
  EXPECT_EQ(Voxel(carve->GetOutput(), 10, 10, 10)[3], 255);
}

TEST(CarveVolume, TextureAlphaAndIntegerDensities)
{
  // Unsigned char densities with an exact per-value table; the texture's alpha scales opacity.
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 1, 1);
  vtkNew<vtkUnsignedCharArray> d;
  d->SetNumberOfTuples(4);
  const unsigned char values[4] = { 0, 10, 11, 200 };
  for (int i = 0; i < 4; ++i)
  {
    d->SetValue(i, values[i]);
  }
  image->GetPointData()->SetScalars(d);
  vtkNew<vtkPiecewiseFunction> tf;
  tf->AddPoint(10.0, 0.0);
  tf->AddPoint(11.0, 0.2);
  tf->AddPoint(200.0, 1.0);
  vtkNew<GradientTexture> texture;
  texture->Alpha = 0.5f;
  vtkNew<vtkTxkCarveVolume> carve;
  carve->SetInputData(image);
  carve->SetSolidTexture(texture);
  carve->SetOpacityFunction(tf);
  carve->Update();
  vtkDataArray* rgba = carve->GetOutput()->GetPointData()->GetScalars();
  EXPECT_EQ(rgba->GetComponent(0, 3), 0);
  EXPECT_EQ(rgba->GetComponent(1, 3), 0);
  EXPECT_EQ(rgba->GetComponent(2, 3), std::lround(std::lround(0.2 * 255) * 0.5)); // 51 * 0.5
  EXPECT_EQ(rgba->GetComponent(3, 3), 128);                                      // 255 * 0.5
  EXPECT_EQ(carve->GetNumberOfVisibleVoxels(), 2);
  // Voxel 0's only neighbour (voxel 1) is invisible, so voxel 0 needs no colour.
  EXPECT_EQ(carve->GetNumberOfEvaluatedVoxels(), 3);
  EXPECT_EQ(rgba->GetComponent(0, 0) + rgba->GetComponent(0, 1) + rgba->GetComponent(0, 2), 0);
}

TEST(CarveVolume, ComputesOnlyTheRequestedExtent)
{
  vtkNew<vtkTxkSheppLoganSource> phantom;
  phantom->SetDimensions(24, 24, 24);
  phantom->SetScale(50.0);
  vtkNew<GradientTexture> texture;
  vtkNew<vtkPiecewiseFunction> tf;
  tf->AddPoint(0.0, 0.0);
  tf->AddPoint(0.5, 0.0);
  tf->AddPoint(1.0, 0.3);
  tf->AddPoint(2.0, 1.0);

  vtkNew<vtkTxkCarveVolume> full;
  full->SetInputConnection(phantom->GetOutputPort());
  full->SetSolidTexture(texture);
  full->SetOpacityFunction(tf);
  full->Update();

  vtkNew<vtkTxkCarveVolume> part;
  part->SetInputConnection(phantom->GetOutputPort());
  part->SetSolidTexture(texture);
  part->SetOpacityFunction(tf);
  const int sub[6] = { 0, 23, 3, 9, 12, 12 };
  part->UpdateExtent(sub);
  vtkImageData* out = part->GetOutput();
  int extent[6];
  out->GetExtent(extent);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(extent[i], sub[i]);
  }
  EXPECT_EQ(part->GetNumberOfVoxels(), 24 * 7);
  EXPECT_LE(part->GetNumberOfEvaluatedVoxels(), 24 * 7);
  // Same bytes as the whole volume, including the neighbour rule at the sub-extent's border.
  for (int j = sub[2]; j <= sub[3]; ++j)
  {
    for (int i = 0; i < 24; ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        EXPECT_EQ(Voxel(out, i, j, 12)[c], Voxel(full->GetOutput(), i, j, 12)[c]);
      }
    }
  }
}

TEST(CarveVolume, OneVoxelFarFromTheOrigin)
{
  // A single voxel 1e7 from the origin: evaluated once, at its own physical position.
  vtkNew<vtkImageData> image;
  image->SetDimensions(1, 1, 1);
  image->SetOrigin(1.0e7, -2.5e6, 3.0);
  vtkNew<vtkDoubleArray> d;
  d->InsertNextValue(1.0);
  image->GetPointData()->SetScalars(d);
  vtkNew<GradientTexture> texture;
  vtkNew<vtkTxkCarveVolume> carve;
  carve->SetInputData(image);
  carve->SetSolidTexture(texture);
  carve->SetOpacityFunction(Step());
  carve->Update();
  ASSERT_EQ(carve->GetOutput()->GetNumberOfPoints(), 1);
  EXPECT_EQ(carve->GetNumberOfEvaluatedVoxels(), 1);
  const unsigned char* v = Voxel(carve->GetOutput(), 0, 0, 0);
  EXPECT_EQ(v[3], 255);
  EXPECT_NEAR(v[0], EncodeSRGB(GradientTexture::Channel(1.0e7)), 1);
  EXPECT_NEAR(v[1], EncodeSRGB(GradientTexture::Channel(-2.5e6)), 1);
  EXPECT_NEAR(v[2], EncodeSRGB(GradientTexture::Channel(3.0)), 1);
}

TEST(CarveVolume, CarvingEverythingIsATransparentResultNotAnError)
{
  vtkNew<GradientTexture> texture;
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(1000.0, 0.0, 0.0);
  plane->SetNormal(1.0, 0.0, 0.0);
  vtkNew<vtkTxkCarveVolume> carve;
  carve->SetInputData(Ball());
  carve->SetSolidTexture(texture);
  carve->SetOpacityFunction(Step());
  carve->SetCarvingFunction(plane);
  TxkMessageCatcher catcher;
  carve->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  EXPECT_EQ(carve->GetOutput()->GetNumberOfPoints(), 8000);
  EXPECT_EQ(carve->GetNumberOfVisibleVoxels(), 0);
  EXPECT_EQ(carve->GetNumberOfEvaluatedVoxels(), 0);
  EXPECT_EQ(texture->Evaluations.load(), 0);
}

namespace
{
void ExpectOneErrorAndEmptyOutput(vtkTxkCarveVolume* carve, const char* words)
{
  TxkMessageCatcher catcher;
  carve->Modified();
  carve->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find(words), std::string::npos) << catcher.Errors()[0];
  EXPECT_EQ(carve->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(carve->GetOutput()->GetPointData()->GetScalars(), nullptr);
  EXPECT_EQ(carve->GetNumberOfEvaluatedVoxels(), 0);
}
} // namespace

TEST(CarveVolume, BadInputGivesOneErrorAndAnEmptyOutput)
{
  vtkNew<GradientTexture> texture;
  {
    vtkNew<vtkImageData> empty;
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(empty);
    carve->SetSolidTexture(texture);
    carve->SetOpacityFunction(Step());
    ExpectOneErrorAndEmptyOutput(carve, "empty");
  }
  {
    vtkNew<vtkImageData> noScalars;
    noScalars->SetDimensions(3, 3, 3);
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(noScalars);
    carve->SetSolidTexture(texture);
    carve->SetOpacityFunction(Step());
    ExpectOneErrorAndEmptyOutput(carve, "no point scalars");
  }
  {
    vtkSmartPointer<vtkImageData> ball = Ball(6);
    vtkFloatArray::SafeDownCast(ball->GetPointData()->GetScalars())
      ->SetValue(100, std::numeric_limits<float>::quiet_NaN());
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(ball);
    carve->SetSolidTexture(texture);
    carve->SetOpacityFunction(Step());
    ExpectOneErrorAndEmptyOutput(carve, "Density 100");
    vtkFloatArray::SafeDownCast(ball->GetPointData()->GetScalars())
      ->SetValue(100, std::numeric_limits<float>::infinity());
    ball->Modified();
    ExpectOneErrorAndEmptyOutput(carve, "finite");
  }
  {
    vtkSmartPointer<vtkImageData> ball = Ball(6);
    ball->SetOrigin(0.0, std::numeric_limits<double>::infinity(), 0.0);
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(ball);
    carve->SetSolidTexture(texture);
    carve->SetOpacityFunction(Step());
    ExpectOneErrorAndEmptyOutput(carve, "origin 0, inf, 0");
  }
  {
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(Ball(6));
    carve->SetOpacityFunction(Step());
    ExpectOneErrorAndEmptyOutput(carve, "SolidTexture");
  }
  {
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(Ball(6));
    carve->SetSolidTexture(texture);
    ExpectOneErrorAndEmptyOutput(carve, "OpacityFunction");
    vtkNew<vtkPiecewiseFunction> zero; // opacity only above the data's range [0, 1]
    zero->AddPoint(0.0, 0.0);
    zero->AddPoint(1.5, 0.0);
    zero->AddPoint(2.0, 1.0);
    carve->SetOpacityFunction(zero);
    ExpectOneErrorAndEmptyOutput(carve, "zero over the whole density range");
  }
  {
    // A mask whose extent differs from the volume's (6^3 vs 7^3), and one with another spacing.
    vtkNew<vtkImageData> mask;
    mask->SetDimensions(7, 7, 7);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(Ball(6));
    carve->SetMaskData(mask);
    carve->SetSolidTexture(texture);
    carve->SetOpacityFunction(Step());
    ExpectOneErrorAndEmptyOutput(carve, "does not match");
    vtkSmartPointer<vtkImageData> ball = Ball(6);
    vtkNew<vtkImageData> shifted;
    shifted->CopyStructure(ball);
    shifted->SetSpacing(1.0, 1.0, 1.0);
    shifted->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    carve->SetInputData(ball);
    carve->SetMaskData(shifted);
    ExpectOneErrorAndEmptyOutput(carve, "does not match");
  }
  {
    vtkNew<vtkImageData> rgb;
    rgb->SetDimensions(3, 3, 3);
    rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(rgb);
    carve->SetSolidTexture(texture);
    carve->SetOpacityFunction(Step());
    ExpectOneErrorAndEmptyOutput(carve, "3 components");
  }
}
