// Scaling by powers of two for the mappings' overflow-free paths (not installed): exact, so
// results computed on scaled values and scaled back keep their bits wherever nothing overflows.
#ifndef txk_PowerOfTwo_h
#define txk_PowerOfTwo_h

#include <glm/vec3.hpp>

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

} // namespace detail
} // namespace txk

#endif
