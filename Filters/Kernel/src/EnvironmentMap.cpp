#include "txk/EnvironmentMap.h"

#include "PowerOfTwo.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace txk
{
namespace
{

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kPi = 3.1415926535897932384626433832795;

bool IsFinite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool IsFinite(const glm::dvec2& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y);
}

// v scaled so that its largest component has magnitude 1 (no under- or overflow when squared),
// or nothing for a zero or non-finite v.
std::optional<glm::dvec3> Rescaled(const glm::dvec3& v)
{
  if (!IsFinite(v))
  {
    return std::nullopt;
  }
  const double largest = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  if (!(largest > 0.0))
  {
    return std::nullopt;
  }
  return v / largest;
}

} // namespace

glm::dvec3 Reflect(const glm::dvec3& d, const glm::dvec3& n)
{
  const std::optional<glm::dvec3> scaledN = Rescaled(n);
  if (!scaledN || !Rescaled(d))
  {
    return glm::dvec3(0.0);
  }
  const glm::dvec3 unitN = *scaledN / glm::length(*scaledN);
  // Reflect d brought to [1, 2) by a power of two: 2(d·n) of a d near 1e308 would overflow, and a
  // subnormal d would lose its bits.
  const int exponent = detail::UnitExponent(d);
  const glm::dvec3 unitD = detail::ScaledByPowerOfTwo(d, exponent);
  const glm::dvec3 r = unitD - 2.0 * glm::dot(unitD, unitN) * unitN;
  // Scaled back, exactly, as far as the result stays a normal double: |r| = |unitD| is in
  // [1, 4), so r's largest component is at least 1/sqrt(3), and 2^±1021 neither overflows nor
  // goes subnormal.
  return detail::ScaledByPowerOfTwo(r, std::clamp(-exponent, -1021, 1021));
}

std::optional<glm::dvec2> LatLongUV(const glm::dvec3& direction)
{
  const std::optional<glm::dvec3> d = Rescaled(direction);
  if (!d)
  {
    return std::nullopt;
  }
  const double horizontal = std::hypot(d->x, d->z);
  // atan2 of the horizontal length is accurate near the poles, where asin(y) is not.
  const double latitude = std::atan2(d->y, horizontal);
  const double longitude = horizontal > 0.0 ? std::atan2(d->x, -d->z) : 0.0;
  return glm::dvec2(0.5 + longitude / kTwoPi, 0.5 + latitude / kPi);
}

glm::dvec3 LatLongDirection(const glm::dvec2& uv)
{
  if (!IsFinite(uv))
  {
    return glm::dvec3(0.0);
  }
  const double longitude = (uv.x - 0.5) * kTwoPi;
  const double latitude = (std::clamp(uv.y, 0.0, 1.0) - 0.5) * kPi;
  const double horizontal = std::cos(latitude);
  return { horizontal * std::sin(longitude), std::sin(latitude),
    -horizontal * std::cos(longitude) };
}

double LongitudeDifference(double u1, double u0)
{
  const double difference = u1 - u0;
  if (!std::isfinite(difference))
  {
    return 0.0;
  }
  return difference - std::round(difference);
}

Footprint LatLongFootprint(const glm::dvec2& uv, const glm::dvec2* neighbours, std::size_t count)
{
  Footprint footprint;
  if (!IsFinite(uv))
  {
    return footprint;
  }
  glm::dvec2 lo(0.0), hi(0.0); // offsets from uv; uv itself is in the spread
  for (std::size_t k = 0; k < count; ++k)
  {
    if (!IsFinite(neighbours[k]))
    {
      continue;
    }
    const glm::dvec2 offset(LongitudeDifference(neighbours[k].x, uv.x), neighbours[k].y - uv.y);
    lo = glm::min(lo, offset);
    hi = glm::max(hi, offset);
  }
  // cos(latitude) = sin(pi·v) for v in [0, 1].
  const double rowWidth = std::sin(kPi * std::clamp(uv.y, 0.0, 1.0));
  footprint.dUVdx = { 0.5 * (hi.x - lo.x) * rowWidth, 0.0 };
  footprint.dUVdy = { 0.0, 0.5 * (hi.y - lo.y) };
  return footprint;
}

SampleOptions LatLongSampleOptions(SampleOptions options)
{
  options.WrapU = WrapMode::Repeat;
  options.WrapV = WrapMode::Clamp;
  return options;
}

void SampleEnvironment(const MipPyramid& environment, const SampleOptions& options,
  const glm::dvec3& direction, const Footprint& footprint, float* out)
{
  const std::optional<glm::dvec2> uv = LatLongUV(direction);
  if (!uv)
  {
    const int channels = environment.Level(0).Channels();
    std::copy(options.Border, options.Border + channels, out);
    return;
  }
  Sample(environment, LatLongSampleOptions(options), *uv, footprint, out);
}

} // namespace txk
