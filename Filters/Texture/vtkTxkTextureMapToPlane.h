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
 * Optional outputs: ComputeJacobian adds "TCoordsJacobian" (6 components du/dx du/dy du/dz
 * dv/dx dv/dy dv/dz, constant for a plane) and ComputeObjectCoordinates adds
 * "ObjectCoordinates" (3 components: the point relative to the plane's origin in the orthonormal
 * frame along AxisI, normal x AxisI and the normal i x j, in world units) for solid textures.
 * Both refer to the plane the update used (see PlaneMode); the Jacobian includes SRange/TRange.
 *
 * PlaneMode chooses where the plane comes from: EXPLICIT (default) uses Origin,
 * AxisI and AxisJ; LEAST_SQUARES fits the plane through the input's area-weighted
 * moments (point-weighted without 2D cells), with i and j along the two principal
 * axes of largest extent and scaled so the projection of all points spans exactly
 * [0,1]²; BOUNDING_BOX takes the two largest extents of the axis-aligned bounding
 * box, with O at its minimum corner and i, j the box's edges (in the cyclic order
 * x→y→z, so i×j points along the dropped axis). The frame used is reported by
 * GetComputedOrigin/AxisI/AxisJ after an update.
 *
 * SRange and TRange (default 0 1 each) then rescale the plane coordinates:
 * u = (s − s0)/(s1 − s0), v = (t − t0)/(t1 − t0).
 *
 * Bad input (no points, a NaN or infinite point, a degenerate frame, an automatic
 * plane that does not exist, an empty or non-finite range) gives one error message
 * and an empty output.
 */
#ifndef vtkTxkTextureMapToPlane_h
#define vtkTxkTextureMapToPlane_h

#include "vtkTxkTextureMapFilter.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkTextureMapToPlane : public vtkTxkTextureMapFilter
{
public:
  static vtkTxkTextureMapToPlane* New();
  vtkTypeMacro(vtkTxkTextureMapToPlane, vtkTxkTextureMapFilter);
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

  enum PlaneModes
  {
    EXPLICIT = 0,      // Origin, AxisI, AxisJ as given
    LEAST_SQUARES = 1, // the least-squares plane of the input, its projection spanning [0,1]²
    BOUNDING_BOX = 2   // the dominant plane of the axis-aligned bounding box
  };

  ///@{
  /// Where the plane comes from (default EXPLICIT). Origin, AxisI and AxisJ are used only by EXPLICIT.
  vtkSetClampMacro(PlaneMode, int, EXPLICIT, BOUNDING_BOX);
  vtkGetMacro(PlaneMode, int);
  void SetPlaneModeToExplicit() { this->SetPlaneMode(EXPLICIT); }
  void SetPlaneModeToLeastSquares() { this->SetPlaneMode(LEAST_SQUARES); }
  void SetPlaneModeToBoundingBox() { this->SetPlaneMode(BOUNDING_BOX); }
  ///@}

  ///@{
  /// The plane coordinate s that becomes u = 0 and u = 1 (default 0 1): u = (s − s0)/(s1 − s0).
  /// The two values must be finite and different.
  vtkSetVector2Macro(SRange, double);
  vtkGetVector2Macro(SRange, double);
  ///@}

  ///@{
  /// The plane coordinate t that becomes v = 0 and v = 1 (default 0 1): v = (t − t0)/(t1 − t0).
  vtkSetVector2Macro(TRange, double);
  vtkGetVector2Macro(TRange, double);
  ///@}

  ///@{
  /// The plane frame (O, i, j) the last update used, before SRange and TRange: the explicit one,
  /// or the one PlaneMode fitted. Zero before the first successful update.
  vtkGetVector3Macro(ComputedOrigin, double);
  vtkGetVector3Macro(ComputedAxisI, double);
  vtkGetVector3Macro(ComputedAxisJ, double);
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
  vtkTxkTextureMapToPlane();
  ~vtkTxkTextureMapToPlane() override;

  int MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output) override;
  std::vector<std::string> GetComputedPointArrayNames() const override;

  double Origin[3];
  double AxisI[3];
  double AxisJ[3];
  bool ComputeJacobian = false;
  bool ComputeObjectCoordinates = false;
  int PlaneMode = EXPLICIT;
  double SRange[2] = { 0.0, 1.0 };
  double TRange[2] = { 0.0, 1.0 };
  double ComputedOrigin[3] = { 0.0, 0.0, 0.0 };
  double ComputedAxisI[3] = { 0.0, 0.0, 0.0 };
  double ComputedAxisJ[3] = { 0.0, 0.0, 0.0 };

private:
  // The plane frame for PlaneMode; false after reporting the one error when none exists.
  bool ChoosePlane(vtkDataSet* input, double origin[3], double axisI[3], double axisJ[3]);

  vtkTxkTextureMapToPlane(const vtkTxkTextureMapToPlane&) = delete;
  void operator=(const vtkTxkTextureMapToPlane&) = delete;
};

#endif
