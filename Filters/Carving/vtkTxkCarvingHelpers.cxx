#include "vtkTxkCarvingHelpers.h"

#include "vtkTxkArrayChecks.h"
#include "vtkTxkRankReduction.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkImageData.h"
#include "vtkImplicitFunction.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace
{
// Range of the densities and the first non-finite one, in one pass.
struct DensityScan
{
  double Min = std::numeric_limits<double>::infinity();
  double Max = -std::numeric_limits<double>::infinity();
  vtkIdType FirstNonFinite = -1;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    struct Partial
    {
      double Min = std::numeric_limits<double>::infinity();
      double Max = -std::numeric_limits<double>::infinity();
      vtkIdType FirstNonFinite = std::numeric_limits<vtkIdType>::max();
    };
    vtkSMPThreadLocal<Partial> partials;
    vtkSMPTools::For(0, values.size(), [&](vtkIdType begin, vtkIdType end) {
      Partial& p = partials.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double d = static_cast<double>(values[i]);
        if (!std::isfinite(d))
        {
          p.FirstNonFinite = std::min(p.FirstNonFinite, i);
          continue;
        }
        p.Min = std::min(p.Min, d);
        p.Max = std::max(p.Max, d);
      }
    });
    vtkIdType first = std::numeric_limits<vtkIdType>::max();
    for (const Partial& p : partials)
    {
      this->Min = std::min(this->Min, p.Min);
      this->Max = std::max(this->Max, p.Max);
      first = std::min(first, p.FirstNonFinite);
    }
    this->FirstNonFinite = first == std::numeric_limits<vtkIdType>::max() ? -1 : first;
  }
};
} // namespace

namespace vtkTxkCarving
{
std::string CheckDensityVolume(vtkImageData* volume, vtkDataArray** density, DensityRange* range)
{
  if (!volume || volume->GetNumberOfPoints() == 0)
  {
    return "The density volume is empty: there is nothing to carve.";
  }
  const std::string geometryError = vtkTxk::DescribeNonFiniteImageGeometry(volume);
  if (!geometryError.empty())
  {
    return "The density volume's points are not finite (" + geometryError + ").";
  }
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfTuples() != volume->GetNumberOfPoints())
  {
    return "The density volume has no point scalars: there is nothing to carve.";
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    std::ostringstream message;
    message << "The density volume has " << scalars->GetNumberOfComponents()
            << " components; carving needs one density per voxel.";
    return message.str();
  }
  DensityScan scan;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, scan))
  {
    scan(scalars);
  }
  if (scan.FirstNonFinite >= 0)
  {
    double p[3];
    volume->GetPoint(scan.FirstNonFinite, p);
    std::ostringstream message;
    message << "Density " << scan.FirstNonFinite << " (at " << p[0] << ", " << p[1] << ", " << p[2]
            << ") is " << scalars->GetComponent(scan.FirstNonFinite, 0)
            << ": every density must be finite.";
    return message.str();
  }
  *density = scalars;
  range->Min = scan.Min;
  range->Max = scan.Max;
  return std::string();
}

void WholeVolumeRange(vtkInformation* outputInfo, bool pieceChecked, DensityRange* range)
{
  const vtkTxk::RankReduction ranks = vtkTxk::RankReduction::ForRequest(outputInfo);
  if (!ranks.IsDistributed())
  {
    return;
  }
  double low = pieceChecked ? range->Min : std::numeric_limits<double>::infinity();
  double high = pieceChecked ? range->Max : -std::numeric_limits<double>::infinity();
  ranks.Min(&low, 1);
  ranks.Max(&high, 1);
  if (pieceChecked)
  {
    range->Min = low;
    range->Max = high;
  }
}

IndexToPhysical::IndexToPhysical(vtkImageData* image)
{
  const double* m = image->GetIndexToPhysicalMatrix()->GetData();
  std::copy(m, m + 16, this->M);
}

double SignedDistance(vtkImplicitFunction* function, double p[3])
{
  const double value = function->FunctionValue(p);
  double gradient[3];
  function->FunctionGradient(p, gradient);
  const double length = vtkMath::Norm(gradient);
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(value))
  {
    return value >= 0.0 ? std::numeric_limits<double>::infinity()
                        : -std::numeric_limits<double>::infinity();
  }
  return value / length;
}

void PrepareForThreads(vtkImplicitFunction* function, const double p[3])
{
  double q[3] = { p[0], p[1], p[2] };
  double gradient[3];
  function->FunctionValue(q);
  function->FunctionGradient(q, gradient);
}
}
