// The fast paths of the cylinder and sphere maps: the split output is built next to an input that
// stays untouched (no deep copy is made any more), and the automatic frame, read straight from
// the cell arrays, is the same whether the surface comes as polygons, strips or an unstructured grid.
#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToSphere.h"

#include "vtkCellArray.h"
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
