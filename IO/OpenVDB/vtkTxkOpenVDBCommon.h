// Pieces the OpenVDB reader and writer share: library start-up, and the exact conversion between an
// OpenVDB linear transform and vtkImageData's origin, spacing and direction.
#ifndef vtkTxkOpenVDBCommon_h
#define vtkTxkOpenVDBCommon_h

#include <openvdb/openvdb.h>

#include <string>

namespace txkvdb
{

// openvdb::initialize() once per process (it registers the grid and map types the file reader
// needs), and reads that ignore files' delayed-load tables (see the definition).
void EnsureInitialized();

// vtkImageData's geometry: world = Origin + Direction * (Spacing .* ijk), Direction row-major.
struct ImageGeometry
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Direction[9] = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
};

// The geometry of an OpenVDB transform; false with a reason in *why when the transform is not
// affine, or is affine with sheared or degenerate axes (those have no origin/spacing/direction).
bool GeometryFromTransform(const openvdb::math::Transform& transform, ImageGeometry* geometry,
  std::string* why);

// The OpenVDB transform of an image geometry (scale+translate when the direction is the identity,
// keeping the spacing and origin as given, affine otherwise); false with a reason when the spacing
// or direction is degenerate.
bool TransformFromGeometry(const ImageGeometry& geometry, openvdb::math::Transform::Ptr* transform,
  std::string* why);

} // namespace txkvdb

#endif
