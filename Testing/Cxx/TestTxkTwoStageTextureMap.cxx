// vtkTxkTwoStageTextureMap: the two-stage projections against the direct mappings and against
// hand-computed reflections, automatic placement, seams, and bad input.
#include "TxkMessageCatcher.h"

#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToSphere.h"
#include "vtkTxkTwoStageTextureMap.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{

constexpr double Pi = 3.14159265358979323846;
const double Centre[3] = { 0.3, -0.2, 0.1 };

vtkSmartPointer<vtkPolyData> SphereMesh(double radius = 0.7)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(Centre[0], Centre[1], Centre[2]);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(13);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere->GetOutput());
  return copy;
}

// A cylinder of radius 2 about the z line through Centre, v = 0..1 over z = Centre.z -1 .. +1.
void PlaceCylinder(vtkTxkTwoStageTextureMap* map)
{
  map->SetIntermediateSurfaceToCylinder();
  map->AutomaticPlacementOff();
  map->SetCenter(Centre[0], Centre[1], Centre[2]);
  map->SetAxis(0, 0, 1);
  map->SetReferenceDirection(1, 0, 0);
  map->SetRadius(2.0);
  map->SetHeight(2.0);
  map->SetSeamMode(vtkTxkTwoStageTextureMap::NO_SPLIT);
  map->SetOutputPrecision(vtkTxkTwoStageTextureMap::DOUBLE_PRECISION);
}

// The same cylinder through the direct (one-stage) cylinder filter.
vtkSmartPointer<vtkDataArray> DirectCylinderMap(vtkPolyData* mesh)
{
  vtkNew<vtkTxkTextureMapToCylinder> direct;
  direct->SetInputData(mesh);
  direct->AutomaticFrameOff();
  direct->SetBase(Centre[0], Centre[1], Centre[2] - 1.0);
  direct->SetAxis(0, 0, 1);
  direct->SetReferenceDirection(1, 0, 0);
  direct->SetHeight(2.0);
  direct->SetSeamMode(vtkTxkTextureMapToCylinder::NO_SPLIT);
  direct->SetOutputPrecision(vtkTxkTextureMapToCylinder::DOUBLE_PRECISION);
  direct->Update();
  return direct->GetOutput()->GetPointData()->GetTCoords();
}

vtkDataArray* MissFlags(vtkDataSet* out)
{
  return out->GetPointData()->GetArray("TwoStageMiss");
}

bool OnAxis(const double p[3])
{
  return std::hypot(p[0] - Centre[0], p[1] - Centre[1]) < 1e-12;
}

TEST(TxkTwoStageTextureMap, IntermediateNormalOnACylinderIsTheDirectCylinderMap)
{
  auto mesh = SphereMesh();
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  PlaceCylinder(map);
  map->SetProjection(vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL);
  map->Update();
  vtkDataSet* out = map->GetOutput();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  auto direct = DirectCylinderMap(mesh);
  ASSERT_NE(tc, nullptr);
  ASSERT_NE(direct, nullptr);
  ASSERT_EQ(tc->GetNumberOfTuples(), mesh->GetNumberOfPoints());
  ASSERT_NE(MissFlags(out), nullptr);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    EXPECT_NEAR(tc->GetComponent(id, 0), direct->GetComponent(id, 0), 1e-12) << id;
    EXPECT_NEAR(tc->GetComponent(id, 1), direct->GetComponent(id, 1), 1e-12) << id;
    EXPECT_EQ(MissFlags(out)->GetComponent(id, 0), 0.0);
  }
}

