#include "vtkTxkPointDuplicator.h"

#include "vtkTxkCellStreams.h"
#include "vtkTxkLargeArray.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace
{

// Appends the offsets (shifted to follow what is there) and connectivity of a vtkCellArray.
void AppendCellArray(vtkCellArray* cells, vtkTxk::DuplicableCells& out)
{
  auto append = [&out](const auto* offsets, const auto* connectivity, vtkIdType numCells) {
    const vtkIdType base = out.Offsets.back();
    for (vtkIdType cell = 0; cell < numCells; ++cell)
    {
      out.Offsets.push_back(base + static_cast<vtkIdType>(offsets[cell + 1]));
    }
    out.Connectivity.insert(out.Connectivity.end(), connectivity, connectivity + offsets[numCells]);
  };
  const vtkIdType numCells = cells->GetNumberOfCells();
  if (numCells == 0)
  {
    return;
  }
  if (cells->IsStorage64Bit())
  {
    append(cells->GetOffsetsArray64()->GetPointer(0), cells->GetConnectivityArray64()->GetPointer(0),
      numCells);
  }
  else
  {
    append(cells->GetOffsetsArray32()->GetPointer(0), cells->GetConnectivityArray32()->GetPointer(0),
      numCells);
  }
}

// `array` itself holding its first `keep` tuples, then copies of its tuples `appended`: for arrays
// nobody else shares. The growth reallocates (large blocks are remapped, not copied), so only
// the appended tuples are written.
vtkSmartPointer<vtkAbstractArray> ExtendedInPlace(
  vtkAbstractArray* array, vtkIdType keep, vtkIdList* appended)
{
  const vtkIdType total = keep + appended->GetNumberOfIds();
  // Resize keeps the values (SetNumberOfTuples alone would not); it over-allocates, and Squeeze
  // gives the excess back, again without moving the kept values.
  array->Resize(total);
  array->SetNumberOfTuples(total);
  if (appended->GetNumberOfIds() > 0) // VTK 9.2 reads the first id of an empty list
  {
    array->InsertTuplesStartingAt(keep, appended, array); // sources all lie below keep
  }
  array->Squeeze();
  array->Modified();
  return array;
}

vtkSmartPointer<vtkCellArray> MakeCells(const std::vector<vtkIdType>& offsets, std::size_t first,
  std::size_t last, const std::vector<vtkIdType>& connectivity)
{
  static_assert(std::is_same_v<vtkIdType, vtkTypeInt64>, "64-bit ids are expected");
  vtkNew<vtkTypeInt64Array> newOffsets;
  newOffsets->SetNumberOfValues(static_cast<vtkIdType>(last - first + 1));
  const vtkIdType base = offsets[first];
  for (std::size_t k = first; k <= last; ++k)
  {
    newOffsets->SetValue(static_cast<vtkIdType>(k - first), offsets[k] - base);
  }
  vtkNew<vtkTypeInt64Array> newConnectivity;
  newConnectivity->SetNumberOfValues(offsets[last] - base);
  std::copy(connectivity.begin() + base, connectivity.begin() + offsets[last],
    newConnectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(newOffsets, newConnectivity);
  return cells;
}

} // namespace

namespace vtkTxk
{

bool GatherDuplicableCells(vtkPointSet* mesh, DuplicableCells& cells, std::string* error)
{
  cells = DuplicableCells{};
  if (auto* polyData = vtkPolyData::SafeDownCast(mesh))
  {
    AppendCellArray(polyData->GetPolys(), cells);
    cells.NumberOfPolys = cells.NumberOfCells();
    vtkCellArray* strips = polyData->GetStrips();
    DuplicableCells stripCells;
    AppendCellArray(strips, stripCells);
    for (vtkIdType strip = 0; strip < stripCells.NumberOfCells(); ++strip)
    {
      const vtkIdType* p = stripCells.Connectivity.data() + stripCells.Offsets[strip];
      const vtkIdType n = stripCells.Offsets[strip + 1] - stripCells.Offsets[strip];
      for (vtkIdType k = 0; k + 2 < n; ++k)
      {
        const bool odd = (k % 2) != 0; // odd triangles reversed: all keep the strip's orientation
        cells.Connectivity.push_back(odd ? p[k + 1] : p[k]);
        cells.Connectivity.push_back(odd ? p[k] : p[k + 1]);
        cells.Connectivity.push_back(p[k + 2]);
        cells.Offsets.push_back(static_cast<vtkIdType>(cells.Connectivity.size()));
        cells.StripOfTriangle.push_back(strip);
      }
    }
    return true;
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(mesh))
  {
    if (!grid->GetCells())
    {
      return true;
    }
    AppendCellArray(grid->GetCells(), cells);
    const vtkIdType numCells = cells.NumberOfCells();
    cells.KeepCell.resize(static_cast<std::size_t>(numCells));
    for (vtkIdType cell = 0; cell < numCells; ++cell)
    {
      cells.KeepCell[cell] = vtkTxk::IsBelowTwoDimensions(grid->GetCellType(cell)) ? 1 : 0;
    }
    return true;
  }
  if (error)
  {
    *error = std::string("point duplication needs a vtkPolyData or a vtkUnstructuredGrid, not ") +
      (mesh ? mesh->GetClassName() : "nothing");
  }
  return false;
}

vtkSmartPointer<vtkAbstractArray> ExtendedArray(
  vtkAbstractArray* array, vtkIdType keep, vtkIdList* appended)
{
  auto out = vtkSmartPointer<vtkAbstractArray>::Take(array->NewInstance());
  out->SetNumberOfComponents(array->GetNumberOfComponents());
  out->SetName(array->GetName());
  out->CopyComponentNames(array);
  if (array->HasInformation())
  {
    out->CopyInformation(array->GetInformation(), 1);
  }
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  if (vtkDataArray* dataOut = vtkDataArray::SafeDownCast(out))
  {
    vtkTxk::AllocateLargeArray(dataOut, keep + appended->GetNumberOfIds());
  }
  else
  {
    out->SetNumberOfTuples(keep + appended->GetNumberOfIds());
  }
  if (data && data->HasStandardMemoryLayout() && data->GetDataType() != VTK_BIT && keep > 0)
  {
    // Plain values in one block: copy the kept part in parallel (a large fresh array costs
    // mostly page faults, which then spread over the threads).
    const std::size_t tupleBytes =
      static_cast<std::size_t>(data->GetNumberOfComponents()) * data->GetDataTypeSize();
    const auto* from = static_cast<const unsigned char*>(data->GetVoidPointer(0));
    auto* to = static_cast<unsigned char*>(out->GetVoidPointer(0));
    vtkSMPTools::For(0, keep, [&](vtkIdType begin, vtkIdType end) {
      std::memcpy(to + begin * tupleBytes, from + begin * tupleBytes, (end - begin) * tupleBytes);
    });
  }
  else if (keep > 0)
  {
    out->InsertTuples(0, keep, 0, array);
  }
  if (appended->GetNumberOfIds() > 0) // VTK 9.2 reads the first id of an empty list
  {
    out->InsertTuplesStartingAt(keep, appended, array);
  }
  return out;
}

void ExtendAttributes(vtkDataSetAttributes* attributes, vtkIdType keep, vtkIdList* appended,
  const std::vector<vtkAbstractArray*>& unshared)
{
  vtkSmartPointer<vtkDataSetAttributes> extended =
    vtkSmartPointer<vtkDataSetAttributes>::Take(attributes->NewInstance());
  const int numArrays = attributes->GetNumberOfArrays();
  std::vector<int> newIndex(numArrays, -1);
  for (int i = 0; i < numArrays; ++i)
  {
    vtkAbstractArray* array = attributes->GetAbstractArray(i);
    const bool inPlace = array->GetNumberOfTuples() == keep &&
      std::find(unshared.begin(), unshared.end(), array) != unshared.end();
    newIndex[i] = extended->AddArray(
      inPlace ? ExtendedInPlace(array, keep, appended) : ExtendedArray(array, keep, appended));
  }
  for (int type = 0; type < vtkDataSetAttributes::NUM_ATTRIBUTES; ++type)
  {
    vtkAbstractArray* active = attributes->GetAbstractAttribute(type);
    for (int i = 0; active && i < numArrays; ++i)
    {
      if (attributes->GetAbstractArray(i) == active)
      {
        extended->SetActiveAttribute(newIndex[i], type);
      }
    }
  }
  attributes->ShallowCopy(extended);
}

void AppendPointCopies(vtkPointSet* mesh, const std::vector<vtkIdType>& sources)
{
  if (sources.empty())
  {
    return;
  }
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(static_cast<vtkIdType>(sources.size()));
  std::copy(sources.begin(), sources.end(), ids->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(vtkDataArray::SafeDownCast(ExtendedArray(mesh->GetPoints()->GetData(), numPoints, ids)));
  ExtendAttributes(mesh->GetPointData(), numPoints, ids);
  mesh->SetPoints(points);
}

void ReplaceCells(
  vtkPointSet* mesh, const DuplicableCells& cells, const std::vector<vtkIdType>& connectivity)
{
  const auto numCells = static_cast<std::size_t>(cells.NumberOfCells());
  if (auto* polyData = vtkPolyData::SafeDownCast(mesh))
  {
    if (!cells.StripOfTriangle.empty())
    {
      // Cells are numbered verts, lines, polys, strips: the strip triangles take the strips' place.
      const vtkIdType firstStrip = polyData->GetNumberOfVerts() + polyData->GetNumberOfLines() +
        polyData->GetPolys()->GetNumberOfCells();
      vtkNew<vtkIdList> stripCells;
      stripCells->SetNumberOfIds(static_cast<vtkIdType>(cells.StripOfTriangle.size()));
      for (std::size_t t = 0; t < cells.StripOfTriangle.size(); ++t)
      {
        stripCells->SetId(static_cast<vtkIdType>(t), firstStrip + cells.StripOfTriangle[t]);
      }
      ExtendAttributes(polyData->GetCellData(), firstStrip, stripCells);
      polyData->SetStrips(vtkNew<vtkCellArray>());
    }
    polyData->SetPolys(MakeCells(cells.Offsets, 0, numCells, connectivity));
    polyData->DeleteCells(); // the cell map and links refer to the old cells
    return;
  }
  auto* grid = vtkUnstructuredGrid::SafeDownCast(mesh);
  if (!grid || numCells == 0)
  {
    return;
  }
  vtkSmartPointer<vtkIdTypeArray> faces = vtkTxk::RenumberPolyhedronFaces(
    grid, cells.NumberOfCells(), cells.Offsets.data(), cells.Connectivity.data(), connectivity.data());
  vtkSmartPointer<vtkUnsignedCharArray> types = grid->GetCellTypesArray();
  vtkSmartPointer<vtkIdTypeArray> locations = grid->GetFaceLocations();
  vtkSmartPointer<vtkCellArray> newCells = MakeCells(cells.Offsets, 0, numCells, connectivity);
  if (faces)
  {
    grid->SetCells(types, newCells, locations, faces);
  }
  else
  {
    grid->SetCells(types, newCells);
  }
}

} // namespace vtkTxk
