#include "vtkTxkTextureAtlas.h"

#include "vtkTxkActiveTCoords.h"
#include "vtkTxkArrayChecks.h"
#include "vtkTxkPointDuplicator.h"
#include "vtkTxkRankReduction.h"
#include "vtkTxkSMPParallelFor.h"
#include "vtkTxkSurfaceTriangles.h"

#include "txk/Atlas.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVariant.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkTxkTextureAtlas);

namespace
{

template <typename T>
void AddFieldValue(vtkFieldData* field, const char* name, T value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(static_cast<double>(value));
  field->AddArray(array);
}

vtkSmartPointer<vtkFloatArray> NewFloatArray(const char* name, vtkIdType size)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(size);
  return array;
}

// The rank that owns each cell of the gathered surface (distributed runs only).
constexpr const char* OwnerArrayName = "vtkTxkAtlasOwnerRank";
// The rank each point of the gathered surface came from (removed once the pieces are joined).
constexpr const char* PointRankArrayName = "vtkTxkAtlasPointRank";

// The polygons and strips of a polydata (no verts or lines), all its points, their point data and
// the polygons' and strips' cell data.
vtkSmartPointer<vtkPolyData> SurfaceCells(vtkPolyData* input)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  surface->SetStrips(input->GetStrips());
  surface->GetPointData()->PassData(input->GetPointData());
  // Cell data of polys and strips only: skip the verts' and lines' tuples.
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType count = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    ids->SetId(i, first + i);
  }
  vtkNew<vtkCellData> cellData;
  cellData->ShallowCopy(input->GetCellData());
  vtkTxk::ExtendAttributes(cellData, 0, ids);
  surface->GetCellData()->ShallowCopy(cellData);
  return surface;
}

// The copies of one point that the pieces hold, joined again: the k-th point at a position on one
// rank becomes the same point as the k-th point at that position on every other rank (exact
// coordinates; the first copy's point data), cells renumbered. Coincident points within one piece
// stay apart, as in a serial run (an input split at its seams keeps its seams).
vtkSmartPointer<vtkPolyData> JoinPieceBoundaries(vtkPolyData* mesh)
{
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  auto* rankOf = vtkIntArray::SafeDownCast(mesh->GetPointData()->GetArray(PointRankArrayName));
  using Copy = std::pair<std::array<double, 3>, vtkIdType>; // position, k-th on its rank
  std::map<Copy, vtkIdType> slot;
  std::map<std::pair<std::array<double, 3>, int>, vtkIdType> copiesOnRank;
  std::vector<vtkIdType> merged(static_cast<std::size_t>(numPoints));
  vtkNew<vtkIdList> kept;
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    std::array<double, 3> x;
    mesh->GetPoint(p, x.data());
    const int rank = rankOf ? rankOf->GetValue(p) : 0;
    const vtkIdType k = copiesOnRank[{ x, rank }]++;
    const auto found = slot.emplace(Copy{ x, k }, kept->GetNumberOfIds());
    if (found.second)
    {
      kept->InsertNextId(p);
    }
    merged[p] = found.first->second;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(mesh->GetPoints()->GetDataType());
  points->SetNumberOfPoints(kept->GetNumberOfIds());
  for (vtkIdType k = 0; k < kept->GetNumberOfIds(); ++k)
  {
    points->SetPoint(k, mesh->GetPoint(kept->GetId(k)));
  }
  result->SetPoints(points);
  result->GetPointData()->ShallowCopy(mesh->GetPointData());
  result->GetPointData()->RemoveArray(PointRankArrayName);
  vtkTxk::ExtendAttributes(result->GetPointData(), 0, kept);
  auto renumber = [&merged](vtkCellArray* cells) {
    auto copy = vtkSmartPointer<vtkCellArray>::New();
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    std::vector<vtkIdType> ids;
    for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    {
      ids.assign(pts, pts + npts);
      for (vtkIdType& id : ids)
      {
        id = merged[id];
      }
      copy->InsertNextCell(npts, ids.data());
    }
    return copy;
  };
  result->SetPolys(renumber(mesh->GetPolys()));
  result->SetStrips(renumber(mesh->GetStrips()));
  result->GetCellData()->ShallowCopy(mesh->GetCellData()); // polys then strips, as in mesh
  return result;
}

