// Pieces of ComputeAtlas shared between its source files (not installed).
#ifndef txk_AtlasInternal_h
#define txk_AtlasInternal_h

#include "txk/Atlas.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace txk
{
namespace atlas
{

using Vec3 = glm::dvec3;

// The axis-aligned box around the points added to it.
struct PlaneBox
{
  double MinU = std::numeric_limits<double>::infinity(), MaxU = -MinU;
  double MinV = MinU, MaxV = -MinU;

  void Add(double u, double v)
  {
    this->MinU = std::min(this->MinU, u);
    this->MaxU = std::max(this->MaxU, u);
    this->MinV = std::min(this->MinV, v);
    this->MaxV = std::max(this->MaxV, v);
  }
  void Add(const PlaneBox& other)
  {
    this->Add(other.MinU, other.MinV);
    this->Add(other.MaxU, other.MaxV);
  }
  double Width() const { return this->MaxU - this->MinU; }
  double Height() const { return this->MaxV - this->MinV; }
  // No interior point in common (boxes that only touch are apart).
  bool Apart(const PlaneBox& other) const
  {
    return this->MaxU <= other.MinU || other.MaxU <= this->MinU || this->MaxV <= other.MinV ||
      other.MaxV <= this->MinV;
  }
};

// The box around a triangle's uv corners (uv: 2 per vertex; tri: 3 vertex indices).
template <typename Index>
PlaneBox TriangleBox(const double* uv, const Index* tri)
{
  PlaneBox box;
  for (int k = 0; k < 3; ++k)
  {
    box.Add(uv[2 * tri[k]], uv[2 * tri[k] + 1]);
  }
  return box;
}

// A triangle's signed uv area, positive counter-clockwise (uv and tri as for TriangleBox).
template <typename Index>
double SignedUVArea(const double* uv, const Index* tri)
{
  const double* a = uv + 2 * tri[0];
  const double* b = uv + 2 * tri[1];
  const double* c = uv + 2 * tri[2];
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
}

// The kept triangles with their geometry and neighbours across their edges.
struct CleanMesh
{
  SeamIndex NumberOfPoints = 0;
  const double* Points = nullptr;
  std::vector<std::array<SeamIndex, 3>> Triangles;
  std::vector<SeamIndex> InputTriangle; // the input index of each kept triangle
  std::vector<Vec3> Normal;             // unit
  std::vector<Vec3> Centroid;
  std::vector<double> Area;
  // Neighbour across edge k (points k, k+1) of kept triangle t: Neighbour[3t + k], -1 for a cut.
  std::vector<SeamIndex> Neighbour;
  // Per input point, the point it was merged into (MergeCoincidentPoints); empty when none was.
  // Triangles hold merged points; the input's own corners are kept for the output.
  std::vector<SeamIndex> MergedInto;

  Vec3 Point(SeamIndex p) const { return { Points[3 * p], Points[3 * p + 1], Points[3 * p + 2] }; }
  SeamIndex Merged(SeamIndex p) const { return MergedInto.empty() ? p : MergedInto[p]; }
  SeamIndex Size() const { return static_cast<SeamIndex>(Triangles.size()); }
};

// The charts next to chart `self` (triangles `triangles`, chart of each triangle in chartOf) and
// how many edges each shares with it, in order of first meeting, into `shared`.
inline void CountSharedEdges(const CleanMesh& clean, const std::vector<SeamIndex>& triangles,
  const std::vector<std::int32_t>& chartOf, std::int32_t self,
  std::vector<std::pair<std::int32_t, int>>& shared)
{
  shared.clear();
  for (const SeamIndex t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const SeamIndex nb = clean.Neighbour[3 * t + k];
      if (nb < 0 || chartOf[nb] == self)
      {
        continue;
      }
      auto found = std::find_if(shared.begin(), shared.end(),
        [&](const std::pair<std::int32_t, int>& e) { return e.first == chartOf[nb]; });
      if (found == shared.end())
      {
        shared.emplace_back(chartOf[nb], 1);
      }
      else
      {
        ++found->second;
      }
    }
  }
}

// Kept triangle t in its own plane (corner 0 at the origin, corner 1 on the x axis, corner 2
// above it): the gradients of its corners' hat functions there, and its area.
struct Element
{
  double Gx[3], Gy[3], Area;
};
inline Element FlatElementOf(const CleanMesh& clean, SeamIndex t)
{
  const auto& tri = clean.Triangles[t];
  const Vec3 p0 = clean.Point(tri[0]), p1 = clean.Point(tri[1]), p2 = clean.Point(tri[2]);
  const double l01 = glm::length(p1 - p0);
  const Vec3 e1 = (p1 - p0) / l01;
  const Vec3 e2 = glm::normalize(glm::cross(clean.Normal[t], e1));
  const double x[3] = { 0.0, l01, glm::dot(p2 - p0, e1) };
  const double y[3] = { 0.0, 0.0, glm::dot(p2 - p0, e2) };
  const double twiceArea = x[1] * y[2];
  Element element;
  element.Area = 0.5 * twiceArea;
  for (int j = 0; j < 3; ++j)
  {
    // The opposite edge turned by 90 degrees, over twice the area.
    const int a = (j + 1) % 3, b = (j + 2) % 3;
    element.Gx[j] = -(y[b] - y[a]) / twiceArea;
    element.Gy[j] = (x[b] - x[a]) / twiceArea;
  }
  return element;
}

// The least-squares conformal map's normal equations (Levy et al. 2002) over one complex unknown
// f = u + i v per free point. On a triangle the Cauchy-Riemann residuals u_x - v_y and u_y + v_x
// are the real and imaginary parts of sum_j w_j f_j with w_j = Gx_j + i Gy_j, so the energy
// (their squares weighed by the area) is the Hermitian form f^H M f, M_jk = sum Area conj(w_j) w_k.
// The real form has twice the unknowns and four times the entries: assembling and factoring
// this one took 3.0 to 3.4 times less (grid charts of 900 to 14,400 points, SimplicialLDLT
// both), with solutions equal to within 4e-10 of the chart's size.
class ConformalSystem
{
public:
  // An empty system over numFree unknowns.
  void Reset(std::int32_t numFree);
  // Adds a triangle's energy: per corner its unknown, or -1 for a held corner, whose value
  // held[j] then moves to the right-hand side.
  void Add(const Element& element, const std::int32_t unknown[3], const std::complex<double> held[3]);
  // The free values that minimize the energy; false when the factorization fails or a value
  // is not finite.
  bool Solve(std::vector<std::complex<double>>& solution);

private:
  struct Entry
  {
    std::int32_t Row, Column;
    std::complex<double> Value;
    std::int32_t row() const { return this->Row; } // what Eigen's setFromTriplets reads
    std::int32_t col() const { return this->Column; }
    std::complex<double> value() const { return this->Value; }
  };
  std::int32_t NumFree = 0;
  std::vector<Entry> Entries;
  std::vector<std::complex<double>> RightHandSide;
};

// Sander et al.'s stretch of a triangle's flattening, from the Jacobian J of surface to uv
// (element gradients times the corners' uv) with singular values s1 >= s2 (those of uv to
// surface are their inverses): L2^2 = (s1^2 + s2^2) / (2 det^2) and Linf^2 = 1 / s2^2. Both are
// infinite for a flipped or empty triangle. They measure shrinking only (a triangle grown k
// times has L2 1 / k); GrowthSquared = (s1^2 + s2^2) / 2, the same measure of J itself, is
// the growth (k^2 there, infinite too for a flipped or empty triangle).
struct TriangleStretch
{
  double L2Squared, LinfSquared, GrowthSquared;
};
inline TriangleStretch StretchOfTriangle(const Element& element, const double u[3], const double v[3])
{
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    a += u[j] * element.Gx[j];
    b += u[j] * element.Gy[j];
    c += v[j] * element.Gx[j];
    d += v[j] * element.Gy[j];
  }
  const double frobenius = a * a + b * b + c * c + d * d;
  const double det = a * d - b * c;
  if (!(det > 0.0))
  {
    const double inf = std::numeric_limits<double>::infinity();
    return { inf, inf, inf };
  }
  // s2^2 = det^2 / s1^2, with s1^2 the larger root of s^4 - F s^2 + det^2 (no cancellation).
  const double larger =
    0.5 * (frobenius + std::sqrt(std::max(0.0, frobenius * frobenius - 4.0 * det * det)));
  return { frobenius / (2.0 * det * det), larger / (det * det), 0.5 * frobenius };
}

