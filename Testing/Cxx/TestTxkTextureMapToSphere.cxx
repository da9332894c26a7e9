// vtkTxkTextureMapToSphere: the lecture's sphere parameterization on real meshes, seams and poles,
// automatic centres, optional outputs, extremes and bad input.
#include "TxkBadInput.h"
#include "TxkPeriodicChecks.h"

#include "vtkTxkTextureMapToSphere.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace
{
using namespace txktest;

constexpr int ThetaResolution = 24;
constexpr int PhiResolution = 13;

vtkSmartPointer<vtkPolyData> UnitSphere(double radius = 1.0, int thetaRes = ThetaResolution,
  int phiRes = PhiResolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(thetaRes);
  sphere->SetPhiResolution(phiRes);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere->GetOutput());
  return copy;
}

struct Placement
{
  double RotationAxis[3];
  double Angle;
  double Translation[3];
  double Radius;
  double A, Theta0Degrees, B, Phi0Degrees;
};

// (u, v) the lecture formula gives at p, and whether p is a pole (theta undefined).
struct Expected
{
  double U, V;
  bool Pole;
};

Expected Formula(const ReferenceFrame& f, const double p[3], double a, double theta0Degrees,
  double b, double phi0Degrees, double radius)
{
  double l[3];
  f.Local(p, l);
  const double rho = std::hypot(l[0], l[1]);
  const double phi = std::atan2(rho, l[2]);
  Expected e;
  // On the axis up to the rounding of the coordinates (meshes 1e8 away carry ~1e-8 of it).
  e.Pole = rho < 1e-9 * radius + 1e-14 * (std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]));
  e.U = WrappedU(f.Theta(p), a, theta0Degrees * Pi / 180.0);
  e.V = b * (phi - phi0Degrees * Pi / 180.0) / Pi;
  return e;
}

struct MappedMesh
{
  vtkSmartPointer<vtkPolyData> Input;
  vtkSmartPointer<vtkTxkTextureMapToSphere> Filter;
  vtkPolyData* Output = nullptr;
};

// A sphere moved as the placement says, mapped with the matching explicit frame.
MappedMesh MapMovedSphere(const Placement& pl, int seamMode = vtkTxkTextureMapToSphere::SPLIT_SEAM,
  int poleMode = vtkTxkTextureMapToSphere::SPLIT_POLES)
{
  MappedMesh run;
  run.Input = Moved(UnitSphere(pl.Radius), pl.RotationAxis, pl.Angle, pl.Translation);
  AddSourceIds(run.Input);
  const double z[3] = { 0, 0, 1 }, ref[3] = { 1, 0.3, 0 };
  double polar[3], reference[3];
  Rotated(pl.RotationAxis, pl.Angle, z, polar);
  Rotated(pl.RotationAxis, pl.Angle, ref, reference);
  run.Filter = vtkSmartPointer<vtkTxkTextureMapToSphere>::New();
  run.Filter->SetInputData(run.Input);
  run.Filter->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  run.Filter->SetCenter(const_cast<double*>(pl.Translation));
  run.Filter->SetPolarAxis(polar);
  run.Filter->SetReferenceDirection(reference);
  run.Filter->SetA(pl.A);
  run.Filter->SetTheta0(pl.Theta0Degrees);
  run.Filter->SetB(pl.B);
  run.Filter->SetPhi0(pl.Phi0Degrees);
  run.Filter->SetSeamMode(seamMode);
  run.Filter->SetPoleMode(poleMode);
  run.Filter->SetOutputPrecision(vtkTxkTextureMapToSphere::DOUBLE_PRECISION);
  TxkMessageCatcher catcher;
  run.Filter->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  run.Output = run.Filter->GetPolyDataOutput();
  return run;
}

