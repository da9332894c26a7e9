#include "txk/ChartSplit.h"

#include "FailureLocation.h"

#include <algorithm>
#include <array>
#include <mutex>

namespace txk
{

namespace
{
void RunParallel(const ParallelFor& parallel, SeamIndex count,
  const std::function<void(SeamIndex, SeamIndex)>& body)
{
  if (count <= 0)
  {
    return;
  }
  if (parallel)
  {
    parallel(count, body);
  }
  else
  {
    body(0, count);
  }
}

// Keeps the failure of the lowest cell reported by any thread.
class FailureKeeper
{
public:
  void Report(ChartSplitError error, SeamIndex cell, SeamIndex point)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    if (this->Failure.Error == ChartSplitError::None || cell < this->Failure.Cell)
    {
      this->Failure = { error, cell, point };
    }
  }
  const ChartSplitFailure& Get() const { return this->Failure; }

private:
  std::mutex Mutex;
  ChartSplitFailure Failure;
};

std::optional<ChartSplitResult> Fail(
  ChartSplitFailure* out, ChartSplitError error, SeamIndex cell = -1, SeamIndex point = -1)
{
  if (out)
  {
    *out = { error, cell, point };
  }
  return std::nullopt;
}
} // namespace

std::string Describe(ChartSplitError error)
{
  switch (error)
  {
    case ChartSplitError::None:
      return "no error";
    case ChartSplitError::BadChartCount:
      return "the number of charts must be between 1 and 255";
    case ChartSplitError::BadOffsets:
      return "the cell offsets do not start at 0 or decrease";
    case ChartSplitError::PointOutOfRange:
      return "a cell refers to a point that does not exist";
    case ChartSplitError::BadChart:
      return "a point's chart index is not below the number of charts";
    case ChartSplitError::MissingInput:
      return "the charts, offsets or connectivity are missing";
  }
  return "unknown error";
}

std::string Describe(const ChartSplitFailure& failure)
{
  return Describe(failure.Error) + FailureLocation(failure.Cell, failure.Point);
}

