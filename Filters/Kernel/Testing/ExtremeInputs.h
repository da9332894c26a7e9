// Kernel tests' extreme inputs for the procedural textures: coordinates up to the largest double
// and parameter values that are NaN, infinite or at the ends of the double range.
#ifndef txk_ExtremeInputs_h
#define txk_ExtremeInputs_h

#include <glm/vec3.hpp>

#include <limits>
#include <vector>

namespace txktest
{
// Finite magnitudes from 0 to the largest double, both signs: 1e155 is where a squared coordinate
// overflows, 1e308 where most products do.
inline std::vector<double> ExtremeFiniteValues()
{
  const double largest = std::numeric_limits<double>::max();
  std::vector<double> values;
  for (double v : { 0.0, 1e-310, 0.37, 1e7, 3.3e18, 1e155, 1e200, 1e300, 1e308, largest })
  {
    values.push_back(v);
    if (v != 0.0)
    {
      values.push_back(-v);
    }
  }
  return values;
}

// Every combination of three of ExtremeFiniteValues() (19^3 points).
inline std::vector<glm::dvec3> ExtremeFinitePoints()
{
  const std::vector<double> values = ExtremeFiniteValues();
  std::vector<glm::dvec3> points;
  for (double x : values)
    for (double y : values)
      for (double z : values)
        points.emplace_back(x, y, z);
  return points;
}

// A parameter's bad or extreme values: NaN, the infinities, and the ends of the finite range.
inline std::vector<double> ExtremeParameterValues()
{
  const double largest = std::numeric_limits<double>::max();
  return { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), 0.0, 1e-310, -1e-310, largest, -largest };
}

// Vectors made of those values, and mixtures of huge and tiny components.
inline std::vector<glm::dvec3> ExtremeParameterVectors()
{
  std::vector<glm::dvec3> vectors;
  for (double v : ExtremeParameterValues())
  {
    vectors.emplace_back(v, 0.0, 1.0);
    vectors.emplace_back(v, v, v);
  }
  const double largest = std::numeric_limits<double>::max();
  vectors.emplace_back(largest, -largest, largest);
  vectors.emplace_back(1e-310, 1e-320, 0.0);
  return vectors;
}
} // namespace txktest

#endif
