// Polygon triangulation (txk/PolygonTriangulation.h): ear passes, else a sweep into monotone
// pieces triangulated along their chains.
#include "txk/PolygonTriangulation.h"

#include "PlanePoint.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <utility>

namespace txk
{
namespace
{

using detail::Orient;
using detail::Point2;

// The polygon in its plane: no two consecutive points equal, counter-clockwise.
struct PlanarPolygon
{
  std::vector<Point2> P;
  std::vector<std::size_t> Source; // index into the caller's points

  std::size_t Size() const { return this->P.size(); }
  std::size_t Next(std::size_t i) const { return i + 1 == this->P.size() ? 0 : i + 1; }
  std::size_t Prev(std::size_t i) const { return i == 0 ? this->P.size() - 1 : i - 1; }

  // The sweep order: higher first, then further left (a symbolic tilt that breaks ties of y);
  // equal points by index, so the order is total.
  bool Above(std::size_t a, std::size_t b) const
  {
    const Point2 &p = this->P[a], &q = this->P[b];
    if (p.Y != q.Y)
    {
      return p.Y > q.Y;
    }
    return p.X != q.X ? p.X < q.X : a < b;
  }
};

// Projects the points onto the plane of their Newell normal, which the polygon winds
// counter-clockwise about. Offsets from the first point, scaled by a power of two into
// [1/2, 1): no overflow or underflow at any size, and no cancellation far from the origin.
bool Project(const double* points, std::size_t n, PlanarPolygon& polygon)
{
  double largest = 0.0;
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    largest = std::max(largest, std::abs(points[i] - points[i % 3]));
  }
  if (!(largest > 0.0) || !std::isfinite(largest))
  {
    return false;
  }
  int exponent = 0;
  std::frexp(largest, &exponent);
  std::vector<double> offsets(3 * n);
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    offsets[i] = std::ldexp(points[i] - points[i % 3], -exponent);
  }
  double normal[3] = { 0.0, 0.0, 0.0 };
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* a = &offsets[3 * i];
    const double* b = &offsets[3 * ((i + 1) % n)];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const double length =
    std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  for (double& c : normal)
  {
    c /= length;
  }
  // u: the normal crossed with the axis it is least along; v = normal x u.
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(normal[k]) < std::abs(normal[axis]))
    {
      axis = k;
    }
  }
  double e[3] = { 0.0, 0.0, 0.0 };
  e[axis] = 1.0;
  double u[3] = { e[1] * normal[2] - e[2] * normal[1], e[2] * normal[0] - e[0] * normal[2],
    e[0] * normal[1] - e[1] * normal[0] };
  const double uLength = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u)
  {
    c /= uLength;
  }
  const double v[3] = { normal[1] * u[2] - normal[2] * u[1], normal[2] * u[0] - normal[0] * u[2],
    normal[0] * u[1] - normal[1] * u[0] };
  polygon.P.clear();
  polygon.Source.clear();
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* a = &offsets[3 * i];
    const Point2 p{ a[0] * u[0] + a[1] * u[1] + a[2] * u[2],
      a[0] * v[0] + a[1] * v[1] + a[2] * v[2] };
    if (!polygon.P.empty() && p.X == polygon.P.back().X && p.Y == polygon.P.back().Y)
    {
      continue; // a repeated point: no edge
    }
    polygon.P.push_back(p);
    polygon.Source.push_back(i);
  }
  while (polygon.P.size() > 1 && polygon.P.back().X == polygon.P.front().X &&
    polygon.P.back().Y == polygon.P.front().Y)
  {
    polygon.P.pop_back();
    polygon.Source.pop_back();
  }
  return polygon.P.size() >= 3;
}

double SignedArea(const PlanarPolygon& polygon)
{
  double twice = 0.0;
  const Point2& o = polygon.P[0];
  for (std::size_t i = 1; i + 1 < polygon.Size(); ++i)
  {
    twice += Orient(o, polygon.P[i], polygon.P[i + 1]);
  }
  return 0.5 * twice;
}

enum class VertexKind
{
  Start,
  End,
  Split,
  Merge,
  Regular
};

// The sweep's status: the edges with the polygon's inside on their right, ordered by where
// they cross the sweep line (they do not cross one another). Edge e runs from vertex e to
// vertex e + 1, downwards. Key -1 stands for the current vertex, for searches.
struct SweepLine
{
  const PlanarPolygon* Polygon = nullptr;
  Point2 At{ 0.0, 0.0 };

