#include "txk/PlaneMapping.h"

#include "PowerOfTwo.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace txk
{

namespace
{
bool IsFinite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

std::string Describe(PlaneFrameError error)
{
  switch (error)
  {
    case PlaneFrameError::None:
      return "no error";
    case PlaneFrameError::NotFinite:
      return "the origin or an axis has a NaN or infinite component";
    case PlaneFrameError::ZeroAxis:
      return "an axis has zero length";
    case PlaneFrameError::ColinearAxes:
      return "the two axes are colinear and span no plane";
  }
  return "unknown error";
}

std::optional<PlaneMapping> PlaneMapping::Create(const glm::dvec3& origin, const glm::dvec3& axisI,
  const glm::dvec3& axisJ, PlaneFrameError* error)
{
  auto fail = [error](PlaneFrameError why) -> std::optional<PlaneMapping> {
    if (error)
    {
      *error = why;
    }
    return std::nullopt;
  };
  if (!IsFinite(origin) || !IsFinite(axisI) || !IsFinite(axisJ))
  {
    return fail(PlaneFrameError::NotFinite);
  }
  // Each axis is scaled by a power of two to about unit length first (exact, and the same bits
  // as without it wherever nothing overflows), so that the squares and the cross product's
  // square below neither overflow nor vanish for axes of 1e-300 or 1e300.
  const int exponentI = detail::UnitExponent(axisI), exponentJ = detail::UnitExponent(axisJ);
  const glm::dvec3 i = detail::ScaledByPowerOfTwo(axisI, exponentI);
  const glm::dvec3 j = detail::ScaledByPowerOfTwo(axisJ, exponentJ);
  const double lengthI = glm::length(i);
  const double lengthJ = glm::length(j);
  if (!(lengthI > 0.0) || !(lengthJ > 0.0))
  {
    return fail(PlaneFrameError::ZeroAxis);
  }
  const glm::dvec3 n = glm::cross(i, j);
  const double nn = glm::dot(n, n);
  // Compare |i×j| = |i||j|sin(angle) with |i||j| so the test does not depend on axis length.
  if (!(std::sqrt(nn) > ColinearTolerance * lengthI * lengthJ))
  {
    return fail(PlaneFrameError::ColinearAxes);
  }
  PlaneMapping m;
  m.Origin = origin;
  m.AxisI = axisI;
  m.AxisJ = axisJ;
  // Dual basis: (j×n)·i = (n×i)·j = |n|², and (j×n)·j = (n×i)·i = (j×n)·n = 0. The dual of
  // 2^e i is 2^-e times the dual of i.
  m.GradS = detail::ScaledByPowerOfTwo(glm::cross(j, n) / nn, exponentI);
  m.GradT = detail::ScaledByPowerOfTwo(glm::cross(n, i) / nn, exponentJ);
  m.UnitNormal = glm::normalize(n);
  if (error)
  {
    *error = PlaneFrameError::None;
  }
  return m;
}

} // namespace txk
