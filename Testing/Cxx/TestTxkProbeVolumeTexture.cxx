// vtkTxkProbeVolumeTexture: level-0 trilinear against vtkProbeFilter and vtkImageInterpolator
// (non-unit spacing, a rotated direction matrix, several scalar types), wrap modes outside, the
// sparse multiblock form against the dense image, the three footprint sources, the pyramid's
// build report, and bad input (one error, empty output).
#include "TxkBadInput.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkProbeVolumeTexture.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkImageInterpolator.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProbeFilter.h"
#include "vtkShortArray.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{

const double Angle = 0.4;

// A w x h x d image of type Array with c components of a smooth function, placed off the origin
// with non-unit spacing and (optionally) a rotated direction matrix.
template <typename Array>
vtkSmartPointer<vtkImageData> Volume(int w, int h, int d, int c, bool rotated)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(2, 2 + w - 1, -1, -1 + h - 1, 0, d - 1);
  image->SetOrigin(1.5, -2.0, 0.25);
  image->SetSpacing(0.7, 1.3, 0.4);
  if (rotated)
  {
    const double cs = std::cos(Angle), sn = std::sin(Angle);
    image->SetDirectionMatrix(cs, 0, sn, 0, 1, 0, -sn, 0, cs); // rotation about y
  }
  vtkNew<Array> scalars;
  scalars->SetName("values");
  scalars->SetNumberOfComponents(c);
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(w) * h * d);
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        for (int ch = 0; ch < c; ++ch)
        {
          const double v = 60 + 50 * std::sin(0.9 * i + 0.3 * ch) * std::cos(0.7 * j) + 20 * std::sin(1.3 * k);
          scalars->SetComponent((static_cast<vtkIdType>(k) * h + j) * w + i, ch, v);
        }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// Random points inside the image (continuous index in [0, n-1]) or up to `out` voxels outside.
// With snap, the indices are multiples of 1/1024: vtkImageInterpolator rounds the in-voxel
// fraction to a fixed-point grid (on arbitrary points it differed from vtkProbeFilter by up to
// 3e-4 on values near 50, i.e. ~1e-5 voxel), so it is compared where that rounding is exact.
vtkSmartPointer<vtkPolyData> Points(
  vtkImageData* image, int count, double out, unsigned seed, bool snap = false)
{
  int dims[3];
  image->GetDimensions(dims);
  const int* e = image->GetExtent();
  std::mt19937 rng(seed);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int n = 0; n < count; ++n)
  {
    double index[3], world[3];
    for (int a = 0; a < 3; ++a)
    {
      std::uniform_real_distribution<double> u(e[2 * a] - out, e[2 * a + 1] + out);
      index[a] = snap ? std::round(u(rng) * 1024.0) / 1024.0 : u(rng);
    }
    image->TransformContinuousIndexToPhysicalPoint(index, world);
    points->InsertNextPoint(world);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  return poly;
}

vtkSmartPointer<vtkDataSet> Probe(vtkTxkProbeVolumeTexture* filter, vtkDataSet* points,
  vtkDataObject* volume)
{
  filter->SetInputData(0, points);
  filter->SetVolumeData(volume);
  filter->Update();
  return filter->GetOutput();
}

vtkDataArray* Result(vtkDataSet* out)
{
  return out->GetPointData()->GetArray("VolumeTexture");
}

// The same image with the identity direction, and a point moved into its frame.
void Unrotate(vtkImageData* image, const double world[3], double unrotated[3])
{
  double index[3];
  image->TransformPhysicalPointToContinuousIndex(world, index);
  for (int a = 0; a < 3; ++a)
  {
    unrotated[a] = image->GetOrigin()[a] + image->GetSpacing()[a] * index[a];
  }
}

