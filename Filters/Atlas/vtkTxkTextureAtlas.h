/**
 * @class   vtkTxkTextureAtlas
 * @brief   texture atlas of a surface: charts, low-distortion flattening, packing, distortion
 *
 * Cuts the input surface into charts, flattens each chart with a least-squares conformal map
 * and packs the charts into [0,1]^2 for a Resolution x Resolution texture, with a gutter sized
 * for MipLevels levels of mip-mapping (see txk/Atlas.h for the algorithm):
 *  - charts grow by region growing while triangle normals stay within MaxNormalDeviation
 *    degrees of the chart's mean normal; with RespectFeatureEdges, edges whose dihedral angle
 *    exceeds FeatureAngle are never crossed; with MaterialArrayName set, neither is a change of
 *    that integer cell array; MaxCharts, MaxChartArea and MaxChartTriangles limit the count and size
 *    of charts;
 *  - every chart is a topological disk (charts that are not are split);
 *  - few small charts where their gutters cost much: flattened neighbours are merged, and
 *    charts of up to 128 triangles are attached to a larger neighbour by extending its map over
 *    them, within the same stretch limits (a noisy MRI isosurface: 17,311 -> 8,058 charts;
 *    see txk/Atlas.h, step 5);
 *  - no flipped triangle: a chart whose conformal map flips or overlaps itself is projected to
 *    its plane when that is clean, and split otherwise; RigidIterations > 0 refines the
 *    conformal maps toward isometry (as-rigid-as-possible);
 *  - the gutter: charts are at least 2^MipLevels texels apart at level 0 (GutterTexels >= 0
 *    sets it directly), so no texel of levels 0..MipLevels mixes two charts;
 *  - a chart so long that it alone bounds the packing scale (a road, a wall) is cut across its
 *    length into pieces where that packs denser (with MaxCharts, into fewer, longer pieces
 *    within it).
 *
 * Charts are flattened on vtkSMPTools' threads (e.g. VTK_SMP_BACKEND_IN_USE=STDThread), and two
 * chart sets compared by packing are packed at the same time; the atlas is the same, bit for
 * bit, on every backend and thread count.
 *
 * The filter sends progress events as it goes (between steps, and during flattening, the
 * longest step on large meshes, as the charts are done), and stops at the next one after an
 * observer sets AbortExecute: that update's output is empty, without an error, and the next
 * update starts afresh.
 *
 * Input repair (counts in the field data): polygons and triangle strips are triangulated;
 * with MergeCoincidentPoints (on), points at exactly the same position are one point for
 * charting, so meshes whose readers split the points where normals or texture coordinates
 * change (OBJ, PLY) and triangle soups are charted as surfaces (each input point still keeps a
 * vertex of its own, with its arrays, at the shared uv: "AtlasMergedPoints" counts them);
 * degenerate triangles (no area, a repeated point) and repeated triangles are dropped;
 * unreferenced points are not passed; an edge shared by three or more triangles, or by two with
 * opposite orientations, is cut (charts never cross it), and a vertex where charts or fans meet
 * gets one copy per chart, so non-manifold edges and vertices are split. Vertices and lines are
 * not passed. Several connected components are fine. An input without any triangle with an
 * area, or with a NaN or infinite point (used by a cell or not), gives one error and an empty
 * output. When the charts' gutters alone take over a quarter of the texture (many small charts,
 * as a noisy scan's isosurface gives), or the charts cover under a tenth of it (a resolution too
 * low for the chart count), a warning says so: the chart count then caps the utilization.
 *
 * Output: the kept triangles (input order, their cell data copied), with seams split: a point on
 * a chart boundary has one copy per chart, each copy carrying every point array of the input.
 * Point array "TCoords" (2 doubles, the active texture coordinates: rounded to float, the uv of
 * needle triangles can flip; an input array of that name is replaced, the input's active texture
 * coordinates under another name stay as an ordinary array); cell arrays "ChartId"
 * (int), "L2Stretch", "LinfStretch" (Sander et al.'s stretch, normalized so that a uniform
 * scale of the atlas is 1), "ConformalDistortion" (ratio of the singular values, 1 = angles
 * kept) and "AreaDistortion" (max(r, 1/r) of the normalized area ratio, 1 = areas kept); field
 * data with the totals ("AtlasL2Stretch", "AtlasLinfStretch", "AtlasConformalDistortion",
 * "AtlasAreaDistortion", "AtlasUtilization", "AtlasChartCount", "AtlasFlippedTriangles",
 * "AtlasOverlappingTrianglePairs", "AtlasGutterTexels", "AtlasTexelsPerUnit", "AtlasNormalDeviation", the repair counts)
 * and per-chart arrays (one tuple per chart: "ChartL2Stretch", "ChartLinfStretch",
 * "ChartConformalDistortion", "ChartAreaDistortion", "ChartSurfaceArea", "ChartTriangleCount").
 *
 * Distributed runs (one piece of several, pvbatch with MPI): every rank sends its polygons and
 * strips (ghost cells dropped, so each cell comes once) to every rank, the pieces are appended in
 * rank order and the copies of their shared boundary points joined (the k-th point at a position
 * on one rank with the k-th at that position on the others, exact coordinates; coincident points
 * within one piece are left to MergeCoincidentPoints, as in a serial run), and every rank
 * computes the same atlas of that whole surface; each rank then keeps the triangles of its own
 * piece, with their texture coordinates and chart ids, and the field data of the whole atlas.
 * The atlas is the serial atlas of the pieces' union in rank order: it equals the serial run's
 * when the serial cell order is the pieces' order (as for ParaView's structured sources cut into
 * slabs); for pieces redistributed in another order the charts may be numbered and grown
 * differently, though still the same on every rank. Memory: every rank holds the whole surface
 * twice (the gathered pieces and the merged copy) besides the atlas's own work, and the atlas is
 * computed once per rank, so it gains no speed from the ranks. Ghost levels asked for downstream
 * are not given.
 */
