#include "txk/MappingFrame.h"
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

double MaxAbs(const glm::dvec3& v)
{
  return std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
}
} // namespace

std::string Describe(FrameError error)
{
  switch (error)
  {
    case FrameError::None:
      return "no error";
    case FrameError::NotFinite:
      return "the origin, axis or reference direction has a NaN or infinite component";
    case FrameError::ZeroAxis:
      return "the axis has zero length";
    case FrameError::ReferenceAlongAxis:
      return "the reference direction is zero or parallel to the axis";
    case FrameError::BadCover:
      return "the cover is invalid (A must be > 0, B non-zero, Height > 0, all finite)";
    case FrameError::HeightTooSmall:
      return "the Height is too small: B / Height overflows double, so v would not be finite";
  }
  return "unknown error";
}

std::optional<AxisFrame> AxisFrame::Create(const glm::dvec3& origin, const glm::dvec3& axis,
  const glm::dvec3& reference, FrameError* error)
{
  auto fail = [error](FrameError why) -> std::optional<AxisFrame> {
    if (error)
    {
      *error = why;
    }
    return std::nullopt;
  };
  if (!IsFinite(origin) || !IsFinite(axis) || !IsFinite(reference))
  {
    return fail(FrameError::NotFinite);
  }
  if (!(MaxAbs(axis) > 0.0))
  {
    return fail(FrameError::ZeroAxis);
  }
  if (!(MaxAbs(reference) > 0.0))
  {
    return fail(FrameError::ReferenceAlongAxis);
  }
  AxisFrame frame;
  frame.Origin = origin;
  frame.Axis = detail::UnitVector(axis);
  const glm::dvec3 ref = detail::UnitVector(reference);
  glm::dvec3 perp = ref - glm::dot(ref, frame.Axis) * frame.Axis;
  if (!(glm::length(perp) > ParallelTolerance))
  {
    return fail(FrameError::ReferenceAlongAxis);
  }
  // A second Gram-Schmidt pass removes the rounding left by the first for nearly parallel input.
  perp = detail::UnitVector(perp);
  perp = detail::UnitVector(perp - glm::dot(perp, frame.Axis) * frame.Axis);
  frame.E1 = perp;
  frame.E2 = glm::cross(frame.Axis, frame.E1);
  if (error)
  {
    *error = FrameError::None;
  }
  return frame;
}

} // namespace txk