TEST(TxkTwoStageTextureMap, CentroidRayFromTheCentreKeepsTheAngleAndScalesTheHeight)
{
  auto mesh = SphereMesh();
  auto direct = DirectCylinderMap(mesh);
  for (int mode : { vtkTxkTwoStageTextureMap::AREA_WEIGHTED_CENTROID,
         vtkTxkTwoStageTextureMap::BOUNDING_BOX })
  {
    vtkNew<vtkTxkTwoStageTextureMap> map;
    map->SetInputData(mesh);
    PlaceCylinder(map);
    map->SetProjection(vtkTxkTwoStageTextureMap::CENTROID_RAY);
    map->SetCentroidMode(mode); // both are the sphere's centre
    map->Update();
    vtkDataSet* out = map->GetOutput();
    vtkDataArray* tc = out->GetPointData()->GetTCoords();
    ASSERT_NE(tc, nullptr);
    int axisPoints = 0;
    for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
    {
      const double* p = mesh->GetPoint(id);
      if (OnAxis(p))
      {
        // The ray from the centre runs along the axis and never meets the wall: flagged fallback,
        // which is the radial projection, so it still agrees with the direct map.
        ++axisPoints;
        EXPECT_EQ(MissFlags(out)->GetComponent(id, 0), 1.0);
        EXPECT_NEAR(tc->GetComponent(id, 0), direct->GetComponent(id, 0), 1e-9);
        EXPECT_NEAR(tc->GetComponent(id, 1), direct->GetComponent(id, 1), 1e-9);
        continue;
      }
      EXPECT_EQ(MissFlags(out)->GetComponent(id, 0), 0.0);
      // Same angle as the direct map (up to the wrap at u = 0 ~ 1) ...
      const double du = std::abs(tc->GetComponent(id, 0) - direct->GetComponent(id, 0));
      EXPECT_NEAR(std::min(du, 1.0 - du), 0.0, 1e-9) << id;
      // ... and the height where the ray from the centre reaches radius 2: z * 2 / rho.
      const double rho = std::hypot(p[0] - Centre[0], p[1] - Centre[1]);
      const double zHit = (p[2] - Centre[2]) * 2.0 / rho;
      EXPECT_NEAR(tc->GetComponent(id, 1), (zHit + 1.0) / 2.0, 1e-9) << id;
    }
    EXPECT_EQ(axisPoints, 2); // the two poles of the sphere mesh
  }
}

TEST(TxkTwoStageTextureMap, ObjectNormalOnAConcentricSphereIsTheDirectSphereMap)
{
  auto mesh = SphereMesh();
  ASSERT_NE(mesh->GetPointData()->GetNormals(), nullptr);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->SetIntermediateSurfaceToSphere();
  map->AutomaticPlacementOff();
  map->SetCenter(Centre[0], Centre[1], Centre[2]);
  map->SetAxis(0, 0, 1);
  map->SetReferenceDirection(1, 0, 0);
  map->SetRadius(3.0);
  map->SetProjection(vtkTxkTwoStageTextureMap::OBJECT_NORMAL);
  map->SetSeamMode(vtkTxkTwoStageTextureMap::NO_SPLIT);
  map->SetOutputPrecision(vtkTxkTwoStageTextureMap::DOUBLE_PRECISION);
  map->Update();

  vtkNew<vtkTxkTextureMapToSphere> direct;
  direct->SetInputData(mesh);
  direct->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  direct->SetCenter(Centre[0], Centre[1], Centre[2]);
  direct->SetPolarAxis(0, 0, 1);
  direct->SetReferenceDirection(1, 0, 0);
  direct->SetSeamMode(vtkTxkTextureMapToSphere::NO_SPLIT);
  direct->SetOutputPrecision(vtkTxkTextureMapToSphere::DOUBLE_PRECISION);
  direct->Update();

  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  vtkDataArray* expected = direct->GetOutput()->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  ASSERT_NE(expected, nullptr);
  ASSERT_EQ(tc->GetNumberOfTuples(), expected->GetNumberOfTuples());
  for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
  {
    // vtkSphereSource's normals are stored as float: the hit direction agrees to float precision.
    const double du = std::abs(tc->GetComponent(id, 0) - expected->GetComponent(id, 0));
    EXPECT_NEAR(std::min(du, 1.0 - du), 0.0, 1e-6) << id;
    EXPECT_NEAR(tc->GetComponent(id, 1), expected->GetComponent(id, 1), 1e-6) << id;
    EXPECT_EQ(MissFlags(map->GetOutput())->GetComponent(id, 0), 0.0);
  }
}

