// Chart rotation and packing for ComputeAtlas (txk/Atlas.h, step 6).
#include "AtlasInternal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace txk
{
namespace atlas
{
namespace
{

struct Point2
{
  double X, Y;
};

double Cross(const Point2& o, const Point2& a, const Point2& b)
{
  return (a.X - o.X) * (b.Y - o.Y) - (a.Y - o.Y) * (b.X - o.X);
}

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
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p) <= 0.0)
    {
      --k;
    }
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;)
  {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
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
    // Every hull edge is a candidate side; long hulls are sampled (the best side is rarely
    // missed by much, and this stays O(h * 256)).
    const std::size_t step = std::max<std::size_t>(1, hull.size() / 256);
    double bestArea = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < hull.size(); e += step)
    {
      const Point2& a = hull[e];
      const Point2& b = hull[(e + 1) % hull.size()];
      const double length = std::hypot(b.X - a.X, b.Y - a.Y);
      if (!(length > 0.0))
      {
        continue;
      }
      const double c = (b.X - a.X) / length, s = (b.Y - a.Y) / length;
      double minU = std::numeric_limits<double>::infinity(), maxU = -minU, minV = minU, maxV = -minU;
      for (const Point2& p : hull)
      {
        const double u = c * p.X + s * p.Y, v = -s * p.X + c * p.Y;
        minU = std::min(minU, u);
        maxU = std::max(maxU, u);
        minV = std::min(minV, v);
        maxV = std::max(maxV, v);
      }
      const double area = (maxU - minU) * (maxV - minV);
      if (area < bestArea)
      {
        bestArea = area;
        cosA = c;
        sinA = s;
      }
    }
  }
  double minU = std::numeric_limits<double>::infinity(), maxU = -minU, minV = minU, maxV = -minU;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double x = chart.UV[2 * i], y = chart.UV[2 * i + 1];
    const double u = cosA * x + sinA * y, v = -sinA * x + cosA * y;
    chart.UV[2 * i] = u;
    chart.UV[2 * i + 1] = v;
    minU = std::min(minU, u);
    maxU = std::max(maxU, u);
    minV = std::min(minV, v);
    maxV = std::max(maxV, v);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    chart.UV[2 * i] -= minU;
    chart.UV[2 * i + 1] -= minV;
  }
  return { maxU - minU, maxV - minV };
}

// Chart point (x, y) in [0,w]x[0,h] turned by quarter turns (counter-clockwise).
Point2 Turn(double x, double y, double w, double h, int quarter)
{
  switch (quarter)
  {
    case 1:
      return { h - y, x };
    case 2:
      return { w - x, h - y };
    case 3:
      return { y, w - x };
    default:
      return { x, y };
  }
}

// A chart rasterized at one scale and rotation on the working grid: per row of cells, the runs
// of cells that its triangles, dilated by the margin, touch (a superset: no gutter is lost).
struct Mask
{
  int Width = 0, Height = 0; // cells
  std::vector<std::array<int, 2>> Runs; // [first, last] cell, row after row
  std::vector<int> RowStart;            // Height + 1 offsets into Runs
  std::vector<int> LongestRun;          // per row, in cells (0: empty row)
  std::vector<int> TestOrder;           // rows by decreasing longest run: they reject first
};

