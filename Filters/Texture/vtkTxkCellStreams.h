// Cell-list helpers shared by the filters that duplicate points (vtkTxkSeamSplitter,
// vtkTxkPointDuplicator). Private: not wrapped.
#ifndef vtkTxkCellStreams_h
#define vtkTxkCellStreams_h

#include "vtkCellType.h"
#include "vtkIdTypeArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>

namespace vtkTxk
{

// Points and curves carry no area to smear a texture over: their points are never duplicated.
inline bool IsBelowTwoDimensions(unsigned char type)
{
  switch (type)
  {
    case VTK_EMPTY_CELL:
    case VTK_VERTEX:
    case VTK_POLY_VERTEX:
    case VTK_LINE:
    case VTK_POLY_LINE:
    case VTK_QUADRATIC_EDGE:
    case VTK_CUBIC_LINE:
    case VTK_PARAMETRIC_CURVE:
    case VTK_HIGHER_ORDER_EDGE:
    case VTK_LAGRANGE_CURVE:
    case VTK_BEZIER_CURVE:
      return true;
    default:
      return false;
  }
}

// The grid's polyhedron face streams with every point id renumbered as its cell's point list
// was: cell c's list old[offsets[c] .. offsets[c+1]) became renumbered[...] at the same
// positions. nullptr when the grid has no polyhedra.
template <class Offset, class OldId, class NewId>
vtkSmartPointer<vtkIdTypeArray> RenumberPolyhedronFaces(vtkUnstructuredGrid* grid,
  vtkIdType numberOfCells, const Offset* offsets, const OldId* old, const NewId* renumbered)
{
  vtkIdTypeArray* faces = grid->GetFaces();
  vtkIdTypeArray* locations = grid->GetFaceLocations();
  if (!faces || !locations)
  {
    return nullptr;
  }
  auto result = vtkSmartPointer<vtkIdTypeArray>::New();
  result->DeepCopy(faces);
  for (vtkIdType cell = 0; cell < numberOfCells; ++cell)
  {
    const vtkIdType location = locations->GetValue(cell);
    const OldId* first = old + offsets[cell];
    const OldId* last = old + offsets[cell + 1];
    if (location < 0 || std::equal(first, last, renumbered + offsets[cell]))
    {
      continue; // not a polyhedron, or none of its points moved
    }
    vtkIdType* stream = result->GetPointer(location);
    const vtkIdType numFaces = *stream++;
    for (vtkIdType face = 0; face < numFaces; ++face)
    {
      const vtkIdType numFacePoints = *stream++;
      for (vtkIdType j = 0; j < numFacePoints; ++j, ++stream)
      {
        const OldId* found = std::find(first, last, static_cast<OldId>(*stream));
        if (found != last)
        {
          *stream = static_cast<vtkIdType>(renumbered[found - old]);
        }
      }
    }
  }
  return result;
}

} // namespace vtkTxk

#endif
