// vtkTxkTextureMapToCylinder: the lecture's cylinder parameterization on real meshes, the seam,
// points on the axis, the automatic frame, optional outputs, extremes and bad input.
#include "TxkBadInput.h"
#include "TxkPeriodicChecks.h"

#include "vtkTxkTextureMapToCylinder.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCylinderSource.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"

#include <limits>
#include <set>
#include <string>

namespace
{
using namespace txktest;

constexpr int Resolution = 20;

// vtkCylinderSource's axis is y, through its centre.
vtkSmartPointer<vtkPolyData> Cylinder(double radius, double height, bool capping = false,
  int resolution = Resolution)
{
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetRadius(radius);
  cylinder->SetHeight(height);
  cylinder->SetResolution(resolution);
  cylinder->SetCapping(capping);
  cylinder->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  cylinder->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(cylinder->GetOutput());
  return copy;
}

struct Placement
{
  double RotationAxis[3];
  double Angle;
  double Translation[3];
  double Radius, Height;
  double A, Theta0Degrees, B, Z0, RepeatHeight;
};

struct Expected
{
  double U, V;
  bool OnAxis;
};

Expected Formula(const ReferenceFrame& f, const double p[3], const Placement& pl)
{
  double l[3];
  f.Local(p, l);
  Expected e;
  e.OnAxis = std::hypot(l[0], l[1]) <
    1e-9 * pl.Radius + 1e-14 * (std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]));
  e.U = WrappedU(f.Theta(p), pl.A, pl.Theta0Degrees * Pi / 180.0);
  e.V = pl.B * (l[2] - pl.Z0) / pl.RepeatHeight;
  return e;
}

struct MappedMesh
{
  vtkSmartPointer<vtkPolyData> Input;
  vtkSmartPointer<vtkTxkTextureMapToCylinder> Filter;
  vtkPolyData* Output = nullptr;
  double Axis[3], Reference[3];
};

vtkSmartPointer<vtkTxkTextureMapToCylinder> ExplicitFilter(vtkPolyData* input, const Placement& pl,
  double axis[3], double reference[3])
{
  const double y[3] = { 0, 1, 0 }, ref[3] = { 0.2, 0.5, 1 };
  Rotated(pl.RotationAxis, pl.Angle, y, axis);
  Rotated(pl.RotationAxis, pl.Angle, ref, reference);
  auto map = vtkSmartPointer<vtkTxkTextureMapToCylinder>::New();
  map->SetInputData(input);
  map->AutomaticFrameOff();
  map->SetBase(const_cast<double*>(pl.Translation));
  map->SetAxis(axis);
  map->SetReferenceDirection(reference);
  map->SetHeight(pl.RepeatHeight);
  map->SetA(pl.A);
  map->SetTheta0(pl.Theta0Degrees);
  map->SetB(pl.B);
  map->SetZ0(pl.Z0);
  map->SetOutputPrecision(vtkTxkTextureMapToCylinder::DOUBLE_PRECISION);
  return map;
}

MappedMesh MapMovedCylinder(const Placement& pl, int seamMode = vtkTxkTextureMapToCylinder::SPLIT_SEAM,
  bool capping = false)
{
  MappedMesh run;
  run.Input = Moved(Cylinder(pl.Radius, pl.Height, capping), pl.RotationAxis, pl.Angle, pl.Translation);
  run.Input->GetPointData()->Initialize(); // drop the source's own normals and tcoords
  AddSourceIds(run.Input);
  run.Filter = ExplicitFilter(run.Input, pl, run.Axis, run.Reference);
  run.Filter->SetSeamMode(seamMode);
  TxkMessageCatcher catcher;
  run.Filter->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  run.Output = run.Filter->GetPolyDataOutput();
  return run;
}

