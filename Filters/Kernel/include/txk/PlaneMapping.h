// The lecture's plane parameterization (x,y,z) = O + s·i + t·j, inverted:
// a point p maps to the (s,t) of its orthogonal projection onto the plane.
#ifndef txk_PlaneMapping_h
#define txk_PlaneMapping_h

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace txk
{

// Why a plane frame was refused.
enum class PlaneFrameError
{
  None,
  NotFinite,    // a component of O, i or j is NaN or infinite
  ZeroAxis,     // i or j has zero length
  ColinearAxes, // i and j are parallel: they span no plane
};

std::string Describe(PlaneFrameError error);

// Maps points to plane coordinates. The axes need not be orthogonal or unit length.
// s and t are found with the dual basis of (i, j) inside the plane, so that
// Map(O + s·i + t·j + w·(i×j)) == (s, t) for any w.
class PlaneMapping
{
public:
  // Axes whose cross product is shorter than this fraction of |i|·|j| count as colinear.
  static constexpr double ColinearTolerance = 1e-12;

  // Returns the mapping, or nothing with the reason in *error.
  static std::optional<PlaneMapping> Create(const glm::dvec3& origin, const glm::dvec3& axisI,
    const glm::dvec3& axisJ, PlaneFrameError* error = nullptr);

  // (s, t) of point p.
  glm::dvec2 Map(const glm::dvec3& p) const
  {
    const glm::dvec3 d = p - this->Origin;
    return { d.x * this->GradS.x + d.y * this->GradS.y + d.z * this->GradS.z,
      d.x * this->GradT.x + d.y * this->GradT.y + d.z * this->GradT.z };
  }

  // The point O + s·i + t·j.
  glm::dvec3 Position(const glm::dvec2& st) const
  {
    return this->Origin + st.x * this->AxisI + st.y * this->AxisJ;
  }

  // The Jacobian of Map: ds/dp and dt/dp (constant over space).
  const glm::dvec3& GradientS() const { return this->GradS; }
  const glm::dvec3& GradientT() const { return this->GradT; }

  // Unit normal i×j/|i×j|.
  const glm::dvec3& Normal() const { return this->UnitNormal; }

private:
  PlaneMapping() = default;

  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 AxisI{ 1.0, 0.0, 0.0 };
  glm::dvec3 AxisJ{ 0.0, 1.0, 0.0 };
  glm::dvec3 GradS{ 1.0, 0.0, 0.0 };
  glm::dvec3 GradT{ 0.0, 1.0, 0.0 };
  glm::dvec3 UnitNormal{ 0.0, 0.0, 1.0 };
};

} // namespace txk

#endif
