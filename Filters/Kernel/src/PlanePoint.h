// A point of the plane and the orientation test, for the atlas packer and the polygon
// triangulation (not installed).
#ifndef txk_PlanePoint_h
#define txk_PlanePoint_h

namespace txk
{
namespace detail
{

struct Point2
{
  double X, Y;
};

// Twice the signed area of (a, b, c): positive when counter-clockwise.
inline double Orient(const Point2& a, const Point2& b, const Point2& c)
{
  return (b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X);
}

} // namespace detail
} // namespace txk

#endif