// Every output point carries the formula's (u, v) at its position: u modulo the period (seam copies
// carry u + A), and for pole copies only v (their u is the cell's mean).
void ExpectFormula(const MappedMesh& run, const Placement& pl, double tolerance)
{
  double polar[3], reference[3];
  run.Filter->GetPolarAxis(polar);
  run.Filter->GetReferenceDirection(reference);
  const ReferenceFrame frame(pl.Translation, polar, reference);
  vtkDataArray* tc = run.Output->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  ASSERT_EQ(tc->GetNumberOfTuples(), run.Output->GetNumberOfPoints());
  for (vtkIdType id = 0; id < run.Output->GetNumberOfPoints(); ++id)
  {
    double p[3];
    run.Output->GetPoint(id, p);
    const Expected e = Formula(frame, p, pl.A, pl.Theta0Degrees, pl.B, pl.Phi0Degrees, pl.Radius);
    const double u = tc->GetComponent(id, 0), v = tc->GetComponent(id, 1);
    EXPECT_NEAR(v, e.V, tolerance) << "point " << id;
    if (!e.Pole)
    {
      EXPECT_LE(PeriodicDistance(u, e.U, pl.A), tolerance) << "point " << id << ": " << u << " vs " << e.U;
    }
    // Originals lie in [0, A); seam copies in [A/2, 3A/2) at most.
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.5 * pl.A + tolerance);
  }
}

const Placement Placements[] = {
  { { 0, 0, 1 }, 0.0, { 0, 0, 0 }, 1.0, 1.0, 0.0, 1.0, 0.0 },
  { { 1, 2, 0.5 }, 0.7, { 3, -2, 5 }, 2.5, 1.0, 37.0, 1.0, 0.0 },
  { { -1, 0.2, 0.3 }, 2.1, { -4, 1, 0.5 }, 0.75, 0.4, -100.0, 2.0, 20.0 },  // partial cover
  { { 0.3, 1, -0.2 }, -1.2, { 10, 20, 30 }, 3.0, 2.5, 400.0, -0.5, -30.0 }, // repeats, flipped v
};

TEST(TxkTextureMapToSphere, MatchesTheLectureFormulaOnMovedSpheres)
{
  for (const Placement& pl : Placements)
  {
    const MappedMesh run = MapMovedSphere(pl);
    ExpectFormula(run, pl, 1e-6);
  }
}

TEST(TxkTextureMapToSphere, SplitSeamAndPolesLeaveNoWrappingCell)
{
  for (const Placement& pl : Placements)
  {
    const MappedMesh run = MapMovedSphere(pl);
    EXPECT_LE(MaxCellURange(run.Output), 0.5 * pl.A + 1e-9);
    // One meridian of non-pole points is copied for the seam, and each of the 2 * ThetaResolution
    // pole triangles gets its own copy of its pole.
    const vtkIdType seamCopies = PhiResolution - 2, poleCopies = 2 * ThetaResolution;
    EXPECT_EQ(run.Output->GetNumberOfPoints(), run.Input->GetNumberOfPoints() + seamCopies + poleCopies);
    EXPECT_EQ(run.Output->GetNumberOfCells(), run.Input->GetNumberOfCells());
    ExpectPositionsUnchanged(run.Input, run.Output);
    // The input was not touched.
    EXPECT_EQ(run.Input->GetNumberOfPoints(), 2 + ThetaResolution * (PhiResolution - 2));
  }
}

TEST(TxkTextureMapToSphere, EachPoleTriangleGetsItsOwnPoleWithTheMeanU)
{
  const Placement& pl = Placements[1];
  const MappedMesh run = MapMovedSphere(pl);
  vtkDataArray* tc = run.Output->GetPointData()->GetTCoords();
  double polar[3], reference[3];
  run.Filter->GetPolarAxis(polar);
  run.Filter->GetReferenceDirection(reference);
  const ReferenceFrame frame(pl.Translation, polar, reference);
  std::set<vtkIdType> usedPoles;
  int poleCells = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < run.Output->GetNumberOfCells(); ++c)
  {
    run.Output->GetCellPoints(c, ids);
    vtkIdType pole = -1;
    double sum = 0.0;
    int others = 0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      run.Output->GetPoint(ids->GetId(k), p);
      if (Formula(frame, p, 1, 0, 1, 0, pl.Radius).Pole)
      {
        pole = ids->GetId(k);
      }
      else
      {
        sum += tc->GetComponent(ids->GetId(k), 0);
        ++others;
      }
    }
    if (pole < 0)
    {
      continue;
    }
    ++poleCells;
    EXPECT_TRUE(usedPoles.insert(pole).second) << "pole point " << pole << " shared by cells";
    EXPECT_NEAR(tc->GetComponent(pole, 0), sum / others, 1e-9);
  }
  EXPECT_EQ(poleCells, 2 * ThetaResolution);
}

