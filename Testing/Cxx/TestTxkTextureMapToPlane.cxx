// vtkTxkTextureMapToPlane: the lecture's plane parameterization on real VTK datasets, and bad input.
#include "TxkBadInput.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkTextureMapToPlane.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkCubeSource.h"
#include "vtkDiskSource.h"
#include "vtkPlaneSource.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{

// Independent reference: solve the 2x2 normal equations [i·i i·j; i·j j·j] (s,t) = ((p-O)·i, (p-O)·j).
void ReferenceST(const double p[3], const double o[3], const double i[3], const double j[3], double st[2])
{
  double d[3] = { p[0] - o[0], p[1] - o[1], p[2] - o[2] };
  const double a = vtkMath::Dot(i, i), b = vtkMath::Dot(i, j), c = vtkMath::Dot(j, j);
  const double r0 = vtkMath::Dot(d, i), r1 = vtkMath::Dot(d, j);
  const double det = a * c - b * b;
  st[0] = (c * r0 - b * r1) / det;
  st[1] = (a * r1 - b * r0) / det;
}

vtkSmartPointer<vtkPolyData> Sphere(double cx = 0, double cy = 0, double cz = 0, double radius = 1)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(cx, cy, cz);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New(); // detached from the source, so tests may edit it
  copy->DeepCopy(sphere->GetOutput());
  return copy;
}

TEST(TxkTextureMapToPlane, MatchesThePlaneFormulaForSkewAxes)
{
  auto mesh = Sphere(0.3, -0.2, 0.5, 2.0);
  const double o[3] = { -1.0, 0.5, 0.25 }, i[3] = { 2.0, 0.5, 0.1 }, j[3] = { 0.4, 1.5, -0.3 };
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(o);
  map->SetAxisI(i);
  map->SetAxisJ(j);
  map->Update();
  vtkPolyData* out = map->GetPolyDataOutput();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  EXPECT_STREQ(tc->GetName(), "TCoords");
  EXPECT_EQ(tc->GetNumberOfComponents(), 2);
  ASSERT_EQ(tc->GetNumberOfTuples(), mesh->GetNumberOfPoints());
  EXPECT_TRUE(vtkFloatArray::SafeDownCast(tc) != nullptr);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    double st[2];
    ReferenceST(mesh->GetPoint(id), o, i, j, st);
    EXPECT_NEAR(tc->GetComponent(id, 0), st[0], 1e-6);
    EXPECT_NEAR(tc->GetComponent(id, 1), st[1], 1e-6);
  }
  // Geometry and the input's own arrays pass through untouched.
  EXPECT_EQ(out->GetNumberOfCells(), mesh->GetNumberOfCells());
  EXPECT_NE(out->GetPointData()->GetNormals(), nullptr);
}

TEST(TxkTextureMapToPlane, CornersOfTheFrameMapToTheUnitSquare)
{
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  const double o[3] = { 1, 2, 3 }, i[3] = { 3, 1, 0 }, j[3] = { 1, 2, 1 };
  points->InsertNextPoint(o);
  points->InsertNextPoint(o[0] + i[0], o[1] + i[1], o[2] + i[2]);
  points->InsertNextPoint(o[0] + j[0], o[1] + j[1], o[2] + j[2]);
  points->InsertNextPoint(o[0] + i[0] + j[0], o[1] + i[1] + j[1], o[2] + i[2] + j[2]);
  mesh->SetPoints(points);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(o);
  map->SetAxisI(i);
  map->SetAxisJ(j);
  map->SetOutputPrecision(vtkTxkTextureMapToPlane::DOUBLE_PRECISION);
  map->Update();
  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  ASSERT_TRUE(vtkDoubleArray::SafeDownCast(tc) != nullptr);
  const double expected[4][2] = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 } };
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_NEAR(tc->GetComponent(k, 0), expected[k][0], 1e-14);
    EXPECT_NEAR(tc->GetComponent(k, 1), expected[k][1], 1e-14);
  }
}

