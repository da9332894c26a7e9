// Small charts attached to a neighbour by extending its map (AttachSmallCharts, AtlasInternal.h).
#include "AtlasInternal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace txk
{
namespace atlas
{
namespace
{

// Rounds of attachments, and AttachMaxTriangles (AtlasInternal.h): measured on the ch2
// isosurface (17,305 charts without attaching), one round of 64 or 256 triangles left 9,102 or
// 7,974 charts; three rounds of 128 or 256 left 8,007 (28.0% of the texture used, area
// distortion 1.069) or 7,497 (30.2%, 1.098, and a quarter longer); before the growth bound
// below, which leaves 8,058.
constexpr int AttachRounds = 3;

// The budget of triangle comparisons of one attach's overlap check against the neighbour's
// triangles (see Check): per attached triangle, and once. Past it, the boundaries decide.
constexpr std::size_t AttachComparisonsPerTriangle = 256;
constexpr std::size_t AttachComparisons = 4096;

// Two values in one hash key, the low 32 bits of each: an edge's end points (local indices), or
// a grid cell's column and row (cells 2^31 apart share a key, which only adds candidates).
inline std::uint64_t PairKey(std::int64_t x, std::int64_t y)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
    static_cast<std::uint32_t>(y);
}

// The boundary edges of counter-clockwise triangles: their sides that no other triangle has
// reversed, in `boundary` (sides: scratch).
void BoundarySides(const std::vector<std::array<std::int32_t, 3>>& triangles,
  std::vector<std::array<std::int32_t, 2>>& sides,
  std::vector<std::array<std::int32_t, 2>>& boundary)
{
  sides.clear();
  for (const auto& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      sides.push_back({ tri[k], tri[(k + 1) % 3] });
    }
  }
  std::sort(sides.begin(), sides.end());
  boundary.clear();
  for (const auto& side : sides)
  {
    const std::array<std::int32_t, 2> reverse{ side[1], side[0] };
    if (!std::binary_search(sides.begin(), sides.end(), reverse))
    {
      boundary.push_back(side);
    }
  }
}

// Attaches small flattened charts to a neighbour by extending the neighbour's map over them
// (see AttachSmallCharts): the conformal map of the small chart's triangles with the points
// it shares with the neighbour held where the neighbour has them. This costs as much as the
// small chart, where flattening the union again costs as much as the union (which is why those
// unions stop at 500 triangles). An attachment is kept when the two charts share one run of
// edges and no other point (two disks joined along one boundary arc make a disk), and the
// attached triangles are neither flipped nor overlapping (each other or the neighbour's: a
// hashed grid per neighbour finds the triangles near them), with an L2 stretch of at most
// MergeMaxStretch (and MaxChartStretch) and an Linf of at most MergeMaxLinf among them, and
// grown by no more than MaxChartStretch (TriangleStretch::GrowthSquared); the union stays within
// MaxChartTriangles and MaxChartArea (ChartLimits). The small chart takes the neighbour's scale
// along the held arc, so where the neighbour's map widens that arc the small chart grows, which
// the stretch does not see (it falls below 1). Growing loses no detail, and the union's packing
// cost already counts the texels it spends, but past a limit it breaks the common texel density
// and, once the atlas's common scale is set, raises every other chart's stretch: without it a
// bumpy sphere (MergeMaxStretch 100, MaxChartStretch 1.2) had charts at L2 up to 1.64. The limit
// is MaxChartStretch rather than the merges' 1.04 because small pieces saved from gutters pay
// for some growth: measured with the growth held to 1.04, 1.2, 1.5 (MaxChartStretch's default)
// and unbounded, the ch2 isosurface kept 9,648, 8,295, 8,058 and 8,006 charts at 0.782, 0.821,
// 0.825 and 0.826 texels per unit, and the spider's texel density stayed within 0.6%.
class ChartAttacher
{
public:
  ChartAttacher(const CleanMesh& clean, const AtlasOptions& options,
    std::vector<FlatChart>& charts, std::vector<std::vector<SeamIndex>>& members,
    std::vector<std::int32_t>& chartOf)
    : Clean(clean)
    , Options(options)
    , Limits(options)
    , Charts(charts)
    , Members(members)
    , ChartOf(chartOf)
    , PositionOf(static_cast<std::size_t>(clean.Size()), -1)
    , LocalOf(static_cast<std::size_t>(clean.NumberOfPoints), -1)
    , Grids(charts.size())
    , Outlines(charts.size())
  {
    for (const auto& chartMembers : members)
    {
      for (std::size_t i = 0; i < chartMembers.size(); ++i)
      {
        this->PositionOf[chartMembers[i]] = static_cast<std::int32_t>(i);
      }
    }
    // The triangles around each point (compressed rows).
    this->FanStart.assign(static_cast<std::size_t>(clean.NumberOfPoints) + 1, 0);
    for (const auto& tri : clean.Triangles)
    {
      for (const SeamIndex p : tri)
      {
        ++this->FanStart[p + 1];
      }
    }
    std::partial_sum(this->FanStart.begin(), this->FanStart.end(), this->FanStart.begin());
    this->Fans.resize(3 * clean.Triangles.size());
    std::vector<SeamIndex> fill(this->FanStart.begin(), this->FanStart.end() - 1);
    for (SeamIndex t = 0; t < clean.Size(); ++t)
    {
      for (const SeamIndex p : clean.Triangles[t])
      {
        this->Fans[fill[p]++] = t;
      }
    }
  }

  // Attaches every chart of at most AttachMaxTriangles triangles that it can, the thinnest
  // first (gutterShare, the packing cost over the bare rectangle), each to the neighbour
  // sharing the most edges that takes it, of up to three at least as large. A union of at most
  // maxTriangles triangles must also cost less than the two apart, as the merges' (a large
  // chart's rectangle barely grows); cost and gutterShare follow those. In rounds, as a chart
  // that found no taker may find one in a neighbour grown since. Returns the attachments.
  SeamIndex AttachAll(std::size_t maxTriangles, std::vector<double>& cost,
    std::vector<double>& gutterShare,
    const std::function<double(const FlatChart&, double&)>& packingCost)
  {
    const std::size_t numCharts = this->Charts.size();
    SeamIndex attached = 0;
    std::vector<int> grewIn(numCharts, -1); // the last round each chart took another
    std::vector<std::pair<std::int32_t, int>> shared;
    for (int round = 0; round < AttachRounds; ++round)
    {
      const SeamIndex attachedBefore = attached;
      std::vector<std::size_t> order;
      for (std::size_t c = 0; c < numCharts; ++c)
      {
        if (!this->Members[c].empty() && this->Members[c].size() <= AttachMaxTriangles)
        {
          order.push_back(c);
        }
      }
      std::stable_sort(order.begin(), order.end(),
        [&gutterShare](std::size_t a, std::size_t b) { return gutterShare[a] > gutterShare[b]; });
      for (const std::size_t a : order)
      {
        CountSharedEdges(this->Clean, this->Members[a], this->ChartOf, static_cast<std::int32_t>(a), shared);
        // After the first round only a chart that grew, or is next to one that did, may find a
        // taker it did not have.
        bool changed = round == 0 || grewIn[a] >= round - 1;
        for (const auto& entry : shared)
        {
          changed = changed || grewIn[entry.first] >= round - 1;
        }
        if (!changed)
        {
          continue;
        }
        std::sort(shared.begin(), shared.end(), [](const auto& x, const auto& y) {
          return x.second != y.second ? x.second > y.second : x.first < y.first;
        });
        shared.resize(std::min<std::size_t>(shared.size(), 3));
        for (const auto& entry : shared)
        {
          const auto b = static_cast<std::size_t>(entry.first);
          if (this->Members[b].size() < this->Members[a].size() ||
            !this->Limits.AllowUnion(this->Clean, this->Members[a], this->Members[b]))
          {
            continue;
          }
          const bool priced = this->Members[a].size() + this->Members[b].size() <= maxTriangles;
          double joinedCost = 0.0, joinedShare = 0.0;
          auto accept = [&](const std::vector<double>& joinedUV) {
            if (!priced)
            {
              return true;
            }
            FlatChart flat;
            flat.UV = joinedUV;
            joinedCost = packingCost(flat, joinedShare);
            return joinedCost < cost[a] + cost[b];
          };
          if (this->Attach(a, b, accept))
          {
            grewIn[b] = round;
            if (priced)
            {
              cost[b] = joinedCost;
              gutterShare[b] = joinedShare;
            }
            ++attached;
            break;
          }
        }
      }
      if (attached == attachedBefore)
      {
        break;
      }
    }
    return attached;
  }

  // Attaches chart a to chart b when the rules above allow it and `accept` takes the union's
  // uv (b's points, then a's others); a is emptied then.
  template <typename Accept>
  bool Attach(std::size_t a, std::size_t b, Accept&& accept)
  {
    const std::vector<SeamIndex>& small = this->Members[a];
    FlatChart& large = this->Charts[b];
    const auto self = static_cast<std::int32_t>(b);
    // The shared edges, with the neighbour's local index of each end.
    this->Held.clear();
    this->Path.clear();
    auto holdPoint = [this](SeamIndex point, std::int32_t local) {
      for (const auto& held : this->Held)
      {
        if (held.first == point)
        {
          return;
        }
      }
      this->Held.emplace_back(point, local);
    };
    for (const SeamIndex t : small)
    {
      for (int k = 0; k < 3; ++k)
      {
        const SeamIndex nb = this->Clean.Neighbour[3 * t + k];
        if (nb < 0 || this->ChartOf[nb] != self)
        {
          continue;
        }
        const SeamIndex p = this->Clean.Triangles[t][k], q = this->Clean.Triangles[t][(k + 1) % 3];
        const auto& corners = this->Clean.Triangles[nb];
        const auto& local = large.Triangles[this->PositionOf[nb]];
        for (int j = 0; j < 3; ++j)
        {
          if (corners[j] == p || corners[j] == q)
          {
            holdPoint(corners[j], local[j]);
          }
        }
        this->Path.push_back({ p, q });
      }
    }
    if (!this->OnePath())
    {
      return false;
    }
    // Every other point of the small chart must stay clear of the neighbour, and gets a new
    // local index there (LocalOf holds both kinds meanwhile).
    const auto firstNew = static_cast<std::int32_t>(large.Points.size());
    this->Free.clear();
    this->Corners.resize(small.size());
    for (const auto& held : this->Held)
    {
      this->LocalOf[held.first] = held.second;
    }
    auto forget = [this]() {
      for (const auto& held : this->Held)
      {
        this->LocalOf[held.first] = -1;
      }
      for (const SeamIndex p : this->Free)
      {
        this->LocalOf[p] = -1;
      }
    };
    for (std::size_t i = 0; i < small.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const SeamIndex p = this->Clean.Triangles[small[i]][k];
        if (this->LocalOf[p] < 0)
        {
          for (SeamIndex fan = this->FanStart[p]; fan < this->FanStart[p + 1]; ++fan)
          {
            if (this->ChartOf[this->Fans[fan]] == self)
            {
              forget();
              return false; // touches the neighbour at a point alone: not a disk
            }
          }
          this->LocalOf[p] = firstNew + static_cast<std::int32_t>(this->Free.size());
          this->Free.push_back(p);
        }
        this->Corners[i][k] = this->LocalOf[p];
      }
    }
    forget();
    // The small chart's triangles in their own planes, for the solve and the check.
    this->Elements.resize(small.size());
    for (std::size_t i = 0; i < small.size(); ++i)
    {
      this->Elements[i] = FlatElementOf(this->Clean, small[i]);
    }
    // The free points' uv go after the neighbour's (removed again when the attachment fails).
    const std::size_t oldSize = large.UV.size();
    large.UV.resize(oldSize + 2 * this->Free.size(), 0.0);
    if (!this->Solve(small, large.UV, firstNew) || !this->Check(small, large, b) ||
      !accept(large.UV))
    {
      large.UV.resize(oldSize);
      return false;
    }
    Outline& outline = this->Outlines[b];
    if (outline.Made)
    {
      // The held arc leaves the boundary, the small chart's other boundary edges join it.
      this->FindSmallBoundary();
      for (const auto& edge : this->SmallBoundary)
      {
        if (outline.EdgeOf.count(PairKey(edge[1], edge[0])))
        {
          outline.Remove(large.UV, edge[1], edge[0]);
        }
        else
        {
          outline.Add(large.UV, edge[0], edge[1]);
        }
      }
      outline.TrianglesAt.resize(large.UV.size() / 2);
      for (std::size_t i = 0; i < small.size(); ++i)
      {
        for (const std::int32_t p : this->Corners[i])
        {
          outline.TrianglesAt[p].push_back(static_cast<std::int32_t>(large.Triangles.size() + i));
        }
      }
    }
    for (std::size_t i = 0; i < small.size(); ++i)
    {
      const SeamIndex t = small[i];
      this->PositionOf[t] = static_cast<std::int32_t>(large.Triangles.size());
      this->ChartOf[t] = self;
      large.Triangles.push_back(this->Corners[i]);
      large.InputTriangles.push_back(this->Clean.InputTriangle[t]);
      this->Grids[b].Add(large.UV, this->Corners[i], static_cast<std::int32_t>(large.Triangles.size() - 1));
    }
    large.Points.insert(large.Points.end(), this->Free.begin(), this->Free.end());
    this->Members[b].insert(this->Members[b].end(), small.begin(), small.end());
    this->Members[a].clear();
    return true;
  }

private:
  // The chart's uv triangles in cells of a hashed grid, for the triangles near a point; the few
  // spanning more than MaxCells cells (next to much smaller ones) are kept in a list of their
  // own, and a box that large is compared with every triangle, so no triangle costs more than
  // MaxCells cells whatever the sizes.
  struct Grid
  {
    static constexpr double MaxCells = 64.0;
    double Cell = 0.0;
    std::unordered_map<std::uint64_t, std::vector<std::int32_t>> Cells;
    std::vector<std::int32_t> Large;

    bool Spans(const PlaneBox& box) const
    {
      return (std::floor(box.MaxU / this->Cell) - std::floor(box.MinU / this->Cell) + 1.0) *
        (std::floor(box.MaxV / this->Cell) - std::floor(box.MinV / this->Cell) + 1.0) >
        MaxCells;
    }

    template <typename Visit>
    bool ForCells(const PlaneBox& box, Visit&& visit) const
    {
      const auto x0 = static_cast<std::int64_t>(std::floor(box.MinU / this->Cell));
      const auto y0 = static_cast<std::int64_t>(std::floor(box.MinV / this->Cell));
      const auto x1 = static_cast<std::int64_t>(std::floor(box.MaxU / this->Cell));
      const auto y1 = static_cast<std::int64_t>(std::floor(box.MaxV / this->Cell));
      for (std::int64_t x = x0; x <= x1; ++x)
      {
        for (std::int64_t y = y0; y <= y1; ++y)
        {
          if (!visit(PairKey(x, y)))
          {
            return false;
          }
        }
      }
      return true;
    }

    void Add(const std::vector<double>& uv, const std::array<std::int32_t, 3>& tri, std::int32_t index)
    {
      const PlaneBox box = TriangleBox(uv.data(), tri.data());
      if (this->Spans(box))
      {
        this->Large.push_back(index);
        return;
      }
      this->ForCells(box, [&](std::uint64_t key) {
        this->Cells[key].push_back(index);
        return true;
      });
    }
  };

  // A neighbour's boundary edges, and the triangles around each of its points: BoundaryClear's,
  // made when first needed and kept up to date as charts are attached. The edges are kept in
  // hashed grids of every scale, each level's cells twice the size of the level below's: an
  // edge in the cells it passes through on the level where it spans at most about two, and a
  // cell made on every level above one that holds an edge (kept when the edge goes: a cell
  // that once held one). A query looks in the cells above its own level's cells along its
  // segment, and goes down only into made cells that it passes. So a long edge meets the short
  // ones near it without visiting the empty cells between, and a short one the long ones, which
  // are not in thousands of cells: a chart of long slivers side by side is bounded by two edges
  // across it and thousands of tiny rim edges.
  struct Outline
  {
    bool Made = false;
    double Cell = 0.0; // the finest level's
    int Levels = 0;
    std::size_t MadeEdges = 0, LiveEdges = 0; // at Make, and now
    std::vector<std::array<std::int32_t, 2>> Edges; // as the triangles run
    std::vector<int> LevelOf;          // per edge, the level of the cells it is kept in
    std::vector<std::uint32_t> SeenBy; // per edge, the last query that met it
    std::uint32_t Queries = 0;
    std::unordered_map<std::uint64_t, std::int32_t> EdgeOf; // the live ones, by their ends
    // Per level, the cells made, by cell, with the edges kept in them.
    std::vector<std::unordered_map<std::uint64_t, std::vector<std::int32_t>>> Nodes;
    std::vector<std::vector<std::int32_t>> TrianglesAt; // per local point

    double CellAt(int level) const { return std::ldexp(this->Cell, level); }

    // The boundary of the chart's triangles (their sides that no other reverses) and the
    // triangles around each point. False for a chart too degenerate for cells.
    bool Make(const FlatChart& chart)
    {
      std::vector<std::array<std::int32_t, 2>> sides, boundary;
      BoundarySides(chart.Triangles, sides, boundary);
      std::int32_t points = 0;
      for (const auto& tri : chart.Triangles)
      {
        points = std::max({ points, tri[0] + 1, tri[1] + 1, tri[2] + 1 });
      }
      const PlaneBox box = UVBox(chart);
      // The finest cells about the median edge's size (at most 2^40 times finer than the box),
      // the coarsest at least twice the box.
      std::vector<double> extents;
      for (const auto& edge : boundary)
      {
        extents.push_back(this->Extent(chart.UV, edge[0], edge[1]));
        if (!std::isfinite(extents.back()))
        {
          return false;
        }
      }
      const double size = std::max(box.Width(), box.Height());
      if (extents.empty() || !(size > 0.0) || !std::isfinite(size))
      {
        return false;
      }
      std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
      this->Cell = std::max(extents[extents.size() / 2], std::ldexp(size, -40));
      this->Levels = 1;
      while (this->CellAt(this->Levels - 1) < 2.0 * size)
      {
        ++this->Levels;
      }
      this->Nodes.assign(static_cast<std::size_t>(this->Levels), {});
      for (const auto& edge : boundary)
      {
        this->Add(chart.UV, edge[0], edge[1]);
      }
      this->MadeEdges = boundary.size();
      this->TrianglesAt.resize(static_cast<std::size_t>(points));
      for (std::size_t t = 0; t < chart.Triangles.size(); ++t)
      {
        for (const std::int32_t p : chart.Triangles[t])
        {
          this->TrianglesAt[p].push_back(static_cast<std::int32_t>(t));
        }
      }
      this->Made = true;
      return true;
    }

    static double Extent(const std::vector<double>& uv, std::int32_t from, std::int32_t to)
    {
      return std::max(
        std::abs(uv[2 * to] - uv[2 * from]), std::abs(uv[2 * to + 1] - uv[2 * from + 1]));
    }

    void Add(const std::vector<double>& uv, std::int32_t from, std::int32_t to)
    {
      const auto e = static_cast<std::int32_t>(this->Edges.size());
      this->Edges.push_back({ from, to });
      this->LevelOf.push_back(this->LevelFor(Extent(uv, from, to)));
      this->SeenBy.push_back(0);
      this->EdgeOf[PairKey(from, to)] = e;
      ++this->LiveEdges;
      this->Keep(uv, e, +1);
    }

    void Remove(const std::vector<double>& uv, std::int32_t from, std::int32_t to)
    {
      const auto found = this->EdgeOf.find(PairKey(from, to));
      if (found != this->EdgeOf.end())
      {
        this->Keep(uv, found->second, -1);
        this->EdgeOf.erase(found);
        --this->LiveEdges;
      }
    }

    // Enters (+1) or takes out (-1) edge e in the cells of its level that it passes through;
    // entering makes the cells above them (those not made yet: the cells above a made one are).
    void Keep(const std::vector<double>& uv, std::int32_t e, int change)
    {
      const int level = this->LevelOf[e];
      const double* a = uv.data() + 2 * this->Edges[e][0];
      const double* b = uv.data() + 2 * this->Edges[e][1];
      ForCells(a, b, this->CellAt(level), [&](std::int64_t x, std::int64_t y) {
        std::vector<std::int32_t>& kept = this->Nodes[level][PairKey(x, y)];
        if (change < 0)
        {
          const auto at = std::find(kept.begin(), kept.end(), e);
          if (at != kept.end())
          {
            kept.erase(at);
          }
          return true;
        }
        kept.push_back(e);
        // Arithmetic shifts: the cell above (floor division by 2, negative cells too).
        for (int up = level + 1; up < this->Levels; ++up)
        {
          x >>= 1;
          y >>= 1;
          if (!this->Nodes[up].try_emplace(PairKey(x, y)).second)
          {
            break;
          }
        }
        return true;
      });
    }

    // The level of the cells an edge of these end points is kept in: the finest where it
    // spans at most about two.
    int LevelFor(double extent) const
    {
      int level = 0;
      while (level + 1 < this->Levels && !(extent <= this->CellAt(level)))
      {
        ++level;
      }
      return level;
    }

    // Calls visit(e) for every edge kept in a cell that the segment from a to b passes through
    // (at least: cells are padded), until it returns false; false then. From the cells of the
    // segment's own level: the edges of coarser levels are in the cells above them, those of
    // finer levels in the cells below that it passes.
    template <typename Visit>
    bool ForEdgesNear(const double* a, const double* b, Visit&& visit) const
    {
      const int level = this->LevelFor(std::max(std::abs(b[0] - a[0]), std::abs(b[1] - a[1])));
      std::array<std::uint64_t, 64> last; // per level above, the last cell visited
      last.fill(~std::uint64_t{ 0 });
      return ForCells(a, b, this->CellAt(level), [&](std::int64_t x, std::int64_t y) {
        std::int64_t ux = x, uy = y;
        for (int up = level + 1; up < this->Levels; ++up)
        {
          ux >>= 1; // arithmetic shifts, as in Keep
          uy >>= 1;
          const std::uint64_t key = PairKey(ux, uy);
          if (key == last[up])
          {
            continue;
          }
          last[up] = key;
          const auto found = this->Nodes[up].find(key);
          if (found == this->Nodes[up].end())
          {
            continue;
          }
          for (const std::int32_t e : found->second)
          {
            if (!visit(e))
            {
              return false;
            }
          }
        }
        return this->Descend(level, x, y, a, b, visit);
      });
    }

    template <typename Visit>
    bool Descend(int level, std::int64_t x, std::int64_t y, const double* a, const double* b,
      Visit& visit) const
    {
      const auto found = this->Nodes[level].find(PairKey(x, y));
      if (found == this->Nodes[level].end())
      {
        return true;
      }
      for (const std::int32_t e : found->second)
      {
        if (!visit(e))
        {
          return false;
        }
      }
      for (int k = 0; level > 0 && k < 4; ++k)
      {
        const std::int64_t cx = 2 * x + (k & 1), cy = 2 * y + (k >> 1);
        if (SegmentMeetsCell(a, b, this->CellAt(level - 1), cx, cy) &&
          !this->Descend(level - 1, cx, cy, a, b, visit))
        {
          return false;
        }
      }
      return true;
    }

    // The padding ForCells gives a cell of size c for the segment a-b: rounding loses none.
    static double Pad(const double* a, const double* b, double c)
    {
      return 1e-6 * c +
        1e-12 * (std::abs(a[0]) + std::abs(a[1]) + std::abs(b[0]) + std::abs(b[1]));
    }

    // Whether the segment from a to b may pass through cell (x, y) of size c, padded: its box
    // meets the cell's and the cell's corners are not all strictly on one side of its line.
    static bool SegmentMeetsCell(
      const double* a, const double* b, double c, std::int64_t x, std::int64_t y)
    {
      const double pad = Pad(a, b, c);
      const double u0 = static_cast<double>(x) * c - pad;
      const double u1 = static_cast<double>(x + 1) * c + pad;
      const double v0 = static_cast<double>(y) * c - pad;
      const double v1 = static_cast<double>(y + 1) * c + pad;
      if (std::max(a[0], b[0]) < u0 || std::min(a[0], b[0]) > u1 || std::max(a[1], b[1]) < v0 ||
        std::min(a[1], b[1]) > v1)
      {
        return false;
      }
      const double du = b[0] - a[0], dv = b[1] - a[1];
      int above = 0, below = 0;
      for (const double u : { u0, u1 })
      {
        for (const double v : { v0, v1 })
        {
          const double side = du * (v - a[1]) - dv * (u - a[0]);
          above += side > 0.0 ? 1 : 0;
          below += side < 0.0 ? 1 : 0;
        }
      }
      return above < 4 && below < 4;
    }

    // Calls visit(column, row) for every cell of size c that the segment from a to b passes
    // through, row by row, each range padded so that rounding loses none; false when visit
    // stops.
    template <typename Visit>
    static bool ForCells(const double* a, const double* b, double c, Visit&& visit)
    {
      const double pad = Pad(a, b, c);
      const double low = std::min(a[1], b[1]) - pad, high = std::max(a[1], b[1]) + pad;
      const auto firstRow = static_cast<std::int64_t>(std::floor(low / c));
      const auto lastRow = static_cast<std::int64_t>(std::floor(high / c));
      const double dv = b[1] - a[1];
      auto uAt = [&](double v) {
        const double t = dv == 0.0 ? 0.0 : std::clamp((v - a[1]) / dv, 0.0, 1.0);
        return a[0] + t * (b[0] - a[0]);
      };
      for (std::int64_t row = firstRow; row <= lastRow; ++row)
      {
        const double bandLow = std::max(low, static_cast<double>(row) * c - pad);
        const double bandHigh = std::min(high, static_cast<double>(row + 1) * c + pad);
        double uLow = std::min(uAt(bandLow), uAt(bandHigh)) - pad;
        double uHigh = std::max(uAt(bandLow), uAt(bandHigh)) + pad;
        if (std::abs(dv) <= pad) // along the row: all of it
        {
          uLow = std::min(a[0], b[0]) - pad;
          uHigh = std::max(a[0], b[0]) + pad;
        }
        const auto firstColumn = static_cast<std::int64_t>(std::floor(uLow / c));
        const auto lastColumn = static_cast<std::int64_t>(std::floor(uHigh / c));
        for (std::int64_t column = firstColumn; column <= lastColumn; ++column)
        {
          if (!visit(column, row))
          {
            return false;
          }
        }
      }
      return true;
    }
  };

  // The shared edges form one simple path (not a loop, not several runs).
  bool OnePath()
  {
    const std::size_t edges = this->Path.size();
    if (edges == 0 || this->Held.size() != edges + 1)
    {
      return false; // a point count other than edges + 1: a loop or several runs
    }
    // Points of degree one (the ends) and two; then a walk from one end must take every edge.
    this->Degree.assign(this->Held.size(), 0);
    auto indexOf = [this](SeamIndex p) {
      for (std::size_t h = 0; h < this->Held.size(); ++h)
      {
        if (this->Held[h].first == p)
        {
          return h;
        }
      }
      return this->Held.size();
    };
    for (const auto& edge : this->Path)
    {
      ++this->Degree[indexOf(edge[0])];
      ++this->Degree[indexOf(edge[1])];
    }
    SeamIndex end = -1;
    for (std::size_t h = 0; h < this->Held.size(); ++h)
    {
      if (this->Degree[h] > 2)
      {
        return false;
      }
      end = this->Degree[h] == 1 ? this->Held[h].first : end;
    }
    if (end < 0)
    {
      return false;
    }
    this->Walked.assign(edges, 0);
    std::size_t walked = 0;
    for (SeamIndex at = end;;)
    {
      std::size_t next = edges;
      for (std::size_t e = 0; e < edges && next == edges; ++e)
      {
        next = !this->Walked[e] && (this->Path[e][0] == at || this->Path[e][1] == at) ? e : edges;
      }
      if (next == edges)
      {
        break;
      }
      this->Walked[next] = 1;
      ++walked;
      at = this->Path[next][0] == at ? this->Path[next][1] : this->Path[next][0];
    }
    return walked == edges;
  }

  // The conformal map of the small chart's triangles for the free points (local indices from
  // firstNew on in uv), the held ones fixed: a small least-squares system.
  bool Solve(const std::vector<SeamIndex>& small, std::vector<double>& uv, std::int32_t firstNew)
  {
    const auto numFree = static_cast<std::int32_t>(this->Free.size());
    if (numFree == 0)
    {
      return true;
    }
    this->Lscm.Reset(numFree);
    for (std::size_t i = 0; i < small.size(); ++i)
    {
      std::int32_t unknown[3];
      std::complex<double> held[3];
      for (int j = 0; j < 3; ++j)
      {
        const std::int32_t local = this->Corners[i][j];
        unknown[j] = local >= firstNew ? local - firstNew : -1;
        held[j] = { uv[2 * local], uv[2 * local + 1] };
      }
      this->Lscm.Add(this->Elements[i], unknown, held);
    }
    if (!this->Lscm.Solve(this->LscmSolution))
    {
      return false;
    }
    for (std::int32_t k = 0; k < numFree; ++k)
    {
      uv[2 * static_cast<std::size_t>(firstNew + k)] = this->LscmSolution[k].real();
      uv[2 * static_cast<std::size_t>(firstNew + k) + 1] = this->LscmSolution[k].imag();
    }
    return true;
  }

  // The attached triangles: not flipped or (nearly) empty, stretched within the merge limits,
  // and clear of each other and of the neighbour's triangles.
  bool Check(const std::vector<SeamIndex>& small, const FlatChart& large, std::size_t b)
  {
    const std::vector<double>& uv = large.UV;
    double weightedL2 = 0.0, weightedGrowth = 0.0, area = 0.0;
    const double maxLinfSquared = this->Options.MergeMaxLinf * this->Options.MergeMaxLinf;
    for (std::size_t i = 0; i < small.size(); ++i)
    {
      const auto& tri = this->Corners[i];
      const double u[3] = { uv[2 * tri[0]], uv[2 * tri[1]], uv[2 * tri[2]] };
      const double v[3] = { uv[2 * tri[0] + 1], uv[2 * tri[1] + 1], uv[2 * tri[2] + 1] };
      const double signedArea = 0.5 * ((u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]));
      if (!(signedArea > 1e-9 * this->Clean.Area[small[i]]))
      {
        return false;
      }
      const Element& element = this->Elements[i];
      const TriangleStretch stretch = StretchOfTriangle(element, u, v);
      if (!(stretch.LinfSquared <= maxLinfSquared))
      {
        return false;
      }
      weightedL2 += element.Area * stretch.L2Squared;
      weightedGrowth += element.Area * stretch.GrowthSquared;
      area += element.Area;
    }
    const double maxL2 = MergeStretchLimit(this->Options);
    const double maxGrowth = this->Options.MaxChartStretch > 0.0
      ? this->Options.MaxChartStretch
      : std::numeric_limits<double>::infinity();
    if (!(weightedL2 <= area * maxL2 * maxL2 && weightedGrowth <= area * maxGrowth * maxGrowth))
    {
      return false;
    }
    Grid& grid = this->Grids[b];
    if (grid.Cell == 0.0)
    {
      // Cells about twice the mean triangle's size.
      grid.Cell = 2.0 * std::sqrt(UVArea(large) / static_cast<double>(large.Triangles.size()));
      if (!(grid.Cell > 0.0) || !std::isfinite(grid.Cell))
      {
        return false;
      }
      for (std::size_t i = 0; i < large.Triangles.size(); ++i)
      {
        grid.Add(uv, large.Triangles[i], static_cast<std::int32_t>(i));
      }
    }
    // Boxes first: most pairs are far apart. The attached triangles among themselves first.
    SeamIndex first[3], second[3];
    this->Boxes.resize(small.size());
    for (std::size_t i = 0; i < small.size(); ++i)
    {
      const PlaneBox& box = this->Boxes[i] = TriangleBox(uv.data(), this->Corners[i].data());
      std::copy(this->Corners[i].begin(), this->Corners[i].end(), first);
      for (std::size_t j = 0; j < i; ++j)
      {
        std::copy(this->Corners[j].begin(), this->Corners[j].end(), second);
        if (!box.Apart(this->Boxes[j]) && InteriorsIntersect(uv.data(), first, second))
        {
          return false;
        }
      }
    }
    // Then against the neighbour's triangles near them, within a budget of comparisons. A
    // neighbour of long slivers side by side (a strip zigzagging across a disc) puts about the
    // square root of its triangle count near every point, and big boxes in its list of large
    // ones: past the budget its boundary near the attached triangles decides (BoundaryClear),
    // at a cost that grows with the boundary edges near them, not with the neighbour, and does
    // for every later attach to it. The benchmark's meshes need at most 64 comparisons per
    // attached triangle.
    if (this->Outlines[b].Made)
    {
      return this->BoundaryClear(large, b);
    }
    std::size_t budget = AttachComparisonsPerTriangle * small.size() + AttachComparisons;
    bool spent = false;
    for (std::size_t i = 0; i < small.size(); ++i)
    {
      const PlaneBox& box = this->Boxes[i];
      std::copy(this->Corners[i].begin(), this->Corners[i].end(), first);
      auto clearOf = [&](const std::vector<std::int32_t>& others) {
        for (const std::int32_t other : others)
        {
          if (budget-- == 0)
          {
            spent = true;
            return false;
          }
          const PlaneBox otherBox = TriangleBox(uv.data(), large.Triangles[other].data());
          std::copy(large.Triangles[other].begin(), large.Triangles[other].end(), second);
          if (!box.Apart(otherBox) && InteriorsIntersect(uv.data(), first, second))
          {
            return false;
          }
        }
        return true;
      };
      bool clear = clearOf(grid.Large);
      if (clear && grid.Spans(box))
      {
        this->Everyone.resize(large.Triangles.size());
        std::iota(this->Everyone.begin(), this->Everyone.end(), 0);
        clear = clearOf(this->Everyone);
      }
      else if (clear)
      {
        clear = grid.ForCells(box, [&](std::uint64_t key) {
          const auto cell = grid.Cells.find(key);
          return cell == grid.Cells.end() || clearOf(cell->second);
        });
      }
      if (spent)
      {
        return this->BoundaryClear(large, b);
      }
      if (!clear)
      {
        return false;
      }
    }
    return true;
  }

  // The small chart's boundary edges in the neighbour's local indices, in SmallBoundary.
  void FindSmallBoundary() { BoundarySides(this->Corners, this->SmallSides, this->SmallBoundary); }

  // Whether the small chart's triangles (Corners, counter-clockwise, clear of each other) are
  // clear of the neighbour b's, decided from the boundaries. Both charts are disks, the
  // neighbour's map is one-to-one, and the two share the held arc, on opposite sides of it
  // (consistently oriented neighbours). Were their interiors to meet, the small chart's
  // boundary would enter the neighbour's interior (a disk's interior is connected, and neither
  // chart holds the other: each has the arc on its boundary), and, following it back to the
  // arc, leave it somewhere: across or onto a boundary edge of the neighbour, which no edge of
  // the small chart's boundary off the arc may meet (exactly: SegmentsStrictlyApart), or at a
  // held point, where the triangles around it are compared.
  bool BoundaryClear(const FlatChart& large, std::size_t b)
  {
    Outline& outline = this->Outlines[b];
    // Made again once its boundary has grown four times over (charts of slivers gain an edge
    // of their rim with each attach), so that the cells keep fitting it.
    if (outline.Made && outline.LiveEdges > 4 * outline.MadeEdges)
    {
      outline = Outline();
    }
    if (!outline.Made && !outline.Make(large))
    {
      return false;
    }
    const std::vector<double>& uv = large.UV;
    this->FindSmallBoundary();
    for (const auto& edge : this->SmallBoundary)
    {
      const std::int32_t p = edge[0], q = edge[1];
      if (outline.EdgeOf.count(PairKey(q, p)))
      {
        continue; // on the held arc
      }
      const double* a = uv.data() + 2 * p;
      const double* c = uv.data() + 2 * q;
      // An edge across many cells is in each of them: compared once per edge of the query.
      if (++outline.Queries == 0) // after 2^32 queries, the stamps start again from none
      {
        std::fill(outline.SeenBy.begin(), outline.SeenBy.end(), 0);
        outline.Queries = 1;
      }
      const std::uint32_t query = outline.Queries;
      const bool clear = outline.ForEdgesNear(a, c, [&](std::int32_t e) {
        if (outline.SeenBy[e] == query)
        {
          return true;
        }
        outline.SeenBy[e] = query;
        const std::int32_t from = outline.Edges[e][0], to = outline.Edges[e][1];
        if (from == p || from == q || to == p || to == q)
        {
          return true; // meeting at a held point: the triangles there decide
        }
        return SegmentsStrictlyApart(a, c, uv.data() + 2 * from, uv.data() + 2 * to);
      });
      if (!clear)
      {
        return false;
      }
    }
    SeamIndex first[3], second[3];
    for (const auto& held : this->Held)
    {
      const std::int32_t point = held.second;
      for (const auto& tri : this->Corners)
      {
        if (tri[0] != point && tri[1] != point && tri[2] != point)
        {
          continue;
        }
        std::copy(tri.begin(), tri.end(), first);
        for (const std::int32_t t : outline.TrianglesAt[point])
        {
          std::copy(large.Triangles[t].begin(), large.Triangles[t].end(), second);
          if (InteriorsIntersect(uv.data(), first, second))
          {
            return false;
          }
        }
      }
    }
    return true;
  }

  const CleanMesh& Clean;
  const AtlasOptions& Options;
  const ChartLimits Limits;
  std::vector<FlatChart>& Charts;
  std::vector<std::vector<SeamIndex>>& Members;
  std::vector<std::int32_t>& ChartOf;
  std::vector<std::int32_t> PositionOf; // per kept triangle, its index in its chart
  std::vector<std::int32_t> LocalOf;    // per point, its local index in b during Attach (or -1)
  std::vector<SeamIndex> FanStart, Fans;
  std::vector<Grid> Grids; // per chart, made when a chart is first attached to
  std::vector<Outline> Outlines; // per chart, made when BoundaryClear first needs it
  // Scratch of Attach.
  std::vector<std::pair<SeamIndex, std::int32_t>> Held; // shared point, its local index in b
  std::vector<std::array<SeamIndex, 2>> Path;           // shared edges
  std::vector<SeamIndex> Free;                          // the small chart's other points
  std::vector<std::array<std::int32_t, 3>> Corners;     // the small chart's triangles in b
  std::vector<Element> Elements;                        // and in their own planes
  std::vector<int> Degree;
  std::vector<char> Walked;
  ConformalSystem Lscm; // Solve's system and solution, whose memory attaches reuse
  std::vector<std::complex<double>> LscmSolution;
  std::vector<PlaneBox> Boxes; // the small chart's triangles' uv boxes
  std::vector<std::int32_t> Everyone;       // 0 .. the neighbour's triangle count
  std::vector<std::array<std::int32_t, 2>> SmallSides, SmallBoundary; // FindSmallBoundary's
};

} // namespace

SeamIndex AttachSmallCharts(const CleanMesh& clean, const AtlasOptions& options,
  std::size_t maxTriangles, std::vector<FlatChart>& charts,
  std::vector<std::vector<SeamIndex>>& members, std::vector<std::int32_t>& chartOf,
  std::vector<double>& cost, std::vector<double>& gutterShare,
  const std::function<double(const FlatChart&, double&)>& packingCost)
{
  ChartAttacher attacher(clean, options, charts, members, chartOf);
  return attacher.AttachAll(maxTriangles, cost, gutterShare, packingCost);
}

} // namespace atlas
} // namespace txk