// One flattened chart: its local vertices (the input points they copy), local triangles and uv
// (2 per local vertex, in surface length units before packing, in [0,1]^2 after).
struct FlatChart
{
  std::vector<SeamIndex> Points;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::vector<SeamIndex> InputTriangles; // the input triangle of each local triangle
  std::vector<double> UV;
};

// The chart's uv area: the sum of its uv triangles' unsigned areas.
inline double UVArea(const FlatChart& chart)
{
  double area = 0.0;
  for (const auto& tri : chart.Triangles)
  {
    area += std::abs(SignedUVArea(chart.UV.data(), tri.data()));
  }
  return area;
}

// The box around the chart's uv.
inline PlaneBox UVBox(const FlatChart& chart)
{
  PlaneBox box;
  for (std::size_t i = 0; i + 1 < chart.UV.size(); i += 2)
  {
    box.Add(chart.UV[i], chart.UV[i + 1]);
  }
  return box;
}

// The packer's finest working grid by default, in cells per side (one cell per texel up to
// it): AtlasOptions::MaxPackingGrid.
constexpr int FinestWorkingGrid = 1024;

// Places every chart in [0,1]^2 (see txk/Atlas.h, step 6); their UV are rewritten. Returns the
// level-0 texels per surface unit, or 0 with *error when the charts cannot be packed.
// The finest working grid has min(resolution, finestGrid) cells per side. With maxGrid > 0, a
// quick conservative estimate: one packing order, four scales, on the working grid of
// min(maxGrid, resolution, finestGrid) cells alone (a packing valid on a coarse grid is valid
// on every finer one).
// Long charts: where a chart is so long that it, with its gutter spanning the atlas, keeps the
// scale under 0.9 of a perfect packing's (every texel covered), the charts are also packed
// with the long ones cut across their length (see txk/Atlas.h, step 6), and that set is kept
// when it packs 1% denser (*cutCharts: how many were cut). With maxCharts > 0, the pieces are
// made longer, and so fewer, until the charts are at most that many (or none is cut).
double PackCharts(std::vector<FlatChart>& charts, int resolution, double gutterTexels,
  bool rotate, std::string* error, int maxGrid = 0, int finestGrid = FinestWorkingGrid,
  std::size_t maxCharts = 0, std::size_t* cutCharts = nullptr);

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

