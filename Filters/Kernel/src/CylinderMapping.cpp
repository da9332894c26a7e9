#include "txk/CylinderMapping.h"

#include <algorithm>
#include <cmath>

namespace txk
{

namespace
{
constexpr double TwoPi = 6.283185307179586476925286766559;
}

std::optional<CylinderMapping> CylinderMapping::Create(
  const CylinderFrame& frame, const CylinderCover& cover, FrameError* error)
{
  auto axisFrame = AxisFrame::Create(frame.Base, frame.Axis, frame.Reference, error);
  if (!axisFrame)
  {
    return std::nullopt;
  }
  const bool coverFinite = std::isfinite(cover.A) && std::isfinite(cover.Theta0) &&
    std::isfinite(cover.B) && std::isfinite(cover.Z0) && std::isfinite(cover.Height);
  if (!coverFinite || !(cover.A > 0.0) || cover.B == 0.0 || !(cover.Height > 0.0))
  {
    if (error)
    {
      *error = FrameError::BadCover;
    }
    return std::nullopt;
  }
  CylinderMapping m;
  m.Frame = *axisFrame;
  m.Cover = cover;
  return m;
}

glm::dvec2 CylinderMapping::Map(const glm::dvec3& p) const
{
  return this->Map(p, nullptr, nullptr);
}

glm::dvec2 CylinderMapping::Map(const glm::dvec3& p, glm::dvec3* gradU, glm::dvec3* gradV) const
{
  const glm::dvec3 local = this->Frame.Local(p);
  const CylinderCover& c = this->Cover;
  const double vScale = c.B / c.Height;
  const double v = vScale * (local.z - c.Z0);
  if (gradV)
  {
    *gradV = vScale * this->Frame.Axis;
  }
  if (this->Frame.IsOnAxisLocal(p, local))
  {
    if (gradU)
    {
      *gradU = glm::dvec3(0.0);
    }
    return { 0.0, v };
  }
  const double u = c.A * WrapAngle(std::atan2(local.y, local.x) - c.Theta0) / TwoPi;
  if (gradU)
  {
    // d(theta)/dp = (x E2 - y E1) / (x^2 + y^2); scaled first so the square cannot overflow.
    const double scale = std::max(std::abs(local.x), std::abs(local.y));
    const double x = local.x / scale, y = local.y / scale;
    const double rho2 = (x * x + y * y) * scale;
    *gradU = (c.A / TwoPi) * ((x / rho2) * this->Frame.E2 - (y / rho2) * this->Frame.E1);
  }
  return { u, v };
}

} // namespace txk
