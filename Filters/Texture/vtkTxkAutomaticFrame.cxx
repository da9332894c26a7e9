#include "vtkTxkAutomaticFrame.h"

#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"

#include "txk/FrameFit.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace vtkTxk
{

namespace
{
glm::dvec3 PointOf(vtkDataSet* input, vtkIdType id)
{
  double p[3];
  input->GetPoint(id, p);
  return { p[0], p[1], p[2] };
}

bool HasSurfaceCells(vtkDataSet* input)
{
  if (auto* polyData = vtkPolyData::SafeDownCast(input))
  {
    return polyData->GetNumberOfPolys() + polyData->GetNumberOfStrips() > 0;
  }
  if (input->GetNumberOfCells() == 0)
  {
    return false;
  }
  vtkNew<vtkCellTypes> types;
  input->GetCellTypes(types);
  for (vtkIdType k = 0; k < types->GetNumberOfTypes(); ++k)
  {
    if (vtkCellTypes::GetDimension(types->GetCellType(k)) == 2)
    {
      return true;
    }
  }
  return false;
}

// Area-weighted moments of the 2D cells, one accumulator per thread.
struct SurfaceMoments
{
  vtkDataSet* Input;
  vtkSMPThreadLocal<txk::MomentAccumulator> Local;
  vtkSMPThreadLocal<std::vector<glm::dvec3>> Corners;
  vtkSMPThreadLocalObject<vtkIdList> Ids;
  vtkSMPThreadLocalObject<vtkGenericCell> Cell;
  vtkSMPThreadLocalObject<vtkIdList> TriangleIds;
  vtkSMPThreadLocalObject<vtkPoints> TrianglePoints;
  txk::MomentAccumulator Result;

  explicit SurfaceMoments(vtkDataSet* input)
    : Input(input)
  {
  }

  void Initialize() {}

  void operator()(vtkIdType begin, vtkIdType end)
  {
    txk::MomentAccumulator& acc = this->Local.Local();
    std::vector<glm::dvec3>& corners = this->Corners.Local();
    vtkIdList* ids = this->Ids.Local();
    for (vtkIdType cellId = begin; cellId < end; ++cellId)
    {
      const int type = this->Input->GetCellType(cellId);
      if (vtkCellTypes::GetDimension(static_cast<unsigned char>(type)) != 2)
      {
        continue;
      }
      if (type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON || type == VTK_PIXEL ||
        type == VTK_TRIANGLE_STRIP)
      {
        this->Input->GetCellPoints(cellId, ids);
        corners.resize(static_cast<std::size_t>(ids->GetNumberOfIds()));
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          corners[k] = PointOf(this->Input, ids->GetId(k));
        }
        if (type == VTK_PIXEL && corners.size() == 4)
        {
          std::swap(corners[2], corners[3]); // pixel order 0,1,3,2 walks around the square
        }
        if (type == VTK_TRIANGLE_STRIP)
        {
          for (std::size_t k = 0; k + 2 < corners.size(); ++k)
          {
            acc.AddTriangle(corners[k], corners[k + 1], corners[k + 2]);
          }
        }
        else
        {
          acc.AddPolygon(corners.data(), corners.size());
        }
        continue;
      }
      // Any other 2D cell (quadratic, Lagrange, ...) through its own linear triangulation.
      vtkGenericCell* cell = this->Cell.Local();
      this->Input->GetCell(cellId, cell);
      vtkPoints* points = this->TrianglePoints.Local();
      cell->Triangulate(0, this->TriangleIds.Local(), points);
      for (vtkIdType k = 0; k + 2 < points->GetNumberOfPoints(); k += 3)
      {
        double a[3], b[3], c[3];
        points->GetPoint(k, a);
        points->GetPoint(k + 1, b);
        points->GetPoint(k + 2, c);
        acc.AddTriangle({ a[0], a[1], a[2] }, { b[0], b[1], b[2] }, { c[0], c[1], c[2] });
      }
    }
  }

  void Reduce()
  {
    for (const txk::MomentAccumulator& acc : this->Local)
    {
      this->Result += acc;
    }
  }
};

// Point-weighted moments of all points.
struct PointMoments
{
  vtkDataSet* Input;
  vtkSMPThreadLocal<txk::MomentAccumulator> Local;
  txk::MomentAccumulator Result;

  explicit PointMoments(vtkDataSet* input)
    : Input(input)
  {
  }
  void Initialize() {}
  void operator()(vtkIdType begin, vtkIdType end)
  {
    txk::MomentAccumulator& acc = this->Local.Local();
    for (vtkIdType id = begin; id < end; ++id)
    {
      acc.AddPoint(PointOf(this->Input, id));
    }
  }
  void Reduce()
  {
    for (const txk::MomentAccumulator& acc : this->Local)
    {
      this->Result += acc;
    }
  }
};

// Ranges of all points along the principal axes.
struct PointRanges
{
  vtkDataSet* Input;
  txk::AxisRangeAccumulator Exemplar;
  vtkSMPThreadLocal<txk::AxisRangeAccumulator> Local;
  txk::AxisRangeAccumulator Result;

  PointRanges(vtkDataSet* input, const txk::AxisRangeAccumulator& exemplar)
    : Input(input)
    , Exemplar(exemplar)
    , Local(exemplar)
    , Result(exemplar)
  {
  }
  void Initialize() {}
  void operator()(vtkIdType begin, vtkIdType end)
  {
    txk::AxisRangeAccumulator& acc = this->Local.Local();
    for (vtkIdType id = begin; id < end; ++id)
    {
      acc.Add(PointOf(this->Input, id));
    }
  }
  void Reduce()
  {
    for (const txk::AxisRangeAccumulator& acc : this->Local)
    {
      this->Result += acc;
    }
  }
};

bool AllFinite(const double* values, int count)
{
  return std::all_of(values, values + count, [](double x) { return std::isfinite(x); });
}
} // namespace

