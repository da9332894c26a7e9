// A cheap proof that a flattened chart does not overlap itself (ScaleAndCheck's quick path).
#include "AtlasInternal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <set>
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
bool EdgesApart(const double* uv, SeamIndex a0, SeamIndex a1, SeamIndex b0, SeamIndex b1)
{
  auto at = [uv](SeamIndex p) { return uv + 2 * p; };
  if (a1 == b0 || b1 == a0)
  {
    // Consecutive: from the shared point they leave in different directions (not along one
    // line) or go on along it.
    const SeamIndex first = a1 == b0 ? a0 : b0, shared = a1 == b0 ? a1 : a0,
                    last = a1 == b0 ? b1 : a1;
    return Side(at(first), at(shared), at(last)) != 0 || GoesOn(at(first), at(shared), at(last));
  }
  if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1)
  {
    return false; // a point with two outgoing or incoming boundary edges: no simple loop
  }
  return SegmentsStrictlyApart(at(a0), at(a1), at(b0), at(b1));
}

bool LexicographicallyBefore(const double* a, const double* b)
{
  return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
}

// A boundary edge as the sweep sees it: its ends in sweep order, and which way the chain
// runs along it.
struct SweepEdge
{
  SeamIndex From, To;   // as the chain runs
  SeamIndex Left, Right; // lexicographically first and last end
  int Direction;         // +1 when the chain runs from Left to Right, else -1
  int WindingAbove = 0;  // of the region just above the edge, while it is swept
};

// The sweep's order: which of two edges crossing the sweep line is below. Only a new edge is
// compared with the edges swept already, at its left end, which lies within their u spans; an
// end on another edge's line (touching, or undecided by rounding) fails the proof.
struct BelowInSweep
{
  const double* UV;
  const std::vector<SweepEdge>* Edges;
  bool* Failed;

  bool operator()(std::size_t a, std::size_t b) const
  {
    if (a == b)
    {
      return false;
    }
    const SweepEdge& ea = (*this->Edges)[a];
    const SweepEdge& eb = (*this->Edges)[b];
    auto at = [this](SeamIndex p) { return this->UV + 2 * p; };
    int side = 0;
    bool below = false;
    if (ea.Left == eb.Left)
    {
      side = Side(at(ea.Left), at(ea.Right), at(eb.Right)); // b leaves above a: a is below
      below = side > 0;
    }
    else if (LexicographicallyBefore(at(ea.Left), at(eb.Left)))
    {
      side = Side(at(ea.Left), at(ea.Right), at(eb.Left));
      below = side > 0;
    }
    else
    {
      side = Side(at(eb.Left), at(eb.Right), at(ea.Left));
      below = side < 0;
    }
    if (side == 0)
    {
      *this->Failed = true;
      return a < b; // any strict order: the proof has failed
    }
    return below;
  }
};