TEST(TxkTwoStageTextureMap, ComputesMissingNormalsOfPolyData)
{
  auto mesh = SphereMesh();
  mesh->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->SetIntermediateSurfaceToSphere();
  map->AutomaticPlacementOff();
  map->SetCenter(Centre[0], Centre[1], Centre[2]);
  map->SetRadius(3.0);
  map->SetProjection(vtkTxkTwoStageTextureMap::OBJECT_NORMAL);
  map->SetSeamMode(vtkTxkTwoStageTextureMap::NO_SPLIT);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkDataSet* out = map->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  ASSERT_NE(out->GetPointData()->GetNormals(), nullptr);
  // Computed normals of a fine sphere are close to radial: v close to phi/pi of the point.
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    const double* p = mesh->GetPoint(id);
    const double phi = std::acos(std::clamp((p[2] - Centre[2]) / 0.7, -1.0, 1.0));
    EXPECT_NEAR(tc->GetComponent(id, 1), phi / Pi, 0.02) << id;
    EXPECT_EQ(MissFlags(out)->GetComponent(id, 0), 0.0);
  }
}

// A 2x2 square in z = 0 facing +z, under the plane z = 5 that holds the texture on [-5,5]².
vtkSmartPointer<vtkPolyData> FloorSquare()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1, -1, 0);
  plane->SetPoint1(1, -1, 0);
  plane->SetPoint2(-1, 1, 0);
  plane->SetResolution(4, 4);
  plane->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(plane->GetOutput());
  return copy;
}

void PlaceCeiling(vtkTxkTwoStageTextureMap* map)
{
  map->SetIntermediateSurfaceToPlane();
  map->AutomaticPlacementOff();
  map->SetCenter(0, 0, 5);
  map->SetAxis(0, 0, 1);
  map->SetReferenceDirection(1, 0, 0);
  map->SetSize(10, 10, 1);
  map->SetProjection(vtkTxkTwoStageTextureMap::REFLECTED_RAY);
  map->SetOutputPrecision(vtkTxkTwoStageTextureMap::DOUBLE_PRECISION);
}

TEST(TxkTwoStageTextureMap, ReflectedRayOnAPlaneAsComputedByHand)
{
  auto mesh = FloorSquare();
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  PlaceCeiling(map);
  map->SetViewPoint(-3, 0, 3);
  map->Update();
  vtkDataSet* out = map->GetOutput();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    // View (x+3, y, -3) reflected about +z is (x+3, y, 3); from (x, y, 0) it reaches z = 5 after
    // 5/3 of it: at ((8x + 15)/3, 8y/3), and the plane's corner is (-5, -5), its size 10.
    const double* p = mesh->GetPoint(id);
    const double hx = (8.0 * p[0] + 15.0) / 3.0, hy = 8.0 * p[1] / 3.0;
    EXPECT_NEAR(tc->GetComponent(id, 0), (hx + 5.0) / 10.0, 1e-12) << id;
    EXPECT_NEAR(tc->GetComponent(id, 1), (hy + 5.0) / 10.0, 1e-12) << id;
    EXPECT_EQ(MissFlags(out)->GetComponent(id, 0), 0.0);
  }
}

TEST(TxkTwoStageTextureMap, ReflectedRaysAwayFromThePlaneFallBackAndAreFlagged)
{
  auto mesh = FloorSquare();
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  PlaceCeiling(map);
  map->SetViewPoint(-3, 0, -3); // from below: every reflection points down, away from z = 5
  map->Update();
  vtkDataSet* out = map->GetOutput();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    const double* p = mesh->GetPoint(id);
    EXPECT_EQ(MissFlags(out)->GetComponent(id, 0), 1.0);
    EXPECT_NEAR(tc->GetComponent(id, 0), (p[0] + 5.0) / 10.0, 1e-12); // the foot of the normal
    EXPECT_NEAR(tc->GetComponent(id, 1), (p[1] + 5.0) / 10.0, 1e-12);
  }
}

TEST(TxkTwoStageTextureMap, AutomaticCylinderSpansTheObjectsLength)
{
  // An ellipsoid three times as long along z: the automatic axis is z, v covers 0..1 exactly.
  auto mesh = SphereMesh(1.0);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    double p[3];
    mesh->GetPoint(id, p);
    p[2] = Centre[2] + 3.0 * (p[2] - Centre[2]);
    mesh->GetPoints()->SetPoint(id, p);
  }
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->SetProjection(vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL);
  map->Update();
  vtkDataSet* out = map->GetOutput();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  double vMin = 1e9, vMax = -1e9;
  for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
  {
    vMin = std::min(vMin, tc->GetComponent(id, 1));
    vMax = std::max(vMax, tc->GetComponent(id, 1));
  }
  EXPECT_NEAR(std::min(vMin, 1.0 - vMax), 0.0, 1e-6); // v runs from 0 to 1 (or 1 to 0 if -z)
  EXPECT_NEAR(std::max(vMin, 1.0 - vMax), 0.0, 1e-6);
}

