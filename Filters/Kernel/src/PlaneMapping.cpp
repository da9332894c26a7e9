#include "txk/PlaneMapping.h"

#include <glm/geometric.hpp>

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
  const double lengthI = glm::length(axisI);
  const double lengthJ = glm::length(axisJ);
  if (!(lengthI > 0.0) || !(lengthJ > 0.0) || !std::isfinite(lengthI * lengthJ))
  {
    return fail(PlaneFrameError::ZeroAxis);
  }
  const glm::dvec3 n = glm::cross(axisI, axisJ);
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
  // Dual basis: (j×n)·i = (n×i)·j = |n|², and (j×n)·j = (n×i)·i = (j×n)·n = 0.
  m.GradS = glm::cross(axisJ, n) / nn;
  m.GradT = glm::cross(n, axisI) / nn;
  if (error)
  {
    *error = PlaneFrameError::None;
  }
  return m;
}

glm::dvec3 PlaneMapping::Normal() const
{
  return glm::normalize(glm::cross(this->AxisI, this->AxisJ));
}

} // namespace txk
