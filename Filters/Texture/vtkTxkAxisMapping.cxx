#include "vtkTxkAxisMapping.h"

#include "vtkTxkSeamSplitter.h"

#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cfloat>

namespace vtkTxk
{

double OnAxisToleranceFor(vtkDataSet* input)
{
  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  const bool floatPoints =
    pointSet && pointSet->GetPoints() && pointSet->GetPoints()->GetDataType() == VTK_FLOAT;
  // A point on the axis that went through float storage (or a float transform) sits up to a few
  // float roundings of the coordinates' magnitude away from it.
  return floatPoints ? 16.0 * FLT_EPSILON : 16.0 * DBL_EPSILON;
}

bool CanSplitSeams(vtkDataSet* data)
{
  return vtkPolyData::SafeDownCast(data) || vtkUnstructuredGrid::SafeDownCast(data);
}

bool AttachAndSplit(vtkDataSet* input, vtkDataSet* output, const AxisMappingArrays& arrays,
  const char* tcoordsName, double uPeriod, bool splitSeams, bool splitPoles, std::string* error)
{
  const bool split = splitSeams && CanSplitSeams(input);
  if (split)
  {
    output->DeepCopy(input); // the split rewrites cells and appends points: never the input's
  }
  else
  {
    output->ShallowCopy(input);
  }
  vtkPointData* pd = output->GetPointData();
  arrays.TCoords->SetName(tcoordsName ? tcoordsName : "TCoords");
  pd->SetTCoords(arrays.TCoords);
  if (arrays.Jacobian)
  {
    arrays.Jacobian->SetName("TCoordsJacobian");
    pd->AddArray(arrays.Jacobian);
  }
  if (arrays.ObjectCoordinates)
  {
    arrays.ObjectCoordinates->SetName("ObjectCoordinates");
    pd->AddArray(arrays.ObjectCoordinates);
  }
  if (!split)
  {
    return true;
  }
  SeamOptions options;
  options.UPeriod = uPeriod;
  options.SplitPoles = splitPoles;
  return SplitSeamsAndPoles(vtkPointSet::SafeDownCast(output), arrays.IsPole, options, error);
}

} // namespace vtkTxk
