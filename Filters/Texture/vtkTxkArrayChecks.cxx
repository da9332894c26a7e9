#include "vtkTxkArrayChecks.h"

#include "vtkArrayDispatch.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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
      return message.str();
    }
  }
  return std::string();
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