TEST(TxkTextureMapToPlane, KeepsPrecisionOnAMeshFarFromTheOrigin)
{
  // A unit sphere 1e8 away: VTK's own plane map returns NaN here.
  auto mesh = Sphere(1e8, -1e8, 1e8, 1.0);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(1e8 - 1.0, -1e8 - 1.0, 1e8);
  map->SetAxisI(2.0, 0.0, 0.0);
  map->SetAxisJ(0.0, 2.0, 0.0);
  map->Update();
  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    const double* p = mesh->GetPoint(id);
    EXPECT_NEAR(tc->GetComponent(id, 0), (p[0] - (1e8 - 1.0)) / 2.0, 1e-6);
    EXPECT_NEAR(tc->GetComponent(id, 1), (p[1] - (-1e8 - 1.0)) / 2.0, 1e-6);
  }
}

TEST(TxkTextureMapToPlane, MapsImplicitPointsOfImageData)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(5, 4, 3);
  image->SetOrigin(-1, -2, 0.5);
  image->SetSpacing(0.5, 0.25, 1.0);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(image);
  map->SetAxisI(4.0, 0.0, 0.0);
  map->SetAxisJ(0.0, 0.0, 2.0);
  map->Update();
  vtkImageData* out = vtkImageData::SafeDownCast(map->GetOutput());
  ASSERT_NE(out, nullptr);
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    const double* p = image->GetPoint(id);
    EXPECT_NEAR(tc->GetComponent(id, 0), p[0] / 4.0, 1e-7);
    EXPECT_NEAR(tc->GetComponent(id, 1), p[2] / 2.0, 1e-7);
  }
}

TEST(TxkTextureMapToPlane, CarriesPointAndCellArrays)
{
  auto mesh = Sphere();
  vtkNew<vtkIntArray> cellIds;
  cellIds->SetName("CellTag");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    cellIds->InsertNextValue(static_cast<int>(c));
  }
  mesh->GetCellData()->AddArray(cellIds);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetTCoordsArrayName("UV");
  map->Update();
  vtkDataSet* out = map->GetOutput();
  ASSERT_NE(out->GetCellData()->GetArray("CellTag"), nullptr);
  EXPECT_EQ(out->GetCellData()->GetArray("CellTag")->GetNumberOfTuples(), mesh->GetNumberOfCells());
  ASSERT_NE(out->GetPointData()->GetTCoords(), nullptr);
  EXPECT_STREQ(out->GetPointData()->GetTCoords()->GetName(), "UV");
}

// ---- automatic planes and s/t ranges ----

// A fixed rotation (columns: images of x, y, z) and a far translation for the analytic inputs.
struct RigidMotion
{
  double Columns[3][3];
  double Shift[3] = { 250.0, -1000.0, 75.0 };
  RigidMotion()
  {
    double a[3] = { 1.0, 2.0, 0.5 }, helper[3] = { 0.3, -0.4, 1.0 }, b[3], c[3];
    vtkMath::Normalize(a);
    vtkMath::Cross(a, helper, b);
    vtkMath::Normalize(b);
    vtkMath::Cross(a, b, c);
    for (int k = 0; k < 3; ++k)
    {
      this->Columns[0][k] = a[k];
      this->Columns[1][k] = b[k];
      this->Columns[2][k] = c[k];
    }
  }
  void Apply(vtkPolyData* mesh) const
  {
    vtkPoints* points = mesh->GetPoints();
    for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
    {
      double p[3], q[3];
      points->GetPoint(id, p);
      for (int k = 0; k < 3; ++k)
      {
        q[k] = this->Shift[k] + this->Columns[0][k] * p[0] + this->Columns[1][k] * p[1] +
          this->Columns[2][k] * p[2];
      }
      points->SetPoint(id, q);
    }
    mesh->GetPointData()->SetNormals(nullptr); // they no longer match
  }
};

template <typename Source>
vtkSmartPointer<vtkPolyData> Detached(Source* source)
{
  source->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  source->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(source->GetOutput());
  return copy;
}

void ExpectSpansUnitSquare(vtkDataArray* tc)
{
  ASSERT_NE(tc, nullptr);
  for (int c = 0; c < 2; ++c)
  {
    double range[2];
    tc->GetRange(range, c);
    EXPECT_NEAR(range[0], 0.0, 1e-6) << "component " << c;
    EXPECT_NEAR(range[1], 1.0, 1e-6) << "component " << c;
  }
}

