// Distortion, utilization and overlap measures of a parameterization (txk/Atlas.h).
#include "txk/Atlas.h"

#include "AtlasInternal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace txk
{
namespace atlas
{
namespace
{

// Area of a triangle clipped to the unit square (Sutherland-Hodgman on 4 sides).
double ClippedArea(const double* uv, const SeamIndex* tri)
{
  std::vector<std::array<double, 2>> polygon = { { uv[2 * tri[0]], uv[2 * tri[0] + 1] },
    { uv[2 * tri[1]], uv[2 * tri[1] + 1] }, { uv[2 * tri[2]], uv[2 * tri[2] + 1] } };
  for (int side = 0; side < 4 && !polygon.empty(); ++side)
  {
    const int axis = side % 2;
    const bool keepAbove = side < 2; // x >= 0, y >= 0, then x <= 1, y <= 1
    const double bound = keepAbove ? 0.0 : 1.0;
    auto inside = [&](const std::array<double, 2>& p) {
      return keepAbove ? p[axis] >= bound : p[axis] <= bound;
    };
    std::vector<std::array<double, 2>> out;
    for (std::size_t i = 0; i < polygon.size(); ++i)
    {
      const auto& a = polygon[i];
      const auto& b = polygon[(i + 1) % polygon.size()];
      if (inside(a))
      {
        out.push_back(a);
      }
      if (inside(a) != inside(b))
      {
        const double t = (bound - a[axis]) / (b[axis] - a[axis]);
        out.push_back({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) });
      }
    }
    polygon.swap(out);
  }
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
  {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    area += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * std::abs(area);
}

} // namespace

// Separating-axis test on the six edge normals; touching counts as separated.
bool InteriorsIntersect(const double* uv, const SeamIndex* a, const SeamIndex* b)
{
  double pa[3][2], pb[3][2];
  double largest = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    pa[k][0] = uv[2 * a[k]];
    pa[k][1] = uv[2 * a[k] + 1];
    pb[k][0] = uv[2 * b[k]];
    pb[k][1] = uv[2 * b[k] + 1];
    largest = std::max({ largest, std::abs(pa[k][0]), std::abs(pa[k][1]), std::abs(pb[k][0]),
      std::abs(pb[k][1]) });
  }
  // Corners near the end of the double range: the projections below (corner times edge) would
  // overflow. Scaling by a power of two changes no comparison (it is exact, but for corners
  // 2^-1000 times smaller than the largest, which round to 0 beside it anyway).
  if (largest > 0x1p500)
  {
    int exponent = 0;
    std::frexp(largest, &exponent);
    for (int k = 0; k < 3; ++k)
    {
      for (int axis = 0; axis < 2; ++axis)
      {
        pa[k][axis] = std::ldexp(pa[k][axis], -exponent);
        pb[k][axis] = std::ldexp(pb[k][axis], -exponent);
      }
    }
    largest = std::ldexp(largest, -exponent);
  }
  // Relative to a corner, so that the tolerance below is relative to the pair's size and not
  // to its distance from the origin (at uv 1e7 it hid overlaps 1e-2 deep): the corners'
  // rounding, a few ulps of the largest coordinate, is all that distance adds.
  const double originU = pa[0][0], originV = pa[0][1];
  for (int k = 0; k < 3; ++k)
  {
    pa[k][0] -= originU;
    pa[k][1] -= originV;
    pb[k][0] -= originU;
    pb[k][1] -= originV;
  }
  const double rounding = 8.0 * std::numeric_limits<double>::epsilon() * largest;
  const double(*tris[2])[2] = { pa, pb };
  for (int which = 0; which < 2; ++which)
  {
    const double(*t)[2] = tris[which];
    for (int k = 0; k < 3; ++k)
    {
      const double nx = -(t[(k + 1) % 3][1] - t[k][1]);
      const double ny = t[(k + 1) % 3][0] - t[k][0];
      const double length = std::hypot(nx, ny);
      if (!(length > 0.0))
      {
        continue;
      }
      double minA = std::numeric_limits<double>::infinity(), maxA = -minA, minB = minA, maxB = -minA;
      for (int j = 0; j < 3; ++j)
      {
        const double da = (pa[j][0] * nx + pa[j][1] * ny) / length;
        const double db = (pb[j][0] * nx + pb[j][1] * ny) / length;
        minA = std::min(minA, da);
        maxA = std::max(maxA, da);
        minB = std::min(minB, db);
        maxB = std::max(maxB, db);
      }
      // Shared edges and points project onto the same values up to rounding.
      const double tolerance =
        1e-9 * std::max({ std::abs(minA), std::abs(maxA), 1e-3 * length }) + rounding;
      if (maxA <= minB + tolerance || maxB <= minA + tolerance)
      {
        return false;
      }
    }
  }
  return true;
}

namespace
{

constexpr double Pi = 3.14159265358979323846;
// A vertex used by at least this many of the triangles searched is a hub: see HubPairs.
constexpr SeamIndex HubValence = 32;
// Cones narrower than this (radians) are left to the pair tests.
constexpr double MinHubConeAngle = 1e-6;
// Cones overlapping by less than this (radians) touch: the pair tests' relative tolerance.
constexpr double ConeTolerance = 1e-9;

// A triangle's corner at a hub spans a cone: the angles of its two edges from there, from the
// first to the second counter-clockwise (under half a turn).
struct Cone
{
  double Start, End;
  SeamIndex Triangle;
};

// Triangles sharing a corner overlap exactly when their cones there overlap: each lies in its
// cone and covers the cone near the corner. So the pairs among a hub's triangles (a fan of a
// thousand, a cylinder's cap) come from sorting their cones, not from testing every pair of
// them, which every cell near the hub would otherwise do.
void HubPairs(std::vector<Cone>& cones, std::vector<std::array<SeamIndex, 2>>& found)
{
  // A cone past +pi is also entered turned back by a full turn, so that intervals on a line
  // cover the circle.
  const std::size_t n = cones.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (cones[i].End > Pi)
    {
      const Cone turned{ cones[i].Start - 2.0 * Pi, cones[i].End - 2.0 * Pi, cones[i].Triangle };
      cones.push_back(turned);
    }
  }
  std::sort(cones.begin(), cones.end(), [](const Cone& a, const Cone& b) {
    return a.Start != b.Start ? a.Start < b.Start : a.Triangle < b.Triangle;
  });
  std::vector<Cone> open;
  for (const Cone& cone : cones)
  {
    open.erase(std::remove_if(open.begin(), open.end(),
                 [&cone](const Cone& o) { return o.End <= cone.Start + ConeTolerance; }),
      open.end());
    for (const Cone& o : open)
    {
      if (o.Triangle != cone.Triangle)
      {
        found.push_back(
          { std::min(o.Triangle, cone.Triangle), std::max(o.Triangle, cone.Triangle) });
      }
    }
    open.push_back(cone);
  }
}

} // namespace

