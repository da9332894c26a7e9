#include "vtkTxkTextureMapToPlane.h"

#include "vtkTxkActiveTCoords.h"
#include "vtkTxkAutomaticFrame.h"
#include "vtkTxkAxisMapping.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include "txk/MappingFrame.h"
#include "txk/PlaneMapping.h"

#include <glm/geometric.hpp>

#include <cmath>

vtkStandardNewMacro(vtkTxkTextureMapToPlane);

namespace
{
// Writes (s,t) for every point. Points come as any real array (explicit points) ...
struct MapPointArray
{
  template <typename PointsT, typename TCoordsT>
  void operator()(PointsT* points, TCoordsT* tcoords, const txk::PlaneMapping& mapping) const
  {
    vtkSMPTools::For(0, points->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
      const auto in = vtk::DataArrayTupleRange<3>(points, begin, end);
      auto out = vtk::DataArrayTupleRange<2>(tcoords, begin, end);
      auto o = out.begin();
      for (const auto p : in)
      {
        const glm::dvec2 st = mapping.Map({ p[0], p[1], p[2] });
        (*o)[0] = st.x;
        (*o)[1] = st.y;
        ++o;
      }
    });
  }
};

// ... or through vtkDataSet::GetPoint for implicit-point datasets such as vtkImageData.
template <typename TCoordsT>
void MapDataSetPoints(vtkDataSet* input, TCoordsT* tcoords, const txk::PlaneMapping& mapping)
{
  input->GetPoint(0); // vtkImageData/vtkRectilinearGrid build lazily; do it before threads start
  vtkSMPTools::For(0, input->GetNumberOfPoints(), [&](vtkIdType begin, vtkIdType end) {
    double p[3];
    for (vtkIdType id = begin; id < end; ++id)
    {
      input->GetPoint(id, p);
      const glm::dvec2 st = mapping.Map({ p[0], p[1], p[2] });
      tcoords->SetTypedComponent(id, 0, st.x);
      tcoords->SetTypedComponent(id, 1, st.y);
    }
  });
}

template <typename TCoordsT>
void MapPoints(vtkDataSet* input, TCoordsT* tcoords, const txk::PlaneMapping& mapping)
{
  if (input->GetNumberOfPoints() == 0)
  {
    return; // an empty piece of a distributed run
  }
  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  vtkDataArray* points = pointSet && pointSet->GetPoints() ? pointSet->GetPoints()->GetData() : nullptr;
  MapPointArray worker;
  if (!points ||
    !vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>::Execute(
      points, worker, tcoords, mapping))
  {
    MapDataSetPoints(input, tcoords, mapping);
  }
}

// The TCoordsJacobian (constant for a plane) and ObjectCoordinates arrays the request asks for.
void AddOptionalArrays(vtkDataSet* input, vtkDataSet* output, const txk::PlaneMapping& mapping,
  const double o[3], const double i[3], const double j[3], vtkTxk::AxisMappingRequest request)
{
  // An orthonormal frame on the plane (i, normal x i, normal): object coordinates are not sheared
  // by skew axes. The plane was validated above, so i is not parallel to the normal.
  const glm::dvec3 axisI{ i[0], i[1], i[2] };
  const auto frame =
    txk::AxisFrame::Create({ o[0], o[1], o[2] }, glm::cross(axisI, glm::dvec3{ j[0], j[1], j[2] }), axisI);
  request.ObjectCoordinates = request.ObjectCoordinates && frame.has_value();
  const auto arrays = vtkTxk::MapAllPoints(
    input,
    [&](const glm::dvec3& p, bool, vtkTxk::PointTexture& t) {
      t.GradU = mapping.GradientS();
      t.GradV = mapping.GradientT();
      if (frame)
      {
        t.Local = frame->Local(p);
      }
    },
    request);
  if (arrays.Jacobian)
  {
    arrays.Jacobian->SetName(vtkTxk::JacobianArrayName);
    output->GetPointData()->AddArray(arrays.Jacobian);
  }
  if (arrays.ObjectCoordinates)
  {
    arrays.ObjectCoordinates->SetName(vtkTxk::ObjectCoordinatesArrayName);
    output->GetPointData()->AddArray(arrays.ObjectCoordinates);
  }
}
} // namespace

vtkTxkTextureMapToPlane::vtkTxkTextureMapToPlane()
  : Origin{ 0.0, 0.0, 0.0 }
  , AxisI{ 1.0, 0.0, 0.0 }
  , AxisJ{ 0.0, 1.0, 0.0 }
{
}

