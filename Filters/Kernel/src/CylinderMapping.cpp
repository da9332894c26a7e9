#include "txk/CylinderMapping.h"

#include <algorithm>
#include <cmath>

namespace txk
{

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
  if (!std::isfinite(cover.B / cover.Height)) // Height 1e-320, say
  {
    if (error)
    {
      *error = FrameError::HeightTooSmall;
    }
    return std::nullopt;
  }
  CylinderMapping m;
  m.Frame = *axisFrame;
  m.Cover = cover;
  m.VScale = cover.B / cover.Height;
  return m;
}

} // namespace txk
