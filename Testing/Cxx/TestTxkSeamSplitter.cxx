// vtkTxk::SplitSeamsAndPoles on real VTK meshes: a lat-long sphere (triangles and strips) and an
// unstructured ring of hexahedra, a polyhedron and a line.
#include "vtkTxkSeamSplitter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDoubleArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkStripper.h"
#include "vtkStructuredGrid.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace
{
const double Pi = std::acos(-1.0);

// u = theta / 2pi with theta = atan2(y, x) in [0, 2pi); v = phi / pi with phi measured from +z.
void SphericalUV(const double p[3], double uv[2])
{
  double theta = std::atan2(p[1], p[0]);
  if (theta < 0)
  {
    theta += 2 * Pi;
  }
  uv[0] = theta / (2 * Pi);
  const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  uv[1] = std::acos(std::max(-1.0, std::min(1.0, p[2] / r))) / Pi;
}

bool OnPolarAxis(const double p[3])
{
  return std::abs(p[0]) < 1e-12 && std::abs(p[1]) < 1e-12;
}

// Gives `mesh` spherical TCoords, a point array "SourceId" (the point's own id) and "Label"
// (strings), and a cell array "CellId", so copies and cells can be traced after the split.
template <typename TCoordsArray>
std::vector<unsigned char> Decorate(vtkPointSet* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<TCoordsArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> sourceId;
  sourceId->SetName("SourceId");
  sourceId->SetNumberOfTuples(n);
  vtkNew<vtkStringArray> label;
  label->SetName("Label");
  label->SetNumberOfValues(n);
  std::vector<unsigned char> isPole(n, 0);
  for (vtkIdType id = 0; id < n; ++id)
  {
    double p[3], uv[2];
    mesh->GetPoint(id, p);
    SphericalUV(p, uv);
    tcoords->SetTuple(id, uv);
    sourceId->SetValue(id, id);
    label->SetValue(id, "point " + std::to_string(id));
    isPole[id] = OnPolarAxis(p) ? 1 : 0;
  }
  mesh->GetPointData()->SetTCoords(tcoords);
  mesh->GetPointData()->AddArray(sourceId);
  mesh->GetPointData()->AddArray(label);
  vtkNew<vtkIntArray> cellId;
  cellId->SetName("CellId");
  cellId->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    cellId->SetValue(c, static_cast<int>(c));
  }
  mesh->GetCellData()->AddArray(cellId);
  return isPole;
}

vtkSmartPointer<vtkPolyData> Sphere(int thetaResolution, int phiResolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(thetaResolution);
  sphere->SetPhiResolution(phiResolution);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere->GetOutput());
  return copy;
}

// The cells of a mesh as point-id lists (polys of a vtkPolyData, all cells of a grid).
std::vector<std::vector<vtkIdType>> CellPoints(vtkPointSet* mesh)
{
  std::vector<std::vector<vtkIdType>> cells;
  vtkNew<vtkIdList> ids;
  if (auto* poly = vtkPolyData::SafeDownCast(mesh))
  {
    auto polys = poly->GetPolys();
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, ids);
      cells.emplace_back(ids->begin(), ids->end());
    }
    return cells;
  }
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    cells.emplace_back(ids->begin(), ids->end());
  }
  return cells;
}

double URangeOf(vtkDataArray* tcoords, const std::vector<vtkIdType>& cell)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (vtkIdType id : cell)
  {
    lo = std::min(lo, tcoords->GetComponent(id, 0));
    hi = std::max(hi, tcoords->GetComponent(id, 0));
  }
  return hi - lo;
}

