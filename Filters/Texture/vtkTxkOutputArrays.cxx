#include "vtkTxkOutputArrays.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"

namespace vtkTxk
{
void ReplaceArray(vtkDataSetAttributes* attributes, vtkDataArray* array, bool asScalars)
{
  attributes->RemoveArray(array->GetName());
  if (asScalars)
  {
    attributes->SetScalars(array);
  }
  else
  {
    attributes->AddArray(array);
  }
}
}