template <typename Array>
void CompareWithVTK(bool rotated, int components)
{
  auto image = Volume<Array>(9, 7, 6, components, rotated);
  auto points = Points(image, 500, 0.0, 1, true);
  auto anywhere = Points(image, 500, 0.0, 11);
  vtkNew<vtkTxkProbeVolumeTexture> filter;
  auto out = Probe(filter, points, image);
  vtkDataArray* ours = Result(out);
  ASSERT_NE(ours, nullptr);
  ASSERT_EQ(ours->GetNumberOfComponents(), components);

  // vtkProbeFilter writes the source's type (it would round 8- and 16-bit results): give it the
  // same values as doubles.
  auto asDouble = vtkSmartPointer<vtkImageData>::New();
  asDouble->CopyStructure(image);
  vtkNew<vtkDoubleArray> doubles;
  doubles->DeepCopy(image->GetPointData()->GetScalars());
  asDouble->GetPointData()->SetScalars(doubles);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(points);
  probe->SetSourceData(asDouble);
  probe->Update();
  vtkDataArray* reference = probe->GetOutput()->GetPointData()->GetArray("values");
  ASSERT_NE(reference, nullptr);

  auto flat = vtkSmartPointer<vtkImageData>::New();
  flat->DeepCopy(image);
  flat->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);
  vtkNew<vtkImageInterpolator> interpolator;
  interpolator->SetInterpolationModeToLinear();
  interpolator->Initialize(flat);
  interpolator->Update();

  double worst = 0.0;
  for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
  {
    double p[3], q[3], value[4];
    points->GetPoint(id, p);
    Unrotate(image, p, q);
    interpolator->Interpolate(q, value);
    for (int c = 0; c < components; ++c)
    {
      const double a = ours->GetComponent(id, c);
      const double tolerance = 1e-6 * std::max(1.0, std::fabs(value[c]));
      EXPECT_NEAR(a, reference->GetComponent(id, c), tolerance) << "probe filter, point " << id;
      EXPECT_NEAR(a, value[c], tolerance) << "image interpolator, point " << id;
      worst = std::max(worst, std::fabs(a - value[c]));
    }
  }
  EXPECT_LT(worst, 1e-4); // absolute, on values up to ~130

  // Arbitrary (unsnapped) points: vtkProbeFilter computes in double like us.
  auto out2 = Probe(filter, anywhere, image);
  probe->SetInputData(anywhere);
  probe->Update();
  reference = probe->GetOutput()->GetPointData()->GetArray("values");
  for (vtkIdType id = 0; id < anywhere->GetNumberOfPoints(); ++id)
  {
    for (int c = 0; c < components; ++c)
    {
      const double r = reference->GetComponent(id, c);
      EXPECT_NEAR(Result(out2)->GetComponent(id, c), r, 1e-6 * std::max(1.0, std::fabs(r)));
    }
  }
}

TEST(TxkProbeVolumeTexture, TrilinearMatchesProbeFilterAndImageInterpolator)
{
  CompareWithVTK<vtkDoubleArray>(false, 1);
  CompareWithVTK<vtkDoubleArray>(true, 1);
  CompareWithVTK<vtkFloatArray>(true, 3);
  CompareWithVTK<vtkShortArray>(true, 2);
  CompareWithVTK<vtkUnsignedCharArray>(true, 4);
}

