#include "vtkTxkSeamSplitter.h"

#include "vtkTxkCellStreams.h"
#include "vtkTxkLargeArray.h"
#include "vtkTxkPointDuplicator.h"
#include "vtkTxkSMPParallelFor.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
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

#include "txk/SeamSplit.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>

namespace
{

// Cells as offsets + connectivity: borrowed from a vtkCellArray in its own 64- or 32-bit storage
// (no copy: widening a large mesh's cells costs more than the split), or owned as 64-bit lists.
// Exactly one of Offsets / Offsets32 is set.
struct CellLists
{
  std::vector<txk::SeamIndex> OwnedOffsets{ 0 };
  std::vector<txk::SeamIndex> OwnedConnectivity;
  const txk::SeamIndex* Offsets = nullptr;
  const txk::SeamIndex* Connectivity = nullptr;
  const vtkTypeInt32* Offsets32 = nullptr;
  const vtkTypeInt32* Connectivity32 = nullptr;
  txk::SeamIndex NumberOfCells = 0;
  // Reusable as the output's offsets when set (the split never changes the offsets).
  vtkTypeInt64Array* BorrowedOffsets = nullptr;
  vtkTypeInt32Array* BorrowedOffsets32 = nullptr;

  void Borrow(vtkCellArray* cells)
  {
    this->NumberOfCells = cells->GetNumberOfCells();
    if (cells->IsStorage64Bit())
    {
      this->BorrowedOffsets = cells->GetOffsetsArray64();
      this->Offsets = this->BorrowedOffsets->GetPointer(0);
      this->Connectivity = cells->GetConnectivityArray64()->GetPointer(0);
      return;
    }
    this->BorrowedOffsets32 = cells->GetOffsetsArray32();
    this->Offsets32 = this->BorrowedOffsets32->GetPointer(0);
    this->Connectivity32 = cells->GetConnectivityArray32()->GetPointer(0);
  }

  txk::SeamIndex ConnectivitySize() const
  {
    if (this->NumberOfCells <= 0)
    {
      return 0;
    }
    return this->Offsets ? this->Offsets[this->NumberOfCells] : this->Offsets32[this->NumberOfCells];
  }

  txk::SeamIndex Offset(txk::SeamIndex cell) const
  {
    return this->Offsets ? this->Offsets[cell] : this->Offsets32[cell];
  }

  void PointAtOwned()
  {
    this->BorrowedOffsets = nullptr;
    this->BorrowedOffsets32 = nullptr;
    this->Offsets32 = nullptr;
    this->Connectivity32 = nullptr;
    this->Offsets = this->OwnedOffsets.data();
    this->Connectivity = this->OwnedConnectivity.data();
    this->NumberOfCells = static_cast<txk::SeamIndex>(this->OwnedOffsets.size()) - 1;
  }

  // Makes the lists owned 64-bit ones (copying borrowed ones) so cells can be appended.
  void Own()
  {
    if (this->BorrowedOffsets)
    {
      this->OwnedOffsets.assign(this->Offsets, this->Offsets + this->NumberOfCells + 1);
      this->OwnedConnectivity.assign(
        this->Connectivity, this->Connectivity + this->Offsets[this->NumberOfCells]);
      this->PointAtOwned();
    }
    else
    {
      this->Widen();
    }
  }