void RasterizeChart(const FlatChart& chart, Point2 extent, int quarter, double scale,
  double margin, double cell, Mask& mask)
{
  const bool upright = quarter % 2 == 0;
  const double width = (upright ? extent.X : extent.Y) * scale + 2.0 * margin;
  const double height = (upright ? extent.Y : extent.X) * scale + 2.0 * margin;
  mask.Width = static_cast<int>(std::floor(width / cell)) + 1;
  mask.Height = static_cast<int>(std::floor(height / cell)) + 1;
  // (row, first, last) of every triangle's dilated span in every row it reaches.
  std::vector<std::array<int, 3>> spans;
  spans.reserve(2 * chart.Triangles.size());
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& tri : chart.Triangles)
  {
    Point2 p[3];
    double yMin = inf, yMax = -inf;
    for (int k = 0; k < 3; ++k)
    {
      const Point2 t =
        Turn(chart.UV[2 * tri[k]], chart.UV[2 * tri[k] + 1], extent.X, extent.Y, quarter);
      p[k] = { t.X * scale + margin, t.Y * scale + margin };
      yMin = std::min(yMin, p[k].Y);
      yMax = std::max(yMax, p[k].Y);
    }
    const int firstRow = std::max(0, static_cast<int>(std::floor((yMin - margin) / cell)));
    const int lastRow =
      std::min(mask.Height - 1, static_cast<int>(std::floor((yMax + margin) / cell)));
    for (int row = firstRow; row <= lastRow; ++row)
    {
      // The triangle clipped to the row's strip widened by the margin: its x extent is reached
      // at vertices inside the strip or where edges cross the strip's lines.
      const double y0 = row * cell - margin, y1 = (row + 1) * cell + margin;
      double xMin = inf, xMax = -inf;
      for (int k = 0; k < 3; ++k)
      {
        const Point2& a = p[k];
        const Point2& b = p[(k + 1) % 3];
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
      const int first = std::max(0, static_cast<int>(std::floor((xMin - margin) / cell)));
      const int last =
        std::min(mask.Width - 1, static_cast<int>(std::floor((xMax + margin) / cell)));
      spans.push_back({ row, first, last });
    }
  }
  std::sort(spans.begin(), spans.end());
  mask.Runs.clear();
  mask.RowStart.assign(static_cast<std::size_t>(mask.Height) + 1, 0);
  mask.LongestRun.assign(static_cast<std::size_t>(mask.Height), 0);
  for (std::size_t i = 0; i < spans.size();)
  {
    const int row = spans[i][0];
    int first = spans[i][1], last = spans[i][2];
    std::size_t j = i + 1;
    for (; j < spans.size() && spans[j][0] == row; ++j)
    {
      if (spans[j][1] <= last + 1)
      {
        last = std::max(last, spans[j][2]);
        continue;
      }
      mask.Runs.push_back({ first, last });
      mask.LongestRun[row] = std::max(mask.LongestRun[row], last - first + 1);
      first = spans[j][1];
      last = spans[j][2];
    }
    mask.Runs.push_back({ first, last });
    mask.LongestRun[row] = std::max(mask.LongestRun[row], last - first + 1);
    mask.RowStart[row + 1] = static_cast<int>(mask.Runs.size());
    i = j;
  }
  for (int row = 1; row <= mask.Height; ++row)
  {
    mask.RowStart[row] = std::max(mask.RowStart[row], mask.RowStart[row - 1]);
  }
  // Test order: the widest row, then rows spread evenly over the height (halving strides):
  // far-apart rows meet different obstacles, so a position fails after few rows.
  mask.TestOrder.clear();
  int widest = 0;
  for (int row = 0; row < mask.Height; ++row)
  {
    if (mask.LongestRun[row] > mask.LongestRun[widest])
    {
      widest = row;
    }
  }
  std::vector<char> added(static_cast<std::size_t>(mask.Height), 0);
  added[widest] = 1;
  if (mask.LongestRun[widest] > 0)
  {
    mask.TestOrder.push_back(widest);
  }
  int stride = 1;
  while (2 * stride < mask.Height)
  {
    stride *= 2;
  }
  for (; stride >= 1; stride /= 2)
  {
    for (int row = 0; row < mask.Height; row += stride)
    {
      if (!added[row] && mask.LongestRun[row] > 0)
      {
        added[row] = 1;
        mask.TestOrder.push_back(row);
      }
    }
  }
}

// The working grid: one bit per cell (1: taken), 64 cells per word, and per row the longest
// run of free cells (a cheap reject before any bit test).
class Grid
{
public:
  // `size` columns and `rows` rows (rows > size: room above the square, to measure how much
  // too large a scale is).
  Grid(int size, int rows)
    : Size(size)
    , Rows(rows)
    , Words((size + 63) / 64)
    , Bits(static_cast<std::size_t>(Words) * rows, 0)
    , LongestFree(static_cast<std::size_t>(rows), size)
    , Blocked(static_cast<std::size_t>(Words) + 1)
    , Valid(static_cast<std::size_t>(Words) + 1)
  {
    // Cells past the right border are taken.
    if (size % 64 != 0)
    {
      const std::uint64_t tail = ~std::uint64_t{ 0 } << (size % 64);
      for (int row = 0; row < rows; ++row)
      {
        Bits[static_cast<std::size_t>(row) * Words + Words - 1] = tail;
      }
    }
  }