double AlignmentWithNormal(const double i[3], const double j[3], const double normal[3])
{
  double n[3];
  vtkMath::Cross(i, j, n);
  vtkMath::Normalize(n);
  return std::abs(vtkMath::Dot(n, normal));
}

TEST(TxkTextureMapToPlaneAutomatic, LeastSquaresFitsATiltedTranslatedRectangle)
{
  vtkNew<vtkPlaneSource> plane; // 4 x 1.5 in the xy plane, centred at the origin
  plane->SetOrigin(-2.0, -0.75, 0.0);
  plane->SetPoint1(2.0, -0.75, 0.0);
  plane->SetPoint2(-2.0, 0.75, 0.0);
  plane->SetResolution(16, 6);
  auto mesh = Detached(plane.Get());
  const RigidMotion motion;
  motion.Apply(mesh);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetPlaneModeToLeastSquares();
  map->SetOutputPrecision(vtkTxkTextureMapToPlane::DOUBLE_PRECISION);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  ExpectSpansUnitSquare(tc);
  // i runs along the long side, j along the short one, and i×j is the rectangle's normal.
  const double* i = map->GetComputedAxisI();
  const double* j = map->GetComputedAxisJ();
  EXPECT_NEAR(vtkMath::Norm(i), 4.0, 1e-9);
  EXPECT_NEAR(vtkMath::Norm(j), 1.5, 1e-9);
  EXPECT_NEAR(std::abs(vtkMath::Dot(i, motion.Columns[0])), 4.0, 1e-9);
  EXPECT_NEAR(AlignmentWithNormal(i, j, motion.Columns[2]), 1.0, 1e-12);
  // Every point is O + u·i + v·j: the map is the plane's own parameterization.
  const double* o = map->GetComputedOrigin();
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    const double* p = mesh->GetPoint(id);
    const double u = tc->GetComponent(id, 0), v = tc->GetComponent(id, 1);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(o[c] + u * i[c] + v * j[c], p[c], 1e-9);
    }
  }
}

TEST(TxkTextureMapToPlaneAutomatic, LeastSquaresRecoversTheNormalOfATiltedDisc)
{
  vtkNew<vtkDiskSource> disk;
  disk->SetInnerRadius(0.0);
  disk->SetOuterRadius(2.0);
  disk->SetCircumferentialResolution(48);
  disk->SetRadialResolution(4);
  auto mesh = Detached(disk.Get());
  const RigidMotion motion;
  motion.Apply(mesh);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetPlaneMode(vtkTxkTextureMapToPlane::LEAST_SQUARES);
  map->Update();
  ExpectSpansUnitSquare(map->GetOutput()->GetPointData()->GetTCoords());
  const double* i = map->GetComputedAxisI();
  const double* j = map->GetComputedAxisJ();
  EXPECT_NEAR(AlignmentWithNormal(i, j, motion.Columns[2]), 1.0, 1e-12);
  EXPECT_NEAR(vtkMath::Dot(i, j), 0.0, 1e-9);
  // The 48-gon's width in any direction lies between 2r·cos(π/48) and 2r.
  for (const double* axis : { i, j })
  {
    EXPECT_LE(vtkMath::Norm(axis), 4.0 + 1e-9);
    EXPECT_GE(vtkMath::Norm(axis), 4.0 * std::cos(vtkMath::Pi() / 48.0) - 1e-9);
  }
}

TEST(TxkTextureMapToPlaneAutomatic, LeastSquaresWorksOnAPointCloud)
{
  // No cells at all: the fit is point-weighted. Points on the plane z = 0.5x + 3, 1e8 away.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int a = 0; a < 12; ++a)
  {
    for (int b = 0; b < 7; ++b)
    {
      const double x = 1e8 + 0.5 * a, y = -1e8 + 0.25 * b * b;
      points->InsertNextPoint(x, y, 0.5 * (x - 1e8) + 3.0);
    }
  }
  cloud->SetPoints(points);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(cloud);
  map->SetPlaneModeToLeastSquares();
  map->SetOutputPrecision(vtkTxkTextureMapToPlane::DOUBLE_PRECISION);
  map->Update();
  ExpectSpansUnitSquare(map->GetOutput()->GetPointData()->GetTCoords());
  const double normal[3] = { -0.5 / std::sqrt(1.25), 0.0, 1.0 / std::sqrt(1.25) };
  EXPECT_NEAR(
    AlignmentWithNormal(map->GetComputedAxisI(), map->GetComputedAxisJ(), normal), 1.0, 1e-12);
}

