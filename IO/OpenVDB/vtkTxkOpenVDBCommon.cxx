#include "vtkTxkOpenVDBCommon.h"

#include <openvdb/io/DelayedLoadMetadata.h>

#include <cmath>
#include <exception>
#include <mutex>
#include <string>

namespace txkvdb
{

void EnsureInitialized()
{
  static std::once_flag once;
  std::call_once(once, []() {
    openvdb::initialize();
    // A file's delayed-load table (each leaf's flags and compressed size, to skip leaves without
    // reading them) is not trusted: OpenVDB 10 asserts, aborting the process, when a corrupt table
    // is shorter than the tree's leaves. Unregistered, the table is skipped and every leaf's flags
    // and size come from the stream, where bad values throw. Files written keep their table.
    openvdb::io::DelayedLoadMetadata::unregisterType();
  });
}

bool GeometryFromTransform(
  const openvdb::math::Transform& transform, ImageGeometry* geometry, std::string* why)
{
  if (!transform.isLinear())
  {
    *why = "its transform (" + transform.mapType() +
      ") is not affine; only linear transforms map to an image's origin, spacing and direction";
    return false;
  }
  // OpenVDB applies matrices to row vectors: world = [i j k 1] * M, so row a of M is the world step
  // of one index along axis a and row 3 is the world position of index (0,0,0).
  openvdb::math::Mat4d m;
  try
  {
    m = transform.baseMap()->getAffineMap()->getMat4();
  }
  catch (const std::exception& e) // a nearly singular map (a corrupt file's voxel size, say)
  {
    *why = std::string("its transform has no usable affine form (") + e.what() + ")";
    return false;
  }
  double axes[3][3];
  for (int a = 0; a < 3; ++a)
  {
    double length = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      axes[a][c] = m(a, c);
      length += m(a, c) * m(a, c);
    }
    length = std::sqrt(length);
    if (!(length > 0.0) || !std::isfinite(length))
    {
      *why = "its transform has a zero or non-finite voxel size along index axis " + std::to_string(a);
      return false;
    }
    geometry->Spacing[a] = length;
    for (int c = 0; c < 3; ++c)
    {
      axes[a][c] /= length;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3;
    const double dot = axes[a][0] * axes[b][0] + axes[a][1] * axes[b][1] + axes[a][2] * axes[b][2];
    if (std::abs(dot) > 1e-9)
    {
      *why = "its transform shears the index axes (axes " + std::to_string(a) + " and " +
        std::to_string(b) + " are not perpendicular), which an image's direction cannot represent";
      return false;
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    geometry->Origin[r] = m(3, r);
    for (int a = 0; a < 3; ++a)
    {
      geometry->Direction[3 * r + a] = axes[a][r]; // VTK's direction holds the axes as columns
    }
  }
  return true;
}

bool TransformFromGeometry(
  const ImageGeometry& geometry, openvdb::math::Transform::Ptr* transform, std::string* why)
{
  bool identity = true;
  for (int r = 0; r < 3; ++r)
  {
    if (!(geometry.Spacing[r] > 0.0) || !std::isfinite(geometry.Spacing[r]))
    {
      *why = "its spacing along axis " + std::to_string(r) + " is not a positive finite number";
      return false;
    }
    if (!std::isfinite(geometry.Origin[r]))
    {
      *why = "its origin is not finite";
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      identity = identity && geometry.Direction[3 * r + a] == (r == a ? 1.0 : 0.0);
    }
  }
  openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
  for (int a = 0; a < 3; ++a)
  {
    for (int c = 0; c < 3; ++c)
    {
      m(a, c) = geometry.Direction[3 * c + a] * geometry.Spacing[a];
    }
    m(3, a) = geometry.Origin[a];
  }
  if (!(std::abs(m.getMat3().det()) > 0.0) || !std::isfinite(m.getMat3().det()))
  {
    *why = "its direction matrix is singular or not finite";
    return false;
  }
  // OpenVDB refuses maps whose voxel volume is under about 3e-15 (an isotropic spacing under
  // 1.4e-5: a 10 micron voxel in metres), as nearly singular.
  try
  {
    if (identity)
    {
      // Scaled, then translated: each step stores its values as given. A map handed to
      // Transform's constructor is simplified through its affine matrix instead, which takes the
      // scale as (origin + spacing) − origin and so rounds it at the origin's magnitude.
      *transform = openvdb::math::Transform::createLinearTransform(1.0);
      (*transform)->postScale(openvdb::math::Vec3d(
        geometry.Spacing[0], geometry.Spacing[1], geometry.Spacing[2]));
      (*transform)->postTranslate(
        openvdb::math::Vec3d(geometry.Origin[0], geometry.Origin[1], geometry.Origin[2]));
    }
    else
    {
      *transform = openvdb::math::Transform::createLinearTransform(m);
    }
  }
  catch (const std::exception& e)
  {
    *why = std::string("OpenVDB cannot make a transform of its spacing and direction (") +
      e.what() + "); voxels this small need larger units, e.g. millimetres for metres";
    return false;
  }
  return true;
}

} // namespace txkvdb
