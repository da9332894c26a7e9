#include "vtkTxkAxisMapping.h"

#include "vtkTxkActiveTCoords.h"
#include "vtkTxkArrayChecks.h"
#include "vtkTxkSeamSplitter.h"

#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <sstream>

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

std::vector<std::string> ComputedArrayNames(
  const char* tcoordsName, bool jacobian, bool objectCoordinates)
{
  std::vector<std::string> names{ tcoordsName };
  if (jacobian)
  {
    names.emplace_back(JacobianArrayName);
  }
  if (objectCoordinates)
  {
    names.emplace_back(ObjectCoordinatesArrayName);
  }
  return names;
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

namespace
{
template <typename Mapping>
AxisMappingArrays MapAboutAxisWith(vtkDataSet* input, Mapping mapping,
  const AxisMappingRequest& request, const RankReduction& ranks, std::string* warning)
{
  const double tolerance = OnAxisToleranceFor(input);
  mapping.SetOnAxisTolerance(tolerance);
  AxisMappingArrays arrays = MapAllPoints(input, mapping, request);
  auto onAxis = [](const AxisMappingArrays& a) {
    return static_cast<vtkIdType>(std::count(a.IsPole.begin(), a.IsPole.end(), 1));
  };
  if (!ranks.Any(OnAxisTestTooCoarse(input, arrays.IsPole)))
  {
    return arrays;
  }
  const vtkIdType points = static_cast<vtkIdType>(arrays.IsPole.size());
  const vtkIdType first = onAxis(arrays);
  mapping.SetOnAxisTolerance(txk::AxisFrame::DefaultOnAxisTolerance);
  mapping.SetOnAxisRelativeToOffset(true);
  AxisMappingArrays remapped = MapAllPoints(input, mapping, request);
  const vtkIdType second = onAxis(remapped);
  if (warning && second < first)
  {
    *warning = AxisPrecisionWarning(input, tolerance, first, points, second);
  }
  return remapped;
}
} // namespace

bool TooManyOnAxis(vtkIdType onAxis, vtkIdType points)
{
  return onAxis > 8 && 10 * onAxis > points;
}

bool OnAxisTestTooCoarse(vtkDataSet* input, const std::vector<unsigned char>& onAxis)
{
  const auto points = static_cast<vtkIdType>(onAxis.size());
  if (!TooManyOnAxis(std::count(onAxis.begin(), onAxis.end(), 1), points))
  {
    return false;
  }
  std::vector<std::array<double, 3>> positions;
  for (vtkIdType id = 0; id < points; ++id)
  {
    if (onAxis[id])
    {
      std::array<double, 3> p;
      input->GetPoint(id, p.data());
      positions.push_back(p);
    }
  }
  std::sort(positions.begin(), positions.end());
  const auto distinct = std::unique(positions.begin(), positions.end()) - positions.begin();
  return TooManyOnAxis(distinct, points);
}

std::string AxisPrecisionWarning(
  vtkDataSet* input, double tolerance, vtkIdType first, vtkIdType points, vtkIdType second)
{
  double bounds[6];
  input->GetBounds(bounds);
  const double magnitude = LargestMagnitude(bounds);
  std::ostringstream text;
  // The limit is the tolerance times |p| + |origin|: about twice the coordinates' magnitude.
  text << first << " of " << points << " points lie within the rounding of their coordinates (about "
       << 2.0 * tolerance * magnitude << " at coordinates of about " << magnitude
       << ") of the axis: the mesh is too small for the precision of its "
       << (tolerance > 1e-10 ? "float" : "double")
       << " points this far from the origin. Only points on the axis up to the rounding of their "
          "offset from the mapping's origin count as on it ("
       << second
       << "), so a point meant to lie on the axis may get an arbitrary u; store the points as "
          "double, or move the mesh nearer to the origin.";
  return text.str();
}

AxisMappingArrays MapAboutAxis(vtkDataSet* input, txk::CylinderMapping mapping,
  const AxisMappingRequest& request, const RankReduction& ranks, std::string* warning)
{
  return MapAboutAxisWith(input, mapping, request, ranks, warning);
}

AxisMappingArrays MapAboutAxis(vtkDataSet* input, txk::SphereMapping mapping,
  const AxisMappingRequest& request, const RankReduction& ranks, std::string* warning)
{
  return MapAboutAxisWith(input, mapping, request, ranks, warning);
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
  SetActiveTCoordsKeepingOthers(pd, arrays.TCoords);
  if (arrays.Jacobian)
  {
    arrays.Jacobian->SetName(JacobianArrayName);
    pd->AddArray(arrays.Jacobian);
  }
  if (arrays.ObjectCoordinates)
  {
    arrays.ObjectCoordinates->SetName(ObjectCoordinatesArrayName);
    pd->AddArray(arrays.ObjectCoordinates);
  }
  // Coordinates that overflowed their storage (u of A = 1e300 in float) cannot be split: they are
  // left to vtkTxkTextureMapFilter's overflow check, whose one error names them.
  if (!split || FindFirstNonFiniteTuple(arrays.TCoords) >= 0)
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
