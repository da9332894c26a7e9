/**
 * @class   vtkTxkTwoStageTextureMap
 * @brief   two-stage texture mapping (Bier & Sloan 1986) through an intermediate surface
 *
 * Stage one puts the texture on a simple intermediate surface with its canonical mapping;
 * stage two carries every object point to a point of that surface and gives it that point's
 * (u, v).
 *
 * IntermediateSurface, all placed by Center, Axis, ReferenceDirection and the sizes; with the unit
 * frame X = ReferenceDirection made perpendicular to Axis, Y = Axis x X, Z = Axis:
 *   PLANE    the plane through Center with normal Axis; the rectangle Center ± Size[0]/2 X
 *            ± Size[1]/2 Y holds the texture once (u along X, v along Y, (0,0) at its corner).
 *   CYLINDER radius Radius about the axis line through Center; u = theta/2pi from X
 *            (right-handed about Axis), v = 0 at Center - Height/2 Axis, 1 at Center + Height/2 Axis.
 *            The cylinder is open and unbounded along its axis.
 *   SPHERE   radius Radius about Center, polar axis Axis: u = theta/2pi, v = phi/pi.
 *   BOX      centred at Center, edges Size along X, Y, Z; the six faces share [0,1]² as a 3x2
 *            atlas (bottom row +X +Y +Z, top row -X -Y -Z, each face seen from outside, +Z up on
 *            the side faces; see txk/BoxMapping.h).
 *
 * Projection, how a point p with object normal n reaches the intermediate surface:
 *   OBJECT_NORMAL       the line through p along n (the nearer hit of both directions);
 *   INTERMEDIATE_NORMAL the surface point whose own normal passes through p (the orthogonal,
 *                       radial or central projection; for the box the nearest face point);
 *   CENTROID_RAY        the ray from the object's centroid through p (for a closed surface around
 *                       the centroid, its exit point);
 *   REFLECTED_RAY       the view ray from ViewPoint to p reflected about n and cast from p (an
 *                       environment map).
 * A ray that misses (or cannot be cast: zero normal, p at the centroid or the view point) falls
 * back to INTERMEDIATE_NORMAL and the point is flagged 1 in the unsigned-char point array
 * "TwoStageMiss" (0 elsewhere), so coordinates are never NaN.
 *
 * Normals: OBJECT_NORMAL and REFLECTED_RAY use the input's point normals; a vtkPolyData without
 * them gets them from vtkPolyDataNormals (no splitting, so the points stay the same) and they are
 * passed to the output. Other datasets without normals are refused. When the request is one
 * piece of several (pvbatch with MPI), these two projections ask the input for one ghost level
 * more, so that normals computed at a piece boundary see the cells of both pieces, as in a serial
 * run; the ghost cells are removed again from a vtkPolyData or vtkUnstructuredGrid output asked
 * for none.
 *
 * AutomaticPlacement (default on) fits the intermediate surface around the input instead of
 * Center/Axis/ReferenceDirection/Radius/Height/Size: the frame's axes are the input's principal
 * axes; a cylinder or sphere takes as Axis the one whose extent stands apart (the long axis of a
 * tall object), its centre from CentroidMode and the radius reaching the farthest point (plus
 * 1e-9 of it, so rounding leaves no point outside); a box
 * encloses the input's extents along the principal axes (X the largest, Z the smallest); a plane
 * is normal to the smallest extent and spans the other two. CentroidMode (BOUNDING_BOX centre or
 * AREA_WEIGHTED_CENTROID, the default) also gives the centroid of CENTROID_RAY.
 *
 * Seams: for CYLINDER and SPHERE, SeamMode SPLIT_SEAM (default) duplicates the points of cells
 * straddling u = 0/1 and PoleMode SPLIT_POLES gives each cell its own copy of a point whose hit
 * has no theta, as vtkTxkTextureMapToCylinder and vtkTxkTextureMapToSphere do (vtkPolyData and
 * vtkUnstructuredGrid only): a point projected to a sphere pole, or a point on the cylinder's
 * axis that reaches the cylinder by its closest point (INTERMEDIATE_NORMAL, or a ray that
 * missed), which has no direction about the axis. A ray that hits the cylinder gives a point
 * on the axis a theta: it is not split.
 * For BOX, SPLIT_SEAM keeps every cell inside one tile of the atlas: a cell whose points project
 * onto different faces is given the face of the mean of its projected points, and each of its
 * points from another face is replaced by a copy (same position, every point array copied; shared
 * by all neighbouring cells given the same face, so the mesh stays connected within each tile)
 * whose (u, v) are the point's coordinates in that face's chart, past the tile's edge by no more
 * than the part of the cell that lies over it:
 *   INTERMEDIATE_NORMAL (and points whose ray missed) extend the face's planar parameterization
 *     over its whole plane: the copy gets the orthogonal projection of the object point onto it;
 *   the ray projections unfold the box: the projected point on the neighbouring face is turned
 *     about the shared edge into the face's plane (on the opposite face, which shares no edge, it
 *     is projected orthogonally).
 * A cube mesh whose corners lie on the box's edges thus gets each face of the cube on its own
 * tile. Polydata triangle strips are then output as triangles (polygons, with their strip's cell
 * data); vertices, lines and 0D/1D cells are never split. NO_SPLIT keeps one (u, v) per point.
 *
 * Bad input (no points, a NaN or infinite point or normal, an invalid frame or size, missing
 * normals on a non-polydata input) gives one error message and an empty output.
 */
