#include "vtkTxkTwoStageTextureMap.h"

#include "vtkTxkActiveTCoords.h"
#include "vtkTxkArrayChecks.h"
#include "vtkTxkAutomaticFrame.h"
#include "vtkTxkAxisMapping.h"
#include "vtkTxkPieceRequests.h"
#include "vtkTxkPointDuplicator.h"
#include "vtkTxkSMPParallelFor.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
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
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include "txk/ChartSplit.h"
#include "txk/IntermediateSurface.h"
#include "txk/MappingFrame.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkTxkTwoStageTextureMap);

namespace
{


const char* ShapeName(int shape)
{
  switch (shape)
  {
    case vtkTxkTwoStageTextureMap::PLANE:
      return "plane";
    case vtkTxkTwoStageTextureMap::CYLINDER:
      return "cylinder";
    case vtkTxkTwoStageTextureMap::SPHERE:
      return "sphere";
    default:
      return "box";
  }
}

// Where the intermediate surface sits, in the filter's own terms (see the class documentation).
struct Placement
{
  glm::dvec3 Center{ 0.0 };
  glm::dvec3 Axis{ 0.0, 0.0, 1.0 };
  glm::dvec3 Reference{ 1.0, 0.0, 0.0 };
  double Radius = 1.0;
  double Height = 1.0;
  glm::dvec3 Size{ 1.0 };