TEST(TxkTwoStageTextureMap, SplitsTheCylinderSeamAndCarriesTheMissFlags)
{
  auto mesh = SphereMesh();
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  PlaceCylinder(map);
  map->SetSeamMode(vtkTxkTwoStageTextureMap::SPLIT_SEAM);
  map->Update();
  vtkPolyData* out = map->GetPolyDataOutput();
  ASSERT_NE(out, nullptr);
  EXPECT_GT(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  ASSERT_NE(MissFlags(out), nullptr);
  EXPECT_EQ(MissFlags(out)->GetNumberOfTuples(), out->GetNumberOfPoints());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, ids);
    double lo = 1e9, hi = -1e9;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      lo = std::min(lo, tc->GetComponent(ids->GetId(k), 0));
      hi = std::max(hi, tc->GetComponent(ids->GetId(k), 0));
    }
    EXPECT_LE(hi - lo, 0.5) << "cell " << c << " spans the seam";
  }
}

TEST(TxkTwoStageTextureMap, BoxIntermediateAroundACubeUsesTheAtlas)
{
  // Points on the faces of the box [-1,1]³ map to their face's atlas cell.
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(1, 0.5, -0.5);  // +X
  points->InsertNextPoint(-0.5, 0.2, 1);  // +Z
  points->InsertNextPoint(0.1, -1, 0.3);  // -Y
  mesh->SetPoints(points);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->SetIntermediateSurfaceToBox();
  map->AutomaticPlacementOff();
  map->SetSize(2, 2, 2);
  map->SetProjection(vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL);
  map->SetOutputPrecision(vtkTxkTwoStageTextureMap::DOUBLE_PRECISION);
  map->Update();
  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  // +X: a along +Y, b along +Z, cell (0, 0).
  EXPECT_NEAR(tc->GetComponent(0, 0), (0.0 + 0.75) / 3.0, 1e-12);
  EXPECT_NEAR(tc->GetComponent(0, 1), (0.0 + 0.25) / 2.0, 1e-12);
  // +Z: a along +X, b along +Y, cell (2, 0).
  EXPECT_NEAR(tc->GetComponent(1, 0), (2.0 + 0.25) / 3.0, 1e-12);
  EXPECT_NEAR(tc->GetComponent(1, 1), (0.0 + 0.6) / 2.0, 1e-12);
  // -Y: a along +X, b along +Z, cell (1, 1).
  EXPECT_NEAR(tc->GetComponent(2, 0), (1.0 + 0.55) / 3.0, 1e-12);
  EXPECT_NEAR(tc->GetComponent(2, 1), (1.0 + 0.65) / 2.0, 1e-12);
}

TEST(TxkTwoStageTextureMap, MapsImageDataWithoutNormalsByIntermediateNormal)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 3);
  image->SetOrigin(-1, -1, -1);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(image);
  map->SetIntermediateSurfaceToSphere();
  map->AutomaticPlacementOff();
  map->SetProjection(vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkImageData* out = vtkImageData::SafeDownCast(map->GetOutput());
  ASSERT_NE(out, nullptr);
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
  {
    EXPECT_TRUE(std::isfinite(tc->GetComponent(id, 0)) && std::isfinite(tc->GetComponent(id, 1)));
  }
  // Point 13 is the centre: documented to go to the Reference direction, the equator's u = 0.
  EXPECT_NEAR(tc->GetComponent(13, 0), 0.0, 1e-7);
  EXPECT_NEAR(tc->GetComponent(13, 1), 0.5, 1e-7);
}

// ---- bad input: exactly one clear error and an empty output ----

