// Chart rotation and packing for ComputeAtlas (txk/Atlas.h, step 6).
#include "AtlasInternal.h"
#include "PlanePoint.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace txk
{
namespace atlas
{
namespace
{

using detail::Orient;
using detail::Point2;

// Andrew's monotone chain; counter-clockwise, no repeated end point.
std::vector<Point2> ConvexHull(std::vector<Point2> points)
{
  std::sort(points.begin(), points.end(),
    [](const Point2& a, const Point2& b) { return a.X != b.X ? a.X < b.X : a.Y < b.Y; });
  if (points.size() < 3)
  {
    return points;
  }
  std::vector<Point2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point2& p : points)
  {
    while (k >= 2 && Orient(hull[k - 2], hull[k - 1], p) <= 0.0)
    {
      --k;
    }
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;)
  {
    while (k >= lower && Orient(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
    {
      --k;
    }
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Rotates the chart to the minimum-area rectangle around its hull (one side along a hull edge)
// and moves its lower-left corner to the origin. Returns the extents.
Point2 AlignChart(FlatChart& chart, bool rotate)
{
  const std::size_t n = chart.UV.size() / 2;
  double cosA = 1.0, sinA = 0.0;
  if (rotate && n >= 3)
  {
    std::vector<Point2> points(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      points[i] = { chart.UV[2 * i], chart.UV[2 * i + 1] };
    }
    const std::vector<Point2> hull = ConvexHull(std::move(points));
    // Every hull edge is a candidate side (the smallest rectangle has one along a hull edge).
    // Rotating calipers: as the side turns counter-clockwise along the hull, the points
    // farthest ahead, farthest from it and farthest behind turn with it, so each walks round
    // the hull once: O(h) for h hull points.
    const std::size_t h = hull.size();
    auto next = [h](std::size_t i) { return i + 1 == h ? 0 : i + 1; };
    std::size_t ahead = 0, across = 0, behind = 0;
    bool started = false;
    double bestArea = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < h && h >= 2; ++e)
    {
      const Point2& a = hull[e];
      const Point2& b = hull[next(e)];
      const double length = std::hypot(b.X - a.X, b.Y - a.Y);
      if (!(length > 0.0))
      {
        continue;
      }
      const double c = (b.X - a.X) / length, s = (b.Y - a.Y) / length;
      auto along = [&](std::size_t i) { return c * hull[i].X + s * hull[i].Y; };
      auto off = [&](std::size_t i) { return -s * hull[i].X + c * hull[i].Y; };
      if (!started)
      {
        for (std::size_t i = 0; i < h; ++i)
        {
          ahead = along(i) > along(ahead) ? i : ahead;
          across = off(i) > off(across) ? i : across;
          behind = along(i) < along(behind) ? i : behind;
        }
        started = true;
      }
      // Each walk stops where the next point is no better (a hull has no flat run: its
      // collinear points are dropped); h steps at most, whatever the rounding.
      for (std::size_t k = 0; k < h && along(next(ahead)) > along(ahead); ++k)
      {
        ahead = next(ahead);
      }
      for (std::size_t k = 0; k < h && off(next(across)) > off(across); ++k)
      {
        across = next(across);
      }
      for (std::size_t k = 0; k < h && along(next(behind)) < along(behind); ++k)
      {
        behind = next(behind);
      }
      const double bottom = std::min(off(e), off(next(e)));
      const double area = (along(ahead) - along(behind)) * (off(across) - bottom);
      if (area < bestArea)
      {
        bestArea = area;
        cosA = c;
        sinA = s;
      }
    }
  }
  PlaneBox box;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double x = chart.UV[2 * i], y = chart.UV[2 * i + 1];
    const double u = cosA * x + sinA * y, v = -sinA * x + cosA * y;
    chart.UV[2 * i] = u;
    chart.UV[2 * i + 1] = v;
    box.Add(u, v);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    chart.UV[2 * i] -= box.MinU;
    chart.UV[2 * i + 1] -= box.MinV;
  }
  return { box.Width(), box.Height() };
}

// A chart's conservative cover on the working grid at one scale and quarter turn: one bit per
// cell its triangles, dilated by the margin, touch (a superset: no gutter is lost), and per row
// the runs of set cells, which is what Grid::Fit tests.
struct Mask
{
  int Width = 0, Height = 0; // cells
  int Words = 0;             // 64-cell words per row
  std::vector<std::uint64_t> Bits;
  std::vector<std::array<int, 2>> Runs; // [first, last] cell, row after row
  std::vector<int> RowStart;            // Height + 1 offsets into Runs
  std::vector<int> LongestRun;          // per row, in cells (0: empty row)
  std::vector<int> TestOrder;           // the rows to test first: they reject first
  int Widest = 0;                       // the row with the longest run
  std::uint64_t Key = 0;                // a hash of the size and bits (equal masks, equal keys)

  void Reset(int width, int height)
  {
    this->Width = width;
    this->Height = height;
    this->Words = (width + 63) / 64;
    this->Bits.assign(static_cast<std::size_t>(this->Words) * height, 0);
  }

  // Sets cells first..last of a row.
  void Set(int row, int first, int last)
  {
    std::uint64_t* bits = &this->Bits[static_cast<std::size_t>(row) * this->Words];
    const int firstWord = first / 64, lastWord = last / 64;
    const std::uint64_t head = ~std::uint64_t{ 0 } << (first % 64);
    const std::uint64_t tail = ~std::uint64_t{ 0 } >> (63 - last % 64);
    if (firstWord == lastWord)
    {
      bits[firstWord] |= head & tail;
      return;
    }
    bits[firstWord] |= head;
    for (int w = firstWord + 1; w < lastWord; ++w)
    {
      bits[w] = ~std::uint64_t{ 0 };
    }
    bits[lastWord] |= tail;
  }

  bool SameBits(const Mask& other) const
  {
    return this->Width == other.Width && this->Height == other.Height && this->Bits == other.Bits;
  }

  // Runs, longest runs, test order and key from the bits.
  void BuildRuns()
  {
    std::uint64_t key = 0x9E3779B97F4A7C15ULL ^ (static_cast<std::uint64_t>(this->Width) << 32) ^
      static_cast<std::uint64_t>(this->Height);
    for (const std::uint64_t word : this->Bits)
    {
      key = (key ^ word) * 0xFF51AFD7ED558CCDULL;
      key ^= key >> 29;
    }
    this->Key = key;
    this->Runs.clear();
    this->RowStart.assign(static_cast<std::size_t>(this->Height) + 1, 0);
    this->LongestRun.assign(static_cast<std::size_t>(this->Height), 0);
    for (int row = 0; row < this->Height; ++row)
    {
      const std::uint64_t* bits = &this->Bits[static_cast<std::size_t>(row) * this->Words];
      int runStart = -1;
      for (int w = 0; w < this->Words; ++w)
      {
        std::uint64_t word = bits[w];
        if (runStart < 0 && word == 0)
        {
          continue;
        }
        if (runStart >= 0 && word == ~std::uint64_t{ 0 })
        {
          continue;
        }
        // Walk the word's transitions between set and clear cells.
        int bit = 0;
        while (bit < 64)
        {
          if (runStart < 0)
          {
            const std::uint64_t rest = word >> bit;
            if (rest == 0)
            {
              break;
            }
            bit += CountTrailingZeros(rest);
            runStart = 64 * w + bit;
          }
          else
          {
            const std::uint64_t rest = ~word >> bit;
            if (rest == 0)
            {
              break;
            }
            bit += CountTrailingZeros(rest);
            this->AddRun(row, runStart, 64 * w + bit - 1);
            runStart = -1;
          }
        }
      }
      if (runStart >= 0)
      {
        this->AddRun(row, runStart, std::min(64 * this->Words, this->Width) - 1);
      }
      this->RowStart[row + 1] = static_cast<int>(this->Runs.size());
    }
    // Test order: the widest row, then rows spread evenly over the height (halving strides):
    // far-apart rows meet different obstacles, so a position fails after few rows.
    this->TestOrder.clear();
    int widest = 0;
    for (int row = 0; row < this->Height; ++row)
    {
      if (this->LongestRun[row] > this->LongestRun[widest])
      {
        widest = row;
      }
    }
    this->Widest = widest;
    std::vector<char> added(static_cast<std::size_t>(this->Height), 0);
    added[widest] = 1;
    if (this->LongestRun[widest] > 0)
    {
      this->TestOrder.push_back(widest);
    }
    int stride = 1;
    while (2 * stride < this->Height)
    {
      stride *= 2;
    }
    for (; stride >= 1; stride /= 2)
    {
      for (int row = 0; row < this->Height; row += stride)
      {
        if (!added[row] && this->LongestRun[row] > 0)
        {
          added[row] = 1;
          this->TestOrder.push_back(row);
        }
      }
    }
  }

  static int CountTrailingZeros(std::uint64_t v) { return __builtin_ctzll(v); }

  // Mask row r cannot sit on a grid row whose longest free interval is `freeLength` cells
  // (shorter than the row's longest run) with the mask's bottom on `bottom`. No mask row with a
  // run longer than freeLength can sit there either, so the next bottom worth testing puts the
  // highest row below r that is short enough there, or the mask wholly above it.
  int NextBottom(int bottom, int r, int freeLength) const
  {
    const int gridRow = bottom + r;
    for (int below = r - 1; below >= 0; --below)
    {
      if (this->LongestRun[below] <= freeLength)
      {
        return gridRow - below;
      }
    }
    return gridRow + 1;
  }

private:
  void AddRun(int row, int first, int last)
  {
    this->Runs.push_back({ first, last });
    this->LongestRun[row] = std::max(this->LongestRun[row], last - first + 1);
  }
};

// Where a point of the aligned chart (in [0,w]x[0,h] surface units) lands inside its mask, in
// texels, for a scale, margin and quarter turn (counter-clockwise). The mask of quarter 0 spans
// width x height cells of `cell` texels; turned masks are that mask's bits turned, so the turned
// point is turned about the mask's cell box (the mask stays a superset of the dilated chart).
struct MaskFrame
{
  double Scale = 1.0, Margin = 0.0;
  double BoxWidth = 0.0, BoxHeight = 0.0; // texels: quarter 0 mask's width and height in cells x cell
  int Quarter = 0;

  Point2 operator()(double x, double y) const
  {
    const double px = x * this->Scale + this->Margin, py = y * this->Scale + this->Margin;
    switch (this->Quarter)
    {
      case 1:
        return { this->BoxHeight - py, px };
      case 2:
        return { this->BoxWidth - px, this->BoxHeight - py };
      case 3:
        return { py, this->BoxWidth - px };
      default:
        return { px, py };
    }
  }
};

// A chart's boundary: its edges used by one triangle, and the triangles having one.
struct ChartOutline
{
  std::vector<std::uint8_t> OnBoundary; // per local triangle
  std::vector<std::array<std::int32_t, 2>> Edges;
  bool Manifold = true; // no edge used by more than two triangles: the edges bound the chart
};

// A side of a chart's triangle: its end points (Low < High) and the triangle.
struct ChartEdge
{
  std::int32_t Low, High;
  std::size_t Triangle;
};

// Every side of the chart's triangles, sorted: the sides of one edge are side by side.
std::vector<ChartEdge> SortedEdges(const FlatChart& chart)
{
  std::vector<ChartEdge> edges;
  edges.reserve(3 * chart.Triangles.size());
  for (std::size_t t = 0; t < chart.Triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = chart.Triangles[t][k], b = chart.Triangles[t][(k + 1) % 3];
      edges.push_back({ std::min(a, b), std::max(a, b), t });
    }
  }
  std::sort(edges.begin(), edges.end(), [](const ChartEdge& x, const ChartEdge& y) {
    if (x.Low != y.Low)
    {
      return x.Low < y.Low;
    }
    return x.High != y.High ? x.High < y.High : x.Triangle < y.Triangle;
  });
  return edges;
}

ChartOutline FindOutline(const FlatChart& chart)
{
  const std::vector<ChartEdge> edges = SortedEdges(chart);
  ChartOutline outline;
  outline.OnBoundary.assign(chart.Triangles.size(), 0);
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].Low == edges[i].Low && edges[j].High == edges[i].High)
    {
      ++j;
    }
    if (j - i > 2)
    {
      outline.Manifold = false;
    }
    if (j - i != 2)
    {
      for (std::size_t k = i; k < j; ++k)
      {
        outline.OnBoundary[edges[k].Triangle] = 1;
        outline.Edges.push_back({ edges[k].Low, edges[k].High });
      }
    }
    i = j;
  }
  return outline;
}