// An OutputArrayName naming an input array replaces that array, without its role: with the name
// of the input's normals, the texture values took the place of the normals.
TEST(TxkProbeVolumeTexture, AnOutputNamedAsAnInputArrayReplacesItWithoutItsRole)
{
  auto volume = Volume<vtkFloatArray>(6, 5, 4, 2, false);
  auto points = Points(volume, 10, 0.0, 5);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(points->GetNumberOfPoints());
  normals->FillValue(0.5f);
  points->GetPointData()->SetNormals(normals);
  vtkNew<vtkTxkProbeVolumeTexture> probe;
  probe->SetOutputArrayName("Normals");
  vtkDataSet* out = Probe(probe, points, volume);
  ASSERT_NE(out->GetPointData()->GetArray("Normals"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("Normals")->GetNumberOfComponents(), 2);
  EXPECT_EQ(out->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(out->GetPointData()->GetNumberOfArrays(), 1);
}

TEST(TxkProbeVolumeTexture, OutsideClampMatchesInterpolatorClampAndBorderGivesBorderValue)
{
  auto image = Volume<vtkFloatArray>(8, 6, 5, 1, true);
  auto points = Points(image, 400, 3.0, 2, true);
  vtkNew<vtkTxkProbeVolumeTexture> filter;
  auto clamped = Probe(filter, points, image);
  auto flat = vtkSmartPointer<vtkImageData>::New();
  flat->DeepCopy(image);
  flat->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);
  vtkNew<vtkImageInterpolator> interpolator;
  interpolator->SetInterpolationModeToLinear();
  interpolator->SetBorderModeToClamp();
  interpolator->Initialize(flat);
  interpolator->Update();
  int outside = 0;
  vtkNew<vtkTxkProbeVolumeTexture> border;
  border->SetWrapX(vtkTxkProbeVolumeTexture::BORDER);
  border->SetWrapY(vtkTxkProbeVolumeTexture::BORDER);
  border->SetWrapZ(vtkTxkProbeVolumeTexture::BORDER);
  border->SetBorderValue(-5, 0, 0, 0);
  auto bordered = Probe(border, points, image);
  for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
  {
    // vtkImageInterpolator returns its OutValue for points outside the bounds whatever the
    // border mode; CLAMP here equals interpolating at the point clamped into the bounds.
    double p[3], q[3], value, index[3];
    points->GetPoint(id, p);
    image->TransformPhysicalPointToContinuousIndex(p, index);
    const int* e = image->GetExtent();
    for (int a = 0; a < 3; ++a)
    {
      q[a] = image->GetOrigin()[a] +
        image->GetSpacing()[a] * std::min<double>(std::max<double>(index[a], e[2 * a]), e[2 * a + 1]);
    }
    interpolator->Interpolate(q, &value);
    EXPECT_NEAR(Result(clamped)->GetComponent(id, 0), value, 1e-6 * std::max(1.0, std::fabs(value)))
      << id;
    bool far = false;
    for (int a = 0; a < 3; ++a)
    {
      far = far || index[a] < e[2 * a] - 1.0 || index[a] > e[2 * a + 1] + 1.0;
    }
    if (far)
    {
      ++outside;
      EXPECT_EQ(Result(bordered)->GetComponent(id, 0), -5.0) << id;
    }
  }
  EXPECT_GT(outside, 100);
}

// The image cut into aligned 8^3 bricks (the sparse form); with dropEmpty, bricks whose values
// are all the background are left out.
vtkSmartPointer<vtkMultiBlockDataSet> Bricks(vtkImageData* image, double background, bool dropEmpty)
{
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  const int* e = image->GetExtent();
  vtkDataArray* s = image->GetPointData()->GetScalars();
  const int c = s->GetNumberOfComponents();
  unsigned n = 0;
  auto floorTo8 = [](int v) { return v >= 0 ? v / 8 * 8 : -((-v + 7) / 8 * 8); };
  for (int z = floorTo8(e[4]); z <= e[5]; z += 8)
    for (int y = floorTo8(e[2]); y <= e[3]; y += 8)
      for (int x = floorTo8(e[0]); x <= e[1]; x += 8)
      {
        const int be[6] = { std::max(x, e[0]), std::min(x + 7, e[1]), std::max(y, e[2]),
          std::min(y + 7, e[3]), std::max(z, e[4]), std::min(z + 7, e[5]) };
        const int start[3] = { x, y, z };
        auto brick = vtkSmartPointer<vtkImageData>::New();
        brick->SetOrigin(image->GetOrigin());
        brick->SetSpacing(image->GetSpacing());
        brick->SetDirectionMatrix(image->GetDirectionMatrix());
        brick->SetExtent(start[0], be[1], start[1], be[3], start[2], be[5]);
        auto values = vtkSmartPointer<vtkDataArray>::Take(s->NewInstance());
        values->SetName(s->GetName());
        values->SetNumberOfComponents(c);
        values->SetNumberOfTuples(brick->GetNumberOfPoints());
        bool any = false;
        for (int k = start[2]; k <= be[5]; ++k)
          for (int j = start[1]; j <= be[3]; ++j)
            for (int i = start[0]; i <= be[1]; ++i)
            {
              int ijk[3] = { i, j, k };
              const vtkIdType out = brick->ComputePointId(ijk);
              const bool inside = i >= e[0] && j >= e[2] && k >= e[4];
              for (int ch = 0; ch < c; ++ch)
              {
                const double v = inside ? s->GetComponent(image->ComputePointId(ijk), ch) : background;
                values->SetComponent(out, ch, v);
                any = any || v != background;
              }
            }
        brick->GetPointData()->SetScalars(values);
        if (any || !dropEmpty)
        {
          blocks->SetBlock(n++, brick);
        }
      }
  vtkNew<vtkDoubleArray> bg;
  bg->SetName("TxkBackground");
  bg->SetNumberOfComponents(c);
  bg->SetNumberOfTuples(1);
  for (int ch = 0; ch < c; ++ch)
  {
    bg->SetComponent(0, ch, background);
  }
  blocks->GetFieldData()->AddArray(bg);
  return blocks;
}

TEST(TxkProbeVolumeTexture, SparseBricksMatchTheDenseImage)
{
  // extent starts at multiples of 8 so that dense and bricked domains are the same
  auto image = Volume<vtkFloatArray>(20, 17, 9, 2, true);
  image->SetExtent(8, 27, -8, 8, 0, 8);
  auto bricks = Bricks(image, 0.0, false);
  auto points = Points(image, 600, 0.5, 3);
  for (int method : { vtkTxkProbeVolumeTexture::NEAREST, vtkTxkProbeVolumeTexture::TRILINEAR,
         vtkTxkProbeVolumeTexture::MIP_TRILINEAR })
  {
    vtkNew<vtkTxkProbeVolumeTexture> dense, sparse;
    for (vtkTxkProbeVolumeTexture* f : { dense.Get(), sparse.Get() })
    {
      f->SetMethod(method);
      f->SetSampleSpacing(2.0);
    }
    auto a = Probe(dense, points, image);
    auto b = Probe(sparse, points, bricks);
    ASSERT_NE(Result(b), nullptr);
    for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
    {
      for (int c = 0; c < 2; ++c)
      {
        ASSERT_EQ(Result(a)->GetComponent(id, c), Result(b)->GetComponent(id, c))
          << "method " << method << " point " << id;
      }
    }
  }
}

TEST(TxkProbeVolumeTexture, FootprintSourcesAgreeAndReportWhatWasBuilt)
{
  auto image = Volume<vtkFloatArray>(64, 64, 64, 1, false);
  image->SetSpacing(0.5, 0.5, 0.5);
  // points in a small corner region: a few voxels around index (4, 4, 4)
  vtkNew<vtkPoints> pts;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(2.0, 6.0);
  for (int n = 0; n < 200; ++n)
  {
    double index[3] = { 2 + u(rng), -1 + u(rng), u(rng) }, world[3];
    image->TransformContinuousIndexToPhysicalPoint(index, world);
    pts->InsertNextPoint(world);
  }
  vtkNew<vtkPolyData> points;
  points->SetPoints(pts);
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName("step");
  vtkNew<vtkDoubleArray> jacobian;
  jacobian->SetName("J");
  jacobian->SetNumberOfComponents(9);
  for (vtkIdType id = 0; id < pts->GetNumberOfPoints(); ++id)
  {
    spacing->InsertNextValue(1.5); // 3 voxels: LOD log2(3) = 1.58, levels 1 and 2
    const double j[9] = { 1.5, 0, 0, 0, 1.5, 0, 0, 0, 0.5 };
    jacobian->InsertNextTuple(j);
  }
  points->GetPointData()->AddArray(spacing);
  points->GetPointData()->AddArray(jacobian);

  vtkNew<vtkTxkProbeVolumeTexture> global, perPoint, jac;
  for (vtkTxkProbeVolumeTexture* f : { global.Get(), perPoint.Get(), jac.Get() })
  {
    f->SetMethod(vtkTxkProbeVolumeTexture::MIP_TRILINEAR);
  }
  global->SetSampleSpacing(1.5);
  perPoint->SetFootprintSource(vtkTxkProbeVolumeTexture::SPACING_ARRAY);
  perPoint->SetFootprintArrayName("step");
  jac->SetFootprintSource(vtkTxkProbeVolumeTexture::JACOBIAN_ARRAY);
  jac->SetFootprintArrayName("J");
  auto a = Probe(global, points, image);
  auto b = Probe(perPoint, points, image);
  auto c = Probe(jac, points, image);
  for (vtkIdType id = 0; id < pts->GetNumberOfPoints(); ++id)
  {
    ASSERT_EQ(Result(a)->GetComponent(id, 0), Result(b)->GetComponent(id, 0));
    ASSERT_EQ(Result(a)->GetComponent(id, 0), Result(c)->GetComponent(id, 0));
  }
  // Only the corner was built: level 1 (32^3, 4^3 bricks) 8 bricks for level 2's one, level 2 one.
  auto* levels = vtkIntArray::SafeDownCast(a->GetFieldData()->GetArray("TxkPyramidLevels"));
  auto* built = vtkIdTypeArray::SafeDownCast(a->GetFieldData()->GetArray("TxkPyramidBricksBuilt"));
  auto* bytes = vtkIdTypeArray::SafeDownCast(a->GetFieldData()->GetArray("TxkPyramidBytes"));
  ASSERT_NE(levels, nullptr);
  ASSERT_NE(built, nullptr);
  ASSERT_NE(bytes, nullptr);
  EXPECT_EQ(levels->GetValue(0), 7);
  ASSERT_EQ(built->GetNumberOfTuples(), 7);
  EXPECT_EQ(built->GetValue(0), 512); // level 0: the source, 8^3 bricks of 64^3
  EXPECT_EQ(built->GetValue(1), 8);
  EXPECT_EQ(built->GetValue(2), 1);
  EXPECT_EQ(built->GetValue(3), 0);
  EXPECT_EQ(bytes->GetValue(1), 8 * 512 * 4);
  // Trilinear at level 0 builds nothing
  vtkNew<vtkTxkProbeVolumeTexture> plain;
  auto d = Probe(plain, points, image);
  auto* plainBuilt = vtkIdTypeArray::SafeDownCast(d->GetFieldData()->GetArray("TxkPyramidBricksBuilt"));
  EXPECT_EQ(plainBuilt->GetValue(1), 0);
  // A huge footprint gives the volume's mean everywhere
  global->SetSampleSpacing(1e9);
  auto e = Probe(global, points, image);
  double mean = 0.0;
  vtkDataArray* s = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    mean += s->GetComponent(i, 0) / s->GetNumberOfTuples();
  }
  EXPECT_NEAR(Result(e)->GetComponent(0, 0), mean, 1e-3);
}

