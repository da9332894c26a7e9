#include "vtkTxkAutomaticFrame.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "txk/FrameFit.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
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

// Ghost cells are copies of another piece's cells: they must not add their area twice.
const unsigned char* CellGhosts(vtkDataSet* input)
{
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  return ghosts && ghosts->GetNumberOfTuples() == input->GetNumberOfCells() ? ghosts->GetPointer(0)
                                                                            : nullptr;
}

bool IsDuplicate(const unsigned char* ghosts, vtkIdType cellId)
{
  return ghosts && (ghosts[cellId] & vtkDataSetAttributes::DUPLICATECELL);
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

// ---- Generic path: any vtkDataSet, through its virtual cell and point API ----

// Area-weighted moments of the 2D cells, one accumulator per thread.
struct SurfaceMoments
{
  vtkDataSet* Input;
  const unsigned char* Ghosts; // the cell ghost flags, or null
  vtkSMPThreadLocal<txk::MomentAccumulator> Local;
  vtkSMPThreadLocal<std::vector<glm::dvec3>> Corners;
  vtkSMPThreadLocalObject<vtkIdList> Ids;
  vtkSMPThreadLocalObject<vtkGenericCell> Cell;
  vtkSMPThreadLocalObject<vtkIdList> TriangleIds;
  vtkSMPThreadLocalObject<vtkPoints> TrianglePoints;
  txk::MomentAccumulator Result;

  explicit SurfaceMoments(vtkDataSet* input)
    : Input(input)
    , Ghosts(CellGhosts(input))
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
      if (IsDuplicate(this->Ghosts, cellId))
      {
        continue;
      }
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
        AddLinearCell(acc, type, corners);
        continue;
      }
      AddByTriangulation(acc, cellId);
    }
  }

  static void AddLinearCell(txk::MomentAccumulator& acc, int type, std::vector<glm::dvec3>& corners)
  {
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
  }

  // Any other 2D cell (quadratic, Lagrange, ...) through its own linear triangulation.
  void AddByTriangulation(txk::MomentAccumulator& acc, vtkIdType cellId)
  {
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

  void Reduce()
  {
    for (const txk::MomentAccumulator& acc : this->Local)
    {
      this->Result += acc;
    }
  }
};

// Calls add(acc, id, p) for every point, in parallel, one accumulator per thread; returns their sum.
// Explicit points are read through a typed range, implicit ones through GetPoint.
template <typename Accumulator, typename Add>
Accumulator AccumulatePoints(vtkDataSet* input, const Accumulator& empty, const Add& add)
{
  vtkSMPThreadLocal<Accumulator> local(empty);
  auto* pointSet = vtkPointSet::SafeDownCast(input);
  vtkDataArray* points =
    pointSet && pointSet->GetPoints() ? pointSet->GetPoints()->GetData() : nullptr;
  auto typed = [&](auto* array) {
    vtkSMPTools::For(0, array->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
      Accumulator& acc = local.Local();
      vtkIdType id = begin;
      for (const auto p : vtk::DataArrayTupleRange<3>(array, begin, end))
      {
        add(acc, id++, glm::dvec3(p[0], p[1], p[2]));
      }
    });
  };
  if (!points || !vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>::Execute(points, typed))
  {
    vtkSMPTools::For(0, input->GetNumberOfPoints(), [&](vtkIdType begin, vtkIdType end) {
      Accumulator& acc = local.Local();
      for (vtkIdType id = begin; id < end; ++id)
      {
        add(acc, id, PointOf(input, id));
      }
    });
  }
  Accumulator result = empty;
  for (const Accumulator& acc : local)
  {
    result += acc;
  }
  return result;
}

// ---- Fast path: vtkPolyData and vtkUnstructuredGrid, straight from their arrays ----

// The offsets and connectivity of a vtkCellArray, whichever integer width it stores.
template <typename IndexT>
struct CellLists
{
  const IndexT* Offsets;
  const IndexT* Connectivity;
  vtkIdType NumberOfCells;
};

