// Setting a filter's texture coordinates as the active ones without losing the input's (private
// helper of Texkit::FiltersTexture, used by the texture maps and vtkTxkTextureAtlas).
#ifndef vtkTxkActiveTCoords_h
#define vtkTxkActiveTCoords_h

class vtkDataArray;
class vtkPointData;

namespace vtkTxk
{

/// Makes tcoords the active texture coordinates of pointData. Active ones of another name stay as
/// an ordinary point array under that name (SetTCoords alone would remove them); an array of
/// tcoords's own name is replaced.
void SetActiveTCoordsKeepingOthers(vtkPointData* pointData, vtkDataArray* tcoords);

} // namespace vtkTxk

#endif