// Sets every cell that a segment (n = 2) or a triangle (n = 3), dilated by `dilation` texels
// in x and y, touches.
void SetDilatedCells(const Point2* p, int n, double dilation, double cell, Mask& mask)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double inverseCell = 1.0 / cell;
  double yMin = inf, yMax = -inf;
  for (int k = 0; k < n; ++k)
  {
    yMin = std::min(yMin, p[k].Y);
    yMax = std::max(yMax, p[k].Y);
  }
  const int firstRow = std::max(0, static_cast<int>(std::floor((yMin - dilation) * inverseCell)));
  const int lastRow =
    std::min(mask.Height - 1, static_cast<int>(std::floor((yMax + dilation) * inverseCell)));
  for (int row = firstRow; row <= lastRow; ++row)
  {
    // The shape clipped to the row's strip widened by the dilation: its x extent is reached at
    // vertices inside the strip or where sides cross the strip's lines.
    const double y0 = row * cell - dilation, y1 = (row + 1) * cell + dilation;
    double xMin = inf, xMax = -inf;
    for (int k = 0; k < n; ++k)
    {
      const Point2& a = p[k];
      const Point2& b = p[(k + 1) % n];
      if (a.Y >= y0 && a.Y <= y1)
      {
        xMin = std::min(xMin, a.X);
        xMax = std::max(xMax, a.X);
      }
      for (const double y : { y0, y1 })
      {
        if ((a.Y - y) * (b.Y - y) < 0.0)
        {
          const double x = a.X + (y - a.Y) * (b.X - a.X) / (b.Y - a.Y);
          xMin = std::min(xMin, x);
          xMax = std::max(xMax, x);
        }
      }
    }
    if (xMin > xMax)
    {
      continue;
    }
    const int first = std::max(0, static_cast<int>(std::floor((xMin - dilation) * inverseCell)));
    const int last =
      std::min(mask.Width - 1, static_cast<int>(std::floor((xMax + dilation) * inverseCell)));
    if (first <= last)
    {
      mask.Set(row, first, last);
    }
  }
}