void ExpectOneErrorAndEmptyOutput(vtkTxkTwoStageTextureMap* map, const char* wordInMessage)
{
  TxkMessageCatcher catcher;
  map->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find(wordInMessage), std::string::npos) << catcher.Errors()[0];
  EXPECT_EQ(map->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(map->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(map->GetOutput()->GetPointData()->GetTCoords(), nullptr);
}

TEST(TxkTwoStageTextureMapBadInput, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(empty);
  ExpectOneErrorAndEmptyOutput(map, "no points");
}

TEST(TxkTwoStageTextureMapBadInput, NaNPoint)
{
  auto mesh = SphereMesh();
  mesh->GetPoints()->SetPoint(5, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  ExpectOneErrorAndEmptyOutput(map, "point 5 is not finite");
}

TEST(TxkTwoStageTextureMapBadInput, NaNNormal)
{
  auto mesh = SphereMesh();
  mesh->GetPointData()->GetNormals()->SetComponent(4, 1, std::numeric_limits<double>::infinity());
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->SetProjection(vtkTxkTwoStageTextureMap::OBJECT_NORMAL);
  ExpectOneErrorAndEmptyOutput(map, "Normal 4 is not finite");
}

TEST(TxkTwoStageTextureMapBadInput, ImageDataNeedsNormalsForObjectNormal)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 3);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(image);
  map->AutomaticPlacementOff();
  map->SetProjection(vtkTxkTwoStageTextureMap::REFLECTED_RAY);
  ExpectOneErrorAndEmptyOutput(map, "needs point normals");
}

TEST(TxkTwoStageTextureMapBadInput, PolyDataWithoutPolygonsHasNoNormals)
{
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType id = 0; id < 3; ++id)
  {
    verts->InsertNextCell(1, &id);
  }
  mesh->SetVerts(verts);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->AutomaticPlacementOff();
  map->SetProjection(vtkTxkTwoStageTextureMap::OBJECT_NORMAL);
  ExpectOneErrorAndEmptyOutput(map, "no polygons");
}

TEST(TxkTwoStageTextureMapBadInput, ZeroAxis)
{
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(SphereMesh());
  map->AutomaticPlacementOff();
  map->SetAxis(0, 0, 0);
  ExpectOneErrorAndEmptyOutput(map, "zero length");
}

TEST(TxkTwoStageTextureMapBadInput, ReferenceAlongAxis)
{
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(SphereMesh());
  map->SetIntermediateSurfaceToBox();
  map->AutomaticPlacementOff();
  map->SetReferenceDirection(0, 0, -2);
  ExpectOneErrorAndEmptyOutput(map, "Invalid intermediate box");
}

TEST(TxkTwoStageTextureMapBadInput, NonPositiveSizes)
{
  for (int shape : { vtkTxkTwoStageTextureMap::PLANE, vtkTxkTwoStageTextureMap::CYLINDER,
         vtkTxkTwoStageTextureMap::SPHERE, vtkTxkTwoStageTextureMap::BOX })
  {
    vtkNew<vtkTxkTwoStageTextureMap> map;
    map->SetInputData(SphereMesh());
    map->SetIntermediateSurface(shape);
    map->AutomaticPlacementOff();
    map->SetRadius(shape == vtkTxkTwoStageTextureMap::SPHERE ? -1.0 : 1.0);
    map->SetHeight(shape == vtkTxkTwoStageTextureMap::CYLINDER ? 0.0 : 1.0);
    map->SetSize(1, shape == vtkTxkTwoStageTextureMap::PLANE || shape == vtkTxkTwoStageTextureMap::BOX
        ? 0.0 : 1.0, 1);
    ExpectOneErrorAndEmptyOutput(map, "Invalid intermediate");
  }
}

TEST(TxkTwoStageTextureMapBadInput, NaNViewPoint)
{
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(SphereMesh());
  map->SetProjection(vtkTxkTwoStageTextureMap::REFLECTED_RAY);
  map->SetViewPoint(0, std::numeric_limits<double>::quiet_NaN(), 0);
  ExpectOneErrorAndEmptyOutput(map, "ViewPoint");
}

TEST(TxkTwoStageTextureMapBadInput, CoincidentPointsHaveNoAutomaticPlacement)
{
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(1, 2, 3);
  points->InsertNextPoint(1, 2, 3);
  mesh->SetPoints(points);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  ExpectOneErrorAndEmptyOutput(map, "No automatic placement");
}

TEST(TxkTwoStageTextureMapBadInput, RecoversOnceTheInputIsFixed)
{
  auto mesh = SphereMesh();
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->AutomaticPlacementOff();
  map->SetRadius(0.0);
  ExpectOneErrorAndEmptyOutput(map, "radius");
  map->SetRadius(2.0);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  EXPECT_GE(map->GetOutput()->GetNumberOfPoints(), mesh->GetNumberOfPoints());
}

} // namespace
