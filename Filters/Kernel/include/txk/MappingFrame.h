// Pieces shared by the axis-based mappings (cylinder, sphere): why a frame was refused,
// and the right-handed orthonormal frame (E1, E2, Axis) that theta is measured in.
#ifndef txk_MappingFrame_h
#define txk_MappingFrame_h

#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace txk
{

// Why a cylinder or sphere frame (or its cover) was refused.
enum class FrameError
{
  None,
  NotFinite,          // a component of the origin, axis or reference is NaN or infinite
  ZeroAxis,           // the axis has zero length
  ReferenceAlongAxis, // the reference direction is zero or parallel to the axis
  BadCover,           // A <= 0, B == 0, Height <= 0, or a cover value is not finite
};

std::string Describe(FrameError error);

// Orthonormal, right-handed frame around an axis: E1 is theta = 0, E2 = Axis x E1 is
// theta = pi/2, so theta grows counter-clockwise when looking down the axis at the origin.
struct AxisFrame
{
  // Reference directions whose component perpendicular to the axis is shorter than this
  // fraction of their length count as parallel to the axis.
  static constexpr double ParallelTolerance = 1e-12;

  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Axis{ 0.0, 0.0, 1.0 };
  glm::dvec3 E1{ 1.0, 0.0, 0.0 };
  glm::dvec3 E2{ 0.0, 1.0, 0.0 };

  // Builds the frame; axis and reference may have any length (even 1e-300 or 1e300).
  static std::optional<AxisFrame> Create(const glm::dvec3& origin, const glm::dvec3& axis,
    const glm::dvec3& reference, FrameError* error = nullptr);

  // Coordinates of p in the frame: (along E1, along E2, along Axis), origin subtracted first
  // so that meshes far from the world origin keep their precision.
  glm::dvec3 Local(const glm::dvec3& p) const;

  // True when p lies on the axis line up to rounding: its distance from the axis is at most
  // OnAxisTolerance times the magnitude of the coordinates involved (|p| + |Origin|, max norm).
  // The default is a few double roundings; callers whose points went through float storage
  // raise it (see SetOnAxisTolerance of the mappings).
  static constexpr double DefaultOnAxisTolerance = 16.0 * 2.220446049250313e-16;
  double OnAxisTolerance = DefaultOnAxisTolerance;
  bool IsOnAxis(const glm::dvec3& p) const;
  bool IsOnAxisLocal(const glm::dvec3& p, const glm::dvec3& local) const;
};

// Angle wrapped into [0, 2*pi); never returns 2*pi itself.
double WrapAngle(double angle);

} // namespace txk

#endif
