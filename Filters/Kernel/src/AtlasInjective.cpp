// A cheap proof that a flattened chart does not overlap itself (ScaleAndCheck's quick path).
#include "AtlasInternal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace txk
{
namespace atlas
{
namespace
{

// Above the rounding error of a difference of two products of differences (Shewchuk's static
// bound for the orientation test is (3 + 16 eps) eps, about 3.3e-16, of the products' sum).
constexpr double RoundingBound = 0x1p-50;
// Below this, products may have lost bits to underflow and the bound no longer holds.
constexpr double SmallestTrusted = 0x1p-900;

// Sign of the cross product (b - a) x (c - a) when rounding cannot have changed it, else 0.
int Side(const double* a, const double* b, const double* c)
{
  const double left = (b[0] - a[0]) * (c[1] - a[1]);
  const double right = (b[1] - a[1]) * (c[0] - a[0]);
  const double magnitude = std::abs(left) + std::abs(right);
  const double det = left - right;
  if (!(magnitude >= SmallestTrusted && magnitude < std::numeric_limits<double>::infinity()))
  {
    return 0;
  }
  const double bound = RoundingBound * magnitude;
  return det > bound ? 1 : (det < -bound ? -1 : 0);
}

// Whether (b - a) . (c - b) is positive beyond rounding.
bool GoesOn(const double* a, const double* b, const double* c)
{
  const double x = (b[0] - a[0]) * (c[0] - b[0]);
  const double y = (b[1] - a[1]) * (c[1] - b[1]);
  const double magnitude = std::abs(x) + std::abs(y);
  return magnitude >= SmallestTrusted && magnitude < std::numeric_limits<double>::infinity() &&
    x + y > RoundingBound * magnitude;
}

// Two boundary edges meet only where they must: nowhere, or at their one shared end point.
bool EdgesApart(const double* uv, std::int32_t a0, std::int32_t a1, std::int32_t b0,
  std::int32_t b1)
{
  auto at = [uv](std::int32_t p) { return uv + 2 * p; };
  if (a1 == b0 || b1 == a0)
  {
    // Consecutive: from the shared point they leave in different directions (not along one
    // line) or go on along it.
    const std::int32_t first = a1 == b0 ? a0 : b0, shared = a1 == b0 ? a1 : a0,
                       last = a1 == b0 ? b1 : a1;
    return Side(at(first), at(shared), at(last)) != 0 || GoesOn(at(first), at(shared), at(last));
  }
  if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1)
  {
    return false; // a point with two outgoing or incoming boundary edges: no simple loop
  }
  // Disjoint segments: one lies strictly on one side of the other's line.
  const int b0Side = Side(at(a0), at(a1), at(b0)), b1Side = Side(at(a0), at(a1), at(b1));
  if (b0Side != 0 && b0Side == b1Side)
  {
    return true;
  }
  const int a0Side = Side(at(b0), at(b1), at(a0)), a1Side = Side(at(b0), at(b1), at(a1));
  return a0Side != 0 && a0Side == a1Side;
}

} // namespace

bool ProvedInjective(const double* uv, const std::array<std::int32_t, 3>* triangles,
  std::size_t numberOfTriangles, const std::vector<std::int32_t>& boundaryStarts,
  const std::vector<std::int32_t>& boundaryEnds)
{
  const std::size_t edges = boundaryStarts.size();
  if (edges < 3 || boundaryEnds.size() != edges)
  {
    return false;
  }
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const auto& tri = triangles[t];
    if (Side(uv + 2 * tri[0], uv + 2 * tri[1], uv + 2 * tri[2]) != 1)
    {
      return false;
    }
  }
  // Sweep along u over the edges' boxes: only edges whose u ranges meet are compared (boxes
  // apart, even touching ones counted as meeting, are exactly apart).
  struct Span
  {
    double MinU, MaxU, MinV, MaxV;
    std::int32_t Start, End;
  };
  std::vector<Span> spans(edges);
  for (std::size_t e = 0; e < edges; ++e)
  {
    const double* a = uv + 2 * boundaryStarts[e];
    const double* b = uv + 2 * boundaryEnds[e];
    spans[e] = { std::min(a[0], b[0]), std::max(a[0], b[0]), std::min(a[1], b[1]),
      std::max(a[1], b[1]), boundaryStarts[e], boundaryEnds[e] };
  }
  std::sort(spans.begin(), spans.end(),
    [](const Span& x, const Span& y) { return x.MinU < y.MinU; });
  // A boundary whose edges share u ranges (long parallel sides) compares nearly every pair:
  // past this budget the pair search (FindOverlaps) is the cheaper answer.
  std::size_t budget = 64 * edges + 1024;
  std::vector<std::size_t> active;
  for (std::size_t e = 0; e < edges; ++e)
  {
    const Span& span = spans[e];
    std::size_t kept = 0;
    for (const std::size_t other : active)
    {
      const Span& o = spans[other];
      if (o.MaxU < span.MinU)
      {
        continue; // no later edge reaches back to it either
      }
      active[kept++] = other;
      if (budget-- == 0)
      {
        return false;
      }
      if (o.MaxV < span.MinV || span.MaxV < o.MinV)
      {
        continue;
      }
      if (!EdgesApart(uv, o.Start, o.End, span.Start, span.End))
      {
        return false;
      }
    }
    active.resize(kept);
    active.push_back(e);
  }
  return true;
}

} // namespace atlas
} // namespace txk
