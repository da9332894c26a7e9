// Private helper of Texkit::FiltersTexture: fresh output arrays of many megabytes in memory that
// is cheap to write the first time.
//
// A fresh block that large comes straight from the kernel (glibc mmaps anything above 32 MiB
// every time), and first writing it costs one page fault per 4 KiB page: on virtual machines
// 10-15 us each, more than the mapping or the split themselves. Backed by transparent huge pages
// (Linux, when /sys/kernel/mm/transparent_hugepage/enabled allows madvise) it is one fault per
// 2 MiB. Elsewhere, or for small arrays, this is a plain SetNumberOfTuples.
#ifndef vtkTxkLargeArray_h
#define vtkTxkLargeArray_h

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vtkTxk
{

/// Gives array numberOfTuples tuples of uninitialised values (its component count must be set).
/// Arrays of at least LargeArrayBytes stored as vtkAOSDataArrayTemplate (vtkFloatArray,
/// vtkTypeInt32Array, ...) get huge-page backed memory,
/// owned by the array (freed with free(), so it can still grow with Resize).
constexpr std::size_t LargeArrayBytes = std::size_t(8) << 20;

inline void AllocateLargeArray(vtkDataArray* array, vtkIdType numberOfTuples)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const vtkIdType numberOfValues = numberOfTuples * array->GetNumberOfComponents();
  const std::size_t bytes =
    static_cast<std::size_t>(numberOfValues) * static_cast<std::size_t>(array->GetDataTypeSize());
  if (bytes >= LargeArrayBytes && array->GetArrayType() == vtkAbstractArray::AoSDataArrayTemplate)
  {
    constexpr std::size_t hugePage = std::size_t(2) << 20;
    const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
    if (void* memory = std::aligned_alloc(hugePage, rounded))
    {
      madvise(memory, rounded, MADV_HUGEPAGE); // only a hint: ignored where THP is off
      array->SetVoidArray(memory, numberOfValues, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
      return;
    }
  }
#endif
  array->SetNumberOfTuples(numberOfTuples);
}

} // namespace vtkTxk

#endif