// Rasterizes the chart (quarter 0) conservatively. A chart dilated by the margin is the chart
// plus its boundary dilated by the margin: the boundary edges are rasterized dilated, and every
// other cell the chart touches lies wholly inside it, so its centre does: those are filled row
// by row between crossings of the boundary edges (even-odd; the uv triangles do not overlap).
// So the cost grows with the boundary, not the triangles. A chart whose edges do not bound it
// (non-manifold) has all its triangles rasterized, its boundary triangles dilated.
void RasterizeChart(const FlatChart& chart, const ChartOutline& outline, Point2 extent,
  double scale, double margin, double cell, Mask& mask, std::vector<std::pair<int, double>>& crossings)
{
  const double width = extent.X * scale + 2.0 * margin;
  const double height = extent.Y * scale + 2.0 * margin;
  mask.Reset(static_cast<int>(std::floor(width / cell)) + 1,
    static_cast<int>(std::floor(height / cell)) + 1);
  const double inverseCell = 1.0 / cell;
  const bool fillInterior = outline.Manifold && !outline.Edges.empty();
  if (fillInterior)
  {
    crossings.clear();
    for (const auto& edge : outline.Edges)
    {
      const double xa = chart.UV[2 * edge[0]] * scale + margin;
      const double ya = chart.UV[2 * edge[0] + 1] * scale + margin;
      const double xb = chart.UV[2 * edge[1]] * scale + margin;
      const double yb = chart.UV[2 * edge[1] + 1] * scale + margin;
      // Row centres y = (row + 1/2) cell with min(ya, yb) <= y < max(ya, yb): a shared end
      // point is counted once.
      const double low = std::min(ya, yb), high = std::max(ya, yb);
      const int firstRow = std::max(0, static_cast<int>(std::ceil(low * inverseCell - 0.5)));
      const int lastRow =
        std::min(mask.Height - 1, static_cast<int>(std::ceil(high * inverseCell - 0.5)) - 1);
      for (int row = firstRow; row <= lastRow; ++row)
      {
        const double y = (row + 0.5) * cell;
        crossings.emplace_back(row, xa + (y - ya) * (xb - xa) / (yb - ya));
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2)
    {
      if (crossings[i + 1].first != crossings[i].first)
      {
        // An odd count on a row (rounding at a vertex exactly on a centre line): resync.
        --i;
        continue;
      }
      const int row = crossings[i].first;
      const int first = std::max(0, static_cast<int>(std::ceil(crossings[i].second * inverseCell - 0.5)));
      const int last = std::min(mask.Width - 1,
        static_cast<int>(std::floor(crossings[i + 1].second * inverseCell - 0.5)));
      if (first <= last)
      {
        mask.Set(row, first, last);
      }
    }
  }
  auto point = [&](std::int32_t i) {
    return Point2{ chart.UV[2 * i] * scale + margin, chart.UV[2 * i + 1] * scale + margin };
  };
  if (fillInterior)
  {
    for (const auto& edge : outline.Edges)
    {
      const Point2 p[2] = { point(edge[0]), point(edge[1]) };
      SetDilatedCells(p, 2, margin, cell, mask);
    }
    return;
  }
  for (std::size_t t = 0; t < chart.Triangles.size(); ++t)
  {
    const auto& tri = chart.Triangles[t];
    const Point2 p[3] = { point(tri[0]), point(tri[1]), point(tri[2]) };
    SetDilatedCells(p, 3, outline.OnBoundary[t] ? margin : 0.0, cell, mask);
  }
}

// Transposes a 64 x 64 bit block in place: bit j of word i becomes bit i of word j.
void Transpose64(std::uint64_t block[64])
{
  std::uint64_t m = 0x00000000FFFFFFFFULL;
  for (int j = 32; j != 0; j >>= 1, m ^= (m << j))
  {
    for (int k = 0; k < 64; k = ((k | j) + 1) & ~j)
    {
      const std::uint64_t t = ((block[k] >> j) ^ block[k | j]) & m;
      block[k] ^= t << j;
      block[k | j] ^= t;
    }
  }
}

// The source's three quarter turn (cell (x, y) of a W x H mask to (y, W-1-x)) by 64 x 64 block
// transposes: a transpose with the rows in reverse order. Costs about a word operation per 64
// cells, where turning cell by cell costs one per cell.
void TurnThreeQuarters(const Mask& source, Mask& turned)
{
  const int w = source.Width, h = source.Height;
  turned.Reset(h, w);
  std::uint64_t block[64];
  for (int rowBlock = 0; rowBlock * 64 < h; ++rowBlock)
  {
    for (int word = 0; word < source.Words; ++word)
    {
      for (int i = 0; i < 64; ++i)
      {
        const int row = 64 * rowBlock + i;
        block[i] = row < h ? source.Bits[static_cast<std::size_t>(row) * source.Words + word] : 0;
      }
      Transpose64(block);
      // block[j]: source column 64 word + j, bit i = source row 64 rowBlock + i.
      for (int j = 0; j < 64; ++j)
      {
        const int x = 64 * word + j;
        if (x >= w)
        {
          break;
        }
        turned.Bits[static_cast<std::size_t>(w - 1 - x) * turned.Words + rowBlock] = block[j];
      }
    }
  }
}

// The mask turned by half a turn: cell (x, y) of a W x H mask goes to (W-1-x, H-1-y), so each
// run moves whole.
void HalfTurnMask(const Mask& source, Mask& turned)
{
  const int w = source.Width, h = source.Height;
  turned.Reset(w, h);
  for (int row = 0; row < h; ++row)
  {
    for (int run = source.RowStart[row]; run < source.RowStart[row + 1]; ++run)
    {
      turned.Set(h - 1 - row, w - 1 - source.Runs[run][1], w - 1 - source.Runs[run][0]);
    }
  }
}

// The working grid: per row, its free cells as sorted disjoint intervals, and the longest one
// (a cheap reject). A mask's run of L cells starting `first` cells into the mask fits at column x
// exactly when some free interval [a, b] with b - a + 1 >= L holds it, i.e. x in
// [a - first, b - last]: intersecting these candidate intervals over the mask's runs gives every
// column where the mask fits, at a cost that grows with the number of free intervals long enough
// (few: packed rows keep only small holes) rather than with the grid's width.
class Grid
{
public:
  using Interval = std::array<int, 2>;

  // Empties the grid. Packings follow one another at a few grid sizes: the rows' interval
  // lists keep their memory.
  void Reset(int size, int rows)
  {
    this->Size = size;
    this->Rows = rows;
    this->Free.resize(static_cast<std::size_t>(rows));
    for (std::vector<Interval>& free : this->Free)
    {
      free.assign(1, { 0, size - 1 });
    }
    this->LongestFree.assign(static_cast<std::size_t>(rows), size);
    // Intersections of sorted disjoint intervals within [0, size): at most one per two cells.
    this->Candidates.resize(static_cast<std::size_t>(size) / 2 + 2);
    this->Next.resize(this->Candidates.size());
    this->BlockLongest.assign(static_cast<std::size_t>(rows + BlockRows - 1) / BlockRows, size);
  }

  // The lowest bottom row in [row, end) where the mask's widest row meets a long enough free
  // interval (a necessary condition for Fit), or end. Blocks of rows whose longest free
  // interval is too short are skipped whole: filled rows below the packing's top cost little.
  int NextCandidate(const Mask& mask, int row, int end) const
  {
    const int widest = mask.Widest;
    const int length = mask.LongestRun[widest];
    while (row < end)
    {
      const int r = row + widest;
      if (this->BlockLongest[r / BlockRows] < length)
      {
        row = (r / BlockRows + 1) * BlockRows - widest;
        continue;
      }
      const int blockEnd = std::min(end, (r / BlockRows + 1) * BlockRows - widest);
      while (row < blockEnd)
      {
        const int freeLength = this->LongestFree[row + widest];
        if (freeLength >= length)
        {
          return row;
        }
        row = mask.NextBottom(row, widest, freeLength);
      }
    }
    return std::min(row, end);
  }

  // The leftmost column where the mask fits with its bottom row on `row`, or -1 with
  // *nextRow the lowest bottom row above it that may fit. The mask row that rejected a position
  // moves forward in its test order, as it is likely to reject the next row too: to the front
  // when it was too long for its grid row alone, and second when it did not line up with the
  // rows before it (the first row then still narrows the columns).
  int Fit(Mask& mask, int row, int* nextRow)
  {
    *nextRow = row + 1;
    auto reject = [&mask](std::size_t i, std::size_t to) {
      if (i > to)
      {
        std::rotate(mask.TestOrder.begin() + to, mask.TestOrder.begin() + i,
          mask.TestOrder.begin() + i + 1);
      }
      return -1;
    };
    // Most calls pass this check: first all rows at once (the loop vectorizes), and only when
    // a row fails, in the test order, to find the same row and the same skip.
    const int* freeLengths = &this->LongestFree[static_cast<std::size_t>(row)];
    const int* runLengths = mask.LongestRun.data();
    int tooShort = 0;
    for (int r = 0; r < mask.Height; ++r)
    {
      tooShort |= freeLengths[r] < runLengths[r] ? 1 : 0;
    }
    for (std::size_t i = 0; tooShort && i < mask.TestOrder.size(); ++i)
    {
      const int r = mask.TestOrder[i];
      const int freeLength = this->LongestFree[row + r];
      if (freeLength < mask.LongestRun[r])
      {
        *nextRow = mask.NextBottom(row, r, freeLength);
        return reject(i, 0);
      }
    }
    // Candidate columns, sorted disjoint intervals, in two scratch buffers that swap roles (raw
    // pointers: the compiler keeps them in registers, which a vector's push_back does not allow).
    Interval* candidates = this->Candidates.data();
    Interval* next = this->Next.data();
    std::size_t numCandidates = 1;
    candidates[0] = { 0, this->Size - mask.Width };
    for (std::size_t i = 0; i < mask.TestOrder.size(); ++i)
    {
      const int r = mask.TestOrder[i];
      const std::vector<Interval>& free = this->Free[row + r];
      for (int run = mask.RowStart[r]; run < mask.RowStart[r + 1]; ++run)
      {
        const int first = mask.Runs[run][0], last = mask.Runs[run][1];
        const int length = last - first + 1;
        // Intersect the candidates with the columns this run allows (sorted and disjoint too).
        // Only the free intervals that can reach a candidate matter: from the first one ending
        // at or after the first candidate's run, up to the last candidate's run.
        std::size_t numNext = 0;
        std::size_t c = 0;
        const int reachFirst = candidates[0][0] + last;
        const int reachLast = candidates[numCandidates - 1][1] + first;
        auto f = std::lower_bound(free.begin(), free.end(), reachFirst,
          [](const Interval& interval, int x) { return interval[1] < x; });
        for (; f != free.end() && (*f)[0] <= reachLast; ++f)
        {
          if ((*f)[1] - (*f)[0] + 1 < length)
          {
            continue;
          }
          const int from = (*f)[0] - first, to = (*f)[1] - last;
          while (c < numCandidates && candidates[c][1] < from)
          {
            ++c;
          }
          for (std::size_t k = c; k < numCandidates && candidates[k][0] <= to; ++k)
          {
            const int low = std::max(from, candidates[k][0]);
            const int high = std::min(to, candidates[k][1]);
            if (low <= high)
            {
              next[numNext++] = { low, high };
            }
          }
          if (c == numCandidates)
          {
            break;
          }
        }
        std::swap(candidates, next);
        numCandidates = numNext;
        if (numCandidates == 0)
        {
          return reject(i, 1);
        }
      }
    }
    return candidates[0][0];
  }

  void Place(const Mask& mask, int column, int row)
  {
    for (int r = 0; r < mask.Height; ++r)
    {
      if (mask.RowStart[r] == mask.RowStart[r + 1])
      {
        continue;
      }
      // Subtract the runs (sorted, disjoint) from the row's free intervals.
      std::vector<Interval>& free = this->Free[row + r];
      this->Remaining.clear();
      int run = mask.RowStart[r];
      for (const Interval& f : free)
      {
        int from = f[0];
        while (run < mask.RowStart[r + 1] && column + mask.Runs[run][1] < from)
        {
          ++run;
        }
        for (int k = run; k < mask.RowStart[r + 1] && column + mask.Runs[k][0] <= f[1]; ++k)
        {
          const int takenFirst = column + mask.Runs[k][0], takenLast = column + mask.Runs[k][1];
          if (takenFirst > from)
          {
            this->Remaining.push_back({ from, takenFirst - 1 });
          }
          from = std::max(from, takenLast + 1);
        }
        if (from <= f[1])
        {
          this->Remaining.push_back({ from, f[1] });
        }
      }
      free.assign(this->Remaining.begin(), this->Remaining.end());
      int longest = 0;
      for (const Interval& f : free)
      {
        longest = std::max(longest, f[1] - f[0] + 1);
      }
      this->LongestFree[row + r] = longest;
    }
    for (int block = row / BlockRows; block <= (row + mask.Height - 1) / BlockRows; ++block)
    {
      const int first = block * BlockRows, last = std::min(this->Rows, first + BlockRows);
      this->BlockLongest[block] =
        *std::max_element(this->LongestFree.begin() + first, this->LongestFree.begin() + last);
    }
  }

  int Size = 0, Rows = 0;

private:
  std::vector<std::vector<Interval>> Free;
  std::vector<int> LongestFree;
  static constexpr int BlockRows = 16;
  std::vector<int> BlockLongest; // per block of BlockRows rows, the largest LongestFree
  std::vector<Interval> Candidates, Next; // Fit's scratch, sized by Reset
  std::vector<Interval> Remaining;        // Place's scratch
};

struct Placement
{
  int Quarter = 0;
  int Column = 0, Row = 0; // cells
};

// One packing: the scale, the working grid's cell (texels) and every chart's placement.
struct Packing
{
  double Scale = 0.0;
  double Cell = 1.0;
  std::vector<Placement> Placements;
  std::vector<Point2> Boxes; // per chart, quarter 0 mask's cell box in texels (MaskFrame)
};

// Every chart's masks at one scale and cell size, made when first needed: packings of other
// orders at the same scale reuse them (rasterizing costs as much as the triangles). And the
// working grid, emptied for each packing.
struct MaskCache
{
  Grid WorkingGrid;
  std::unordered_map<std::uint64_t, std::pair<const Mask*, int>> LowestRow; // PackAtScale's
  double Scale = -1.0, Cell = -1.0;
  std::vector<std::array<Mask, 4>> Masks;
  std::vector<std::uint8_t> Ready;
  std::vector<std::pair<int, double>> Crossings; // scratch
};

// Places the charts in `order`, each at the position and quarter turn with the lowest top
// (then the leftmost), scanning rows from the bottom so that small charts fill the holes left
// between big ones. The grid is gridSize cells wide and twice as high (room above the square,
// to measure how much too large a scale is); returns the rows used (the highest top), or -1
// when a chart does not fit even so.
int PackAtScale(const std::vector<FlatChart>& charts,
  const std::vector<ChartOutline>& outlines, const std::vector<Point2>& extents,
  const std::vector<std::size_t>& order, int gridSize, double cell, double margin, double scale,
  bool rotate, MaskCache& cache, Packing& packing)
{
  Grid& grid = cache.WorkingGrid;
  grid.Reset(gridSize, 2 * gridSize);
  packing.Scale = scale;
  packing.Cell = cell;
  packing.Placements.assign(charts.size(), {});
  packing.Boxes.assign(charts.size(), {});
  if (cache.Scale != scale || cache.Cell != cell)
  {
    cache.Scale = scale;
    cache.Cell = cell;
    cache.Masks.resize(charts.size());
    cache.Ready.assign(charts.size(), 0);
  }
  const int quarters = rotate ? 4 : 1;
  int used = 0;
  // Per mask shape (many small charts share one), the lowest bottom row where it may still fit:
  // the grid only fills, so a row below which a mask found no fit stays a bound for every
  // later mask with the same bits.
  std::unordered_map<std::uint64_t, std::pair<const Mask*, int>>& lowest = cache.LowestRow;
  lowest.clear();
  for (const std::size_t c : order)
  {
    int bestTop = std::numeric_limits<int>::max();
    Placement best;
    std::array<Mask, 4>& masks = cache.Masks[c];
    if (!cache.Ready[c])
    {
      RasterizeChart(
        charts[c], outlines[c], extents[c], scale, margin, cell, masks[0], cache.Crossings);
      masks[0].BuildRuns();
      // A square-ish chart's half turn rarely fits where its upright mask does not, but an
      // elongated one may find a hole: all four turns are tried.
      // The turns of MaskFrame: cell (x, y) of the W x H quarter-0 mask goes to (H-1-y, x),
      // (W-1-x, H-1-y) or (y, W-1-x). Three quarters by block transposes; one quarter is three
      // quarters' half turn ((y, W-1-x) to (H-1-y, x)).
      if (quarters == 4)
      {
        TurnThreeQuarters(masks[0], masks[3]);
        masks[3].BuildRuns();
        HalfTurnMask(masks[0], masks[2]);
        masks[2].BuildRuns();
        HalfTurnMask(masks[3], masks[1]);
        masks[1].BuildRuns();
      }
      cache.Ready[c] = 1;
    }
    packing.Boxes[c] = { masks[0].Width * cell, masks[0].Height * cell };
    // Every turn at every bottom row from the lowest up, stopping at the best top so far: the
    // lowest top wins, then the first turn. The lower turns are tried first, as they are likely
    // to end lowest and so to stop the others early.
    const std::array<int, 4> turnOrder = masks[0].Height <= masks[0].Width
      ? std::array<int, 4>{ 0, 2, 1, 3 }
      : std::array<int, 4>{ 1, 3, 0, 2 };
    for (int turn = 0; turn < 4; ++turn)
    {
      const int quarter = turnOrder[turn];
      if (quarter >= quarters)
      {
        continue;
      }
      Mask& mask = masks[quarter];
      if (mask.Width > grid.Size || mask.Height > grid.Rows)
      {
        continue;
      }
      // A turn tried after a later one may still tie with its top.
      const int end = std::min(grid.Rows - mask.Height + 1,
        bestTop - mask.Height + (quarter < best.Quarter ? 1 : 0));
      auto known = lowest.find(mask.Key);
      if (known != lowest.end() && !known->second.first->SameBits(mask))
      {
        known = lowest.end(); // another shape with the same key: no bound
      }
      const int start = known != lowest.end() ? known->second.second : 0;
      int nextRow = 0;
      int fitRow = end; // no fit below end
      for (int row = grid.NextCandidate(mask, start, end); row < end;
           row = grid.NextCandidate(mask, nextRow, end))
      {
        const int column = grid.Fit(mask, row, &nextRow);
        if (column >= 0)
        {
          bestTop = row + mask.Height;
          best = { quarter, column, row };
          fitRow = row;
          break;
        }
      }
      if (known != lowest.end())
      {
        known->second.second = std::max(known->second.second, fitRow);
      }
      else
      {
        // fitRow is below 0 when the best top so far leaves this turn no row (end < 0).
        lowest.emplace(mask.Key, std::make_pair(&mask, std::max(start, fitRow)));
      }
    }
    if (bestTop == std::numeric_limits<int>::max())
    {
      return -1;
    }
    grid.Place(masks[best.Quarter], best.Column, best.Row);
    packing.Placements[c] = best;
    used = std::max(used, bestTop);
  }
  return used;
}

} // namespace

