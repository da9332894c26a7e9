// The lecture's cylinder parameterization (x,y,z) = (r cos(theta), r sin(theta), z) with
// (u,v) = (theta/2pi, z/h), and its partial cover (u,v) = (A(theta-theta0)/2pi, B(z-z0)/h),
// inverted: a point maps to the (u,v) of its angle about and height along the axis.
#ifndef txk_CylinderMapping_h
#define txk_CylinderMapping_h

#include "txk/FastMath.h"
#include "txk/MappingFrame.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace txk
{

struct CylinderFrame
{
  glm::dvec3 Base{ 0, 0, 0 };      // point on the axis where z = 0
  glm::dvec3 Axis{ 0, 0, 1 };      // direction of the axis (any length > 0)
  glm::dvec3 Reference{ 1, 0, 0 }; // direction of theta = 0 (its part perpendicular to Axis)
};

// u = A*(theta - Theta0)/(2*pi) with (theta - Theta0) wrapped into [0, 2*pi);
// v = B*(z - Z0)/Height. Angles in radians. Requires A > 0, B != 0, Height > 0, B/Height finite.
struct CylinderCover
{
  double A = 1, Theta0 = 0, B = 1, Z0 = 0, Height = 1;
};

class CylinderMapping
{
public:
  // Returns the mapping, or nothing with the reason in *error.
  static std::optional<CylinderMapping> Create(
    const CylinderFrame& frame, const CylinderCover& cover, FrameError* error = nullptr);

  // (u, v) of point p. u is in [0, A). On the axis theta is undefined: u is then 0
  // (theta taken as Theta0), v is still exact.
  glm::dvec2 Map(const glm::dvec3& p) const
  {
    AxisMappedPoint result;
    this->Evaluate(p, false, result);
    return result.UV;
  }

  // Same, and the analytic Jacobian rows du/dp and dv/dp (either pointer may be null).
  // On the axis du/dp is returned as 0 (it is unbounded there).
  glm::dvec2 Map(const glm::dvec3& p, glm::dvec3* gradU, glm::dvec3* gradV) const;

  // Map (with both Jacobian rows when withGradients), Local and IsOnAxis of p in one go: what a
  // filter needs per point, with the frame coordinates computed once. Same values as the
  // separate calls. Inline: it is the per-point hot path.
  void Evaluate(const glm::dvec3& p, bool withGradients, AxisMappedPoint& out) const;

  // True when theta is undefined at p (see AxisFrame::IsOnAxis).
  bool IsOnAxis(const glm::dvec3& p) const { return this->Frame.IsOnAxis(p); }

  // Relative tolerance of the IsOnAxis test (and of the matching special case in Map), see
  // AxisFrame::IsOnAxis. Raise it to about 16 * FLT_EPSILON for points stored as float.
  void SetOnAxisTolerance(double relative) { this->Frame.OnAxisTolerance = relative; }
  double GetOnAxisTolerance() const { return this->Frame.OnAxisTolerance; }
  // The tolerance relative to the offset from the origin, see AxisFrame::OnAxisRelativeToOffset.
  void SetOnAxisRelativeToOffset(bool relative) { this->Frame.OnAxisRelativeToOffset = relative; }

  // u advance over one full turn (= A).
  double UPeriod() const { return this->Cover.A; }

  glm::dvec3 UnitAxis() const { return this->Frame.Axis; }
  glm::dvec3 Base() const { return this->Frame.Origin; }
  // Unit direction of theta = 0, perpendicular to the axis.
  glm::dvec3 UnitReference() const { return this->Frame.E1; }

  // p relative to the frame: (along the reference, along Axis x reference, along the axis).
  glm::dvec3 Local(const glm::dvec3& p) const { return this->Frame.Local(p); }

  const CylinderCover& GetCover() const { return this->Cover; }

private:
  CylinderMapping() = default;

  AxisFrame Frame;
  CylinderCover Cover;
  double VScale = 1.0; // B / Height
};

inline glm::dvec2 CylinderMapping::Map(
  const glm::dvec3& p, glm::dvec3* gradU, glm::dvec3* gradV) const
{
  AxisMappedPoint result;
  this->Evaluate(p, gradU || gradV, result);
  if (gradU)
  {
    *gradU = result.GradU;
  }
  if (gradV)
  {
    *gradV = result.GradV;
  }
  return result.UV;
}

inline void CylinderMapping::Evaluate(
  const glm::dvec3& p, bool withGradients, AxisMappedPoint& out) const
{
  const glm::dvec3 local = this->Frame.Local(p);
  const CylinderCover& c = this->Cover;
  out.Local = local;
  out.UV.y = this->VScale * (local.z - c.Z0);
  out.OnAxis = this->Frame.IsOnAxisLocal(p, local);
  if (withGradients)
  {
    out.GradV = this->VScale * this->Frame.Axis;
  }
  if (out.OnAxis)
  {
    out.UV.x = 0.0;
    if (withGradients)
    {
      out.GradU = glm::dvec3(0.0);
    }
    return;
  }
  // txk::Atan2: inline, within 2 ulp of std::atan2 and equal to it on the axes and signed zeros.
  out.UV.x = c.A * WrapAngle(Atan2(local.y, local.x) - c.Theta0) / detail::TwoPi;
  if (withGradients)
  {
    // d(theta)/dp = (x E2 - y E1) / (x^2 + y^2); scaled first so the square cannot overflow.
    const double scale = std::max(std::abs(local.x), std::abs(local.y));
    const double x = local.x / scale, y = local.y / scale;
    const double rho2 = (x * x + y * y) * scale;
    out.GradU = (c.A / detail::TwoPi) * ((x / rho2) * this->Frame.E2 - (y / rho2) * this->Frame.E1);
  }
}

} // namespace txk

#endif
