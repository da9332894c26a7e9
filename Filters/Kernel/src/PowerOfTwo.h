// Scaling by powers of two for the overflow-free paths of the mappings and procedural textures
// (not installed): exact, so results computed on scaled values and scaled back keep their bits
// wherever nothing overflows.
#ifndef txk_PowerOfTwo_h
#define txk_PowerOfTwo_h

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace txk
{
namespace detail
{

// v times 2^exponent, component by component.
inline glm::dvec3 ScaledByPowerOfTwo(const glm::dvec3& v, int exponent)
{
  return { std::ldexp(v.x, exponent), std::ldexp(v.y, exponent), std::ldexp(v.z, exponent) };
}

// The power of two that brings v's largest component into [1, 2) (0 for a zero vector).
inline int UnitExponent(const glm::dvec3& v)
{
  const double largest = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  return largest > 0.0 ? -std::ilogb(largest) : 0;
}

// |v| without the overflow or underflow of its squares (glm::length gives infinity from
// components of 1e155 and 0 from 1e-170): infinite only when the length itself is, NaN for a NaN
// component.
inline double OverflowFreeLength(const glm::dvec3& v)
{
  const double largest = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  if ((largest >= 0x1p-500 && largest <= 0x1p500) || !(largest > 0.0) || !std::isfinite(largest))
  {
    return glm::length(v); // squares that neither overflow nor vanish, or nothing to scale
  }
  const int exponent = UnitExponent(v);
  return std::ldexp(glm::length(ScaledByPowerOfTwo(v, exponent)), -exponent);
}

} // namespace detail
} // namespace txk

#endif