AutomaticFrame ComputeAutomaticFrame(vtkDataSet* input, CenterRule rule)
{
  AutomaticFrame frame;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return frame;
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  // Bounds of every point (vtkPolyData::GetBounds would skip points no cell uses).
  double bounds[6];
  if (auto* pointSet = vtkPointSet::SafeDownCast(input))
  {
    pointSet->GetPoints()->GetBounds(bounds);
  }
  else
  {
    input->GetBounds(bounds);
  }
  if (!AllFinite(bounds, 6))
  {
    return frame;
  }
  std::copy(bounds, bounds + 6, frame.Bounds);
  for (int k = 0; k < 3; ++k)
  {
    frame.BoundsCenter[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }

  // Lazily built structures (polydata cell links, image geometry) must exist before threads read them.
  input->GetPoint(0);
  txk::MomentAccumulator moments;
  if (HasSurfaceCells(input))
  {
    vtkNew<vtkGenericCell> warmUp;
    input->GetCell(0, warmUp);
    input->GetCellType(0);
    SurfaceMoments surface(input);
    vtkSMPTools::For(0, input->GetNumberOfCells(), surface);
    moments = surface.Result;
    frame.AreaWeighted = moments.Weight() > 0.0;
  }
  if (!frame.AreaWeighted)
  {
    PointMoments points(input);
    vtkSMPTools::For(0, numPoints, points);
    moments = points.Result;
  }

  const txk::PrincipalFrame principal = moments.Principal();
  const glm::dvec3 centroid = principal.Center;
  PointRanges ranges(input,
    txk::AxisRangeAccumulator(centroid, principal.Axes[0], principal.Axes[1], principal.Axes[2]));
  vtkSMPTools::For(0, numPoints, ranges);
  const glm::dvec3 low = ranges.Result.Lowest(), high = ranges.Result.Highest();

  // Order the axes by extent; the sort is stable, so near-equal extents keep the variance order.
  int order[3] = { 0, 1, 2 };
  const double largest = std::max({ high.x - low.x, high.y - low.y, high.z - low.z });
  std::stable_sort(order, order + 3, [&](int a, int b) {
    return (high[a] - low[a]) > (high[b] - low[b]) + 1e-9 * largest;
  });
  glm::dvec3 axes[3];
  double rangeLow[3], rangeHigh[3];
  for (int k = 0; k < 3; ++k)
  {
    axes[k] = principal.Axes[order[k]];
    rangeLow[k] = low[order[k]];
    rangeHigh[k] = high[order[k]];
    frame.Variance[k] = principal.Variances[order[k]];
  }
  if (glm::dot(glm::cross(axes[0], axes[1]), axes[2]) < 0.0) // an odd permutation: flip the last
  {
    axes[2] = -axes[2];
    std::swap(rangeLow[2], rangeHigh[2]);
    rangeLow[2] = -rangeLow[2];
    rangeHigh[2] = -rangeHigh[2];
  }

  glm::dvec3 center = centroid;
  if (rule == CenterRule::BoundingBox)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double middle = 0.5 * (rangeLow[k] + rangeHigh[k]);
      center += middle * axes[k];
      rangeLow[k] -= middle;
      rangeHigh[k] -= middle;
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    frame.Center[k] = center[k];
    for (int c = 0; c < 3; ++c)
    {
      frame.Axes[k][c] = axes[k][c];
    }
    frame.AxisRange[k][0] = rangeLow[k];
    frame.AxisRange[k][1] = rangeHigh[k];
    frame.Extent[k] = rangeHigh[k] - rangeLow[k];
  }
  frame.Rank = principal.Rank;
  frame.Valid = principal.Valid && AllFinite(frame.Center, 3) && AllFinite(frame.Extent, 3);
  if (!AllFinite(frame.Center, 3) || !AllFinite(frame.Extent, 3))
  {
    AutomaticFrame unusable;
    std::copy(bounds, bounds + 6, unusable.Bounds);
    std::copy(frame.BoundsCenter, frame.BoundsCenter + 3, unusable.BoundsCenter);
    return unusable;
  }
  return frame;
}

} // namespace vtkTxk
