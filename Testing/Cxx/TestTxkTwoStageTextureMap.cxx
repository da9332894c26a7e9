// vtkTxkTwoStageTextureMap: the two-stage projections against the direct mappings and against
// hand-computed reflections, automatic placement, seams, and bad input.
#include "TxkBadInput.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToPlane.h"
#include "vtkTxkTextureMapToSphere.h"
#include "vtkTxkTwoStageTextureMap.h"

#include "vtkAppendFilter.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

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
vtkSmartPointer<vtkDataArray> DirectCylinderMap(
  vtkPolyData* mesh, int seamMode = vtkTxkTextureMapToCylinder::NO_SPLIT)
{
  vtkNew<vtkTxkTextureMapToCylinder> direct;
  direct->SetInputData(mesh);
  direct->AutomaticFrameOff();
  direct->SetBase(Centre[0], Centre[1], Centre[2] - 1.0);
  direct->SetAxis(0, 0, 1);
  direct->SetReferenceDirection(1, 0, 0);
  direct->SetHeight(2.0);
  direct->SetSeamMode(seamMode);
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

// The sphere's poles lie on the cylinder's axis, where the closest point of the cylinder (and so
// u) is undefined: with SPLIT_POLES each cell touching them gets its own copy with the cell's
// mean u, the same split as the direct cylinder map's (which it was not: the pole triangles
// interpolated u from 0 across half the texture).
TEST(TxkTwoStageTextureMap, SplitsPointsOnTheCylinderAxisLikeTheDirectCylinderMap)
{
  auto mesh = SphereMesh();
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  PlaceCylinder(map);
  map->SetSeamMode(vtkTxkTwoStageTextureMap::SPLIT_SEAM);
  map->SetPoleMode(vtkTxkTwoStageTextureMap::SPLIT_POLES);
  map->Update();
  vtkDataSet* out = map->GetOutput();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  auto direct = DirectCylinderMap(mesh, vtkTxkTextureMapToCylinder::SPLIT_SEAM);
  ASSERT_NE(tc, nullptr);
  ASSERT_NE(direct, nullptr);
  ASSERT_EQ(tc->GetNumberOfTuples(), direct->GetNumberOfTuples());
  vtkIdType onAxis = 0;
  for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
  {
    onAxis += OnAxis(out->GetPoint(id)) ? 1 : 0;
    EXPECT_NEAR(tc->GetComponent(id, 0), direct->GetComponent(id, 0), 1e-12) << id;
    EXPECT_NEAR(tc->GetComponent(id, 1), direct->GetComponent(id, 1), 1e-12) << id;
  }
  EXPECT_EQ(onAxis, 2 + 2 * 24); // the two poles, and a copy for each of their 24 triangles
}

// The input's own active texture coordinates under another name (a scan's, or vtkPlaneSource's
// "TextureCoordinates") stay in the output as an ordinary point array, copied to seam and pole
// copies like any other; the new coordinates become the active ones. An input array of the new
// one's name is replaced. The same in all four maps.
TEST(TxkTextureMapFilters, KeepTheInputsTextureCoordinatesOfAnotherName)
{
  std::vector<vtkSmartPointer<vtkTxkTextureMapFilter>> maps{
    vtkSmartPointer<vtkTxkTextureMapToPlane>::New(),
    vtkSmartPointer<vtkTxkTextureMapToCylinder>::New(),
    vtkSmartPointer<vtkTxkTextureMapToSphere>::New(),
    vtkSmartPointer<vtkTxkTwoStageTextureMap>::New() };
  auto scanned = SphereMesh();
  vtkNew<vtkFloatArray> scanUV;
  scanUV->SetName("ScanUV");
  scanUV->SetNumberOfComponents(2);
  scanUV->SetNumberOfTuples(scanned->GetNumberOfPoints());
  scanUV->Fill(0.25);
  scanned->GetPointData()->SetTCoords(scanUV);
  vtkNew<vtkPlaneSource> plane; // its "TextureCoordinates" are active
  plane->SetResolution(4, 3);
  plane->Update();
  for (vtkTxkTextureMapFilter* map : maps)
  {
    const std::string what = map->GetClassName();
    map->SetInputData(scanned);
    map->Update();
    vtkPointData* out = vtkDataSet::SafeDownCast(map->GetOutputDataObject(0))->GetPointData();
    ASSERT_NE(out->GetTCoords(), nullptr) << what;
    EXPECT_STREQ(out->GetTCoords()->GetName(), "TCoords") << what;
    vtkDataArray* kept = out->GetArray("ScanUV");
    ASSERT_NE(kept, nullptr) << what;
    ASSERT_EQ(kept->GetNumberOfTuples(), out->GetTCoords()->GetNumberOfTuples()) << what;
    double range[2];
    kept->GetRange(range, -1); // the tuples' norm: every one, copies included, is (0.25, 0.25)
    EXPECT_FLOAT_EQ(range[0], std::hypot(0.25, 0.25)) << what;
    EXPECT_FLOAT_EQ(range[1], std::hypot(0.25, 0.25)) << what;

    map->SetInputConnection(plane->GetOutputPort());
    map->Update();
    out = vtkDataSet::SafeDownCast(map->GetOutputDataObject(0))->GetPointData();
    ASSERT_NE(out->GetArray("TextureCoordinates"), nullptr) << what;
    EXPECT_NE(out->GetArray("TextureCoordinates"), out->GetTCoords()) << what;

    // An input array of the new one's name: replaced, not kept twice.
    map->SetTCoordsArrayName("ScanUV");
    map->SetInputData(scanned);
    map->Update();
    out = vtkDataSet::SafeDownCast(map->GetOutputDataObject(0))->GetPointData();
    ASSERT_NE(out->GetTCoords(), nullptr) << what;
    EXPECT_EQ(out->GetArray("ScanUV"), out->GetTCoords()) << what;
    out->GetTCoords()->GetRange(range, -1);
    EXPECT_LT(range[0], range[1]) << what; // the map's coordinates, not the constant input ones
    int named = 0;
    for (int a = 0; a < out->GetNumberOfArrays(); ++a)
    {
      named += out->GetArrayName(a) && std::string(out->GetArrayName(a)) == "ScanUV" ? 1 : 0;
    }
    EXPECT_EQ(named, 1) << what;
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

TEST(TxkTwoStageTextureMapBadInput, CellOfAMissingPoint)
{
  auto mesh = SphereMesh();
  const vtkIdType missing = txktest::ReferToMissingPoint(mesh);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  ExpectOneErrorAndEmptyOutput(map, ("Cell 0 refers to point " + std::to_string(missing)).c_str());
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

// Polygons of one and two points beside others, some with a point twice: VTK 9.2's
// vtkPolyDataNormals, which computes the object normals, crashed on this mesh (found by random
// inputs). The normals come from the polygons of three or more points, and every point gets
// finite texture coordinates.
TEST(TxkTwoStageTextureMap, PolygonsOfOneOrTwoPointsDoNotStopTheNormals)
{
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.746719336476199, 0.2514298098483809, -0.6471009758937183);
  points->InsertNextPoint(-0.6454091379319244, -0.3389901625263656, -0.6307531617791446);
  points->InsertNextPoint(-0.8833584982749205, 0.45308037055518957, 0.7442463756614572);
  points->InsertNextPoint(-0.13619600526145903, -0.7391168769538741, -0.05870533840946934);
  points->InsertNextPoint(0.774707477584532, -0.3211731992495477, 0.1765715961059453);
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const std::vector<std::vector<vtkIdType>> cells = { { 1, 3, 0 }, { 1, 3, 4 }, { 1, 2, 0 },
    { 0, 1, 2 }, { 2, 2, 4 }, { 0, 4, 1, 0 }, { 2, 3, 4, 0, 4 }, { 1, 1 }, { 1 } };
  for (const auto& cell : cells)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
  }
  mesh->SetPolys(polys);
  for (const int projection :
    { vtkTxkTwoStageTextureMap::OBJECT_NORMAL, vtkTxkTwoStageTextureMap::REFLECTED_RAY })
  {
    vtkNew<vtkTxkTwoStageTextureMap> map;
    map->SetInputData(mesh);
    map->SetProjection(projection);
    TxkMessageCatcher catcher;
    map->Update();
    EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
    ASSERT_NE(tc, nullptr);
    ASSERT_GE(tc->GetNumberOfTuples(), 5); // and copies of the points on a seam
    for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
    {
      EXPECT_TRUE(std::isfinite(tc->GetComponent(id, 0)) && std::isfinite(tc->GetComponent(id, 1)));
    }
  }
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

// ---- box atlas: SPLIT_SEAM gives every cell one face tile ----

// The sphere mesh with two extra point arrays to follow through the split: the point's own id and
// a 3-component float value derived from it.
vtkSmartPointer<vtkPolyData> WithTrackedArrays(vtkPolyData* mesh)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(mesh);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("SourceId");
  vtkNew<vtkFloatArray> values;
  values->SetName("Value");
  values->SetNumberOfComponents(3);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    ids->InsertNextValue(id);
    values->InsertNextTuple3(0.5 * id, -1.0 * id, id % 7);
  }
  copy->GetPointData()->AddArray(ids);
  copy->GetPointData()->AddArray(values);
  return copy;
}

// With cubeHalf > 0 the box is placed by hand: centred at the origin, edges 2 * cubeHalf.
vtkSmartPointer<vtkPolyData> BoxMap(
  vtkDataSet* mesh, int projection, int seamMode, double cubeHalf = 0.0)
{
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->SetIntermediateSurfaceToBox();
  if (cubeHalf > 0.0)
  {
    map->AutomaticPlacementOff();
    map->SetSize(2 * cubeHalf, 2 * cubeHalf, 2 * cubeHalf);
  }
  map->SetProjection(projection);
  map->SetSeamMode(seamMode);
  map->SetOutputPrecision(vtkTxkTwoStageTextureMap::DOUBLE_PRECISION);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(vtkPolyData::SafeDownCast(map->GetOutput()));
  return out;
}

// The atlas tile (0..5, column * 2 + row as in txk::BoxFace) of the mean uv of a cell, and whether
// all of the cell's uvs lie in it, allowing `margin` beyond its edges (as a fraction of the tile's
// width and height).
struct CellTile
{
  int Tile = -1;
  bool Inside = false;
  double USpan = 0.0, VSpan = 0.0;
};

CellTile TileOfCell(vtkPolyData* out, vtkIdType cell, double margin)
{
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  vtkNew<vtkIdList> ids;
  out->GetCellPoints(cell, ids);
  double mean[2] = { 0.0, 0.0 }, lo[2] = { 1e9, 1e9 }, hi[2] = { -1e9, -1e9 };
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
  {
    for (int c = 0; c < 2; ++c)
    {
      const double x = tc->GetComponent(ids->GetId(k), c);
      mean[c] += x / ids->GetNumberOfIds();
      lo[c] = std::min(lo[c], x);
      hi[c] = std::max(hi[c], x);
    }
  }
  CellTile result;
  const int column = std::clamp(static_cast<int>(std::floor(3.0 * mean[0])), 0, 2);
  const int row = std::clamp(static_cast<int>(std::floor(2.0 * mean[1])), 0, 1);
  result.Tile = 2 * column + row;
  result.Inside = lo[0] >= (column - margin) / 3.0 && hi[0] <= (column + 1 + margin) / 3.0 &&
    lo[1] >= (row - margin) / 2.0 && hi[1] <= (row + 1 + margin) / 2.0;
  result.USpan = hi[0] - lo[0];
  result.VSpan = hi[1] - lo[1];
  return result;
}

void ExpectOneTilePerCell(vtkPolyData* in, int projection, double cubeHalf = 0.0)
{
  // Points beyond the tile's edge reach at most a quarter of a tile past it (on this sphere the
  // ray projections reach about 0.17: their cells are large next to the box).
  const double margin = 0.25;
  auto unsplit = BoxMap(in, projection, vtkTxkTwoStageTextureMap::NO_SPLIT, cubeHalf);
  auto split = BoxMap(in, projection, vtkTxkTwoStageTextureMap::SPLIT_SEAM, cubeHalf);
  const vtkIdType n = in->GetNumberOfPoints();
  ASSERT_EQ(unsplit->GetNumberOfPoints(), n);
  ASSERT_EQ(split->GetNumberOfCells(), in->GetNumberOfCells());
  ASSERT_GT(split->GetNumberOfPoints(), n) << "some cells straddle two faces";

  // Without the split some cells smear across the atlas: the test has something to catch.
  int smeared = 0;
  for (vtkIdType c = 0; c < unsplit->GetNumberOfCells(); ++c)
  {
    smeared += TileOfCell(unsplit, c, margin).Inside ? 0 : 1;
  }
  EXPECT_GT(smeared, 0);

  // With it, every cell lies in one tile and spans at most one tile.
  for (vtkIdType c = 0; c < split->GetNumberOfCells(); ++c)
  {
    const CellTile t = TileOfCell(split, c, margin);
    EXPECT_TRUE(t.Inside) << "cell " << c << " leaves tile " << t.Tile;
    EXPECT_LE(t.USpan, 1.0 / 3.0 + 1e-12) << "cell " << c;
    EXPECT_LE(t.VSpan, 1.0 / 2.0 + 1e-12) << "cell " << c;
  }

  // The input points keep their positions, uvs and arrays; every appended point is a copy of one
  // (same position, same arrays) for a tile other than its source's, at most one per tile, and
  // used by some cell.
  vtkDataArray* tc = split->GetPointData()->GetTCoords();
  vtkDataArray* tcUnsplit = unsplit->GetPointData()->GetTCoords();
  vtkDataArray* sourceIds = split->GetPointData()->GetArray("SourceId");
  vtkDataArray* values = split->GetPointData()->GetArray("Value");
  ASSERT_NE(sourceIds, nullptr);
  ASSERT_NE(values, nullptr);
  ASSERT_NE(split->GetPointData()->GetArray("TwoStageMiss"), nullptr);
  ASSERT_EQ(sourceIds->GetNumberOfTuples(), split->GetNumberOfPoints());
  // The tile of a copy: that of the cells using it, which must all agree (one chart per copy).
  std::vector<int> tileOfCopy(static_cast<std::size_t>(split->GetNumberOfPoints()), -1);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < split->GetNumberOfCells(); ++c)
  {
    const int tile = TileOfCell(split, c, margin).Tile;
    split->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType id = ids->GetId(k);
      if (id >= n && tileOfCopy[id] >= 0)
      {
        EXPECT_EQ(tileOfCopy[id], tile) << "copy " << id << " is shared across tiles";
      }
      tileOfCopy[id] = tile;
    }
  }
  std::set<std::pair<vtkIdType, int>> copies;
  for (vtkIdType id = 0; id < split->GetNumberOfPoints(); ++id)
  {
    const auto source = static_cast<vtkIdType>(sourceIds->GetComponent(id, 0));
    ASSERT_GE(source, 0);
    ASSERT_LT(source, n);
    double p[3], q[3];
    split->GetPoint(id, p);
    in->GetPoint(source, q);
    EXPECT_EQ(p[0], q[0]);
    EXPECT_EQ(p[1], q[1]);
    EXPECT_EQ(p[2], q[2]);
    EXPECT_EQ(values->GetComponent(id, 0), 0.5f * source);
    EXPECT_EQ(values->GetComponent(id, 2), source % 7);
    if (id < n)
    {
      EXPECT_EQ(source, id);
      EXPECT_EQ(tc->GetComponent(id, 0), tcUnsplit->GetComponent(id, 0));
      EXPECT_EQ(tc->GetComponent(id, 1), tcUnsplit->GetComponent(id, 1));
      continue;
    }
    EXPECT_GE(tileOfCopy[id], 0) << "copy " << id << " is used by no cell";
    // A copy is only made for a point whose own uv is outside the tile (or on its edge).
    const int tile = tileOfCopy[id];
    const double su = 3.0 * tcUnsplit->GetComponent(source, 0) - tile / 2;
    const double sv = 2.0 * tcUnsplit->GetComponent(source, 1) - tile % 2;
    EXPECT_FALSE(su > 1e-9 && su < 1 - 1e-9 && sv > 1e-9 && sv < 1 - 1e-9)
      << "copy " << id << " of a point inside its own tile";
    EXPECT_TRUE(copies.insert({ source, tileOfCopy[id] }).second)
      << "two copies of " << source << " in tile " << tileOfCopy[id];
  }
}

