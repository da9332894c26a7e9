// Two-stage texture mapping (Bier & Sloan 1986): the texture is first put on a simple intermediate
// surface (plane, cylinder, sphere or box) with its canonical mapping, then every object point is
// carried to a point of the intermediate surface by one of four projections, and takes that
// point's texture coordinates.
//
// IntermediateSurface holds the intermediate's geometry and its canonical mapping:
//   plane    -> PlaneMapping (infinite plane through O spanned by i, j)
//   cylinder -> CylinderMapping, radius R (infinite along its axis: the mapping's Height only
//               scales v, it does not cap the cylinder)
//   sphere   -> SphereMapping, radius R
//   box      -> BoxMapping (closed box, 3x2 atlas)
// TwoStageProjector carries object points to it.
#ifndef txk_IntermediateSurface_h
#define txk_IntermediateSurface_h

#include "txk/BoxMapping.h"
#include "txk/CylinderMapping.h"
#include "txk/PlaneMapping.h"
#include "txk/SphereMapping.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace txk
{

enum class IntermediateShape
{
  Plane,
  Cylinder,
  Sphere,
  Box
};

// A point of the intermediate surface.
struct SurfaceHit
{
  double T = 0.0;             // distance along the (normalised) ray; 0 for closest points
  glm::dvec3 Point{ 0.0 };    // on the surface
  BoxFace Face = BoxFace::PlusX; // the face hit (box only)
};

class IntermediateSurface
{
public:
  static IntermediateSurface FromPlane(const PlaneMapping& plane);
  // nullopt with *error when the radius is not positive and finite.
  static std::optional<IntermediateSurface> FromCylinder(
    const CylinderMapping& cylinder, double radius, std::string* error = nullptr);
  static std::optional<IntermediateSurface> FromSphere(
    const SphereMapping& sphere, double radius, std::string* error = nullptr);
  static IntermediateSurface FromBox(const BoxMapping& box);

  IntermediateShape Shape() const { return this->Kind; }

  // The nearest hit with T >= 0 of the ray origin + T·direction/|direction|: for a ray starting
  // outside a closed surface the entry point, for one starting inside (sphere, cylinder, box) the
  // exit point, and T = 0 for a ray starting on the surface. Tangent rays touch (one hit).
  // Nothing for a miss, a zero or non-finite direction, and rays parallel to a plane or to the
  // cylinder's axis (to within 64 machine epsilons of the unit direction: closer to parallel
  // than that the hit is rounding noise and would land arbitrarily far away).
  std::optional<SurfaceHit> Intersect(const glm::dvec3& origin, const glm::dvec3& direction) const;

  // The point of the surface whose normal passes through p (the orthogonal projection):
  // plane: foot of the perpendicular; cylinder: radial projection at the same height; sphere:
  // central projection; box: the nearest point of the box's surface (for p outside near an edge or
  // corner that is the clamped edge/corner point, on the face p is farthest outside of).
  // Where the projection is not unique it is documented, not NaN: a point on the cylinder's axis
  // goes to the Reference side (theta = Theta0), the sphere's centre to the point on the
  // Reference direction (theta = Theta0, phi = pi/2).
  SurfaceHit ClosestPoint(const glm::dvec3& p) const;

  // Unit outward normal of the surface at a point on it (plane: i×j; cylinder: radial; sphere:
  // from the centre; box: of hit.Face). Off the surface it is the normal at ClosestPoint's
  // direction; at the cylinder axis / sphere centre it is the Reference direction.
  glm::dvec3 Normal(const SurfaceHit& hit) const;

  // Second stage: texture coordinates of a surface point from the canonical mapping.
  glm::dvec2 Map(const SurfaceHit& hit) const;

  // True when the surface point is a pole of the sphere (u undefined there).
  bool IsPole(const SurfaceHit& hit) const;

  // u advance over one turn for the periodic mappings (cylinder, sphere), 0 for plane and box.
  double UPeriod() const;

  // The mappings (only the one of Shape() is set).
  const std::optional<PlaneMapping>& Plane() const { return this->PlaneMap; }
  const std::optional<CylinderMapping>& Cylinder() const { return this->CylinderMap; }
  const std::optional<SphereMapping>& Sphere() const { return this->SphereMap; }
  const std::optional<BoxMapping>& Box() const { return this->BoxMap; }
  double Radius() const { return this->R; }

private:
  IntermediateSurface() = default;

  IntermediateShape Kind = IntermediateShape::Plane;
  std::optional<PlaneMapping> PlaneMap;
  std::optional<CylinderMapping> CylinderMap;
  std::optional<SphereMapping> SphereMap;
  std::optional<BoxMapping> BoxMap;
  double R = 1.0;
};

// The four ways of the lecture to carry an object point to the intermediate surface.
enum class TwoStageProjection
{
  ObjectNormal,       // along the object's normal at the point (both ways, nearest hit)
  IntermediateNormal, // along the intermediate surface's normal (IntermediateSurface::ClosestPoint)
  CentroidRay,        // along the ray from the object's centroid through the point
  ReflectedRay        // along the view ray from ViewPoint reflected about the object normal
};

struct ProjectedPoint
{
  SurfaceHit Hit;
  glm::dvec2 UV{ 0.0 };
  bool Missed = false; // the projection's ray missed: Hit is ClosestPoint(p) instead
  bool Pole = false;   // Hit is a sphere pole
};

class TwoStageProjector
{
public:
  // centroid is used by CentroidRay, viewPoint by ReflectedRay.
  TwoStageProjector(const IntermediateSurface& surface, TwoStageProjection projection,
    const glm::dvec3& centroid = glm::dvec3(0.0), const glm::dvec3& viewPoint = glm::dvec3(0.0));

  // Carries object point p with object normal n (any length; only ObjectNormal and ReflectedRay
  // read it) to the intermediate surface and maps it. A ray that misses (or cannot be cast: zero
  // or non-finite normal, p at the centroid or at the view point) falls back to IntermediateNormal
  // and sets Missed, so the result is always finite for finite input.
  ProjectedPoint Project(const glm::dvec3& p, const glm::dvec3& n) const;

  // The ray-cast part alone: nothing when the projection's ray misses.
  std::optional<SurfaceHit> Cast(const glm::dvec3& p, const glm::dvec3& n) const;

  const IntermediateSurface& Surface() const { return this->Target; }

private:
  IntermediateSurface Target;
  TwoStageProjection Mode;
  glm::dvec3 Centroid;
  glm::dvec3 ViewPoint;
};

} // namespace txk

#endif