TEST(TxkTextureMapToSphere, KeepPolesAndNoSplit)
{
  const Placement& pl = Placements[1];
  const MappedMesh keep = MapMovedSphere(pl, vtkTxkTextureMapToSphere::SPLIT_SEAM, vtkTxkTextureMapToSphere::KEEP_POLES);
  EXPECT_EQ(keep.Output->GetNumberOfPoints(), keep.Input->GetNumberOfPoints() + PhiResolution - 2);
  ExpectPositionsUnchanged(keep.Input, keep.Output);
  ExpectFormula(keep, pl, 1e-6);

  const MappedMesh none = MapMovedSphere(pl, vtkTxkTextureMapToSphere::NO_SPLIT);
  EXPECT_EQ(none.Output->GetNumberOfPoints(), none.Input->GetNumberOfPoints());
  EXPECT_EQ(none.Output->GetNumberOfCells(), none.Input->GetNumberOfCells());
  // Without splitting the cells along the seam wrap: that is what SPLIT_SEAM exists for.
  EXPECT_GT(MaxCellURange(none.Output), 0.5 * pl.A);
  vtkDataArray* tc = none.Output->GetPointData()->GetTCoords();
  for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
  {
    EXPECT_GE(tc->GetComponent(id, 0), 0.0);
    EXPECT_LT(tc->GetComponent(id, 0), pl.A);
  }
  ExpectFormula(none, pl, 1e-6);
}

// A float mesh whose poles are off the axis by float rounding still gets its poles split.
TEST(TxkTextureMapToSphere, FloatPointsStillHaveTheirPolesRecognised)
{
  const Placement& pl = Placements[1];
  auto moved = Moved(UnitSphere(pl.Radius), pl.RotationAxis, pl.Angle, pl.Translation);
  vtkNew<vtkPoints> floats;
  floats->SetDataTypeToFloat();
  floats->DeepCopy(moved->GetPoints());
  moved->SetPoints(floats);
  const double z[3] = { 0, 0, 1 };
  double polar[3];
  Rotated(pl.RotationAxis, pl.Angle, z, polar);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(moved);
  map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  map->SetCenter(const_cast<double*>(pl.Translation));
  map->SetPolarAxis(polar);
  map->SetReferenceDirection(1, 0, 0);
  map->Update();
  vtkPolyData* out = map->GetPolyDataOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), moved->GetNumberOfPoints() + PhiResolution - 2 + 2 * ThetaResolution);
  EXPECT_LE(MaxCellURange(out), 0.5 + 1e-6);
  EXPECT_TRUE(vtkFloatArray::SafeDownCast(out->GetPointData()->GetTCoords()) != nullptr);
}

TEST(TxkTextureMapToSphere, JacobianAndObjectCoordinates)
{
  const Placement& pl = Placements[2];
  MappedMesh run;
  run.Input = Moved(UnitSphere(pl.Radius), pl.RotationAxis, pl.Angle, pl.Translation);
  const double z[3] = { 0, 0, 1 }, ref[3] = { 1, 0.3, 0 };
  double polar[3], reference[3];
  Rotated(pl.RotationAxis, pl.Angle, z, polar);
  Rotated(pl.RotationAxis, pl.Angle, ref, reference);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(run.Input);
  map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  map->SetCenter(const_cast<double*>(pl.Translation));
  map->SetPolarAxis(polar);
  map->SetReferenceDirection(reference);
  map->SetA(pl.A);
  map->SetTheta0(pl.Theta0Degrees);
  map->SetB(pl.B);
  map->SetPhi0(pl.Phi0Degrees);
  map->SetSeamMode(vtkTxkTextureMapToSphere::NO_SPLIT);
  map->ComputeJacobianOn();
  map->ComputeObjectCoordinatesOn();
  map->Update();
  vtkDataSet* out = map->GetOutput();
  vtkDataArray* jac = out->GetPointData()->GetArray("TCoordsJacobian");
  vtkDataArray* obj = out->GetPointData()->GetArray("ObjectCoordinates");
  ASSERT_NE(jac, nullptr);
  ASSERT_NE(obj, nullptr);
  EXPECT_EQ(jac->GetNumberOfComponents(), 6);
  EXPECT_EQ(obj->GetNumberOfComponents(), 3);
  EXPECT_TRUE(vtkFloatArray::SafeDownCast(jac) != nullptr); // OutputPrecision single by default
  const ReferenceFrame frame(pl.Translation, polar, reference);
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    double p[3], local[3];
    out->GetPoint(id, p);
    frame.Local(p, local);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(obj->GetComponent(id, k), local[k], 1e-5);
    }
    const Expected e = Formula(frame, p, pl.A, pl.Theta0Degrees, pl.B, pl.Phi0Degrees, pl.Radius);
    if (e.Pole)
    {
      for (int k = 0; k < 6; ++k)
      {
        EXPECT_EQ(jac->GetComponent(id, k), 0.0);
      }
      continue;
    }
    // Central differences of the formula itself.
    const double h = 1e-6 * pl.Radius;
    for (int axis = 0; axis < 3; ++axis)
    {
      double plus[3] = { p[0], p[1], p[2] }, minus[3] = { p[0], p[1], p[2] };
      plus[axis] += h;
      minus[axis] -= h;
      const Expected ep = Formula(frame, plus, pl.A, pl.Theta0Degrees, pl.B, pl.Phi0Degrees, pl.Radius);
      const Expected em = Formula(frame, minus, pl.A, pl.Theta0Degrees, pl.B, pl.Phi0Degrees, pl.Radius);
      double du = ep.U - em.U;
      du -= pl.A * std::round(du / pl.A);
      const double gu = jac->GetComponent(id, axis), gv = jac->GetComponent(id, 3 + axis);
      EXPECT_NEAR(gu, du / (2 * h), 1e-4 * (1.0 + std::abs(gu)));
      EXPECT_NEAR(gv, (ep.V - em.V) / (2 * h), 1e-4 * (1.0 + std::abs(gv)));
    }
  }
}