  // Makes 32-bit lists 64-bit ones, for the code that reads 64-bit lists only (strips, faces).
  void Widen()
  {
    if (this->Offsets32)
    {
      this->OwnedOffsets.assign(this->Offsets32, this->Offsets32 + this->NumberOfCells + 1);
      this->OwnedConnectivity.assign(
        this->Connectivity32, this->Connectivity32 + this->Offsets32[this->NumberOfCells]);
      this->PointAtOwned();
    }
  }
};

// Appends the triangles of every strip to `lists` (strip order; odd triangles reversed so all keep
// the strip's orientation) and records the strip each triangle comes from.
void AppendStripTriangles(
  vtkCellArray* strips, CellLists& lists, std::vector<vtkIdType>& stripOfTriangle)
{
  CellLists stripLists;
  stripLists.Borrow(strips);
  stripLists.Widen();
  lists.Own();
  for (txk::SeamIndex strip = 0; strip < stripLists.NumberOfCells; ++strip)
  {
    const txk::SeamIndex* p = stripLists.Connectivity + stripLists.Offsets[strip];
    const txk::SeamIndex n = stripLists.Offsets[strip + 1] - stripLists.Offsets[strip];
    for (txk::SeamIndex k = 0; k + 2 < n; ++k)
    {
      const bool odd = (k % 2) != 0;
      lists.OwnedConnectivity.push_back(odd ? p[k + 1] : p[k]);
      lists.OwnedConnectivity.push_back(odd ? p[k] : p[k + 1]);
      lists.OwnedConnectivity.push_back(p[k + 2]);
      lists.OwnedOffsets.push_back(static_cast<txk::SeamIndex>(lists.OwnedConnectivity.size()));
      stripOfTriangle.push_back(strip);
    }
  }
  lists.PointAtOwned();
}

// Reads (u, v) of every point as doubles.
struct GatherUV
{
  template <typename ArrayT>
  void operator()(ArrayT* tcoords, double* uv) const
  {
    vtkSMPTools::For(0, tcoords->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
      vtkIdType id = begin;
      for (const auto t : vtk::DataArrayTupleRange(tcoords, begin, end))
      {
        uv[2 * id] = static_cast<double>(t[0]);
        uv[2 * id + 1] = static_cast<double>(t[1]);
        ++id;
      }
    });
  }
};

vtkSmartPointer<vtkCellArray> MakeCells(const CellLists& lists, vtkTypeInt64Array* connectivity)
{
  vtkSmartPointer<vtkTypeInt64Array> offsets = lists.BorrowedOffsets; // unchanged: share them
  if (!offsets)
  {
    offsets = vtkSmartPointer<vtkTypeInt64Array>::New();
    offsets->SetNumberOfValues(lists.NumberOfCells + 1);
    if (lists.Offsets)
    {
      std::copy(lists.Offsets, lists.Offsets + lists.NumberOfCells + 1, offsets->GetPointer(0));
    }
    else
    {
      std::copy(lists.Offsets32, lists.Offsets32 + lists.NumberOfCells + 1, offsets->GetPointer(0));
    }
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

// The same with 32-bit offsets (shared with 32-bit input cells, else converted) around 32-bit
// connectivity.
vtkSmartPointer<vtkCellArray> MakeCells32(const CellLists& lists, vtkTypeInt32Array* connectivity)
{
  vtkSmartPointer<vtkTypeInt32Array> offsets = lists.BorrowedOffsets32;
  if (!offsets)
  {
    offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
    offsets->SetNumberOfValues(lists.NumberOfCells + 1);
    vtkTypeInt32* out = offsets->GetPointer(0);
    vtkSMPTools::For(0, lists.NumberOfCells + 1, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        out[i] = static_cast<vtkTypeInt32>(lists.Offset(i));
      }
    });
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

bool Fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}
} // namespace