vtkTxkTextureMapToPlane::~vtkTxkTextureMapToPlane()
{
}

int vtkTxkTextureMapToPlane::MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  for (const char* name : { "SRange", "TRange" })
  {
    const double* r = name[0] == 'S' ? this->SRange : this->TRange;
    if (!std::isfinite(r[0]) || !std::isfinite(r[1]) || r[0] == r[1])
    {
      vtkErrorMacro("Invalid " << name << " (" << r[0] << ", " << r[1]
                               << "): the two values must be finite and different.");
      return 1;
    }
  }
  double o[3], i[3], j[3];
  if (!this->ChoosePlane(input, o, i, j))
  {
    return 1;
  }
  txk::PlaneFrameError frameError = txk::PlaneFrameError::None;
  if (!txk::PlaneMapping::Create({ o[0], o[1], o[2] }, { i[0], i[1], i[2] }, { j[0], j[1], j[2] },
        &frameError))
  {
    vtkErrorMacro("Invalid " << (this->PlaneMode == EXPLICIT ? "" : "automatic ") << "plane: "
                             << txk::Describe(frameError) << " (Origin " << o[0] << ' ' << o[1] << ' '
                             << o[2] << ", AxisI " << i[0] << ' ' << i[1] << ' ' << i[2] << ", AxisJ "
                             << j[0] << ' ' << j[1] << ' ' << j[2] << ").");
    return 1;
  }
  for (int c = 0; c < 3; ++c)
  {
    this->ComputedOrigin[c] = o[c];
    this->ComputedAxisI[c] = i[c];
    this->ComputedAxisJ[c] = j[c];
  }
  // The ranges fold into the frame: O' = O + s0·i + t0·j, i' = (s1 − s0)·i, j' = (t1 − t0)·j,
  // so that the mapping's s' is (s − s0)/(s1 − s0) and t' likewise.
  const double ds = this->SRange[1] - this->SRange[0], dt = this->TRange[1] - this->TRange[0];
  const double s0 = this->SRange[0], t0 = this->TRange[0];
  const auto mapping =
    txk::PlaneMapping::Create({ o[0] + s0 * i[0] + t0 * j[0], o[1] + s0 * i[1] + t0 * j[1],
                                o[2] + s0 * i[2] + t0 * j[2] },
      { ds * i[0], ds * i[1], ds * i[2] }, { dt * j[0], dt * j[1], dt * j[2] }, &frameError);
  if (!mapping)
  {
    vtkErrorMacro("SRange (" << this->SRange[0] << ", " << this->SRange[1] << ") and TRange ("
                             << this->TRange[0] << ", " << this->TRange[1]
                             << ") scale the plane beyond double precision: "
                             << txk::Describe(frameError) << '.');
    return 1;
  }

  output->ShallowCopy(input);
  vtkSmartPointer<vtkDataArray> tcoords;
  if (this->OutputPrecision == DOUBLE_PRECISION)
  {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetNumberOfComponents(2);
    array->SetNumberOfTuples(numPoints);
    MapPoints(input, array.Get(), *mapping);
    tcoords = array;
  }
  else
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetNumberOfComponents(2);
    array->SetNumberOfTuples(numPoints);
    MapPoints(input, array.Get(), *mapping);
    tcoords = array;
  }
  tcoords->SetName(this->GetTCoordsArrayNameOrDefault());
  vtkTxk::SetActiveTCoordsKeepingOthers(output->GetPointData(), tcoords);
  if (this->ComputeJacobian || this->ComputeObjectCoordinates)
  {
    vtkTxk::AxisMappingRequest request;
    request.DoublePrecision = this->OutputPrecision == DOUBLE_PRECISION;
    request.Jacobian = this->ComputeJacobian;
    request.ObjectCoordinates = this->ComputeObjectCoordinates;
    AddOptionalArrays(input, output, *mapping, o, i, j, request);
  }
  return 1;
}