  // The leftmost column where the mask fits with its bottom row on `row`, or -1.
  int Fit(const Mask& mask, int row)
  {
    const int positions = Size - mask.Width + 1;
    for (const int r : mask.TestOrder)
    {
      if (LongestFree[row + r] < mask.LongestRun[r])
      {
        return -1;
      }
    }
    // Valid: bit x set while the mask can still sit at column x.
    int lowWord = 0, highWord = (positions - 1) / 64;
    std::fill(Valid.begin(), Valid.end(), ~std::uint64_t{ 0 });
    if (positions % 64 != 0)
    {
      Valid[highWord] = (std::uint64_t{ 1 } << (positions % 64)) - 1;
    }
    for (const int r : mask.TestOrder)
    {
      const std::uint64_t* bits = &Bits[static_cast<std::size_t>(row + r) * Words];
      for (int run = mask.RowStart[r]; run < mask.RowStart[r + 1]; ++run)
      {
        // Blocked(x) = OR of the cells x + first .. x + last: the row shifted by `first`, then
        // ORed with itself shifted by 1, 2, 4, ... until the run's length is covered.
        const int first = mask.Runs[run][0];
        const int length = mask.Runs[run][1] - first + 1;
        // Only words up to highWord matter, and they read at most `length` cells further.
        const int lastWord = std::min(Words - 1, highWord + 1 + length / 64);
        ShiftDown(bits, first, lowWord, lastWord);
        for (int covered = 1; covered < length;)
        {
          const int step = std::min(covered, length - covered);
          const int wordStep = step / 64, bitStep = step % 64;
          // In place from low to high words: every read is of a word not yet updated.
          for (int w = lowWord; w <= lastWord; ++w)
          {
            const std::uint64_t low = BlockedWord(w + wordStep, lastWord);
            const std::uint64_t high = BlockedWord(w + wordStep + 1, lastWord);
            Blocked[w] |= bitStep ? (low >> bitStep) | (high << (64 - bitStep)) : low;
          }
          covered += step;
        }
        for (int w = lowWord; w <= highWord; ++w)
        {
          Valid[w] &= ~Blocked[w];
        }
        while (lowWord <= highWord && Valid[lowWord] == 0)
        {
          ++lowWord;
        }
        while (highWord >= lowWord && Valid[highWord] == 0)
        {
          --highWord;
        }
        if (lowWord > highWord)
        {
          return -1;
        }
      }
    }
    return 64 * lowWord + CountTrailingZeros(Valid[lowWord]);
  }

  void Place(const Mask& mask, int column, int row)
  {
    for (int r = 0; r < mask.Height; ++r)
    {
      std::uint64_t* bits = &Bits[static_cast<std::size_t>(row + r) * Words];
      for (int run = mask.RowStart[r]; run < mask.RowStart[r + 1]; ++run)
      {
        const int first = column + mask.Runs[run][0], last = column + mask.Runs[run][1];
        for (int w = first / 64; w <= last / 64; ++w)
        {
          const int from = std::max(first, 64 * w) - 64 * w, to = std::min(last, 64 * w + 63) - 64 * w;
          const std::uint64_t upTo = to == 63 ? ~std::uint64_t{ 0 } : (std::uint64_t{ 1 } << (to + 1)) - 1;
          bits[w] |= upTo & (~std::uint64_t{ 0 } << from);
        }
      }
      if (mask.RowStart[r] < mask.RowStart[r + 1])
      {
        UpdateLongestFree(row + r);
      }
    }
  }

  int Size, Rows;

private:
  static int CountTrailingZeros(std::uint64_t v)
  {
    int n = 0;
    while ((v & 1U) == 0)
    {
      v >>= 1;
      ++n;
    }
    return n;
  }

