// Colour spline control points as the VTK classes store them (t, r, g, b, a per point), shared by
// vtkTxkProceduralTexture and vtkTxkHypertexture. Private: not wrapped.
#ifndef vtkTxkColorPoints_h
#define vtkTxkColorPoints_h

#include "txk/ColorSpline.h"

#include <array>
#include <ostream>
#include <vector>

namespace vtkTxk
{
struct ColorPoints
{
  std::vector<std::array<double, 5>> Points;

  // The spline of the points, or `fallback` when there are none.
  txk::ColorSpline ToSpline(const txk::ColorSpline& fallback) const
  {
    if (this->Points.empty())
    {
      return fallback;
    }
    std::vector<txk::ColorSpline::ControlPoint> points;
    for (const auto& p : this->Points)
    {
      points.push_back({ p[0], { p[1], p[2], p[3], p[4] } });
    }
    return txk::ColorSpline(std::move(points));
  }

  void Print(std::ostream& os, const char* indent) const
  {
    os << indent << "ColorPoints: " << this->Points.size() << (this->Points.empty() ? " (defaults)" : "")
       << '\n';
    for (const auto& p : this->Points)
    {
      os << indent << "  t " << p[0] << ": " << p[1] << ' ' << p[2] << ' ' << p[3] << ' ' << p[4] << '\n';
    }
  }
};
}

#endif
