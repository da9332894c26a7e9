/**
 * @class   vtkTxkTextureMapToCylinder
 * @brief   texture coordinates from the cylinder parameterization, right at the seam
 *
 * The lecture's cylinder (x,y,z) = (r cos(theta), r sin(theta), z), (u,v) = (theta/2pi, z/h),
 * with the partial cover (u,v) = (A (theta - Theta0)/2pi, B (z - Z0)/Height), inverted: each
 * point gets the angle theta about the axis and the height z along it. theta is measured
 * right-handed about Axis from ReferenceDirection (its part perpendicular to the axis), z from
 * Base along the unit axis. u lies in [0, A): u = A is the seam where theta wraps (stored as float,
 * a u within half a float step of A rounds to A).
 *
 * With AutomaticFrame on (the default), Base, Axis, ReferenceDirection and Height come from the
 * input: the axis is the principal axis (of the area-weighted moments) whose variance differs
 * most from the other two (the long axis of a tall cylinder, the normal of a flat disc; a shape
 * with h^2/12 close to r^2/2 is ambiguous), ReferenceDirection the larger remaining principal axis, Base the area-weighted centroid moved to the lowest point along the axis, and
 * Height the extent along the axis. A, Theta0, B and Z0 still apply.
 *
 * Seams: with SeamMode SPLIT_SEAM (the default) the points of cells that straddle the seam are
 * duplicated (the copy gets u + A), so no cell interpolates across it; points on the axis (where
 * theta is undefined) get one copy per cell with the cell's mean u when PoleMode is SPLIT_POLES.
 * Positions never change; every point array is carried to the copies. Splitting needs a
 * vtkPolyData or vtkUnstructuredGrid input: other datasets (e.g. vtkImageData) are always
 * mapped as with NO_SPLIT. NO_SPLIT keeps the input's points and cells as they are, like VTK's
 * vtkTextureMapToCylinder without PreventSeam; on-axis points then have u = 0.
 *
 * Optional outputs: ComputeJacobian adds "TCoordsJacobian" (6 components du/dx du/dy du/dz
 * dv/dx dv/dy dv/dz; 0 for du on the axis) and ComputeObjectCoordinates adds
 * "ObjectCoordinates" (3 components: the point in the frame, i.e. along the reference,
 * along Axis x reference and along the axis, relative to Base) for solid textures.
 *
 * Angles are in degrees here (radians in the txk kernel). Everything is computed in double
 * precision relative to Base, so meshes far from the world origin keep their precision.
 *
 * Bad input (no points, a NaN or infinite point, an invalid frame or cover) gives one error
 * message and an empty output.
 */
#ifndef vtkTxkTextureMapToCylinder_h
#define vtkTxkTextureMapToCylinder_h

#include "vtkTxkSeamedTextureMapFilter.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkTextureMapToCylinder : public vtkTxkSeamedTextureMapFilter
{
public:
  static vtkTxkTextureMapToCylinder* New();
  vtkTypeMacro(vtkTxkTextureMapToCylinder, vtkTxkSeamedTextureMapFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Point on the axis where z = 0 (default 0,0,0). Ignored with AutomaticFrame.
  vtkSetVector3Macro(Base, double);
  vtkGetVector3Macro(Base, double);
  ///@}

  ///@{
  /// Direction of the axis, any length > 0 (default 0,0,1). Ignored with AutomaticFrame.
  vtkSetVector3Macro(Axis, double);
  vtkGetVector3Macro(Axis, double);
  ///@}

  ///@{
  /// Direction of theta = 0; must not be parallel to Axis (default 1,0,0). Ignored with
  /// AutomaticFrame.
  vtkSetVector3Macro(ReferenceDirection, double);
  vtkGetVector3Macro(ReferenceDirection, double);
  ///@}

  ///@{
  /// Height h of one texture repeat along the axis, > 0 (default 1). Ignored with AutomaticFrame.
  vtkSetMacro(Height, double);
  vtkGetMacro(Height, double);
  ///@}

  ///@{
  /// Fraction of the texture's width one full turn covers, > 0 (default 1).
  vtkSetMacro(A, double);
  vtkGetMacro(A, double);
  ///@}

  ///@{
  /// Angle in degrees where u = 0 (default 0).
  vtkSetMacro(Theta0, double);
  vtkGetMacro(Theta0, double);
  ///@}

  ///@{
  /// Fraction of the texture's height that Height covers, non-zero (default 1).
  vtkSetMacro(B, double);
  vtkGetMacro(B, double);
  ///@}

  ///@{
  /// Height along the axis where v = 0 (default 0).
  vtkSetMacro(Z0, double);
  vtkGetMacro(Z0, double);
  ///@}

  ///@{
  /// Fit Base, Axis, ReferenceDirection and Height to the input (default on).
  vtkSetMacro(AutomaticFrame, bool);
  vtkGetMacro(AutomaticFrame, bool);
  vtkBooleanMacro(AutomaticFrame, bool);
  ///@}

  ///@{
  /// Add the "TCoordsJacobian" point array (default off).
  vtkSetMacro(ComputeJacobian, bool);
  vtkGetMacro(ComputeJacobian, bool);
  vtkBooleanMacro(ComputeJacobian, bool);
  ///@}

  ///@{
  /// Add the "ObjectCoordinates" point array (default off).
  vtkSetMacro(ComputeObjectCoordinates, bool);
  vtkGetMacro(ComputeObjectCoordinates, bool);
  vtkBooleanMacro(ComputeObjectCoordinates, bool);
  ///@}

protected:
  vtkTxkTextureMapToCylinder();
  ~vtkTxkTextureMapToCylinder() override;

  int MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output) override;
  std::vector<std::string> GetComputedPointArrayNames() const override;

  double Base[3];
  double Axis[3];
  double ReferenceDirection[3];
  double Height = 1.0;
  double A = 1.0;
  double Theta0 = 0.0;
  double B = 1.0;
  double Z0 = 0.0;
  bool AutomaticFrame = true;
  bool ComputeJacobian = false;
  bool ComputeObjectCoordinates = false;

private:
  vtkTxkTextureMapToCylinder(const vtkTxkTextureMapToCylinder&) = delete;
  void operator=(const vtkTxkTextureMapToCylinder&) = delete;
};

#endif