  double XOf(long long e) const
  {
    if (e < 0)
    {
      return this->At.X;
    }
    const Point2& a = this->Polygon->P[static_cast<std::size_t>(e)];
    const Point2& b = this->Polygon->P[this->Polygon->Next(static_cast<std::size_t>(e))];
    if (this->At.Y >= a.Y)
    {
      return a.X;
    }
    if (this->At.Y <= b.Y)
    {
      return b.X;
    }
    return a.X + (this->At.Y - a.Y) * (b.X - a.X) / (b.Y - a.Y);
  }
};

struct LeftToRight
{
  const SweepLine* Sweep;
  bool operator()(long long a, long long b) const
  {
    if (a == b)
    {
      return false;
    }
    const double xa = this->Sweep->XOf(a), xb = this->Sweep->XOf(b);
    if (xa != xb)
    {
      return xa < xb;
    }
    // Edges through one point (only in a polygon that touches itself): any fixed order.
    return a >= 0 && b >= 0 && a < b;
  }
};

// The diagonals that split the polygon into pieces monotone in y (de Berg et al., ch. 3).
// False when the sweep finds no edge left of a split or merge vertex, or of a vertex on the
// right: the polygon is not simple.
bool MonotoneDiagonals(
  const PlanarPolygon& polygon, std::vector<std::pair<std::size_t, std::size_t>>& diagonals)
{
  const std::size_t n = polygon.Size();
  std::vector<VertexKind> kind(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t prev = polygon.Prev(i), next = polygon.Next(i);
    const bool prevBelow = polygon.Above(i, prev), nextBelow = polygon.Above(i, next);
    const bool convex = Orient(polygon.P[prev], polygon.P[i], polygon.P[next]) > 0.0;
    if (prevBelow && nextBelow)
    {
      kind[i] = convex ? VertexKind::Start : VertexKind::Split;
    }
    else if (!prevBelow && !nextBelow)
    {
      kind[i] = convex ? VertexKind::End : VertexKind::Merge;
    }
    else
    {
      kind[i] = VertexKind::Regular;
    }
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    order[i] = i;
  }
  std::sort(order.begin(), order.end(),
    [&polygon](std::size_t a, std::size_t b) { return polygon.Above(a, b); });

  SweepLine sweep;
  sweep.Polygon = &polygon;
  using Status = std::set<long long, LeftToRight>;
  Status status(LeftToRight{ &sweep });
  std::vector<Status::iterator> where(n, status.end());
  std::vector<std::size_t> helper(n, 0);
  auto insert = [&](std::size_t e, std::size_t v) {
    where[e] = status.insert(static_cast<long long>(e)).first;
    helper[e] = v;
  };
  // Removes edge e (by its iterator: no comparison at a later sweep position), first joining
  // v to its helper when that is a merge vertex.
  auto finish = [&](std::size_t e, std::size_t v) {
    if (where[e] == status.end())
    {
      return false;
    }
    if (kind[helper[e]] == VertexKind::Merge)
    {
      diagonals.emplace_back(v, helper[e]);
    }
    status.erase(where[e]);
    where[e] = status.end();
    return true;
  };
  auto leftOf = [&](std::size_t& e) {
    auto it = status.lower_bound(-1);
    if (it == status.begin())
    {
      return false;
    }
    e = static_cast<std::size_t>(*std::prev(it));
    return true;
  };
  for (const std::size_t v : order)
  {
    sweep.At = polygon.P[v];
    const std::size_t prev = polygon.Prev(v);
    std::size_t left = 0;
    switch (kind[v])
    {
      case VertexKind::Start:
        insert(v, v);
        break;
      case VertexKind::End:
        if (!finish(prev, v))
        {
          return false;
        }
        break;
      case VertexKind::Split:
        if (!leftOf(left))
        {
          return false;
        }
        diagonals.emplace_back(v, helper[left]);
        helper[left] = v;
        insert(v, v);
        break;
      case VertexKind::Merge:
        if (!finish(prev, v) || !leftOf(left))
        {
          return false;
        }
        if (kind[helper[left]] == VertexKind::Merge)
        {
          diagonals.emplace_back(v, helper[left]);
        }
        helper[left] = v;
        break;
      case VertexKind::Regular:
        if (polygon.Above(prev, v)) // going down: the inside is on the right
        {
          if (!finish(prev, v))
          {
            return false;
          }
          insert(v, v);
        }
        else
        {
          if (!leftOf(left))
          {
            return false;
          }
          if (kind[helper[left]] == VertexKind::Merge)
          {
            diagonals.emplace_back(v, helper[left]);
          }
          helper[left] = v;
        }
        break;
    }
  }
  return true;
}