std::array<double, 2> RectangleExtents(const FlatChart& chart)
{
  FlatChart aligned;
  aligned.UV = chart.UV;
  const Point2 extent = AlignChart(aligned, true);
  return { extent.X, extent.Y };
}

double RectangleFill(const FlatChart& chart)
{
  const std::array<double, 2> sides = RectangleExtents(chart);
  const Point2 extent{ sides[0], sides[1] };
  const double area = UVArea(chart);
  const double box = extent.X * extent.Y;
  return box > 0.0 ? area / box : 1.0;
}

double SmallestCover(std::size_t numCharts, int resolution, double gutterTexels, int gridSize)
{
  const double side = std::max(1.0, std::floor(gutterTexels * gridSize / resolution));
  return static_cast<double>(numCharts) * side * side;
}

namespace
{

// A count of texels for a message: as an integer below 2^53, in scientific notation above (an
// astronomic gutter makes it too large for an integer, or infinite).
std::string CountText(double count)
{
  if (count < 0x1p53)
  {
    return std::to_string(static_cast<long long>(count));
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", count);
  return text;
}

// PackCharts for one chart set, as it is.
double PackChartSet(std::vector<FlatChart>& charts, int resolution, double gutterTexels,
  bool rotate, std::string* error, int maxGrid, int finestGrid)
{
  if (charts.empty())
  {
    return 1.0;
  }
  const std::size_t numCharts = charts.size();
  // Coarse to fine: the scale is searched on coarse working grids (cheap: the cost of a packing
  // grows with the grid's area) and refined on finer ones, ending with one cell per texel (up
  // to finestGrid texels; coarser above). A packing valid on a coarse grid is valid on every
  // finer one (its cells nest), so the best packing found on any level is kept.
  const int fineGrid = maxGrid > 0 ? std::min({ resolution, finestGrid, maxGrid })
                                   : std::min(resolution, finestGrid);
  // A quick estimate packs on its one grid: the caller moves to finer ones when it fails.
  int levels = 1;
  while (maxGrid <= 0 && levels < 4 && (fineGrid >> levels) >= 128)
  {
    ++levels;
  }
  // Grids without room for every chart's smallest mask (SmallestCover), and as many cells again
  // for the gaps a packing leaves, are not searched: many small charts (an isosurface of noisy
  // data) start on a finer grid. Past the finest grid, no scale packs.
  auto smallestCover = [&](int gridSize) {
    return SmallestCover(numCharts, resolution, gutterTexels, gridSize);
  };
  auto cells = [](int gridSize) { return static_cast<double>(gridSize) * gridSize; };
  if (smallestCover(fineGrid) > cells(fineGrid))
  {
    if (error)
    {
      const double texelsPerCell = static_cast<double>(resolution) / fineGrid;
      *error = std::to_string(numCharts) + " charts cover at least " +
        CountText(smallestCover(fineGrid) * texelsPerCell * texelsPerCell) +
        " texels with their gutters, more than the " + std::to_string(resolution) + " x " +
        std::to_string(resolution) +
        " atlas has (raise the resolution, lower the gutter or the mip levels, or make fewer "
        "charts: MaxCharts, a larger normal deviation, or without the small pieces)";
    }
    return 0.0;
  }
  std::vector<Point2> extents(charts.size());
  std::vector<ChartOutline> outlines(charts.size());
  double area = 0.0;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    extents[c] = AlignChart(charts[c], rotate);
    outlines[c] = FindOutline(charts[c]);
    area += UVArea(charts[c]);
  }
  const double margin = 0.5 * gutterTexels;
  // The scale of a perfect packing bounds the search from above (and always fails: nothing
  // fills every texel), and so does the scale at which the longest chart, with its gutter,
  // spans the square (a sliver: its area alone would allow far more, and the search would
  // give up before coming down to a scale that packs); the first guess is the scale where the
  // rectangles around the charts, with their gutters, fill 85% of the square.
  double longest = 0.0;
  for (const Point2& e : extents)
  {
    longest = std::max({ longest, e.X, e.Y });
  }
  const double upper = std::min(resolution / std::sqrt(area),
    longest > 0.0 ? (resolution - gutterTexels) / longest : std::numeric_limits<double>::infinity());
  auto fitsAtNoScale = [error]() {
    if (error)
    {
      *error = "the charts do not fit into the atlas at any scale (is the gutter too large for "
               "the resolution or the chart count?)";
    }
    return 0.0;
  };
  if (!(upper > 0.0))
  {
    return fitsAtNoScale();
  }
  // Rectangles around the charts at a scale, each grown by `grow` texels (the gutter plus
  // about a cell of rounding), filling `fill` of the square: solve
  // sum (w s + grow)(h s + grow) = fill R^2 for s.
  auto rectangleScale = [&](double grow, double fill) {
    double a = 0.0, b = 0.0, c = -fill * resolution * static_cast<double>(resolution);
    for (const Point2& e : extents)
    {
      a += e.X * e.Y;
      b += grow * (e.X + e.Y);
      c += grow * grow;
    }
    return a > 0.0 && c < 0.0 ? (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a) : 0.7 * upper;
  };
  // Largest first, so small charts fill the holes left. Greedy packings of a few large charts
  // vary a lot with the order, so several orders are tried on the coarsest grid (cheap there)
  // and the best one is refined: by the area of the rectangle around the chart, its longest
  // side, its half perimeter, and (more of them the fewer the charts) rectangle areas jittered
  // by up to 30% with a fixed seed, so results are reproducible.
  // A quick estimate (maxGrid > 0) tries one order and a few scales.
  const std::size_t numOrders =
    maxGrid > 0 ? 1 : std::clamp<std::size_t>(1024 / numCharts, 3, 64);
  std::vector<std::vector<std::size_t>> orders(numOrders);
  std::uint64_t seed = 0x9E3779B97F4A7C15ULL;
  std::vector<double> key(numCharts);
  for (std::size_t kind = 0; kind < numOrders; ++kind)
  {
    for (std::size_t c = 0; c < numCharts; ++c)
    {
      const double w = extents[c].X, h = extents[c].Y;
      switch (kind)
      {
        case 0:
          key[c] = w * h;
          break;
        case 1:
          key[c] = std::max(w, h);
          break;
        case 2:
          key[c] = w + h;
          break;
        default:
          seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
          key[c] = w * h * (0.85 + 0.3 * static_cast<double>(seed >> 11) * 0x1.0p-53);
          break;
      }
    }
    orders[kind].resize(numCharts);
    std::iota(orders[kind].begin(), orders[kind].end(), std::size_t{ 0 });
    std::stable_sort(orders[kind].begin(), orders[kind].end(),
      [&key](std::size_t a, std::size_t b) { return key[a] > key[b]; });
  }
  // Many small charts: their smallest masks alone fill over a tenth of the grid.
  auto manySmallCharts = [&](int gridSize) {
    return smallestCover(gridSize) > 0.1 * cells(gridSize);
  };
  Packing best, packing;
  MaskCache cache;
  std::size_t bestOrder = 0;
  // Searches the scale on one grid with one order, from a first guess, keeping the best packing:
  // the bracket [low, high] holds a scale that packs (on this or a coarser grid) and one that
  // does not (on this one). A challenger only has to beat the best: it stops when its first
  // try, just above the best scale, fails.
  auto search = [&](int gridSize, std::size_t kind, double scale, int attempts, bool challenger) {
    const double cell = static_cast<double>(resolution) / gridSize;
    double low = best.Scale, high = upper;
    int firstUsed = -1;
    // With many small charts every mask keeps a footprint at any scale, so the rows used grow
    // like fixed + b s^2 rather than s^2. The last two packings give fixed and b (after the
    // first, the smallest masks' rows stand for the fixed part), hence the scale that fills
    // the height.
    const double fixedRows = manySmallCharts(gridSize) ? smallestCover(gridSize) / gridSize : 0.0;
    double lastScale = 0.0;
    int lastUsed = -1;
    for (int attempt = 0; attempt < attempts && high > low * 1.004; ++attempt)
    {
      const int used = PackAtScale(charts, outlines, extents, orders[kind], gridSize, cell,
        margin, scale, rotate, cache, packing);
      if (attempt == 0)
      {
        firstUsed = used < 0 ? std::numeric_limits<int>::max() : used;
      }
      if (used >= 0 && used <= gridSize)
      {
        low = scale;
        if (scale > best.Scale)
        {
          std::swap(best, packing);
          bestOrder = kind;
        }
        if (used >= 0.99 * gridSize)
        {
          break; // full to within a percent of the height
        }
      }
      else
      {
        high = scale;
        if (challenger && attempt == 0)
        {
          break;
        }
      }
      // Each packing's height predicts the next scale (the area used grows with the scale
      // squared); geometric bisection when the prediction leaves the bracket.
      double next = used > 0 ? scale * std::sqrt(static_cast<double>(gridSize) / used) * 0.998
                             : 0.7 * scale;
      if (fixedRows > 0.0 && used > 0)
      {
        const double target = 0.996 * gridSize;
        double fixed = fixedRows, growth = (used - fixedRows) / (scale * scale);
        if (lastUsed > 0 && lastScale != scale)
        {
          growth = (used - lastUsed) / (scale * scale - lastScale * lastScale);
          fixed = used - growth * scale * scale;
        }
        if (growth > 0.0 && fixed < target)
        {
          next = std::sqrt((target - fixed) / growth);
        }
      }
      lastScale = scale;
      lastUsed = used;
      if (!(next > low && next < high))
      {
        next = low > 0.0 ? std::sqrt(low * high) : 0.7 * scale;
      }
      scale = next;
      if (scale < upper * 1e-9)
      {
        break;
      }
    }
    return firstUsed;
  };
  int coarseLevel = levels - 1;
  while (coarseLevel > 0 && smallestCover(fineGrid >> coarseLevel) > 0.5 * cells(fineGrid >> coarseLevel))
  {
    --coarseLevel;
  }
  // The first grid where some scale packs is the coarse one.
  int coarseGrid = fineGrid >> coarseLevel;
  for (;;)
  {
    search(coarseGrid, 0,
      std::min(0.95 * upper, rectangleScale(gutterTexels + static_cast<double>(resolution) / coarseGrid, 0.85)),
      maxGrid > 0 ? 4 : 10, false);
    if (best.Scale > 0.0 || coarseLevel == 0)
    {
      break;
    }
    coarseGrid = fineGrid >> --coarseLevel;
  }
  // Where no scale tried packs even on the finest grid, the search may have stopped on a
  // plateau: charts under a cell across keep the same masks (their margins) at every scale
  // below, so the rows used stop shrinking while the scale comes down a few percent at a time.
  // One more search starts where the longest chart spans half a cell: if that does not pack,
  // no scale does.
  if (!(best.Scale > 0.0) && longest > 0.0)
  {
    const double cell = static_cast<double>(resolution) / coarseGrid;
    search(coarseGrid, 0, std::min(0.95 * upper, 0.5 * cell / longest), maxGrid > 0 ? 4 : 10, false);
  }
  // The challengers' first tries are all at the same scale, so the rows they used rank them.
  std::vector<std::pair<int, std::size_t>> ranked;
  const double probe = std::min(0.999 * upper, best.Scale * 1.005);
  for (std::size_t kind = 1; kind < numOrders && best.Scale > 0.0; ++kind)
  {
    ranked.emplace_back(search(coarseGrid, kind, probe, 10, true), kind);
  }
  std::sort(ranked.begin(), ranked.end());
  // Finer grids cost more: the fewer the charts, the more tries and orders they get.
  const auto budget = static_cast<int>(std::clamp<std::size_t>(512 / numCharts, 2, 6));
  ranked.resize(std::min(ranked.size(), static_cast<std::size_t>(budget)));
  for (int level = coarseLevel - 1; level >= 0 && best.Scale > 0.0; --level)
  {
    // Finer cells waste less: the first guess is the gain predicted from the rectangles around
    // the charts with the old and the new rounding.
    const int gridSize = fineGrid >> level;
    const double cell = static_cast<double>(resolution) / gridSize;
    // With many small charts the rectangles mislead: the search starts from the coarse scale
    // (which packs here too) and gets the tries the height model needs to climb.
    const bool manySmall = manySmallCharts(gridSize);
    const double guess = manySmall
      ? best.Scale
      : best.Scale * rectangleScale(gutterTexels + cell, 0.85) /
        rectangleScale(gutterTexels + 2.0 * cell, 0.85);
    const std::size_t leader = bestOrder;
    search(gridSize, leader, std::min(0.999 * upper, guess), manySmall ? std::max(budget, 6) : budget,
      false);
    if (budget >= 4 && level > 0)
    {
      for (const auto& entry : ranked)
      {
        if (entry.second != leader)
        {
          search(gridSize, entry.second, std::min(0.999 * upper, best.Scale * 1.005), budget, true);
        }
      }
    }
  }
  if (!(best.Scale > 0.0))
  {
    return fitsAtNoScale();
  }
  const double inverse = 1.0 / resolution;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    const Placement& place = best.Placements[c];
    MaskFrame frame;
    frame.Scale = best.Scale;
    frame.Margin = margin;
    frame.BoxWidth = best.Boxes[c].X;
    frame.BoxHeight = best.Boxes[c].Y;
    frame.Quarter = place.Quarter;
    for (std::size_t i = 0; i < charts[c].UV.size() / 2; ++i)
    {
      const Point2 t = frame(charts[c].UV[2 * i], charts[c].UV[2 * i + 1]);
      charts[c].UV[2 * i] = (place.Column * best.Cell + t.X) * inverse;
      charts[c].UV[2 * i + 1] = (place.Row * best.Cell + t.Y) * inverse;
    }
  }
  return best.Scale;
}

