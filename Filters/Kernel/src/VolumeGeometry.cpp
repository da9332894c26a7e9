#include "txk/VolumeGeometry.h"

#include <glm/matrix.hpp>

#include <cmath>
#include <limits>

namespace txk
{

VolumeTransform::VolumeTransform(const VolumeGeometry& geometry)
  : GeometryValue(geometry)
{
  glm::dmat3 m = geometry.Direction;
  for (int c = 0; c < 3; ++c)
  {
    m[c] *= geometry.Spacing[c];
  }
  this->IndexToWorldMatrix = m;
  const double det = glm::determinant(m);
  bool finite = std::isfinite(det) && det != 0.0;
  for (int c = 0; c < 3 && finite; ++c)
  {
    finite = std::isfinite(geometry.Origin[c]);
  }
  if (!finite)
  {
    this->IsValid = false;
    this->WorldToIndexMatrix = glm::dmat3(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  this->WorldToIndexMatrix = glm::inverse(m);
}

} // namespace txk
