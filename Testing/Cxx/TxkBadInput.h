// Test helper: datasets made invalid on purpose, for the filters' bad-input tests.
#ifndef TxkBadInput_h
#define TxkBadInput_h

#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"

namespace txktest
{
// Adds a 1-component float array of `tuples` ones named `name` (other than the points' or
// cells' count: an array VTK accepts but that does not match the geometry).
inline void AddArrayOfLength(vtkDataSetAttributes* attributes, const char* name, vtkIdType tuples)
{
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(tuples);
  array->FillValue(1.0f);
  attributes->AddArray(array);
}
} // namespace txktest

#endif
