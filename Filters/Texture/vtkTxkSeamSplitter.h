// Seam and pole splitting of periodic texture coordinates on VTK meshes (private helper of
// Texkit::FiltersTexture; the topology work is txk::SplitSeamsAndPoles in txk/SeamSplit.h).
//
// What is split:
//  - vtkPolyData: its polygons, and its triangle strips. When any copy is made, the strips are
//    replaced by their triangles (appended to the polygons, in strip order, orientation kept),
//    because one strip cannot refer to two copies of a point; each triangle gets its strip's
//    cell data. Vertices and lines are left as they are.
//  - vtkUnstructuredGrid: every 2D and 3D cell, over its points (polyhedron faces are renumbered
//    to match). 0D and 1D cells are left as they are.
// Appended points are copies: same position (same point precision), every point array copied
// from the source point (global ids too), only the TCoords of the copy change. Cell data is
// unchanged (apart from the strip triangles above). When no copy is needed the mesh is not touched.
#ifndef vtkTxkSeamSplitter_h
#define vtkTxkSeamSplitter_h

#include "vtkTxkFiltersTextureModule.h" // for the export macro (used by the unit test)

#include <string>
#include <vector>

class vtkAbstractArray;
class vtkPointSet;

namespace vtkTxk
{
struct SeamOptions
{
  double UPeriod = 1.0;
  bool SplitPoles = true;
  // Point arrays of mesh that nothing else uses (fresh outputs of the caller): they are grown in
  // place (a realloc, no copy of the kept tuples) instead of being rebuilt like shared arrays.
  std::vector<vtkAbstractArray*> UnsharedPointArrays;
};

// mesh: vtkPolyData or vtkUnstructuredGrid whose point data has active TCoords (2 components;
// more are allowed and only the first two are read).
// isPole: one flag per input point (may be empty: no poles).
// Duplicates the points of cells whose u-range exceeds UPeriod/2 (the copy gets u + UPeriod),
// so that no cell spans the seam; copies carry every point array; with SplitPoles each cell
// touching a pole point gets its own copy of it with u = mean u of the cell's other points.
// Positions never change. Returns false and fills *error on failure (the caller reports it);
// the mesh is then unchanged.
VTKTXKFILTERSTEXTURE_EXPORT bool SplitSeamsAndPoles(vtkPointSet* mesh,
  const std::vector<unsigned char>& isPole, const SeamOptions& options, std::string* error);
}

#endif
