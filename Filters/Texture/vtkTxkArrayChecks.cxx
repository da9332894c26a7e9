#include "vtkTxkArrayChecks.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace
{
struct FirstNonFiniteWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, vtkIdType& result) const
  {
    constexpr vtkIdType none = std::numeric_limits<vtkIdType>::max();
    vtkSMPThreadLocal<vtkIdType> firstPerThread(none);
    vtkSMPTools::For(0, array->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
      vtkIdType& first = firstPerThread.Local();
      if (first < begin)
      {
        return; // this thread already found an earlier one
      }
      const auto tuples = vtk::DataArrayTupleRange(array, begin, end);
      vtkIdType id = begin;
      for (const auto tuple : tuples)
      {
        for (const auto value : tuple)
        {
          if (!std::isfinite(static_cast<double>(value)))
          {
            first = std::min(first, id);
            return;
          }
        }
        ++id;
      }
    });
    vtkIdType first = none;
    for (vtkIdType candidate : firstPerThread)
    {
      first = std::min(first, candidate);
    }
    result = first == none ? -1 : first;
  }
};
} // namespace

namespace vtkTxk
{
double LargestMagnitude(const double bounds[6])
{
  double magnitude = 0.0;
  for (int k = 0; k < 6; ++k)
  {
    magnitude = std::max(magnitude, std::abs(bounds[k]));
  }
  return magnitude;
}

vtkIdType FindFirstNonFiniteTuple(vtkDataArray* array)
{
  if (!array || array->GetNumberOfTuples() == 0)
  {
    return -1;
  }
  if (array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE)
  {
    return -1; // integer values are always finite
  }
  vtkIdType result = -1;
  FirstNonFiniteWorker worker;
  using Reals = vtkArrayDispatch::Reals;
  if (!vtkArrayDispatch::DispatchByValueType<Reals>::Execute(array, worker, result))
  {
    worker(array, result); // any other real-valued array type, through the generic API
  }
  return result;
}

std::string DescribeArrayLengthMismatch(vtkDataSet* input)
{
  if (!input)
  {
    return std::string();
  }
  const struct
  {
    vtkDataSetAttributes* Attributes;
    vtkIdType Count;
    const char* Kind;
  } checks[] = { { input->GetPointData(), input->GetNumberOfPoints(), "point" },
    { input->GetCellData(), input->GetNumberOfCells(), "cell" } };
  for (const auto& check : checks)
  {
    for (int i = 0; i < check.Attributes->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* array = check.Attributes->GetAbstractArray(i);
      if (!array || array->GetNumberOfTuples() == check.Count)
      {
        continue;
      }
      std::ostringstream message;
      message << (check.Kind[0] == 'p' ? "Point" : "Cell") << " array ";
      if (array->GetName() && *array->GetName())
      {
        message << "'" << array->GetName() << "'";
      }
      else
      {
        message << i << " (unnamed)";
      }
      message << " has " << array->GetNumberOfTuples() << " tuples for " << check.Count << " "
              << check.Kind << "s: each " << check.Kind << " array needs one tuple per "
              << check.Kind;
      // VTK's (and ParaView's) OBJ reader gives MaterialIds and GroupIds one value per face
      // when the file also has points or lines, which are cells too.
      auto* poly = vtkPolyData::SafeDownCast(input);
      if (check.Kind[0] == 'c' && poly && poly->GetNumberOfPolys() == array->GetNumberOfTuples() &&
        poly->GetNumberOfVerts() + poly->GetNumberOfLines() > 0)
      {
        message << " (it has one per face, as VTK's OBJ reader gives when the file also has "
                   "points or lines: keep only the faces, e.g. with Extract Cells By Type, or "
                   "remove the array)";
      }
      return message.str();
    }
  }
  return std::string();
}

namespace
{
// The first entry of a cell array's connectivity outside [0, numPoints) as (cell, point), or
// cell -1.
std::pair<vtkIdType, vtkIdType> FirstPointOutOfRange(vtkCellArray* cells, vtkIdType numPoints)
{
  auto search = [numPoints](auto* connectivity, auto* offsets, vtkIdType numCells) {
    const auto* ids = connectivity->GetPointer(0);
    const auto* end = ids + connectivity->GetNumberOfValues();
    const auto* bad =
      std::find_if(ids, end, [numPoints](vtkIdType id) { return id < 0 || id >= numPoints; });
    if (bad == end)
    {
      return std::make_pair(vtkIdType{ -1 }, vtkIdType{ 0 });
    }
    // The cell whose range of the connectivity holds it: the last offset at or before it.
    const auto* first = offsets->GetPointer(0);
    const vtkIdType at = static_cast<vtkIdType>(bad - ids);
    const auto* cell = std::upper_bound(first, first + numCells + 1, at) - 1;
    return std::make_pair(static_cast<vtkIdType>(cell - first), static_cast<vtkIdType>(*bad));
  };
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return { -1, 0 };
  }
  const vtkIdType numCells = cells->GetNumberOfCells();
  return cells->IsStorage64Bit()
    ? search(cells->GetConnectivityArray64(), cells->GetOffsetsArray64(), numCells)
    : search(cells->GetConnectivityArray32(), cells->GetOffsetsArray32(), numCells);
}

std::string PointOutOfRangeMessage(vtkIdType cell, vtkIdType point, vtkIdType numPoints)
{
  std::ostringstream message;
  message << "Cell " << cell << " refers to point " << point << ", but the input has "
          << numPoints << " points";
  return message.str();
}
} // namespace

