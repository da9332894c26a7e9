// vtkTxkTextureMapToPlane: the lecture's plane parameterization on real VTK datasets, and bad input.
#include "TxkMessageCatcher.h"

#include "vtkTxkTextureMapToPlane.h"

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

} // namespace