// Area-weighted moments of explicit cells: the polygons (and triangle strips) of a vtkPolyData,
// or the 2D cells of a vtkUnstructuredGrid (Types set). Points are read through a typed range and
// cells straight from the offsets and connectivity: no virtual call per cell or point. The same
// per-cell moments as SurfaceMoments, in the same cell order.
template <typename PointArrayT, typename IndexT>
txk::MomentAccumulator ExplicitSurfaceMoments(vtkDataSet* input, PointArrayT* pointArray,
  const CellLists<IndexT>& cells, const unsigned char* types, bool strips, vtkIdType firstCellId,
  const txk::MomentAccumulator& start)
{
  const unsigned char* ghosts = CellGhosts(input);
  const auto points = vtk::DataArrayTupleRange<3>(pointArray);
  vtkSMPThreadLocal<txk::MomentAccumulator> local;
  vtkSMPThreadLocal<std::vector<glm::dvec3>> localCorners;
  // Only cells that need vtkGenericCell (higher order ones) use the generic machinery.
  SurfaceMoments generic(input);
  vtkSMPTools::For(0, cells.NumberOfCells, [&](vtkIdType begin, vtkIdType end) {
    txk::MomentAccumulator& acc = local.Local();
    std::vector<glm::dvec3>& corners = localCorners.Local();
    auto point = [&points](IndexT id) {
      const auto p = points[id];
      return glm::dvec3(p[0], p[1], p[2]);
    };
    for (vtkIdType cell = begin; cell < end; ++cell)
    {
      if (IsDuplicate(ghosts, firstCellId + cell))
      {
        continue;
      }
      const IndexT first = cells.Offsets[cell];
      const IndexT size = cells.Offsets[cell + 1] - first;
      const IndexT* ids = cells.Connectivity + first;
      int type = strips ? VTK_TRIANGLE_STRIP : VTK_POLYGON;
      if (types)
      {
        type = types[cell];
        if (vtkCellTypes::GetDimension(static_cast<unsigned char>(type)) != 2)
        {
          continue;
        }
        if (!(type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON ||
              type == VTK_PIXEL || type == VTK_TRIANGLE_STRIP))
        {
          generic.AddByTriangulation(acc, cell);
          continue;
        }
      }
      if (size == 3 && type != VTK_TRIANGLE_STRIP)
      {
        acc.AddTriangle(point(ids[0]), point(ids[1]), point(ids[2]));
        continue;
      }
      corners.resize(static_cast<std::size_t>(size));
      for (IndexT k = 0; k < size; ++k)
      {
        corners[k] = point(ids[k]);
      }
      SurfaceMoments::AddLinearCell(acc, type, corners);
    }
  });
  txk::MomentAccumulator result = start;
  for (const txk::MomentAccumulator& acc : local)
  {
    result += acc;
  }
  return result;
}

template <typename PointArrayT>
txk::MomentAccumulator CellArrayMoments(vtkDataSet* input, PointArrayT* points, vtkCellArray* cells,
  const unsigned char* types, bool strips, vtkIdType firstCellId, const txk::MomentAccumulator& start)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return start;
  }
  if (cells->IsStorage64Bit())
  {
    const CellLists<vtkTypeInt64> lists{ cells->GetOffsetsArray64()->GetPointer(0),
      cells->GetConnectivityArray64()->GetPointer(0), cells->GetNumberOfCells() };
    return ExplicitSurfaceMoments(input, points, lists, types, strips, firstCellId, start);
  }
  const CellLists<vtkTypeInt32> lists{ cells->GetOffsetsArray32()->GetPointer(0),
    cells->GetConnectivityArray32()->GetPointer(0), cells->GetNumberOfCells() };
  return ExplicitSurfaceMoments(input, points, lists, types, strips, firstCellId, start);
}

// The area-weighted moments by the fast path; false when input is not an explicit mesh with
// float or double points (the caller then takes the generic path).
bool FastSurfaceMoments(vtkDataSet* input, txk::MomentAccumulator* moments)
{
  auto* polyData = vtkPolyData::SafeDownCast(input);
  auto* grid = vtkUnstructuredGrid::SafeDownCast(input);
  auto* pointSet = vtkPointSet::SafeDownCast(input);
  if ((!polyData && !grid) || !pointSet->GetPoints())
  {
    return false;
  }
  if (grid && (!grid->GetCells() || !grid->GetCellTypesArray()))
  {
    return false;
  }
  auto worker = [&](auto* points) {
    if (polyData)
    {
      // vtkPolyData numbers its cells verts, lines, polys, strips: the 2D ones come in this order.
      const vtkIdType firstPoly = polyData->GetNumberOfVerts() + polyData->GetNumberOfLines();
      *moments =
        CellArrayMoments(input, points, polyData->GetPolys(), nullptr, false, firstPoly, *moments);
      *moments = CellArrayMoments(input, points, polyData->GetStrips(), nullptr, true,
        firstPoly + polyData->GetNumberOfPolys(), *moments);
    }
    else
    {
      if (grid->GetNumberOfCells() > 0)
      {
        vtkNew<vtkGenericCell> warmUp; // higher-order cells go through GetCell in the threads
        grid->GetCell(0, warmUp);
      }
      *moments = CellArrayMoments(input, points, grid->GetCells(),
        grid->GetCellTypesArray()->GetPointer(0), false, 0, *moments);
    }
  };
  return vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>::Execute(
    pointSet->GetPoints()->GetData(), worker);
}