void ExpectFormula(const MappedMesh& run, const Placement& pl, double tolerance)
{
  const ReferenceFrame frame(pl.Translation, run.Axis, run.Reference);
  vtkDataArray* tc = run.Output->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  ASSERT_EQ(tc->GetNumberOfTuples(), run.Output->GetNumberOfPoints());
  for (vtkIdType id = 0; id < run.Output->GetNumberOfPoints(); ++id)
  {
    double p[3];
    run.Output->GetPoint(id, p);
    const Expected e = Formula(frame, p, pl);
    const double u = tc->GetComponent(id, 0), v = tc->GetComponent(id, 1);
    EXPECT_NEAR(v, e.V, tolerance * (1.0 + std::abs(e.V))) << "point " << id;
    if (!e.OnAxis)
    {
      EXPECT_LE(PeriodicDistance(u, e.U, pl.A), tolerance) << "point " << id << ": " << u << " vs " << e.U;
    }
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.5 * pl.A + tolerance);
  }
}

const Placement Placements[] = {
  { { 0, 0, 1 }, 0.0, { 0, 0, 0 }, 0.5, 1.0, 1.0, 0.0, 1.0, 0.0, 1.0 },
  { { 1, 2, 0.5 }, 0.7, { 3, -2, 5 }, 1.5, 4.0, 1.0, 33.0, 1.0, -2.0, 4.0 },
  { { -1, 0.2, 0.3 }, 2.1, { -4, 1, 0.5 }, 0.75, 2.0, 0.3, -77.0, 2.0, 0.5, 1.5 }, // partial cover
  { { 0.3, 1, -0.2 }, -1.2, { 10, 20, 30 }, 3.0, 1.0, 3.0, 725.0, -1.0, 0.0, 0.25 }, // repeats
};

TEST(TxkTextureMapToCylinder, MatchesTheLectureFormulaOnMovedCylinders)
{
  for (const Placement& pl : Placements)
  {
    ExpectFormula(MapMovedCylinder(pl), pl, 1e-6);
    ExpectFormula(MapMovedCylinder(pl, vtkTxkTextureMapToCylinder::NO_SPLIT), pl, 1e-6);
  }
}

TEST(TxkTextureMapToCylinder, SplitSeamLeavesNoWrappingCell)
{
  for (const Placement& pl : Placements)
  {
    const MappedMesh run = MapMovedCylinder(pl);
    EXPECT_LE(MaxCellURange(run.Output), 0.5 * pl.A + 1e-9);
    // One column (a bottom and a top point) is copied for the seam.
    EXPECT_EQ(run.Output->GetNumberOfPoints(), run.Input->GetNumberOfPoints() + 2);
    EXPECT_EQ(run.Output->GetNumberOfCells(), run.Input->GetNumberOfCells());
    ExpectPositionsUnchanged(run.Input, run.Output);

    const MappedMesh none = MapMovedCylinder(pl, vtkTxkTextureMapToCylinder::NO_SPLIT);
    EXPECT_EQ(none.Output->GetNumberOfPoints(), none.Input->GetNumberOfPoints());
    EXPECT_GT(MaxCellURange(none.Output), 0.5 * pl.A);
  }
}

// The caps of vtkCylinderSource are single polygons around the whole circle: no cut can make
// them narrow (whatever the splitter does with them), while every side quad is split.
TEST(TxkTextureMapToCylinder, CappedCylinderSplitsItsSide)
{
  const Placement& pl = Placements[1];
  const MappedMesh run = MapMovedCylinder(pl, vtkTxkTextureMapToCylinder::SPLIT_SEAM, true);
  EXPECT_EQ(run.Output->GetNumberOfCells(), run.Input->GetNumberOfCells());
  EXPECT_GE(run.Output->GetNumberOfPoints(), run.Input->GetNumberOfPoints() + 2);
  ExpectPositionsUnchanged(run.Input, run.Output);
  ExpectFormula(run, pl, 1e-6);
  vtkDataArray* tc = run.Output->GetPointData()->GetTCoords();
  vtkNew<vtkIdList> ids;
  int sides = 0;
  for (vtkIdType c = 0; c < run.Output->GetNumberOfCells(); ++c)
  {
    run.Output->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 4)
    {
      continue; // a cap
    }
    ++sides;
    double lo = 1e300, hi = -1e300;
    for (vtkIdType k = 0; k < 4; ++k)
    {
      lo = std::min(lo, tc->GetComponent(ids->GetId(k), 0));
      hi = std::max(hi, tc->GetComponent(ids->GetId(k), 0));
    }
    EXPECT_LE(hi - lo, 0.5 * pl.A);
  }
  EXPECT_EQ(sides, Resolution);
}