// A topological disk: no edge in more than two triangles, one boundary loop through no vertex
// twice, V - E + F = 1.
bool IsDisk(const FlatChart& chart)
{
  const ChartOutline outline = FindOutline(chart);
  const std::size_t faces = chart.Triangles.size();
  const std::size_t edges = (3 * faces + outline.Edges.size()) / 2;
  if (!outline.Manifold || outline.Edges.empty() || chart.Points.size() + faces != edges + 1)
  {
    return false;
  }
  // Every boundary vertex on two boundary edges, and one walk visits them all.
  std::vector<std::array<std::int32_t, 2>> ends(chart.Points.size(), { -1, -1 });
  for (const auto& e : outline.Edges)
  {
    for (int side = 0; side < 2; ++side)
    {
      auto& slots = ends[e[side]];
      if (slots[1] >= 0)
      {
        return false; // pinched
      }
      slots[slots[0] < 0 ? 0 : 1] = e[1 - side];
    }
  }
  const std::int32_t start = outline.Edges.front()[0];
  std::int32_t previous = start, current = outline.Edges.front()[1];
  std::size_t steps = 1;
  while (current != start && steps <= outline.Edges.size())
  {
    const auto& slots = ends[current];
    if (slots[1] < 0)
    {
      return false;
    }
    const std::int32_t next = slots[0] == previous ? slots[1] : slots[0];
    previous = current;
    current = next;
    ++steps;
  }
  return current == start && steps == outline.Edges.size();
}

