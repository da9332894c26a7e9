// Automatic frames for the texture mappings: the principal axes, extents and bounds of a dataset.
// Private to Texkit::FiltersTexture (not wrapped); the moments come from the kernel's txk/FrameFit.h.
#ifndef vtkTxkAutomaticFrame_h
#define vtkTxkAutomaticFrame_h

#include "vtkTxkRankReduction.h"

#include "vtkSmartPointer.h"

class vtkDataSet;
class vtkInformation;
class vtkPoints;

namespace vtkTxk
{

// Where a frame is computed: over this process's data only, or over the pieces of every rank of
// a distributed run (see vtkTxkRankReduction.h), with the whole extent of structured pieces so
// that the points two neighbouring pieces share count once.
struct FrameScope
{
  RankReduction Ranks;
  bool HasWholeExtent = false;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };

  // From a filter's input and output information during RequestData (either may be null).
  static FrameScope ForRequest(vtkInformation* inputInfo, vtkInformation* outputInfo);
};

struct AutomaticFrame
{
  // The frame's centre (see CenterRule).
  double Center[3] = { 0.0, 0.0, 0.0 };
  // Rows: unit principal axes, right-handed, ordered by Extent, largest first (axes whose extents
  // agree to 1e-9 keep the order of their variances). Axes the data leave undetermined (a line, a
  // single point) are completed from the world axes.
  double Axes[3][3] = { { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, { 0.0, 0.0, 1.0 } };
  // Size of all the points' projections along each axis: max - min of dot(p - Center, Axes[k]).
  double Extent[3] = { 0.0, 0.0, 0.0 };
  // Centre and bounds (xmin, xmax, ymin, ymax, zmin, zmax) of the world-axis-aligned box of all points.
  double BoundsCenter[3] = { 0.0, 0.0, 0.0 };
  double Bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  // True when the points span a plane or more, so that Axes come from the data; false for no
  // points, coincident or colinear points, or non-finite coordinates.
  bool Valid = false;

  // The range behind Extent: AxisRange[k] = { min, max } of dot(p - Center, Axes[k]).
  double AxisRange[3][2] = { { 0.0, 0.0 }, { 0.0, 0.0 }, { 0.0, 0.0 } };
  // Weighted variance along each axis (area- or point-weighted, as the moments were), in the
  // input's squared units times 4^ScaleExponent.
  double Variance[3] = { 0.0, 0.0, 0.0 };
  // An input whose size lies outside 2^-128 to 2^128 is measured scaled by 2^ScaleExponent
  // (exact: a power of two), as its moments, which grow with the size's fourth power, would
  // overflow or vanish. Center, AxisRange, Extent and the bounds are in the input's units
  // again; Variance stays scaled (in the input's units it could overflow; what it is used for,
  // comparing the axes, does not depend on the scale). 0 for every other input.
  int ScaleExponent = 0;
  // How many axes the data determine (0 to 3).
  int Rank = 0;
  // True when the moments were area-weighted over 2D cells, false when point-weighted.
  bool AreaWeighted = false;
};

enum class CenterRule
{
  BoundingBox,         // centre of the box spanned by the points along Axes (the oriented box)
  AreaWeightedCentroid // the centroid of the moments (area-weighted when the dataset has 2D cells)
};

// Area-weighted moments over the dataset's 2D cells when it has any (polygons fan-triangulated with
// signed areas, pixels, triangle strips, higher-order cells through their triangulation),
// point-weighted over all points otherwise, or when every 2D cell has zero area. Extents and bounds
// always cover all points. Threads accumulate with vtkSMPTools and reduce with +=.
// Ghost cells (vtkDataSetAttributes::DUPLICATECELL) add no area; ghost points (DUPLICATEPOINT) and,
// for structured pieces with a known whole extent, the points on a piece's upper faces that the
// next piece also has add no weight to point-weighted moments, so a distributed dataset counts
// everything once. Unstructured pieces without ghost points that share points unmarked count each
// point global id (vtkPointData::GetGlobalIds) once, on the lowest rank that has it (every rank
// then holds all ranks' ids for the call: 8 bytes per point of the whole dataset); without global
// ids either, a point that n pieces share weighs n times (add a Ghost Cells Generator or Global
// Point And Cell Ids filter upstream).
// In a distributed scope the moments, bounds and axis ranges of all ranks are reduced (moments as
// saved accumulator states merged in rank order), so every rank returns the same frame; the call
// is then collective, and ranks with an empty piece must make it too.
AutomaticFrame ComputeAutomaticFrame(
  vtkDataSet* input, CenterRule rule, const FrameScope& scope = FrameScope());

// The power of two that brings the largest half side of the bounds (xmin, xmax, ..., zmax) into
// [1, 2), or 0 when it lies within 2^-128 to 2^128 already, or the bounds are a point: past
// that, products of two or four coordinates (areas, moments, unnormalized normals) overflow or
// vanish.
int NormalizingExponent(const double bounds[6]);

// The points times 2^exponent (exact), as doubles.
vtkSmartPointer<vtkPoints> ScaledPoints(vtkPoints* points, int exponent);

} // namespace vtkTxk

#endif
