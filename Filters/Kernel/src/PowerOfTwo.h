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

// v / |v| for any finite, non-zero v, without the overflow or underflow of its squares (the
// scaling is exact, so it gives normalize(v)'s bits wherever that neither overflows nor
// vanishes, and v and v times any power of two give the same bits); (0, 0, 0) for a zero or
// non-finite v.
inline glm::dvec3 UnitVector(const glm::dvec3& v)
{
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
  {
    return glm::dvec3(0.0);
  }
  const int exponent = UnitExponent(v);
  if (exponent == 0 && v.x == 0.0 && v.y == 0.0 && v.z == 0.0)
  {
    return glm::dvec3(0.0);
  }
  const glm::dvec3 scaled = ScaledByPowerOfTwo(v, exponent);
  return scaled / glm::length(scaled);
}

} // namespace detail
} // namespace txk

#endif