TEST(TxkTextureMapToPlaneAutomatic, BoundingBoxTakesTheTwoLargestExtents)
{
  vtkNew<vtkCubeSource> cube; // 4 x 1 x 2: y is dropped, so i is along z and j along x
  cube->SetCenter(1.0, 2.0, 3.0);
  cube->SetXLength(4.0);
  cube->SetYLength(1.0);
  cube->SetZLength(2.0);
  auto mesh = Detached(cube.Get());
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetPlaneModeToBoundingBox();
  map->Update();
  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  ExpectSpansUnitSquare(tc);
  const double* o = map->GetComputedOrigin();
  EXPECT_DOUBLE_EQ(o[0], -1.0);
  EXPECT_DOUBLE_EQ(o[1], 1.5);
  EXPECT_DOUBLE_EQ(o[2], 2.0);
  const double* i = map->GetComputedAxisI();
  const double* j = map->GetComputedAxisJ();
  EXPECT_EQ(i[0], 0.0);
  EXPECT_EQ(i[1], 0.0);
  EXPECT_EQ(i[2], 2.0);
  EXPECT_EQ(j[0], 4.0);
  EXPECT_EQ(j[1], 0.0);
  EXPECT_EQ(j[2], 0.0);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    const double* p = mesh->GetPoint(id);
    EXPECT_NEAR(tc->GetComponent(id, 0), (p[2] - 2.0) / 2.0, 1e-7);
    EXPECT_NEAR(tc->GetComponent(id, 1), (p[0] + 1.0) / 4.0, 1e-7);
  }
}

TEST(TxkTextureMapToPlaneAutomatic, BoundingBoxOfACubeIsTheXYPlane)
{
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(Detached(cube.Get()));
  map->SetPlaneModeToBoundingBox();
  map->Update();
  EXPECT_EQ(map->GetComputedAxisI()[0], 1.0);
  EXPECT_EQ(map->GetComputedAxisJ()[1], 1.0);
}

TEST(TxkTextureMapToPlaneRanges, RescaleTheExplicitPlane)
{
  auto mesh = Sphere(0.3, -0.2, 0.5, 2.0);
  const double o[3] = { -1.0, 0.5, 0.25 }, i[3] = { 2.0, 0.5, 0.1 }, j[3] = { 0.4, 1.5, -0.3 };
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(o);
  map->SetAxisI(i);
  map->SetAxisJ(j);
  map->SetSRange(0.5, 2.5);
  map->SetTRange(1.0, -1.0); // reversed: v runs the other way
  map->SetOutputPrecision(vtkTxkTextureMapToPlane::DOUBLE_PRECISION);
  map->Update();
  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    double st[2];
    ReferenceST(mesh->GetPoint(id), o, i, j, st);
    EXPECT_NEAR(tc->GetComponent(id, 0), (st[0] - 0.5) / 2.0, 1e-12);
    EXPECT_NEAR(tc->GetComponent(id, 1), (st[1] - 1.0) / -2.0, 1e-12);
  }
  // The reported frame is the plane's, before the ranges.
  EXPECT_EQ(map->GetComputedAxisI()[0], i[0]);
  EXPECT_EQ(map->GetComputedOrigin()[2], o[2]);
}

TEST(TxkTextureMapToPlaneRanges, RescaleAnAutomaticPlane)
{
  vtkNew<vtkCubeSource> cube; // bounding-box plane xy of the unit cube
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(Detached(cube.Get()));
  map->SetPlaneModeToBoundingBox();
  map->SetSRange(0.0, 0.5); // u = 2s: the texture repeats twice across the box
  map->SetTRange(0.25, 0.75);
  map->Update();
  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  double range[2];
  tc->GetRange(range, 0);
  EXPECT_NEAR(range[0], 0.0, 1e-7);
  EXPECT_NEAR(range[1], 2.0, 1e-7);
  tc->GetRange(range, 1);
  EXPECT_NEAR(range[0], -0.5, 1e-7);
  EXPECT_NEAR(range[1], 1.5, 1e-7);
}