// Distributed: every rank's polygons and strips (ghost cells dropped, so that each cell comes
// once; tagged with their rank), appended in rank order, coincident points merged: the same
// surface, to the bit, on every rank. Collective.
vtkSmartPointer<vtkPolyData> GatherSurface(vtkPolyData* input, const vtkTxk::RankReduction& ranks)
{
  vtkSmartPointer<vtkPolyData> piece = input && input->GetNumberOfPoints() > 0
    ? SurfaceCells(input)
    : vtkSmartPointer<vtkPolyData>::New();
  if (piece->GetCellGhostArray())
  {
    piece->RemoveGhostCells();
    piece->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  }
  piece->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  vtkNew<vtkIntArray> owner;
  owner->SetName(OwnerArrayName);
  owner->SetNumberOfValues(piece->GetNumberOfCells());
  owner->FillValue(ranks.LocalRank());
  piece->GetCellData()->AddArray(owner);
  vtkNew<vtkIntArray> pointRank;
  pointRank->SetName(PointRankArrayName);
  pointRank->SetNumberOfValues(piece->GetNumberOfPoints());
  pointRank->FillValue(ranks.LocalRank());
  piece->GetPointData()->AddArray(pointRank);

  vtkNew<vtkAppendPolyData> append;
  for (const auto& object : ranks.GatherAllData(piece))
  {
    auto* other = vtkPolyData::SafeDownCast(object);
    if (other && other->GetNumberOfCells() > 0)
    {
      append->AddInputData(other); // empty pieces would drop every array from the append
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  append->Update();
  return JoinPieceBoundaries(append->GetOutput());
}

// Keeps the cells this rank owns (and the points they use) and drops the owner array.
void KeepOwnCells(vtkPolyData* output, int rank)
{
  auto* owner = vtkIntArray::SafeDownCast(output->GetCellData()->GetArray(OwnerArrayName));
  if (!owner)
  {
    return;
  }
  vtkNew<vtkUnsignedCharArray> others;
  others->SetName(vtkDataSetAttributes::GhostArrayName());
  others->SetNumberOfValues(owner->GetNumberOfValues());
  for (vtkIdType c = 0; c < owner->GetNumberOfValues(); ++c)
  {
    others->SetValue(c, owner->GetValue(c) == rank ? 0 : vtkDataSetAttributes::DUPLICATECELL);
  }
  output->GetCellData()->AddArray(others);
  vtkNew<vtkFieldData> field; // a copy: removing the ghost cells empties the field data
  field->ShallowCopy(output->GetFieldData());
  output->RemoveGhostCells(); // also drops the points only other ranks' cells use
  output->SetFieldData(field);
  output->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  output->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  output->GetCellData()->RemoveArray(OwnerArrayName);
}

// One group per distinct value of a one-component cell array, numbered in order of first
// appearance: values compared exactly, in their own type (a cast to int made 0.2 and 0.7 one
// material, and 2^32 and 2^33), every NaN one value and -0 the same as 0.
std::vector<int> MaterialGroups(vtkDataArray* material)
{
  const bool floating =
    material->GetDataType() == VTK_FLOAT || material->GetDataType() == VTK_DOUBLE;
  std::unordered_map<std::uint64_t, int> groupOf;
  std::vector<int> groups(static_cast<std::size_t>(material->GetNumberOfTuples()));
  for (vtkIdType t = 0; t < material->GetNumberOfTuples(); ++t)
  {
    std::uint64_t key = 0;
    if (floating)
    {
      double value = material->GetTuple1(t);
      value = std::isnan(value) ? std::numeric_limits<double>::quiet_NaN() : value + 0.0;
      std::memcpy(&key, &value, sizeof key);
    }
    else
    {
      // Integers of up to 64 bits, exactly (a double holds 53): unsigned 64-bit wraps, one to
      // one, for the signed types.
      key = material->GetVariantValue(t).ToTypeUInt64();
    }
    groups[t] = groupOf.emplace(key, static_cast<int>(groupOf.size())).first->second;
  }
  return groups;
}

} // namespace

vtkTxkTextureAtlas::vtkTxkTextureAtlas() = default;

vtkTxkTextureAtlas::~vtkTxkTextureAtlas()
{
  this->SetMaterialArrayName(nullptr);
}

void vtkTxkTextureAtlas::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxNormalDeviation: " << this->MaxNormalDeviation << "\n";
  os << indent << "MaxCharts: " << this->MaxCharts << "\n";
  os << indent << "MaxChartArea: " << this->MaxChartArea << "\n";
  os << indent << "MaxChartTriangles: " << this->MaxChartTriangles << "\n";
  os << indent << "RigidIterations: " << this->RigidIterations << "\n";
  os << indent << "MaxChartStretch: " << this->MaxChartStretch << "\n";
  os << indent << "MergeCharts: " << this->MergeCharts << "\n";
  os << indent << "MergeMaxStretch: " << this->MergeMaxStretch << "\n";
  os << indent << "MergeMaxLinf: " << this->MergeMaxLinf << "\n";
  os << indent << "RespectFeatureEdges: " << this->RespectFeatureEdges << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "MaterialArrayName: "
     << (this->MaterialArrayName ? this->MaterialArrayName : "(none)") << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "MaxPackingGrid: " << this->MaxPackingGrid << "\n";
  os << indent << "MipLevels: " << this->MipLevels << "\n";
  os << indent << "GutterTexels: " << this->GutterTexels << "\n";
  os << indent << "RotateCharts: " << this->RotateCharts << "\n";
  os << indent << "MergeCoincidentPoints: " << this->MergeCoincidentPoints << "\n";
}