// Direction order about a vertex: counter-clockwise from +x.
bool Before(const Point2& a, const Point2& b)
{
  const bool lowerA = a.Y < 0.0 || (a.Y == 0.0 && a.X < 0.0);
  const bool lowerB = b.Y < 0.0 || (b.Y == 0.0 && b.X < 0.0);
  if (lowerA != lowerB)
  {
    return lowerB;
  }
  return a.X * b.Y - a.Y * b.X > 0.0;
}

// The pieces the diagonals cut the polygon into, each as its vertices counter-clockwise.
// Half-edges: each polygon edge forwards, each diagonal both ways. A piece's next half-edge at
// a vertex is the one just clockwise of the way back.
bool Pieces(const PlanarPolygon& polygon,
  const std::vector<std::pair<std::size_t, std::size_t>>& diagonals,
  std::vector<std::vector<std::size_t>>& pieces)
{
  const std::size_t n = polygon.Size();
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    ++start[i + 1];
  }
  for (const auto& d : diagonals)
  {
    ++start[d.first + 1];
    ++start[d.second + 1];
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    start[i + 1] += start[i];
  }
  std::vector<std::size_t> to(start[n]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
  {
    to[fill[i]++] = polygon.Next(i);
  }
  for (const auto& d : diagonals)
  {
    to[fill[d.first]++] = d.second;
    to[fill[d.second]++] = d.first;
  }
  auto direction = [&polygon](std::size_t from, std::size_t target) {
    return Point2{ polygon.P[target].X - polygon.P[from].X,
      polygon.P[target].Y - polygon.P[from].Y };
  };
  for (std::size_t v = 0; v < n; ++v)
  {
    std::sort(to.begin() + start[v], to.begin() + start[v + 1],
      [&](std::size_t a, std::size_t b) { return Before(direction(v, a), direction(v, b)); });
  }
  std::vector<char> used(to.size(), 0);
  for (std::size_t v = 0; v < n; ++v)
  {
    for (std::size_t h = start[v]; h < start[v + 1]; ++h)
    {
      if (used[h])
      {
        continue;
      }
      std::vector<std::size_t> piece;
      std::size_t from = v, edge = h;
      while (!used[edge])
      {
        if (piece.size() > to.size())
        {
          return false;
        }
        used[edge] = 1;
        piece.push_back(from);
        const std::size_t at = to[edge];
        const Point2 back = direction(at, from);
        const auto first = to.begin() + start[at], last = to.begin() + start[at + 1];
        auto it = std::lower_bound(first, last, back,
          [&](std::size_t target, const Point2& d) { return Before(direction(at, target), d); });
        it = it == first ? last - 1 : it - 1;
        from = at;
        edge = static_cast<std::size_t>(it - to.begin());
      }
      if (edge != h)
      {
        return false; // the walk closed on another piece: the cuts are inconsistent
      }
      pieces.push_back(std::move(piece));
    }
  }
  return true;
}

