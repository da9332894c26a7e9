// Private pieces shared by the filters whose mapping turns about an axis (cylinder, sphere):
// evaluating a kernel mapping at every point into the output arrays, and the seam/pole step.
#ifndef vtkTxkAxisMapping_h
#define vtkTxkAxisMapping_h

#include "vtkTxkLargeArray.h"
#include "vtkTxkRankReduction.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include "txk/CylinderMapping.h"
#include "txk/SphereMapping.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace vtkTxk
{

/// Angles are degrees in the VTK and ParaView properties, radians in the kernel.
constexpr double DegreesToRadians = 3.1415926535897932384626433832795 / 180.0;

/// An angle that only matters modulo a turn (Theta0), in radians: reduced in degrees first, where
/// std::fmod is exact, so whole turns added to it change nothing (converted first, 360° · 1e12
/// turns moved u by 1.6e-4). Not for Phi0: v is linear in it.
inline double PeriodicDegreesToRadians(double degrees)
{
  return std::fmod(degrees, 360.0) * DegreesToRadians;
}

/// A VTK double[3] property as a kernel vector.
inline glm::dvec3 ToVec3(const double v[3])
{
  return { v[0], v[1], v[2] };
}

/// What a mapping gives at one point.
struct PointTexture
{
  glm::dvec2 UV{ 0.0 };
  glm::dvec3 GradU{ 0.0 }, GradV{ 0.0 }; // only filled when gradients are asked for
  glm::dvec3 Local{ 0.0 };               // position in the mapping's frame
  bool Pole = false;                     // theta is undefined here
};

/// Which optional arrays to produce, and how to store them.
struct AxisMappingRequest
{
  bool DoublePrecision = false;
  bool Jacobian = false;          // 6 components: du/dx du/dy du/dz dv/dx dv/dy dv/dz
  bool ObjectCoordinates = false; // 3 components: PointTexture::Local
};

/// Names of AxisMappingRequest's optional point arrays in the output.
inline constexpr const char* JacobianArrayName = "TCoordsJacobian";
inline constexpr const char* ObjectCoordinatesArrayName = "ObjectCoordinates";

/// The point arrays a map with these optional arrays writes (what its
/// vtkTxkTextureMapFilter::GetComputedPointArrayNames returns).
std::vector<std::string> ComputedArrayNames(
  const char* tcoordsName, bool jacobian, bool objectCoordinates);

/// The arrays produced (optional ones are null when not requested) and one pole flag per point.
struct AxisMappingArrays
{
  vtkSmartPointer<vtkDataArray> TCoords, Jacobian, ObjectCoordinates;
  std::vector<unsigned char> IsPole;
};

/// Calls fn(id, p) for every point of input, in parallel. Explicit points are read through a
/// typed range; implicit ones (vtkImageData, vtkRectilinearGrid) through GetPoint.
template <typename Fn>
void ForEachPoint(vtkDataSet* input, const Fn& fn)
{
  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  vtkDataArray* points =
    pointSet && pointSet->GetPoints() ? pointSet->GetPoints()->GetData() : nullptr;
  auto typed = [&fn](auto* array) {
    vtkSMPTools::For(0, array->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
      vtkIdType id = begin;
      for (const auto p : vtk::DataArrayTupleRange<3>(array, begin, end))
      {
        fn(id++, glm::dvec3(p[0], p[1], p[2]));
      }
    });
  };
  if (points && vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>::Execute(points, typed))
  {
    return;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    return;
  }
  double first[3];
  input->GetPoint(0, first); // implicit grids build their point cache lazily: not inside threads
  vtkSMPTools::For(0, input->GetNumberOfPoints(), [&](vtkIdType begin, vtkIdType end) {
    double p[3];
    for (vtkIdType id = begin; id < end; ++id)
    {
      input->GetPoint(id, p);
      fn(id, glm::dvec3(p[0], p[1], p[2]));
    }
  });
}

namespace detail
{
// The output arrays of one MapAllPoints call (optional ones null), written point by point.
template <typename ValueT>
struct PointTextureStore
{
  ValueT* TCoords = nullptr;
  ValueT* Jacobian = nullptr;
  ValueT* Object = nullptr;
  unsigned char* Pole = nullptr;