// Expected growth, counted on the input with a rule of its own: a straddling cell (non-pole
// u-range > 1/2) needs a copy of each of its points with u < 1/2 (shared between cells); every
// cell with a pole and a non-pole point needs one pole copy per pole it uses.
struct ExpectedGrowth
{
  std::size_t SeamCopies = 0;
  std::size_t PoleCopies = 0;
};
ExpectedGrowth CountExpectedGrowth(vtkDataArray* tcoords,
  const std::vector<std::vector<vtkIdType>>& cells,
  const std::vector<unsigned char>& isPole)
{
  std::set<vtkIdType> seam;
  ExpectedGrowth growth;
  for (const auto& cell : cells)
  {
    double lo = 2, hi = -1;
    std::size_t poles = 0;
    for (vtkIdType id : cell)
    {
      if (isPole[id])
      {
        ++poles;
        continue;
      }
      lo = std::min(lo, tcoords->GetComponent(id, 0));
      hi = std::max(hi, tcoords->GetComponent(id, 0));
    }
    if (poles == cell.size())
    {
      continue;
    }
    growth.PoleCopies += poles;
    if (hi - lo > 0.5)
    {
      for (vtkIdType id : cell)
      {
        if (!isPole[id] && tcoords->GetComponent(id, 0) < 0.5)
        {
          seam.insert(id);
        }
      }
    }
  }
  growth.SeamCopies = seam.size();
  return growth;
}

// Every point of `after` is a copy of point SourceId of `before`: same position, same arrays, and
// either the same uv (itself), u + 1 (seam copy) or the same v (pole copy).
void ExpectCopiesMatchTheirSources(
  vtkPointSet* before, vtkPointSet* after, const std::vector<unsigned char>& isPole)
{
  auto* sourceId = vtkIdTypeArray::SafeDownCast(after->GetPointData()->GetArray("SourceId"));
  auto* label = vtkStringArray::SafeDownCast(after->GetPointData()->GetAbstractArray("Label"));
  ASSERT_NE(sourceId, nullptr);
  ASSERT_NE(label, nullptr);
  ASSERT_EQ(sourceId->GetNumberOfTuples(), after->GetNumberOfPoints());
  ASSERT_EQ(label->GetNumberOfValues(), after->GetNumberOfPoints());
  vtkDataArray* uvBefore = before->GetPointData()->GetTCoords();
  vtkDataArray* uvAfter = after->GetPointData()->GetTCoords();
  ASSERT_NE(uvAfter, nullptr);
  EXPECT_STREQ(uvAfter->GetName(), "TCoords");
  EXPECT_EQ(uvAfter->GetDataType(), uvBefore->GetDataType());
  EXPECT_EQ(after->GetPoints()->GetDataType(), before->GetPoints()->GetDataType());
  for (vtkIdType id = 0; id < after->GetNumberOfPoints(); ++id)
  {
    const vtkIdType src = sourceId->GetValue(id);
    ASSERT_GE(src, 0);
    ASSERT_LT(src, before->GetNumberOfPoints());
    if (id < before->GetNumberOfPoints())
    {
      ASSERT_EQ(src, id) << "input points keep their index";
    }
    EXPECT_EQ(label->GetValue(id), "point " + std::to_string(src));
    double p[3], q[3];
    after->GetPoint(id, p);
    before->GetPoint(src, q);
    EXPECT_EQ(p[0], q[0]);
    EXPECT_EQ(p[1], q[1]);
    EXPECT_EQ(p[2], q[2]);
    const double du = uvAfter->GetComponent(id, 0) - uvBefore->GetComponent(src, 0);
    EXPECT_EQ(uvAfter->GetComponent(id, 1), uvBefore->GetComponent(src, 1));
    if (id < before->GetNumberOfPoints())
    {
      EXPECT_EQ(du, 0.0);
    }
    else if (!isPole[src])
    {
      EXPECT_NEAR(du, 1.0, 1e-6) << "seam copy " << id << " of " << src;
    }
  }
}

