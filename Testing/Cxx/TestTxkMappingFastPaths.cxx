// The fast paths of the cylinder and sphere maps: the split output is built next to an input that
// stays untouched (no deep copy is made any more), and the automatic frame, read straight from
// the cell arrays, is the same whether the surface comes as polygons, strips or an unstructured grid.
#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToSphere.h"
#include "vtkTxkLargeArray.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(13);
  sphere->SetCenter(0.3, -0.2, 0.1);
  sphere->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere->GetOutput());
  return copy;
}

std::vector<double> Values(vtkDataArray* array)
{
  std::vector<double> values;
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      values.push_back(array->GetComponent(t, c));
    }
  }
  return values;
}

std::vector<vtkIdType> Connectivity(vtkCellArray* cells)
{
  std::vector<vtkIdType> ids;
  cells->InitTraversal();
  vtkIdType n = 0;
  const vtkIdType* p = nullptr;
  while (cells->GetNextCell(n, p))
  {
    ids.push_back(n);
    ids.insert(ids.end(), p, p + n);
  }
  return ids;
}

// The sphere's triangles as strips of one triangle each (same triangles, same order).
vtkSmartPointer<vtkPolyData> AsStrips(vtkPolyData* mesh)
{
  auto strips = vtkSmartPointer<vtkPolyData>::New();
  strips->SetPoints(mesh->GetPoints());
  vtkNew<vtkCellArray> cells;
  mesh->GetPolys()->InitTraversal();
  vtkIdType n = 0;
  const vtkIdType* p = nullptr;
  while (mesh->GetPolys()->GetNextCell(n, p))
  {
    cells->InsertNextCell(n, p);
  }
  strips->SetStrips(cells);
  return strips;
}

vtkSmartPointer<vtkUnstructuredGrid> AsGrid(vtkPolyData* mesh)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(mesh->GetPoints());
  grid->Allocate(mesh->GetNumberOfPolys());
  mesh->GetPolys()->InitTraversal();
  vtkIdType n = 0;
  const vtkIdType* p = nullptr;
  while (mesh->GetPolys()->GetNextCell(n, p))
  {
    grid->InsertNextCell(n == 3 ? VTK_TRIANGLE : VTK_POLYGON, n, p);
  }
  return grid;
}

std::vector<double> AutomaticCylinderTCoords(vtkDataSet* input)
{
  vtkNew<vtkTxkTextureMapToCylinder> map;
  map->SetInputData(input);
  map->AutomaticFrameOn();
  map->SetSeamMode(vtkTxkTextureMapToCylinder::NO_SPLIT);
  map->Update();
  vtkDataArray* tcoords = map->GetOutput()->GetPointData()->GetTCoords();
  return tcoords ? Values(tcoords) : std::vector<double>{};
}
} // namespace

TEST(TxkMappingFastPaths, SplittingLeavesTheInputUntouched)
{
  vtkSmartPointer<vtkPolyData> input = Sphere();
  const std::vector<double> points = Values(input->GetPoints()->GetData());
  const std::vector<double> normals = Values(input->GetPointData()->GetNormals());
  const std::vector<vtkIdType> cells = Connectivity(input->GetPolys());
  const int arrays = input->GetPointData()->GetNumberOfArrays();

  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(input);
  map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  map->SetCenter(0.3, -0.2, 0.1);
  map->SetSeamMode(vtkTxkTextureMapToSphere::SPLIT_SEAM);
  map->Update();
  vtkPolyData* output = vtkPolyData::SafeDownCast(map->GetOutput());
  ASSERT_NE(output, nullptr);
  // The seam and both poles were split: the output has copies appended, in all its point arrays.
  ASSERT_GT(output->GetNumberOfPoints(), input->GetNumberOfPoints());
  EXPECT_EQ(output->GetPointData()->GetNormals()->GetNumberOfTuples(), output->GetNumberOfPoints());
  EXPECT_EQ(output->GetPointData()->GetTCoords()->GetNumberOfTuples(), output->GetNumberOfPoints());
  EXPECT_EQ(output->GetNumberOfPolys(), input->GetNumberOfPolys());

  EXPECT_EQ(Values(input->GetPoints()->GetData()), points);
  EXPECT_EQ(Values(input->GetPointData()->GetNormals()), normals);
  EXPECT_EQ(Connectivity(input->GetPolys()), cells);
  EXPECT_EQ(input->GetPointData()->GetNumberOfArrays(), arrays);
  EXPECT_EQ(input->GetPointData()->GetTCoords(), nullptr);
  // The output's original points keep their positions; the copies sit on their sources.
  const std::vector<double> outPoints = Values(output->GetPoints()->GetData());
  EXPECT_TRUE(std::equal(points.begin(), points.end(), outPoints.begin()));
}