TEST(TxkTextureMapToSphere, AutomaticCenters)
{
  // A sphere whose northern half is meshed coarsely and southern half finely: the plain point
  // average sits far south, the surface's centroid does not.
  vtkNew<vtkAppendPolyData> append;
  for (int half = 0; half < 2; ++half)
  {
    vtkNew<vtkSphereSource> s;
    s->SetCenter(1, 2, 3);
    s->SetRadius(2.0);
    s->SetThetaResolution(half == 0 ? 8 : 48);
    s->SetPhiResolution(half == 0 ? 3 : 40);
    s->SetStartPhi(half == 0 ? 0.0 : 90.0);
    s->SetEndPhi(half == 0 ? 90.0 : 180.0);
    s->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    append->AddInputConnection(s->GetOutputPort());
  }
  append->Update();
  vtkPolyData* mesh = append->GetOutput();
  // Independent references.
  double areaCentroid[3] = { 0, 0, 0 }, pointMean[3] = { 0, 0, 0 }, totalArea = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    double a[3], b[3], d[3], ab[3], ad[3], n[3];
    mesh->GetPoint(ids->GetId(0), a);
    mesh->GetPoint(ids->GetId(1), b);
    mesh->GetPoint(ids->GetId(2), d);
    vtkMath::Subtract(b, a, ab);
    vtkMath::Subtract(d, a, ad);
    vtkMath::Cross(ab, ad, n);
    const double area = 0.5 * vtkMath::Norm(n);
    for (int k = 0; k < 3; ++k)
    {
      areaCentroid[k] += area * (a[k] + b[k] + d[k]) / 3.0;
    }
    totalArea += area;
  }
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    for (int k = 0; k < 3; ++k)
    {
      pointMean[k] += mesh->GetPoint(id)[k] / mesh->GetNumberOfPoints();
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    areaCentroid[k] /= totalArea;
  }
  ASSERT_GT(std::abs(pointMean[2] - areaCentroid[2]), 0.1); // the test can tell them apart
  double bounds[6];
  mesh->GetBounds(bounds);
  const double boxCenter[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };

  for (int mode : { int(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID),
         int(vtkTxkTextureMapToSphere::BOUNDING_BOX) })
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputData(mesh);
    map->SetAutomaticCenter(mode);
    map->SetCenter(100, 100, 100); // ignored
    map->ComputeObjectCoordinatesOn();
    map->SetOutputPrecision(vtkTxkTextureMapToSphere::DOUBLE_PRECISION);
    map->Update();
    // With the default frame (polar z, reference x) the object coordinates are p - Center.
    vtkDataSet* out = map->GetOutput();
    vtkDataArray* obj = out->GetPointData()->GetArray("ObjectCoordinates");
    ASSERT_NE(obj, nullptr);
    const double* expected = mode == vtkTxkTextureMapToSphere::BOUNDING_BOX ? boxCenter : areaCentroid;
    for (vtkIdType id = 0; id < out->GetNumberOfPoints(); id += 17)
    {
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(out->GetPoint(id)[k] - obj->GetComponent(id, k), expected[k], 1e-9) << "mode " << mode;
      }
    }
  }
}

