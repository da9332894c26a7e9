/**
 * @class   vtkTxkTextureMapToPlane
 * @brief   texture coordinates from the plane parameterization (x,y,z) = O + s·i + t·j
 *
 * Each input point gets (u, v) = (s, t) of its orthogonal projection onto the
 * plane through Origin spanned by AxisI and AxisJ. The axes need not be
 * orthogonal or of unit length, but must not be colinear: a texture edge of
 * length |i| then spans u from 0 to 1.
 *
 * The input may be any vtkDataSet; the output is a shallow copy with a
 * 2-component point array (named TCoordsArrayName, default "TCoords") set as the
 * active texture coordinates. Coordinates are computed in double precision
 * relative to Origin, so meshes far from the world origin keep their precision;
 * OutputPrecision chooses float (default) or double storage.
 *
 * Bad input (no points, a NaN or infinite point, a degenerate frame) gives one
 * error message and an empty output.
 */
#ifndef vtkTxkTextureMapToPlane_h
#define vtkTxkTextureMapToPlane_h

#include "vtkDataSetAlgorithm.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkTextureMapToPlane : public vtkDataSetAlgorithm
{
public:
  static vtkTxkTextureMapToPlane* New();
  vtkTypeMacro(vtkTxkTextureMapToPlane, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The plane's origin O (default 0,0,0): the point with (u,v) = (0,0).
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// The axis i (default 1,0,0): O + i has (u,v) = (1,0).
  vtkSetVector3Macro(AxisI, double);
  vtkGetVector3Macro(AxisI, double);
  ///@}

  ///@{
  /// The axis j (default 0,1,0): O + j has (u,v) = (0,1).
  vtkSetVector3Macro(AxisJ, double);
  vtkGetVector3Macro(AxisJ, double);
  ///@}

  ///@{
  /// Name of the output texture-coordinate array (default "TCoords").
  vtkSetStringMacro(TCoordsArrayName);
  vtkGetStringMacro(TCoordsArrayName);
  ///@}

  enum Precision
  {
    SINGLE_PRECISION = 0,
    DOUBLE_PRECISION = 1
  };

  ///@{
  /// Storage of the texture coordinates: SINGLE_PRECISION (float, default) or DOUBLE_PRECISION.
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

protected:
  vtkTxkTextureMapToPlane();
  ~vtkTxkTextureMapToPlane() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Origin[3];
  double AxisI[3];
  double AxisJ[3];
  char* TCoordsArrayName = nullptr;
  int OutputPrecision = SINGLE_PRECISION;

private:
  vtkTxkTextureMapToPlane(const vtkTxkTextureMapToPlane&) = delete;
  void operator=(const vtkTxkTextureMapToPlane&) = delete;
};

#endif
