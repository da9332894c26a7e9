#include "vtkTxkAxisMapping.h"

#include "vtkTxkSeamSplitter.h"

#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cfloat>

namespace vtkTxk
{

namespace
{
template <typename Mapping>
AxisMappingArrays MapWithEvaluate(
  vtkDataSet* input, const Mapping& mapping, const AxisMappingRequest& request)
{
  return MapAllPoints(
    input,
    [&mapping](const glm::dvec3& p, bool gradients, PointTexture& t) {
      txk::AxisMappedPoint r;
      mapping.Evaluate(p, gradients, r);
      t.UV = r.UV;
      t.GradU = r.GradU;
      t.GradV = r.GradV;
      t.Local = r.Local;
      t.Pole = r.OnAxis;
    },
    request);
}
} // namespace

AxisMappingArrays MapAllPoints(
  vtkDataSet* input, const txk::CylinderMapping& mapping, const AxisMappingRequest& request)
{
  return MapWithEvaluate(input, mapping, request);
}

AxisMappingArrays MapAllPoints(
  vtkDataSet* input, const txk::SphereMapping& mapping, const AxisMappingRequest& request)
{
  return MapWithEvaluate(input, mapping, request);
}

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
  // A shallow copy even when splitting: SplitSeamsAndPoles replaces the points, point arrays and
  // cells it changes by new ones (built once, copies appended) and never writes into shared ones.
  output->ShallowCopy(input);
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
  // The arrays just made for this output are nobody else's: the split may grow them in place.
  for (vtkDataArray* fresh : { arrays.TCoords.Get(), arrays.Jacobian.Get(), arrays.ObjectCoordinates.Get() })
  {
    if (fresh)
    {
      options.UnsharedPointArrays.push_back(fresh);
    }
  }
  return SplitSeamsAndPoles(vtkPointSet::SafeDownCast(output), arrays.IsPole, options, error);
}

} // namespace vtkTxk
