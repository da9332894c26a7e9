#include "txk/ColorSpline.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace txk
{

ColorSpline::ColorSpline(std::vector<ControlPoint> points)
  : Sorted(std::move(points))
{
  std::stable_sort(this->Sorted.begin(), this->Sorted.end(),
    [](const ControlPoint& a, const ControlPoint& b) { return a.T < b.T; });
}

glm::dvec4 ColorSpline::Evaluate(double t) const
{
  const auto& p = this->Sorted;
  if (p.empty())
  {
    return { 0.0, 0.0, 0.0, 1.0 };
  }
  if (!(t > p.front().T)) // also NaN
  {
    return p.front().Color;
  }
  if (t >= p.back().T)
  {
    return p.back().Color;
  }
  // The segment [p[i], p[i+1]] holding t (p[i].T <= t < p[i+1].T).
  const auto upper = std::upper_bound(
    p.begin(), p.end(), t, [](double value, const ControlPoint& c) { return value < c.T; });
  const std::size_t i = static_cast<std::size_t>(upper - p.begin()) - 1;
  const double t0 = p[i].T, t1 = p[i + 1].T, h = t1 - t0;
  if (!(h > 0.0))
  {
    return p[i + 1].Color;
  }
  // Tangents (per unit t) from the neighbours; one-sided at the ends, zero across steps.
  auto tangent = [&](std::size_t k) -> glm::dvec4 {
    const std::size_t a = k > 0 ? k - 1 : k, b = k + 1 < p.size() ? k + 1 : k;
    const double span = p[b].T - p[a].T;
    return span > 0.0 ? (p[b].Color - p[a].Color) / span : glm::dvec4(0.0);
  };
  const glm::dvec4 m0 = tangent(i) * h, m1 = tangent(i + 1) * h;
  const double s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
  const glm::dvec4 c = (2 * s3 - 3 * s2 + 1) * p[i].Color + (s3 - 2 * s2 + s) * m0 +
    (-2 * s3 + 3 * s2) * p[i + 1].Color + (s3 - s2) * m1;
  return glm::clamp(c, 0.0, 1.0);
}

glm::dvec4 ColorSpline::Average(double a, double b) const
{
  if (!(b > a))
  {
    return this->Evaluate(a);
  }
  const int n = 256;
  const double h = (b - a) / n;
  glm::dvec4 sum = this->Evaluate(a) + this->Evaluate(b);
  for (int k = 1; k < n; ++k)
  {
    sum += (k % 2 ? 4.0 : 2.0) * this->Evaluate(a + k * h);
  }
  return sum * (h / 3.0) / (b - a);
}

std::string ColorSpline::Validate() const
{
  if (this->Sorted.empty())
  {
    return "The colour spline has no control points.";
  }
  for (std::size_t k = 0; k < this->Sorted.size(); ++k)
  {
    const auto& c = this->Sorted[k];
    bool ok = std::isfinite(c.T);
    for (int ch = 0; ch < 4; ++ch)
    {
      ok = ok && c.Color[ch] >= 0.0 && c.Color[ch] <= 1.0;
    }
    if (!ok)
    {
      std::ostringstream error;
      error << "Colour spline point at t = " << c.T << " (" << c.Color.r << ", " << c.Color.g
            << ", " << c.Color.b << ", " << c.Color.a
            << ") is invalid: t must be finite and each channel in [0, 1].";
      return error.str();
    }
  }
  return std::string();
}

} // namespace txk