// The checks of a split closed sphere made of triangles.
void ExpectSplitSphere(vtkPolyData* before, vtkPolyData* after, const std::vector<unsigned char>& isPole,
  const std::vector<std::vector<vtkIdType>>& trianglesBefore)
{
  vtkDataArray* uv = after->GetPointData()->GetTCoords();
  const ExpectedGrowth growth =
    CountExpectedGrowth(before->GetPointData()->GetTCoords(), trianglesBefore, isPole);
  EXPECT_GT(growth.SeamCopies, 0u);
  EXPECT_GT(growth.PoleCopies, 0u);
  EXPECT_EQ(static_cast<std::size_t>(after->GetNumberOfPoints()),
    static_cast<std::size_t>(before->GetNumberOfPoints()) + growth.SeamCopies + growth.PoleCopies);
  ExpectCopiesMatchTheirSources(before, after, isPole);

  auto* sourceId = vtkIdTypeArray::SafeDownCast(after->GetPointData()->GetArray("SourceId"));
  const auto triangles = CellPoints(after);
  ASSERT_EQ(triangles.size(), trianglesBefore.size());
  std::vector<int> poleCopyUses(after->GetNumberOfPoints(), 0);
  for (std::size_t c = 0; c < triangles.size(); ++c)
  {
    const auto& cell = triangles[c];
    ASSERT_EQ(cell.size(), trianglesBefore[c].size());
    EXPECT_LE(URangeOf(uv, cell), 0.5) << "cell " << c;
    double uSum = 0;
    int others = 0;
    for (std::size_t k = 0; k < cell.size(); ++k)
    {
      EXPECT_EQ(sourceId->GetValue(cell[k]), trianglesBefore[c][k])
        << "cell " << c << " keeps its shape";
      if (!isPole[trianglesBefore[c][k]])
      {
        uSum += uv->GetComponent(cell[k], 0);
        ++others;
      }
    }
    for (vtkIdType id : cell)
    {
      if (isPole[sourceId->GetValue(id)])
      {
        EXPECT_GE(id, before->GetNumberOfPoints()) << "cell " << c << " has its own pole point";
        ++poleCopyUses[id];
        EXPECT_NEAR(uv->GetComponent(id, 0), uSum / others, 1e-12) << "cell " << c;
      }
    }
  }
  for (vtkIdType id = 0; id < after->GetNumberOfPoints(); ++id)
  {
    if (isPole[sourceId->GetValue(id)] && id >= before->GetNumberOfPoints())
    {
      EXPECT_EQ(poleCopyUses[id], 1) << "pole copy " << id;
    }
  }

  // Watertight in position: the seam is open in point ids, closed once points are merged by position.
  vtkNew<vtkFeatureEdges> openEdges;
  openEdges->BoundaryEdgesOn();
  openEdges->FeatureEdgesOff();
  openEdges->NonManifoldEdgesOn();
  openEdges->ManifoldEdgesOff();
  openEdges->SetInputData(after);
  openEdges->Update();
  EXPECT_GT(openEdges->GetOutput()->GetNumberOfLines(), 0) << "the split must open the seam in ids";
  vtkNew<vtkCleanPolyData> merge;
  merge->SetInputData(after);
  merge->SetTolerance(0.0);
  merge->PointMergingOn();
  merge->Update();
  EXPECT_EQ(merge->GetOutput()->GetNumberOfPoints(), before->GetNumberOfPoints());
  openEdges->SetInputConnection(merge->GetOutputPort());
  openEdges->Update();
  EXPECT_EQ(openEdges->GetOutput()->GetNumberOfLines(), 0);
}

