#include "txk/BoxMapping.h"
#include "PowerOfTwo.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace txk
{

namespace
{
bool IsFinite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

struct FaceAxes
{
  int Axis;    // 0, 1, 2
  double Sign; // +1 or -1: which side of the box
  int T1;      // local axis along a, with its sign
  double S1;
  int T2; // local axis along b, with its sign
  double S2;
};

// See the table in BoxMapping.h.
constexpr FaceAxes Faces[6] = {
  { 0, +1, 1, +1, 2, +1 }, // +X
  { 0, -1, 1, -1, 2, +1 }, // -X
  { 1, +1, 0, -1, 2, +1 }, // +Y
  { 1, -1, 0, +1, 2, +1 }, // -Y
  { 2, +1, 0, +1, 1, +1 }, // +Z
  { 2, -1, 0, +1, 1, -1 }, // -Z
};
} // namespace

std::optional<BoxMapping> BoxMapping::Create(const BoxFrame& frame, std::string* error)
{
  auto fail = [error](const char* why) -> std::optional<BoxMapping> {
    if (error)
    {
      *error = why;
    }
    return std::nullopt;
  };
  if (!IsFinite(frame.Center) || !IsFinite(frame.AxisX) || !IsFinite(frame.AxisY) ||
    !IsFinite(frame.Size))
  {
    return fail("the box centre, an axis or the size has a NaN or infinite component");
  }
  if (frame.AxisX == glm::dvec3(0.0) || frame.AxisY == glm::dvec3(0.0))
  {
    return fail("a box axis has zero length");
  }
  if (!(frame.Size.x > 0.0) || !(frame.Size.y > 0.0) || !(frame.Size.z > 0.0))
  {
    return fail("the box size must be positive along every axis");
  }
  const glm::dvec3 x = detail::UnitVector(frame.AxisX);
  const glm::dvec3 yDirection = detail::UnitVector(frame.AxisY);
  const glm::dvec3 yPerpendicular = yDirection - glm::dot(yDirection, x) * x;
  if (!(glm::length(yPerpendicular) > 1e-12))
  {
    return fail("the box's Y axis is parallel to its X axis");
  }
  BoxMapping m;
  m.Origin = frame.Center;
  m.Axes[0] = x;
  m.Axes[1] = glm::normalize(yPerpendicular);
  m.Axes[2] = glm::cross(m.Axes[0], m.Axes[1]);
  m.Half = 0.5 * frame.Size;
  if (error)
  {
    error->clear();
  }
  return m;
}

glm::dvec3 BoxMapping::Local(const glm::dvec3& p) const
{
  const glm::dvec3 d = p - this->Origin;
  return { glm::dot(d, this->Axes[0]), glm::dot(d, this->Axes[1]), glm::dot(d, this->Axes[2]) };
}

glm::dvec3 BoxMapping::World(const glm::dvec3& q) const
{
  return this->Origin + q.x * this->Axes[0] + q.y * this->Axes[1] + q.z * this->Axes[2];
}

BoxFace BoxMapping::FaceOf(const glm::dvec3& p) const
{
  const glm::dvec3 q = this->Local(p);
  int best = 0;
  double bestRatio = -1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double ratio = std::abs(q[k]) / this->Half[k];
    if (ratio > bestRatio)
    {
      bestRatio = ratio;
      best = k;
    }
  }
  return static_cast<BoxFace>(2 * best + (q[best] < 0.0 ? 1 : 0));
}

glm::dvec2 BoxMapping::MapUnclamped(const glm::dvec3& p, BoxFace face) const
{
  return this->MapUnfolded(p, face, face);
}

glm::dvec2 BoxMapping::Map(const glm::dvec3& p, BoxFace face) const
{
  const glm::dvec3 q = this->Local(p);
  const int index = static_cast<int>(face);
  const FaceAxes& f = Faces[index];
  const double a = std::clamp(0.5 * (f.S1 * q[f.T1] / this->Half[f.T1] + 1.0), 0.0, 1.0);
  const double b = std::clamp(0.5 * (f.S2 * q[f.T2] / this->Half[f.T2] + 1.0), 0.0, 1.0);
  const int column = index / 2;
  const int row = index % 2;
  return { (column + a) / 3.0, (row + b) / 2.0 };
}

glm::dvec2 BoxMapping::MapUnfolded(const glm::dvec3& point, BoxFace from, BoxFace to) const
{
  glm::dvec3 q = this->Local(point);
  const FaceAxes& target = Faces[static_cast<int>(to)];
  const FaceAxes& source = Faces[static_cast<int>(from)];
  if (source.Axis != target.Axis)
  {
    // Distance of the point from the shared edge, measured on its own face, becomes the distance
    // beyond that edge in the target's plane.
    const int k = target.Axis;
    const int j = source.Axis;
    const double distance = std::max(0.0, this->Half[k] - target.Sign * q[k]);
    q[k] = target.Sign * this->Half[k];
    q[j] = source.Sign * (this->Half[j] + distance);
  }
  const int index = static_cast<int>(to);
  const double a = 0.5 * (target.S1 * q[target.T1] / this->Half[target.T1] + 1.0);
  const double b = 0.5 * (target.S2 * q[target.T2] / this->Half[target.T2] + 1.0);
  return { (index / 2 + a) / 3.0, (index % 2 + b) / 2.0 };
}

glm::dvec3 BoxMapping::Normal(BoxFace face) const
{
  const FaceAxes& f = Faces[static_cast<int>(face)];
  return f.Sign * this->Axes[f.Axis];
}

} // namespace txk