  std::string Describe() const
  {
    std::ostringstream s;
    s << "Center " << Center.x << ' ' << Center.y << ' ' << Center.z << ", Axis " << Axis.x << ' '
      << Axis.y << ' ' << Axis.z << ", ReferenceDirection " << Reference.x << ' ' << Reference.y
      << ' ' << Reference.z << ", Radius " << Radius << ", Height " << Height << ", Size " << Size.x
      << ' ' << Size.y << ' ' << Size.z;
    return s.str();
  }
};

bool IsPositiveFinite(double value)
{
  return value > 0.0 && std::isfinite(value);
}

std::optional<txk::IntermediateSurface> BuildSurface(int shape, const Placement& place,
  double onAxisTolerance, bool onAxisRelativeToOffset, std::string* error)
{
  txk::FrameError frameError = txk::FrameError::None;
  const auto frame = txk::AxisFrame::Create(place.Center, place.Axis, place.Reference, &frameError);
  if (!frame)
  {
    *error = txk::Describe(frameError);
    return std::nullopt;
  }
  switch (shape)
  {
    case vtkTxkTwoStageTextureMap::PLANE:
    {
      if (!IsPositiveFinite(place.Size.x) || !IsPositiveFinite(place.Size.y))
      {
        *error = "the plane's Size[0] and Size[1] must be positive and finite";
        return std::nullopt;
      }
      const glm::dvec3 i = place.Size.x * frame->E1;
      const glm::dvec3 j = place.Size.y * frame->E2;
      txk::PlaneFrameError planeError = txk::PlaneFrameError::None;
      const auto plane = txk::PlaneMapping::Create(place.Center - 0.5 * (i + j), i, j, &planeError);
      if (!plane)
      {
        *error = txk::Describe(planeError);
        return std::nullopt;
      }
      return txk::IntermediateSurface::FromPlane(*plane);
    }
    case vtkTxkTwoStageTextureMap::CYLINDER:
    {
      if (!IsPositiveFinite(place.Height))
      {
        *error = "the cylinder's Height must be positive and finite";
        return std::nullopt;
      }
      txk::CylinderFrame cylinderFrame{ place.Center - 0.5 * place.Height * frame->Axis, frame->Axis,
        frame->E1 };
      txk::CylinderCover cover;
      cover.Height = place.Height;
      auto cylinder = txk::CylinderMapping::Create(cylinderFrame, cover, &frameError);
      if (!cylinder)
      {
        *error = txk::Describe(frameError);
        return std::nullopt;
      }
      cylinder->SetOnAxisTolerance(onAxisTolerance);
      cylinder->SetOnAxisRelativeToOffset(onAxisRelativeToOffset);
      return txk::IntermediateSurface::FromCylinder(*cylinder, place.Radius, error);
    }
    case vtkTxkTwoStageTextureMap::SPHERE:
    {
      txk::SphereFrame sphereFrame{ place.Center, frame->Axis, frame->E1 };
      auto sphere = txk::SphereMapping::Create(sphereFrame, txk::SphereCover{}, &frameError);
      if (!sphere)
      {
        *error = txk::Describe(frameError);
        return std::nullopt;
      }
      sphere->SetOnAxisTolerance(onAxisTolerance);
      sphere->SetOnAxisRelativeToOffset(onAxisRelativeToOffset);
      return txk::IntermediateSurface::FromSphere(*sphere, place.Radius, error);
    }
    default:
    {
      txk::BoxFrame boxFrame{ place.Center, frame->E1, frame->E2, place.Size };
      const auto box = txk::BoxMapping::Create(boxFrame, error);
      if (!box)
      {
        return std::nullopt;
      }
      return txk::IntermediateSurface::FromBox(*box);
    }
  }
}

// |d|, also where its square would overflow or vanish (the input's size beyond 1e154 or below
// 1e-154): the same bits as glm::length elsewhere.
double LengthWithoutOverflow(const glm::dvec3& d)
{
  const double largest = std::max({ std::abs(d.x), std::abs(d.y), std::abs(d.z) });
  if (!(largest > 0x1p-450 && largest < 0x1p450))
  {
    return largest > 0.0 && std::isfinite(largest) ? largest * glm::length(d / largest) : largest;
  }
  return glm::length(d);
}

// Largest distance of the input's points from the line (or, with no axis, the point) through
// center; in parallel.
double FarthestDistance(vtkDataSet* input, const glm::dvec3& center, const glm::dvec3* axis,
  const vtkTxk::RankReduction& ranks)
{
  vtkSMPThreadLocal<double> local(0.0);
  vtkTxk::ForEachPoint(input, [&](vtkIdType, const glm::dvec3& p) {
    glm::dvec3 d = p - center;
    if (axis)
    {
      d -= glm::dot(d, *axis) * *axis;
    }
    double& farthest = local.Local();
    farthest = std::max(farthest, LengthWithoutOverflow(d));
  });
  double result = 0.0;
  for (double d : local)
  {
    result = std::max(result, d);
  }
  ranks.Max(&result, 1); // the farthest point of the whole dataset
  // A relative sliver more, so that the farthest points stay inside despite rounding and rays
  // cast outward from them still meet the surface.
  return result * (1.0 + 1e-9);
}

// The intermediate surface fitted around the input (see the class documentation).
Placement FitPlacement(
  vtkDataSet* input, const vtkTxk::AutomaticFrame& fit, int shape, const vtkTxk::RankReduction& ranks)
{
  std::array<glm::dvec3, 3> axes;
  std::array<double, 3> mid, extent;
  for (int k = 0; k < 3; ++k)
  {
    axes[k] = glm::normalize(vtkTxk::ToVec3(fit.Axes[k]));
    mid[k] = 0.5 * (fit.AxisRange[k][0] + fit.AxisRange[k][1]);
    extent[k] = fit.AxisRange[k][1] - fit.AxisRange[k][0];
  }
  // Flat inputs have a zero extent: keep the sizes valid with a sliver of the largest extent.
  const double minimum = std::max(1e-6 * extent[0], 1e-300);
  for (double& e : extent)
  {
    e = std::max(e, minimum);
  }
  const glm::dvec3 center = vtkTxk::ToVec3(fit.Center);
  Placement place;
  if (shape == vtkTxkTwoStageTextureMap::CYLINDER || shape == vtkTxkTwoStageTextureMap::SPHERE)
  {
    // The axis whose extent stands apart: the long axis of a tall shape, the normal of a flat one.
    const int axisIndex = (extent[0] - extent[1] >= extent[1] - extent[2]) ? 0 : 2;
    const int referenceIndex = axisIndex == 0 ? 1 : 0;
    place.Axis = axes[axisIndex];
    place.Reference = axes[referenceIndex];
    if (shape == vtkTxkTwoStageTextureMap::CYLINDER)
    {
      place.Center = center + mid[axisIndex] * place.Axis;
      place.Height = extent[axisIndex];
      place.Radius = FarthestDistance(input, center, &place.Axis, ranks);
    }
    else
    {
      place.Center = center;
      place.Radius = FarthestDistance(input, center, nullptr, ranks);
    }
    if (!(place.Radius > minimum))
    {
      place.Radius = extent[0]; // every point on the axis (or at the centre): any radius works
    }
    return place;
  }
  // Plane and box: X along the largest extent, Z (the plane's normal) along the smallest.
  place.Center = center + mid[0] * axes[0] + mid[1] * axes[1] + mid[2] * axes[2];
  place.Axis = axes[2];
  place.Reference = axes[0];
  place.Size = { extent[0], extent[1], extent[2] };
  return place;
}

// Gives every cell of the mesh one face of the box atlas (see the class documentation): a cell
// whose points project onto different faces takes the face of the mean of its projected points;
// its points from other faces get a copy with their coordinates in that face's chart
// (txk::SplitCharts does the topology). planar[id]: the point reached the box along the box's
// normal (INTERMEDIATE_NORMAL, or a ray that missed), so its copy is the orthogonal projection onto
// the face's plane; otherwise the ray's surface point is unfolded into that plane.
bool SplitBoxFaces(vtkPointSet* mesh, const txk::BoxMapping& box,
  const std::vector<std::uint8_t>& faceOfPoint, const std::vector<glm::dvec3>& surfacePoint,
  const std::vector<unsigned char>& planar, std::string* error)
{
  static_assert(std::is_same_v<vtkIdType, txk::SeamIndex>, "the kernel reads VTK ids directly");
  vtkTxk::DuplicableCells cells;
  if (!vtkTxk::GatherDuplicableCells(mesh, cells, error))
  {
    return false;
  }
  txk::ChartMesh chartMesh;
  chartMesh.NumberOfPoints = mesh->GetNumberOfPoints();
  chartMesh.ChartOfPoint = faceOfPoint.data();
  chartMesh.Offsets = cells.Offsets.data();
  chartMesh.NumberOfCells = cells.NumberOfCells();
  chartMesh.Connectivity = cells.Connectivity.data();
  chartMesh.KeepCell = cells.KeepCell.empty() ? nullptr : cells.KeepCell.data();
  txk::ChartSplitOptions options;
  options.NumberOfCharts = 6;
  // The face of the cell's centre on the box, not a vote of its points: a cube's face whose
  // corners all lie on edges (and so count for the neighbouring faces) still gets its own tile.
  options.ChooseChart = [&](txk::SeamIndex cell) {
    glm::dvec3 sum(0.0);
    for (vtkIdType k = cells.Offsets[cell]; k < cells.Offsets[cell + 1]; ++k)
    {
      sum += surfacePoint[cells.Connectivity[k]];
    }
    const auto count = static_cast<double>(cells.Offsets[cell + 1] - cells.Offsets[cell]);
    return static_cast<std::uint8_t>(box.FaceOf(sum / count));
  };
  options.Parallel = vtkTxk::SMPParallelFor();
  txk::ChartSplitFailure failure;
  const auto split = txk::SplitCharts(chartMesh, options, &failure);
  if (!split)
  {
    *error = "cannot give the cells one box face each: " + txk::Describe(failure);
    return false;
  }
  const auto numCopies = static_cast<vtkIdType>(split->SourcePoints.size());
  if (numCopies == 0)
  {
    return true; // every cell lies on one face: the mesh stays as it is
  }
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  vtkTxk::AppendPointCopies(mesh, split->SourcePoints);
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  vtkSMPTools::For(0, numCopies, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType copy = begin; copy < end; ++copy)
    {
      const vtkIdType source = split->SourcePoints[copy];
      const auto face = static_cast<txk::BoxFace>(split->CopyChart[copy]);
      glm::dvec2 uv;
      if (planar[source])
      {
        double p[3];
        mesh->GetPoints()->GetPoint(source, p);
        uv = box.MapUnclamped(vtkTxk::ToVec3(p), face);
      }
      else
      {
        uv = box.MapUnfolded(
          surfacePoint[source], static_cast<txk::BoxFace>(faceOfPoint[source]), face);
      }
      tcoords->SetComponent(numPoints + copy, 0, uv.x);
      tcoords->SetComponent(numPoints + copy, 1, uv.y);
    }
  });
  vtkTxk::ReplaceCells(mesh, cells, split->Connectivity);
  return true;
}

} // namespace