bool AllFinite(const double* values, int count)
{
  return std::all_of(values, values + count, [](double x) { return std::isfinite(x); });
}

// The points whose weight belongs to another piece: ghost points; without ghost marks, points
// whose global id a lower rank (or an earlier point) also has; and for a structured piece (with
// the whole extent known) the points on its upper faces inside the whole extent, which the next
// piece also has. Empty when every point counts. Collective in a distributed scope (every rank
// calls it, also with an empty or null piece).
std::vector<unsigned char> SharedPoints(vtkDataSet* input, const FrameScope& scope)
{
  const vtkIdType numPoints = input ? input->GetNumberOfPoints() : 0;
  std::vector<unsigned char> shared;
  vtkUnsignedCharArray* ghosts = input ? input->GetPointGhostArray() : nullptr;
  if (ghosts && ghosts->GetNumberOfTuples() == numPoints)
  {
    shared.assign(static_cast<std::size_t>(numPoints), 0);
    for (vtkIdType id = 0; id < numPoints; ++id)
    {
      shared[id] = (ghosts->GetValue(id) & vtkDataSetAttributes::DUPLICATEPOINT) ? 1 : 0;
    }
  }
  int extent[6];
  bool structured = true;
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    image->GetExtent(extent);
  }
  else if (auto* rectilinear = vtkRectilinearGrid::SafeDownCast(input))
  {
    rectilinear->GetExtent(extent);
  }
  else if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    grid->GetExtent(extent);
  }
  else
  {
    structured = false;
  }
  // Unstructured pieces without ghost marks share their boundary points unmarked (ParaView's
  // contour of a partitioned image, say): global ids tell the copies apart. Without either, each
  // piece counts its copy (the fallback; a Ghost Cells Generator or Global Point And Cell Ids
  // filter upstream avoids it).
  vtkDataArray* globalIds = input ? input->GetPointData()->GetGlobalIds() : nullptr;
  const bool useGlobalIds = !structured && shared.empty() && numPoints > 0 && globalIds &&
    globalIds->GetNumberOfComponents() == 1 && globalIds->GetNumberOfTuples() == numPoints;
  if (scope.Ranks.Any(useGlobalIds))
  {
    std::vector<long long> ids;
    if (useGlobalIds)
    {
      ids.resize(static_cast<std::size_t>(numPoints));
      for (vtkIdType id = 0; id < numPoints; ++id)
      {
        ids[id] = static_cast<long long>(globalIds->GetComponent(id, 0));
      }
    }
    std::vector<unsigned char> repeated = scope.Ranks.MarkRepeatedIds(ids);
    if (useGlobalIds)
    {
      shared = std::move(repeated);
    }
  }
  if (!structured || !scope.HasWholeExtent)
  {
    return shared;
  }
  const int* whole = scope.WholeExtent;
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  if (nx * ny * (extent[5] - extent[4] + 1) != numPoints)
  {
    return shared; // not the points of its extent (should not happen)
  }
  shared.resize(static_cast<std::size_t>(numPoints), 0);
  for (vtkIdType id = 0; id < numPoints; ++id)
  {
    const int index[3] = { extent[0] + static_cast<int>(id % nx),
      extent[2] + static_cast<int>((id / nx) % ny), extent[4] + static_cast<int>(id / (nx * ny)) };
    for (int k = 0; k < 3; ++k)
    {
      if (index[k] == extent[2 * k + 1] && extent[2 * k + 1] < whole[2 * k + 1])
      {
        shared[id] = 1;
      }
    }
  }
  return shared;
}

