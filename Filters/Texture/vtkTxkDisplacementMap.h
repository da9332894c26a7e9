/**
 * @class   vtkTxkDisplacementMap
 * @brief   moves every point along its normal by a height read from an image texture
 *
 * p' = p + Scale·(h − MidLevel)·n/|n|, h being channel 0 of the texture (port 1) filtered at the
 * point's texture coordinates (see vtkTxkSurfaceDetailFilter for the inputs, the filtering and the
 * footprints). Heights above MidLevel move outwards, along the normal. The output has the input's
 * cells and arrays (the normals are the input's: recompute them, e.g. with vtkPolyDataNormals, to
 * shade the displaced surface) and the point array "Displacement" (float, Scale·(h − MidLevel)).
 * Displaced points beyond their storage (float points pass 3.4e38) or a Displacement beyond float
 * give one error and an empty output.
 */
#ifndef vtkTxkDisplacementMap_h
#define vtkTxkDisplacementMap_h

#include "vtkTxkFiltersTextureModule.h"
#include "vtkTxkSurfaceDetailFilter.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkDisplacementMap : public vtkTxkSurfaceDetailFilter
{
public:
  static vtkTxkDisplacementMap* New();
  vtkTypeMacro(vtkTxkDisplacementMap, vtkTxkSurfaceDetailFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The texture value that does not move a point (default 0.5).
  vtkSetMacro(MidLevel, double);
  vtkGetMacro(MidLevel, double);
  ///@}

protected:
  vtkTxkDisplacementMap() = default;
  ~vtkTxkDisplacementMap() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MidLevel = 0.5;

private:
  vtkTxkDisplacementMap(const vtkTxkDisplacementMap&) = delete;
  void operator=(const vtkTxkDisplacementMap&) = delete;
};

#endif