vtkTxkTwoStageTextureMap::vtkTxkTwoStageTextureMap()
  : Center{ 0.0, 0.0, 0.0 }
  , Axis{ 0.0, 0.0, 1.0 }
  , ReferenceDirection{ 1.0, 0.0, 0.0 }
  , Size{ 1.0, 1.0, 1.0 }
  , ViewPoint{ 0.0, 0.0, 10.0 }
{
}

vtkTxkTwoStageTextureMap::~vtkTxkTwoStageTextureMap()
{
}

int vtkTxkTwoStageTextureMap::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->Projection == OBJECT_NORMAL || this->Projection == REFLECTED_RAY)
  {
    // Normals computed on a piece boundary need the next piece's cells too.
    vtkTxk::RequestNeighbourGhostLevel(
      inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  }
  return 1;
}

int vtkTxkTwoStageTextureMap::MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (this->Projection == REFLECTED_RAY &&
    !(std::isfinite(this->ViewPoint[0]) && std::isfinite(this->ViewPoint[1]) &&
      std::isfinite(this->ViewPoint[2])))
  {
    vtkErrorMacro("The ViewPoint has a NaN or infinite component.");
    return 1;
  }

  // The object's centre, and the intermediate surface's placement. First, before any check of
  // this piece's own data: in a distributed run the fit is a reduction every rank must join.
  const vtkTxk::FrameScope scope =
    vtkTxk::FrameScope::ForRequest(this->InputInformation, this->OutputInformation);
  Placement place;
  place.Center = vtkTxk::ToVec3(this->Center);
  place.Axis = vtkTxk::ToVec3(this->Axis);
  place.Reference = vtkTxk::ToVec3(this->ReferenceDirection);
  place.Radius = this->Radius;
  place.Height = this->Height;
  place.Size = vtkTxk::ToVec3(this->Size);
  glm::dvec3 centroid(0.0);
  if (this->AutomaticPlacement || this->Projection == CENTROID_RAY)
  {
    const vtkTxk::AutomaticFrame fit = vtkTxk::ComputeAutomaticFrame(input,
      this->CentroidMode == BOUNDING_BOX ? vtkTxk::CenterRule::BoundingBox
                                         : vtkTxk::CenterRule::AreaWeightedCentroid,
      scope);
    if (this->AutomaticPlacement && !fit.Valid)
    {
      vtkErrorMacro("No automatic placement fits the input (its points are coincident or "
                    "colinear): set AutomaticPlacement off and place the "
                    << ShapeName(this->IntermediateSurface) << " by hand.");
      return 1;
    }
    centroid = vtkTxk::ToVec3(fit.Center); // also meaningful for colinear points
    if (this->AutomaticPlacement)
    {
      place = FitPlacement(input, fit, this->IntermediateSurface, scope.Ranks);
    }
  }
  if (numPoints == 0)
  {
    // An empty piece of a distributed run: it joined the reductions; nothing to map.
    output->ShallowCopy(input);
    vtkSmartPointer<vtkDataArray> empty;
    if (this->OutputPrecision == DOUBLE_PRECISION)
    {
      empty = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else
    {
      empty = vtkSmartPointer<vtkFloatArray>::New();
    }
    empty->SetNumberOfComponents(2);
    empty->SetName(this->GetTCoordsArrayNameOrDefault());
    vtkTxk::SetActiveTCoordsKeepingOthers(output->GetPointData(), empty);
    return 1;
  }

  // Normals, for the projections that cast along or reflect about them.
  const bool needNormals = this->Projection == OBJECT_NORMAL || this->Projection == REFLECTED_RAY;
  vtkSmartPointer<vtkDataArray> normals = input->GetPointData()->GetNormals();
  bool normalsComputed = false;
  if (needNormals && !normals)
  {
    vtkPolyData* polyData = vtkPolyData::SafeDownCast(input);
    if (!polyData)
    {
      vtkErrorMacro("Projection " << (this->Projection == OBJECT_NORMAL ? "OBJECT_NORMAL" : "REFLECTED_RAY")
                                  << " needs point normals, and this " << input->GetClassName()
                                  << " has none: add them (e.g. with a normals filter) or use "
                                     "INTERMEDIATE_NORMAL or CENTROID_RAY.");
      return 1;
    }
    if (vtkTxk::MissesNeighbourGhostLevel(input, this->OutputInformation))
    {
      vtkWarningMacro("The input brought no ghost cells: normals on this piece's boundary see "
                      "only this piece (add a Ghost Cells Generator upstream).");
    }
    // The points with the polygons and strips of three or more points: VTK 9.2's
    // vtkPolyDataNormals crashes (in its orientation traversal) on polygons of one or two.
    vtkNew<vtkPolyData> copy;
    // vtkPolyDataNormals squares cross products of edges, which overflow or vanish for meshes
    // beyond about 1e77 or below 1e-77 (every normal then comes out zero): normals do not depend
    // on the size, so such meshes have theirs computed on points scaled by a power of two.
    double bounds[6];
    polyData->GetPoints()->GetBounds(bounds);
    const int exponent = vtkTxk::NormalizingExponent(bounds);
    copy->SetPoints(exponent != 0 ? vtkTxk::ScaledPoints(polyData->GetPoints(), exponent).Get()
                                  : polyData->GetPoints());
    auto surfaceCells = [](vtkCellArray* cells) {
      vtkNew<vtkCellArray> kept;
      vtkSmartPointer<vtkCellArrayIterator> cell = vtk::TakeSmartPointer(cells->NewIterator());
      for (cell->GoToFirstCell(); !cell->IsDoneWithTraversal(); cell->GoToNextCell())
      {
        vtkIdType size = 0;
        const vtkIdType* ids = nullptr;
        cell->GetCurrentCell(size, ids);
        if (size >= 3)
        {
          kept->InsertNextCell(size, ids);
        }
      }
      return vtkSmartPointer<vtkCellArray>(kept);
    };
    copy->SetPolys(surfaceCells(polyData->GetPolys()));
    copy->SetStrips(surfaceCells(polyData->GetStrips()));
    vtkNew<vtkPolyDataNormals> normalsFilter;
    normalsFilter->SetInputData(copy);
    normalsFilter->SplittingOff(); // keep every point as it is: the output shares the input's points
    normalsFilter->ComputePointNormalsOn();
    normalsFilter->ComputeCellNormalsOff();
    normalsFilter->Update();
    normals = normalsFilter->GetOutput()->GetPointData()->GetNormals();
    if (!normals || normals->GetNumberOfTuples() != numPoints)
    {
      vtkErrorMacro("Projection " << (this->Projection == OBJECT_NORMAL ? "OBJECT_NORMAL" : "REFLECTED_RAY")
                                  << " needs point normals, and none can be computed for this "
                                     "polydata (it has no polygons).");
      return 1;
    }
    normalsComputed = true;
  }
  if (needNormals)
  {
    if (normals->GetNumberOfComponents() != 3 || normals->GetNumberOfTuples() != numPoints)
    {
      vtkErrorMacro("The point normals must have 3 components and one tuple per point.");
      return 1;
    }
    const vtkIdType bad = vtkTxk::FindFirstNonFiniteTuple(normals);
    if (bad >= 0)
    {
      vtkErrorMacro("Normal " << bad << " is not finite: no texture coordinates are computed.");
      return 1;
    }
  }

  std::string error;
  const double onAxisTolerance = vtkTxk::OnAxisToleranceFor(input);
  auto surface = BuildSurface(this->IntermediateSurface, place, onAxisTolerance, false, &error);
  if (!surface)
  {
    vtkErrorMacro("Invalid intermediate " << ShapeName(this->IntermediateSurface) << ": " << error
                                          << " (" << place.Describe() << ").");
    return 1;
  }

  // Both stages at every point.
  vtkSmartPointer<vtkDataArray> tcoords;
  if (this->OutputPrecision == DOUBLE_PRECISION)
  {
    tcoords = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    tcoords = vtkSmartPointer<vtkFloatArray>::New();
  }
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(numPoints);
  vtkNew<vtkUnsignedCharArray> missed;
  missed->SetName("TwoStageMiss");
  missed->SetNumberOfComponents(1);
  missed->SetNumberOfTuples(numPoints);
  unsigned char* miss = missed->GetPointer(0);
  // The box split needs each point's face and surface point.
  const bool splitBox = this->IntermediateSurface == BOX && this->SeamMode == SPLIT_SEAM &&
    vtkTxk::CanSplitSeams(input);
  std::vector<std::uint8_t> faceOfPoint(splitBox ? static_cast<std::size_t>(numPoints) : 0);
  std::vector<glm::dvec3> surfacePoint(faceOfPoint.size());
  std::vector<unsigned char> planar(faceOfPoint.size());
  // Where theta is undefined at the hit (the cylinder's axis, the sphere's poles): the pole points
  // that SPLIT_POLES splits, as the direct cylinder and sphere maps split theirs.
  std::vector<unsigned char> onAxis(static_cast<std::size_t>(numPoints), 0);
  const bool closestPoints = this->Projection == INTERMEDIATE_NORMAL;
  auto fill = [&](auto* uv) {
    const txk::TwoStageProjector projector(*surface,
      static_cast<txk::TwoStageProjection>(this->Projection), centroid, vtkTxk::ToVec3(this->ViewPoint));
    vtkDataArray* n = needNormals ? normals.Get() : nullptr;
    vtkTxk::ForEachPoint(input, [&](vtkIdType id, const glm::dvec3& p) {
      double normal[3] = { 0.0, 0.0, 0.0 };
      if (n)
      {
        n->GetTuple(id, normal);
      }
      const txk::ProjectedPoint r = projector.Project(p, vtkTxk::ToVec3(normal));
      using ValueT = std::remove_pointer_t<decltype(uv)>;
      uv[2 * id] = static_cast<ValueT>(r.UV.x);
      uv[2 * id + 1] = static_cast<ValueT>(r.UV.y);
      miss[id] = r.Missed ? 1 : 0;
      // (The cylinder's closest point, also where a ray missed, turns p about the axis: p on it
      // has no direction.)
      const auto& cylinder = surface->Cylinder();
      onAxis[id] = r.Pole ||
          (cylinder &&
            (cylinder->IsOnAxis(r.Hit.Point) ||
              ((closestPoints || r.Missed) && cylinder->IsOnAxis(p))))
        ? 1
        : 0;
      if (splitBox)
      {
        faceOfPoint[id] = static_cast<std::uint8_t>(r.Hit.Face);
        surfacePoint[id] = r.Hit.Point;
        planar[id] = (r.Missed || this->Projection == INTERMEDIATE_NORMAL) ? 1 : 0;
      }
    });
  };
  auto fillAll = [&]() {
    if (auto* d = vtkDoubleArray::SafeDownCast(tcoords))
    {
      fill(d->GetPointer(0));
    }
    else
    {
      fill(vtkFloatArray::SafeDownCast(tcoords)->GetPointer(0));
    }
    return static_cast<vtkIdType>(std::count(onAxis.begin(), onAxis.end(), 1));
  };
  // As in the cylinder and sphere maps (vtkTxk::MapAboutAxis): where the tolerance for the
  // input's point storage is too coarse for the mesh (over a tenth of the points, at as many
  // positions, on the axis), the hits are mapped again with the test relative to their offset
  // from the surface's origin. Decided piece by piece, not collectively: empty pieces and pieces
  // with bad normals have returned already.
  const vtkIdType first = fillAll();
  if (vtkTxk::OnAxisTestTooCoarse(input, onAxis))
  {
    surface = BuildSurface(this->IntermediateSurface, place, txk::AxisFrame::DefaultOnAxisTolerance,
      true, &error);
    const vtkIdType second = fillAll();
    if (second < first)
    {
      vtkWarningMacro(<< vtkTxk::AxisPrecisionWarning(input, onAxisTolerance, first, numPoints, second));
    }
  }
  vtkTxk::AxisMappingArrays arrays;
  arrays.TCoords = tcoords;
  arrays.IsPole = std::move(onAxis);

  // Extra point arrays go on a shallow copy first, so that seam copies carry them too.
  vtkSmartPointer<vtkDataSet> withArrays = vtkSmartPointer<vtkDataSet>::Take(input->NewInstance());
  withArrays->ShallowCopy(input);
  withArrays->GetPointData()->AddArray(missed);
  if (normalsComputed)
  {
    normals->SetName("Normals");
    withArrays->GetPointData()->SetNormals(normals);
  }
  const bool periodic = this->IntermediateSurface == CYLINDER || this->IntermediateSurface == SPHERE;
  if (!vtkTxk::AttachAndSplit(withArrays, output, arrays, this->GetTCoordsArrayNameOrDefault(),
        surface->UPeriod(), periodic && this->SeamMode == SPLIT_SEAM,
        this->PoleMode == SPLIT_POLES, &error))
  {
    output->Initialize();
    vtkErrorMacro("Splitting the texture seam failed: " << error);
    return 1;
  }
  if (splitBox &&
    !SplitBoxFaces(vtkPointSet::SafeDownCast(output), *surface->Box(), faceOfPoint, surfacePoint,
      planar, &error))
  {
    output->Initialize();
    vtkErrorMacro("Splitting the box faces failed: " << error);
    return 1;
  }
  if (needNormals)
  {
    vtkTxk::RemoveNeighbourGhostLevel(output, this->OutputInformation);
  }
  return 1;
}

