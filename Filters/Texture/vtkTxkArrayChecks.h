// Input checks shared by Texkit's filters.
#ifndef vtkTxkArrayChecks_h
#define vtkTxkArrayChecks_h

#include "vtkType.h"

class vtkDataArray;

namespace vtkTxk
{
/// Index of the lowest tuple with a NaN or infinite component, or -1 when every value is finite.
vtkIdType FindFirstNonFiniteTuple(vtkDataArray* array);
}

#endif