// The moments of every rank's piece, merged in rank order (the same bits on every rank).
txk::MomentAccumulator ReduceMoments(const txk::MomentAccumulator& local, const RankReduction& ranks)
{
  if (!ranks.IsDistributed())
  {
    return local;
  }
  constexpr std::size_t size = txk::MomentAccumulator::StateSize;
  double state[size];
  local.SaveState(state);
  const std::vector<double> all = ranks.GatherAll(state, static_cast<vtkIdType>(size));
  txk::MomentAccumulator merged;
  for (int rank = 0; rank < ranks.NumberOfRanks(); ++rank)
  {
    merged += txk::MomentAccumulator::FromState(all.data() + size * rank);
  }
  return merged;
}

// Every value of the array times 2^exponent, as doubles.
vtkSmartPointer<vtkDoubleArray> ScaledArray(vtkDataArray* values, int exponent)
{
  auto scaled = vtkSmartPointer<vtkDoubleArray>::New();
  scaled->SetNumberOfComponents(values->GetNumberOfComponents());
  scaled->SetNumberOfTuples(values->GetNumberOfTuples());
  const auto from = vtk::DataArrayValueRange(values);
  auto to = vtk::DataArrayValueRange(scaled.Get());
  vtkSMPTools::For(0, static_cast<vtkIdType>(from.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      to[i] = std::ldexp(static_cast<double>(from[i]), exponent);
    }
  });
  return scaled;
}
} // namespace

int NormalizingExponent(const double bounds[6])
{
  double half = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    half = std::max(half, 0.5 * bounds[2 * k + 1] - 0.5 * bounds[2 * k]); // halves: no overflow
  }
  if (!(half > 0.0) || (half >= 0x1p-128 && half <= 0x1p128))
  {
    return 0;
  }
  return -std::ilogb(half);
}

vtkSmartPointer<vtkPoints> ScaledPoints(vtkPoints* points, int exponent)
{
  auto scaled = vtkSmartPointer<vtkPoints>::New();
  scaled->SetData(ScaledArray(points->GetData(), exponent));
  return scaled;
}

namespace
{
// The input with its points scaled by 2^exponent, sharing everything else (cells, arrays,
// ghosts, global ids); null when the input is null or of a kind this cannot scale.
vtkSmartPointer<vtkDataSet> ScaledCopy(vtkDataSet* input, int exponent)
{
  if (!input)
  {
    return nullptr;
  }
  auto copy = vtkSmartPointer<vtkDataSet>::Take(input->NewInstance());
  copy->ShallowCopy(input);
  if (auto* pointSet = vtkPointSet::SafeDownCast(copy))
  {
    if (pointSet->GetPoints())
    {
      pointSet->SetPoints(ScaledPoints(pointSet->GetPoints(), exponent));
    }
    return copy;
  }
  if (auto* image = vtkImageData::SafeDownCast(copy))
  {
    double origin[3], spacing[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    for (int k = 0; k < 3; ++k)
    {
      origin[k] = std::ldexp(origin[k], exponent);
      spacing[k] = std::ldexp(spacing[k], exponent);
    }
    image->SetOrigin(origin);
    image->SetSpacing(spacing);
    return copy;
  }
  if (auto* grid = vtkRectilinearGrid::SafeDownCast(copy))
  {
    grid->SetXCoordinates(ScaledArray(grid->GetXCoordinates(), exponent));
    grid->SetYCoordinates(ScaledArray(grid->GetYCoordinates(), exponent));
    grid->SetZCoordinates(ScaledArray(grid->GetZCoordinates(), exponent));
    return copy;
  }
  return nullptr;
}

AutomaticFrame ComputeFrame(
  vtkDataSet* input, CenterRule rule, const FrameScope& scope, bool mayScale);
} // namespace

AutomaticFrame ComputeAutomaticFrame(vtkDataSet* input, CenterRule rule, const FrameScope& scope)
{
  return ComputeFrame(input, rule, scope, true);
}

FrameScope FrameScope::ForRequest(vtkInformation* inputInfo, vtkInformation* outputInfo)
{
  FrameScope scope;
  scope.Ranks = RankReduction::ForRequest(outputInfo);
  if (scope.Ranks.IsDistributed() && inputInfo &&
    inputInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inputInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), scope.WholeExtent);
    scope.HasWholeExtent = true;
  }
  return scope;
}

