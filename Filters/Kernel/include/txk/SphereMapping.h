// The lecture's sphere parameterization (x,y,z) = (r cos(theta) sin(phi), r sin(theta) sin(phi),
// r cos(phi)) with (u,v) = (theta/2pi, phi/pi), and its partial cover
// (u,v) = (A(theta-theta0)/2pi, B(phi-phi0)/pi), inverted: a point maps to the (u,v) of its
// longitude theta about and colatitude phi from the polar axis, seen from the centre.
#ifndef txk_SphereMapping_h
#define txk_SphereMapping_h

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
  glm::dvec2 Map(const glm::dvec3& p) const;

  // Same, and the analytic Jacobian rows du/dp and dv/dp (either pointer may be null).
  // At a pole both rows are returned as 0 (du/dp is unbounded, dv/dp has no direction).
  glm::dvec2 Map(const glm::dvec3& p, glm::dvec3* gradU, glm::dvec3* gradV) const;

  // True when p lies on the polar axis line (including the centre): theta is undefined there.
  bool IsAtPole(const glm::dvec3& p) const { return this->Frame.IsOnAxis(p); }

  // Relative tolerance of the IsAtPole test (and of the matching special case in Map), see
  // AxisFrame::IsOnAxis. Raise it to about 16 * FLT_EPSILON for points stored as float.
  void SetOnAxisTolerance(double relative) { this->Frame.OnAxisTolerance = relative; }
  double GetOnAxisTolerance() const { return this->Frame.OnAxisTolerance; }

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

} // namespace txk

#endif