#ifndef vtkTxkTextureAtlas_h
#define vtkTxkTextureAtlas_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkTxkFiltersAtlasModule.h"

class VTKTXKFILTERSATLAS_EXPORT vtkTxkTextureAtlas : public vtkPolyDataAlgorithm
{
public:
  static vtkTxkTextureAtlas* New();
  vtkTypeMacro(vtkTxkTextureAtlas, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Largest angle in degrees between a triangle's normal and its chart's mean normal (55).
  /// Where the gutters cost little (a few large charts), charts grown with an angle 1.375 times
  /// smaller are tried as well and the set that packs denser is kept (field "AtlasNormalDeviation").
  vtkSetClampMacro(MaxNormalDeviation, double, 0.1, 179.0);
  vtkGetMacro(MaxNormalDeviation, double);
  ///@}

  ///@{
  /// At most this many charts (0: no limit): the normal limit is widened (x1.5 each time, up to
  /// 179 degrees) until the flattened and merged charts are no more, and the fewest found are
  /// kept. Wide charts are split again where they are not disks, flip or stretch past
  /// MaxChartStretch, so where that is not enough the smallest charts merge into a neighbour,
  /// whatever the gutters cost, while each union is a disk that flattens without flips within
  /// MaxChartStretch (see txk/Atlas.h). A warning says when the count is still not reached
  /// (each connected piece needs a chart, a closed one two). Each wider limit is flattened in
  /// full: from 55 degrees up to four flattenings in all, more from a smaller
  /// MaxNormalDeviation. Long charts are cut into fewer, longer pieces to stay within it.
  vtkSetClampMacro(MaxCharts, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaxCharts, int);
  ///@}

  ///@{
  /// Largest chart area in the mesh's units (0: no limit); merged and attached charts keep it
  /// too, as they keep MaxChartTriangles.
  vtkSetClampMacro(MaxChartArea, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaxChartArea, double);
  ///@}

  ///@{
  /// Most triangles in a chart (0: no limit; 20000 by default: the sparse factorization of a
  /// chart costs more than linearly in its size, so the limit keeps big meshes linear).
  vtkSetClampMacro(MaxChartTriangles, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaxChartTriangles, int);
  ///@}

  ///@{
  /// As-rigid-as-possible iterations refining every chart's conformal map (0, off): each
  /// moves the map from keeping angles toward keeping lengths (lower L2 and Linf stretch and
  /// area distortion, higher conformal distortion); a refinement that would flip or overlap a
  /// triangle, or raise the chart's L2 or Linf stretch, is not kept. 10 iterations make the
  /// flattening about 1.5 times as long.
  vtkSetClampMacro(RigidIterations, int, 0, 1000);
  vtkGetMacro(RigidIterations, int);
  ///@}

  ///@{
  /// Largest L2 stretch of a flattened chart (1.5; 0: no limit, else at least 1): a chart
  /// stretched further (a conformal map shrinks parts of a chart far from flat, as charts grown
  /// with a wide normal limit or for MaxCharts are) is split in two and its pieces flattened
  /// again; a small chart attached to a neighbour grows by no more (where the neighbour's map
  /// widens their shared edges).
  vtkSetMacro(MaxChartStretch, double);
  vtkGetMacro(MaxChartStretch, double);
  ///@}

  ///@{
  /// Whether flattened charts are merged with their neighbours, and small charts attached to a
  /// larger neighbour, where the charts' gutters take a large share of the atlas (on): fewer
  /// charts and a denser atlas for a little more distortion, bounded by MergeMaxStretch (the
  /// L2 stretch of a merged chart or of the attached triangles, 1.04, and never above
  /// MaxChartStretch) and MergeMaxLinf (the
  /// Linf stretch of each of their triangles, 2). Off, the charts stay as flattened.
  vtkSetMacro(MergeCharts, bool);
  vtkGetMacro(MergeCharts, bool);
  vtkBooleanMacro(MergeCharts, bool);
  vtkSetClampMacro(MergeMaxStretch, double, 1.0, 100.0);
  vtkGetMacro(MergeMaxStretch, double);
  vtkSetClampMacro(MergeMaxLinf, double, 1.0, 1000.0);
  vtkGetMacro(MergeMaxLinf, double);
  ///@}

  ///@{
  /// Whether sharp edges (dihedral angle above FeatureAngle degrees, default 60) are chart
  /// boundaries (off). At 0 every edge that is not flat is (within rounding: 1e-4 degrees).
  vtkSetMacro(RespectFeatureEdges, bool);
  vtkGetMacro(RespectFeatureEdges, bool);
  vtkBooleanMacro(RespectFeatureEdges, bool);
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// A one-component cell array (e.g. material ids) whose changes are chart boundaries (none):
  /// values of any type, compared exactly (every NaN one value).
  vtkSetStringMacro(MaterialArrayName);
  vtkGetStringMacro(MaterialArrayName);
  ///@}

  ///@{
  /// Texels along each side of the square texture the atlas is packed for (1024).
  vtkSetClampMacro(Resolution, int, 8, 65536);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /// The packer's finest working grid in cells per side (1024): charts are placed to the texel
  /// up to that Resolution, to Resolution / MaxPackingGrid texels above it. Raising it with a
  /// Resolution above 1024 packs denser (measured at 4096: the Wuson 74.6% -> 76.0% in 0.05 ->
  /// 0.22 s, the 100k bumpy sphere 76.0% -> 78.8% in 0.42 -> 0.55 s); the cost grows faster
  /// than the cells with many small charts (a head MRI isosurface's 9,705 charts: 58.8% ->
  /// 65.8% in about 14 -> 66 s). Lowering it trades density for speed (at 1024, one thread:
  /// the Wuson 71.1% in 0.068 s, 69.1% in 0.046 s at 512, 67.1% in 0.031 s at 256).
  vtkSetClampMacro(MaxPackingGrid, int, 128, 16384);
  vtkGetMacro(MaxPackingGrid, int);
  ///@}

  ///@{
  /// Mip levels below level 0 the gutter must survive (2): the gutter is 2^MipLevels texels.
  vtkSetClampMacro(MipLevels, int, 0, 10);
  vtkGetMacro(MipLevels, int);
  ///@}

  ///@{
  /// The gutter in level-0 texels; negative (default -1): 2^MipLevels.
  vtkSetMacro(GutterTexels, double);
  vtkGetMacro(GutterTexels, double);
  ///@}

  ///@{
  /// Whether points at exactly the same position are one point for charting (on): off, a
  /// mesh with split points is charted along every split (a triangle soup, triangle by
  /// triangle), as its connectivity says.
  vtkSetMacro(MergeCoincidentPoints, bool);
  vtkGetMacro(MergeCoincidentPoints, bool);
  vtkBooleanMacro(MergeCoincidentPoints, bool);
  ///@}

  ///@{
  /// Rotate charts for a tight packing (on).
  vtkSetMacro(RotateCharts, bool);
  vtkGetMacro(RotateCharts, bool);
  vtkBooleanMacro(RotateCharts, bool);
  ///@}

  ///@{
  /// Results of the last update: normalized L2 and Linf stretch, utilization, chart count,
  /// flipped triangles and overlapping triangle pairs (all 0 after a failed update).
  vtkGetMacro(L2Stretch, double);
  vtkGetMacro(LinfStretch, double);
  vtkGetMacro(Utilization, double);
  vtkGetMacro(NumberOfCharts, int);
  vtkGetMacro(NumberOfFlippedTriangles, vtkIdType);
  vtkGetMacro(NumberOfOverlaps, vtkIdType);
  ///@}

protected:
  vtkTxkTextureAtlas();
  ~vtkTxkTextureAtlas() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTxkTextureAtlas(const vtkTxkTextureAtlas&) = delete;
  void operator=(const vtkTxkTextureAtlas&) = delete;

  double MaxNormalDeviation = 55.0;
  int MaxCharts = 0;
  double MaxChartArea = 0.0;
  int MaxChartTriangles = 20000;
  int RigidIterations = 0;
  double MaxChartStretch = 1.5;
  bool MergeCharts = true;
  double MergeMaxStretch = 1.04;
  double MergeMaxLinf = 2.0;
  bool RespectFeatureEdges = false;
  double FeatureAngle = 60.0;
  char* MaterialArrayName = nullptr;
  int Resolution = 1024;
  int MaxPackingGrid = 1024;
  int MipLevels = 2;
  double GutterTexels = -1.0;
  bool RotateCharts = true;
  bool MergeCoincidentPoints = true;

  double L2Stretch = 0.0;
  double LinfStretch = 0.0;
  double Utilization = 0.0;
  int NumberOfCharts = 0;
  vtkIdType NumberOfFlippedTriangles = 0;
  vtkIdType NumberOfOverlaps = 0;
};

#endif