TEST(TxkProbeVolumeTexture, VolumeFarFromTheOriginSamplesLikeOneAtTheOrigin)
{
  // The same image and points, shifted by 1e7: with double points the results must not change
  // beyond float rounding (a float world coordinate near 1e7 would be off by up to 0.5).
  auto near = Volume<vtkFloatArray>(9, 8, 7, 1, true);
  auto far = vtkSmartPointer<vtkImageData>::New();
  far->DeepCopy(near);
  const double shift[3] = { 1.0e7, -1.0e7, 1.0e7 };
  far->SetOrigin(near->GetOrigin()[0] + shift[0], near->GetOrigin()[1] + shift[1],
    near->GetOrigin()[2] + shift[2]);
  auto points = Points(near, 300, 0.0, 7);
  auto shifted = vtkSmartPointer<vtkPolyData>::New();
  shifted->DeepCopy(points);
  for (vtkIdType id = 0; id < shifted->GetNumberOfPoints(); ++id)
  {
    double p[3];
    shifted->GetPoint(id, p);
    shifted->GetPoints()->SetPoint(id, p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]);
  }
  vtkNew<vtkTxkProbeVolumeTexture> a, b;
  auto outNear = Probe(a, points, near);
  auto outFar = Probe(b, shifted, far);
  for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
  {
    const double v = Result(outNear)->GetComponent(id, 0);
    // a double near 1e7 carries ~2e-9 of rounding: ~1e-8 voxel, ~1e-6 in value here
    EXPECT_NEAR(Result(outFar)->GetComponent(id, 0), v, 1e-5) << id;
  }
}