std::optional<ChartSplitResult> SplitCharts(
  const ChartMesh& mesh, const ChartSplitOptions& options, ChartSplitFailure* failure)
{
  if (options.NumberOfCharts < 1 || options.NumberOfCharts > 255)
  {
    return Fail(failure, ChartSplitError::BadChartCount);
  }
  if (mesh.NumberOfCells < 0 || mesh.NumberOfPoints < 0)
  {
    return Fail(failure, ChartSplitError::BadOffsets);
  }
  if (mesh.NumberOfCells > 0 && (!mesh.Offsets || !mesh.ChartOfPoint))
  {
    return Fail(failure, ChartSplitError::MissingInput);
  }
  if (mesh.NumberOfCells > 0 && mesh.Offsets[0] != 0)
  {
    return Fail(failure, ChartSplitError::BadOffsets, 0);
  }
  if (mesh.NumberOfCells > 0 && mesh.Offsets[mesh.NumberOfCells] > 0 && !mesh.Connectivity)
  {
    return Fail(failure, ChartSplitError::MissingInput);
  }

  ChartSplitResult result;
  const auto numCells = static_cast<std::size_t>(mesh.NumberOfCells);
  result.ChartOfCell.assign(numCells, NoChart);
  std::vector<unsigned char> mixed(numCells, 0);
  const SeamIndex numCharts = options.NumberOfCharts;

  // Pass 1: check every cell and give it the chart most of its points belong to.
  FailureKeeper keeper;
  RunParallel(options.Parallel, mesh.NumberOfCells, [&](SeamIndex begin, SeamIndex end) {
    std::array<SeamIndex, 256> votes{}; // reset after each cell: only the entries it touched
    for (SeamIndex cell = begin; cell < end; ++cell)
    {
      const SeamIndex first = mesh.Offsets[cell];
      const SeamIndex last = mesh.Offsets[cell + 1];
      if (last < first)
      {
        keeper.Report(ChartSplitError::BadOffsets, cell, -1);
        return;
      }
      bool valid = true;
      for (SeamIndex k = first; k < last; ++k)
      {
        const SeamIndex point = mesh.Connectivity[k];
        if (point < 0 || point >= mesh.NumberOfPoints)
        {
          keeper.Report(ChartSplitError::PointOutOfRange, cell, point);
          valid = false;
          break;
        }
        if (mesh.ChartOfPoint[point] >= numCharts)
        {
          keeper.Report(ChartSplitError::BadChart, cell, point);
          valid = false;
          break;
        }
      }
      if (!valid)
      {
        return;
      }
      if (first == last)
      {
        continue;
      }
      const std::uint8_t firstChart = mesh.ChartOfPoint[mesh.Connectivity[first]];
      if (mesh.KeepCell && mesh.KeepCell[cell])
      {
        result.ChartOfCell[cell] = firstChart;
        continue;
      }
      bool same = true;
      for (SeamIndex k = first + 1; k < last && same; ++k)
      {
        same = mesh.ChartOfPoint[mesh.Connectivity[k]] == firstChart;
      }
      if (same)
      {
        result.ChartOfCell[cell] = firstChart;
        continue;
      }
      if (options.ChooseChart)
      {
        const std::uint8_t chosen = options.ChooseChart(cell);
        if (chosen >= numCharts)
        {
          keeper.Report(ChartSplitError::BadChart, cell, -1);
          return;
        }
        result.ChartOfCell[cell] = chosen;
        mixed[cell] = 1;
        continue;
      }
      for (SeamIndex k = first; k < last; ++k)
      {
        ++votes[mesh.ChartOfPoint[mesh.Connectivity[k]]];
      }
      std::uint8_t best = NoChart;
      SeamIndex bestVotes = 0;
      for (SeamIndex k = first; k < last; ++k)
      {
        const std::uint8_t chart = mesh.ChartOfPoint[mesh.Connectivity[k]];
        const SeamIndex count = votes[chart];
        if (count > bestVotes || (count == bestVotes && chart < best))
        {
          best = chart;
          bestVotes = count;
        }
      }
      for (SeamIndex k = first; k < last; ++k)
      {
        votes[mesh.ChartOfPoint[mesh.Connectivity[k]]] = 0;
      }
      result.ChartOfCell[cell] = best;
      mixed[cell] = 1;
    }
  });
  if (keeper.Get().Error != ChartSplitError::None)
  {
    if (failure)
    {
      *failure = keeper.Get();
    }
    return std::nullopt;
  }

  // Pass 2: the (point, chart) copies that mixed cells need, sorted and shared.
  std::vector<SeamIndex> keys;
  for (std::size_t cell = 0; cell < numCells; ++cell)
  {
    if (!mixed[cell])
    {
      continue;
    }
    const std::uint8_t chart = result.ChartOfCell[cell];
    for (SeamIndex k = mesh.Offsets[cell]; k < mesh.Offsets[cell + 1]; ++k)
    {
      const SeamIndex point = mesh.Connectivity[k];
      if (mesh.ChartOfPoint[point] != chart)
      {
        keys.push_back(point * numCharts + chart);
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  result.SourcePoints.resize(keys.size());
  result.CopyChart.resize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    result.SourcePoints[k] = keys[k] / numCharts;
    result.CopyChart[k] = static_cast<std::uint8_t>(keys[k] % numCharts);
  }

  // Pass 3: the new connectivity, mixed cells referring to the copies.
  const SeamIndex size = mesh.NumberOfCells > 0 ? mesh.Offsets[mesh.NumberOfCells] : 0;
  result.Connectivity.resize(static_cast<std::size_t>(size));
  RunParallel(options.Parallel, mesh.NumberOfCells, [&](SeamIndex begin, SeamIndex end) {
    for (SeamIndex cell = begin; cell < end; ++cell)
    {
      const std::uint8_t chart = result.ChartOfCell[cell];
      for (SeamIndex k = mesh.Offsets[cell]; k < mesh.Offsets[cell + 1]; ++k)
      {
        const SeamIndex point = mesh.Connectivity[k];
        SeamIndex id = point;
        if (mixed[cell] && mesh.ChartOfPoint[point] != chart)
        {
          const auto found = std::lower_bound(keys.begin(), keys.end(), point * numCharts + chart);
          id = mesh.NumberOfPoints + (found - keys.begin());
        }
        result.Connectivity[k] = id;
      }
    }
  });
  if (failure)
  {
    *failure = ChartSplitFailure{};
  }
  return result;
}

} // namespace txk
