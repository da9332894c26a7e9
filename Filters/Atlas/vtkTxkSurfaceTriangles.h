// The triangles of a surface, for vtkTxkTextureAtlas (private helper of Texkit::FiltersAtlas).
//
// vtkTriangleFilter's, except that polygons of more than LargePolygonPoints points are
// triangulated by txk::TriangulatePolygon, in O(n log n): VTK's ear cut takes quadratic time,
// and in VTK 9.1-9.2 leaves out all or part of a polygon of more than about 32,000 points
// without a word. Polygons of 4 to LargePolygonPoints points first lose consecutive repeated
// points (vtkTriangleFilter gives a quad with one a triangle without area, not its triangle):
// triangles pass, and quads are split by txk::QuadDiagonal (the ear cut takes a few
// microseconds each: 1.3-1.9 s for 490,000 quads). A quad or large polygon that the kernel
// cannot split (one that crosses itself) goes to vtkTriangleFilter, and so do strips and the
// other polygons; when none is left, vtkTriangleFilter is not run at all (a mesh of triangles
// passes as it is). Every triangle keeps its polygon's or strip's cell data.
//
// A polygon that names a point index out of range becomes one triangle of that index (which the
// atlas kernel drops and counts as bad), rather than being read. Polygons that come out with
// fewer triangles than their points (less consecutive repeats) minus two are counted, for a
// warning: part of them is missing.
#ifndef vtkTxkSurfaceTriangles_h
#define vtkTxkSurfaceTriangles_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

class vtkPolyData;

namespace vtkTxk
{

// Polygons up to this size go to VTK's ear cut, whose triangles are better shaped: its
// quadratic time is small there.
constexpr vtkIdType LargePolygonPoints = 64;

struct SurfaceTriangles
{
  vtkSmartPointer<vtkPolyData> Triangles; // only triangles, with the point and cell data
  vtkIdType IncompletePolygons = 0;       // polygons with triangles missing
  vtkIdType FirstIncompletePolygon = -1;  // the first of them, counted among the polygons
  vtkIdType FirstIncompletePoints = 0;    // its points, less consecutive repeats
  vtkIdType FirstIncompleteTriangles = 0; // the triangles it got
};

// `surface` has polygons and strips only; its cell data are the polygons', then the strips'.
SurfaceTriangles TriangulateSurface(vtkPolyData* surface);

} // namespace vtkTxk

#endif