// True when the segments a0-a1 and b0-b1 (uv points) are proved to have no point in common: one
// lies strictly on one side of the other's line, beyond rounding.
bool SegmentsStrictlyApart(const double* a0, const double* a1, const double* b0, const double* b1);

// True when the chart's flattening is proved one-to-one: every uv triangle is counter-clockwise
// and the chart's one boundary loop (its half-edge k runs from boundaryStarts[k] to
// boundaryEnds[k]; IsDisk's loop, through each point at most once) is a simple polygon, both
// beyond rounding. Then no two triangles overlap: over a point off the edges lie as many
// triangles, all positive, as the boundary winds around it, which is 0 or 1 for a simple
// loop. False when not proved, for the pair search (SearchOverlaps) to answer. Linear in the
// triangles, O(m log m) in the m boundary edges (a sweep).
bool ProvedInjective(const double* uv, const std::array<std::int32_t, 3>* triangles,
  std::size_t numberOfTriangles, const std::vector<std::int32_t>& boundaryStarts,
  const std::vector<std::int32_t>& boundaryEnds);

// True when it is proved that no two of the triangles (3 indices each into uv, any number of
// charts) have interiors that intersect: every triangle is counter-clockwise beyond rounding,
// each edge is used once, or twice in opposite directions, and the boundary edges form loops
// that neither cross nor touch, around which the boundary winds 0 or 1 times everywhere (an
// annulus's hole runs clockwise inside its outer loop). Then the triangles over a point number
// the boundary's winding around it, at most 1. False when not proved. FindOverlaps' quick path:
// O(n + m log m) for n triangles and m boundary edges, whatever their shapes.
bool ProvedOverlapFree(const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles);