// Where to cut `pieces` about equal pieces from a length along which the triangles' centroids
// lie at `centroids`: near each k * length / pieces, in the gap between centroids closest to
// it among the widest ones within a quarter piece (on a grid, between columns rather than
// through them, where centroids on the cut would go either way and pinch the pieces).
std::vector<double> CutPlaces(std::vector<double> centroids, double length, int pieces)
{
  std::sort(centroids.begin(), centroids.end());
  const double step = length / pieces;
  std::vector<double> places;
  for (int k = 1; k < pieces; ++k)
  {
    const double target = k * step;
    const auto first = std::lower_bound(centroids.begin(), centroids.end(), target - 0.25 * step);
    const auto last = std::upper_bound(centroids.begin(), centroids.end(), target + 0.25 * step);
    double widest = 0.0;
    for (auto i = first; i < last && i + 1 != centroids.end(); ++i)
    {
      widest = std::max(widest, *(i + 1) - *i);
    }
    double place = target, nearest = std::numeric_limits<double>::infinity();
    for (auto i = first; i < last && i + 1 != centroids.end(); ++i)
    {
      const double middle = 0.5 * (*i + *(i + 1));
      if (*(i + 1) - *i >= 0.75 * widest && std::abs(middle - target) < nearest)
      {
        nearest = std::abs(middle - target);
        place = middle;
      }
    }
    places.push_back(place);
  }
  return places;
}

