// Box (cube) mapping: a point maps to one of the six faces of an oriented box and to the (u,v)
// of that face inside a 3x2 texture atlas covering [0,1]².
//
// Atlas layout (u to the right, v up; each cell is 1/3 wide and 1/2 high):
//
//     v = 1   +------+------+------+
//             |  -X  |  -Y  |  -Z  |
//     v = 1/2 +------+------+------+
//             |  +X  |  +Y  |  +Z  |
//     v = 0   +------+------+------+
//           u = 0   1/3    2/3     1
//
// X, Y, Z are the box's own axes (AxisX, AxisY, AxisZ = AxisX × AxisY). Inside a cell the face is
// seen from outside the box and never mirrored: (a, b) in [0,1]² run along (T1, T2) with
// T1 × T2 = the outward normal:
//   +X: T1 = +Y, T2 = +Z     -X: T1 = -Y, T2 = +Z
//   +Y: T1 = -X, T2 = +Z     -Y: T1 = +X, T2 = +Z
//   +Z: T1 = +X, T2 = +Y     -Z: T1 = +X, T2 = -Y
// so the four side faces stand upright with +Z as their "up".
#ifndef txk_BoxMapping_h
#define txk_BoxMapping_h

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace txk
{

struct BoxFrame
{
  glm::dvec3 Center{ 0, 0, 0 };
  glm::dvec3 AxisX{ 1, 0, 0 }; // direction of the box's X axis (any length > 0)
  glm::dvec3 AxisY{ 0, 1, 0 }; // direction of Y (its part perpendicular to AxisX is used)
  glm::dvec3 Size{ 1, 1, 1 };  // edge lengths along X, Y, Z (all > 0)
};

// Faces in atlas order: the index of a face is its cell, column = index / 2, row = index % 2.
enum class BoxFace
{
  PlusX = 0,
  MinusX = 1,
  PlusY = 2,
  MinusY = 3,
  PlusZ = 4,
  MinusZ = 5
};

class BoxMapping
{
public:
  // Returns the mapping, or nothing with the reason in *error (NaN/infinite values, zero axis,
  // AxisY parallel to AxisX, or a size that is not positive).
  static std::optional<BoxMapping> Create(const BoxFrame& frame, std::string* error = nullptr);

  // Coordinates of p along the unit axes (X, Y, Z), relative to the centre.
  glm::dvec3 Local(const glm::dvec3& p) const;
  // The world point at local coordinates q.
  glm::dvec3 World(const glm::dvec3& q) const;

  // The face whose plane is nearest in the box's own scaled coordinates: the largest |q_k| / half_k.
  // Ties (edges, corners, the centre) go to the lower axis index, + before -.
  BoxFace FaceOf(const glm::dvec3& p) const;

  // Atlas (u, v) of p projected orthogonally onto the plane of the given face (p need not lie on it;
  // (a, b) are clamped to the face so the result always stays inside the face's cell).
  glm::dvec2 Map(const glm::dvec3& p, BoxFace face) const;
  // Atlas (u, v) of p on the face FaceOf(p).
  glm::dvec2 Map(const glm::dvec3& p) const { return this->Map(p, this->FaceOf(p)); }

  // The same without the clamping: the face's planar parameterization extended over its whole
  // plane, so a p beyond the face's edges gets (u, v) beyond its cell.
  glm::dvec2 MapUnclamped(const glm::dvec3& p, BoxFace face) const;

  // Atlas (u, v) of a point of the box's surface lying on face `from`, in the chart of face `to`,
  // the parameterization of `to` extended beyond its edges by unfolding the box: a point on a face
  // adjacent to `to` is turned about their shared edge into the plane of `to`, so its (a, b) leave
  // [0,1]² by its distance from that edge (in units of the edge lengths of `to`) and (u, v) leave
  // the cell of `to` by as much, on the side of the shared edge. Nothing is clamped; with
  // from == to this is Map(point, to) for a point on the face. A point on the opposite face (no
  // shared edge) takes its orthogonal projection onto the plane of `to`, inside the cell.
  glm::dvec2 MapUnfolded(const glm::dvec3& point, BoxFace from, BoxFace to) const;

  // Unit outward normal of a face.
  glm::dvec3 Normal(BoxFace face) const;

  glm::dvec3 Center() const { return this->Origin; }
  glm::dvec3 HalfSize() const { return this->Half; }
  const glm::dvec3& UnitAxis(int k) const { return this->Axes[k]; }

private:
  BoxMapping() = default;

  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Axes[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  glm::dvec3 Half{ 0.5 };
};

} // namespace txk

#endif
