// Reductions of a filter's automatic parameters across the ranks of a distributed run.
//
// Under pvbatch with MPI every rank executes the same filter on its own piece. A filter whose
// parameters come from the data (a fitted frame, a centre, bounds, a radius) must compute them
// from the whole dataset, or every piece gets a different mapping: each rank accumulates its
// piece's sums, moments or bounds, reduces them with one of these calls, and derives the
// parameters from the reduced values, which are the same bits on every rank.
//
// Collective: when IsDistributed(), every rank must make the same calls in the same order, also
// ranks with an empty piece and ranks that will report an error afterwards. Serial (no global
// controller, one process, or a request for a single piece) every call returns its input.
//
// Not wrapped (C++ only); public so that other Texkit modules can reduce their own parameters.
#ifndef vtkTxkRankReduction_h
#define vtkTxkRankReduction_h

#include "vtkTxkFiltersTextureModule.h"

#ifndef __VTK_WRAP__

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <vector>

class vtkDataObject;
class vtkInformation;
class vtkMultiProcessController;

namespace vtkTxk
{

class VTKTXKFILTERSTEXTURE_EXPORT RankReduction
{
public:
  /// Serial: every reduction returns its input.
  RankReduction() = default;

  /// Reduces over vtkMultiProcessController::GetGlobalController() when the request in
  /// outputInfo (a filter's output information during RequestData) is one piece of several and
  /// the controller has more than one process. A plain VTK pipeline (one piece) stays serial even
  /// inside pvbatch, so a script that runs it on one rank only never waits for the others.
  static RankReduction ForRequest(vtkInformation* outputInfo);

  /// Reduces over the given controller (nullptr or one process: serial).
  static RankReduction ForController(vtkMultiProcessController* controller);

  bool IsDistributed() const { return this->Controller != nullptr; }
  int NumberOfRanks() const;
  int LocalRank() const;

  /// Element-wise sums, added in rank order so that every rank gets the same bits.
  void Sum(double* values, vtkIdType count) const;
  /// Element-wise minimum and maximum (exact).
  void Min(double* values, vtkIdType count) const;
  void Max(double* values, vtkIdType count) const;
  /// Union of (xmin, xmax, ymin, ymax, zmin, zmax) boxes; an empty box (min > max) adds nothing.
  void MergeBounds(double bounds[6]) const;
  /// True on every rank when it is true on any rank (for errors that must stop all pieces).
  bool Any(bool value) const;
  /// Every rank's count values, rank 0 first: for accumulators that merge with += (such as
  /// txk::MomentAccumulator's saved states), merged in this order on every rank.
  std::vector<double> GatherAll(const double* values, vtkIdType count) const;
  /// For global ids (vtkPointData::GetGlobalIds) of points that several pieces share: 1 for each
  /// of this rank's ids that a lower rank also has, or that comes earlier on this rank, else 0,
  /// so that every id is counted once, by the lowest rank that has it. Every rank receives every
  /// rank's ids: memory of 8 bytes times the ids of all ranks, on each rank. Serial: only the
  /// repeats on this rank are marked.
  std::vector<unsigned char> MarkRepeatedIds(const std::vector<long long>& ids) const;
  /// Every rank's data object (piece must not be null), rank 0 first: each rank receives a copy
  /// of every rank's piece, so this costs the memory of the whole dataset on every rank. Serial:
  /// piece itself.
  std::vector<vtkSmartPointer<vtkDataObject>> GatherAllData(vtkDataObject* piece) const;

private:
  vtkMultiProcessController* Controller = nullptr;
};

} // namespace vtkTxk

#endif // __VTK_WRAP__
#endif