// Caps triangulated as fans around a centre point on the axis: theta is undefined there, so with
// SPLIT_POLES every fan triangle gets its own centre with the triangle's mean u.
TEST(TxkTextureMapToCylinder, FanCapCentresOnTheAxisAreSplit)
{
  auto mesh = Cylinder(1.0, 2.0);
  mesh->GetPointData()->Initialize();
  vtkPoints* points = mesh->GetPoints();
  const vtkIdType ring = points->GetNumberOfPoints();
  vtkCellArray* polys = mesh->GetPolys();
  int fanTriangles = 0;
  for (double y : { -1.0, 1.0 })
  {
    const vtkIdType centre = points->InsertNextPoint(0.0, y, 0.0);
    std::vector<vtkIdType> rim;
    for (vtkIdType id = 0; id < ring; ++id)
    {
      if (std::abs(points->GetPoint(id)[1] - y) < 1e-12)
      {
        rim.push_back(id);
      }
    }
    ASSERT_EQ(rim.size(), static_cast<size_t>(Resolution));
    // Sort the rim by angle so the fan is a proper disc.
    std::sort(rim.begin(), rim.end(), [points](vtkIdType a, vtkIdType b) {
      const double* p = points->GetPoint(a);
      const double ta = std::atan2(p[2], p[0]);
      const double* q = points->GetPoint(b);
      return ta < std::atan2(q[2], q[0]);
    });
    for (size_t k = 0; k < rim.size(); ++k)
    {
      const vtkIdType tri[3] = { centre, rim[k], rim[(k + 1) % rim.size()] };
      polys->InsertNextCell(3, tri);
      ++fanTriangles;
    }
  }
  AddSourceIds(mesh);
  vtkNew<vtkTxkTextureMapToCylinder> map;
  map->SetInputData(mesh);
  map->AutomaticFrameOff();
  map->SetAxis(0, 1, 0);
  map->SetReferenceDirection(1, 0, 0);
  map->SetBase(0, -1, 0);
  map->SetHeight(2.0);
  map->ComputeJacobianOn();
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkPolyData* out = map->GetPolyDataOutput();
  EXPECT_LE(MaxCellURange(out), 0.5 + 1e-6);
  // The seam copies one side column (2 points, shared by the side and the caps' straddling fan
  // triangles); each fan triangle gets its own centre.
  EXPECT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints() + 2 + fanTriangles);
  ExpectPositionsUnchanged(mesh, out);
  ExpectAllFinite(out->GetPointData()->GetArray("TCoordsJacobian"));
  // The original centres have u = 0 and du = 0 (documented).
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  vtkDataArray* jac = out->GetPointData()->GetArray("TCoordsJacobian");
  EXPECT_EQ(tc->GetComponent(ring, 0), 0.0);
  EXPECT_NEAR(tc->GetComponent(ring, 1), 0.0, 1e-7);
  EXPECT_NEAR(tc->GetComponent(ring + 1, 1), 1.0, 1e-7);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(jac->GetComponent(ring, k), 0.0);
  }
  EXPECT_NEAR(jac->GetComponent(ring, 4), 0.5, 1e-7); // dv/dy = 1 / Height
}

