#include "txk/VolumeFootprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace txk
{

int VolumeMipLevelCount(const glm::ivec3& dims)
{
  int side = std::max(dims.x, std::max(dims.y, dims.z));
  int levels = 1;
  while (side > 1)
  {
    side /= 2;
    ++levels;
  }
  return levels;
}

namespace
{
double ColumnLength(const VolumeTransform& transform, glm::dvec3 column)
{
  bool infinite = false;
  for (int a = 0; a < 3; ++a)
  {
    if (std::isnan(column[a]))
    {
      column[a] = 0.0;
    }
    infinite = infinite || std::isinf(column[a]);
  }
  if (infinite)
  {
    return std::numeric_limits<double>::infinity();
  }
  const glm::dvec3 v = transform.WorldVectorToIndex(column);
  const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  // An invalid transform (NaN matrix) or an overflow: no usable footprint -> level 0 for NaN.
  return std::isnan(length) ? 0.0 : length;
}
} // namespace

double VolumeFootprintWidth(const VolumeTransform& transform, const glm::dmat3& worldJacobian)
{
  double d = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    d = std::max(d, ColumnLength(transform, worldJacobian[c]));
  }
  return d;
}

double VolumeFootprintWidth(const VolumeTransform& transform, double worldSpacing)
{
  if (std::isnan(worldSpacing))
  {
    return 0.0;
  }
  const double s = std::fabs(worldSpacing);
  return VolumeFootprintWidth(transform, glm::dmat3(s));
}

double VolumeLevelOfDetail(double widthVoxels, int levelCount, double bias)
{
  const double top = std::max(0, levelCount - 1);
  if (std::isnan(widthVoxels) || widthVoxels <= 0.0)
  {
    widthVoxels = 0.0;
  }
  if (std::isnan(bias))
  {
    bias = 0.0;
  }
  const double lod = std::log2(widthVoxels) + bias; // log2(0) = -inf, log2(inf) = inf
  if (std::isnan(lod)) // -inf + inf bias
  {
    return 0.0;
  }
  return std::clamp(lod, 0.0, top);
}

} // namespace txk