namespace vtkTxk
{
bool SplitSeamsAndPoles(vtkPointSet* mesh, const std::vector<unsigned char>& isPole,
  const SeamOptions& options, std::string* error)
{
  vtkPolyData* polyData = vtkPolyData::SafeDownCast(mesh);
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(mesh);
  if (!polyData && !grid)
  {
    return Fail(error,
      std::string("seam splitting needs a vtkPolyData or a vtkUnstructuredGrid, not ") +
        (mesh ? mesh->GetClassName() : "nothing"));
  }
  const vtkIdType numPoints = mesh->GetNumberOfPoints();
  if (numPoints == 0)
  {
    return true;
  }
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  if (!tcoords || tcoords->GetNumberOfComponents() < 2 || tcoords->GetNumberOfTuples() != numPoints)
  {
    return Fail(error, "seam splitting needs active point TCoords with 2 components for every point");
  }
  if (!isPole.empty() && static_cast<vtkIdType>(isPole.size()) != numPoints)
  {
    std::ostringstream text;
    text << "seam splitting got " << isPole.size() << " pole flags for " << numPoints << " points";
    return Fail(error, text.str());
  }

  // The kernel reads (u, v) pairs as doubles or floats: borrow a matching array, convert any other.
  std::vector<double> uvStorage;
  const double* uv = nullptr;
  const float* uvFloat = nullptr;
  vtkDoubleArray* doubleTCoords = vtkDoubleArray::SafeDownCast(tcoords);
  vtkFloatArray* floatTCoords = vtkFloatArray::SafeDownCast(tcoords);
  if (doubleTCoords && doubleTCoords->GetNumberOfComponents() == 2)
  {
    uv = doubleTCoords->GetPointer(0);
  }
  else if (floatTCoords && floatTCoords->GetNumberOfComponents() == 2)
  {
    uvFloat = floatTCoords->GetPointer(0);
  }
  else
  {
    uvStorage.resize(2 * static_cast<std::size_t>(numPoints));
    GatherUV gather;
    if (!vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>::Execute(
          tcoords, gather, uvStorage.data()))
    {
      gather(tcoords, uvStorage.data()); // integer or unusual arrays, through the generic API
    }
    uv = uvStorage.data();
  }

  // The cells to split, as one list.
  CellLists lists;
  std::vector<vtkIdType> stripOfTriangle;
  std::vector<unsigned char> keepCell;
  vtkCellArray* strips = polyData ? polyData->GetStrips() : nullptr;
  const bool hasStrips = strips && strips->GetNumberOfCells() > 0;
  if (polyData)
  {
    lists.Borrow(polyData->GetPolys());
    if (hasStrips)
    {
      AppendStripTriangles(strips, lists, stripOfTriangle);
    }
  }
  else
  {
    if (!grid->GetCells())
    {
      return true;
    }
    lists.Borrow(grid->GetCells());
    if (grid->GetFaces())
    {
      lists.Widen(); // RenumberPolyhedronFaces reads 64-bit lists
    }
    const unsigned char* types = grid->GetCellTypesArray()->GetPointer(0);
    keepCell.resize(static_cast<std::size_t>(lists.NumberOfCells));
    vtkSMPTools::For(0, lists.NumberOfCells, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType cell = begin; cell < end; ++cell)
      {
        keepCell[cell] = vtkTxk::IsBelowTwoDimensions(types[cell]) ? 1 : 0;
      }
    });
  }

  txk::SeamMesh kernelMesh;
  kernelMesh.UV = uv;
  kernelMesh.UVFloat = uvFloat;
  kernelMesh.NumberOfPoints = numPoints;
  kernelMesh.Offsets = lists.Offsets;
  kernelMesh.NumberOfCells = lists.NumberOfCells;
  kernelMesh.Connectivity = lists.Connectivity;
  kernelMesh.Offsets32 = lists.Offsets32;
  kernelMesh.Connectivity32 = lists.Connectivity32;
  kernelMesh.IsPole = isPole.empty() ? nullptr : isPole.data();
  kernelMesh.KeepCell = keepCell.empty() ? nullptr : keepCell.data();
  txk::SeamSplitOptions kernelOptions;
  kernelOptions.UPeriod = options.UPeriod;
  kernelOptions.SplitPoles = options.SplitPoles;
  kernelOptions.Parallel = vtkTxk::SMPParallelFor();
  // The new connectivity is filled by the kernel, so without a second copy. The output gets
  // 32-bit cells when every index fits (at most one copy per connectivity entry): half the fresh
  // memory to write, which is what the split costs most. Unstructured grids with polyhedra keep
  // 64 bits (their faces are renumbered from it).
  const txk::SeamIndex connectivitySize = lists.ConnectivitySize();
  const bool narrow =
    (polyData || !grid->GetFaces()) && numPoints + connectivitySize <= VTK_TYPE_INT32_MAX;
  vtkNew<vtkTypeInt64Array> connectivity;
  vtkNew<vtkTypeInt32Array> connectivity32;
  txk::SeamSplitFailure failure;
  std::optional<txk::SeamSplitResult> split;
  if (narrow)
  {
    vtkTxk::AllocateLargeArray(connectivity32, connectivitySize);
    split =
      txk::SplitSeamsAndPoles(kernelMesh, kernelOptions, connectivity32->GetPointer(0), &failure);
  }
  else
  {
    vtkTxk::AllocateLargeArray(connectivity, connectivitySize);
    split = txk::SplitSeamsAndPoles(kernelMesh, kernelOptions, connectivity->GetPointer(0), &failure);
  }
  if (!split)
  {
    return Fail(error, "cannot split the texture seams: " + txk::Describe(failure));
  }
  const auto numCopies = static_cast<vtkIdType>(split->SourcePoints.size());
  if (numCopies == 0)
  {
    return true; // nothing straddles a seam or touches a pole: the mesh stays as it is
  }

  // Copies: positions and every point array from their source points, then their new uv.
  vtkNew<vtkIdList> sources;
  sources->SetNumberOfIds(numCopies);
  std::copy(split->SourcePoints.begin(), split->SourcePoints.end(), sources->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(
    vtkDataArray::SafeDownCast(vtkTxk::ExtendedArray(mesh->GetPoints()->GetData(), numPoints, sources)));
  vtkTxk::ExtendAttributes(mesh->GetPointData(), numPoints, sources, options.UnsharedPointArrays);
  vtkDataArray* newTCoords = mesh->GetPointData()->GetTCoords();
  for (vtkIdType copy = 0; copy < numCopies; ++copy)
  {
    newTCoords->SetComponent(numPoints + copy, 0, split->UV[2 * copy]);
    newTCoords->SetComponent(numPoints + copy, 1, split->UV[2 * copy + 1]);
  }
  mesh->SetPoints(points);

  vtkSmartPointer<vtkCellArray> cells =
    narrow ? MakeCells32(lists, connectivity32) : MakeCells(lists, connectivity);
  if (polyData)
  {
    if (hasStrips)
    {
      // Cells are numbered verts, lines, polys, strips: the strip triangles take the strips' place.
      const vtkIdType firstStrip = polyData->GetNumberOfVerts() + polyData->GetNumberOfLines() +
        polyData->GetPolys()->GetNumberOfCells();
      vtkNew<vtkIdList> stripCells;
      stripCells->SetNumberOfIds(static_cast<vtkIdType>(stripOfTriangle.size()));
      for (std::size_t t = 0; t < stripOfTriangle.size(); ++t)
      {
        stripCells->SetId(static_cast<vtkIdType>(t), firstStrip + stripOfTriangle[t]);
      }
      vtkTxk::ExtendAttributes(polyData->GetCellData(), firstStrip, stripCells);
      polyData->SetStrips(vtkNew<vtkCellArray>());
    }
    polyData->SetPolys(cells);
    polyData->DeleteCells(); // cell map and links refer to the old cells
  }
  else
  {
    vtkSmartPointer<vtkIdTypeArray> faces = vtkTxk::RenumberPolyhedronFaces(
      grid, lists.NumberOfCells, lists.Offsets, lists.Connectivity, connectivity->GetPointer(0));
    vtkSmartPointer<vtkUnsignedCharArray> types = grid->GetCellTypesArray();
    vtkSmartPointer<vtkIdTypeArray> locations = grid->GetFaceLocations();
    if (faces)
    {
      grid->SetCells(types, cells, locations, faces);
    }
    else
    {
      grid->SetCells(types, cells);
    }
  }
  return true;
}
}
