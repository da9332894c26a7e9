// Putting result arrays on a filter's output, shared by Texkit's filters.
#ifndef vtkTxkOutputArrays_h
#define vtkTxkOutputArrays_h

class vtkDataArray;
class vtkDataSetAttributes;

namespace vtkTxk
{
/// Adds array to attributes (as the active scalars with asScalars), removing first any array of
/// its name the output copied from the input: AddArray and SetScalars would put it in that
/// array's place and so in its role (a result named as the input's texture coordinates became the
/// output's texture coordinates). The result then replaces it as an ordinary array.
void ReplaceArray(vtkDataSetAttributes* attributes, vtkDataArray* array, bool asScalars = false);
}

#endif
