#include "vtkTxkSurfaceTriangles.h"

#include "txk/PolygonTriangulation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <vector>

namespace vtkTxk
{
namespace
{

// The polygon (among the surface's polygons) each cell of the prepared surface comes from, or
// -1 for strips; removed before the triangles are returned.
constexpr const char* SourcePolygonArrayName = "vtkTxkSourcePolygon";

vtkSmartPointer<vtkPolyData> VTKTriangles(vtkPolyData* surface)
{
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  return triangulate->GetOutput();
}

// The corners of a polygon: its points less consecutive repeats (the last against the first
// too), as ids and x y z each.
void DistinctCorners(vtkPoints* points, vtkIdType npts, const vtkIdType* pts,
  std::vector<vtkIdType>& ids, std::vector<double>& coordinates)
{
  ids.clear();
  coordinates.clear();
  if (npts < 1)
  {
    return;
  }
  double previous[3], current[3];
  points->GetPoint(pts[npts - 1], previous);
  for (vtkIdType i = 0; i < npts; ++i)
  {
    points->GetPoint(pts[i], current);
    if (current[0] != previous[0] || current[1] != previous[1] || current[2] != previous[2])
    {
      ids.push_back(pts[i]);
      coordinates.insert(coordinates.end(), current, current + 3);
    }
    std::copy(current, current + 3, previous);
  }
}

// How many corners the polygon has (DistinctCorners), at least 1.
vtkIdType DistinctPoints(vtkPoints* points, vtkIdType npts, const vtkIdType* pts)
{
  std::vector<vtkIdType> ids;
  std::vector<double> coordinates;
  DistinctCorners(points, npts, pts, ids, coordinates);
  return std::max<vtkIdType>(static_cast<vtkIdType>(ids.size()), 1);
}

} // namespace

SurfaceTriangles TriangulateSurface(vtkPolyData* surface)
{
  SurfaceTriangles result;
  vtkCellArray* polys = surface->GetPolys();
  const vtkIdType numPolys = surface->GetNumberOfPolys();
  const vtkIdType numStrips = surface->GetNumberOfStrips();
  vtkIdType largest = 0, smallest = 3;
  for (vtkIdType c = 0; c < numPolys; ++c)
  {
    largest = std::max(largest, polys->GetCellSize(c));
    smallest = std::min(smallest, polys->GetCellSize(c));
  }
  if (largest <= 3 && smallest == 3 && numStrips == 0)
  {
    result.Triangles = surface; // triangles only, as vtkTriangleFilter would leave them
    return result;
  }
  if (largest <= 3)
  {
    result.Triangles = VTKTriangles(surface); // triangles pass; strips are VTK's
    return result;
  }

  // The prepared surface: large polygons as their triangles, every other cell as it is, each
  // cell tagged with its polygon.
  auto prepared = vtkSmartPointer<vtkPolyData>::New();
  prepared->SetPoints(surface->GetPoints());
  prepared->GetPointData()->PassData(surface->GetPointData());
  vtkCellData* inCells = surface->GetCellData();
  vtkCellData* outCells = prepared->GetCellData();
  outCells->CopyAllocate(inCells, numPolys + surface->GetNumberOfStrips());
  vtkNew<vtkCellArray> newPolys;
  vtkNew<vtkIdTypeArray> source;
  source->SetName(SourcePolygonArrayName);
  std::vector<double> coordinates;
  std::vector<long long> triangles;
  vtkPoints* points = surface->GetPoints();
  auto add = [&](vtkIdType n, const vtkIdType* ids, vtkIdType from, vtkIdType polygon) {
    const vtkIdType id = newPolys->InsertNextCell(n, ids);
    outCells->CopyData(inCells, from, id);
    source->InsertNextValue(polygon);
  };
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  const vtkIdType numPoints = points->GetNumberOfPoints();
  auto outOfRange = [numPoints](vtkIdType id) { return id < 0 || id >= numPoints; };
  std::vector<unsigned char> dropped(static_cast<std::size_t>(numPolys), 0);
  // Whether any cell is left for vtkTriangleFilter: strips, and polygons that are neither
  // triangles nor split here.
  bool leftToVTK = numStrips > 0;
  std::vector<vtkIdType> corners;
  for (vtkIdType c = 0; c < numPolys; ++c)
  {
    polys->GetCellAtId(c, npts, pts);
    const vtkIdType* outside = std::find_if(pts, pts + npts, outOfRange);
    if (outside != pts + npts)
    {
      dropped[c] = 1; // counted by the kernel, not as incomplete
    }
    if (npts > 3 && outside != pts + npts)
    {
      // A polygon naming a point that is not there: both triangulations would read it. One
      // triangle of that index stands for it, which the kernel drops and counts as bad.
      const vtkIdType bad[3] = { *outside, *outside, *outside };
      add(3, bad, c, c);
      continue;
    }
    if (npts > 3 && npts <= LargePolygonPoints)
    {
      // Without consecutive repeats (a triangle stored as a quad: vtkTriangleFilter would give
      // it a triangle without area instead of its one), triangles pass and quads are split
      // here (a mesh of millions of quads: VTK's ear cut takes microseconds each).
      DistinctCorners(points, npts, pts, corners, coordinates);
      const auto m = static_cast<vtkIdType>(corners.size());
      const int diagonal = m == 4 ? txk::QuadDiagonal(coordinates.data()) : -1;
      if (diagonal >= 0)
      {
        // The diagonal runs from corner k to corner k + 2.
        const int k = diagonal;
        const vtkIdType first[3] = { corners[k], corners[k + 1], corners[k + 2] };
        const vtkIdType second[3] = { corners[k], corners[k + 2], corners[(k + 3) % 4] };
        add(3, first, c, c);
        add(3, second, c, c);
        continue;
      }
      if (m >= 3)
      {
        add(m, corners.data(), c, c);
        leftToVTK = leftToVTK || m != 3;
        continue;
      }
    }
    if (npts > LargePolygonPoints)
    {
      coordinates.resize(3 * static_cast<std::size_t>(npts));
      for (vtkIdType i = 0; i < npts; ++i)
      {
        points->GetPoint(pts[i], coordinates.data() + 3 * i);
      }
      triangles.clear();
      if (txk::TriangulatePolygon(coordinates.data(), static_cast<std::size_t>(npts), triangles))
      {
        for (std::size_t t = 0; t < triangles.size(); t += 3)
        {
          const vtkIdType ids[3] = { pts[triangles[t]], pts[triangles[t + 1]],
            pts[triangles[t + 2]] };
          add(3, ids, c, c);
        }
        continue;
      }
    }
    add(npts, pts, c, c);
    leftToVTK = leftToVTK || npts != 3;
  }
  prepared->SetPolys(newPolys);
  if (numStrips > 0)
  {
    prepared->SetStrips(surface->GetStrips());
    const vtkIdType firstStrip = newPolys->GetNumberOfCells();
    for (vtkIdType s = 0; s < numStrips; ++s)
    {
      outCells->CopyData(inCells, numPolys + s, firstStrip + s);
      source->InsertNextValue(-1);
    }
  }
  outCells->AddArray(source);

  result.Triangles = leftToVTK ? VTKTriangles(prepared) : prepared;
  vtkCellData* triangleCells = result.Triangles->GetCellData();
  auto* fromPolygon = vtkIdTypeArray::SafeDownCast(triangleCells->GetArray(SourcePolygonArrayName));
  std::vector<vtkIdType> count(static_cast<std::size_t>(numPolys), 0);
  for (vtkIdType t = 0; fromPolygon && t < fromPolygon->GetNumberOfValues(); ++t)
  {
    const vtkIdType c = fromPolygon->GetValue(t);
    if (c >= 0) // not a strip's
    {
      ++count[c];
    }
  }
  triangleCells->RemoveArray(SourcePolygonArrayName);
  for (vtkIdType c = 0; c < numPolys; ++c)
  {
    polys->GetCellAtId(c, npts, pts);
    // A polygon with its npts - 2 triangles is complete (repeated points only need fewer):
    // only the others' points are read.
    if (dropped[c] || count[c] >= npts - 2)
    {
      continue;
    }
    const vtkIdType needed = DistinctPoints(points, npts, pts) - 2;
    if (count[c] < needed)
    {
      if (result.IncompletePolygons++ == 0)
      {
        result.FirstIncompletePolygon = c;
        result.FirstIncompletePoints = needed + 2;
        result.FirstIncompleteTriangles = count[c];
      }
    }
  }
  return result;
}

} // namespace vtkTxk
