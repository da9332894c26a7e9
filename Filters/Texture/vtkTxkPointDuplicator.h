// Appending copies of points to a VTK mesh and re-pointing its cells at them (private helper of
// Texkit::FiltersTexture, for splits that give cells their own copies of shared points, such as
// the box-atlas chart split of vtkTxkTwoStageTextureMap).
//
// The cells a split works on, gathered as one 64-bit list by GatherDuplicableCells:
//  - vtkPolyData: its polygons, then the triangles of its triangle strips (in strip order,
//    orientation kept). Vertices and lines are not part of the list and never change.
//  - vtkUnstructuredGrid: every cell; 0D and 1D cells are flagged in KeepCell (a split must leave
//    them as they are). Polyhedron faces are renumbered along with their cell's points.
// AppendPointCopies builds new points and point arrays (the copies appended, same position and
// precision, every point array copied from the source point) and never writes into arrays the
// mesh shares with anything else. ReplaceCells installs the new connectivity; a polydata with
// strips then has the strip triangles as polygons (after the original ones) and no strips, each
// triangle with its strip's cell data.
#ifndef vtkTxkPointDuplicator_h
#define vtkTxkPointDuplicator_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkAbstractArray;
class vtkDataSetAttributes;
class vtkIdList;
class vtkPointSet;

namespace vtkTxk
{

struct DuplicableCells
{
  std::vector<vtkIdType> Offsets{ 0 };      // NumberOfCells() + 1 entries
  std::vector<vtkIdType> Connectivity;
  std::vector<unsigned char> KeepCell;      // one flag per cell, or empty (no cell is kept)
  std::vector<vtkIdType> StripOfTriangle;   // polydata: the strip of each cell after NumberOfPolys
  vtkIdType NumberOfPolys = 0;              // polydata: the first cells are its polygons

  vtkIdType NumberOfCells() const { return static_cast<vtkIdType>(this->Offsets.size()) - 1; }
};

// Fills cells from a vtkPolyData or vtkUnstructuredGrid; false with *error for other datasets.
bool GatherDuplicableCells(vtkPointSet* mesh, DuplicableCells& cells, std::string* error);

// Appends one point per entry of sources, a copy of that point with every point array.
void AppendPointCopies(vtkPointSet* mesh, const std::vector<vtkIdType>& sources);

// A new array like `array` holding its first `keep` tuples, then copies of its tuples `appended`
// (fresh memory from AllocateLargeArray).
vtkSmartPointer<vtkAbstractArray> ExtendedArray(
  vtkAbstractArray* array, vtkIdType keep, vtkIdList* appended);

// Replaces the tuples of every array of attributes by its first `keep` tuples followed by copies
// of the tuples `appended` (active attributes kept). The arrays are new, except those listed in
// `unshared` (nobody else holds them) with exactly `keep` tuples: those grow in place.
void ExtendAttributes(vtkDataSetAttributes* attributes, vtkIdType keep, vtkIdList* appended,
  const std::vector<vtkAbstractArray*>& unshared = {});

// Makes the mesh's cells those of `cells` with the point indices of `connectivity` (same layout).
void ReplaceCells(
  vtkPointSet* mesh, const DuplicableCells& cells, const std::vector<vtkIdType>& connectivity);

} // namespace vtkTxk

#endif