TEST(TxkTwoStageTextureMapBox, SplitSeamGivesEverySphereCellOneTile)
{
  auto mesh = WithTrackedArrays(SphereMesh());
  for (int projection : { vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL,
         vtkTxkTwoStageTextureMap::CENTROID_RAY, vtkTxkTwoStageTextureMap::OBJECT_NORMAL })
  {
    SCOPED_TRACE(projection);
    ExpectOneTilePerCell(mesh, projection);
  }
}

TEST(TxkTwoStageTextureMapBox, CubeFacesWithCornersOnTheEdgesGetTheirOwnTiles)
{
  // A closed cube of 8 shared corners and 6 quads, tightly boxed: every corner lies on three
  // faces and counts for one of them, so each quad mixes faces.
  vtkNew<vtkPolyData> cube;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k < 8; ++k)
  {
    points->InsertNextPoint(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
  }
  cube->SetPoints(points);
  vtkNew<vtkCellArray> quads;
  const vtkIdType faces[6][4] = { { 1, 3, 7, 5 }, { 0, 4, 6, 2 }, { 2, 6, 7, 3 }, { 0, 1, 5, 4 },
    { 4, 5, 7, 6 }, { 0, 2, 3, 1 } }; // +X -X +Y -Y +Z -Z, outward
  for (const auto& face : faces)
  {
    quads->InsertNextCell(4, face);
  }
  cube->SetPolys(quads);
  auto mesh = WithTrackedArrays(cube);
  ExpectOneTilePerCell(mesh, vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL, 1.0);

  // Each quad covers its own face's tile exactly: corners at the tile's corners.
  auto split = BoxMap(mesh, vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL,
    vtkTxkTwoStageTextureMap::SPLIT_SEAM, 1.0);
  vtkDataArray* tc = split->GetPointData()->GetTCoords();
  vtkNew<vtkIdList> ids;
  std::set<int> tiles;
  for (vtkIdType c = 0; c < 6; ++c)
  {
    const CellTile t = TileOfCell(split, c, 1e-9);
    tiles.insert(t.Tile);
    EXPECT_NEAR(t.USpan, 1.0 / 3.0, 1e-9) << "face " << c;
    EXPECT_NEAR(t.VSpan, 1.0 / 2.0, 1e-9) << "face " << c;
    split->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < 4; ++k)
    {
      const double a = 3.0 * tc->GetComponent(ids->GetId(k), 0) - t.Tile / 2;
      const double b = 2.0 * tc->GetComponent(ids->GetId(k), 1) - t.Tile % 2;
      EXPECT_NEAR(std::min(std::abs(a), std::abs(a - 1.0)), 0.0, 1e-9) << "face " << c;
      EXPECT_NEAR(std::min(std::abs(b), std::abs(b - 1.0)), 0.0, 1e-9) << "face " << c;
    }
  }
  EXPECT_EQ(tiles.size(), 6u) << "each face of the cube on its own tile";
  // Every corner needs copies on the two faces it does not count for: 8 * 2.
  EXPECT_EQ(split->GetNumberOfPoints(), 8 + 16);
}