// Whether the directed edges (the boundary chain of counter-clockwise triangles, which winds
// as often around a point as they cover it) are proved to be loops that neither cross nor
// touch, with a winding number of 0 or 1 everywhere. A sweep along u (Shamos and Hoey): two
// edges that meet first meet as neighbours in the sweep's order, so only neighbours are
// compared, and each region's winding number is counted where the sweep first enters it.
// O(m log m) for m edges.
bool ChainProvedSimple(const double* uv, const std::vector<std::array<SeamIndex, 2>>& chain)
{
  const std::size_t m = chain.size();
  if (m < 3)
  {
    return false;
  }
  SeamIndex numPoints = 0;
  for (const auto& e : chain)
  {
    if (e[0] < 0 || e[1] < 0 || e[0] == e[1])
    {
      return false;
    }
    numPoints = std::max({ numPoints, e[0] + 1, e[1] + 1 });
  }
  // At most one edge leaves and one enters each point, all at finite places.
  std::vector<std::uint8_t> leaving(static_cast<std::size_t>(numPoints), 0),
    entering(static_cast<std::size_t>(numPoints), 0);
  std::vector<SweepEdge> edges(m);
  for (std::size_t k = 0; k < m; ++k)
  {
    const SeamIndex from = chain[k][0], to = chain[k][1];
    if (leaving[from]++ || entering[to]++ || !std::isfinite(uv[2 * from]) ||
      !std::isfinite(uv[2 * from + 1]) || !std::isfinite(uv[2 * to]) ||
      !std::isfinite(uv[2 * to + 1]))
    {
      return false;
    }
    const bool forward = LexicographicallyBefore(uv + 2 * from, uv + 2 * to);
    if (!forward && !LexicographicallyBefore(uv + 2 * to, uv + 2 * from))
    {
      return false; // both ends at one place
    }
    edges[k] = { from, to, forward ? from : to, forward ? to : from, forward ? 1 : -1 };
  }
  // Events at the edges' ends in sweep order; at one place the edges ending there leave the
  // sweep before those starting there enter it. Two points at one place touch: no proof.
  struct Event
  {
    SeamIndex Point;
    std::size_t Edge;
    bool Start;
  };
  std::vector<Event> events;
  events.reserve(2 * m);
  for (std::size_t k = 0; k < m; ++k)
  {
    events.push_back({ edges[k].Left, k, true });
    events.push_back({ edges[k].Right, k, false });
  }
  auto at = [uv](SeamIndex p) { return uv + 2 * p; };
  std::sort(events.begin(), events.end(), [&](const Event& x, const Event& y) {
    if (x.Point != y.Point)
    {
      if (LexicographicallyBefore(at(x.Point), at(y.Point)))
      {
        return true;
      }
      if (LexicographicallyBefore(at(y.Point), at(x.Point)))
      {
        return false;
      }
      return x.Point < y.Point; // one place, two points: found below
    }
    return x.Start != y.Start ? !x.Start : x.Edge < y.Edge;
  });
  bool failed = false;
  std::set<std::size_t, BelowInSweep> sweep(BelowInSweep{ uv, &edges, &failed });
  std::vector<std::set<std::size_t, BelowInSweep>::iterator> place(m, sweep.end());
  auto apart = [&](std::size_t a, std::size_t b) {
    return EdgesApart(uv, edges[a].From, edges[a].To, edges[b].From, edges[b].To);
  };
  for (std::size_t first = 0; first < events.size();)
  {
    std::size_t last = first;
    while (last < events.size() && events[last].Point == events[first].Point)
    {
      ++last;
    }
    if (last < events.size() && !LexicographicallyBefore(at(events[first].Point),
                                  at(events[last].Point)))
    {
      return false;
    }
    std::size_t started[2];
    int numStarted = 0;
    for (std::size_t i = first; i < last; ++i)
    {
      const std::size_t k = events[i].Edge;
      if (!events[i].Start)
      {
        // Its neighbours become neighbours.
        const auto it = place[k];
        const auto next = std::next(it);
        if (it != sweep.begin() && next != sweep.end() && !apart(*std::prev(it), *next))
        {
          return false;
        }
        sweep.erase(it);
        continue;
      }
      const auto inserted = sweep.insert(k);
      if (failed || !inserted.second)
      {
        return false;
      }
      place[k] = inserted.first;
      const auto next = std::next(inserted.first);
      if ((inserted.first != sweep.begin() && !apart(*std::prev(inserted.first), k)) ||
        (next != sweep.end() && !apart(k, *next)))
      {
        return false;
      }
      started[numStarted++] = k; // at most the edge leaving the point and the one entering it
    }
    // The regions above the new edges, from the lowest one up: crossing an edge upwards enters
    // the chain's left side, where the winding number is one more when it runs to the right.
    if (numStarted == 2 && std::next(place[started[1]]) == place[started[0]])
    {
      std::swap(started[0], started[1]);
    }
    if (numStarted == 2 && std::next(place[started[0]]) != place[started[1]])
    {
      return false;
    }
    for (int i = 0; i < numStarted; ++i)
    {
      SweepEdge& edge = edges[started[i]];
      const auto it = place[started[i]];
      const int below = it == sweep.begin() ? 0 : edges[*std::prev(it)].WindingAbove;
      edge.WindingAbove = below + edge.Direction;
      if (edge.WindingAbove != 0 && edge.WindingAbove != 1)
      {
        return false;
      }
    }
    first = last;
  }
  return true;
}

} // namespace