SeamIndex FindOverlaps(const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles,
  std::vector<std::array<SeamIndex, 2>>* pairs)
{
  // Atlases without overlaps are mostly proved so, at a cost that the shapes do not change.
  if (numberOfTriangles < 2 || ProvedOverlapFree(uv, numberOfTriangles, triangles))
  {
    return 0;
  }
  return SearchOverlaps(uv, numberOfTriangles, triangles, pairs);
}

SeamIndex SearchOverlaps(const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles,
  std::vector<std::array<SeamIndex, 2>>* pairs)
{
  if (numberOfTriangles < 2)
  {
    return 0;
  }
  const auto n = static_cast<std::size_t>(numberOfTriangles);
  std::vector<PlaneBox> boxes(n);
  std::vector<double> signedAreas(n);
  PlaneBox all;
  double area = 0.0;
  SeamIndex numVertices = 0;
  for (std::size_t t = 0; t < n; ++t)
  {
    const PlaneBox b = TriangleBox(uv, triangles + 3 * t);
    boxes[t] = b;
    all.Add(b);
    signedAreas[t] = SignedUVArea(uv, triangles + 3 * t);
    area += std::abs(signedAreas[t]);
    numVertices = std::max({ numVertices, triangles[3 * t] + 1, triangles[3 * t + 1] + 1,
      triangles[3 * t + 2] + 1 });
  }
  if (!(std::isfinite(all.MinU) && std::isfinite(all.MaxU) && std::isfinite(all.MinV) &&
        std::isfinite(all.MaxV)))
  {
    return 0;
  }

  // Hubs: each triangle with an area joins the group of its corner used most, when that is a
  // hub, and the pairs within a group are found from their cones (HubPairs). Every other pair
  // is tested on the grid below.
  std::vector<SeamIndex> valence(static_cast<std::size_t>(numVertices), 0);
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    ++valence[triangles[i]];
  }
  std::vector<SeamIndex> group(n, -1);
  std::vector<std::array<SeamIndex, 2>> found;
  {
    std::vector<std::vector<Cone>> conesOf;
    std::vector<SeamIndex> hubIndex(static_cast<std::size_t>(numVertices), -1);
    for (std::size_t t = 0; t < n; ++t)
    {
      const SeamIndex* tri = triangles + 3 * t;
      int corner = 0;
      for (int k = 1; k < 3; ++k)
      {
        const SeamIndex v = tri[k], best = tri[corner];
        if (valence[v] > valence[best] || (valence[v] == valence[best] && v < best))
        {
          corner = k;
        }
      }
      const double signedArea = signedAreas[t];
      if (valence[tri[corner]] < HubValence || signedArea == 0.0)
      {
        continue;
      }
      const double* h = uv + 2 * tri[corner];
      const double* p = uv + 2 * tri[(corner + 1) % 3];
      const double* q = uv + 2 * tri[(corner + 2) % 3];
      double first[2] = { p[0] - h[0], p[1] - h[1] }, second[2] = { q[0] - h[0], q[1] - h[1] };
      if (signedArea < 0.0)
      {
        std::swap(first, second); // a flipped triangle's interior turns the other way
      }
      const double width = std::atan2(first[0] * second[1] - first[1] * second[0],
        first[0] * second[0] + first[1] * second[1]);
      if (!(width >= MinHubConeAngle && width < Pi))
      {
        continue;
      }
      SeamIndex& hub = hubIndex[tri[corner]];
      if (hub < 0)
      {
        hub = static_cast<SeamIndex>(conesOf.size());
        conesOf.emplace_back();
      }
      const double start = std::atan2(first[1], first[0]);
      conesOf[hub].push_back({ start, start + width, static_cast<SeamIndex>(t) });
      group[t] = hub;
    }
    for (std::vector<Cone>& cones : conesOf)
    {
      HubPairs(cones, found);
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
  }

  // The grid: cells about the size of a mean triangle, at most ~4 per triangle overall, in half
  // uv units (finite uvs near both ends of the double range make a box wider than the range, but
  // not half as wide). Each triangle is entered in the cells its area touches, row by row (a
  // long sliver in a few cells per row, not in every cell of its box), and a pair is tested in
  // the first cell, in row order, that both are in.
  const double width = std::max(0.5 * all.MaxU - 0.5 * all.MinU, 1e-300);
  const double height = std::max(0.5 * all.MaxV - 0.5 * all.MinV, 1e-300);
  const double maxCells = 4.0 * static_cast<double>(numberOfTriangles) + 16.0;
  double cell = std::sqrt(std::max(0.5 * area / numberOfTriangles, 1e-300));
  cell = std::max(cell, std::sqrt(width * height / maxCells));
  const auto nx = static_cast<SeamIndex>(std::clamp(std::ceil(width / cell), 1.0, maxCells));
  const auto ny = static_cast<SeamIndex>(std::clamp(std::ceil(height / cell), 1.0, maxCells));
  // Grid coordinates (cells); indices clamped before the conversion, so that an infinite cell
  // size gives 0 and no value out of range is converted.
  auto gridX = [&](double u) { return (0.5 * u - 0.5 * all.MinU) / cell; };
  auto gridY = [&](double v) { return (0.5 * v - 0.5 * all.MinV) / cell; };
  auto index = [](double g, SeamIndex cells) {
    return static_cast<SeamIndex>(std::clamp(std::floor(g), 0.0, static_cast<double>(cells - 1)));
  };
  // Per triangle, its first row and per row the first and last column it touches.
  std::vector<SeamIndex> firstRow(n), rangeStart(n + 1, 0);
  std::vector<std::array<SeamIndex, 2>> ranges;
  ranges.reserve(2 * n);
  for (std::size_t t = 0; t < n; ++t)
  {
    const SeamIndex* tri = triangles + 3 * t;
    double gx[3], gy[3];
    for (int k = 0; k < 3; ++k)
    {
      gx[k] = gridX(uv[2 * tri[k]]);
      gy[k] = gridY(uv[2 * tri[k] + 1]);
    }
    const SeamIndex rowLow = index(std::min({ gy[0], gy[1], gy[2] }), ny);
    const SeamIndex rowHigh = index(std::max({ gy[0], gy[1], gy[2] }), ny);
    const SeamIndex columnLow = index(std::min({ gx[0], gx[1], gx[2] }), nx);
    const SeamIndex columnHigh = index(std::max({ gx[0], gx[1], gx[2] }), nx);
    firstRow[t] = rowLow;
    if (rowHigh - rowLow <= 1 || columnHigh - columnLow <= 1)
    {
      // Two rows or columns at most: its box's cells are few, and the most a cut could spare.
      for (SeamIndex row = rowLow; row <= rowHigh; ++row)
      {
        ranges.push_back({ columnLow, columnHigh });
      }
      rangeStart[t + 1] = static_cast<SeamIndex>(ranges.size());
      continue;
    }
    for (SeamIndex row = rowLow; row <= rowHigh; ++row)
    {
      // The triangle within the row's strip (the first and last rows reach to the grid's edge):
      // its u extent is reached at corners inside the strip or where edges cross its lines.
      const double inf = std::numeric_limits<double>::infinity();
      const double y0 = row == 0 ? -inf : static_cast<double>(row);
      const double y1 = row == ny - 1 ? inf : row + 1.0;
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (int k = 0; k < 3; ++k)
      {
        const int next = (k + 1) % 3;
        if (gy[k] >= y0 && gy[k] <= y1)
        {
          low = std::min(low, gx[k]);
          high = std::max(high, gx[k]);
        }
        for (const double y : { y0, y1 })
        {
          if ((gy[k] - y) * (gy[next] - y) < 0.0)
          {
            const double x = gx[k] + (y - gy[k]) / (gy[next] - gy[k]) * (gx[next] - gx[k]);
            low = std::min(low, x);
            high = std::max(high, x);
          }
        }
      }
      if (!(low <= high))
      {
        low = std::min({ gx[0], gx[1], gx[2] }); // rounding missed the strip: its whole box
        high = std::max({ gx[0], gx[1], gx[2] });
      }
      // Widened by far more than the rounding of the crossings: a point in the triangle is in
      // one of its cells.
      const double slack = 1e-7 * (1.0 + std::max(std::abs(low), std::abs(high)));
      ranges.push_back({ index(low - slack, nx), index(high + slack, nx) });
    }
    rangeStart[t + 1] = static_cast<SeamIndex>(ranges.size());
  }
  // Cells' members, in the order of their groups (no group first), so that a cell's members of
  // one group stand together and their pairs are skipped as a block.
  std::vector<SeamIndex> order(n);
  std::iota(order.begin(), order.end(), SeamIndex{ 0 });
  if (std::any_of(group.begin(), group.end(), [](SeamIndex g) { return g >= 0; }))
  {
    std::stable_sort(order.begin(), order.end(),
      [&group](SeamIndex a, SeamIndex b) { return group[a] < group[b]; });
  }
  std::vector<SeamIndex> start(static_cast<std::size_t>(nx * ny + 1), 0);
  for (std::size_t t = 0; t < n; ++t)
  {
    for (SeamIndex r = rangeStart[t]; r < rangeStart[t + 1]; ++r)
    {
      const SeamIndex row = firstRow[t] + (r - rangeStart[t]);
      for (SeamIndex x = ranges[r][0]; x <= ranges[r][1]; ++x)
      {
        ++start[row * nx + x + 1];
      }
    }
  }
  for (std::size_t k = 1; k < start.size(); ++k)
  {
    start[k] += start[k - 1];
  }
  std::vector<SeamIndex> fill(start.begin(), start.end() - 1);
  std::vector<SeamIndex> members(static_cast<std::size_t>(start.back()));
  for (const SeamIndex t : order)
  {
    for (SeamIndex r = rangeStart[t]; r < rangeStart[t + 1]; ++r)
    {
      const SeamIndex row = firstRow[t] + (r - rangeStart[t]);
      for (SeamIndex x = ranges[r][0]; x <= ranges[r][1]; ++x)
      {
        members[fill[row * nx + x]++] = t;
      }
    }
  }
  // Whether (x, y) is the first cell, in row order, that both triangles are in.
  auto firstShared = [&](SeamIndex a, SeamIndex b, SeamIndex x, SeamIndex y) {
    for (SeamIndex row = std::max(firstRow[a], firstRow[b]); row <= y; ++row)
    {
      const auto& ra = ranges[rangeStart[a] + (row - firstRow[a])];
      const auto& rb = ranges[rangeStart[b] + (row - firstRow[b])];
      const SeamIndex from = std::max(ra[0], rb[0]);
      if (from <= std::min(ra[1], rb[1]))
      {
        return row == y && from == x;
      }
    }
    return false;
  };
  SeamIndex count = 0;
  auto report = [&](SeamIndex a, SeamIndex b) {
    ++count;
    if (pairs)
    {
      pairs->push_back({ std::min(a, b), std::max(a, b) });
    }
  };
  for (const auto& pair : found)
  {
    report(pair[0], pair[1]);
  }
  for (SeamIndex y = 0; y < ny; ++y)
  {
    for (SeamIndex x = 0; x < nx; ++x)
    {
      const SeamIndex begin = start[y * nx + x], end = start[y * nx + x + 1];
      SeamIndex blockEnd = begin; // end of the current member's group block
      for (SeamIndex i = begin; i < end; ++i)
      {
        const SeamIndex a = members[i];
        if (i >= blockEnd)
        {
          blockEnd = i + 1;
          while (group[a] >= 0 && blockEnd < end && group[members[blockEnd]] == group[a])
          {
            ++blockEnd;
          }
        }
        // Pairs within a group came from their cones.
        for (SeamIndex j = group[a] >= 0 ? blockEnd : i + 1; j < end; ++j)
        {
          const SeamIndex b = members[j];
          if (boxes[a].Apart(boxes[b]) || !firstShared(a, b, x, y))
          {
            continue;
          }
          if (InteriorsIntersect(uv, triangles + 3 * a, triangles + 3 * b))
          {
            report(a, b);
          }
        }
      }
    }
  }
  return count;
}

} // namespace atlas