void ExpectOneError(vtkTxkProbeVolumeTexture* filter, vtkDataSet* points, vtkDataObject* volume,
  const std::string& fragment)
{
  TxkMessageCatcher catcher;
  filter->SetInputData(0, points);
  filter->SetVolumeData(volume);
  filter->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find(fragment), std::string::npos) << catcher.Errors()[0];
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput()->GetPointData()->GetNumberOfArrays(), 0);
}

TEST(TxkProbeVolumeTexture, BadInputGivesOneErrorAndAnEmptyOutput)
{
  auto image = Volume<vtkFloatArray>(8, 8, 8, 1, false);
  auto points = Points(image, 20, 0.0, 5);
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    ExpectOneError(f, points, nullptr, "no volume");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    vtkNew<vtkImageData> empty;
    ExpectOneError(f, points, empty, "empty");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    auto five = Volume<vtkFloatArray>(4, 4, 4, 5, false);
    ExpectOneError(f, points, five, "5 components");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    auto nanVolume = Volume<vtkFloatArray>(4, 4, 4, 1, false);
    nanVolume->GetPointData()->GetScalars()->SetComponent(17, 0, std::nan(""));
    ExpectOneError(f, points, nanVolume, "not finite at point 17");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    auto bad = vtkSmartPointer<vtkPolyData>::New();
    bad->DeepCopy(points);
    bad->GetPoints()->SetPoint(3, 0, std::numeric_limits<double>::quiet_NaN(), 0);
    ExpectOneError(f, bad, image, "Point 3");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    auto bad = vtkSmartPointer<vtkPolyData>::New();
    bad->DeepCopy(points);
    txktest::AddArrayOfLength(bad->GetPointData(), "Short", 7);
    ExpectOneError(f, bad, image, "Point array 'Short' has 7 tuples for 20 points");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    f->SetMethod(vtkTxkProbeVolumeTexture::MIP_TRILINEAR);
    f->SetFootprintSource(vtkTxkProbeVolumeTexture::JACOBIAN_ARRAY);
    f->SetFootprintArrayName("nothere");
    ExpectOneError(f, points, image, "nothere");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    f->SetMethod(vtkTxkProbeVolumeTexture::MIP_TRILINEAR);
    f->SetFootprintSource(vtkTxkProbeVolumeTexture::JACOBIAN_ARRAY);
    f->SetFootprintArrayName("three");
    auto withArray = vtkSmartPointer<vtkPolyData>::New();
    withArray->DeepCopy(points);
    vtkNew<vtkDoubleArray> three;
    three->SetName("three");
    three->SetNumberOfComponents(3);
    three->SetNumberOfTuples(points->GetNumberOfPoints());
    three->Fill(1.0);
    withArray->GetPointData()->AddArray(three);
    ExpectOneError(f, withArray, image, "needs 9");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    f->SetMethod(vtkTxkProbeVolumeTexture::MIP_TRILINEAR);
    f->SetSampleSpacing(-1.0);
    ExpectOneError(f, points, image, "SampleSpacing");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    vtkNew<vtkMultiBlockDataSet> none;
    ExpectOneError(f, points, none, "empty");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    auto bricks = Bricks(image, 0.0, false);
    vtkImageData::SafeDownCast(bricks->GetBlock(0))->SetExtent(3, 10, 0, 7, 0, 7);
    ExpectOneError(f, points, bricks, "multiple of 8");
  }
  {
    // A brick whose scalars have fewer (or more) tuples than its 512 points: it was read past its
    // array's end.
    auto wide = Volume<vtkFloatArray>(16, 8, 8, 1, false);
    for (vtkIdType tuples : { 1, 511, 513 })
    {
      vtkNew<vtkTxkProbeVolumeTexture> f;
      auto bricks = Bricks(wide, 0.0, false);
      vtkDataArray* scalars = vtkImageData::SafeDownCast(bricks->GetBlock(1))->GetPointData()->GetScalars();
      scalars->SetNumberOfTuples(tuples);
      ExpectOneError(f, Points(wide, 20, 0.0, 5), bricks,
        "brick 1's scalars '" + std::string(scalars->GetName()) + "' have " + std::to_string(tuples) +
          " tuples for 512 points");
    }
  }
  {
    // a good run after a bad one works again (nothing cached from the failure)
    vtkNew<vtkTxkProbeVolumeTexture> f;
    TxkMessageCatcher catcher;
    auto out = Probe(f, points, image);
    EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    EXPECT_EQ(out->GetNumberOfPoints(), 20);
  }
}

