// Triangulation of one polygon of any size, in O(n log n), with the polygon's points only.
//
// The polygon is projected onto the plane of its Newell normal (consecutive repeated points
// skipped). Ears are clipped in passes around it, every other point at most per pass: a convex
// or nearly convex polygon (a disc's outline, even with float coordinates) is done in about
// log2(n) passes, with triangles that are fat at every scale and local. A fan, or a zigzag
// across the polygon, would be slivers as long as the polygon is wide, which cost the atlas's
// cuts and overlap search dearly. Where the passes stall (a polygon far from convex), a sweep
// splits the polygon into pieces monotone in y and triangulates each along its two chains.
//
// The triangles are checked before they are returned: n - 2 of them, each strictly
// counter-clockwise about the normal. Glued edge to edge into a disc with the polygon as its
// boundary, such triangles cover each point as often as the polygon winds around it: a simple
// polygon's inside once, its outside never. A polygon without area fails, and so does one that
// winds negatively around some point (its figure-eight lobe); one that crosses itself otherwise
// failed in every case tested (a bow tie, a pentagram), but for such input a result, if there
// is one, only covers each point as often as the polygon winds around it.
//
// VTK's ear cut (vtkPolygon::Triangulate) takes quadratic time, and in VTK 9.1-9.2 leaves out
// part or all of a polygon of more than about 32,000 points without a word.
#ifndef txk_PolygonTriangulation_h
#define txk_PolygonTriangulation_h

#include <cstddef>
#include <vector>

namespace txk
{

// points: n points, x y z each, in order around the polygon. On success appends (n' - 2)
// index triples into [0, n) to `triangles` and returns true; otherwise leaves it as it was.
bool TriangulatePolygon(const double* points, std::size_t n, std::vector<long long>& triangles);

// The diagonal that splits a quadrilateral (4 points, x y z each) into two triangles: 0 for
// points 0-2 (triangles 0 1 2 and 0 2 3), 1 for 1-3 (0 1 3 and 1 2 3), or -1 when neither gives
// two triangles strictly counter-clockwise about its Newell normal (a bow tie, a repeated point,
// no area). Where both do (a convex quad), the one whose thinner triangle is fatter: the
// shorter diagonal of a parallelogram. Constant time, for meshes of millions of quads.
int QuadDiagonal(const double* points);

} // namespace txk

#endif