// A tall and a flat cylinder, moved: the automatic frame finds the axis (the distinct principal
// axis), puts v = 0 and v = 1 at the two ends, and u follows theta up to the choice of reference.
TEST(TxkTextureMapToCylinder, AutomaticFrameFindsTheAxisAndHeight)
{
  struct Case
  {
    double Radius, Height;
  };
  for (const Case& c : { Case{ 0.5, 3.0 }, Case{ 2.0, 0.3 } })
  {
    const double rotation[3] = { 1, 2, 0.5 }, translation[3] = { 3, -2, 5 };
    const double angle = 0.7;
    auto input = Moved(Cylinder(c.Radius, c.Height, false, 48), rotation, angle, translation);
    input->GetPointData()->Initialize();
    vtkNew<vtkTxkTextureMapToCylinder> map;
    map->SetInputData(input);
    map->SetSeamMode(vtkTxkTextureMapToCylinder::NO_SPLIT);
    map->SetOutputPrecision(vtkTxkTextureMapToCylinder::DOUBLE_PRECISION);
    TxkMessageCatcher catcher;
    map->Update();
    ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    vtkDataSet* out = map->GetOutput();
    vtkDataArray* tc = out->GetPointData()->GetTCoords();
    const double y[3] = { 0, 1, 0 }, x[3] = { 1, 0, 0 };
    double axis[3], reference[3];
    Rotated(rotation, angle, y, axis);
    Rotated(rotation, angle, x, reference);
    const ReferenceFrame truth(translation, axis, reference);
    // Orientation of the fitted axis relative to the true one, from the first point.
    double l0[3];
    truth.Local(out->GetPoint(0), l0);
    const double sign = std::abs(tc->GetComponent(0, 1) - (l0[2] / c.Height + 0.5)) < 1e-6 ? 1.0 : -1.0;
    double offset = 0.0;
    for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
    {
      double l[3];
      truth.Local(out->GetPoint(id), l);
      const double vTrue = sign > 0 ? l[2] / c.Height + 0.5 : 0.5 - l[2] / c.Height;
      EXPECT_NEAR(tc->GetComponent(id, 1), vTrue, 1e-6) << "radius " << c.Radius;
      // u - sign * theta / 2pi is the same for every point (the fitted reference is a rotation).
      const double shifted = tc->GetComponent(id, 0) - sign * truth.Theta(out->GetPoint(id)) / (2 * Pi);
      if (id == 0)
      {
        offset = shifted;
      }
      EXPECT_LE(PeriodicDistance(shifted, offset, 1.0), 1e-6) << "radius " << c.Radius;
    }
  }
}

TEST(TxkTextureMapToCylinder, JacobianAndObjectCoordinates)
{
  const Placement& pl = Placements[2];
  MappedMesh run;
  run.Input = Moved(Cylinder(pl.Radius, pl.Height), pl.RotationAxis, pl.Angle, pl.Translation);
  auto map = ExplicitFilter(run.Input, pl, run.Axis, run.Reference);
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
  const ReferenceFrame frame(pl.Translation, run.Axis, run.Reference);
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    double p[3], local[3];
    out->GetPoint(id, p);
    frame.Local(p, local);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(obj->GetComponent(id, k), local[k], 1e-9);
    }
    const double h = 1e-6;
    for (int axis = 0; axis < 3; ++axis)
    {
      double plus[3] = { p[0], p[1], p[2] }, minus[3] = { p[0], p[1], p[2] };
      plus[axis] += h;
      minus[axis] -= h;
      const Expected ep = Formula(frame, plus, pl), em = Formula(frame, minus, pl);
      double du = ep.U - em.U;
      du -= pl.A * std::round(du / pl.A);
      EXPECT_NEAR(jac->GetComponent(id, axis), du / (2 * h), 1e-6);
      EXPECT_NEAR(jac->GetComponent(id, 3 + axis), (ep.V - em.V) / (2 * h), 1e-6);
    }
  }
}

