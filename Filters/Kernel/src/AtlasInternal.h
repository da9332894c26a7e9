// Pieces of ComputeAtlas shared between its source files (not installed).
#ifndef txk_AtlasInternal_h
#define txk_AtlasInternal_h

#include "txk/Atlas.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace txk
{
namespace atlas
{

// One flattened chart: its local vertices (the input points they copy), local triangles and uv
// (2 per local vertex, in surface length units before packing, in [0,1]^2 after).
struct FlatChart
{
  std::vector<SeamIndex> Points;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::vector<SeamIndex> InputTriangles; // the input triangle of each local triangle
  std::vector<double> UV;
};

// The packer's finest working grid by default, in cells per side (one cell per texel up to
// it): AtlasOptions::MaxPackingGrid.
constexpr int FinestWorkingGrid = 1024;

// Places every chart in [0,1]^2 (see txk/Atlas.h, step 6); their UV are rewritten. Returns the
// level-0 texels per surface unit, or 0 with *error when the charts cannot be packed.
// The finest working grid has min(resolution, finestGrid) cells per side. With maxGrid > 0, a
// quick conservative estimate: one packing order, four scales, on the working grid of
// min(maxGrid, resolution, finestGrid) cells alone (a packing valid on a coarse grid is valid
// on every finer one).
double PackCharts(std::vector<FlatChart>& charts, int resolution, double gutterTexels,
  bool rotate, std::string* error, int maxGrid = 0, int finestGrid = FinestWorkingGrid);

// The cells of a working grid of gridSize cells per side that the charts' masks cover at any
// scale: each covers at least a point grown by the margin (half the gutter), a square of about
// gutter / cell cells a side, and at least one cell.
double SmallestCover(std::size_t numCharts, int resolution, double gutterTexels, int gridSize);

// The chart's uv area over the area of the smallest rectangle around it (1 for a rectangle):
// charts that fill little of their rectangle (bent strips, rings) pack badly.
double RectangleFill(const FlatChart& chart);

// The sides of the smallest rectangle around the chart's uv (one side along a hull edge).
std::array<double, 2> RectangleExtents(const FlatChart& chart);

// Whether the uv interiors of triangles a and b (3 indices each into uv) intersect: a
// separating-axis test on their six edge normals, where touching counts as apart.
bool InteriorsIntersect(const double* uv, const SeamIndex* a, const SeamIndex* b);

// Pairs of triangles whose uv interiors intersect (see EvaluateAtlas). When pairs is not null
// the overlapping pairs are appended to it.
SeamIndex FindOverlaps(const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles,
  std::vector<std::array<SeamIndex, 2>>* pairs);

} // namespace atlas
} // namespace txk

#endif