// ---- extremes ----

TEST(TxkTextureMapToSphereExtremes, FarFromTheOriginAndTinyAndHugeRadii)
{
  const Placement extremes[] = {
    { { 1, 1, 0 }, 0.4, { 1e8, -1e8, 1e8 }, 1.0, 1.0, 10.0, 1.0, 0.0 },
    { { 0, 1, 1 }, 1.1, { 1e-9, 2e-9, 0 }, 1e-9, 1.0, 0.0, 1.0, 0.0 },
    { { 1, 0, 1 }, -0.3, { 1e9, 0, -1e9 }, 1e9, 0.5, 45.0, 1.0, 0.0 },
  };
  for (const Placement& pl : extremes)
  {
    const MappedMesh run = MapMovedSphere(pl);
    ExpectFormula(run, pl, 1e-6);
    EXPECT_LE(MaxCellURange(run.Output), 0.5 * pl.A + 1e-6);
    EXPECT_EQ(run.Output->GetNumberOfPoints(),
      run.Input->GetNumberOfPoints() + PhiResolution - 2 + 2 * ThetaResolution);
  }
}

TEST(TxkTextureMapToSphereExtremes, CentreAxisAndPolePointsGiveFiniteValues)
{
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0, 0, 0);  // the centre
  points->InsertNextPoint(0, 0, 2);  // north pole
  points->InsertNextPoint(0, 0, -3); // south pole
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType t0[3] = { 0, 3, 4 }, t1[3] = { 1, 3, 4 }, t2[3] = { 2, 4, 3 };
  polys->InsertNextCell(3, t0);
  polys->InsertNextCell(3, t1);
  polys->InsertNextCell(3, t2);
  mesh->SetPolys(polys);
  for (int seam : { int(vtkTxkTextureMapToSphere::SPLIT_SEAM), int(vtkTxkTextureMapToSphere::NO_SPLIT) })
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputData(mesh);
    map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
    map->SetSeamMode(seam);
    map->ComputeJacobianOn();
    map->SetOutputPrecision(vtkTxkTextureMapToSphere::DOUBLE_PRECISION);
    TxkMessageCatcher catcher;
    map->Update();
    EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    vtkDataSet* out = map->GetOutput();
    ExpectAllFinite(out->GetPointData()->GetTCoords());
    ExpectAllFinite(out->GetPointData()->GetArray("TCoordsJacobian"));
    vtkDataArray* tc = out->GetPointData()->GetTCoords();
    // The original points keep their ids; documented values where theta is undefined.
    EXPECT_EQ(tc->GetComponent(1, 1), 0.0);
    EXPECT_EQ(tc->GetComponent(2, 1), 1.0);
    if (seam == vtkTxkTextureMapToSphere::NO_SPLIT)
    {
      EXPECT_EQ(tc->GetComponent(0, 0), 0.0);
      EXPECT_EQ(tc->GetComponent(1, 0), 0.0);
      EXPECT_EQ(tc->GetComponent(2, 0), 0.0);
    }
    EXPECT_NEAR(tc->GetComponent(4, 0), 0.25, 1e-15);
    EXPECT_NEAR(tc->GetComponent(3, 1), 0.5, 1e-15);
  }
}