// Triangulates a piece monotone in y (de Berg et al., ch. 3.3), counter-clockwise triangles.
void TriangulateMonotone(const PlanarPolygon& polygon, const std::vector<std::size_t>& piece,
  std::vector<std::size_t>& triangles)
{
  const std::size_t k = piece.size();
  if (k < 3)
  {
    return;
  }
  std::size_t top = 0, bottom = 0;
  for (std::size_t i = 1; i < k; ++i)
  {
    top = polygon.Above(piece[i], piece[top]) ? i : top;
    bottom = polygon.Above(piece[bottom], piece[i]) ? i : bottom;
  }
  // Counter-clockwise from the top the piece goes down its left side, and back up its right.
  enum Chain : char
  {
    Left,
    Right
  };
  std::vector<std::pair<std::size_t, Chain>> sorted;
  sorted.reserve(k);
  for (std::size_t i = top; i != bottom; i = (i + 1) % k)
  {
    sorted.emplace_back(piece[i], Left);
  }
  for (std::size_t i = bottom; i != top; i = (i + 1) % k)
  {
    sorted.emplace_back(piece[i], Right);
  }
  std::sort(sorted.begin(), sorted.end(),
    [&polygon](const auto& a, const auto& b) { return polygon.Above(a.first, b.first); });
  auto emit = [&triangles](std::size_t a, std::size_t b, std::size_t c) {
    triangles.insert(triangles.end(), { a, b, c });
  };
  const auto& P = polygon.P;
  // Fans u to every pair on the stack, which lies on one chain (but for its bottom element).
  auto fan = [&](const std::vector<std::pair<std::size_t, Chain>>& stack, std::size_t u) {
    const bool left = stack.back().second == Left;
    for (std::size_t i = 0; i + 1 < stack.size(); ++i)
    {
      if (left)
      {
        emit(stack[i].first, stack[i + 1].first, u);
      }
      else
      {
        emit(stack[i + 1].first, stack[i].first, u);
      }
    }
  };
  std::vector<std::pair<std::size_t, Chain>> stack{ sorted[0], sorted[1] };
  for (std::size_t j = 2; j + 1 < k; ++j)
  {
    const auto u = sorted[j];
    if (u.second != stack.back().second)
    {
      fan(stack, u.first);
      const auto last = stack.back();
      stack.assign({ last, u });
      continue;
    }
    auto last = stack.back();
    stack.pop_back();
    while (!stack.empty())
    {
      const auto s = stack.back();
      const bool inside = u.second == Left ? Orient(P[s.first], P[last.first], P[u.first]) > 0.0
                                           : Orient(P[u.first], P[last.first], P[s.first]) > 0.0;
      if (!inside)
      {
        break;
      }
      if (u.second == Left)
      {
        emit(s.first, last.first, u.first);
      }
      else
      {
        emit(u.first, last.first, s.first);
      }
      last = s;
      stack.pop_back();
    }
    stack.push_back(last);
    stack.push_back(u);
  }
  fan(stack, sorted[k - 1].first);
}

// Whether `local` (from `first` on) tiles the polygon: n - 2 triangles, each counter-clockwise
// (enough for triangles glued into a disc, see TriangulateByEarPasses), and their areas adding
// up to the polygon's (which shows a triangle lost or doubled).
bool Tiles(const PlanarPolygon& polygon, const std::vector<std::size_t>& local, std::size_t first)
{
  const double area = SignedArea(polygon);
  if (!(area > 0.0) || local.size() - first != 3 * (polygon.Size() - 2))
  {
    return false;
  }
  double sum = 0.0;
  for (std::size_t t = first; t < local.size(); t += 3)
  {
    const double twice =
      Orient(polygon.P[local[t]], polygon.P[local[t + 1]], polygon.P[local[t + 2]]);
    if (!(twice > 0.0))
    {
      return false;
    }
    sum += 0.5 * twice;
  }
  return std::abs(sum - area) <= 1e-9 * area;
}

// The sweep's triangulation, appended to `local` when it tiles the polygon.
bool TriangulateBySweep(const PlanarPolygon& polygon, std::vector<std::size_t>& local)
{
  std::vector<std::pair<std::size_t, std::size_t>> diagonals;
  std::vector<std::vector<std::size_t>> pieces;
  const std::size_t first = local.size();
  if (MonotoneDiagonals(polygon, diagonals) && Pieces(polygon, diagonals, pieces))
  {
    for (const auto& piece : pieces)
    {
      TriangulateMonotone(polygon, piece, local);
    }
    if (Tiles(polygon, local, first))
    {
      return true;
    }
  }
  local.resize(first);
  return false;
}

// Whether a, b, c turn counter-clockwise by more than the rounding of the projection (points
// within about 1e-15 of a line, in the units of Project, count as on it).
bool ClearlyCounterClockwise(const Point2& a, const Point2& b, const Point2& c)
{
  const double bound = 1e-14 *
    (std::abs(b.X - a.X) + std::abs(b.Y - a.Y) + std::abs(c.X - a.X) + std::abs(c.Y - a.Y));
  return Orient(a, b, c) > bound;
}