TEST(TxkSeamSplitter, SphereOfTriangles)
{
  auto sphere = Sphere(96, 48);
  const auto isPole = Decorate<vtkDoubleArray>(sphere);
  ASSERT_EQ(std::count(isPole.begin(), isPole.end(), 1), 2);
  auto before = vtkSmartPointer<vtkPolyData>::New();
  before->DeepCopy(sphere);
  const auto trianglesBefore = CellPoints(before);

  std::string error;
  ASSERT_TRUE(vtkTxk::SplitSeamsAndPoles(sphere, isPole, vtkTxk::SeamOptions{}, &error)) << error;
  // One seam copy per ring of the sphere, one pole copy per pole triangle.
  EXPECT_EQ(sphere->GetNumberOfPoints(), before->GetNumberOfPoints() + (48 - 2) + 2 * 96);
  ExpectSplitSphere(before, sphere, isPole, trianglesBefore);
  // Cell data untouched.
  EXPECT_EQ(sphere->GetNumberOfCells(), before->GetNumberOfCells());
  auto* cellId = vtkIntArray::SafeDownCast(sphere->GetCellData()->GetArray("CellId"));
  ASSERT_NE(cellId, nullptr);
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(cellId->GetValue(c), c);
  }
  // The normals are point data too, copied with the rest.
  ASSERT_NE(sphere->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(sphere->GetPointData()->GetNormals()->GetNumberOfTuples(), sphere->GetNumberOfPoints());
}

TEST(TxkSeamSplitter, WithoutPoleSplittingOnlyTheSeamGrows)
{
  auto sphere = Sphere(24, 12);
  const auto isPole = Decorate<vtkFloatArray>(sphere);
  const vtkIdType n = sphere->GetNumberOfPoints();
  vtkTxk::SeamOptions options;
  options.SplitPoles = false;
  std::string error;
  ASSERT_TRUE(vtkTxk::SplitSeamsAndPoles(sphere, isPole, options, &error)) << error;
  EXPECT_EQ(sphere->GetNumberOfPoints(), n + (12 - 2));
  vtkDataArray* uv = sphere->GetPointData()->GetTCoords();
  EXPECT_TRUE(vtkFloatArray::SafeDownCast(uv) != nullptr);
  for (const auto& cell : CellPoints(sphere))
  {
    double lo = 2, hi = -1;
    for (vtkIdType id : cell)
    {
      if (id < n && isPole[id])
      {
        continue;
      }
      lo = std::min(lo, uv->GetComponent(id, 0));
      hi = std::max(hi, uv->GetComponent(id, 0));
    }
    EXPECT_LE(hi - lo, 0.5);
  }
}

TEST(TxkSeamSplitter, SphereOfStripsBecomesTriangles)
{
  auto sphere = Sphere(40, 20);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(sphere);
  stripper->Update();
  auto strips = vtkSmartPointer<vtkPolyData>::New();
  strips->DeepCopy(stripper->GetOutput());
  ASSERT_GT(strips->GetNumberOfStrips(), 0);
  const auto isPole = Decorate<vtkDoubleArray>(strips);
  auto before = vtkSmartPointer<vtkPolyData>::New();
  before->DeepCopy(strips);

  // Independent decomposition of the strips, with the strip each triangle comes from.
  std::vector<std::vector<vtkIdType>> triangles = CellPoints(before);
  std::vector<int> expectedCellId(triangles.size());
  const vtkIdType firstStrip =
    before->GetNumberOfVerts() + before->GetNumberOfLines() + before->GetNumberOfPolys();
  for (std::size_t c = 0; c < triangles.size(); ++c)
  {
    expectedCellId[c] = static_cast<int>(before->GetNumberOfVerts() + before->GetNumberOfLines() + c);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType s = 0; s < before->GetNumberOfStrips(); ++s)
  {
    before->GetStrips()->GetCellAtId(s, ids);
    for (vtkIdType k = 0; k + 2 < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId(k + 1), c = ids->GetId(k + 2);
      triangles.push_back(
        k % 2 == 0 ? std::vector<vtkIdType>{ a, b, c } : std::vector<vtkIdType>{ b, a, c });
      expectedCellId.push_back(static_cast<int>(firstStrip + s));
    }
  }

  std::string error;
  ASSERT_TRUE(vtkTxk::SplitSeamsAndPoles(strips, isPole, vtkTxk::SeamOptions{}, &error)) << error;
  EXPECT_EQ(strips->GetNumberOfStrips(), 0);
  EXPECT_EQ(strips->GetNumberOfPolys(), static_cast<vtkIdType>(triangles.size()));
  ExpectSplitSphere(before, strips, isPole, triangles);
  auto* cellId = vtkIntArray::SafeDownCast(strips->GetCellData()->GetArray("CellId"));
  ASSERT_NE(cellId, nullptr);
  ASSERT_EQ(cellId->GetNumberOfTuples(), strips->GetNumberOfCells());
  const vtkIdType firstPoly = strips->GetNumberOfVerts() + strips->GetNumberOfLines();
  for (std::size_t c = 0; c < triangles.size(); ++c)
  {
    EXPECT_EQ(cellId->GetValue(firstPoly + c), expectedCellId[c]) << "triangle " << c;
  }
}