TEST(TxkTextureMapToSphereExtremes, DegenerateAndZeroAreaTriangles)
{
  auto mesh = UnitSphere();
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType same[3] = { 5, 5, 5 }, twice[3] = { 7, 8, 7 }, pole[3] = { 0, 0, 9 };
  polys->InsertNextCell(3, same);
  polys->InsertNextCell(3, twice);
  polys->InsertNextCell(3, pole);
  // Three colinear points appended as a sliver along the seam direction.
  const vtkIdType a = mesh->GetPoints()->InsertNextPoint(1.0, -1e-12, 0.0);
  const vtkIdType b = mesh->GetPoints()->InsertNextPoint(2.0, 0.0, 0.0);
  const vtkIdType c = mesh->GetPoints()->InsertNextPoint(3.0, 1e-12, 0.0);
  const vtkIdType sliver[3] = { a, b, c };
  polys->InsertNextCell(3, sliver);
  mesh->GetPointData()->Initialize(); // the appended points have no normals
  for (int center : { int(vtkTxkTextureMapToSphere::OFF), int(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID) })
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputData(mesh);
    map->SetAutomaticCenter(center);
    TxkMessageCatcher catcher;
    map->Update();
    EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    vtkDataSet* out = map->GetOutput();
    EXPECT_EQ(out->GetNumberOfCells(), mesh->GetNumberOfCells());
    EXPECT_GE(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
    ExpectAllFinite(out->GetPointData()->GetTCoords());
  }
}

// u is periodic in Theta0 with a period of 360 degrees: whole turns added to it change nothing,
// however many. (v is linear in Phi0, which is therefore used as it is.)
TEST(TxkTextureMapToSphere, WholeTurnsOfTheta0ChangeNoU)
{
  Placement pl = Placements[1];
  pl.Theta0Degrees = 30.0;
  const MappedMesh run = MapMovedSphere(pl, vtkTxkTextureMapToSphere::NO_SPLIT);
  vtkSmartPointer<vtkDataArray> base = run.Output->GetPointData()->GetTCoords(); // kept on reruns
  for (double turns : { 1.0, 1e6, 1e12, -1e9 })
  {
    run.Filter->SetTheta0(30.0 + 360.0 * turns);
    run.Filter->Update();
    vtkDataArray* tc = run.Filter->GetOutput()->GetPointData()->GetTCoords();
    ASSERT_EQ(tc->GetNumberOfTuples(), base->GetNumberOfTuples());
    for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
    {
      EXPECT_LE(PeriodicDistance(tc->GetComponent(id, 0), base->GetComponent(id, 0), pl.A), 1e-15)
        << turns << " turns, point " << id;
      EXPECT_EQ(tc->GetComponent(id, 1), base->GetComponent(id, 1));
    }
  }
}

TEST(TxkTextureMapToSphere, MapsImageDataWithoutSplitting)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(6, 5, 4);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(0.4, 0.5, 0.6);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(image);
  map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  map->SetCenter(0.1, 0.2, 0.3);
  map->Update();
  vtkImageData* out = vtkImageData::SafeDownCast(map->GetOutput());
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetNumberOfPoints(), image->GetNumberOfPoints());
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  const double c[3] = { 0.1, 0.2, 0.3 }, z[3] = { 0, 0, 1 }, x[3] = { 1, 0, 0 };
  const ReferenceFrame frame(c, z, x);
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    const Expected e = Formula(frame, image->GetPoint(id), 1, 0, 1, 0, 1.0);
    EXPECT_NEAR(tc->GetComponent(id, 1), e.V, 1e-6);
    if (!e.Pole)
    {
      EXPECT_LE(PeriodicDistance(tc->GetComponent(id, 0), e.U, 1.0), 1e-6);
    }
  }
}

// Input point arrays are the user's and are passed on as they are, NaN included, also where the
// seams and poles copy their points: only the arrays the map adds must be finite.
TEST(TxkTextureMapToSphere, InputArraysWithNaNArePassedOn)
{
  auto mesh = UnitSphere();
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  field->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    field->SetValue(id, id % 5 == 0 ? std::numeric_limits<double>::quiet_NaN() : 1.0 * id);
  }
  mesh->GetPointData()->AddArray(field);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(mesh);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkDataSet* output = map->GetOutput();
  ASSERT_GT(output->GetNumberOfPoints(), mesh->GetNumberOfPoints()); // seams and poles copied
  ASSERT_NE(output->GetPointData()->GetTCoords(), nullptr);
  vtkDataArray* passed = output->GetPointData()->GetArray("Field");
  ASSERT_NE(passed, nullptr);
  EXPECT_TRUE(std::isnan(passed->GetComponent(0, 0)));
}

// ---- bad input: exactly one clear error and an empty output ----

