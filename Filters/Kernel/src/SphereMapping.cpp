#include "txk/SphereMapping.h"

#include <algorithm>
#include <cmath>

namespace txk
{

namespace
{
constexpr double Pi = 3.1415926535897932384626433832795;
constexpr double TwoPi = 2.0 * Pi;
}

std::optional<SphereMapping> SphereMapping::Create(
  const SphereFrame& frame, const SphereCover& cover, FrameError* error)
{
  auto axisFrame = AxisFrame::Create(frame.Center, frame.PolarAxis, frame.Reference, error);
  if (!axisFrame)
  {
    return std::nullopt;
  }
  const bool coverFinite = std::isfinite(cover.A) && std::isfinite(cover.Theta0) &&
    std::isfinite(cover.B) && std::isfinite(cover.Phi0);
  if (!coverFinite || !(cover.A > 0.0) || cover.B == 0.0)
  {
    if (error)
    {
      *error = FrameError::BadCover;
    }
    return std::nullopt;
  }
  SphereMapping m;
  m.Frame = *axisFrame;
  m.Cover = cover;
  return m;
}

glm::dvec2 SphereMapping::Map(const glm::dvec3& p) const
{
  return this->Map(p, nullptr, nullptr);
}

glm::dvec2 SphereMapping::Map(const glm::dvec3& p, glm::dvec3* gradU, glm::dvec3* gradV) const
{
  const glm::dvec3 local = this->Frame.Local(p);
  const SphereCover& c = this->Cover;
  const double rho = std::hypot(local.x, local.y);
  const bool atPole = this->Frame.IsOnAxisLocal(p, local);
  // atan2 of the perpendicular distance and the height keeps full relative precision near the
  // poles, where acos(z/r) loses half the digits. The centre (0, 0) gives phi = 0.
  const double phi = atPole ? (local.z < 0.0 ? Pi : 0.0) : std::atan2(rho, local.z);
  const double v = c.B * (phi - c.Phi0) / Pi;
  if (atPole)
  {
    if (gradU)
    {
      *gradU = glm::dvec3(0.0);
    }
    if (gradV)
    {
      *gradV = glm::dvec3(0.0);
    }
    return { 0.0, v };
  }
  const double u = c.A * WrapAngle(std::atan2(local.y, local.x) - c.Theta0) / TwoPi;
  if (gradU || gradV)
  {
    // Work in units of the largest local coordinate so squares neither overflow nor underflow.
    const double scale = std::max({ std::abs(local.x), std::abs(local.y), std::abs(local.z) });
    const double x = local.x / scale, y = local.y / scale, z = local.z / scale;
    const double rhoS = rho / scale;
    if (gradU)
    {
      // d(theta)/dp = (x E2 - y E1) / rho^2
      const double rho2 = rhoS * rhoS * scale;
      *gradU = (c.A / TwoPi) * ((x / rho2) * this->Frame.E2 - (y / rho2) * this->Frame.E1);
    }
    if (gradV)
    {
      // d(phi)/dp = (z * rhoHat - rho * Axis) / r^2, rhoHat = (x E1 + y E2) / rho
      const double r2 = (rhoS * rhoS + z * z) * scale;
      const glm::dvec3 rhoHat = (x / rhoS) * this->Frame.E1 + (y / rhoS) * this->Frame.E2;
      *gradV = (c.B / Pi) * ((z / r2) * rhoHat - (rhoS / r2) * this->Frame.Axis);
    }
  }
  return { u, v };
}

} // namespace txk