void vtkTxkTwoStageTextureMap::PrintSelf(ostream& os, vtkIndent indent)
{
  static const char* const projections[] = { "OBJECT_NORMAL", "INTERMEDIATE_NORMAL", "CENTROID_RAY",
    "REFLECTED_RAY" };
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IntermediateSurface: " << ShapeName(this->IntermediateSurface) << '\n';
  os << indent << "Projection: " << projections[this->Projection] << '\n';
  os << indent << "Center: " << this->Center[0] << ' ' << this->Center[1] << ' ' << this->Center[2]
     << '\n';
  os << indent << "Axis: " << this->Axis[0] << ' ' << this->Axis[1] << ' ' << this->Axis[2] << '\n';
  os << indent << "ReferenceDirection: " << this->ReferenceDirection[0] << ' '
     << this->ReferenceDirection[1] << ' ' << this->ReferenceDirection[2] << '\n';
  os << indent << "Radius: " << this->Radius << '\n';
  os << indent << "Height: " << this->Height << '\n';
  os << indent << "Size: " << this->Size[0] << ' ' << this->Size[1] << ' ' << this->Size[2] << '\n';
  os << indent << "AutomaticPlacement: " << (this->AutomaticPlacement ? "on" : "off") << '\n';
  os << indent << "CentroidMode: "
     << (this->CentroidMode == BOUNDING_BOX ? "BOUNDING_BOX" : "AREA_WEIGHTED_CENTROID") << '\n';
  os << indent << "ViewPoint: " << this->ViewPoint[0] << ' ' << this->ViewPoint[1] << ' '
     << this->ViewPoint[2] << '\n';
}