// A level-set-like volume: bricks x in [8,16) read -3 (the inside), the background is 3. The
// sparse form leaves that brick out and lists it as an inactive tile, as vtkTxkOpenVDBReader does.
TEST(TxkProbeVolumeTexture, TilesGiveInactiveBricksTheirValue)
{
  auto image = Volume<vtkFloatArray>(24, 16, 8, 1, false);
  image->SetExtent(0, 23, 0, 15, 0, 7);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  auto withoutInside = vtkSmartPointer<vtkImageData>::New();
  withoutInside->DeepCopy(image);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 8; i < 16; ++i)
      {
        values->SetComponent((k * 16 + j) * 24 + i, 0, -3.0);
        withoutInside->GetPointData()->GetScalars()->SetComponent((k * 16 + j) * 24 + i, 0, 3.0);
      }
  auto bricks = Bricks(withoutInside, 3.0, true);
  ASSERT_EQ(bricks->GetNumberOfBlocks(), 4u); // the 2 x 2 bricks of x in [0,8) and [16,24)
  // Own field data (a shallow copy would share the bricks' field data object).
  const auto copyOf = [&]() {
    auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    blocks->ShallowCopy(bricks);
    vtkNew<vtkFieldData> fieldData;
    fieldData->DeepCopy(bricks->GetFieldData());
    blocks->SetFieldData(fieldData);
    return blocks;
  };
  auto tiled = copyOf();
  vtkNew<vtkDoubleArray> tiles;
  tiles->SetName("TxkTiles");
  tiles->SetNumberOfComponents(7);
  const double tile[7] = { 8, 0, 0, 15, 15, 7, -3.0 }; // one 8x16x8 tile: two bricks
  tiles->InsertNextTuple(tile);
  const double outside[7] = { -64, -64, -64, -57, -57, -57, 9.0 }; // off the domain: ignored
  tiles->InsertNextTuple(outside);
  tiled->GetFieldData()->AddArray(tiles);

  auto points = Points(image, 800, 0.5, 21);
  for (int method : { vtkTxkProbeVolumeTexture::NEAREST, vtkTxkProbeVolumeTexture::TRILINEAR,
         vtkTxkProbeVolumeTexture::MIP_TRILINEAR })
  {
    vtkNew<vtkTxkProbeVolumeTexture> dense, sparse, untiled;
    for (vtkTxkProbeVolumeTexture* f : { dense.Get(), sparse.Get(), untiled.Get() })
    {
      f->SetMethod(method);
      f->SetSampleSpacing(method == vtkTxkProbeVolumeTexture::MIP_TRILINEAR ? 1.5 : 1.0);
    }
    auto a = Probe(dense, points, image);
    auto b = Probe(sparse, points, tiled);
    auto c = Probe(untiled, points, bricks);
    ASSERT_NE(Result(b), nullptr);
    int differ = 0;
    for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
    {
      if (method != vtkTxkProbeVolumeTexture::MIP_TRILINEAR)
      {
        // level 0: the tiled sparse volume is the dense image
        ASSERT_EQ(Result(a)->GetComponent(id, 0), Result(b)->GetComponent(id, 0)) << method << " " << id;
      }
      differ += Result(b)->GetComponent(id, 0) != Result(c)->GetComponent(id, 0);
    }
    EXPECT_GT(differ, 100) << method; // without the tiles, the inside would read +3
  }
  // On the mip levels the inside stays -3 (inactive children of one value keep it).
  vtkNew<vtkPoints> centre;
  centre->InsertNextPoint(image->GetOrigin()[0] + 11.5 * image->GetSpacing()[0],
    image->GetOrigin()[1] + 7.5 * image->GetSpacing()[1], image->GetOrigin()[2] + 3.5 * image->GetSpacing()[2]);
  vtkNew<vtkPolyData> one;
  one->SetPoints(centre);
  vtkNew<vtkTxkProbeVolumeTexture> mip;
  mip->SetMethod(vtkTxkProbeVolumeTexture::MIP_TRILINEAR);
  mip->SetSampleSpacing(2.0 * image->GetSpacing()[0]); // level 1 along x
  auto probed = Probe(mip, one, tiled);
  EXPECT_FLOAT_EQ(Result(probed)->GetComponent(0, 0), -3.0);
  auto* tileBricks = vtkIdTypeArray::SafeDownCast(probed->GetFieldData()->GetArray("TxkPyramidTileBricks"));
  ASSERT_NE(tileBricks, nullptr);
  EXPECT_EQ(tileBricks->GetValue(0), 2); // level 0: the two bricks under the tile

  // Bad tile lists: one error each, empty output.
  const auto withTiles = [&](int components, const std::vector<double>& tuple) {
    auto blocks = copyOf();
    vtkNew<vtkDoubleArray> array;
    array->SetName("TxkTiles");
    array->SetNumberOfComponents(components);
    array->InsertNextTuple(tuple.data());
    blocks->GetFieldData()->AddArray(array);
    return blocks;
  };
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    ExpectOneError(f, points, withTiles(6, { 8, 0, 0, 15, 15, 7 }), "components");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    ExpectOneError(f, points, withTiles(7, { 9, 0, 0, 15, 15, 7, -3 }), "whole 8x8x8 bricks");
  }
  {
    vtkNew<vtkTxkProbeVolumeTexture> f;
    ExpectOneError(f, points, withTiles(7, { 8, 0, 0, 15, 15, 7, std::nan("") }), "non-finite");
  }
}

} // namespace