// The chart's parts: triangles with the same piece number joined across shared edges, in the
// order of their first triangle, each with its own points (a point on a cut is in two parts)
// and the chart's uv.
std::vector<FlatChart> PartsOf(const FlatChart& chart, const std::vector<int>& pieceOf)
{
  const std::size_t n = chart.Triangles.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{ 0 });
  auto find = [&parent](std::size_t t) {
    while (parent[t] != t)
    {
      parent[t] = parent[parent[t]];
      t = parent[t];
    }
    return t;
  };
  const std::vector<ChartEdge> edges = SortedEdges(chart);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
  {
    const ChartEdge& e = edges[i];
    const ChartEdge& f = edges[i + 1];
    if (e.Low == f.Low && e.High == f.High && pieceOf[e.Triangle] == pieceOf[f.Triangle])
    {
      parent[find(e.Triangle)] = find(f.Triangle);
    }
  }
  std::vector<int> partOf(n), partOfRoot(n, -1);
  int parts = 0;
  for (std::size_t t = 0; t < n; ++t)
  {
    int& part = partOfRoot[find(t)];
    if (part < 0)
    {
      part = parts++;
    }
    partOf[t] = part;
  }
  std::vector<FlatChart> out(static_cast<std::size_t>(parts));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(), order.end(),
    [&partOf](std::size_t a, std::size_t b) { return partOf[a] < partOf[b]; });
  std::vector<int> stamp(chart.Points.size(), -1);
  std::vector<std::int32_t> local(chart.Points.size());
  for (const std::size_t t : order)
  {
    const int part = partOf[t];
    FlatChart& piece = out[static_cast<std::size_t>(part)];
    std::array<std::int32_t, 3> tri{};
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t v = chart.Triangles[t][k];
      if (stamp[v] != part)
      {
        stamp[v] = part;
        local[v] = static_cast<std::int32_t>(piece.Points.size());
        piece.Points.push_back(chart.Points[v]);
        piece.UV.push_back(chart.UV[2 * v]);
        piece.UV.push_back(chart.UV[2 * v + 1]);
      }
      tri[k] = local[v];
    }
    piece.Triangles.push_back(tri);
    piece.InputTriangles.push_back(chart.InputTriangles[t]);
  }
  return out;
}