TEST(TxkTextureMapToCylinder, UnstructuredGridIsSplitAndImageDataIsNot)
{
  const Placement& pl = Placements[1];
  auto poly = Moved(Cylinder(pl.Radius, pl.Height), pl.RotationAxis, pl.Angle, pl.Translation);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(poly->GetPoints());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    poly->GetCellPoints(c, ids);
    grid->InsertNextCell(poly->GetCellType(c), ids);
  }
  double axis[3], reference[3];
  vtkNew<vtkPolyData> dummy;
  auto map = ExplicitFilter(dummy, pl, axis, reference);
  map->SetInputData(grid);
  map->Update();
  vtkUnstructuredGrid* out = vtkUnstructuredGrid::SafeDownCast(map->GetOutput());
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetNumberOfPoints(), grid->GetNumberOfPoints() + 2);
  EXPECT_LE(MaxCellURange(out), 0.5 * pl.A + 1e-9);

  vtkNew<vtkImageData> image;
  image->SetDimensions(5, 6, 7);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(0.5, 0.4, 0.3);
  vtkNew<vtkTxkTextureMapToCylinder> imageMap;
  imageMap->SetInputData(image);
  imageMap->AutomaticFrameOff();
  imageMap->SetBase(0.1, 0.1, 0.1);
  imageMap->Update();
  vtkImageData* imageOut = vtkImageData::SafeDownCast(imageMap->GetOutput());
  ASSERT_NE(imageOut, nullptr);
  EXPECT_EQ(imageOut->GetNumberOfPoints(), image->GetNumberOfPoints());
  vtkDataArray* tc = imageOut->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  const double base[3] = { 0.1, 0.1, 0.1 }, z[3] = { 0, 0, 1 }, x[3] = { 1, 0, 0 };
  const ReferenceFrame frame(base, z, x);
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double l[3];
    frame.Local(image->GetPoint(id), l);
    EXPECT_NEAR(tc->GetComponent(id, 1), l[2], 1e-6);
    EXPECT_LE(PeriodicDistance(tc->GetComponent(id, 0), frame.Theta(image->GetPoint(id)) / (2 * Pi), 1.0), 1e-6);
  }
}

// A mesh mapped before with split poles has many points on the axis (the poles and a copy of them
// for every cell around them: a quarter of the points here), but at only two positions. That is
// a real shape, not a mesh too small for the precision of its coordinates: no warning, and the
// points at both poles count as on the axis and are split again (before, the test relative to
// the offset from the base left the south pole, at the automatic base, off the axis).
TEST(TxkTextureMapToCylinder, RemappingAMeshWithSplitPolesKeepsThemOnTheAxis)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkTxkTextureMapToCylinder> first;
  first->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkTxkTextureMapToCylinder> second;
  second->SetInputConnection(first->GetOutputPort());
  TxkMessageCatcher catcher;
  second->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  EXPECT_TRUE(catcher.Warnings().empty()) << catcher.Warnings().front();
  vtkPolyData* out = second->GetPolyDataOutput();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  vtkNew<vtkIdList> ids;
  int cellsAtPoles = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, ids);
    double lo = 1e300, hi = -1e300;
    bool atPole = false;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const double* p = out->GetPoint(ids->GetId(k));
      atPole = atPole || (p[0] == 0.0 && p[1] == 0.0);
      lo = std::min(lo, tc->GetComponent(ids->GetId(k), 0));
      hi = std::max(hi, tc->GetComponent(ids->GetId(k), 0));
    }
    if (atPole)
    {
      ++cellsAtPoles;
      EXPECT_LE(hi - lo, 0.2) << "cell " << c; // an eighth of a turn, pole copy included
    }
  }
  EXPECT_EQ(cellsAtPoles, 16);
}

// u is periodic in Theta0 with a period of 360 degrees: whole turns added to it change nothing,
// however many (reduced in degrees, where whole turns are exact, before the conversion).
TEST(TxkTextureMapToCylinder, WholeTurnsOfTheta0ChangeNoU)
{
  const Placement& pl = Placements[1];
  auto input = Moved(Cylinder(pl.Radius, pl.Height), pl.RotationAxis, pl.Angle, pl.Translation);
  double axis[3], reference[3];
  auto map = ExplicitFilter(input, pl, axis, reference);
  map->SetSeamMode(vtkTxkTextureMapToCylinder::NO_SPLIT);
  map->SetTheta0(30.0);
  map->Update();
  // Kept when the filter runs again.
  vtkSmartPointer<vtkDataArray> base = map->GetOutput()->GetPointData()->GetTCoords();
  for (double turns : { 1.0, 1e6, 1e12, -1e9 })
  {
    map->SetTheta0(30.0 + 360.0 * turns);
    map->Update();
    vtkDataArray* tc = map->GetOutput()->GetPointData()->GetTCoords();
    ASSERT_EQ(tc->GetNumberOfTuples(), base->GetNumberOfTuples());
    for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
    {
      EXPECT_LE(PeriodicDistance(tc->GetComponent(id, 0), base->GetComponent(id, 0), pl.A), 1e-15)
        << turns << " turns, point " << id;
    }
  }
}