  void operator()(vtkIdType id, const PointTexture& t) const
  {
    ValueT* uv = this->TCoords + 2 * id;
    uv[0] = static_cast<ValueT>(t.UV.x);
    uv[1] = static_cast<ValueT>(t.UV.y);
    if (this->Jacobian)
    {
      ValueT* row = this->Jacobian + 6 * id;
      for (int k = 0; k < 3; ++k)
      {
        row[k] = static_cast<ValueT>(t.GradU[k]);
        row[3 + k] = static_cast<ValueT>(t.GradV[k]);
      }
    }
    if (this->Object)
    {
      ValueT* local = this->Object + 3 * id;
      for (int k = 0; k < 3; ++k)
      {
        local[k] = static_cast<ValueT>(t.Local[k]);
      }
    }
    // Last: a byte store may alias anything, so the compiler reloads what follows it.
    this->Pole[id] = t.Pole ? 1 : 0;
  }
};

template <typename ValueT, typename Evaluate>
void FillArrays(vtkDataSet* input, const Evaluate& evaluate, const AxisMappingRequest& request,
  AxisMappingArrays& result)
{
  const vtkIdType n = input->GetNumberOfPoints();
  auto make = [n](int components) {
    // vtkFloatArray / vtkDoubleArray rather than the bare template: what VTK and ParaView expect.
    using ArrayT = std::conditional_t<std::is_same_v<ValueT, float>, vtkFloatArray, vtkDoubleArray>;
    auto array = vtkSmartPointer<ArrayT>::New();
    array->SetNumberOfComponents(components);
    AllocateLargeArray(array, n); // every value is written below
    return array;
  };
  auto tcoords = make(2);
  auto jacobian = request.Jacobian ? make(6) : nullptr;
  auto object = request.ObjectCoordinates ? make(3) : nullptr;
  // Every entry is written below: no need to clear the flags first.
  result.IsPole.resize(static_cast<std::size_t>(n));
  PointTextureStore<ValueT> store;
  store.TCoords = tcoords->GetPointer(0);
  store.Jacobian = jacobian ? jacobian->GetPointer(0) : nullptr;
  store.Object = object ? object->GetPointer(0) : nullptr;
  store.Pole = result.IsPole.data();
  const bool gradients = request.Jacobian;
  ForEachPoint(input, [&evaluate, store, gradients](vtkIdType id, const glm::dvec3& p) {
    PointTexture t;
    evaluate(p, gradients, t);
    store(id, t);
  });
  result.TCoords = tcoords;
  result.Jacobian = jacobian;
  result.ObjectCoordinates = object;
}
} // namespace detail

/// Evaluates evaluate(const glm::dvec3& p, bool wantGradients, PointTexture& out) at every point.
template <typename Evaluate>
AxisMappingArrays MapAllPoints(
  vtkDataSet* input, const Evaluate& evaluate, const AxisMappingRequest& request)
{
  AxisMappingArrays result;
  if (request.DoublePrecision)
  {
    detail::FillArrays<double>(input, evaluate, request, result);
  }
  else
  {
    detail::FillArrays<float>(input, evaluate, request, result);
  }
  return result;
}

/// The same for a cylinder or sphere mapping, through its combined per-point Evaluate (uv,
/// gradients, local coordinates and pole flag from one computation of the frame coordinates).
/// Prefer these to a lambda calling Map, Local and IsOnAxis separately.
AxisMappingArrays MapAllPoints(
  vtkDataSet* input, const txk::CylinderMapping& mapping, const AxisMappingRequest& request);
AxisMappingArrays MapAllPoints(
  vtkDataSet* input, const txk::SphereMapping& mapping, const AxisMappingRequest& request);

/// Relative tolerance for "on the axis" that suits how the input stores its points: a few
/// roundings of float for float points, of double otherwise.
double OnAxisToleranceFor(vtkDataSet* input);

/// MapAllPoints with the axis test of OnAxisToleranceFor. Where that test is too coarse for the
/// mesh (OnAxisTestTooCoarse, on any rank) the points are mapped again with the test relative to
/// each point's offset from the mapping's origin (AxisFrame::OnAxisRelativeToOffset), and
/// *warning says so. Collective in a distributed scope.
AxisMappingArrays MapAboutAxis(vtkDataSet* input, txk::CylinderMapping mapping,
  const AxisMappingRequest& request, const RankReduction& ranks, std::string* warning);
AxisMappingArrays MapAboutAxis(vtkDataSet* input, txk::SphereMapping mapping,
  const AxisMappingRequest& request, const RankReduction& ranks, std::string* warning);

/// Whether onAxis of the points on the axis is more than a mapping of a real shape has (over a
/// tenth, and over 8).
bool TooManyOnAxis(vtkIdType onAxis, vtkIdType points);

/// Whether the points flagged in onAxis (one flag per point of input) are too many (TooManyOnAxis)
/// at as many different positions: the sign that the tolerance for the point storage is too
/// coarse for the mesh (a float mesh 10 m across at UTM coordinates, all within the rounding of
/// the axis). Points of a real shape on its axis sit at a few positions, however many copies of
/// them there are (the split poles of a mesh mapped before, the ends of a surface of revolution's
/// profile).
bool OnAxisTestTooCoarse(vtkDataSet* input, const std::vector<unsigned char>& onAxis);

/// MapAboutAxis's warning: first of points were on the axis with the relative tolerance for the
/// input's storage, second with the test relative to the offset.
std::string AxisPrecisionWarning(
  vtkDataSet* input, double tolerance, vtkIdType first, vtkIdType points, vtkIdType second);

/// Shallow-copies input into output, attaches the arrays, and when splitSeams is set and output is
/// a vtkPolyData or vtkUnstructuredGrid, splits seams (and poles with splitPoles): the split builds
/// the output's points, point data and cells once, with the copies appended, and never writes
/// into anything the input owns. Texture coordinates that are not finite (they overflowed their
/// storage) are attached unsplit, for the caller's overflow check. Returns false with the reason
/// in *error when splitting fails; output is then left for the caller to empty.
bool AttachAndSplit(vtkDataSet* input, vtkDataSet* output, const AxisMappingArrays& arrays,
  const char* tcoordsName, double uPeriod, bool splitSeams, bool splitPoles, std::string* error);

/// Whether AttachAndSplit can split seams on this kind of dataset.
bool CanSplitSeams(vtkDataSet* data);

} // namespace vtkTxk

#endif