AtlasEvaluation EvaluateAtlas(SeamIndex numberOfVertices, const double* vertexPoints,
  const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles,
  const std::int32_t* chartOfTriangle)
{
  AtlasEvaluation eval;
  const auto n = static_cast<std::size_t>(std::max<SeamIndex>(0, numberOfTriangles));
  eval.Triangles.resize(n);
  std::vector<double> surface(n), flat(n), gammaMax(n), gammaMin(n);
  // Chart ids index eval.Charts: one outside [0, numberOfTriangles) (more charts than triangles
  // cannot be) counts as no chart, which bounds the memory by the input.
  auto chartOf = [&](std::size_t t) -> std::int32_t {
    const std::int32_t id = chartOfTriangle ? chartOfTriangle[t] : -1;
    return id >= 0 && static_cast<std::size_t>(id) < n ? id : -1;
  };
  std::int32_t numCharts = 0;
  // A triangle with an index out of range or a non-finite corner is not evaluated: no uv area
  // (so it counts as flipped), infinite distortion, and no part in the sums or the overlaps.
  std::vector<SeamIndex> usable; // the evaluated triangles' corners, for the overlap search
  std::vector<SeamIndex> usableTriangle;
  usable.reserve(3 * n);
  usableTriangle.reserve(n);
  for (std::size_t t = 0; t < n; ++t)
  {
    const SeamIndex* tri = triangles + 3 * t;
    bool valid = true;
    for (int k = 0; k < 3 && valid; ++k)
    {
      valid = tri[k] >= 0 && tri[k] < numberOfVertices && std::isfinite(uv[2 * tri[k]]) &&
        std::isfinite(uv[2 * tri[k] + 1]) && std::isfinite(vertexPoints[3 * tri[k]]) &&
        std::isfinite(vertexPoints[3 * tri[k] + 1]) && std::isfinite(vertexPoints[3 * tri[k] + 2]);
    }
    numCharts = std::max(numCharts, chartOf(t) + 1);
    if (!valid)
    {
      flat[t] = 0.0;
      continue;
    }
    const double* q[3] = { vertexPoints + 3 * tri[0], vertexPoints + 3 * tri[1], vertexPoints + 3 * tri[2] };
    const double s[3] = { uv[2 * tri[0]], uv[2 * tri[1]], uv[2 * tri[2]] };
    const double r[3] = { uv[2 * tri[0] + 1], uv[2 * tri[1] + 1], uv[2 * tri[2] + 1] };
    const double signedArea = 0.5 * ((s[1] - s[0]) * (r[2] - r[0]) - (s[2] - s[0]) * (r[1] - r[0]));
    // Finite corners whose uv extent overflows (near both ends of the double range): no
    // difference of two corners could be trusted.
    const bool extentFinite =
      std::isfinite(std::max({ s[0], s[1], s[2] }) - std::min({ s[0], s[1], s[2] })) &&
      std::isfinite(std::max({ r[0], r[1], r[2] }) - std::min({ r[0], r[1], r[2] }));
    double e1[3], e2[3], cross[3];
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = q[1][k] - q[0][k];
      e2[k] = q[2][k] - q[0][k];
    }
    cross[0] = e1[1] * e2[2] - e1[2] * e2[1];
    cross[1] = e1[2] * e2[0] - e1[0] * e2[2];
    cross[2] = e1[0] * e2[1] - e1[1] * e2[0];
    surface[t] = 0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    if (!(extentFinite && std::isfinite(signedArea) && std::isfinite(surface[t])))
    {
      flat[t] = surface[t] = 0.0; // finite corners, but an extent or an area that overflows
      continue;
    }
    flat[t] = signedArea;
    usable.insert(usable.end(), tri, tri + 3);
    usableTriangle.push_back(static_cast<SeamIndex>(t));
    if (!(signedArea > 0.0))
    {
      continue;
    }
    // Partial derivatives of the surface point with respect to s and t (Sander et al.), from
    // the edge vectors: the corners themselves would cancel far from the origin (a triangle
    // 1e10 away lost four digits of its conformal distortion).
    double ds[3], dt[3];
    for (int k = 0; k < 3; ++k)
    {
      ds[k] = (e1[k] * (r[2] - r[0]) - e2[k] * (r[1] - r[0])) / (2.0 * signedArea);
      dt[k] = (e2[k] * (s[1] - s[0]) - e1[k] * (s[2] - s[0])) / (2.0 * signedArea);
    }
    const double a = ds[0] * ds[0] + ds[1] * ds[1] + ds[2] * ds[2];
    const double b = ds[0] * dt[0] + ds[1] * dt[1] + ds[2] * dt[2];
    const double c = dt[0] * dt[0] + dt[1] * dt[1] + dt[2] * dt[2];
    const double root = std::sqrt((a - c) * (a - c) + 4.0 * b * b);
    gammaMax[t] = std::sqrt(0.5 * (a + c + root));
    gammaMin[t] = std::sqrt(std::max(0.0, 0.5 * (a + c - root)));
  }
  double sumSurface = 0.0, sumFlat = 0.0;
  for (std::size_t t = 0; t < n; ++t)
  {
    if (flat[t] > 0.0)
    {
      sumSurface += surface[t];
      sumFlat += flat[t];
    }
    else
    {
      ++eval.Flipped;
    }
    eval.UVArea += std::abs(flat[t]);
  }
  eval.SurfaceArea = sumSurface;
  const double norm = sumSurface > 0.0 ? std::sqrt(sumFlat / sumSurface) : 0.0;
  const double areaNorm = sumSurface > 0.0 ? sumFlat / sumSurface : 0.0;
  const float inf = std::numeric_limits<float>::infinity();
  eval.Charts.resize(static_cast<std::size_t>(numCharts));
  double sumL2 = 0.0, sumConformal = 0.0, sumArea = 0.0;
  for (std::size_t t = 0; t < n; ++t)
  {
    TriangleDistortion& d = eval.Triangles[t];
    const std::int32_t id = chartOf(t);
    AtlasEvaluation::Chart* chart = id >= 0 ? &eval.Charts[id] : nullptr;
    if (chart)
    {
      ++chart->NumberOfTriangles;
    }
    if (!(flat[t] > 0.0))
    {
      d = { inf, inf, inf, inf };
      if (chart)
      {
        chart->Linf = std::numeric_limits<double>::infinity();
      }
      continue;
    }
    const double l2 = std::sqrt(0.5 * (gammaMax[t] * gammaMax[t] + gammaMin[t] * gammaMin[t])) * norm;
    const double linf = gammaMax[t] * norm;
    const double conformal = gammaMin[t] > 0.0 ? gammaMax[t] / gammaMin[t]
                                               : std::numeric_limits<double>::infinity();
    const double ratio = surface[t] / flat[t] * areaNorm;
    const double area = std::max(ratio, 1.0 / ratio);
    d = { static_cast<float>(l2), static_cast<float>(linf), static_cast<float>(conformal),
      static_cast<float>(area) };
    sumL2 += surface[t] * l2 * l2;
    sumConformal += surface[t] * conformal;
    sumArea += surface[t] * area;
    eval.Linf = std::max(eval.Linf, linf);
    eval.MaxConformal = std::max(eval.MaxConformal, conformal);
    if (chart)
    {
      chart->L2 += surface[t] * l2 * l2;
      chart->Conformal += surface[t] * conformal;
      chart->Area += surface[t] * area;
      chart->Linf = std::max(chart->Linf, linf);
      chart->SurfaceArea += surface[t];
      chart->UVArea += flat[t];
    }
  }
  if (sumSurface > 0.0)
  {
    eval.L2 = std::sqrt(sumL2 / sumSurface);
    eval.Conformal = sumConformal / sumSurface;
    eval.Area = sumArea / sumSurface;
  }
  for (auto& chart : eval.Charts)
  {
    if (chart.SurfaceArea > 0.0)
    {
      chart.L2 = std::sqrt(chart.L2 / chart.SurfaceArea);
      chart.Conformal /= chart.SurfaceArea;
      chart.Area /= chart.SurfaceArea;
    }
  }
  for (const SeamIndex t : usableTriangle)
  {
    const SeamIndex* tri = triangles + 3 * t;
    if (flat[t] == 0.0)
    {
      continue;
    }
    bool inside = true;
    for (int k = 0; k < 3; ++k)
    {
      const double u = uv[2 * tri[k]], v = uv[2 * tri[k] + 1];
      inside = inside && u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0;
    }
    eval.Utilization += inside ? std::abs(flat[t]) : atlas::ClippedArea(uv, tri);
  }
  std::vector<std::array<SeamIndex, 2>> pairs;
  eval.OverlappingPairs = atlas::FindOverlaps(
    uv, static_cast<SeamIndex>(usableTriangle.size()), usable.data(), &pairs);
  for (auto& p : pairs)
  {
    p = { usableTriangle[p[0]], usableTriangle[p[1]] };
  }
  if (chartOfTriangle)
  {
    std::vector<std::pair<std::int32_t, std::int32_t>> chartPairs;
    for (const auto& p : pairs)
    {
      const std::int32_t a = chartOfTriangle[p[0]], b = chartOfTriangle[p[1]];
      chartPairs.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(chartPairs.begin(), chartPairs.end());
    eval.OverlappingCharts = static_cast<SeamIndex>(
      std::unique(chartPairs.begin(), chartPairs.end()) - chartPairs.begin());
  }
  else
  {
    eval.OverlappingCharts = eval.OverlappingPairs > 0 ? 1 : 0;
  }
  return eval;
}

} // namespace txk