// ---- extremes ----

TEST(TxkTextureMapToCylinderExtremes, FarFromTheOriginAndTinyAndHugeRadii)
{
  const Placement extremes[] = {
    { { 1, 1, 0 }, 0.4, { 1e8, -1e8, 1e8 }, 1.0, 2.0, 1.0, 10.0, 1.0, 0.0, 2.0 },
    { { 0, 1, 1 }, 1.1, { 1e-9, 2e-9, 0 }, 1e-9, 1e-9, 1.0, 0.0, 1.0, 0.0, 1e-9 },
    { { 1, 0, 1 }, -0.3, { 1e9, 0, -1e9 }, 1e9, 3e9, 0.5, 45.0, 1.0, 1e9, 3e9 },
  };
  for (const Placement& pl : extremes)
  {
    const MappedMesh run = MapMovedCylinder(pl);
    ExpectFormula(run, pl, 1e-6);
    EXPECT_LE(MaxCellURange(run.Output), 0.5 * pl.A + 1e-6);
    EXPECT_EQ(run.Output->GetNumberOfPoints(), run.Input->GetNumberOfPoints() + 2);
  }
}

TEST(TxkTextureMapToCylinderExtremes, DegenerateAndZeroAreaCells)
{
  auto mesh = Cylinder(1.0, 1.0);
  mesh->GetPointData()->Initialize();
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType same[3] = { 3, 3, 3 }, twice[3] = { 4, 5, 4 };
  polys->InsertNextCell(3, same);
  polys->InsertNextCell(3, twice);
  const vtkIdType onAxis = mesh->GetPoints()->InsertNextPoint(0.0, 0.2, 0.0);
  const vtkIdType axisLine[3] = { onAxis, onAxis, 0 };
  polys->InsertNextCell(3, axisLine);
  for (bool automatic : { false, true })
  {
    vtkNew<vtkTxkTextureMapToCylinder> map;
    map->SetInputData(mesh);
    map->SetAutomaticFrame(automatic);
    map->SetAxis(0, 1, 0);
    map->ComputeJacobianOn();
    TxkMessageCatcher catcher;
    map->Update();
    EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    vtkDataSet* out = map->GetOutput();
    EXPECT_EQ(out->GetNumberOfCells(), mesh->GetNumberOfCells());
    ExpectAllFinite(out->GetPointData()->GetTCoords());
    ExpectAllFinite(out->GetPointData()->GetArray("TCoordsJacobian"));
  }
}

// ---- bad input: exactly one clear error and an empty output ----

TEST(TxkTextureMapToCylinderBadInput, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkTxkTextureMapToCylinder> map;
  map->SetInputData(empty);
  ExpectOneErrorAndEmptyOutput(map, "no points");
}

// An array shorter or longer than the points or cells: the seam split copies tuples by point
// id, and read past the end of a short one.
TEST(TxkTextureMapToCylinderBadInput, ArrayOfTheWrongLength)
{
  auto shortPointArray = Cylinder(1.0, 1.0);
  txktest::AddArrayOfLength(
    shortPointArray->GetPointData(), "Height", shortPointArray->GetNumberOfPoints() - 1);
  auto longCellArray = Cylinder(1.0, 1.0);
  txktest::AddArrayOfLength(longCellArray->GetCellData(), nullptr, longCellArray->GetNumberOfCells() + 1);
  const std::string lengths = std::to_string(shortPointArray->GetNumberOfPoints() - 1) +
    " tuples for " + std::to_string(shortPointArray->GetNumberOfPoints()) + " points";
  vtkNew<vtkTxkTextureMapToCylinder> map;
  map->SetInputData(shortPointArray);
  ExpectOneErrorAndEmptyOutput(map, ("Point array 'Height' has " + lengths).c_str());
  map->SetInputData(longCellArray);
  ExpectOneErrorAndEmptyOutput(map, "Cell array 0 (unnamed) has");
}