// Strips of one and two points make no triangle: the strips' cell data then shrink to nothing
// (VTK 9.2's InsertTuplesStartingAt crashed on the empty list of appended tuples; found by random
// inputs to the mapping filters).
TEST(TxkSeamSplitter, StripsWithoutTrianglesLoseTheirCells)
{
  auto sphere = Sphere(12, 6);
  vtkNew<vtkCellArray> strips;
  const vtkIdType one[1] = { 3 }, two[2] = { 4, 5 };
  strips->InsertNextCell(1, one);
  strips->InsertNextCell(2, two);
  sphere->SetStrips(strips);
  const vtkIdType numPolys = sphere->GetNumberOfPolys();
  const auto isPole = Decorate<vtkDoubleArray>(sphere);
  std::string error;
  ASSERT_TRUE(vtkTxk::SplitSeamsAndPoles(sphere, isPole, vtkTxk::SeamOptions{}, &error)) << error;
  EXPECT_EQ(sphere->GetNumberOfStrips(), 0);
  EXPECT_EQ(sphere->GetNumberOfCells(), numPolys);
  auto* cellId = vtkIntArray::SafeDownCast(sphere->GetCellData()->GetArray("CellId"));
  ASSERT_NE(cellId, nullptr);
  ASSERT_EQ(cellId->GetNumberOfTuples(), numPolys);
  for (vtkIdType c = 0; c < numPolys; ++c)
  {
    EXPECT_EQ(cellId->GetValue(c), c);
  }
}

// A ring of hexahedra around the z axis (columns of 4 points at radii 1, 2 and heights 0, 1),
// one extra polyhedron over the seam column, a quad and a line across the seam.
vtkSmartPointer<vtkUnstructuredGrid> HexRing(int columns)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (int c = 0; c < columns; ++c)
  {
    const double theta = 2 * Pi * c / columns;
    for (double r : { 1.0, 2.0 })
    {
      for (double z : { 0.0, 1.0 })
      {
        points->InsertNextPoint(r * std::cos(theta), r * std::sin(theta), z);
      }
    }
  }
  grid->SetPoints(points);
  auto id = [columns](int c, int radius, int height) -> vtkIdType {
    return 4 * (c % columns) + 2 * radius + height;
  };
  for (int c = 0; c < columns; ++c)
  {
    const vtkIdType hex[8] = { id(c, 0, 0), id(c, 1, 0), id(c + 1, 1, 0), id(c + 1, 0, 0), id(c, 0, 1),
      id(c, 1, 1), id(c + 1, 1, 1), id(c + 1, 0, 1) };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  }
  const int c = columns - 1;
  const vtkIdType hex[8] = { id(c, 0, 0), id(c, 1, 0), id(c + 1, 1, 0), id(c + 1, 0, 0), id(c, 0, 1),
    id(c, 1, 1), id(c + 1, 1, 1), id(c + 1, 0, 1) };
  const vtkIdType faces[] = { // bottom, top, then the four sides
    4, hex[0], hex[3], hex[2], hex[1], 4, hex[4], hex[5], hex[6], hex[7], //
    4, hex[0], hex[1], hex[5], hex[4], 4, hex[1], hex[2], hex[6], hex[5], //
    4, hex[2], hex[3], hex[7], hex[6], 4, hex[3], hex[0], hex[4], hex[7] };
  grid->InsertNextCell(VTK_POLYHEDRON, 8, hex, 6, faces);
  const vtkIdType quad[4] = { id(c, 1, 0), id(c + 1, 1, 0), id(c + 1, 1, 1), id(c, 1, 1) };
  grid->InsertNextCell(VTK_QUAD, 4, quad);
  const vtkIdType line[2] = { id(c, 0, 0), id(c + 1, 0, 0) };
  grid->InsertNextCell(VTK_LINE, 2, line);
  return grid;
}

