#include "txk/SphereMapping.h"

#include <algorithm>
#include <cmath>

namespace txk
{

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

} // namespace txk