std::string DescribeCellPointOutOfRange(vtkDataSet* input)
{
  const vtkIdType numPoints = input ? input->GetNumberOfPoints() : 0;
  if (auto* polyData = vtkPolyData::SafeDownCast(input))
  {
    // Cell ids run through the verts, the lines, the polygons and the strips.
    vtkIdType firstCell = 0;
    for (vtkCellArray* cells :
      { polyData->GetVerts(), polyData->GetLines(), polyData->GetPolys(), polyData->GetStrips() })
    {
      const auto [cell, point] = FirstPointOutOfRange(cells, numPoints);
      if (cell >= 0)
      {
        return PointOutOfRangeMessage(firstCell + cell, point, numPoints);
      }
      firstCell += cells ? cells->GetNumberOfCells() : 0;
    }
    return std::string();
  }
  auto* grid = vtkUnstructuredGrid::SafeDownCast(input);
  if (!grid)
  {
    return std::string();
  }
  const auto [cell, point] = FirstPointOutOfRange(grid->GetCells(), numPoints);
  if (cell >= 0)
  {
    return PointOutOfRangeMessage(cell, point, numPoints);
  }
  // Polyhedron faces: per cell with faces, its face count, then each face's size and points.
  vtkIdTypeArray* faces = grid->GetFaces();
  vtkIdTypeArray* locations = grid->GetFaceLocations();
  if (!faces || !locations)
  {
    return std::string();
  }
  const vtkIdType size = faces->GetNumberOfValues();
  for (vtkIdType c = 0; c < locations->GetNumberOfValues(); ++c)
  {
    vtkIdType at = locations->GetValue(c);
    if (at < 0)
    {
      continue;
    }
    const vtkIdType numFaces = at < size ? faces->GetValue(at++) : 0;
    for (vtkIdType f = 0; f < numFaces && at < size; ++f)
    {
      const vtkIdType n = faces->GetValue(at++);
      for (vtkIdType k = 0; k < n && at < size; ++k, ++at)
      {
        const vtkIdType id = faces->GetValue(at);
        if (id < 0 || id >= numPoints)
        {
          return PointOutOfRangeMessage(c, id, numPoints) + " (in a face)";
        }
      }
    }
  }
  return std::string();
}

std::string DescribeIndexMismatch(vtkDataSet* input)
{
  const std::string mismatch = DescribeArrayLengthMismatch(input);
  return mismatch.empty() ? DescribeCellPointOutOfRange(input) : mismatch;
}

std::string DescribeNonFiniteImageGeometry(vtkImageData* image)
{
  if (!image)
  {
    return std::string();
  }
  const double* m = image->GetIndexToPhysicalMatrix()->GetData();
  bool finite = std::all_of(m, m + 16, [](double v) { return std::isfinite(v); });
  int extent[6];
  image->GetExtent(extent);
  for (int corner = 0; finite && corner < 8; ++corner)
  {
    double index[3] = { static_cast<double>(extent[corner & 1 ? 1 : 0]),
      static_cast<double>(extent[corner & 2 ? 3 : 2]), static_cast<double>(extent[corner & 4 ? 5 : 4]) };
    double p[3];
    image->TransformContinuousIndexToPhysicalPoint(index, p);
    finite = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  }
  if (finite)
  {
    return std::string();
  }
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  std::ostringstream message;
  message << "origin " << origin[0] << ", " << origin[1] << ", " << origin[2] << "; spacing "
          << spacing[0] << ", " << spacing[1] << ", " << spacing[2] << "; or the direction matrix";
  return message.str();
}
} // namespace vtkTxk

bool vtkTxk::GiveWrongInputAnEmptyOutput(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkDataObject* input = inInfo ? inInfo->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
  if (vtkDataSet::SafeDownCast(input))
  {
    return false;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!vtkPolyData::SafeDownCast(outInfo->Get(vtkDataObject::DATA_OBJECT())))
  {
    outInfo->Set(vtkDataObject::DATA_OBJECT(), vtkSmartPointer<vtkPolyData>::New());
  }
  return true;
}