TEST(TxkSeamSplitter, UnstructuredGridOfHexahedraPolyhedronQuadAndLine)
{
  const int columns = 16;
  auto grid = HexRing(columns);
  const auto isPole = Decorate<vtkFloatArray>(grid);
  auto before = vtkSmartPointer<vtkUnstructuredGrid>::New();
  before->DeepCopy(grid);
  const auto cellsBefore = CellPoints(before);

  std::string error;
  ASSERT_TRUE(vtkTxk::SplitSeamsAndPoles(grid, isPole, vtkTxk::SeamOptions{}, &error)) << error;
  // The 4 points of column 0 get a copy, shared by the seam hexahedron and the polyhedron (and the
  // quad for its two); the line is 1D and keeps its points.
  EXPECT_EQ(grid->GetNumberOfPoints(), before->GetNumberOfPoints() + 4);
  ExpectCopiesMatchTheirSources(before, grid, isPole);
  const auto cells = CellPoints(grid);
  ASSERT_EQ(cells.size(), cellsBefore.size());
  vtkDataArray* uv = grid->GetPointData()->GetTCoords();
  auto* sourceId = vtkIdTypeArray::SafeDownCast(grid->GetPointData()->GetArray("SourceId"));
  for (std::size_t c = 0; c + 1 < cells.size(); ++c)
  {
    EXPECT_LE(URangeOf(uv, cells[c]), 0.5) << "cell " << c;
    EXPECT_EQ(grid->GetCellType(c), before->GetCellType(c));
  }
  EXPECT_EQ(cells.back(), cellsBefore.back()) << "the line is left as it is";
  EXPECT_EQ(cells[columns - 1], cells[columns]) << "the polyhedron shares the hexahedron's copies";
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    for (std::size_t k = 0; k < cells[c].size(); ++k)
    {
      EXPECT_EQ(sourceId->GetValue(cells[c][k]), cellsBefore[c][k]);
    }
  }
  // The polyhedron's faces use its new points.
  vtkIdType numFaces = 0;
  const vtkIdType* stream = nullptr;
  grid->GetFaceStream(columns, numFaces, stream);
  ASSERT_EQ(numFaces, 6);
  const std::set<vtkIdType> cellPoints(cells[columns].begin(), cells[columns].end());
  for (vtkIdType f = 0; f < numFaces; ++f)
  {
    const vtkIdType n = *stream++;
    ASSERT_EQ(n, 4);
    for (vtkIdType j = 0; j < n; ++j, ++stream)
    {
      EXPECT_EQ(cellPoints.count(*stream), 1u) << "face " << f;
    }
  }
  auto* cellId = vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("CellId"));
  ASSERT_NE(cellId, nullptr);
  ASSERT_EQ(cellId->GetNumberOfTuples(), static_cast<vtkIdType>(cells.size()));
  for (vtkIdType c = 0; c < cellId->GetNumberOfTuples(); ++c)
  {
    EXPECT_EQ(cellId->GetValue(c), c);
  }
}

