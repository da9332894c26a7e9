/**
 * @class   vtkTxkTextureMapToSphere
 * @brief   texture coordinates from the sphere parameterization, right at the seam and poles
 *
 * The lecture's sphere (x,y,z) = (r cos(theta) sin(phi), r sin(theta) sin(phi), r cos(phi)),
 * (u,v) = (theta/2pi, phi/pi), with the partial cover
 * (u,v) = (A (theta - Theta0)/2pi, B (phi - Phi0)/pi), inverted: each point gets its longitude
 * theta (right-handed about PolarAxis from ReferenceDirection) and colatitude phi in [0, pi]
 * (from PolarAxis) seen from Center. u lies in [0, A): u = A is the seam where theta wraps (stored
 * as float, a u within half a float step of A rounds to A).
 * phi is computed as atan2(distance from the axis, height), accurate near the poles.
 *
 * AutomaticCenter chooses Center from the input: OFF uses the Center property,
 * BOUNDING_BOX the centre of the input's bounding box, AREA_WEIGHTED_CENTROID (the default) the
 * centroid of the surface (of the points when the input has no 2D cells) — never a plain
 * average of the points, which a finely meshed region would pull towards itself.
 * PolarAxis and ReferenceDirection are always the properties.
 *
 * Seams and poles: with SeamMode SPLIT_SEAM (the default) the points of cells that straddle the
 * seam are duplicated (the copy gets u + A), and with PoleMode SPLIT_POLES (the default) each
 * cell gets its own copy of a pole point (on the polar axis, where theta is undefined) with the
 * cell's mean u, so pole triangles are not sheared. Positions never change; every point array is
 * carried to the copies. Splitting needs a vtkPolyData or vtkUnstructuredGrid input: other
 * datasets (e.g. vtkImageData) are always mapped as with NO_SPLIT. NO_SPLIT keeps the input's
 * points and cells as they are (VTK-compatible topology); pole points then have u = 0.
 *
 * Optional outputs: ComputeJacobian adds "TCoordsJacobian" (6 components du/dx du/dy du/dz
 * dv/dx dv/dy dv/dz; 0 at the poles and the centre) and ComputeObjectCoordinates adds
 * "ObjectCoordinates" (3 components: the point relative to Center along the reference,
 * PolarAxis x reference and PolarAxis) for solid textures.
 *
 * Angles are in degrees here (radians in the txk kernel). Everything is computed in double
 * precision relative to Center, so meshes far from the world origin keep their precision.
 *
 * Bad input (no points, a NaN or infinite point, an invalid frame or cover) gives one error
 * message and an empty output.
 */
#ifndef vtkTxkTextureMapToSphere_h
#define vtkTxkTextureMapToSphere_h

#include "vtkTxkSeamedTextureMapFilter.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkTextureMapToSphere : public vtkTxkSeamedTextureMapFilter
{
public:
  static vtkTxkTextureMapToSphere* New();
  vtkTypeMacro(vtkTxkTextureMapToSphere, vtkTxkSeamedTextureMapFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Centre of the sphere (default 0,0,0). Used when AutomaticCenter is OFF.
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /// Direction of phi = 0 (the "north pole"), any length > 0 (default 0,0,1).
  vtkSetVector3Macro(PolarAxis, double);
  vtkGetVector3Macro(PolarAxis, double);
  ///@}

  ///@{
  /// Direction of theta = 0; must not be parallel to PolarAxis (default 1,0,0).
  vtkSetVector3Macro(ReferenceDirection, double);
  vtkGetVector3Macro(ReferenceDirection, double);
  ///@}

  ///@{
  /// Fraction of the texture's width one full turn covers, > 0 (default 1).
  vtkSetMacro(A, double);
  vtkGetMacro(A, double);
  ///@}

  ///@{
  /// Longitude in degrees where u = 0 (default 0).
  vtkSetMacro(Theta0, double);
  vtkGetMacro(Theta0, double);
  ///@}

  ///@{
  /// Fraction of the texture's height that pole-to-pole covers, non-zero (default 1).
  vtkSetMacro(B, double);
  vtkGetMacro(B, double);
  ///@}

  ///@{
  /// Colatitude in degrees where v = 0 (default 0).
  vtkSetMacro(Phi0, double);
  vtkGetMacro(Phi0, double);
  ///@}

  enum CenterModes
  {
    OFF = 0,
    BOUNDING_BOX = 1,
    AREA_WEIGHTED_CENTROID = 2
  };

  ///@{
  /// How Center is chosen: OFF, BOUNDING_BOX or AREA_WEIGHTED_CENTROID (default).
  vtkSetClampMacro(AutomaticCenter, int, OFF, AREA_WEIGHTED_CENTROID);
  vtkGetMacro(AutomaticCenter, int);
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
  vtkTxkTextureMapToSphere();
  ~vtkTxkTextureMapToSphere() override;

  int MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output) override;
  std::vector<std::string> GetComputedPointArrayNames() const override;

  double Center[3];
  double PolarAxis[3];
  double ReferenceDirection[3];
  double A = 1.0;
  double Theta0 = 0.0;
  double B = 1.0;
  double Phi0 = 0.0;
  int AutomaticCenter = AREA_WEIGHTED_CENTROID;
  bool ComputeJacobian = false;
  bool ComputeObjectCoordinates = false;

private:
  vtkTxkTextureMapToSphere(const vtkTxkTextureMapToSphere&) = delete;
  void operator=(const vtkTxkTextureMapToSphere&) = delete;
};

#endif
