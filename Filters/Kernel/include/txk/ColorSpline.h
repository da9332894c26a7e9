// A colour spline: RGBA control points at parameters t, interpolated by a C1 cubic (Catmull–Rom
// tangents from the neighbouring points, non-uniform spacing allowed), clamped to [0, 1] per
// channel so overshoot never leaves the colour range. Outside the first and last control point
// the end colours hold. Colours are linear (not sRGB-encoded).
#ifndef txk_ColorSpline_h
#define txk_ColorSpline_h

#include <glm/vec4.hpp>

#include <string>
#include <vector>

namespace txk
{

class ColorSpline
{
public:
  struct ControlPoint
  {
    double T = 0.0;
    glm::dvec4 Color{ 0.0, 0.0, 0.0, 1.0 };
  };

  ColorSpline() = default;
  // Points in any order; sorted by T (stable, so equal T keep their order and give a step).
  explicit ColorSpline(std::vector<ControlPoint> points);

  const std::vector<ControlPoint>& Points() const { return this->Sorted; }
  bool Empty() const { return this->Sorted.empty(); }

  // Black (0,0,0,1) for an empty spline; a NaN t gives the first colour.
  glm::dvec4 Evaluate(double t) const;

  // Mean colour of Evaluate(t) for t uniform in [a, b] (Simpson's rule, 256 intervals).
  glm::dvec4 Average(double a, double b) const;

  // Empty when usable: at least one point, every T and channel finite, channels in [0, 1].
  std::string Validate() const;

private:
  std::vector<ControlPoint> Sorted;
};

} // namespace txk

#endif