TEST(TxkTwoStageTextureMapBox, NoSplitAndOtherSurfacesAreUntouched)
{
  auto mesh = SphereMesh();
  auto unsplit = BoxMap(mesh, vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL,
    vtkTxkTwoStageTextureMap::NO_SPLIT);
  EXPECT_EQ(unsplit->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  vtkNew<vtkTxkTwoStageTextureMap> plane;
  plane->SetInputData(mesh);
  plane->SetIntermediateSurfaceToPlane();
  plane->Update();
  EXPECT_EQ(plane->GetOutput()->GetNumberOfPoints(), mesh->GetNumberOfPoints());
}

TEST(TxkTwoStageTextureMapBox, TriangleStripsAreSplitAsTriangles)
{
  // The sphere as strips: the split output has its triangles as polygons, each in one tile.
  auto mesh = SphereMesh();
  vtkNew<vtkTriangleFilter> triangles; // keeps the point order
  triangles->SetInputData(mesh);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(triangles->GetOutputPort());
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();
  ASSERT_GT(strips->GetNumberOfStrips(), 0);
  auto split = BoxMap(strips, vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL,
    vtkTxkTwoStageTextureMap::SPLIT_SEAM);
  EXPECT_EQ(split->GetNumberOfStrips(), 0);
  EXPECT_GT(split->GetNumberOfPolys(), 0);
  EXPECT_GT(split->GetNumberOfPoints(), strips->GetNumberOfPoints());
  for (vtkIdType c = 0; c < split->GetNumberOfCells(); ++c)
  {
    EXPECT_TRUE(TileOfCell(split, c, 0.25).Inside) << "cell " << c;
  }
}

TEST(TxkTwoStageTextureMapBox, UnstructuredGridCellsAreSplitAndLinesKept)
{
  vtkNew<vtkAppendFilter> append;
  append->AddInputData(SphereMesh());
  append->Update();
  vtkNew<vtkUnstructuredGrid> grid;
  grid->DeepCopy(append->GetOutput());
  const vtkIdType line[2] = { 0, grid->GetNumberOfPoints() / 2 }; // pole to equator: two faces
  const vtkIdType lineCell = grid->InsertNextCell(VTK_LINE, 2, line);
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(grid);
  map->SetIntermediateSurfaceToBox();
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkUnstructuredGrid* out = vtkUnstructuredGrid::SafeDownCast(map->GetOutput());
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfCells(), grid->GetNumberOfCells());
  EXPECT_GT(out->GetNumberOfPoints(), grid->GetNumberOfPoints());
  vtkNew<vtkIdList> ids;
  out->GetCellPoints(lineCell, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 2);
  EXPECT_EQ(ids->GetId(0), line[0]);
  EXPECT_EQ(ids->GetId(1), line[1]);
  // Every 2D cell in one tile: check through a polydata view of the same points and cells.
  vtkNew<vtkPolyData> view;
  view->SetPoints(out->GetPoints());
  view->GetPointData()->ShallowCopy(out->GetPointData());
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (out->GetCellType(c) != VTK_LINE)
    {
      out->GetCellPoints(c, ids);
      polys->InsertNextCell(ids);
    }
  }
  view->SetPolys(polys);
  for (vtkIdType c = 0; c < view->GetNumberOfCells(); ++c)
  {
    EXPECT_TRUE(TileOfCell(view, c, 0.25).Inside) << "cell " << c;
  }
}

} // namespace
