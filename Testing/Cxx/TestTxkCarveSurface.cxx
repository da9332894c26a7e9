// vtkTxkCarveSurface: the carved solid's boundary is closed, lies on the isosurface or on the cut,
// has outward normals (the cut faces' normals are the tools' normals), the carving function is
// evaluated only inside the object, and bad input gives one error and an empty output.
#include "TxkMessageCatcher.h"

#include "vtkTxkCarveSurface.h"

#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
const double Centre[3] = { 100.0, -50.0, 20.0 }; // away from the origin

// density = 10 - distance from Centre, on a 25^3 grid of spacing 0.5 around it: the isosurface
// at 5 is the sphere of radius 5.
vtkSmartPointer<vtkImageData> RadialVolume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(25, 25, 25);
  image->SetSpacing(0.5, 0.5, 0.5);
  image->SetOrigin(Centre[0] - 6.0, Centre[1] - 6.0, Centre[2] - 6.0);
  vtkNew<vtkFloatArray> density;
  density->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double p[3];
    image->GetPoint(id, p);
    const double r = std::sqrt((p[0] - Centre[0]) * (p[0] - Centre[0]) +
      (p[1] - Centre[1]) * (p[1] - Centre[1]) + (p[2] - Centre[2]) * (p[2] - Centre[2]));
    density->SetValue(id, static_cast<float>(10.0 - r));
  }
  image->GetPointData()->SetScalars(density);
  return image;
}

vtkIdType BoundaryEdges(vtkPolyData* surface)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(surface);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfCells();
}

double Radius(const double p[3])
{
  return std::sqrt((p[0] - Centre[0]) * (p[0] - Centre[0]) + (p[1] - Centre[1]) * (p[1] - Centre[1]) +
    (p[2] - Centre[2]) * (p[2] - Centre[2]));
}
} // namespace

TEST(CarveSurface, UncutIsTheClosedIsosurfaceWithOutwardNormals)
{
  vtkNew<vtkTxkCarveSurface> carve;
  carve->SetInputData(RadialVolume());
  carve->SetIsoValue(5.0);
  carve->Update();
  vtkPolyData* surface = carve->GetOutput();
  ASSERT_GT(surface->GetNumberOfPoints(), 200);
  EXPECT_EQ(BoundaryEdges(surface), 0);
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  for (vtkIdType id = 0; id < surface->GetNumberOfPoints(); ++id)
  {
    double p[3], n[3];
    surface->GetPoint(id, p);
    normals->GetTuple(id, n);
    // Linear interpolation of 10 - r along voxel edges: within a few hundredths of r = 5.
    EXPECT_NEAR(Radius(p), 5.0, 0.03);
    const double r = Radius(p);
    const double outward = (n[0] * (p[0] - Centre[0]) + n[1] * (p[1] - Centre[1]) + n[2] * (p[2] - Centre[2])) / r;
    EXPECT_GT(outward, 0.95);
  }
  EXPECT_EQ(carve->GetNumberOfCarvingEvaluations(), 0); // no tool
  EXPECT_EQ(carve->GetNumberOfVoxels(), 25 * 25 * 25);
}

TEST(CarveSurface, PlaneCutGivesAClosedSolidWithAFlatCap)
{
  vtkSmartPointer<vtkImageData> volume = RadialVolume();
  vtkNew<vtkPlane> plane; // keeps x >= Centre.x + 1.25 (between grid planes)
  plane->SetOrigin(Centre[0] + 1.25, 0.0, 0.0);
  plane->SetNormal(1.0, 0.0, 0.0);
  vtkNew<vtkTxkCarveSurface> carve;
  carve->SetInputData(volume);
  carve->SetIsoValue(5.0);
  carve->SetCarvingFunction(plane);
  carve->Update();
  vtkPolyData* surface = carve->GetOutput();
  ASSERT_GT(surface->GetNumberOfPoints(), 100);
  EXPECT_EQ(BoundaryEdges(surface), 0); // the cap closes the cut
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  long capPoints = 0;
  for (vtkIdType id = 0; id < surface->GetNumberOfPoints(); ++id)
  {
    double p[3], n[3];
    surface->GetPoint(id, p);
    normals->GetTuple(id, n);
    EXPECT_GE(p[0], Centre[0] + 1.25 - 1e-4);
    EXPECT_LE(Radius(p), 5.0 + 0.03);
    if (std::abs(p[0] - (Centre[0] + 1.25)) < 1e-4)
    {
      ++capPoints;
      // On the cap (away from its rim, where the normals bend to meet the sphere's): -x.
      if (Radius(p) < 3.5)
      {
        EXPECT_NEAR(n[0], -1.0, 5e-3);
      }
    }
    else if (p[0] > Centre[0] + 1.25 + 0.5)
    {
      // More than a voxel from the cut: the sphere. (Within a voxel of it the sampled minimum
      // rounds the rim where the sphere and the cap meet.)
      EXPECT_NEAR(Radius(p), 5.0, 0.03);
    }
  }
  EXPECT_GT(capPoints, 30);
  // The tool is evaluated only where the density reaches the isovalue (inside the sphere).
  vtkDataArray* density = volume->GetPointData()->GetScalars();
  vtkIdType inside = 0;
  for (vtkIdType id = 0; id < density->GetNumberOfTuples(); ++id)
  {
    inside += density->GetComponent(id, 0) >= 5.0 ? 1 : 0;
  }
  EXPECT_EQ(carve->GetNumberOfCarvingEvaluations(), inside);
  EXPECT_LT(inside, carve->GetNumberOfVoxels() / 2);
}

