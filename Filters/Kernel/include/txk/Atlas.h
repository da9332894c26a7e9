// Texture atlases: a triangle mesh cut into charts, each flattened with little distortion and
// packed into the unit square for a target texture resolution, with the distortion measured.
//
// ComputeAtlas runs these steps:
//  1. Repair. With MergeCoincidentPoints, points at exactly the same (finite) position are
//     merged into the first of them. Triangles with an index out of range, a repeated index, a
//     non-finite point or no area (relative to their longest edge; merged corners have none)
//     are dropped, as are repeats of a triangle already seen (same three points in any order).
//     Points no kept triangle uses are ignored. A mesh whose triangles' points span less than
//     2^-32 or more than 2^32 is first scaled by the power of two that brings that extent into
//     [1/2, 1) (exact; MaxChartArea with it, TexelsPerUnit and the surface areas back in the
//     mesh's units): squared cross products of edges would under- or overflow from about
//     1e+-77 on.
//  2. Adjacency. Two kept triangles are neighbours across an edge when exactly two triangles use
//     the edge and run along it in opposite directions. Every other edge (used once, by three or
//     more triangles, or by two with opposite orientations) is a cut: charts never cross it.
//     Edges given as features, edges whose dihedral angle exceeds FeatureAngleDegrees, and edges
//     between triangles of different groups (e.g. materials) are cuts too.
//  3. Charting. Charts grow from seeds over neighbours, cheapest triangle first: the cost is the
//     deviation of the triangle's normal from the chart's mean normal, plus a compactness term
//     (squared distance from the chart's centroid over the chart's area), minus a reward for
//     every edge the triangle shares with the chart. A triangle joins only while its normal is
//     within MaxNormalDeviationDegrees of the chart's mean normal and the chart stays under
//     MaxChartArea and MaxChartTriangles (20000 by default: the sparse factorization of a chart
//     costs more than linearly in its size, so this keeps big meshes linear). Then every chart under the mean chart area is
//     merged into the neighbour it shares the most edges with, when all normals of the merged
//     chart stay within 1.5 x the normal deviation (at most 89 degrees) of its mean.
//  4. Disks. A chart must be a topological disk: one boundary loop, no vertex where two boundary
//     loops touch, and V - E + F = 1. A chart that is not is split in two at the median of its
//     triangle centroids along its longest axis, and every connected piece is checked again (a
//     single triangle is always a disk). So non-manifold vertices end up on chart boundaries,
//     where every chart gets its own copy of them.
//  5. Parameterization. A chart whose triangles all have the same normal is projected onto its
//     plane (exact). Other charts get least-squares conformal maps (LSCM): the quadratic energy
//     sum_T area_T * |J_T - conformal|^2 with two far-apart boundary points pinned, solved with a
//     sparse Cholesky factorization (Eigen's SimplicialLDLT). A chart with a flipped or empty uv
//     triangle, or with two of its uv triangles overlapping, is projected onto its best-fit plane
//     when every triangle faces that plane within 60 degrees and the projection is clean, and is
//     split in two (step 4) otherwise. The output therefore has no flipped triangle. A chart
//     of 8 or more triangles whose uv fills under 42% of its smallest rectangle (a bent strip,
//     a ring, a ragged patch) is split in two as well, since it would waste the rest of the
//     rectangle in the packing (at most twice as many such splits as there were charts); so is
//     one of 2 to 7 triangles when it would cover at least (4 gutters)^2 texels (the bent strip
//     of a low-poly leg), while smaller ones stay whole (their gutter costs more). A chart
//     whose L2 stretch exceeds MaxChartStretch (1.5) is split in two too: a conformal map
//     shrinks the far parts of a chart far from flat (a sphere without a cap, grown with a
//     179-degree normal limit, as one chart: L2 8.2; split once, 3 charts, L2 1.04).
//     Then (MergeFlattenedCharts) neighbouring charts are merged where gutters cost much: when
//     the gutters grow the charts' rectangles by 12% or more in all, every chart whose own
//     rectangle grows by 10% or more tries its neighbours, and a union is kept when it is a
//     disk, flattens (LSCM) without flips or overlaps within MergeMaxStretch (L2) and
//     MergeMaxLinf, and its rectangle with the gutter is smaller than the two apart (merges
//     saving under 5% of the rectangles' cost in all are undone). The unions
//     tried are bounded by half the triangle count plus 20000 triangles, and each union by
//     500 triangles (linear). Then charts of at most 128 triangles are attached to a neighbour
//     at least as large (the thinnest first, up to three neighbours each, in up to three
//     rounds) by extending the neighbour's map over them: their conformal map with the points
//     they share held, costing as much as the small chart (not the union). An attachment is
//     kept when the two share one run of edges and no other point (the union is a disk), the
//     attached triangles are neither flipped nor overlapping (each other or the neighbour's),
//     their L2 stretch is at most MergeMaxStretch and each Linf at most MergeMaxLinf, the same
//     L2 of the map itself (how much they grow where the neighbour's map widens the shared arc)
//     is at most MaxChartStretch, and (for a
//     union of at most 500 triangles) the union's rectangle costs less than the two apart
//     (AtlasResult::Attached counts them). On the ch2 MRI isosurface this left 8,058 charts
//     of 17,311 and doubled the texture used (14.1% -> 27.9% at 1024^2).
//     Both chart sets, merged and not, get a quick packing estimate on
//     the coarsest working grid (on finer ones while neither set packs there: so many charts
//     that each one's smallest mask, a whole coarse cell, fills the grid), and the merged one
//     is packed in full only when it is 2% denser there (greedy packing reacts chaotically to the chart set; fewer charts save
//     gutters but leave fewer small pieces to fill holes; coarse cells tend to favour fewer
//     charts). The estimate errs by a few percent either way, so where the two are within 4%
//     and the charts apart are at most 1024, both sets are packed in full and the denser kept
//     (3DSMaxExport: 99 merged charts at 69.4% instead of 181 at 66.4%).
//     Where nothing was merged, there are under 64 charts and the gutters grow their rectangles
//     by under 10% in all (a few large charts, whose packing leaves holes), TryTighterCharts
//     grows and flattens charts once more with MaxNormalDeviationDegrees / 1.375, packs both
//     sets in full and keeps the denser (AtlasResult::NormalDeviationDegrees says which).
//     Measured on TxkAtlasBenchmark's meshes: 55 degrees alone left the 10k-triangle smooth
//     sphere at 64.2%, 40 alone the 1M-triangle bumpy sphere at 63.7%; 55 with the tighter try
//     gives 65-74% on all of them.
//     With RigidIterations > 0, every LSCM chart (and every union tried by the merge below)
//     is then refined as-rigid-as-possible (Liu et al. 2008): each iteration takes the
//     rotation closest to every triangle's Jacobian, then solves the cotangent Laplacian
//     (factored once per chart) for the uv whose Jacobians best match them; the refinement is
//     kept only when it passes the same flip and overlap checks and raises neither the
//     chart's L2 nor its Linf stretch (Sander et al., as EvaluateAtlas measures them).
//     With a Parallel loop, the charts from charting are flattened at the same time, each with
//     the pieces it splits into, and joined in the order one thread makes them. Fill splits
//     share one budget: when the parallel pass used more than it, the charts are flattened
//     again on one thread. So the atlas never depends on the threads.
//  6. Packing. Every chart is scaled to its 3D area (one common texels-per-unit for the atlas),
//     rotated to its minimum-area bounding rectangle, and placed by a raster packer: each chart
//     is rasterized conservatively into a bit mask on a working grid (every cell touched by its
//     triangles; those on the chart's boundary dilated by half the gutter, since a chart
//     dilated by d is the chart plus its boundary dilated by d), its three quarter turns are
//     the mask's bits turned, and charts, largest first, go where a turn of the mask fits
//     with the lowest top (then leftmost); rows are scanned from the bottom, so small charts
//     fill the holes between big ones. Each grid row keeps its free cells as intervals: a
//     mask row's run fits at the columns where a long enough free interval holds it, and
//     intersecting those columns over the mask's runs finds the leftmost fit without testing
//     columns one by one; bottom rows are skipped while the row under the mask's widest row
//     (or a whole block of 16 rows) has no free interval long enough for it, and the quarter
//     turns are made by 64 x 64 bit-block transposes. Masks with the same bits (many small
//     charts share one) keep the lowest row where they may still fit, as the grid only fills.
//     The texels-per-unit is searched coarse to fine: on grids of up to
//     8, 4, 2 and 1 texels per cell (the coarsest at least 128 cells wide; the finest one cell
//     per texel up to MaxPackingGrid texels, 1024 by default, coarser above), starting on the
//     coarsest one with room for
//     twice the cells of every chart's smallest mask (a point grown by the margin), each
//     packing's height predicting the next scale (a height growing with the scale squared; when
//     the smallest masks alone fill over a tenth of the grid, a constant plus that, fitted to
//     the last two packings); a packing valid on a coarse grid is valid
//     on the finer ones, so the best is kept. The scale stays below both that of a perfect
//     packing and that at which the longest chart, with its gutter, spans the atlas (a thin
//     strip's area alone allows far more); where no scale tried packs on the finest grid, one
//     more search starts where the longest chart is half a cell across (below about a cell,
//     masks are mostly margins and stop shrinking with the scale). Greedy packings of few
//     charts depend much on their order, so several orders (rectangle area, longest side, half
//     perimeter, and rectangle areas jittered with a fixed seed: up to 64 orders, more the
//     fewer the charts) are ranked on the coarsest grid and the best ones refined.
//     Long charts: where a chart's rectangle is so long that, with its gutter, spanning the
//     atlas keeps the scale under 0.9 of a perfect packing's, the charts are packed a second
//     time with every such chart cut across its length into about equal pieces short enough
//     (each triangle to the piece holding its centroid, each cut in the widest gap between
//     centroids near its place, every piece a disk or the chart stays whole), and pieces that
//     fill under 60% of their rectangles (arcs of a curved chart) cut in two again, up to 4
//     times; that set is kept when it packs 1% denser (LongChartCuts counts the charts cut).
//     With MaxCharts, the pieces are made 1.5 times longer, and so fewer, until the charts are
//     at most MaxCharts (or none is cut).
//     The gutter: any two charts are at least GutterTexels texels apart at level 0, and half that
//     from the border. A level-k texel of a mip pyramid is a 2^k x 2^k block of level-0 texels,
//     so charts g texels apart never share a texel at level k while g >= 2^k. With GutterTexels
//     < 0 (the default) the gutter is 2^MipLevels texels, so the charts stay apart on every
//     level the pyramid will use, and the padding grows with the level count.
//  7. Evaluation (EvaluateAtlas, also usable on any other parameterization): see below.
//
// Output vertices are (point, chart) pairs: a point on the boundary between charts gets one
// vertex per chart, so seams are split. They are ordered chart by chart, and within a chart by
// first use in the chart's triangle order (with MergeCoincidentPoints, a position's first point
// in that order; the other points at that position follow the chart's, by first use too).
#ifndef txk_Atlas_h
#define txk_Atlas_h

