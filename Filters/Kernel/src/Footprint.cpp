#include "txk/Footprint.h"

#include "txk/MipPyramid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace txk
{

namespace
{
double ZeroIfNaN(double x)
{
  return std::isnan(x) ? 0.0 : x;
}
} // namespace

Footprint SanitizeFootprint(const Footprint& footprint)
{
  Footprint f;
  f.dUVdx = { ZeroIfNaN(footprint.dUVdx.x), ZeroIfNaN(footprint.dUVdx.y) };
  f.dUVdy = { ZeroIfNaN(footprint.dUVdy.x), ZeroIfNaN(footprint.dUVdy.y) };
  return f;
}

void TexelEdges(const Footprint& footprint, int width, int height, glm::dvec2& ex, glm::dvec2& ey)
{
  ex = { footprint.dUVdx.x * width, footprint.dUVdx.y * height };
  ey = { footprint.dUVdy.x * width, footprint.dUVdy.y * height };
}

FootprintAxes EllipseAxes(const Footprint& footprint, int width, int height)
{
  glm::dvec2 ex, ey;
  TexelEdges(SanitizeFootprint(footprint), width, height, ex, ey);
  return EllipseAxes(ex, ey);
}

double FootprintWidth(const Footprint& footprint, int width, int height, LodRule rule)
{
  glm::dvec2 ex, ey;
  TexelEdges(SanitizeFootprint(footprint), width, height, ex, ey);
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!std::isfinite(ex.x) || !std::isfinite(ex.y) || !std::isfinite(ey.x) || !std::isfinite(ey.y))
  {
    return inf;
  }
  double d = 0.0;
  switch (rule)
  {
    case LodRule::LectureMaxAxis:
    case LodRule::LectureWidthBlend:
      // Plain sqrt: overflow to inf means the coarsest level anyway.
      d = std::sqrt(std::max(ex.x * ex.x + ex.y * ex.y, ey.x * ey.x + ey.y * ey.y));
      break;
    case LodRule::AxisWidthBlend:
      d = std::max({ std::abs(ex.x), std::abs(ex.y), std::abs(ey.x), std::abs(ey.y) });
      break;
    case LodRule::MajorAxis:
      d = EllipseAxes(ex, ey).Major;
      break;
    case LodRule::AreaRoot:
      d = std::sqrt(std::abs(ex.x * ey.y - ex.y * ey.x));
      break;
  }
  return std::isnan(d) ? inf : d; // inf·0 style overflow counts as infinite
}

double LevelOfDetail(
  const Footprint& footprint, int width, int height, LodRule rule, double bias)
{
  const double coarsest = MipLevelCount(width, height) - 1;
  const double d = FootprintWidth(footprint, width, height, rule);
  const double b = std::isfinite(bias) ? bias : 0.0;
  if (rule == LodRule::LectureWidthBlend || rule == LodRule::AxisWidthBlend)
  {
    if (!(d > 0.0) || std::isinf(d))
    {
      return d > 0.0 ? coarsest : 0.0; // the bias does not move 0 or inf (no 0·inf)
    }
    const double scaled = d * std::exp2(b); // may overflow to inf or underflow to 0: both fine
    if (!(scaled > 0.0) || std::isinf(scaled))
    {
      return scaled > 0.0 ? coarsest : 0.0;
    }
    int e = 0;
    const double m = 2.0 * std::frexp(scaled, &e); // scaled = m·2^(e-1), m in [1, 2)
    return std::clamp((e - 1) + (m - 1.0), 0.0, coarsest);
  }
  double lod = std::log2(d) + b; // log2(0) = -inf
  if (std::isnan(lod))
  {
    lod = 0.0; // only from an infinite bias meeting an infinite d; bias is sanitized above
  }
  return std::clamp(lod, 0.0, coarsest);
}

} // namespace txk