  // Blocked[w] = the row's bits starting `shift` cells further right, for words from lowWord
  // on; cells past the row are taken.
  void ShiftDown(const std::uint64_t* bits, int shift, int lowWord, int lastWord)
  {
    const int wordShift = shift / 64, bitShift = shift % 64;
    for (int w = lowWord; w <= lastWord; ++w)
    {
      const int source = w + wordShift;
      const std::uint64_t low = source < Words ? bits[source] : ~std::uint64_t{ 0 };
      const std::uint64_t high = source + 1 < Words ? bits[source + 1] : ~std::uint64_t{ 0 };
      Blocked[w] = bitShift ? (low >> bitShift) | (high << (64 - bitShift)) : low;
    }
  }

  // Words past lastWord are read as taken: a conservative answer for the words that read them.
  std::uint64_t BlockedWord(int w, int lastWord) const
  {
    return w <= lastWord ? Blocked[w] : ~std::uint64_t{ 0 };
  }

  void UpdateLongestFree(int row)
  {
    const std::uint64_t* bits = &Bits[static_cast<std::size_t>(row) * Words];
    int longest = 0, current = 0;
    for (int w = 0; w < Words; ++w)
    {
      if (bits[w] == 0)
      {
        current += 64;
        continue;
      }
      if (bits[w] == ~std::uint64_t{ 0 })
      {
        longest = std::max(longest, current);
        current = 0;
        continue;
      }
      for (int b = 0; b < 64; ++b)
      {
        if ((bits[w] >> b) & 1U)
        {
          longest = std::max(longest, current);
          current = 0;
        }
        else
        {
          ++current;
        }
      }
    }
    LongestFree[row] = std::max(longest, current);
  }

  int Words;
  std::vector<std::uint64_t> Bits;
  std::vector<int> LongestFree;
  std::vector<std::uint64_t> Blocked, Valid;
};

struct Placement
{
  int Quarter = 0;
  int Column = 0, Row = 0; // cells
};

// Places the charts in `order`, each at the position and quarter turn with the lowest top
// (then the leftmost), scanning rows from the bottom so that small charts fill the holes left
// between big ones. The grid is gridSize cells wide and twice as high; returns the rows used
// (the highest top), or -1 when a chart does not fit even so.
int PackAtScale(const std::vector<FlatChart>& charts, const std::vector<Point2>& extents,
  const std::vector<std::size_t>& order, int gridSize, double cell, double margin, double scale,
  bool rotate, std::vector<Placement>& placements)
{
  Grid grid(gridSize, 2 * gridSize);
  placements.assign(charts.size(), {});
  Mask masks[4];
  int used = 0;
  for (const std::size_t c : order)
  {
    int bestTop = std::numeric_limits<int>::max();
    Placement best;
    const int quarters = rotate ? 4 : 1;
    for (int quarter = 0; quarter < quarters; ++quarter)
    {
      Mask& mask = masks[quarter];
      RasterizeChart(charts[c], extents[c], quarter, scale, margin, cell, mask);
      if (mask.Width > grid.Size || mask.Height > grid.Rows)
      {
        continue;
      }
      for (int row = 0; row + mask.Height <= grid.Rows && row + mask.Height < bestTop; ++row)
      {
        const int column = grid.Fit(mask, row);
        if (column >= 0)
        {
          bestTop = row + mask.Height;
          best = { quarter, column, row };
          break;
        }
      }
    }
    if (bestTop == std::numeric_limits<int>::max())
    {
      return -1;
    }
    grid.Place(masks[best.Quarter], best.Column, best.Row);
    placements[c] = best;
    used = std::max(used, best.Row + masks[best.Quarter].Height);
  }
  return used;
}

} // namespace

