#include "vtkTxkRankReduction.h"

#include "vtkCommunicator.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <limits>

namespace vtkTxk
{

RankReduction RankReduction::ForRequest(vtkInformation* outputInfo)
{
  const int pieces = outputInfo &&
      outputInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outputInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  if (pieces <= 1)
  {
    return RankReduction();
  }
  return ForController(vtkMultiProcessController::GetGlobalController());
}

RankReduction RankReduction::ForController(vtkMultiProcessController* controller)
{
  RankReduction ranks;
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    ranks.Controller = controller;
  }
  return ranks;
}

int RankReduction::NumberOfRanks() const
{
  return this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
}

int RankReduction::LocalRank() const
{
  return this->Controller ? this->Controller->GetLocalProcessId() : 0;
}

std::vector<double> RankReduction::GatherAll(const double* values, vtkIdType count) const
{
  if (!this->Controller)
  {
    return std::vector<double>(values, values + count);
  }
  std::vector<double> all(static_cast<std::size_t>(count) * this->NumberOfRanks());
  this->Controller->AllGather(values, all.data(), count);
  return all;
}

std::vector<unsigned char> RankReduction::MarkRepeatedIds(const std::vector<long long>& ids) const
{
  const std::size_t count = ids.size();
  std::vector<unsigned char> repeated(count, 0);
  // Repeats on this rank: all but the first occurrence of each id.
  std::vector<std::size_t> order(count);
  for (std::size_t k = 0; k < count; ++k)
  {
    order[k] = k;
  }
  std::stable_sort(order.begin(), order.end(),
    [&ids](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  for (std::size_t k = 1; k < count; ++k)
  {
    if (ids[order[k]] == ids[order[k - 1]])
    {
      repeated[order[k]] = 1;
    }
  }
  if (!this->Controller)
  {
    return repeated;
  }
  // Every rank's sorted ids; this rank looks its own up in those of the lower ranks.
  std::vector<long long> sorted(count);
  for (std::size_t k = 0; k < count; ++k)
  {
    sorted[k] = ids[order[k]];
  }
  const int ranks = this->NumberOfRanks();
  const vtkIdType localCount = static_cast<vtkIdType>(count);
  std::vector<vtkIdType> counts(static_cast<std::size_t>(ranks), 0);
  this->Controller->AllGather(&localCount, counts.data(), 1);
  std::vector<vtkIdType> offsets(static_cast<std::size_t>(ranks), 0);
  vtkIdType total = 0;
  for (int rank = 0; rank < ranks; ++rank)
  {
    offsets[rank] = total;
    total += counts[rank];
  }
  std::vector<long long> all(static_cast<std::size_t>(std::max<vtkIdType>(total, 1)));
  this->Controller->AllGatherV(
    sorted.data(), all.data(), localCount, counts.data(), offsets.data());
  for (int rank = 0; rank < this->LocalRank(); ++rank)
  {
    const auto first = all.begin() + offsets[rank];
    const auto last = first + counts[rank];
    for (std::size_t k = 0; k < count; ++k)
    {
      if (!repeated[k] && std::binary_search(first, last, ids[k]))
      {
        repeated[k] = 1;
      }
    }
  }
  return repeated;
}

std::vector<vtkSmartPointer<vtkDataObject>> RankReduction::GatherAllData(vtkDataObject* piece) const
{
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  if (!this->Controller)
  {
    pieces.emplace_back(piece);
    return pieces;
  }
  this->Controller->AllGather(piece, pieces);
  return pieces;
}

void RankReduction::Sum(double* values, vtkIdType count) const
{
  if (!this->Controller || count <= 0)
  {
    return;
  }
  // Gathered and added in rank order rather than MPI_SUM, whose order MPI leaves open.
  const std::vector<double> all = this->GatherAll(values, count);
  for (vtkIdType k = 0; k < count; ++k)
  {
    double sum = 0.0;
    for (int rank = 0; rank < this->NumberOfRanks(); ++rank)
    {
      sum += all[static_cast<std::size_t>(rank) * count + k];
    }
    values[k] = sum;
  }
}

void RankReduction::Min(double* values, vtkIdType count) const
{
  if (this->Controller && count > 0)
  {
    std::vector<double> local(values, values + count);
    this->Controller->AllReduce(local.data(), values, count, vtkCommunicator::MIN_OP);
  }
}

void RankReduction::Max(double* values, vtkIdType count) const
{
  if (this->Controller && count > 0)
  {
    std::vector<double> local(values, values + count);
    this->Controller->AllReduce(local.data(), values, count, vtkCommunicator::MAX_OP);
  }
}

void RankReduction::MergeBounds(double bounds[6]) const
{
  if (!this->Controller)
  {
    return;
  }
  // Minima and negated maxima in one reduction; an empty box becomes (+inf, -inf).
  double lows[6];
  for (int k = 0; k < 3; ++k)
  {
    const bool empty = !(bounds[2 * k] <= bounds[2 * k + 1]);
    lows[k] = empty ? std::numeric_limits<double>::infinity() : bounds[2 * k];
    lows[3 + k] = empty ? std::numeric_limits<double>::infinity() : -bounds[2 * k + 1];
  }
  this->Min(lows, 6);
  for (int k = 0; k < 3; ++k)
  {
    bounds[2 * k] = lows[k];
    bounds[2 * k + 1] = -lows[3 + k];
  }
}

bool RankReduction::Any(bool value) const
{
  double flag = value ? 1.0 : 0.0;
  this->Max(&flag, 1);
  return flag > 0.0;
}

} // namespace vtkTxk