// Ears clipped in passes around the polygon, every other point at most in a pass: an ear is a
// point and its two neighbours, taken when it turns counter-clockwise (there is no test that no
// other point lies in it). A convex polygon is done in about log2(n) passes, its triangles fat at
// every scale and local (a fan or the sweep's zigzag across it is all slivers as long as the
// polygon is wide); points rounded off a convex curve (float coordinates) wait for a later pass,
// where the neighbours are farther. Returns false, appending nothing, when a pass takes too few
// ears (a polygon far from convex: the sweep is faster there) or the last triangle turns the wrong
// way.
//
// Why every counter-clockwise triangle is enough: the triangles of any ear clipping make a
// disc, glued edge to edge, with the polygon as its boundary; mapped to the plane keeping their
// orientation, they cover each point as often as the boundary winds around it, so a simple
// polygon's inside once and its outside never. (An ear over another point makes some later
// triangle turn the wrong way.)
bool TriangulateByEarPasses(const PlanarPolygon& polygon, std::vector<std::size_t>& local)
{
  const std::size_t first = local.size();
  std::vector<std::size_t> chain(polygon.Size()), kept;
  for (std::size_t i = 0; i < chain.size(); ++i)
  {
    chain[i] = i;
  }
  const auto& P = polygon.P;
  while (chain.size() > 3)
  {
    kept.clear();
    kept.push_back(chain[0]);
    bool justClipped = false;
    std::size_t left = chain.size(); // points in the polygon still to triangulate
    for (std::size_t i = 1; i < chain.size(); ++i)
    {
      const std::size_t next = i + 1 < chain.size() ? chain[i + 1] : chain[0];
      if (!justClipped && left > 3 &&
        ClearlyCounterClockwise(P[kept.back()], P[chain[i]], P[next]))
      {
        --left;
        local.insert(local.end(), { kept.back(), chain[i], next });
        justClipped = true;
        continue;
      }
      kept.push_back(chain[i]);
      justClipped = false;
    }
    if (chain.size() - kept.size() < std::max<std::size_t>(1, chain.size() / 16))
    {
      local.resize(first);
      return false;
    }
    chain.swap(kept);
  }
  if (!ClearlyCounterClockwise(P[chain[0]], P[chain[1]], P[chain[2]]))
  {
    local.resize(first);
    return false;
  }
  local.insert(local.end(), { chain[0], chain[1], chain[2] });
  return true;
}

// Twice the triangle's area over the sum of its squared sides: how far from a sliver it is
// (1/(2 sqrt 3) for an equilateral triangle, 0 for one without area).
double Fatness(const Point2& a, const Point2& b, const Point2& c)
{
  auto squared = [](const Point2& p, const Point2& q) {
    return (p.X - q.X) * (p.X - q.X) + (p.Y - q.Y) * (p.Y - q.Y);
  };
  return Orient(a, b, c) / (squared(a, b) + squared(b, c) + squared(c, a));
}

} // namespace

int QuadDiagonal(const double* points)
{
  PlanarPolygon quad;
  if (!Project(points, 4, quad) || quad.Size() != 4)
  {
    return -1;
  }
  const std::vector<Point2>& p = quad.P;
  // About its Newell normal the quad winds counter-clockwise, in the caller's order.
  const bool split02 = ClearlyCounterClockwise(p[0], p[1], p[2]) &&
    ClearlyCounterClockwise(p[0], p[2], p[3]);
  const bool split13 = ClearlyCounterClockwise(p[0], p[1], p[3]) &&
    ClearlyCounterClockwise(p[1], p[2], p[3]);
  if (split02 && split13)
  {
    const double fat02 = std::min(Fatness(p[0], p[1], p[2]), Fatness(p[0], p[2], p[3]));
    const double fat13 = std::min(Fatness(p[0], p[1], p[3]), Fatness(p[1], p[2], p[3]));
    return fat13 > fat02 ? 1 : 0;
  }
  return split02 ? 0 : (split13 ? 1 : -1);
}

bool TriangulatePolygon(const double* points, std::size_t n, std::vector<long long>& triangles)
{
  if (n < 3)
  {
    return false;
  }
  PlanarPolygon polygon;
  if (!Project(points, n, polygon))
  {
    return false;
  }
  std::vector<std::size_t> local;
  local.reserve(3 * (polygon.Size() - 2));
  // Ear passes first, then the sweep, whose time does not depend on how convex the polygon is.
  // Both are checked: n - 2 triangles, each counter-clockwise (see TriangulateByEarPasses).
  if (!(TriangulateByEarPasses(polygon, local) && Tiles(polygon, local, 0)))
  {
    local.clear();
    if (!TriangulateBySweep(polygon, local))
    {
      return false;
    }
  }
  for (const std::size_t i : local)
  {
    triangles.push_back(static_cast<long long>(polygon.Source[i]));
  }
  return true;
}

} // namespace txk