TEST(CarveSurface, NothingToShowIsAnEmptySurfaceNotAnError)
{
  TxkMessageCatcher catcher;
  vtkNew<vtkTxkCarveSurface> carve;
  carve->SetInputData(RadialVolume());
  carve->SetIsoValue(50.0); // above every density
  carve->Update();
  EXPECT_EQ(carve->GetOutput()->GetNumberOfPoints(), 0);
  vtkNew<vtkPlane> plane; // cuts everything away
  plane->SetOrigin(Centre[0] + 100.0, 0.0, 0.0);
  plane->SetNormal(1.0, 0.0, 0.0);
  carve->SetIsoValue(5.0);
  carve->SetCarvingFunction(plane);
  carve->Update();
  EXPECT_EQ(carve->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
}

TEST(CarveSurface, BadInputGivesOneErrorAndAnEmptyOutput)
{
  auto expectError = [](vtkTxkCarveSurface* carve, const char* words) {
    TxkMessageCatcher catcher;
    carve->Modified();
    carve->Update();
    ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
    EXPECT_NE(catcher.Errors()[0].find(words), std::string::npos) << catcher.Errors()[0];
    EXPECT_EQ(carve->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(carve->GetOutput()->GetNumberOfCells(), 0);
  };
  {
    vtkNew<vtkImageData> empty;
    vtkNew<vtkTxkCarveSurface> carve;
    carve->SetInputData(empty);
    expectError(carve, "empty");
  }
  {
    vtkSmartPointer<vtkImageData> volume = RadialVolume();
    vtkFloatArray::SafeDownCast(volume->GetPointData()->GetScalars())
      ->SetValue(7, std::numeric_limits<float>::quiet_NaN());
    vtkNew<vtkTxkCarveSurface> carve;
    carve->SetInputData(volume);
    expectError(carve, "Density 7");
  }
  {
    vtkNew<vtkImageData> rgb;
    rgb->SetDimensions(4, 4, 4);
    rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    vtkNew<vtkTxkCarveSurface> carve;
    carve->SetInputData(rgb);
    expectError(carve, "3 components");
  }
  {
    vtkNew<vtkTxkCarveSurface> carve;
    carve->SetInputData(RadialVolume());
    carve->SetIsoValue(std::numeric_limits<double>::infinity());
    expectError(carve, "IsoValue");
  }
  {
    // Every point NaN, though no density is: the surface's points and normals were NaN.
    vtkSmartPointer<vtkImageData> volume = RadialVolume();
    volume->SetSpacing(std::numeric_limits<double>::quiet_NaN(), 1.0, 1.0);
    vtkNew<vtkTxkCarveSurface> carve;
    carve->SetInputData(volume);
    expectError(carve, "spacing nan, 1, 1");
  }
  {
    // One slice: the contouring refused it, with only the pipeline's "returned failure".
    vtkNew<vtkImageData> slice;
    slice->SetDimensions(2, 1, 4);
    slice->AllocateScalars(VTK_FLOAT, 1);
    vtkFloatArray::SafeDownCast(slice->GetPointData()->GetScalars())->FillValue(200.0f);
    vtkNew<vtkTxkCarveSurface> carve;
    carve->SetInputData(slice);
    expectError(carve, "2 x 1 x 4 samples");
  }
  {
    // Coincident samples along x: the surface's normals were NaN.
    vtkSmartPointer<vtkImageData> volume = RadialVolume();
    volume->SetSpacing(0.0, 1.0, 1.0);
    vtkNew<vtkTxkCarveSurface> carve;
    carve->SetInputData(volume);
    expectError(carve, "spacing is 0, 1, 1");
  }
}
