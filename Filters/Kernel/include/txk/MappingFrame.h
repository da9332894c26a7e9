// Pieces shared by the axis-based mappings (cylinder, sphere): why a frame was refused,
// and the right-handed orthonormal frame (E1, E2, Axis) that theta is measured in.
#ifndef txk_MappingFrame_h
#define txk_MappingFrame_h

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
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
  HeightTooSmall,     // B / Height overflows (a cylinder's v would be infinite or NaN everywhere)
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
  // Inline (like IsOnAxisLocal): the mappings call them once per point.
  glm::dvec3 Local(const glm::dvec3& p) const
  {
    const glm::dvec3 d = p - this->Origin;
    return { glm::dot(d, this->E1), glm::dot(d, this->E2), glm::dot(d, this->Axis) };
  }

  // True when p lies on the axis line up to rounding: its distance from the axis is at most
  // OnAxisTolerance times the magnitude of the coordinates involved (|p| + |Origin|, max norm).
  // The default is a few double roundings; callers whose points went through float storage
  // raise it (see SetOnAxisTolerance of the mappings).
  static constexpr double DefaultOnAxisTolerance = 16.0 * 2.220446049250313e-16;
  double OnAxisTolerance = DefaultOnAxisTolerance;
  // With OnAxisRelativeToOffset the limit is OnAxisTolerance times |p - Origin| (max norm)
  // instead: the rounding of the offset alone, a thin cone about the axis. For meshes too small
  // for the precision of their coordinates (a float mesh a few metres across at UTM coordinates
  // of 1e6), where the default puts nearly every point on the axis.
  bool OnAxisRelativeToOffset = false;
  bool IsOnAxis(const glm::dvec3& p) const { return this->IsOnAxisLocal(p, this->Local(p)); }
  // The same test for local = Local(p), when the caller has it already.
  bool IsOnAxisLocal(const glm::dvec3& p, const glm::dvec3& local) const
  {
    // p - Origin carries an absolute rounding error proportional to |p| + |Origin|, so
    // "on the axis" can only be decided up to that size.
    const double scale = this->OnAxisRelativeToOffset
      ? std::max({ std::abs(local.x), std::abs(local.y), std::abs(local.z) })
      : std::max({ std::abs(p.x), std::abs(p.y), std::abs(p.z) }) +
        std::max({ std::abs(this->Origin.x), std::abs(this->Origin.y), std::abs(this->Origin.z) });
    const double limit = this->OnAxisTolerance * scale;
    // hypot(x, y) >= max(|x|, |y|): nearly every point is decided by these two comparisons, and
    // the few left (and NaN) get the exact test, so the answer is the one hypot alone gives.
    if (std::abs(local.x) > limit || std::abs(local.y) > limit)
    {
      return false;
    }
    return std::hypot(local.x, local.y) <= limit;
  }
};

// Everything a cylinder or sphere mapping gives at one point, from one evaluation (see their
// Evaluate): the frame coordinates are computed once for all of it.
struct AxisMappedPoint
{
  glm::dvec2 UV{ 0.0 };
  glm::dvec3 GradU{ 0.0 }, GradV{ 0.0 }; // Jacobian rows; only written when asked for
  glm::dvec3 Local{ 0.0 };               // AxisFrame::Local(p)
  bool OnAxis = false;                   // theta is undefined at p (IsOnAxis / IsAtPole)
};

namespace detail
{
constexpr double TwoPi = 6.283185307179586476925286766559;
constexpr double Pi = 3.1415926535897932384626433832795;

// sqrt(x^2 + y^2) without overflow or underflow. The plain formula where the squares are safe
// (it is several times cheaper than std::hypot and within an ulp of it), std::hypot elsewhere.
inline double Hypot(double x, double y)
{
  const double largest = std::max(std::abs(x), std::abs(y));
  if (largest > 0x1p-450 && largest < 0x1p450)
  {
    return std::sqrt(x * x + y * y);
  }
  return std::hypot(x, y);
}
} // namespace detail

// Angle wrapped into [0, 2*pi); never returns 2*pi itself.
inline double WrapAngle(double angle)
{
  // Within one turn std::fmod returns its argument exactly, so these shortcuts give its result.
  if (angle >= 0.0 && angle < detail::TwoPi)
  {
    return angle;
  }
  double wrapped = angle > -detail::TwoPi && angle < 0.0 ? angle : std::fmod(angle, detail::TwoPi);
  if (wrapped < 0.0)
  {
    wrapped += detail::TwoPi;
  }
  // -tiny + 2pi rounds to 2pi: that is the start of the next turn.
  return wrapped < detail::TwoPi ? wrapped : 0.0;
}

} // namespace txk

#endif