bool SegmentsStrictlyApart(const double* a0, const double* a1, const double* b0, const double* b1)
{
  // Disjoint segments: one lies strictly on one side of the other's line.
  const int b0Side = Side(a0, a1, b0), b1Side = Side(a0, a1, b1);
  if (b0Side != 0 && b0Side == b1Side)
  {
    return true;
  }
  const int a0Side = Side(b0, b1, a0), a1Side = Side(b0, b1, a1);
  return a0Side != 0 && a0Side == a1Side;
}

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
  std::vector<std::array<SeamIndex, 2>> chain(edges);
  for (std::size_t e = 0; e < edges; ++e)
  {
    chain[e] = { boundaryStarts[e], boundaryEnds[e] };
  }
  return ChainProvedSimple(uv, chain);
}

bool ProvedOverlapFree(const double* uv, SeamIndex numberOfTriangles, const SeamIndex* triangles)
{
  if (numberOfTriangles < 1)
  {
    return false;
  }
  const auto n = static_cast<std::size_t>(numberOfTriangles);
  SeamIndex numPoints = 0;
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    if (triangles[i] < 0)
    {
      return false;
    }
    numPoints = std::max(numPoints, triangles[i] + 1);
  }
  for (std::size_t t = 0; t < n; ++t)
  {
    const SeamIndex* tri = triangles + 3 * t;
    if (Side(uv + 2 * tri[0], uv + 2 * tri[1], uv + 2 * tri[2]) != 1)
    {
      return false;
    }
  }
  // The triangles' sides, bucketed by their lower point (a counting sort, linear), each with
  // +1 when it runs from the lower point to the higher and -1 the other way. An edge's sides
  // sum to 0 inside a consistently oriented surface and to +-1 on its boundary: the boundary
  // chain. Anything else (three sides, two running one way) is no proof.
  std::vector<SeamIndex> bucketStart(static_cast<std::size_t>(numPoints) + 1, 0);
  for (std::size_t t = 0; t < n; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const SeamIndex a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      ++bucketStart[static_cast<std::size_t>(std::min(a, b)) + 1];
    }
  }
  std::partial_sum(bucketStart.begin(), bucketStart.end(), bucketStart.begin());
  std::vector<SeamIndex> fill(bucketStart.begin(), bucketStart.end() - 1);
  std::vector<SeamIndex> signedHigh(3 * n); // the higher point, negated (minus 1) going down
  for (std::size_t t = 0; t < n; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const SeamIndex a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      signedHigh[fill[std::min(a, b)]++] = a < b ? b : -1 - a;
    }
  }
  std::vector<std::array<SeamIndex, 2>> chain;
  std::vector<std::pair<SeamIndex, int>> sides;
  for (SeamIndex low = 0; low < numPoints; ++low)
  {
    sides.clear();
    for (SeamIndex i = bucketStart[low]; i < bucketStart[low + 1]; ++i)
    {
      const SeamIndex h = signedHigh[i];
      sides.emplace_back(h >= 0 ? h : -1 - h, h >= 0 ? 1 : -1);
    }
    std::sort(sides.begin(), sides.end());
    for (std::size_t i = 0; i < sides.size();)
    {
      int sum = 0;
      std::size_t j = i;
      for (; j < sides.size() && sides[j].first == sides[i].first; ++j)
      {
        sum += sides[j].second;
      }
      if (j - i > 2 || sum > 1 || sum < -1)
      {
        return false;
      }
      if (sum == 1)
      {
        chain.push_back({ low, sides[i].first });
      }
      else if (sum == -1)
      {
        chain.push_back({ sides[i].first, low });
      }
      i = j;
    }
  }
  return ChainProvedSimple(uv, chain);
}

} // namespace atlas
} // namespace txk
