#include "txk/SeamSplit.h"

#include "FailureLocation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

namespace txk
{

namespace
{
constexpr double NoShift = -std::numeric_limits<double>::infinity();

// A cell that needs rewriting: it straddles the seam, or it gets pole copies, or both.
struct SpecialCell
{
  SeamIndex Cell;
  double ShiftBelow;       // points with u < ShiftBelow use their seam copy (NoShift: none)
  SeamIndex PoleCopies;    // how many pole copies this cell gets
  SeamIndex FirstPoleCopy; // index of its first pole copy among the pole copies (pass 2)
};

// Gaps between a cell's u values that differ by less than this fraction of the period are equal
// (the u values of one cell carry a rounding error of a few ulps of the period).
constexpr double EqualGapTolerance = 1e-9;

// Where a straddling cell is cut: the upper end of the widest gap between its sorted u values
// (the first of equal ones), when that gap is wider than the gap across the seam. Returns
// NoShift when no cut helps.
double FindCut(std::vector<double>& u, double period)
{
  std::sort(u.begin(), u.end());
  double widest = 0.0;
  double cut = NoShift;
  for (std::size_t i = 0; i + 1 < u.size(); ++i)
  {
    const double gap = u[i + 1] - u[i];
    if (gap > widest + EqualGapTolerance * period)
    {
      widest = gap;
      cut = u[i + 1];
    }
  }
  const double acrossSeam = u.front() + period - u.back();
  // Wider by more than rounding: the gaps of a regular polygon around the axis (a cap) are equal
  // but for their last bits, which would otherwise pick its cut, and rotate it, at random.
  return widest > acrossSeam + EqualGapTolerance * period ? cut : NoShift;
}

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
} // namespace

std::string Describe(SeamSplitError error)
{
  switch (error)
  {
    case SeamSplitError::None:
      return "no error";
    case SeamSplitError::BadPeriod:
      return "the u period is not a finite number greater than zero";
    case SeamSplitError::BadOffsets:
      return "the cell offsets are inconsistent (they must start at 0, never decrease and end at the "
             "connectivity size)";
    case SeamSplitError::PointOutOfRange:
      return "a cell refers to a point that does not exist";
    case SeamSplitError::NotFinite:
      return "a point used by a cell has NaN or infinite texture coordinates";
  }
  return "unknown error";
}

std::string Describe(const SeamSplitFailure& failure)
{
  return Describe(failure.Error) + FailureLocation(failure.Cell, failure.Point);
}

std::optional<SeamSplitResult> SplitSeamsAndPoles(
  const SeamMesh& mesh, const SeamSplitOptions& options, SeamSplitFailure* failure)
{
  SeamIndex size = 0;
  if (mesh.NumberOfCells > 0 && mesh.Offsets)
  {
    size = mesh.Offsets[mesh.NumberOfCells];
  }
  else if (mesh.NumberOfCells > 0 && mesh.Offsets32)
  {
    size = mesh.Offsets32[mesh.NumberOfCells];
  }
  std::vector<SeamIndex> connectivity(static_cast<std::size_t>(std::max<SeamIndex>(size, 0)));
  auto result = SplitSeamsAndPoles(mesh, options, connectivity.data(), failure);
  if (result)
  {
    result->Connectivity = std::move(connectivity);
  }
  return result;
}

namespace
{
template <typename IndexT, typename UVT, typename OutT>
std::optional<SeamSplitResult> Split(const SeamMesh& mesh, const IndexT* offsets,
  const IndexT* connectivity, const UVT* uv, const SeamSplitOptions& options, OutT* connectivityOut,
  SeamSplitFailure* failure)
{
  auto fail = [failure](SeamSplitError error, SeamIndex cell = -1, SeamIndex point = -1)
    -> std::optional<SeamSplitResult> {
    if (failure)
    {
      *failure = { error, cell, point };
    }
    return std::nullopt;
  };
  const double period = options.UPeriod;
  if (!std::isfinite(period) || !(period > 0.0))
  {
    return fail(SeamSplitError::BadPeriod);
  }
  const SeamIndex numPoints = mesh.NumberOfPoints;
  const SeamIndex numCells = mesh.NumberOfCells;
  if (numPoints < 0 || numCells < 0 || (numCells > 0 && !offsets))
  {
    return fail(SeamSplitError::BadOffsets);
  }
  const SeamIndex connectivitySize = numCells > 0 ? offsets[numCells] : 0;
  if (numCells > 0 && (offsets[0] != 0 || connectivitySize < 0))
  {
    return fail(SeamSplitError::BadOffsets, 0);
  }
  if (connectivitySize > 0 && (!connectivity || !uv || !connectivityOut))
  {
    return fail(SeamSplitError::BadOffsets);
  }

  const unsigned char* isPole = mesh.IsPole;
  const bool splitPoles = options.SplitPoles && isPole;
  const double halfPeriod = 0.5 * period;
  // Every connectivity entry gets at most one copy, so this bounds the largest new point index.
  if (static_cast<long double>(numPoints) + connectivitySize >
    static_cast<long double>(std::numeric_limits<OutT>::max()))
  {
    return fail(SeamSplitError::PointOutOfRange);
  }

  // Pass 1 (parallel over cells): validate, and find the cells that need rewriting. Each chunk
  // keeps its own list, so nothing is shared while cells are visited.
  std::mutex mergeMutex;
  std::vector<std::pair<SeamIndex, std::vector<SpecialCell>>> chunkSpecials;
  SeamSplitFailure firstFailure;
  firstFailure.Cell = std::numeric_limits<SeamIndex>::max();
  RunParallel(options.Parallel, numCells, [&](SeamIndex begin, SeamIndex end) {
    std::vector<SpecialCell> specials;
    std::vector<double> scratch; // u values of a straddling cell; grows once, reused
    SeamSplitFailure chunkFailure;
    // The chunk's cells are copied as one block (one memcpy, not one call per cell); the special
    // cells are rewritten in pass 3. Inconsistent offsets are reported by the loop below.
    const SeamIndex chunkFirst = offsets[begin];
    const SeamIndex chunkLast = offsets[end];
    if (0 <= chunkFirst && chunkFirst <= chunkLast && chunkLast <= connectivitySize)
    {
      std::transform(connectivity + chunkFirst, connectivity + chunkLast,
        connectivityOut + chunkFirst, [](IndexT id) { return static_cast<OutT>(id); });
    }
    for (SeamIndex cell = begin; cell < end && chunkFailure.Error == SeamSplitError::None; ++cell)
    {
      const SeamIndex first = offsets[cell];
      const SeamIndex last = offsets[cell + 1];
      if (last < first || last > connectivitySize)
      {
        chunkFailure = { SeamSplitError::BadOffsets, cell, -1 };
        break;
      }
      double uMin = std::numeric_limits<double>::infinity();
      double uMax = -uMin;
      SeamIndex poles = 0;
      SeamIndex others = 0;
      for (SeamIndex k = first; k < last; ++k)
      {
        const SeamIndex id = connectivity[k];
        if (id < 0 || id >= numPoints)
        {
          chunkFailure = { SeamSplitError::PointOutOfRange, cell, id };
          break;
        }
        const double u = uv[2 * id];
        if (!std::isfinite(u) || !std::isfinite(static_cast<double>(uv[2 * id + 1])))
        {
          chunkFailure = { SeamSplitError::NotFinite, cell, id };
          break;
        }
        if (isPole && isPole[id])
        {
          ++poles;
          continue;
        }
        ++others;
        uMin = std::min(uMin, u);
        uMax = std::max(uMax, u);
      }
      if (chunkFailure.Error != SeamSplitError::None || (mesh.KeepCell && mesh.KeepCell[cell]) ||
        others == 0)
      {
        continue;
      }
      double shiftBelow = NoShift;
      if (uMax - uMin > halfPeriod)
      {
        scratch.clear();
        for (SeamIndex k = first; k < last; ++k)
        {
          const SeamIndex id = connectivity[k];
          if (!(isPole && isPole[id]))
          {
            scratch.push_back(uv[2 * id]);
          }
        }
        shiftBelow = FindCut(scratch, period);
      }
      const SeamIndex poleCopies = splitPoles ? poles : 0;
      if (shiftBelow != NoShift || poleCopies > 0)
      {
        specials.push_back({ cell, shiftBelow, poleCopies, 0 });
      }
    }
    std::lock_guard<std::mutex> lock(mergeMutex);
    if (chunkFailure.Error != SeamSplitError::None && chunkFailure.Cell < firstFailure.Cell)
    {
      firstFailure = chunkFailure;
    }
    chunkSpecials.emplace_back(begin, std::move(specials));
  });
  if (firstFailure.Error != SeamSplitError::None)
  {
    return fail(firstFailure.Error, firstFailure.Cell, firstFailure.Point);
  }

  // Pass 2 (serial, over the special cells only): number the copies in a thread-independent order.
  std::sort(chunkSpecials.begin(), chunkSpecials.end(),
    [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<SpecialCell> specials;
  {
    std::size_t total = 0;
    for (const auto& chunk : chunkSpecials)
    {
      total += chunk.second.size();
    }
    specials.reserve(total);
    for (auto& chunk : chunkSpecials)
    {
      specials.insert(specials.end(), chunk.second.begin(), chunk.second.end());
    }
    chunkSpecials.clear();
  }
  std::vector<SeamIndex> seamSources;
  SeamIndex numPoleCopies = 0;
  for (SpecialCell& special : specials)
  {
    special.FirstPoleCopy = numPoleCopies;
    numPoleCopies += special.PoleCopies;
    if (special.ShiftBelow == NoShift)
    {
      continue;
    }
    for (SeamIndex k = offsets[special.Cell]; k < offsets[special.Cell + 1]; ++k)
    {
      const SeamIndex id = connectivity[k];
      if (!(isPole && isPole[id]) && uv[2 * id] < special.ShiftBelow)
      {
        seamSources.push_back(id);
      }
    }
  }
  std::sort(seamSources.begin(), seamSources.end());
  seamSources.erase(std::unique(seamSources.begin(), seamSources.end()), seamSources.end());
  const auto numSeamCopies = static_cast<SeamIndex>(seamSources.size());

  SeamSplitResult result;
  result.NumberOfSeamCopies = numSeamCopies;
  result.NumberOfPoleCopies = numPoleCopies;
  result.SourcePoints.resize(static_cast<std::size_t>(numSeamCopies + numPoleCopies));
  result.UV.resize(2 * result.SourcePoints.size());
  for (SeamIndex s = 0; s < numSeamCopies; ++s)
  {
    const SeamIndex id = seamSources[s];
    result.SourcePoints[s] = id;
    result.UV[2 * s] = static_cast<double>(uv[2 * id]) + period;
    result.UV[2 * s + 1] = uv[2 * id + 1];
  }

  // Pass 3 (parallel over the special cells): point them to their copies. Cells write disjoint
  // connectivity ranges and disjoint pole copies, so they need no synchronisation.
  RunParallel(options.Parallel, static_cast<SeamIndex>(specials.size()),
    [&](SeamIndex begin, SeamIndex end) {
      for (SeamIndex s = begin; s < end; ++s)
      {
        const SpecialCell& special = specials[s];
        const SeamIndex first = offsets[special.Cell];
        const SeamIndex last = offsets[special.Cell + 1];
        double uSum = 0.0;
        SeamIndex others = 0;
        for (SeamIndex k = first; k < last; ++k)
        {
          const SeamIndex id = connectivity[k];
          if (isPole && isPole[id])
          {
            continue;
          }
          const double u = uv[2 * id];
          if (u < special.ShiftBelow)
          {
            const auto copy = std::lower_bound(seamSources.begin(), seamSources.end(), id);
            connectivityOut[k] = static_cast<OutT>(numPoints + (copy - seamSources.begin()));
            uSum += u + period;
          }
          else
          {
            uSum += u;
          }
          ++others;
        }
        if (special.PoleCopies == 0)
        {
          continue;
        }
        const double uMean = uSum / static_cast<double>(others);
        SeamIndex pole = numSeamCopies + special.FirstPoleCopy;
        for (SeamIndex k = first; k < last; ++k)
        {
          const SeamIndex id = connectivity[k];
          if (isPole[id])
          {
            connectivityOut[k] = static_cast<OutT>(numPoints + pole);
            result.SourcePoints[pole] = id;
            result.UV[2 * pole] = uMean;
            result.UV[2 * pole + 1] = uv[2 * id + 1];
            ++pole;
          }
        }
      }
    });
  if (failure)
  {
    *failure = SeamSplitFailure{};
  }
  return result;
}

// Picks the index and uv types the mesh provides (64-bit indices and double uv when both are set).
template <typename OutT>
std::optional<SeamSplitResult> SplitAnyMesh(const SeamMesh& mesh, const SeamSplitOptions& options,
  OutT* connectivityOut, SeamSplitFailure* failure)
{
  const bool floatUV = !mesh.UV && mesh.UVFloat;
  if (!mesh.Offsets && mesh.Offsets32)
  {
    return floatUV ? Split(mesh, mesh.Offsets32, mesh.Connectivity32, mesh.UVFloat, options,
                       connectivityOut, failure)
                   : Split(mesh, mesh.Offsets32, mesh.Connectivity32, mesh.UV, options,
                       connectivityOut, failure);
  }
  return floatUV
    ? Split(mesh, mesh.Offsets, mesh.Connectivity, mesh.UVFloat, options, connectivityOut, failure)
    : Split(mesh, mesh.Offsets, mesh.Connectivity, mesh.UV, options, connectivityOut, failure);
}
} // namespace

std::optional<SeamSplitResult> SplitSeamsAndPoles(const SeamMesh& mesh,
  const SeamSplitOptions& options, SeamIndex* connectivityOut, SeamSplitFailure* failure)
{
  return SplitAnyMesh(mesh, options, connectivityOut, failure);
}

std::optional<SeamSplitResult> SplitSeamsAndPoles(const SeamMesh& mesh,
  const SeamSplitOptions& options, std::int32_t* connectivityOut, SeamSplitFailure* failure)
{
  return SplitAnyMesh(mesh, options, connectivityOut, failure);
}

} // namespace txk