bool vtkTxkTextureMapToPlane::ChoosePlane(
  vtkDataSet* input, double origin[3], double axisI[3], double axisJ[3])
{
  if (this->PlaneMode == LEAST_SQUARES)
  {
    const vtkTxk::AutomaticFrame fit = vtkTxk::ComputeAutomaticFrame(input,
      vtkTxk::CenterRule::AreaWeightedCentroid,
      vtkTxk::FrameScope::ForRequest(this->InputInformation, this->OutputInformation));
    if (!fit.Valid)
    {
      vtkErrorMacro("No least-squares plane fits the input: its points are coincident or colinear "
                    "(use PlaneMode EXPLICIT).");
      return false;
    }
    // The normal is the axis of least variance; i and j are the other two, larger extent first.
    int normal = 2;
    for (int k = 0; k < 2; ++k)
    {
      if (fit.Variance[k] < fit.Variance[normal])
      {
        normal = k;
      }
    }
    const int a = normal == 0 ? 1 : 0;
    const int b = normal == 2 ? 1 : 2;
    for (int c = 0; c < 3; ++c)
    {
      origin[c] = fit.Center[c] + fit.AxisRange[a][0] * fit.Axes[a][c] +
        fit.AxisRange[b][0] * fit.Axes[b][c];
      axisI[c] = fit.Extent[a] * fit.Axes[a][c];
      axisJ[c] = fit.Extent[b] * fit.Axes[b][c];
    }
    return true;
  }
  if (this->PlaneMode == BOUNDING_BOX)
  {
    double bounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
    vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
    if (input->GetNumberOfPoints() == 0)
    {
      // an empty piece of a distributed dataset: the other pieces' bounds follow
    }
    else if (pointSet && pointSet->GetPoints())
    {
      pointSet->GetPoints()->GetBounds(bounds); // every point, also those no cell uses
    }
    else
    {
      input->GetBounds(bounds);
    }
    // The whole dataset's box when this is one piece of several.
    vtkTxk::RankReduction::ForRequest(this->OutputInformation).MergeBounds(bounds);
    const double extent[3] = { bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] };
    int dropped = 0; // the smallest extent; on ties the later axis, so a cube gives the xy plane
    for (int k = 1; k < 3; ++k)
    {
      if (extent[k] <= extent[dropped])
      {
        dropped = k;
      }
    }
    const int a = (dropped + 1) % 3, b = (dropped + 2) % 3;
    if (!(extent[a] > 0.0) || !(extent[b] > 0.0))
    {
      vtkErrorMacro("The input's bounding box (" << extent[0] << " x " << extent[1] << " x "
                                                 << extent[2]
                                                 << ") is flat in two directions: it has no "
                                                    "dominant plane (use PlaneMode EXPLICIT).");
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      origin[c] = bounds[2 * c];
      axisI[c] = c == a ? extent[a] : 0.0;
      axisJ[c] = c == b ? extent[b] : 0.0;
    }
    return true;
  }
  for (int c = 0; c < 3; ++c)
  {
    origin[c] = this->Origin[c];
    axisI[c] = this->AxisI[c];
    axisJ[c] = this->AxisJ[c];
  }
  return true;
}

std::vector<std::string> vtkTxkTextureMapToPlane::GetComputedPointArrayNames() const
{
  return vtkTxk::ComputedArrayNames(
    this->GetTCoordsArrayNameOrDefault(), this->ComputeJacobian, this->ComputeObjectCoordinates);
}

void vtkTxkTextureMapToPlane::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: " << this->Origin[0] << ' ' << this->Origin[1] << ' ' << this->Origin[2] << '\n';
  os << indent << "AxisI: " << this->AxisI[0] << ' ' << this->AxisI[1] << ' ' << this->AxisI[2] << '\n';
  os << indent << "AxisJ: " << this->AxisJ[0] << ' ' << this->AxisJ[1] << ' ' << this->AxisJ[2] << '\n';
  static const char* const modeNames[] = { "EXPLICIT", "LEAST_SQUARES", "BOUNDING_BOX" };
  os << indent << "PlaneMode: " << modeNames[this->PlaneMode] << '\n';
  os << indent << "ComputeJacobian: " << this->ComputeJacobian << '\n';
  os << indent << "ComputeObjectCoordinates: " << this->ComputeObjectCoordinates << '\n';
  os << indent << "SRange: " << this->SRange[0] << ' ' << this->SRange[1] << '\n';
  os << indent << "TRange: " << this->TRange[0] << ' ' << this->TRange[1] << '\n';
  os << indent << "ComputedOrigin: " << this->ComputedOrigin[0] << ' ' << this->ComputedOrigin[1] << ' '
     << this->ComputedOrigin[2] << '\n';
  os << indent << "ComputedAxisI: " << this->ComputedAxisI[0] << ' ' << this->ComputedAxisI[1] << ' '
     << this->ComputedAxisI[2] << '\n';
  os << indent << "ComputedAxisJ: " << this->ComputedAxisJ[0] << ' ' << this->ComputedAxisJ[1] << ' '
     << this->ComputedAxisJ[2] << '\n';
}