// A polygon naming a missing point crashed the map (the automatic frame read it); also in an
// unstructured grid, and past the end of the points by one.
TEST(TxkTextureMapToCylinderBadInput, CellOfAMissingPoint)
{
  for (const vtkIdType beyond : { 0, 1000000 })
  {
    auto mesh = Cylinder(1.0, 1.0);
    const vtkIdType missing = txktest::ReferToMissingPoint(mesh, beyond);
    const std::string message = "refers to point " + std::to_string(missing) +
      ", but the input has " + std::to_string(mesh->GetNumberOfPoints()) + " points";
    vtkNew<vtkTxkTextureMapToCylinder> map;
    map->SetInputData(mesh);
    ExpectOneErrorAndEmptyOutput(map, message.c_str());
    vtkNew<vtkUnstructuredGrid> grid; // the same cells
    grid->SetPoints(mesh->GetPoints());
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      mesh->GetCellPoints(c, npts, pts);
      grid->InsertNextCell(mesh->GetCellType(c), npts, pts);
    }
    map->SetInputData(grid);
    ExpectOneErrorAndEmptyOutput(map, message.c_str());
  }
}

TEST(TxkTextureMapToCylinderBadInput, NaNPoint)
{
  auto mesh = Cylinder(1.0, 1.0);
  mesh->GetPoints()->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  for (bool automatic : { false, true })
  {
    vtkNew<vtkTxkTextureMapToCylinder> map;
    map->SetInputData(mesh);
    map->SetAutomaticFrame(automatic);
    ExpectOneErrorAndEmptyOutput(map, "point 5 is not finite");
  }
}

// Covers whose coordinates pass their storage: one error naming what overflowed (before, the
// seam split refused the infinite coordinates and was blamed).
TEST(TxkTextureMapToCylinderBadInput, CoversThatOverflow)
{
  auto mesh = Cylinder(1.0, 1.0);
  vtkNew<vtkTxkTextureMapToCylinder> map;
  map->SetInputData(mesh);
  map->AutomaticFrameOff();
  map->SetAxis(0, 1, 0);
  map->SetA(1e300); // u beyond float
  ExpectOneErrorAndEmptyOutput(map, "The TCoords of point");
  map->SetOutputPrecision(vtkTxkTextureMapToCylinder::DOUBLE_PRECISION);
  map->SetA(1.5e308); // the seam copies' u + A beyond double
  ExpectOneErrorAndEmptyOutput(map, "overflow their double storage");
  map->SetA(1.0);
  map->SetHeight(1e-320); // B / Height is infinite
  ExpectOneErrorAndEmptyOutput(map, "Height is too small");
}

TEST(TxkTextureMapToCylinderBadInput, InvalidFrames)
{
  auto mesh = Cylinder(1.0, 1.0);
  auto explicitMap = [&mesh]() {
    auto map = vtkSmartPointer<vtkTxkTextureMapToCylinder>::New();
    map->SetInputData(mesh);
    map->AutomaticFrameOff();
    return map;
  };
  {
    auto map = explicitMap();
    map->SetAxis(0, 0, 0);
    ExpectOneErrorAndEmptyOutput(map, "axis has zero length");
  }
  {
    auto map = explicitMap();
    map->SetReferenceDirection(0, 0, 3);
    ExpectOneErrorAndEmptyOutput(map, "parallel");
  }
  {
    auto map = explicitMap();
    map->SetHeight(0.0);
    ExpectOneErrorAndEmptyOutput(map, "cover");
  }
  {
    auto map = explicitMap();
    map->SetB(std::numeric_limits<double>::quiet_NaN());
    ExpectOneErrorAndEmptyOutput(map, "cover");
  }
  {
    // All points in one place: no axis can be fitted.
    vtkNew<vtkPolyData> point;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(1, 2, 3);
    points->InsertNextPoint(1, 2, 3);
    point->SetPoints(points);
    vtkNew<vtkTxkTextureMapToCylinder> map;
    map->SetInputData(point);
    ExpectOneErrorAndEmptyOutput(map, "automatic");
  }
}

} // namespace