#ifndef vtkTxkTwoStageTextureMap_h
#define vtkTxkTwoStageTextureMap_h

#include "vtkTxkSeamedTextureMapFilter.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkTwoStageTextureMap : public vtkTxkSeamedTextureMapFilter
{
public:
  static vtkTxkTwoStageTextureMap* New();
  vtkTypeMacro(vtkTxkTwoStageTextureMap, vtkTxkSeamedTextureMapFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum IntermediateSurfaces
  {
    PLANE = 0,
    CYLINDER = 1,
    SPHERE = 2,
    BOX = 3
  };

  ///@{
  /// The intermediate surface (default CYLINDER).
  vtkSetClampMacro(IntermediateSurface, int, PLANE, BOX);
  vtkGetMacro(IntermediateSurface, int);
  void SetIntermediateSurfaceToPlane() { this->SetIntermediateSurface(PLANE); }
  void SetIntermediateSurfaceToCylinder() { this->SetIntermediateSurface(CYLINDER); }
  void SetIntermediateSurfaceToSphere() { this->SetIntermediateSurface(SPHERE); }
  void SetIntermediateSurfaceToBox() { this->SetIntermediateSurface(BOX); }
  ///@}

  enum Projections
  {
    OBJECT_NORMAL = 0,
    INTERMEDIATE_NORMAL = 1,
    CENTROID_RAY = 2,
    REFLECTED_RAY = 3
  };

  ///@{
  /// How object points reach the intermediate surface (default INTERMEDIATE_NORMAL).
  vtkSetClampMacro(Projection, int, OBJECT_NORMAL, REFLECTED_RAY);
  vtkGetMacro(Projection, int);
  ///@}

  ///@{
  /// Centre of the intermediate surface (default 0,0,0). Ignored with AutomaticPlacement.
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /// Cylinder axis, sphere polar axis, plane normal, box Z (default 0,0,1). Ignored with
  /// AutomaticPlacement.
  vtkSetVector3Macro(Axis, double);
  vtkGetVector3Macro(Axis, double);
  ///@}

  ///@{
  /// Direction of theta = 0, of the plane's u and the box's X; its part perpendicular to Axis is
  /// used (default 1,0,0). Ignored with AutomaticPlacement.
  vtkSetVector3Macro(ReferenceDirection, double);
  vtkGetVector3Macro(ReferenceDirection, double);
  ///@}

  ///@{
  /// Radius of the cylinder or sphere, > 0 (default 1). Ignored with AutomaticPlacement.
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// Length along the cylinder's axis that v = 0..1 spans, > 0 (default 1). Ignored with
  /// AutomaticPlacement.
  vtkSetMacro(Height, double);
  vtkGetMacro(Height, double);
  ///@}

  ///@{
  /// Box edge lengths along X, Y, Z; the plane uses Size[0] x Size[1] (default 1,1,1; > 0).
  /// Ignored with AutomaticPlacement.
  vtkSetVector3Macro(Size, double);
  vtkGetVector3Macro(Size, double);
  ///@}

  ///@{
  /// Fit the intermediate surface around the input (default on).
  vtkSetMacro(AutomaticPlacement, bool);
  vtkGetMacro(AutomaticPlacement, bool);
  vtkBooleanMacro(AutomaticPlacement, bool);
  ///@}

  enum CentroidModes
  {
    BOUNDING_BOX = 0,
    AREA_WEIGHTED_CENTROID = 1
  };

  ///@{
  /// The object's centre: of its bounding box or its area-weighted centroid (default).
  vtkSetClampMacro(CentroidMode, int, BOUNDING_BOX, AREA_WEIGHTED_CENTROID);
  vtkGetMacro(CentroidMode, int);
  ///@}

  ///@{
  /// The eye for REFLECTED_RAY (default 0,0,10).
  vtkSetVector3Macro(ViewPoint, double);
  vtkGetVector3Macro(ViewPoint, double);
  ///@}

protected:
  vtkTxkTwoStageTextureMap();
  ~vtkTxkTwoStageTextureMap() override;

  int MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int IntermediateSurface = CYLINDER;
  int Projection = INTERMEDIATE_NORMAL;
  double Center[3];
  double Axis[3];
  double ReferenceDirection[3];
  double Radius = 1.0;
  double Height = 1.0;
  double Size[3];
  bool AutomaticPlacement = true;
  int CentroidMode = AREA_WEIGHTED_CENTROID;
  double ViewPoint[3];

private:
  vtkTxkTwoStageTextureMap(const vtkTxkTwoStageTextureMap&) = delete;
  void operator=(const vtkTxkTwoStageTextureMap&) = delete;
};

#endif
