// The automatic frames (vtkTxkAutomaticFrame) of the plane, cylinder and two-stage maps on a mesh
// scaled by powers of two from 2^-700 (about 1e-211) to 2^1000 (about 1e301): scaling by a power
// of two is exact, and these maps do not depend on the size, so every scale must give the
// texture coordinates of size 1. Their area-weighted moments grow with the size's fourth power:
// before the frame measured such meshes scaled, it failed beyond about 1e77 (and the plane map
// below about 1e-90) with "its points are coincident or colinear".
#include "TxkMessageCatcher.h"

#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToPlane.h"
#include "vtkTxkTwoStageTextureMap.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace
{

// An ellipsoid with three different axes (so that its principal frame is well defined), skewed,
// off the origin, and scaled by 2^exponent.
vtkSmartPointer<vtkPolyData> Ellipsoid(int exponent)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.3, -0.2, 0.7);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(9);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(sphere->GetOutput());
  mesh->GetPointData()->Initialize();
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
  {
    double p[3];
    points->GetPoint(id, p);
    const double q[3] = { p[0] + 0.3 * p[1], 2.0 * p[1] - 0.1 * p[2], 3.0 * p[2] + 0.2 * p[0] };
    points->SetPoint(id, std::ldexp(q[0], exponent), std::ldexp(q[1], exponent),
      std::ldexp(q[2], exponent));
  }
  return mesh;
}

// A 5 x 4 x 1 image scaled by 2^exponent (origin and spacing): the automatic frame measures
// images through a copy with scaled origin and spacing.
vtkSmartPointer<vtkImageData> Image(int exponent)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 4, 1);
  image->SetOrigin(std::ldexp(1.5, exponent), std::ldexp(-0.25, exponent), std::ldexp(3.0, exponent));
  image->SetSpacing(std::ldexp(0.5, exponent), std::ldexp(0.75, exponent), 1.0);
  return image;
}

using MakeFilter = std::function<vtkSmartPointer<vtkTxkTextureMapFilter>()>;

// The filter's texture coordinates for the input, with no error.
vtkSmartPointer<vtkDataArray> TCoordsOf(const MakeFilter& make, vtkDataSet* input, const std::string& what)
{
  vtkSmartPointer<vtkTxkTextureMapFilter> filter = make();
  filter->SetInputData(input);
  filter->SetOutputPrecision(vtkTxkTextureMapFilter::DOUBLE_PRECISION);
  TxkMessageCatcher catcher;
  filter->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << what << ": " << catcher.AllErrors();
  vtkDataArray* tcoords = filter->GetOutput()->GetPointData()->GetTCoords();
  EXPECT_NE(tcoords, nullptr) << what;
  return tcoords;
}

// Periodic u (cylinders, spheres) may wrap: distances are taken modulo 1 as well.
double Difference(double a, double b)
{
  const double d = std::abs(a - b);
  return std::min(d, std::abs(1.0 - d));
}

void ExpectSameAtEveryScale(const MakeFilter& make, const std::string& name,
  const std::function<vtkSmartPointer<vtkDataSet>(int)>& input)
{
  const vtkSmartPointer<vtkDataArray> reference = TCoordsOf(make, input(0), name + " at 2^0");
  ASSERT_NE(reference, nullptr);
  for (const int exponent : { -700, -400, -300, -130, 130, 300, 400, 700, 1000 })
  {
    const std::string what = name + " at 2^" + std::to_string(exponent);
    const vtkSmartPointer<vtkDataArray> tcoords = TCoordsOf(make, input(exponent), what);
    ASSERT_NE(tcoords, nullptr) << what;
    ASSERT_EQ(tcoords->GetNumberOfTuples(), reference->GetNumberOfTuples()) << what;
    double worst = 0.0;
    for (vtkIdType id = 0; id < tcoords->GetNumberOfTuples(); ++id)
    {
      for (int c = 0; c < 2; ++c)
      {
        worst = std::max(worst, Difference(tcoords->GetComponent(id, c), reference->GetComponent(id, c)));
      }
    }
    // Between 2^-400 and 2^400 nothing is rescaled inside the mappings: the same bits.
    EXPECT_LE(worst, std::abs(exponent) < 400 ? 0.0 : 1e-14) << what;
  }
}

vtkSmartPointer<vtkDataSet> EllipsoidAt(int exponent)
{
  return Ellipsoid(exponent);
}

TEST(TxkAutomaticFrameScales, PlaneMapOnMeshesAndImages)
{
  const MakeFilter plane = [] {
    auto map = vtkSmartPointer<vtkTxkTextureMapToPlane>::New();
    map->SetPlaneMode(vtkTxkTextureMapToPlane::LEAST_SQUARES);
    return vtkSmartPointer<vtkTxkTextureMapFilter>(map);
  };
  ExpectSameAtEveryScale(plane, "plane", EllipsoidAt);
  ExpectSameAtEveryScale(plane, "plane on an image", [](int exponent) {
    return vtkSmartPointer<vtkDataSet>(Image(exponent));
  });
}

TEST(TxkAutomaticFrameScales, CylinderMap)
{
  const MakeFilter cylinder = [] {
    return vtkSmartPointer<vtkTxkTextureMapFilter>(vtkSmartPointer<vtkTxkTextureMapToCylinder>::New());
  };
  ExpectSameAtEveryScale(cylinder, "cylinder", EllipsoidAt);
}

TEST(TxkAutomaticFrameScales, TwoStageMapOnEveryShapeAndSizeFreeProjection)
{
  // REFLECTED_RAY is left out: its view point does not scale with the mesh.
  const char* shapes[] = { "plane", "cylinder", "sphere", "box" };
  const char* projections[] = { "object normal", "intermediate normal", "centroid ray" };
  for (int shape = vtkTxkTwoStageTextureMap::PLANE; shape <= vtkTxkTwoStageTextureMap::BOX; ++shape)
  {
    for (int projection = vtkTxkTwoStageTextureMap::OBJECT_NORMAL;
         projection <= vtkTxkTwoStageTextureMap::CENTROID_RAY; ++projection)
    {
      const MakeFilter twoStage = [shape, projection] {
        auto map = vtkSmartPointer<vtkTxkTwoStageTextureMap>::New();
        map->SetIntermediateSurface(shape);
        map->SetProjection(projection);
        return vtkSmartPointer<vtkTxkTextureMapFilter>(map);
      };
      ExpectSameAtEveryScale(twoStage,
        std::string("two-stage ") + shapes[shape] + ", " + projections[projection], EllipsoidAt);
    }
  }
}

} // namespace
