// The lecture's sphere parameterization (x,y,z) = (r cos(theta) sin(phi), r sin(theta) sin(phi),
// r cos(phi)) with (u,v) = (theta/2pi, phi/pi), and its partial cover
// (u,v) = (A(theta-theta0)/2pi, B(phi-phi0)/pi), inverted: a point maps to the (u,v) of its
// longitude theta about and colatitude phi from the polar axis, seen from the centre.
#ifndef txk_SphereMapping_h
#define txk_SphereMapping_h

#include "txk/FastMath.h"
#include "txk/MappingFrame.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace txk
{

struct SphereFrame
{
  glm::dvec3 Center{ 0, 0, 0 };
  glm::dvec3 PolarAxis{ 0, 0, 1 }; // phi = 0 direction (any length > 0)
  glm::dvec3 Reference{ 1, 0, 0 }; // direction of theta = 0 (its part perpendicular to PolarAxis)
};

// u = A*(theta - Theta0)/(2*pi) with (theta - Theta0) wrapped into [0, 2*pi);
// v = B*(phi - Phi0)/pi with phi in [0, pi]. Angles in radians. Requires A > 0, B != 0.
struct SphereCover
{
  double A = 1, Theta0 = 0, B = 1, Phi0 = 0;
};

class SphereMapping
{
public:
  // Returns the mapping, or nothing with the reason in *error.
  static std::optional<SphereMapping> Create(
    const SphereFrame& frame, const SphereCover& cover, FrameError* error = nullptr);

  // (u, v) of point p. phi = atan2(|p_perp|, p_along), accurate near the poles.
  // At a pole (and at the centre) theta is undefined: u is then 0 (theta taken as Theta0);
  // at the centre phi is taken as 0.
  glm::dvec2 Map(const glm::dvec3& p) const
  {
    AxisMappedPoint result;
    this->Evaluate(p, false, result);
    return result.UV;
  }

  // Same, and the analytic Jacobian rows du/dp and dv/dp (either pointer may be null).
  // At a pole both rows are returned as 0 (du/dp is unbounded, dv/dp has no direction).
  glm::dvec2 Map(const glm::dvec3& p, glm::dvec3* gradU, glm::dvec3* gradV) const;

  // Map (with both Jacobian rows when withGradients), Local and IsAtPole of p in one go: what a
  // filter needs per point, with the frame coordinates computed once. Same values as the
  // separate calls. Inline: it is the per-point hot path.
  void Evaluate(const glm::dvec3& p, bool withGradients, AxisMappedPoint& out) const;

  // True when p lies on the polar axis line (including the centre): theta is undefined there.
  bool IsAtPole(const glm::dvec3& p) const { return this->Frame.IsOnAxis(p); }

  // Relative tolerance of the IsAtPole test (and of the matching special case in Map), see
  // AxisFrame::IsOnAxis. Raise it to about 16 * FLT_EPSILON for points stored as float.
  void SetOnAxisTolerance(double relative) { this->Frame.OnAxisTolerance = relative; }
  double GetOnAxisTolerance() const { return this->Frame.OnAxisTolerance; }
  // The tolerance relative to the offset from the origin, see AxisFrame::OnAxisRelativeToOffset.
  void SetOnAxisRelativeToOffset(bool relative) { this->Frame.OnAxisRelativeToOffset = relative; }

  // u advance over one full turn (= A).
  double UPeriod() const { return this->Cover.A; }

  glm::dvec3 Center() const { return this->Frame.Origin; }
  glm::dvec3 UnitPolarAxis() const { return this->Frame.Axis; }
  glm::dvec3 UnitReference() const { return this->Frame.E1; }

  // p relative to the frame: (along the reference, along PolarAxis x reference, along PolarAxis).
  glm::dvec3 Local(const glm::dvec3& p) const { return this->Frame.Local(p); }

  const SphereCover& GetCover() const { return this->Cover; }

private:
  SphereMapping() = default;

  AxisFrame Frame;
  SphereCover Cover;
};

inline glm::dvec2 SphereMapping::Map(const glm::dvec3& p, glm::dvec3* gradU, glm::dvec3* gradV) const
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

inline void SphereMapping::Evaluate(
  const glm::dvec3& p, bool withGradients, AxisMappedPoint& out) const
{
  using detail::Pi;
  using detail::TwoPi;
  const glm::dvec3 local = this->Frame.Local(p);
  const SphereCover& c = this->Cover;
  out.Local = local;
  const bool atPole = this->Frame.IsOnAxisLocal(p, local);
  out.OnAxis = atPole;
  if (atPole)
  {
    // The centre (0, 0) gives phi = 0.
    out.UV = { 0.0, c.B * ((local.z < 0.0 ? Pi : 0.0) - c.Phi0) / Pi };
    if (withGradients)
    {
      out.GradU = glm::dvec3(0.0);
      out.GradV = glm::dvec3(0.0);
    }
    return;
  }
  const double rho = detail::Hypot(local.x, local.y);
  // atan2 of the perpendicular distance and the height keeps full relative precision near the
  // poles, where acos(z/r) loses half the digits. txk::Atan2: inline, within 2 ulp of
  // std::atan2 and equal to it on the axes and signed zeros, so seams and poles stay put.
  const double phi = Atan2(rho, local.z);
  out.UV.y = c.B * (phi - c.Phi0) / Pi;
  out.UV.x = c.A * WrapAngle(Atan2(local.y, local.x) - c.Theta0) / TwoPi;
  if (withGradients)
  {
    // Work in units of the largest local coordinate so squares neither overflow nor underflow.
    const double scale = std::max({ std::abs(local.x), std::abs(local.y), std::abs(local.z) });
    const double x = local.x / scale, y = local.y / scale, z = local.z / scale;
    const double rhoS = rho / scale;
    // d(theta)/dp = (x E2 - y E1) / rho^2
    const double rho2 = rhoS * rhoS * scale;
    out.GradU = (c.A / TwoPi) * ((x / rho2) * this->Frame.E2 - (y / rho2) * this->Frame.E1);
    // d(phi)/dp = (z * rhoHat - rho * Axis) / r^2, rhoHat = (x E1 + y E2) / rho
    const double r2 = (rhoS * rhoS + z * z) * scale;
    const glm::dvec3 rhoHat = (x / rhoS) * this->Frame.E1 + (y / rhoS) * this->Frame.E2;
    out.GradV = (c.B / Pi) * ((z / r2) * rhoHat - (rhoS / r2) * this->Frame.Axis);
  }
}

} // namespace txk

#endif