TEST(TxkMappingFastPaths, AutomaticFrameIsTheSameForPolygonsStripsAndGrids)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere();
  // Stretch it along a tilted direction so that the frame has one clear axis to find.
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const double along = 0.6 * p[0] + 0.8 * p[2];
    points->SetPoint(i, p[0] + 1.8 * 0.6 * along, p[1], p[2] + 1.8 * 0.8 * along);
  }
  const std::vector<double> fromPolys = AutomaticCylinderTCoords(mesh);
  ASSERT_EQ(fromPolys.size(), 2u * mesh->GetNumberOfPoints());
  const std::vector<double> fromStrips = AutomaticCylinderTCoords(AsStrips(mesh));
  const std::vector<double> fromGrid = AutomaticCylinderTCoords(AsGrid(mesh));
  ASSERT_EQ(fromStrips.size(), fromPolys.size());
  ASSERT_EQ(fromGrid.size(), fromPolys.size());
  double largest = 0.0;
  for (std::size_t k = 0; k < fromPolys.size(); ++k)
  {
    // u is periodic: compare it modulo 1.
    auto distance = [k](double a, double b) {
      const double d = std::abs(a - b);
      return k % 2 == 0 ? std::min(d, std::abs(1.0 - d)) : d;
    };
    largest = std::max({ largest, distance(fromPolys[k], fromStrips[k]),
      distance(fromPolys[k], fromGrid[k]) });
  }
  EXPECT_LT(largest, 1e-5);
  // And the frame really was fitted: v spans [0, 1] over the stretched sphere.
  double vMin = 1e300, vMax = -1e300;
  for (std::size_t k = 1; k < fromPolys.size(); k += 2)
  {
    vMin = std::min(vMin, fromPolys[k]);
    vMax = std::max(vMax, fromPolys[k]);
  }
  EXPECT_NEAR(vMin, 0.0, 1e-5);
  EXPECT_NEAR(vMax, 1.0, 1e-5);
}

// Large fresh arrays take the huge-page allocation path (vtkTxkLargeArray.h): the values must be
// the ones the small-array path gives, and the array must behave like any other (grow, free).
TEST(TxkMappingFastPaths, LargeArraysKeepTheirValuesAndGrow)
{
  const vtkIdType tuples = (vtkTxk::LargeArrayBytes / (3 * sizeof(float))) + 1000;
  vtkNew<vtkFloatArray> large;
  large->SetNumberOfComponents(3);
  vtkTxk::AllocateLargeArray(large, tuples);
  ASSERT_EQ(large->GetNumberOfTuples(), tuples);
  float* values = large->GetPointer(0);
  for (vtkIdType i = 0; i < 3 * tuples; ++i)
  {
    values[i] = static_cast<float>(i % 1021);
  }
  large->Resize(2 * tuples); // what the seam splitter does to grow a fresh array in place
  large->SetNumberOfTuples(2 * tuples);
  values = large->GetPointer(0);
  for (vtkIdType i = 0; i < 3 * tuples; i += 4097)
  {
    ASSERT_EQ(values[i], static_cast<float>(i % 1021)) << i;
  }
  // Small arrays are plain ones.
  vtkNew<vtkFloatArray> small;
  small->SetNumberOfComponents(2);
  vtkTxk::AllocateLargeArray(small, 10);
  EXPECT_EQ(small->GetNumberOfTuples(), 10);
}

// A sphere big enough that TCoords, points and connectivity all take the large-array path, split:
// the texture coordinates still follow the formula, and no cell wraps.
TEST(TxkMappingFastPaths, LargeSplitSphereFollowsTheFormula)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(800);
  source->SetPhiResolution(800);
  source->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  source->Update();
  vtkPolyData* input = source->GetOutput();
  ASSERT_GE(input->GetNumberOfPoints() * 2 * sizeof(double), vtkTxk::LargeArrayBytes);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(input);
  map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  map->SetOutputPrecision(vtkTxkTextureMapToSphere::DOUBLE_PRECISION);
  map->SetSeamMode(vtkTxkTextureMapToSphere::SPLIT_SEAM);
  map->Update();
  vtkPolyData* output = vtkPolyData::SafeDownCast(map->GetOutput());
  ASSERT_NE(output, nullptr);
  const vtkIdType n = input->GetNumberOfPoints();
  ASSERT_GT(output->GetNumberOfPoints(), n);
  vtkDataArray* tcoords = output->GetPointData()->GetTCoords();
  ASSERT_EQ(tcoords->GetNumberOfTuples(), output->GetNumberOfPoints());
  const double pi = std::acos(-1.0);
  double worst = 0.0;
  for (vtkIdType id = 0; id < output->GetNumberOfPoints(); ++id)
  {
    double p[3];
    output->GetPoint(id, p);
    const double rho = std::hypot(p[0], p[1]);
    if (rho < 1e-9)
    {
      continue; // the poles: u is the cell's choice there
    }
    double u = std::atan2(p[1], p[0]) / (2.0 * pi);
    u -= std::floor(u);
    const double v = std::atan2(rho, p[2]) / pi;
    // Copies of seam points have u + 1: compare modulo the period.
    const double du = std::abs(std::remainder(tcoords->GetComponent(id, 0) - u, 1.0));
    worst = std::max({ worst, du, std::abs(tcoords->GetComponent(id, 1) - v) });
    if (id < n)
    {
      const double* q = input->GetPoint(id);
      ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << id;
    }
  }
  EXPECT_LT(worst, 1e-12);
  // No cell spans the seam any more.
  const vtkIdType* cell = nullptr;
  vtkIdType size = 0;
  auto iter = vtk::TakeSmartPointer(output->GetPolys()->NewIterator());
  double widest = 0.0;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    iter->GetCurrentCell(size, cell);
    double lo = 1e300, hi = -1e300;
    for (vtkIdType k = 0; k < size; ++k)
    {
      const double u = tcoords->GetComponent(cell[k], 0);
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    widest = std::max(widest, hi - lo);
  }
  EXPECT_LT(widest, 0.5);
}
