// Kernel tests' discs of long slivers side by side.
#ifndef txk_ZigzagStrip_h
#define txk_ZigzagStrip_h

#include <array>
#include <vector>

namespace txktest
{
// The n - 2 triangles of a strip zigzagging across a polygon of n points (0 to n - 1 in order
// around it), counter-clockwise when the polygon is: each spans the polygon, the worst case of
// searches that look for triangles near a point.
inline std::vector<std::array<int, 3>> ZigzagStrip(int n)
{
  std::vector<std::array<int, 3>> triangles;
  if (n < 3)
  {
    return triangles;
  }
  triangles.push_back({ 0, 1, n - 1 });
  // The strip's last side runs from lo to hi; each step moves one end on.
  for (int lo = 1, hi = n - 1; hi - lo > 1;)
  {
    triangles.push_back({ lo, lo + 1, hi });
    if (hi - ++lo > 1)
    {
      triangles.push_back({ lo, hi - 1, hi });
      --hi;
    }
  }
  return triangles;
}
} // namespace txktest

#endif