namespace
{
AutomaticFrame ComputeFrame(vtkDataSet* input, CenterRule rule, const FrameScope& scope, bool mayScale)
{
  AutomaticFrame frame;
  const RankReduction& ranks = scope.Ranks;
  const vtkIdType numPoints = input ? input->GetNumberOfPoints() : 0;
  // Bounds of every point (vtkPolyData::GetBounds would skip points no cell uses).
  double bounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
  if (numPoints > 0)
  {
    if (auto* pointSet = vtkPointSet::SafeDownCast(input))
    {
      pointSet->GetPoints()->GetBounds(bounds);
    }
    else
    {
      input->GetBounds(bounds);
    }
  }
  // Every rank takes the same early returns, so that none waits for a reduction the others skip.
  if (ranks.Any(numPoints > 0 && !AllFinite(bounds, 6)))
  {
    return frame;
  }
  ranks.MergeBounds(bounds);
  if (!(bounds[0] <= bounds[1]))
  {
    return frame; // no points on any rank
  }
  std::copy(bounds, bounds + 6, frame.Bounds);
  for (int k = 0; k < 3; ++k)
  {
    frame.BoundsCenter[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }
  // Sizes far from 1 are measured on a copy scaled by a power of two (see ScaleExponent). Every
  // rank has the same bounds, so all take this branch, unless one cannot scale its piece.
  const int exponent = mayScale ? NormalizingExponent(bounds) : 0;
  if (exponent != 0)
  {
    const vtkSmartPointer<vtkDataSet> scaled = ScaledCopy(input, exponent);
    if (!ranks.Any(input && !scaled))
    {
      AutomaticFrame measured = ComputeFrame(scaled, rule, scope, false);
      for (int k = 0; k < 3; ++k)
      {
        measured.Center[k] = std::ldexp(measured.Center[k], -exponent);
        measured.AxisRange[k][0] = std::ldexp(measured.AxisRange[k][0], -exponent);
        measured.AxisRange[k][1] = std::ldexp(measured.AxisRange[k][1], -exponent);
        measured.Extent[k] = std::ldexp(measured.Extent[k], -exponent);
      }
      std::copy(frame.Bounds, frame.Bounds + 6, measured.Bounds);
      std::copy(frame.BoundsCenter, frame.BoundsCenter + 3, measured.BoundsCenter);
      measured.ScaleExponent = exponent;
      return measured;
    }
  }

  // Lazily built structures (polydata cell links, image geometry) must exist before threads read them.
  if (numPoints > 0)
  {
    input->GetPoint(0);
  }
  txk::MomentAccumulator moments;
  if (numPoints > 0 && HasSurfaceCells(input))
  {
    if (!FastSurfaceMoments(input, &moments))
    {
      vtkNew<vtkGenericCell> warmUp;
      input->GetCell(0, warmUp);
      input->GetCellType(0);
      SurfaceMoments surface(input);
      vtkSMPTools::For(0, input->GetNumberOfCells(), surface);
      moments = surface.Result;
    }
  }
  moments = ReduceMoments(moments, ranks);
  frame.AreaWeighted = moments.Weight() > 0.0;
  if (!frame.AreaWeighted)
  {
    moments = txk::MomentAccumulator();
    const std::vector<unsigned char> shared = SharedPoints(input, scope);
    if (numPoints > 0)
    {
      moments = AccumulatePoints(input, txk::MomentAccumulator(),
        [&shared](txk::MomentAccumulator& acc, vtkIdType id, const glm::dvec3& p) {
          if (shared.empty() || !shared[id])
          {
            acc.AddPoint(p);
          }
        });
    }
    moments = ReduceMoments(moments, ranks);
  }

  const txk::PrincipalFrame principal = moments.Principal();
  const glm::dvec3 centroid = principal.Center;
  txk::AxisRangeAccumulator ranges(centroid, principal.Axes[0], principal.Axes[1], principal.Axes[2]);
  if (numPoints > 0)
  {
    ranges = AccumulatePoints(input, ranges,
      [](txk::AxisRangeAccumulator& acc, vtkIdType, const glm::dvec3& p) { acc.Add(p); });
  }
  glm::dvec3 low = ranges.Lowest(), high = ranges.Highest();
  double lowest[3] = { low.x, low.y, low.z }, highest[3] = { high.x, high.y, high.z };
  ranks.Min(lowest, 3);
  ranks.Max(highest, 3);
  low = { lowest[0], lowest[1], lowest[2] };
  high = { highest[0], highest[1], highest[2] };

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
} // namespace

} // namespace vtkTxk
