// The kernels' parallel loops (txk::ParallelFor) on vtkSMPTools' threads.
#ifndef vtkTxkSMPParallelFor_h
#define vtkTxkSMPParallelFor_h

#include "txk/SeamSplit.h" // ParallelFor, SeamIndex

#include "vtkSMPTools.h"

#include <functional>

namespace vtkTxk
{
/// A txk::ParallelFor that runs its ranges with vtkSMPTools::For. grain 0 lets vtkSMPTools
/// choose the range sizes (even work per index); 1 makes every index a task of its own (uneven
/// work, e.g. charts of very different sizes).
inline txk::ParallelFor SMPParallelFor(vtkIdType grain = 0)
{
  return [grain](txk::SeamIndex count,
           const std::function<void(txk::SeamIndex, txk::SeamIndex)>& body) {
    const auto run = [&body](vtkIdType begin, vtkIdType end) { body(begin, end); };
    if (grain > 0)
    {
      vtkSMPTools::For(0, count, grain, run);
    }
    else
    {
      vtkSMPTools::For(0, count, run);
    }
  };
}
}

#endif