TEST(TxkSeamSplitter, PeriodOtherThanOne)
{
  auto sphere = Sphere(24, 12);
  Decorate<vtkDoubleArray>(sphere);
  vtkDataArray* uv = sphere->GetPointData()->GetTCoords();
  for (vtkIdType id = 0; id < uv->GetNumberOfTuples(); ++id)
  {
    uv->SetComponent(id, 0, 3.0 * uv->GetComponent(id, 0)); // u in [0, 3)
  }
  const vtkIdType n = sphere->GetNumberOfPoints();
  vtkTxk::SeamOptions options;
  options.UPeriod = 3.0;
  std::string error;
  ASSERT_TRUE(vtkTxk::SplitSeamsAndPoles(sphere, {}, options, &error)) << error; // no poles given
  uv = sphere->GetPointData()->GetTCoords();
  // Without pole flags the poles (u = 0) count, so the last pole triangles shift them as well.
  EXPECT_EQ(sphere->GetNumberOfPoints(), n + (12 - 2) + 2);
  for (const auto& cell : CellPoints(sphere))
  {
    EXPECT_LE(URangeOf(uv, cell), 1.5 + 1e-12);
  }
}

TEST(TxkSeamSplitter, NothingToSplitLeavesTheMeshAlone)
{
  auto sphere = Sphere(24, 12);
  Decorate<vtkDoubleArray>(sphere);
  vtkDataArray* uv = sphere->GetPointData()->GetTCoords();
  for (vtkIdType id = 0; id < uv->GetNumberOfTuples(); ++id)
  {
    uv->SetComponent(id, 0, 0.4 * uv->GetComponent(id, 0)); // a partial cover: u in [0, 0.4)
  }
  vtkPoints* points = sphere->GetPoints();
  vtkCellArray* polys = sphere->GetPolys();
  std::string error;
  ASSERT_TRUE(vtkTxk::SplitSeamsAndPoles(sphere, {}, vtkTxk::SeamOptions{}, &error)) << error;
  EXPECT_EQ(sphere->GetPoints(), points);
  EXPECT_EQ(sphere->GetPolys(), polys);
  EXPECT_EQ(sphere->GetPointData()->GetTCoords(), uv);
}

TEST(TxkSeamSplitter, RefusesBadInputAndLeavesItAlone)
{
  auto sphere = Sphere(24, 12);
  const auto isPole = Decorate<vtkDoubleArray>(sphere);
  const vtkIdType n = sphere->GetNumberOfPoints();
  std::string error;

  std::vector<unsigned char> shortFlags(isPole.begin(), isPole.end() - 1);
  EXPECT_FALSE(vtkTxk::SplitSeamsAndPoles(sphere, shortFlags, vtkTxk::SeamOptions{}, &error));
  EXPECT_NE(error.find("pole flags"), std::string::npos) << error;

  vtkTxk::SeamOptions zeroPeriod;
  zeroPeriod.UPeriod = 0.0;
  EXPECT_FALSE(vtkTxk::SplitSeamsAndPoles(sphere, isPole, zeroPeriod, &error));
  EXPECT_NE(error.find("period"), std::string::npos) << error;

  sphere->GetPointData()->GetTCoords()->SetComponent(5, 0, std::nan(""));
  EXPECT_FALSE(vtkTxk::SplitSeamsAndPoles(sphere, isPole, vtkTxk::SeamOptions{}, &error));
  EXPECT_NE(error.find("NaN"), std::string::npos) << error;
  EXPECT_NE(error.find("point 5"), std::string::npos) << error;
  EXPECT_EQ(sphere->GetNumberOfPoints(), n);

  sphere->GetPointData()->SetTCoords(nullptr);
  EXPECT_FALSE(vtkTxk::SplitSeamsAndPoles(sphere, isPole, vtkTxk::SeamOptions{}, &error));
  EXPECT_NE(error.find("TCoords"), std::string::npos) << error;

  vtkNew<vtkStructuredGrid> structured;
  EXPECT_FALSE(vtkTxk::SplitSeamsAndPoles(structured, {}, vtkTxk::SeamOptions{}, &error));
  EXPECT_NE(error.find("vtkStructuredGrid"), std::string::npos) << error;
  EXPECT_FALSE(vtkTxk::SplitSeamsAndPoles(nullptr, {}, vtkTxk::SeamOptions{}, &error));
}

} // namespace