// Pairs of triangles whose uv interiors intersect (see EvaluateAtlas). When pairs is not null
// the overlapping pairs are appended to it. ProvedOverlapFree first, then SearchOverlaps.
SeamIndex FindOverlaps(const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles,
  std::vector<std::array<SeamIndex, 2>>* pairs);

// FindOverlaps' pair search alone: pairs of triangles near each other on a grid, tested with
// InteriorsIntersect, and the pairs of a hub's triangles from their cones. Grows with the
// square of n on long slivers side by side.
SeamIndex SearchOverlaps(const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles,
  std::vector<std::array<SeamIndex, 2>>* pairs);

// The largest L2 stretch of a merged chart or of the triangles attached to a chart:
// MergeMaxStretch, but never above MaxChartStretch, which bounds every flattened chart.
inline double MergeStretchLimit(const AtlasOptions& options)
{
  return options.MaxChartStretch > 0.0 ? std::min(options.MergeMaxStretch, options.MaxChartStretch)
                                       : options.MergeMaxStretch;
}

// The limits every chart keeps however it is made (grown, merged or attached): at most
// MaxChartTriangles triangles and MaxChartArea of surface (0: no limit).
struct ChartLimits
{
  explicit ChartLimits(const AtlasOptions& options)
    : MaxTriangles(options.MaxChartTriangles > 0 ? static_cast<std::size_t>(options.MaxChartTriangles)
                                                 : std::numeric_limits<std::size_t>::max())
    , MaxArea(options.MaxChartArea > 0.0 ? options.MaxChartArea
                                         : std::numeric_limits<double>::infinity())
  {
  }

  // Whether a chart of this many triangles and this much surface stays within both.
  bool Allow(std::size_t triangles, double area) const
  {
    return triangles <= this->MaxTriangles && area <= this->MaxArea;
  }

  // The same for one chart of the triangles of a and b, where their areas are not kept.
  bool AllowUnion(const CleanMesh& clean, const std::vector<SeamIndex>& a,
    const std::vector<SeamIndex>& b) const
  {
    const std::size_t triangles = a.size() + b.size();
    if (triangles > this->MaxTriangles || this->MaxArea == std::numeric_limits<double>::infinity())
    {
      return this->Allow(triangles, 0.0);
    }
    double area = 0.0;
    for (const SeamIndex t : a)
    {
      area += clean.Area[t];
    }
    for (const SeamIndex t : b)
    {
      area += clean.Area[t];
    }
    return this->Allow(triangles, area);
  }

  std::size_t MaxTriangles;
  double MaxArea;
};

// Charts of at most this many triangles are attached to a neighbour (AttachSmallCharts).
constexpr std::size_t AttachMaxTriangles = 128;

// Attaches small flattened charts to a neighbour by extending the neighbour's map over them
// (txk/Atlas.h, step 5, and AtlasAttach.cpp). members[c] lists chart c's kept triangles in the
// order of charts[c].Triangles and chartOf is the chart of each kept triangle: all three follow
// the attachments (attached charts are left empty). cost and gutterShare are the charts'
// packing costs (packingCost) and their ratio to the bare rectangles; unions of at most
// maxTriangles triangles are priced. Returns how many charts were attached.
SeamIndex AttachSmallCharts(const CleanMesh& clean, const AtlasOptions& options,
  std::size_t maxTriangles, std::vector<FlatChart>& charts,
  std::vector<std::vector<SeamIndex>>& members, std::vector<std::int32_t>& chartOf,
  std::vector<double>& cost, std::vector<double>& gutterShare,
  const std::function<double(const FlatChart&, double&)>& packingCost);

} // namespace atlas
} // namespace txk

#endif