// A sphere 1e-40 across has gradients of about 1e40, beyond the default float storage of the
// Jacobian: one error and an empty output, also when the input already has a "TCoordsJacobian"
// (an earlier map's, in double): the map replaces it, so the check must not take it for an input
// array passed on.
TEST(TxkTextureMapToSphereBadInput, JacobianBeyondTheFloatStorage)
{
  auto tiny = UnitSphere();
  txktest::ScalePoints(tiny, 1e-40);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->ComputeJacobianOn();
  map->SetInputData(tiny);
  ExpectOneErrorAndEmptyOutput(map, "TCoordsJacobian of point");

  vtkNew<vtkTxkTextureMapToSphere> earlier;
  earlier->ComputeJacobianOn();
  earlier->SetOutputPrecision(vtkTxkTextureMapToSphere::DOUBLE_PRECISION);
  earlier->SetInputData(tiny);
  earlier->Update();
  ASSERT_NE(earlier->GetOutput()->GetPointData()->GetArray("TCoordsJacobian"), nullptr);
  map->SetInputConnection(earlier->GetOutputPort());
  ExpectOneErrorAndEmptyOutput(map, "TCoordsJacobian of point");
}

TEST(TxkTextureMapToSphereBadInput, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(empty);
  ExpectOneErrorAndEmptyOutput(map, "no points");
}

TEST(TxkTextureMapToSphereBadInput, CellOfAMissingPoint)
{
  auto mesh = UnitSphere();
  const vtkIdType missing = txktest::ReferToMissingPoint(mesh);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(mesh);
  ExpectOneErrorAndEmptyOutput(map, ("Cell 0 refers to point " + std::to_string(missing)).c_str());
}

TEST(TxkTextureMapToSphereBadInput, NaNPoint)
{
  auto mesh = UnitSphere();
  mesh->GetPoints()->SetPoint(7, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  for (int center : { int(vtkTxkTextureMapToSphere::OFF), int(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID) })
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputData(mesh);
    map->SetAutomaticCenter(center);
    ExpectOneErrorAndEmptyOutput(map, "point 7 is not finite");
  }
}

// Datasets with implicit points: an image whose spacing is NaN, a rectilinear grid with a NaN
// coordinate. No point array holds a NaN, yet every point (or a plane of them) is one: the maps
// gave NaN texture coordinates before.
TEST(TxkTextureMapToSphereBadInput, NaNImplicitPoints)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 5, 2);
  image->SetSpacing(std::numeric_limits<double>::quiet_NaN(), 1.0, 1.0);
  vtkNew<vtkRectilinearGrid> grid;
  grid->SetDimensions(3, 2, 2);
  vtkNew<vtkDoubleArray> x, yz;
  for (double v : { 0.0, std::numeric_limits<double>::quiet_NaN(), 2.0 })
  {
    x->InsertNextValue(v);
  }
  yz->InsertNextValue(0.0);
  yz->InsertNextValue(1.0);
  grid->SetXCoordinates(x);
  grid->SetYCoordinates(yz);
  grid->SetZCoordinates(yz);
  for (int center : { int(vtkTxkTextureMapToSphere::OFF), int(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID) })
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetAutomaticCenter(center);
    map->SetInputData(image);
    ExpectOneErrorAndEmptyOutput(map, "spacing nan, 1, 1");
    map->SetInputData(grid);
    ExpectOneErrorAndEmptyOutput(map, "x coordinate 1 is nan");
  }
}

// u beyond the float storage: one error naming the coordinates (before, the seam split refused
// them and was blamed).
TEST(TxkTextureMapToSphereBadInput, CoverThatOverflows)
{
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(UnitSphere());
  map->SetA(1e300);
  ExpectOneErrorAndEmptyOutput(map, "The TCoords of point");
}

TEST(TxkTextureMapToSphereBadInput, InvalidFrames)
{
  auto mesh = UnitSphere();
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputData(mesh);
    map->SetPolarAxis(0, 0, 0);
    ExpectOneErrorAndEmptyOutput(map, "axis has zero length");
  }
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputData(mesh);
    map->SetReferenceDirection(0, 0, -2);
    ExpectOneErrorAndEmptyOutput(map, "parallel");
  }
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputData(mesh);
    map->SetA(0.0);
    ExpectOneErrorAndEmptyOutput(map, "cover");
  }
  {
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputData(mesh);
    map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
    map->SetCenter(0, std::numeric_limits<double>::infinity(), 0);
    ExpectOneErrorAndEmptyOutput(map, "NaN or infinite");
  }
}

} // namespace
