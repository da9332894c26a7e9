// Chart splitting: one chart per cell for a mesh whose points belong to different charts of an
// atlas (e.g. the six faces of a box map laid out in a 3x2 texture).
//
// Each point carries the chart its texture coordinates come from. A cell whose points belong to
// different charts would interpolate across the atlas between unrelated tiles. This kernel
// computes new connectivity that gives every cell one chart, by appending copies of points:
//  - The cell's chart is given by the caller's ChooseChart (e.g. the chart its centre maps to),
//    or without one, the chart most of its points belong to, a tie going to the lowest chart index
//    among the tied ones (deterministic, independent of the cell's point order).
//  - Each point of the cell from another chart is referred to a copy of it "in" the cell's chart;
//    the caller gives that copy the point's coordinates in that chart. Copies are keyed by
//    (source point, chart), so neighbouring cells that take the same chart share one copy and the
//    mesh stays connected within each chart.
//  - A cell flagged in KeepCell, and a cell with no points, is left as it is.
// Cells whose points all share one chart are unchanged, as are their point indices.
//
// The appended points are ordered by source point, then chart: the result is the same for any
// thread schedule. The work is linear in the connectivity size plus O(c log c) for c copies.
#ifndef txk_ChartSplit_h
#define txk_ChartSplit_h

#include "txk/SeamSplit.h" // SeamIndex, ParallelFor

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace txk
{

// The chart of a cell with no points.
constexpr std::uint8_t NoChart = 255;

// A mesh seen as cells over points, with a chart per point. Pointers are borrowed for the call.
struct ChartMesh
{
  SeamIndex NumberOfPoints = 0;
  const std::uint8_t* ChartOfPoint = nullptr; // one chart index per point, < NumberOfCharts
  const SeamIndex* Offsets = nullptr;         // NumberOfCells + 1 entries, from 0, non-decreasing
  SeamIndex NumberOfCells = 0;
  const SeamIndex* Connectivity = nullptr;    // Offsets[NumberOfCells] point indices
  const unsigned char* KeepCell = nullptr;    // one flag per cell (nonzero: leave as is), or null
};

// The chart for a cell whose points are in different charts; called only for such cells, possibly
// from several threads at once.
using ChooseChartFunction = std::function<std::uint8_t(SeamIndex cell)>;

struct ChartSplitOptions
{
  int NumberOfCharts = 6; // 1..255
  ChooseChartFunction ChooseChart; // empty: the majority of the cell's points
  ParallelFor Parallel;   // how to spread the per-cell passes over threads (empty: serial)
};

struct ChartSplitResult
{
  // Same size and cell layout as the input connectivity (the offsets do not change).
  std::vector<SeamIndex> Connectivity;
  // The chart each cell was given (for a kept cell: the chart of its first point; NoChart for an
  // empty cell).
  std::vector<std::uint8_t> ChartOfCell;
  // Appended point k has index NumberOfPoints + k, copies point SourcePoints[k] ...
  std::vector<SeamIndex> SourcePoints;
  // ... and stands for it in chart CopyChart[k] (never the source point's own chart).
  std::vector<std::uint8_t> CopyChart;
};

enum class ChartSplitError
{
  None,
  BadChartCount,   // NumberOfCharts outside 1..255
  BadOffsets,      // offsets do not start at 0 or decrease
  PointOutOfRange, // a cell refers to a point index outside [0, NumberOfPoints)
  BadChart,        // a point used by a cell, or ChooseChart, gave a chart >= NumberOfCharts
  MissingInput,    // null ChartOfPoint, Offsets or Connectivity where they are needed
};

struct ChartSplitFailure
{
  ChartSplitError Error = ChartSplitError::None;
  SeamIndex Cell = -1;  // the lowest offending cell, when the error is about a cell
  SeamIndex Point = -1; // the offending point, when the error is about a point
};

std::string Describe(ChartSplitError error);
// A sentence naming the error and the offending cell and point.
std::string Describe(const ChartSplitFailure& failure);

// Returns the split, or nothing with the reason in *failure.
std::optional<ChartSplitResult> SplitCharts(
  const ChartMesh& mesh, const ChartSplitOptions& options, ChartSplitFailure* failure = nullptr);

} // namespace txk

#endif