double PackCharts(std::vector<FlatChart>& charts, int resolution, double gutterTexels,
  bool rotate, std::string* error)
{
  if (charts.empty())
  {
    return 1.0;
  }
  std::vector<Point2> extents(charts.size());
  double area = 0.0;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    extents[c] = AlignChart(charts[c], rotate);
    for (const auto& tri : charts[c].Triangles)
    {
      const double* uv = charts[c].UV.data();
      area += 0.5 *
        std::abs((uv[2 * tri[1]] - uv[2 * tri[0]]) * (uv[2 * tri[2] + 1] - uv[2 * tri[0] + 1]) -
          (uv[2 * tri[1] + 1] - uv[2 * tri[0] + 1]) * (uv[2 * tri[2]] - uv[2 * tri[0]]));
    }
  }
  // Largest first, so small charts fill the holes left: by the area of the rectangle around
  // the chart, and (for few charts, where the greedy order matters most and packing is cheap)
  // by its longest side too, keeping the better packing.
  const int orderKinds = charts.size() <= 64 ? 2 : 1;
  // The working grid: one cell per texel up to 1024 texels, coarser cells above (the packing's
  // cost grows with the grid's area, its waste with the cell size).
  const int gridSize = std::min(resolution, 1024);
  const double cell = static_cast<double>(resolution) / gridSize;
  const double margin = 0.5 * gutterTexels;
  // The scale of a perfect packing bounds the search from above (and always fails: nothing
  // fills every texel); the first guess is the scale where the rectangles around the charts,
  // with their gutters, fill 85% of the square; then geometric bisection.
  const double upper = resolution / std::sqrt(area);
  double firstGuess = 0.7 * upper;
  {
    // Solve sum (w s + g)(h s + g) = 0.85 R^2 for s (a quadratic with positive roots).
    double a = 0.0, b = 0.0, c = -0.85 * resolution * static_cast<double>(resolution);
    for (const Point2& e : extents)
    {
      a += e.X * e.Y;
      b += gutterTexels * (e.X + e.Y);
      c += gutterTexels * gutterTexels;
    }
    if (a > 0.0 && c < 0.0)
    {
      firstGuess = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
    }
  }
  std::vector<Placement> placements, bestPlacements;
  double bestScale = 0.0;
  for (int orderKind = 0; orderKind < orderKinds; ++orderKind)
  {
    std::vector<std::size_t> order(charts.size());
    std::iota(order.begin(), order.end(), std::size_t{ 0 });
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (orderKind == 1)
      {
        return std::max(extents[a].X, extents[a].Y) > std::max(extents[b].X, extents[b].Y);
      }
      return extents[a].X * extents[a].Y > extents[b].X * extents[b].Y;
    });
    // The second order only has to beat the first.
    double low = bestScale, high = upper;
    double scale = bestScale > 0.0 ? bestScale * 1.01 : std::min(0.95 * upper, firstGuess);
    // Each packing's height predicts the next scale (the area used grows with the scale
    // squared); geometric bisection when the prediction leaves the bracket.
    for (int attempt = 0; attempt < 12 && high > low * 1.004; ++attempt)
    {
      const int used =
        PackAtScale(charts, extents, order, gridSize, cell, margin, scale, rotate, placements);
      if (used >= 0 && used <= gridSize)
      {
        low = scale;
        bestScale = scale;
        bestPlacements.swap(placements);
        if (used >= 0.99 * gridSize)
        {
          break; // full to within a percent of the height
        }
      }
      else
      {
        high = scale;
      }
      double next = used > 0 ? scale * std::sqrt(static_cast<double>(gridSize) / used) * 0.998
                             : 0.7 * scale;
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
  }
  if (!(bestScale > 0.0))
  {
    if (error)
    {
      *error = "the charts do not fit into the atlas at any scale (is the gutter too large for "
               "the resolution or the chart count?)";
    }
    return 0.0;
  }
  const double inverse = 1.0 / resolution;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    const Placement& place = bestPlacements[c];
    for (std::size_t i = 0; i < charts[c].UV.size() / 2; ++i)
    {
      const Point2 t =
        Turn(charts[c].UV[2 * i], charts[c].UV[2 * i + 1], extents[c].X, extents[c].Y, place.Quarter);
      charts[c].UV[2 * i] = (place.Column * cell + t.X * bestScale + margin) * inverse;
      charts[c].UV[2 * i + 1] = (place.Row * cell + t.Y * bestScale + margin) * inverse;
    }
  }
  return bestScale;
}

} // namespace atlas
} // namespace txk