// A cut across a chart leaves a few parts per piece (a curved chart crosses a cut more than
// once); more than this many is a shredded chart.
constexpr std::size_t MaxPartsPerPiece = 4;

// The chart cut across the long side of its smallest rectangle into `pieces` about equal
// pieces (each triangle to the piece holding its centroid; a piece's parts charts of their
// own); empty when that leaves one part, too many, or a part that is not a disk (a fan whose
// triangles' centroids straddle a cut back and forth pinches a piece at its point).
std::vector<FlatChart> CutAcross(const FlatChart& chart, int pieces)
{
  FlatChart aligned;
  aligned.UV = chart.UV;
  const Point2 extent = AlignChart(aligned, true);
  const int axis = extent.X >= extent.Y ? 0 : 1;
  const std::size_t n = chart.Triangles.size();
  std::vector<double> centroids(n);
  for (std::size_t t = 0; t < n; ++t)
  {
    const auto& tri = chart.Triangles[t];
    const double* uv = aligned.UV.data() + axis;
    centroids[t] = (uv[2 * tri[0]] + uv[2 * tri[1]] + uv[2 * tri[2]]) / 3.0;
  }
  const std::vector<double> places = CutPlaces(centroids, std::max(extent.X, extent.Y), pieces);
  std::vector<int> pieceOf(n);
  for (std::size_t t = 0; t < n; ++t)
  {
    const auto after = std::upper_bound(places.begin(), places.end(), centroids[t]);
    pieceOf[t] = static_cast<int>(after - places.begin());
  }
  std::vector<FlatChart> parts = PartsOf(chart, pieceOf);
  // Triangles that span the cut and alternate across it (a strip of slivers along the long
  // side) shred the chart into as many parts: such a cut is no use.
  if (parts.size() < 2 || parts.size() > MaxPartsPerPiece * static_cast<std::size_t>(pieces) ||
    !std::all_of(parts.begin(), parts.end(), IsDisk))
  {
    return {};
  }
  return parts;
}

// A chart whose rectangle's long side makes a packing scale of at most LongChartScale times a
// perfect packing's is cut (whole, a strip 1000 times longer than wide covers 0.1% of the atlas).
constexpr double LongChartScale = 0.9;
// A set of pieces cut from long charts must pack this much denser (its scale over the uncut
// set's) to be kept: the cuts add seams and gutters.
constexpr double LongChartCutGain = 1.01;
// A piece of a long chart filling less of its rectangle than this (a piece of an arc) is cut in
// two again, up to MaxPieceCuts times.
constexpr double MinPieceFill = 0.6;
constexpr int MaxPieceCuts = 4;

// The charts with every chart longer than LongChartScale allows (times `longer`) cut across its
// length into about equal pieces short enough (CutAcross), and pieces filling little of their
// rectangles in two again; *cutCharts: how many charts were cut. Empty when none is (or none
// can be: a single triangle, pieces that would not be disks).
std::vector<FlatChart> CutLongCharts(const std::vector<FlatChart>& charts, int resolution,
  double gutterTexels, double longer, std::size_t* cutCharts)
{
  double area = 0.0;
  for (const FlatChart& chart : charts)
  {
    area += UVArea(chart);
  }
  if (!(area > 0.0) || !(resolution > gutterTexels))
  {
    return {};
  }
  const double perfectScale = resolution / std::sqrt(area);
  const double maxLength = longer * (resolution - gutterTexels) / (LongChartScale * perfectScale);
  // The pieces of each chart cut (none for a chart kept whole): the charts are copied only
  // when one is cut.
  std::vector<std::vector<FlatChart>> piecesOf(charts.size());
  std::size_t cut = 0;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    const FlatChart& chart = charts[c];
    // No side of the smallest rectangle is longer than the diagonal of the axis-aligned box: a
    // cheap pass leaves out most charts.
    const PlaneBox box = UVBox(chart);
    if (chart.Triangles.size() < 2 || !(std::hypot(box.Width(), box.Height()) > maxLength))
    {
      continue;
    }
    const std::array<double, 2> sides = RectangleExtents(chart);
    const double length = std::max(sides[0], sides[1]);
    if (!(length > maxLength))
    {
      continue;
    }
    const double pieces =
      std::min(std::ceil(length / maxLength), static_cast<double>(chart.Triangles.size()));
    std::vector<FlatChart> parts = CutAcross(chart, static_cast<int>(pieces));
    if (parts.empty())
    {
      continue;
    }
    ++cut;
    // A curved chart's pieces are curved too: those filling little of their rectangles are cut
    // in two again, a few times at most.
    std::vector<std::pair<FlatChart, int>> pending;
    for (FlatChart& part : parts)
    {
      pending.emplace_back(std::move(part), 0);
    }
    while (!pending.empty())
    {
      auto [part, depth] = std::move(pending.back());
      pending.pop_back();
      std::vector<FlatChart> halves;
      if (depth < MaxPieceCuts && part.Triangles.size() >= 2 && RectangleFill(part) < MinPieceFill)
      {
        halves = CutAcross(part, 2);
      }
      if (halves.empty())
      {
        piecesOf[c].push_back(std::move(part));
        continue;
      }
      for (FlatChart& half : halves)
      {
        pending.emplace_back(std::move(half), depth + 1);
      }
    }
  }
  if (cutCharts)
  {
    *cutCharts = cut;
  }
  if (cut == 0)
  {
    return {};
  }
  std::vector<FlatChart> out;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    if (piecesOf[c].empty())
    {
      out.push_back(charts[c]);
    }
    else
    {
      std::move(piecesOf[c].begin(), piecesOf[c].end(), std::back_inserter(out));
    }
  }
  return out;
}

} // namespace

double PackCharts(std::vector<FlatChart>& charts, int resolution, double gutterTexels,
  bool rotate, std::string* error, int maxGrid, int finestGrid, std::size_t maxCharts,
  std::size_t* cutCharts)
{
  if (cutCharts)
  {
    *cutCharts = 0;
  }
  std::size_t cuts = 0;
  std::vector<FlatChart> pieces = CutLongCharts(charts, resolution, gutterTexels, 1.0, &cuts);
  // Over MaxCharts: fewer, longer pieces, until the charts are few enough or none is cut.
  for (double longer = 1.5; maxCharts > 0 && pieces.size() > maxCharts; longer *= 1.5)
  {
    pieces = CutLongCharts(charts, resolution, gutterTexels, longer, &cuts);
  }
  if (pieces.empty())
  {
    return PackChartSet(charts, resolution, gutterTexels, rotate, error, maxGrid, finestGrid);
  }
  // Both sets, each on a copy (a failed packing leaves its charts as they were).
  std::vector<FlatChart> whole = charts;
  std::string piecesError;
  const double piecesScale =
    PackChartSet(pieces, resolution, gutterTexels, rotate, &piecesError, maxGrid, finestGrid);
  const double wholeScale =
    PackChartSet(whole, resolution, gutterTexels, rotate, error, maxGrid, finestGrid);
  if (piecesScale > LongChartCutGain * wholeScale)
  {
    charts = std::move(pieces);
    if (cutCharts)
    {
      *cutCharts = cuts;
    }
    return piecesScale;
  }
  if (wholeScale > 0.0)
  {
    charts = std::move(whole);
  }
  return wholeScale;
}

} // namespace atlas
} // namespace txk