// The optional outputs: the (constant) Jacobian of (u, v), and the position in an orthonormal frame
// on the plane, both for skew axes and a rescaled SRange.
TEST(TxkTextureMapToPlane, JacobianAndObjectCoordinates)
{
  auto mesh = Sphere(0.3, -0.2, 0.5, 2.0);
  const double o[3] = { -1.0, 0.5, 0.25 }, i[3] = { 2.0, 0.5, 0.1 }, j[3] = { 0.4, 1.5, -0.3 };
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(o);
  map->SetAxisI(i);
  map->SetAxisJ(j);
  map->SetSRange(0.5, 2.5);
  map->ComputeJacobianOn();
  map->ComputeObjectCoordinatesOn();
  map->SetOutputPrecision(vtkTxkTextureMapToPlane::DOUBLE_PRECISION);
  map->Update();
  vtkDataSet* out = map->GetOutput();
  vtkDataArray* jac = out->GetPointData()->GetArray("TCoordsJacobian");
  vtkDataArray* obj = out->GetPointData()->GetArray("ObjectCoordinates");
  ASSERT_NE(jac, nullptr);
  ASSERT_NE(obj, nullptr);
  ASSERT_EQ(jac->GetNumberOfComponents(), 6);
  ASSERT_EQ(obj->GetNumberOfComponents(), 3);
  EXPECT_TRUE(vtkDoubleArray::SafeDownCast(jac) != nullptr);
  double e1[3] = { i[0], i[1], i[2] }, n[3], e2[3];
  vtkMath::Normalize(e1);
  vtkMath::Cross(i, j, n);
  vtkMath::Normalize(n);
  vtkMath::Cross(n, e1, e2);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); id += 7)
  {
    const double* p = mesh->GetPoint(id);
    // (u, v) is linear, so a central difference with a unit step is exact up to rounding.
    for (int axis = 0; axis < 3; ++axis)
    {
      double plus[3] = { p[0], p[1], p[2] }, minus[3] = { p[0], p[1], p[2] }, stPlus[2], stMinus[2];
      plus[axis] += 1.0;
      minus[axis] -= 1.0;
      ReferenceST(plus, o, i, j, stPlus);
      ReferenceST(minus, o, i, j, stMinus);
      EXPECT_NEAR(jac->GetComponent(id, axis), (stPlus[0] - stMinus[0]) / 2.0 / 2.0, 1e-12);
      EXPECT_NEAR(jac->GetComponent(id, 3 + axis), (stPlus[1] - stMinus[1]) / 2.0, 1e-12);
    }
    const double d[3] = { p[0] - o[0], p[1] - o[1], p[2] - o[2] };
    EXPECT_NEAR(obj->GetComponent(id, 0), vtkMath::Dot(d, e1), 1e-12);
    EXPECT_NEAR(obj->GetComponent(id, 1), vtkMath::Dot(d, e2), 1e-12);
    EXPECT_NEAR(obj->GetComponent(id, 2), vtkMath::Dot(d, n), 1e-12);
  }
  // Off by default.
  vtkNew<vtkTxkTextureMapToPlane> plain;
  plain->SetInputData(mesh);
  plain->Update();
  EXPECT_EQ(plain->GetOutput()->GetPointData()->GetArray("TCoordsJacobian"), nullptr);
  EXPECT_EQ(plain->GetOutput()->GetPointData()->GetArray("ObjectCoordinates"), nullptr);
}

// ---- bad input: exactly one clear error and an empty output ----

