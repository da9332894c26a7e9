// How texel indices outside [0, n) are mapped back into the texture.
//
// Coordinates are doubles; the samplers split u·n into floor (an int64 texel index) and a
// fraction BEFORE wrapping, so u = ±1e7 loses no precision (wrapping the float coordinate first
// would). WrapTexel then works on exact integers.
#ifndef txk_WrapMode_h
#define txk_WrapMode_h

#include <cstdint>

namespace txk
{

enum class WrapMode
{
  Clamp,  // indices below 0 use texel 0, above n-1 use texel n-1 (OpenGL CLAMP_TO_EDGE)
  Repeat, // index i uses texel i mod n (always in [0, n), also for negative i)
  Mirror, // period 2n, every other copy reversed: ..., 1, 0 | 0, 1, ..., n-1 | n-1, ..., 0 | 0, ...
  Border, // indices outside [0, n) are the border colour (WrapTexel returns -1)
};

// Texel index in [0, n) for index i of a texture side of n >= 1 texels, or -1 (Border, outside).
inline std::int64_t WrapTexel(std::int64_t i, std::int64_t n, WrapMode mode)
{
  if (static_cast<std::uint64_t>(i) < static_cast<std::uint64_t>(n))
  {
    return i; // the common case, whatever the mode
  }
  switch (mode)
  {
    case WrapMode::Clamp:
      return i < 0 ? 0 : n - 1;
    case WrapMode::Repeat:
    {
      const std::int64_t r = i % n;
      return r < 0 ? r + n : r;
    }
    case WrapMode::Mirror:
    {
      const std::int64_t period = 2 * n;
      std::int64_t r = i % period;
      r = r < 0 ? r + period : r;
      return r < n ? r : period - 1 - r;
    }
    case WrapMode::Border:
      return -1;
  }
  return -1;
}

} // namespace txk

#endif