int vtkTxkTextureAtlas::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* piece = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->L2Stretch = this->LinfStretch = this->Utilization = 0.0;
  this->NumberOfCharts = 0;
  this->NumberOfFlippedTriangles = this->NumberOfOverlaps = 0;
  output->Initialize();
  // A stop asked for (AbortExecute) ends that update only: VTK 9.2's pipeline leaves the flag
  // set, which would empty every later output too (assigned: the setter would mark the filter
  // modified).
  this->AbortExecute = 0;
  // One piece of several: the atlas is made of every rank's piece (see the class documentation);
  // errors about the whole surface are reported by rank 0 only, a bad piece by its own rank.
  const vtkTxk::RankReduction ranks =
    vtkTxk::RankReduction::ForRequest(outputVector->GetInformationObject(0));
  const bool reportWhole = ranks.LocalRank() == 0;
  vtkSmartPointer<vtkPolyData> input = piece;
  if (ranks.IsDistributed())
  {
    const vtkIdType badPoint = piece && piece->GetPoints()
      ? vtkTxk::FindFirstNonFiniteTuple(piece->GetPoints()->GetData())
      : -1;
    const std::string mismatch = vtkTxk::DescribeArrayLengthMismatch(piece);
    if (badPoint >= 0)
    {
      vtkErrorMacro("Point " << badPoint << " of this rank's piece of the input is NaN or infinite.");
    }
    else if (!mismatch.empty())
    {
      vtkErrorMacro("This rank's piece of the input: " << mismatch << ".");
    }
    if (ranks.Any(badPoint >= 0 || !mismatch.empty()))
    {
      return 1;
    }
    input = GatherSurface(piece, ranks);
  }
  if (!input || input->GetNumberOfPoints() == 0 ||
    input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    if (reportWhole)
    {
      vtkErrorMacro("The input has no polygons or triangle strips: there is nothing to make an atlas of.");
    }
    return 1;
  }
  vtkIdType badPoint = vtkTxk::FindFirstNonFiniteTuple(input->GetPoints()->GetData());
  if (badPoint >= 0)
  {
    vtkErrorMacro("Point " << badPoint << " of the input is NaN or infinite.");
    return 1;
  }
  const std::string mismatch = vtkTxk::DescribeArrayLengthMismatch(input);
  if (!mismatch.empty())
  {
    vtkErrorMacro(<< mismatch << ".");
    return 1;
  }

  // Triangulate polygons and strips (cell data follow their triangles); verts and lines go.
  const vtkTxk::SurfaceTriangles surfaceTriangles = vtkTxk::TriangulateSurface(SurfaceCells(input));
  vtkPolyData* triangles = surfaceTriangles.Triangles;
  if (surfaceTriangles.IncompletePolygons > 0)
  {
    vtkWarningMacro(<< surfaceTriangles.IncompletePolygons
                    << (surfaceTriangles.IncompletePolygons == 1 ? " polygon" : " polygons")
                    << " could not be triangulated in full, and the atlas leaves out "
                       "what is missing: the first, polygon "
                    << surfaceTriangles.FirstIncompletePolygon << " of the input's polygons, has "
                    << surfaceTriangles.FirstIncompletePoints << " points and got "
                    << surfaceTriangles.FirstIncompleteTriangles << " of its "
                    << surfaceTriangles.FirstIncompletePoints - 2
                    << " triangles (does it cross itself?).");
  }

  const vtkIdType numPoints = triangles->GetNumberOfPoints();
  std::vector<double> points(3 * static_cast<std::size_t>(numPoints));
  for (vtkIdType p = 0; p < numPoints; ++p)
  {
    triangles->GetPoint(p, points.data() + 3 * p);
  }
  std::vector<txk::SeamIndex> connectivity;
  connectivity.reserve(3 * static_cast<std::size_t>(triangles->GetNumberOfPolys()));
  {
    vtkCellArray* polys = triangles->GetPolys();
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
    {
      // TriangulateSurface leaves only triangles (vtkTriangleFilter's or its own); a degenerate
      // polygon may come out of vtkTriangleFilter with fewer points and is skipped (it covers
      // nothing).
      if (npts == 3)
      {
        connectivity.insert(connectivity.end(), pts, pts + 3);
      }
      else
      {
        connectivity.insert(connectivity.end(), { 0, 0, 0 }); // dropped as a bad triangle
      }
    }
  }
  std::vector<int> groups;
  txk::AtlasMesh mesh;
  mesh.NumberOfPoints = numPoints;
  mesh.Points = points.data();
  mesh.NumberOfTriangles = static_cast<txk::SeamIndex>(connectivity.size() / 3);
  mesh.Triangles = connectivity.data();
  if (this->MaterialArrayName && *this->MaterialArrayName)
  {
    vtkDataArray* material = triangles->GetCellData()->GetArray(this->MaterialArrayName);
    if (!material || material->GetNumberOfComponents() != 1)
    {
      if (reportWhole)
      {
        vtkErrorMacro("The material array '" << this->MaterialArrayName
                                             << "' is not a one-component cell array of the input.");
      }
      return 1;
    }
    groups = MaterialGroups(material);
    mesh.TriangleGroup = groups.data();
  }
  txk::AtlasOptions options;
  options.MaxNormalDeviationDegrees = this->MaxNormalDeviation;
  options.FeatureAngleDegrees = this->RespectFeatureEdges ? this->FeatureAngle : -1.0;
  options.MaxChartArea = this->MaxChartArea;
  options.MaxCharts = this->MaxCharts;
  options.MaxChartTriangles = this->MaxChartTriangles;
  options.RigidIterations = this->RigidIterations;
  options.MaxChartStretch = this->MaxChartStretch;
  options.MergeFlattenedCharts = this->MergeCharts;
  options.MergeMaxStretch = this->MergeMaxStretch;
  options.MergeMaxLinf = this->MergeMaxLinf;
  options.Resolution = this->Resolution;
  options.MaxPackingGrid = this->MaxPackingGrid;
  options.MipLevels = this->MipLevels;
  options.GutterTexels = this->GutterTexels;
  options.RotateCharts = this->RotateCharts;
  options.MergeCoincidentPoints = this->MergeCoincidentPoints;
  // Charts are flattened on vtkSMPTools' threads, each chart a task (their sizes vary a lot):
  // the same atlas on any backend.
  if (vtkSMPTools::GetEstimatedNumberOfThreads() > 1)
  {
    options.Parallel = vtkTxk::SMPParallelFor(1);
  }
  // Progress events as the atlas goes (it takes seconds on large meshes), and a stop when an
  // observer sets AbortExecute: then an empty output, and no error (nothing was wrong).
  options.Progress = [this](double fraction) {
    this->UpdateProgress(fraction);
    return !this->GetAbortExecute();
  };
  const txk::AtlasResult result = txk::ComputeAtlas(mesh, options);
  if (!result.Success)
  {
    if (this->GetAbortExecute())
    {
      return 1;
    }
    if (reportWhole)
    {
      vtkErrorMacro("No atlas: " << result.Error << ".");
    }
    return 1;
  }

  // Points: one copy per (point, chart), with every point array.
  const auto numVertices = static_cast<vtkIdType>(result.VertexSource.size());
  vtkNew<vtkIdList> sources;
  sources->SetNumberOfIds(numVertices);
  for (vtkIdType v = 0; v < numVertices; ++v)
  {
    sources->SetId(v, result.VertexSource[v]);
  }
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(triangles->GetPoints()->GetDataType());
  outPoints->SetNumberOfPoints(numVertices);
  // InsertTuples(destination ids, source ids, source).
  vtkNew<vtkIdList> destination;
  destination->SetNumberOfIds(numVertices);
  for (vtkIdType v = 0; v < numVertices; ++v)
  {
    destination->SetId(v, v);
  }
  outPoints->GetData()->InsertTuples(destination, sources, triangles->GetPoints()->GetData());
  output->SetPoints(outPoints);
  output->GetPointData()->ShallowCopy(triangles->GetPointData());
  if (output->GetPointData()->GetArray("TCoords"))
  {
    output->GetPointData()->RemoveArray("TCoords");
  }
  vtkTxk::ExtendAttributes(output->GetPointData(), 0, sources);
  // Doubles, the kernel's own uv: rounded to float, needles of a 1e-8 aspect collapse or flip
  // (the torus's seam, regr01.obj), which the kernel's checks in double did not see.
  vtkNew<vtkDoubleArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(numVertices);
  std::copy(result.UV.begin(), result.UV.begin() + 2 * numVertices, tcoords->GetPointer(0));
  vtkTxk::SetActiveTCoordsKeepingOthers(output->GetPointData(), tcoords);

  // Cells: the kept triangles in input order, with their cell data.
  vtkNew<vtkIdList> kept;
  for (vtkIdType t = 0; t < mesh.NumberOfTriangles; ++t)
  {
    if (result.ChartOfTriangle[t] >= 0)
    {
      kept->InsertNextId(t);
    }
  }
  const vtkIdType numKept = kept->GetNumberOfIds();
  vtkNew<vtkTypeInt64Array> offsets, cellPoints;
  offsets->SetNumberOfValues(numKept + 1);
  cellPoints->SetNumberOfValues(3 * numKept);
  for (vtkIdType k = 0; k < numKept; ++k)
  {
    const vtkIdType t = kept->GetId(k);
    offsets->SetValue(k, 3 * k);
    for (int j = 0; j < 3; ++j)
    {
      cellPoints->SetValue(3 * k + j, result.Triangles[3 * t + j]);
    }
  }
  offsets->SetValue(numKept, 3 * numKept);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, cellPoints);
  output->SetPolys(polys);
  output->GetCellData()->ShallowCopy(triangles->GetCellData());
  vtkTxk::ExtendAttributes(output->GetCellData(), 0, kept);

  vtkNew<vtkIntArray> chartIds;
  chartIds->SetName("ChartId");
  chartIds->SetNumberOfValues(numKept);
  auto l2 = NewFloatArray("L2Stretch", numKept);
  auto linf = NewFloatArray("LinfStretch", numKept);
  auto conformal = NewFloatArray("ConformalDistortion", numKept);
  auto area = NewFloatArray("AreaDistortion", numKept);
  for (vtkIdType k = 0; k < numKept; ++k)
  {
    chartIds->SetValue(k, result.ChartOfTriangle[kept->GetId(k)]);
    const txk::TriangleDistortion& d = result.Evaluation.Triangles[k];
    l2->SetValue(k, d.L2);
    linf->SetValue(k, d.Linf);
    conformal->SetValue(k, d.Conformal);
    area->SetValue(k, d.Area);
  }
  for (vtkAbstractArray* array : { static_cast<vtkAbstractArray*>(chartIds.Get()),
         static_cast<vtkAbstractArray*>(l2), static_cast<vtkAbstractArray*>(linf),
         static_cast<vtkAbstractArray*>(conformal), static_cast<vtkAbstractArray*>(area) })
  {
    output->GetCellData()->RemoveArray(array->GetName());
    output->GetCellData()->AddArray(array);
  }

  // Totals and per-chart measures.
  const txk::AtlasEvaluation& e = result.Evaluation;
  // Each chart takes at least a gutter-wide square of texels at any scale: when those alone
  // take a quarter of the atlas, the chart count, not the packing, caps the utilization.
  const double gutterShare = static_cast<double>(result.NumberOfCharts) * result.GutterTexels *
    result.GutterTexels / (static_cast<double>(this->Resolution) * this->Resolution);
  // Or whatever the reason, a texture a tenth covered deserves a word. With gutters that take
  // little, the reason is a chart that spans the texture: one much longer than wide, which the
  // packing cuts across its length as far as MaxCharts allows (a single triangle it cannot).
  if (reportWhole && gutterShare < 0.05 && e.Utilization < 0.1)
  {
    vtkWarningMacro("The charts cover " << 0.1 * std::round(1000.0 * e.Utilization) << "% of the "
                                        << this->Resolution << " x " << this->Resolution
                                        << " texture: a chart much longer than wide spans it. "
                                        << (this->MaxCharts > 0
                                               ? "MaxCharts limits how far long charts are cut: "
                                                 "raise it."
                                               : "Cut the surface into shorter pieces."));
  }
  else if (reportWhole && (gutterShare > 0.25 || e.Utilization < 0.1))
  {
    vtkWarningMacro("The atlas has " << result.NumberOfCharts << " charts: their gutters ("
                                     << result.GutterTexels
                                     << (result.GutterTexels == 1.0 ? " texel" : " texels")
                                     << ") alone take about "
                                     << static_cast<int>(100.0 * gutterShare) << "% of the "
                                     << this->Resolution << " x " << this->Resolution
                                     << " texture, and the charts cover "
                                     << 0.1 * std::round(1000.0 * e.Utilization)
                                     << "% of it. Fewer, larger charts pack denser (smooth or "
                                        "decimate the surface, drop its small pieces), or raise "
                                        "Resolution.");
  }
  // Triangles dropped as (nearly) without area, over a tenth of them: the output lacks much of
  // the surface, which the field data alone would not make plain. Float points far from the
  // origin are the usual cause (a mesh a metre across at UTM coordinates of 4e6, where float
  // spacing is 0.25 to 0.5, collapses).
  const txk::SeamIndex degenerate = result.DroppedDegenerate;
  if (reportWhole && degenerate > 8 && 10 * degenerate > mesh.NumberOfTriangles)
  {
    double bounds[6];
    input->GetPoints()->GetBounds(bounds);
    const double magnitude = vtkTxk::LargestMagnitude(bounds);
    std::ostringstream cause;
    if (input->GetPoints()->GetDataType() == VTK_FLOAT)
    {
      cause << " The points are stored as float and reach " << magnitude
            << " from the origin, where float values are spaced up to about "
            << magnitude * std::numeric_limits<float>::epsilon()
            << " apart: store them as double, or move the mesh nearer to the origin.";
    }
    vtkWarningMacro(<< degenerate << " of " << mesh.NumberOfTriangles
                    << " triangles have (nearly) no area and are left out of the atlas: their "
                       "points coincide or lie on a line."
                    << cause.str());
  }
  // A chart count asked for and not reached: say why, as the output alone does not.
  if (reportWhole && this->MaxCharts > 0 && result.NumberOfCharts > this->MaxCharts)
  {
    vtkWarningMacro("MaxCharts is " << this->MaxCharts << " but the atlas has "
                                    << result.NumberOfCharts
                                    << " charts: no more neighbouring charts could merge (their "
                                       "union must be a disk that flattens without flips within "
                                       "MaxChartStretch, "
                                    << this->MaxChartStretch
                                    << ", and keep MaxChartArea and MaxChartTriangles; on large "
                                       "meshes merging also stops after flattening "
                                       "8 times the triangles). Each connected piece needs a "
                                       "chart of its own, a closed one two. A larger "
                                       "MaxChartStretch allows more merges.");
  }
  vtkNew<vtkFieldData> field;
  if (piece && piece->GetFieldData())
  {
    field->ShallowCopy(piece->GetFieldData());
  }
  AddFieldValue(field, "AtlasL2Stretch", e.L2);
  AddFieldValue(field, "AtlasLinfStretch", e.Linf);
  AddFieldValue(field, "AtlasConformalDistortion", e.Conformal);
  AddFieldValue(field, "AtlasAreaDistortion", e.Area);
  AddFieldValue(field, "AtlasUtilization", e.Utilization);
  AddFieldValue(field, "AtlasChartCount", result.NumberOfCharts);
  AddFieldValue(field, "AtlasFlippedTriangles", e.Flipped);
  AddFieldValue(field, "AtlasOverlappingTrianglePairs", e.OverlappingPairs);
  AddFieldValue(field, "AtlasOverlappingCharts", e.OverlappingCharts);
  AddFieldValue(field, "AtlasGutterTexels", result.GutterTexels);
  AddFieldValue(field, "AtlasTexelsPerUnit", result.TexelsPerUnit);
  AddFieldValue(field, "AtlasNormalDeviation", result.NormalDeviationDegrees);
  AddFieldValue(field, "AtlasResolution", this->Resolution);
  AddFieldValue(field, "AtlasDroppedDegenerateTriangles", result.DroppedDegenerate + result.DroppedBadIndex);
  AddFieldValue(field, "AtlasDroppedDuplicateTriangles", result.DroppedDuplicate);
  AddFieldValue(field, "AtlasNonManifoldEdges", result.NonManifoldEdges);
  AddFieldValue(field, "AtlasInconsistentEdges", result.InconsistentEdges);
  AddFieldValue(field, "AtlasUnreferencedPoints", result.UnreferencedPoints);
  AddFieldValue(field, "AtlasMergedPoints", result.MergedPoints);
  const auto numCharts = static_cast<vtkIdType>(e.Charts.size());
  vtkNew<vtkDoubleArray> chartL2, chartLinf, chartConformal, chartArea, chartSurface, chartCount;
  const std::pair<vtkDoubleArray*, const char*> chartArrays[] = { { chartL2, "ChartL2Stretch" },
    { chartLinf, "ChartLinfStretch" }, { chartConformal, "ChartConformalDistortion" },
    { chartArea, "ChartAreaDistortion" }, { chartSurface, "ChartSurfaceArea" },
    { chartCount, "ChartTriangleCount" } };
  for (const auto& entry : chartArrays)
  {
    entry.first->SetName(entry.second);
    entry.first->SetNumberOfValues(numCharts);
  }
  for (vtkIdType c = 0; c < numCharts; ++c)
  {
    chartL2->SetValue(c, e.Charts[c].L2);
    chartLinf->SetValue(c, e.Charts[c].Linf);
    chartConformal->SetValue(c, e.Charts[c].Conformal);
    chartArea->SetValue(c, e.Charts[c].Area);
    chartSurface->SetValue(c, e.Charts[c].SurfaceArea);
    chartCount->SetValue(c, static_cast<double>(e.Charts[c].NumberOfTriangles));
  }
  for (const auto& entry : chartArrays)
  {
    field->AddArray(entry.first);
  }
  output->SetFieldData(field);
  if (ranks.IsDistributed())
  {
    KeepOwnCells(output, ranks.LocalRank()); // the totals above are the whole atlas's
  }

  this->L2Stretch = e.L2;
  this->LinfStretch = e.Linf;
  this->Utilization = e.Utilization;
  this->NumberOfCharts = result.NumberOfCharts;
  this->NumberOfFlippedTriangles = e.Flipped;
  this->NumberOfOverlaps = e.OverlappingPairs;
  return 1;
}