void ExpectOneErrorAndEmptyOutput(vtkTxkTextureMapToPlane* map, const char* wordInMessage)
{
  TxkMessageCatcher catcher;
  map->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find(wordInMessage), std::string::npos) << catcher.Errors()[0];
  EXPECT_EQ(map->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(map->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(map->GetOutput()->GetPointData()->GetTCoords(), nullptr);
}

TEST(TxkTextureMapToPlaneBadInput, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(empty);
  ExpectOneErrorAndEmptyOutput(map, "no points");
}

// A polygon naming a missing point: the least-squares frame reads the points of cells.
TEST(TxkTextureMapToPlaneBadInput, CellOfAMissingPoint)
{
  auto mesh = Sphere();
  const vtkIdType missing = txktest::ReferToMissingPoint(mesh);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetPlaneModeToLeastSquares();
  ExpectOneErrorAndEmptyOutput(map, ("Cell 0 refers to point " + std::to_string(missing)).c_str());
}

// VTK's OBJ reader gives MaterialIds one value per face when the file also has points or
// lines: the error says so and how to mend the input.
TEST(TxkTextureMapToPlaneBadInput, OBJFaceArraysAmongPointsAndLinesAreExplained)
{
  auto mesh = Sphere();
  vtkNew<vtkCellArray> verts;
  const vtkIdType point = 0;
  verts->InsertNextCell(1, &point);
  mesh->SetVerts(verts);
  txktest::AddArrayOfLength(mesh->GetCellData(), "MaterialIds", mesh->GetNumberOfPolys());
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  ExpectOneErrorAndEmptyOutput(map, "one per face, as VTK's OBJ reader gives");
  // A short cell array of another length gets no such guess.
  auto other = Sphere();
  txktest::AddArrayOfLength(other->GetCellData(), "Short", other->GetNumberOfCells() - 1);
  vtkNew<vtkTxkTextureMapToPlane> plain;
  plain->SetInputData(other);
  TxkMessageCatcher catcher;
  plain->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_EQ(catcher.Errors()[0].find("OBJ"), std::string::npos) << catcher.AllErrors();
}

TEST(TxkTextureMapToPlaneBadInput, NaNPoint)
{
  auto mesh = Sphere();
  mesh->GetPoints()->SetPoint(7, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  ExpectOneErrorAndEmptyOutput(map, "point 7 is not finite");
}

TEST(TxkTextureMapToPlaneBadInput, InfinitePoint)
{
  auto mesh = Sphere();
  mesh->GetPoints()->SetPoint(3, 0.0, std::numeric_limits<double>::infinity(), 0.0);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  ExpectOneErrorAndEmptyOutput(map, "point 3 is not finite");
}

TEST(TxkTextureMapToPlaneBadInput, ColinearAxes)
{
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(Sphere());
  map->SetAxisI(1.0, 1.0, 0.0);
  map->SetAxisJ(-2.0, -2.0, 0.0);
  ExpectOneErrorAndEmptyOutput(map, "colinear");
}

TEST(TxkTextureMapToPlaneBadInput, ZeroAxis)
{
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(Sphere());
  map->SetAxisJ(0.0, 0.0, 0.0);
  ExpectOneErrorAndEmptyOutput(map, "zero length");
}

TEST(TxkTextureMapToPlaneBadInput, NaNOrigin)
{
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(Sphere());
  map->SetOrigin(0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  ExpectOneErrorAndEmptyOutput(map, "NaN");
}

TEST(TxkTextureMapToPlaneBadInput, RecoversOnceTheInputIsFixed)
{
  auto mesh = Sphere();
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetAxisJ(2.0, 0.0, 0.0);
  ExpectOneErrorAndEmptyOutput(map, "colinear");
  map->SetAxisJ(0.0, 1.0, 0.0);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  EXPECT_EQ(map->GetOutput()->GetNumberOfPoints(), mesh->GetNumberOfPoints());
}

// A mesh 1e150 across on the default plane (u = x, v = y): its coordinates pass the float range
// of the default storage. One error naming the way out, and an empty output rather than inf;
// in double storage the same mapping is exact.
TEST(TxkTextureMapToPlaneBadInput, CoordinatesBeyondTheFloatStorage)
{
  auto mesh = Sphere();
  txktest::ScalePoints(mesh, 1e150);
  vtkPoints* points = mesh->GetPoints();
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetComputeObjectCoordinates(true);
  ExpectOneErrorAndEmptyOutput(map, "overflow their float storage");
  map->SetOutputPrecision(vtkTxkTextureMapFilter::DOUBLE_PRECISION);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  ASSERT_EQ(tc->GetNumberOfTuples(), points->GetNumberOfPoints());
  for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
  {
    EXPECT_EQ(tc->GetComponent(id, 0), points->GetPoint(id)[0]);
    EXPECT_EQ(tc->GetComponent(id, 1), points->GetPoint(id)[1]);
  }
}

// A mesh 1e-40 across on axes 1e-40 long: (s, t) lie in [-1, 1], but the Jacobian (1e40)
// passes the float range. One error and an empty output, also when the input carries a
// "TCoordsJacobian" (an earlier map's, which this one replaces).
TEST(TxkTextureMapToPlaneBadInput, JacobianBeyondTheFloatStorage)
{
  auto mesh = Sphere(0, 0, 0, 1e-40);
  vtkNew<vtkTxkTextureMapToPlane> earlier;
  earlier->SetInputData(mesh);
  earlier->ComputeJacobianOn();
  earlier->Update();
  ASSERT_NE(earlier->GetOutput()->GetPointData()->GetArray("TCoordsJacobian"), nullptr);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetAxisI(1e-40, 0.0, 0.0);
  map->SetAxisJ(0.0, 1e-40, 0.0);
  map->ComputeJacobianOn();
  map->SetInputData(mesh);
  ExpectOneErrorAndEmptyOutput(map, "TCoordsJacobian of point");
  map->SetInputConnection(earlier->GetOutputPort());
  ExpectOneErrorAndEmptyOutput(map, "TCoordsJacobian of point");
}

TEST(TxkTextureMapToPlaneBadInput, EmptySRange)
{
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(Sphere());
  map->SetSRange(0.5, 0.5);
  ExpectOneErrorAndEmptyOutput(map, "SRange");
}

TEST(TxkTextureMapToPlaneBadInput, NonFiniteTRange)
{
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(Sphere());
  map->SetTRange(0.0, std::numeric_limits<double>::quiet_NaN());
  ExpectOneErrorAndEmptyOutput(map, "TRange");
  map->SetTRange(-std::numeric_limits<double>::infinity(), 1.0);
  ExpectOneErrorAndEmptyOutput(map, "finite and different");
}

TEST(TxkTextureMapToPlaneBadInput, RangesThatOverflowTheAxes)
{
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(Sphere());
  map->SetSRange(-1e308, 1e308); // finite, but s1 - s0 is not
  ExpectOneErrorAndEmptyOutput(map, "beyond double precision");
}

TEST(TxkTextureMapToPlaneBadInput, LeastSquaresOnColinearPoints)
{
  vtkNew<vtkPolyData> line;
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 10; ++k)
  {
    points->InsertNextPoint(1.0 + k, 2.0 - 2.0 * k, 0.5 * k);
  }
  line->SetPoints(points);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(line);
  map->SetPlaneModeToLeastSquares();
  ExpectOneErrorAndEmptyOutput(map, "colinear");
}

TEST(TxkTextureMapToPlaneBadInput, LeastSquaresOnOnePoint)
{
  vtkNew<vtkPolyData> single;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(1.0, 2.0, 3.0);
  single->SetPoints(points);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(single);
  map->SetPlaneModeToLeastSquares();
  ExpectOneErrorAndEmptyOutput(map, "coincident");
}

TEST(TxkTextureMapToPlaneBadInput, BoundingBoxOfALine)
{
  vtkNew<vtkPolyData> line;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  points->InsertNextPoint(0.0, 0.0, 5.0);
  line->SetPoints(points);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(line);
  map->SetPlaneModeToBoundingBox();
  ExpectOneErrorAndEmptyOutput(map, "flat in two directions");
}

TEST(TxkTextureMapToPlaneBadInput, AutomaticPlaneOnANaNPoint)
{
  auto mesh = Sphere();
  mesh->GetPoints()->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetPlaneModeToLeastSquares();
  ExpectOneErrorAndEmptyOutput(map, "point 5 is not finite");
}

} // namespace
