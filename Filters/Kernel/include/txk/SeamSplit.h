// Seam and pole splitting of periodic texture coordinates.
//
// A cylindrical or spherical mapping gives every point one u in [0, P). A cell that crosses the
// seam then has u values near 0 and near P, and interpolating between them smears the whole
// texture across that cell; cells at a pole fan to whatever u the pole point got. This kernel
// computes new connectivity that fixes both, by appending copies of points:
//  - A cell whose u-range (over its non-pole points) exceeds P/2 straddles the seam. Its points
//    below the largest gap between its sorted u values are referred to a copy with u + P (the cut
//    that gives the smallest range). Gaps within 1e-9 P of each other count as equal (the lowest
//    is taken, and none when the gap across the seam is as wide), so rounding does not choose the
//    cut of a regular polygon around the axis. Copies are keyed by source point, so every
//    straddling cell that shifts a point shares one copy and the mesh stays connected on the
//    shifted side.
//  - With SplitPoles, every cell that has a pole point and at least one non-pole point gets its own
//    copy of each pole point it uses, with u = mean u of the cell's non-pole points (after the
//    shift) and v unchanged. Without it, pole points stay, but never count towards a u-range.
//  - A cell made only of pole points, and a cell flagged in KeepCell, is left as it is.
// A cell whose points cover more than half the period even at its best cut (e.g. a triangle with
// u = 0, P/3, 2P/3) cannot be fixed by shifting and is left as it is.
//
// The appended points are the seam copies in increasing source-point order, then the pole copies
// in cell order (and point order within a cell): the result is the same for any thread schedule.
// The work is linear in the size of the connectivity; per-cell work allocates nothing.
#ifndef txk_SeamSplit_h
#define txk_SeamSplit_h

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace txk
{

// Point and cell indices: signed 64-bit, and the same type as VTK's vtkTypeInt64 and vtkIdType
// (long long), so 64-bit VTK cell arrays can be read without copying or casting.
using SeamIndex = long long;
static_assert(sizeof(SeamIndex) == 8, "SeamIndex must be 64-bit");

// Runs body(begin, end) on sub-ranges that together cover [0, count) exactly once, possibly at
// the same time on several threads. An empty function means: one serial call body(0, count).
using ParallelFor = std::function<void(
  SeamIndex count, const std::function<void(SeamIndex begin, SeamIndex end)>& body)>;

// A mesh seen as cells over points. The pointers are borrowed and must stay valid during the call.
struct SeamMesh
{
  const double* UV = nullptr; // 2 values (u, v) per point
  // The same as floats, read when UV is null (single-precision texture coordinates need no
  // conversion buffer; each value is widened to double as it is read).
  const float* UVFloat = nullptr;
  SeamIndex NumberOfPoints = 0;
  const SeamIndex* Offsets = nullptr; // NumberOfCells + 1 entries from 0 to the connectivity size
  SeamIndex NumberOfCells = 0;
  const SeamIndex* Connectivity = nullptr; // Offsets[NumberOfCells] point indices
  // The same as 32-bit indices, read when Offsets is null (VTK's 32-bit cell arrays are read in
  // place: no widened copy of a large mesh's cells).
  const std::int32_t* Offsets32 = nullptr;
  const std::int32_t* Connectivity32 = nullptr;
  const unsigned char* IsPole = nullptr;   // one flag per point, or null (no poles)
  const unsigned char* KeepCell = nullptr; // one flag per cell (nonzero: leave as is), or null
};

struct SeamSplitOptions
{
  double UPeriod = 1.0; // u advance over one full turn; must be finite and > 0
  bool SplitPoles = true;
  ParallelFor Parallel; // how to spread the per-cell pass over threads (empty: serial)
};

struct SeamSplitResult
{
  // Same size and cell layout as the input connectivity (the offsets do not change). Left empty
  // when the caller passes its own output buffer.
  std::vector<SeamIndex> Connectivity;
  // Appended point k has index NumberOfPoints + k and is a copy of point SourcePoints[k] ...
  std::vector<SeamIndex> SourcePoints;
  // ... with these texture coordinates (2 per appended point).
  std::vector<double> UV;
  SeamIndex NumberOfSeamCopies = 0; // the first appended points
  SeamIndex NumberOfPoleCopies = 0; // the ones after them
};

enum class SeamSplitError
{
  None,
  BadPeriod,       // UPeriod is not finite or not > 0
  BadOffsets,      // offsets do not start at 0, decrease, or disagree with the connectivity
  PointOutOfRange, // a cell refers to a point index outside [0, NumberOfPoints)
  NotFinite,       // a point used by a cell has a NaN or infinite u or v
};

struct SeamSplitFailure
{
  SeamSplitError Error = SeamSplitError::None;
  SeamIndex Cell = -1;  // the lowest offending cell, when the error is about a cell
  SeamIndex Point = -1; // the offending point, when the error is about a point
};

std::string Describe(SeamSplitError error);
// A sentence naming the error and the offending cell and point.
std::string Describe(const SeamSplitFailure& failure);

// Returns the split, or nothing with the reason in *failure.
std::optional<SeamSplitResult> SplitSeamsAndPoles(
  const SeamMesh& mesh, const SeamSplitOptions& options, SeamSplitFailure* failure = nullptr);

// The same, writing the new connectivity into connectivityOut (Offsets[NumberOfCells] entries,
// not overlapping the input) instead of result.Connectivity. The copy is made by the parallel
// pass, so a large fresh buffer is first written by several threads at once.
std::optional<SeamSplitResult> SplitSeamsAndPoles(const SeamMesh& mesh,
  const SeamSplitOptions& options, SeamIndex* connectivityOut, SeamSplitFailure* failure = nullptr);

// The same with 32-bit output indices (half the memory, for VTK's 32-bit cell arrays). Fails with
// PointOutOfRange when NumberOfPoints + Offsets[NumberOfCells] does not fit in 32 bits.
std::optional<SeamSplitResult> SplitSeamsAndPoles(const SeamMesh& mesh,
  const SeamSplitOptions& options, std::int32_t* connectivityOut,
  SeamSplitFailure* failure = nullptr);

} // namespace txk

#endif