#include "txk/SeamSplit.h" // SeamIndex, ParallelFor

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace txk
{

// A triangle mesh. Pointers are borrowed for the call.
struct AtlasMesh
{
  SeamIndex NumberOfPoints = 0;
  const double* Points = nullptr; // 3 per point
  SeamIndex NumberOfTriangles = 0;
  const SeamIndex* Triangles = nullptr; // 3 point indices per triangle
  // Optional: point pairs (2 indices each) that charts must not cross.
  SeamIndex NumberOfFeatureEdges = 0;
  const SeamIndex* FeatureEdges = nullptr;
  // Optional: one group per triangle (e.g. a material); charts never cross a change of group.
  const int* TriangleGroup = nullptr;
};

struct AtlasOptions
{
  // Points at exactly the same position are one point for charting and flattening, so that a
  // mesh whose points are split (as OBJ, PLY and glTF readers split them where normals or
  // texture coordinates change, or a triangle soup) is charted as the surface it is, not
  // triangle by triangle. Output vertices stay (input point, chart) pairs: the coincident
  // points of a chart keep their own vertices, with their own arrays, and share the uv.
  bool MergeCoincidentPoints = true;
  double MaxNormalDeviationDegrees = 55.0; // in (0, 180)
  // >= 0: edges with a larger dihedral angle are cuts (at 0, every edge that is not flat within
  // rounding); < 0 or NaN: none.
  double FeatureAngleDegrees = -1.0;
  // MaxChartArea and MaxChartTriangles bound every chart, grown, merged or attached.
  double MaxChartArea = 0.0;               // > 0: in the mesh's area units; 0: no limit
  // > 0: a limit; 0: none. The default bounds the cost of each chart's sparse factorization,
  // which grows faster than linearly with the chart's size, so big meshes stay linear overall.
  SeamIndex MaxChartTriangles = 20000;
  // > 0: when flattening and merging give more charts, charting is redone with a larger normal
  // deviation (x1.5 each time, up to 179 degrees) until they are few enough, and the fewest
  // charts found are kept (with their deviation). Wider charts are split again where they are
  // not disks, flip or stretch past MaxChartStretch (the Wuson keeps its 167 at 55 degrees:
  // every wider limit gives more), so then the smallest chart (by area) merges into the
  // neighbour it shares the most edges with that gives a disk flattening without flips or
  // overlaps within MaxChartStretch (L2), whatever the gutters cost, again and again (a chart
  // that finds none tries again, up to 3 rounds, after its neighbours changed) until there are
  // MaxCharts, no chart can merge, or the unions flattened reach 8 times the triangles plus
  // 200,000 (FlatMerges counts these merges too). Each connected piece keeps a chart at least,
  // a closed one two. The Wuson with 100: 100 charts, L2 1.038; with 30: 69 (it has 51 pieces),
  // L2 1.25. Each try flattens and merges the mesh again: the ch2 isosurface with 2000 took
  // 43-57 s instead of 10-14 (3,476 charts instead of 8,058, utilization 41.3% instead of 27.9%,
  // L2 1.137): the merges' budget runs out first (3 times the budget gave 3,243 charts and 49.6%
  // in 68 s, measured before the growth bound on attached charts).
  SeamIndex MaxCharts = 0;
  double CompactnessWeight = 1.0; // weight of the compactness term in the growth cost
  double BoundaryWeight = 0.25;   // reward per edge a candidate shares with the chart
  // Merge charts under the mean chart area into the neighbour they share the most edges
  // with, while the merged normals stay within a cone of 1.5 x the normal deviation (< 90).
  bool MergeSmallCharts = true;
  // After flattening, merge neighbouring charts whose gutter costs much when their union is a
  // disk that flattens without flips or overlaps, with an L2 stretch of at most MergeMaxStretch
  // (and never above MaxChartStretch) and an Linf of at most MergeMaxLinf, and its rectangle
  // with the gutter (at the expected texel density) is smaller than the two rectangles apart:
  // thin strips waste more in gutters than their union wastes in its rectangle (step 5 above).
  bool MergeFlattenedCharts = true;
  double MergeMaxStretch = 1.04;
  double MergeMaxLinf = 2.0;
  int Resolution = 1024;          // texels along each side of the square atlas, >= 8
  // The packer's finest working grid, in cells per side, 128..16384: charts are placed to the
  // texel up to this resolution, to Resolution / MaxPackingGrid texels above it. Raising it
  // toward a larger Resolution packs denser, at a cost that grows faster than the cells.
  int MaxPackingGrid = 1024;
  int MipLevels = 2;              // levels below level 0 the gutter must survive, 0..10
  double GutterTexels = -1.0;     // >= 0: the gutter; < 0: 2^MipLevels
  bool RotateCharts = true;       // minimum-area rectangle and 90-degree turns while packing
  // Where gutters cost little (under 64 large charts), also chart with a normal deviation 1.375
  // times smaller and keep the set that packs denser (step 5 above). With MaxCharts, only when
  // the tighter charts are no more than MaxCharts.
  bool TryTighterCharts = true;
  // > 0: every LSCM chart is refined by that many as-rigid-as-possible iterations (step 5),
  // kept where it stays free of flips and overlaps and stretches the chart no further (L2 and
  // Linf). 0: the conformal maps as they are.
  int RigidIterations = 0;
  // > 0 (at least 1): a flattened chart whose L2 stretch is larger (its conformal map shrank
  // parts of it, as it does on charts far from flat) is split in two like a chart that is not a
  // disk, and its pieces flattened again; merged charts keep within it, and small charts
  // attached to a neighbour grow by no more (the same L2 of the surface-to-uv map); 0: no limit.
  double MaxChartStretch = 1.5;
  // How to spread the flattening of charts over threads (step 5; e.g. vtkSMPTools::For, one
  // chart per task), and the packings of two chart sets compared (step 6: tighter and looser
  // charts, merged and unmerged ones); empty: one thread. The atlas is the same either way.
  ParallelFor Parallel;
  // Called on the calling thread with the fraction of the work done, in [0, 1] and never
  // decreasing: between steps, during flattening as the charts are done (with Parallel, which
  // is then handed the charts a slice of about a twentieth of the triangles at a time, after
  // each slice) and during MaxCharts' merges; every half percent, or after 0.2 s without a
  // call. Returning false stops the atlas at that point: the result then has
  // Success false and Error "stopped by the caller", and nothing else. The atlas does not
  // depend on it. Empty: no reports.
  std::function<bool(double fraction)> Progress;
};

enum class TriangleStatus : std::uint8_t
{
  Kept = 0,
  BadIndex = 1,   // an index out of range or repeated
  Degenerate = 2, // no area, or a non-finite point
  Duplicate = 3   // the same points as an earlier triangle
};

// Distortion of a map from texture space to the surface, per triangle (Sander et al. 2001):
// with Gamma >= gamma the singular values of the Jacobian of the uv -> 3D map,
//  L2 = sqrt((Gamma^2 + gamma^2) / 2) and Linf = Gamma, both times sqrt(uvArea / area) of the
//  whole mesh (so that a uniform scale of the atlas is 1: an isometry up to scale gives 1);
//  Conformal = Gamma / gamma (1: angles kept);
//  Area = max(r, 1/r) with r = (area_T / uvArea_T) * (uvArea / area) (1: areas kept up to scale).
// A flipped or empty uv triangle gets +inf in all four.
struct TriangleDistortion
{
  float L2 = 0.0F;
  float Linf = 0.0F;
  float Conformal = 0.0F;
  float Area = 0.0F;
};

struct AtlasEvaluation
{
  std::vector<TriangleDistortion> Triangles; // one per evaluated triangle
  // Per chart (when charts are given): normalized L2 stretch over the chart, area-weighted means
  // of conformal and area distortion, the largest Linf, 3D and uv area, triangle count.
  struct Chart
  {
    double L2 = 0.0, Linf = 0.0, Conformal = 0.0, Area = 0.0;
    double SurfaceArea = 0.0, UVArea = 0.0;
    SeamIndex NumberOfTriangles = 0;
  };
  std::vector<Chart> Charts;
  double L2 = 0.0;        // sqrt(sum area_T L2_T^2 / sum area_T), normalized
  double Linf = 0.0;      // max Linf_T, normalized
  double Conformal = 0.0; // area-weighted mean of Conformal_T
  double MaxConformal = 0.0;
  double Area = 0.0;      // area-weighted mean of Area_T
  double SurfaceArea = 0.0;
  double UVArea = 0.0;    // sum of |uv area|
  // Fraction of [0,1]^2 covered by uv triangles: their area clipped to the square (exact when
  // they do not overlap).
  double Utilization = 0.0;
  SeamIndex Flipped = 0;            // uv triangles with signed area <= 0 (or not evaluated)
  SeamIndex OverlappingPairs = 0;   // pairs of uv triangles whose interiors intersect
  SeamIndex OverlappingCharts = 0;  // distinct chart pairs among them (a chart with itself counts)
};

// Evaluates a parameterization: triangles index vertices that have a 3D position (vertexPoints:
// 3 per vertex) and uv (2 per vertex); chartOfTriangle may be null. Overlaps are found with a
// uniform grid over the uv bounding box (about one triangle per cell, each triangle in the cells
// it touches), then exact separating-axis tests of the triangle pairs sharing a cell; triangles
// that only touch along an edge or at a point do not overlap (within 1e-9 of their size).
// Triangles around a vertex of 32 or more (a fan) are compared by their angles there instead:
// two triangles sharing a corner overlap exactly when their angles there do. Linear in the
// triangle count for meshes with a bounded triangle size; long slivers and fans cost little
// more.
// A triangle with an index out of range, a non-finite 3D or uv corner, or a uv extent or an
// area that overflows the double range is not evaluated: it counts as flipped, gets +inf in its
// distortions and has no part in the sums and overlaps. The distortions come from the edge
// vectors, so a triangle far from the origin measures as its copy at the origin does. It
// computes in the units given: 3D edges and uv triangles beyond about 1e+-75 in size under- or
// overflow their squared cross products (ComputeAtlas scales such meshes first, see step 1).
// Charts has an entry for every id from 0 to the largest in [0, numberOfTriangles); an id
// outside that range counts as no chart.
AtlasEvaluation EvaluateAtlas(SeamIndex numberOfVertices, const double* vertexPoints,
  const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles,
  const std::int32_t* chartOfTriangle);

struct AtlasResult
{
  bool Success = false;
  std::string Error; // when not Success

  std::vector<TriangleStatus> Status;   // per input triangle
  std::vector<std::int32_t> ChartOfTriangle; // per input triangle; -1 when dropped
  // Output vertices: the input point each one copies, and its texture coordinates in [0,1]^2.
  std::vector<SeamIndex> VertexSource;
  std::vector<double> UV; // 2 per output vertex
  // Per input triangle, 3 output vertex indices (-1 for dropped triangles).
  std::vector<SeamIndex> Triangles;
  std::int32_t NumberOfCharts = 0;
  double GutterTexels = 0.0;
  double TexelsPerUnit = 0.0; // level-0 texels per unit of surface length

  // What repair and charting found.
  SeamIndex DroppedBadIndex = 0, DroppedDegenerate = 0, DroppedDuplicate = 0;
  SeamIndex NonManifoldEdges = 0;     // edges used by 3 or more triangles
  SeamIndex InconsistentEdges = 0;    // edges used twice in the same direction
  SeamIndex DiskSplits = 0;           // charts split because they were not disks
  SeamIndex FlipSplits = 0;           // charts split because their LSCM had flips or overlaps
  SeamIndex PlanarFallbacks = 0;      // charts projected after their LSCM had flips or overlaps
  SeamIndex FillSplits = 0;           // charts split because they filled under 42% of their rectangle
  SeamIndex StretchSplits = 0;        // charts split because their L2 stretch passed MaxChartStretch
  SeamIndex LongChartCuts = 0;        // charts cut across their length to pack denser (step 6)
  double NormalDeviationDegrees = 0.0; // the deviation the kept charts grew with
  SeamIndex FlatMerges = 0;           // flattened charts merged into a neighbour (0 when the
                                      // unmerged charts packed denser: on the coarse grid, or
                                      // in full where the two were close)
  SeamIndex Attached = 0;             // of FlatMerges, small charts attached to a neighbour by
                                      // extending its map (0 with FlatMerges)
  SeamIndex UnreferencedPoints = 0;
  SeamIndex MergedPoints = 0; // points at the position of an earlier point (MergeCoincidentPoints)

  // The distortion of the kept triangles (Triangles in input order, dropped ones omitted:
  // Evaluation.Triangles[k] belongs to the k-th kept triangle).
  AtlasEvaluation Evaluation;

  // Seconds spent per step.
  double ChartSeconds = 0.0, ParameterizeSeconds = 0.0, PackSeconds = 0.0, EvaluateSeconds = 0.0;
};

AtlasResult ComputeAtlas(const AtlasMesh& mesh, const AtlasOptions& options = {});

// The gutter ComputeAtlas uses for these options, in level-0 texels.
double AtlasGutterTexels(const AtlasOptions& options);

} // namespace txk

#endif
