#include "txk/IntermediateSurface.h"

#include "PowerOfTwo.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace txk
{

namespace
{
bool IsFinite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Unit vector of v, or nothing for zero or non-finite v; scaled first so that tiny or huge
// lengths neither underflow nor overflow.
std::optional<glm::dvec3> UnitOf(const glm::dvec3& v)
{
  if (!IsFinite(v))
  {
    return std::nullopt;
  }
  const double m = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  if (!(m > 0.0))
  {
    return std::nullopt;
  }
  const glm::dvec3 s = v / m;
  return s / glm::length(s);
}

// The power of two that brings a radius near 1 where its square (or the squares of coordinates
// of its size) would overflow or vanish, else 0. Scaling by it is exact, so results in between
// keep their bits.
int RadiusExponent(double radius)
{
  return radius >= 0x1p-400 && radius <= 0x1p400 ? 0 : -std::ilogb(radius);
}

// Unit directions whose component across a plane's normal (or across a cylinder's axis) is below
// this are parallel to it: such a component is rounding noise of the direction, and a hit computed
// from it would land arbitrarily far away.
constexpr double ParallelTolerance = 64.0 * std::numeric_limits<double>::epsilon();

// Smallest root t >= 0 of a·t² + 2b·t + c = 0 (a > 0), computed without cancellation.
std::optional<double> NearestNonNegativeRoot(double a, double b, double c)
{
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0 || !std::isfinite(discriminant))
  {
    return std::nullopt;
  }
  const double q = -(b + std::copysign(std::sqrt(discriminant), b));
  double t0, t1;
  if (q == 0.0) // b == 0 and discriminant == 0, so c == 0: a double root at 0
  {
    t0 = t1 = 0.0;
  }
  else
  {
    t0 = q / a;
    t1 = c / q;
  }
  if (t0 > t1)
  {
    std::swap(t0, t1);
  }
  if (t0 >= 0.0)
  {
    return t0;
  }
  if (t1 >= 0.0)
  {
    return t1;
  }
  return std::nullopt;
}

// The cylinder's and sphere's right-handed frame (E1, E2, Axis) in world space.
struct AxesOf
{
  glm::dvec3 E1, E2, E3;
  glm::dvec3 ToWorld(const glm::dvec3& origin, const glm::dvec3& q) const
  {
    return origin + q.x * E1 + q.y * E2 + q.z * E3;
  }
  glm::dvec3 ToLocalDirection(const glm::dvec3& d) const
  {
    return { glm::dot(d, E1), glm::dot(d, E2), glm::dot(d, E3) };
  }
};

template <typename MappingT>
AxesOf FrameAxes(const MappingT& mapping, const glm::dvec3& axis)
{
  const glm::dvec3 e1 = mapping.UnitReference();
  return { e1, glm::cross(axis, e1), axis };
}
} // namespace

IntermediateSurface IntermediateSurface::FromPlane(const PlaneMapping& plane)
{
  IntermediateSurface s;
  s.Kind = IntermediateShape::Plane;
  s.PlaneMap = plane;
  return s;
}

std::optional<IntermediateSurface> IntermediateSurface::FromCylinder(
  const CylinderMapping& cylinder, double radius, std::string* error)
{
  if (!(radius > 0.0) || !std::isfinite(radius))
  {
    if (error)
    {
      *error = "the cylinder radius must be positive and finite";
    }
    return std::nullopt;
  }
  IntermediateSurface s;
  s.Kind = IntermediateShape::Cylinder;
  s.CylinderMap = cylinder;
  s.R = radius;
  return s;
}

std::optional<IntermediateSurface> IntermediateSurface::FromSphere(
  const SphereMapping& sphere, double radius, std::string* error)
{
  if (!(radius > 0.0) || !std::isfinite(radius))
  {
    if (error)
    {
      *error = "the sphere radius must be positive and finite";
    }
    return std::nullopt;
  }
  IntermediateSurface s;
  s.Kind = IntermediateShape::Sphere;
  s.SphereMap = sphere;
  s.R = radius;
  return s;
}

IntermediateSurface IntermediateSurface::FromBox(const BoxMapping& box)
{
  IntermediateSurface s;
  s.Kind = IntermediateShape::Box;
  s.BoxMap = box;
  return s;
}

std::optional<SurfaceHit> IntermediateSurface::Intersect(
  const glm::dvec3& origin, const glm::dvec3& direction) const
{
  const auto unit = UnitOf(direction);
  if (!unit || !IsFinite(origin))
  {
    return std::nullopt;
  }
  const glm::dvec3 d = *unit;
  switch (this->Kind)
  {
    case IntermediateShape::Plane:
    {
      const glm::dvec3 n = this->PlaneMap->Normal();
      const double along = glm::dot(d, n);
      // Signed height of the origin above the plane, relative to a point of the plane.
      const double height = glm::dot(origin - this->PlaneMap->Position({ 0.0, 0.0 }), n);
      if (std::abs(along) <= ParallelTolerance)
      {
        return std::nullopt;
      }
      const double t = -height / along;
      if (!(t >= 0.0) || !std::isfinite(t))
      {
        return std::nullopt;
      }
      // Drop the remaining height so the hit lies on the plane up to rounding of the origin.
      const glm::dvec3 point = origin + t * d;
      SurfaceHit hit;
      hit.T = t;
      hit.Point = point - glm::dot(point - this->PlaneMap->Position({ 0.0, 0.0 }), n) * n;
      return hit;
    }
    case IntermediateShape::Cylinder:
    {
      const CylinderMapping& c = *this->CylinderMap;
      const AxesOf axes = FrameAxes(c, c.UnitAxis());
      // In units of about the radius (see RadiusExponent): the quadratic squares coordinates.
      const int exponent = RadiusExponent(this->R);
      const double r = std::ldexp(this->R, exponent);
      const glm::dvec3 q = detail::ScaledByPowerOfTwo(c.Local(origin), exponent);
      const glm::dvec3 e = axes.ToLocalDirection(d);
      const double a = e.x * e.x + e.y * e.y;
      if (!(std::sqrt(a) > ParallelTolerance))
      {
        return std::nullopt; // parallel to the axis
      }
      const auto t = NearestNonNegativeRoot(a, q.x * e.x + q.y * e.y, (q.x - r) * (q.x + r) + q.y * q.y);
      if (!t)
      {
        return std::nullopt;
      }
      glm::dvec3 local = q + *t * e;
      // Put the hit exactly at radius R (rounding moves it off by a few ulps otherwise).
      const double rho = std::hypot(local.x, local.y);
      if (rho > 0.0)
      {
        local.x *= r / rho;
        local.y *= r / rho;
      }
      SurfaceHit hit;
      hit.T = std::ldexp(*t, -exponent);
      hit.Point = axes.ToWorld(c.Base(), detail::ScaledByPowerOfTwo(local, -exponent));
      return hit;
    }
    case IntermediateShape::Sphere:
    {
      const SphereMapping& s = *this->SphereMap;
      const AxesOf axes = FrameAxes(s, s.UnitPolarAxis());
      const int exponent = RadiusExponent(this->R); // as for the cylinder
      const double r = std::ldexp(this->R, exponent);
      const glm::dvec3 q = detail::ScaledByPowerOfTwo(s.Local(origin), exponent);
      const glm::dvec3 e = axes.ToLocalDirection(d);
      const auto t = NearestNonNegativeRoot(glm::dot(e, e), glm::dot(q, e), glm::dot(q, q) - r * r);
      if (!t)
      {
        return std::nullopt;
      }
      glm::dvec3 local = q + *t * e;
      const double length = glm::length(local);
      if (length > 0.0)
      {
        local *= r / length;
      }
      SurfaceHit hit;
      hit.T = std::ldexp(*t, -exponent);
      hit.Point = axes.ToWorld(s.Center(), detail::ScaledByPowerOfTwo(local, -exponent));
      return hit;
    }
    case IntermediateShape::Box:
    {
      // Slabs in the box's own frame.
      const BoxMapping& box = *this->BoxMap;
      const glm::dvec3 q = box.Local(origin);
      const glm::dvec3 e{ glm::dot(d, box.UnitAxis(0)), glm::dot(d, box.UnitAxis(1)),
        glm::dot(d, box.UnitAxis(2)) };
      const glm::dvec3 h = box.HalfSize();
      double tNear = -std::numeric_limits<double>::infinity();
      double tFar = std::numeric_limits<double>::infinity();
      int faceNear = -1, faceFar = -1;
      for (int k = 0; k < 3; ++k)
      {
        if (e[k] == 0.0)
        {
          if (std::abs(q[k]) > h[k])
          {
            return std::nullopt; // parallel to this slab and outside it
          }
          continue;
        }
        const double tMinus = (-h[k] - q[k]) / e[k];
        const double tPlus = (h[k] - q[k]) / e[k];
        // Moving in +e[k] the ray enters through the - face and leaves through the + face.
        const double tEnter = e[k] > 0.0 ? tMinus : tPlus;
        const double tExit = e[k] > 0.0 ? tPlus : tMinus;
        const int faceEnter = 2 * k + (e[k] > 0.0 ? 1 : 0);
        const int faceExit = 2 * k + (e[k] > 0.0 ? 0 : 1);
        if (tEnter > tNear)
        {
          tNear = tEnter;
          faceNear = faceEnter;
        }
        if (tExit < tFar)
        {
          tFar = tExit;
          faceFar = faceExit;
        }
      }
      if (tNear > tFar || tFar < 0.0)
      {
        return std::nullopt;
      }
      const bool entering = tNear >= 0.0;
      const double t = entering ? tNear : tFar;
      const int face = entering ? faceNear : faceFar;
      glm::dvec3 local = q + t * e;
      // On the face exactly, and inside its rectangle despite rounding.
      const int axis = face / 2;
      for (int k = 0; k < 3; ++k)
      {
        local[k] = std::clamp(local[k], -h[k], h[k]);
      }
      local[axis] = (face % 2 == 0) ? h[axis] : -h[axis];
      SurfaceHit hit;
      hit.T = t;
      hit.Point = box.World(local);
      hit.Face = static_cast<BoxFace>(face);
      return hit;
    }
  }
  return std::nullopt;
}

SurfaceHit IntermediateSurface::ClosestPoint(const glm::dvec3& p) const
{
  SurfaceHit hit;
  switch (this->Kind)
  {
    case IntermediateShape::Plane:
    {
      const glm::dvec3 n = this->PlaneMap->Normal();
      hit.Point = p - glm::dot(p - this->PlaneMap->Position({ 0.0, 0.0 }), n) * n;
      break;
    }
    case IntermediateShape::Cylinder:
    {
      const CylinderMapping& c = *this->CylinderMap;
      const AxesOf axes = FrameAxes(c, c.UnitAxis());
      glm::dvec3 q = c.Local(p);
      const double rho = std::hypot(q.x, q.y);
      if (rho > 0.0 && !c.IsOnAxis(p))
      {
        q.x *= this->R / rho;
        q.y *= this->R / rho;
      }
      else
      {
        q.x = this->R; // documented choice: the Reference side
        q.y = 0.0;
      }
      hit.Point = axes.ToWorld(c.Base(), q);
      break;
    }
    case IntermediateShape::Sphere:
    {
      const SphereMapping& s = *this->SphereMap;
      const AxesOf axes = FrameAxes(s, s.UnitPolarAxis());
      glm::dvec3 q = s.Local(p);
      const int exponent = RadiusExponent(this->R); // |q| squares its coordinates
      const double r = std::ldexp(glm::length(detail::ScaledByPowerOfTwo(q, exponent)), -exponent);
      // The centre up to the rounding of p - Center.
      const double scale = std::max({ std::abs(p.x), std::abs(p.y), std::abs(p.z) }) +
        std::max({ std::abs(s.Center().x), std::abs(s.Center().y), std::abs(s.Center().z) });
      if (r > 1e-12 * scale && r > 0.0)
      {
        q *= this->R / r;
      }
      else
      {
        q = { this->R, 0.0, 0.0 }; // documented choice: the Reference direction
      }
      hit.Point = axes.ToWorld(s.Center(), q);
      break;
    }
    case IntermediateShape::Box:
    {
      const BoxMapping& box = *this->BoxMap;
      glm::dvec3 q = box.Local(p);
      const glm::dvec3 h = box.HalfSize();
      // Signed distance outside each slab (negative inside).
      int axis = 0;
      double best = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
      {
        const double outside = std::abs(q[k]) - h[k];
        if (outside > best)
        {
          best = outside;
          axis = k;
        }
      }
      // Inside: the face with the least distance is the one whose slab margin is largest
      // (least negative), which is the same rule. Outside: the farthest-out slab.
      const bool negative = q[axis] < 0.0;
      for (int k = 0; k < 3; ++k)
      {
        q[k] = std::clamp(q[k], -h[k], h[k]);
      }
      q[axis] = negative ? -h[axis] : h[axis];
      hit.Point = box.World(q);
      hit.Face = static_cast<BoxFace>(2 * axis + (negative ? 1 : 0));
      break;
    }
  }
  return hit;
}

glm::dvec3 IntermediateSurface::Normal(const SurfaceHit& hit) const
{
  switch (this->Kind)
  {
    case IntermediateShape::Plane:
      return this->PlaneMap->Normal();
    case IntermediateShape::Cylinder:
    {
      const CylinderMapping& c = *this->CylinderMap;
      const AxesOf axes = FrameAxes(c, c.UnitAxis());
      const glm::dvec3 q = c.Local(hit.Point);
      const auto radial = UnitOf(q.x * axes.E1 + q.y * axes.E2);
      return radial && !c.IsOnAxis(hit.Point) ? *radial : axes.E1;
    }
    case IntermediateShape::Sphere:
    {
      const SphereMapping& s = *this->SphereMap;
      const auto radial = UnitOf(hit.Point - s.Center());
      return radial ? *radial : s.UnitReference();
    }
    case IntermediateShape::Box:
      return this->BoxMap->Normal(hit.Face);
  }
  return glm::dvec3(0.0, 0.0, 1.0);
}

glm::dvec2 IntermediateSurface::Map(const SurfaceHit& hit) const
{
  switch (this->Kind)
  {
    case IntermediateShape::Plane:
      return this->PlaneMap->Map(hit.Point);
    case IntermediateShape::Cylinder:
      return this->CylinderMap->Map(hit.Point);
    case IntermediateShape::Sphere:
      return this->SphereMap->Map(hit.Point);
    case IntermediateShape::Box:
      return this->BoxMap->Map(hit.Point, hit.Face);
  }
  return glm::dvec2(0.0);
}

bool IntermediateSurface::IsPole(const SurfaceHit& hit) const
{
  return this->Kind == IntermediateShape::Sphere && this->SphereMap->IsAtPole(hit.Point);
}

double IntermediateSurface::UPeriod() const
{
  switch (this->Kind)
  {
    case IntermediateShape::Cylinder:
      return this->CylinderMap->UPeriod();
    case IntermediateShape::Sphere:
      return this->SphereMap->UPeriod();
    default:
      return 0.0;
  }
}

TwoStageProjector::TwoStageProjector(const IntermediateSurface& surface, TwoStageProjection projection,
  const glm::dvec3& centroid, const glm::dvec3& viewPoint)
  : Target(surface)
  , Mode(projection)
  , Centroid(centroid)
  , ViewPoint(viewPoint)
{
}

std::optional<SurfaceHit> TwoStageProjector::Cast(const glm::dvec3& p, const glm::dvec3& n) const
{
  switch (this->Mode)
  {
    case TwoStageProjection::ObjectNormal:
    {
      const auto forward = this->Target.Intersect(p, n);
      const auto backward = this->Target.Intersect(p, -n);
      if (forward && backward)
      {
        return backward->T < forward->T ? backward : forward;
      }
      return forward ? forward : backward;
    }
    case TwoStageProjection::IntermediateNormal:
      return this->Target.ClosestPoint(p);
    case TwoStageProjection::CentroidRay:
      return this->Target.Intersect(this->Centroid, p - this->Centroid);
    case TwoStageProjection::ReflectedRay:
    {
      const auto view = UnitOf(p - this->ViewPoint);
      const auto normal = UnitOf(n);
      if (!view || !normal)
      {
        return std::nullopt;
      }
      const glm::dvec3 reflected = *view - 2.0 * glm::dot(*view, *normal) * *normal;
      return this->Target.Intersect(p, reflected);
    }
  }
  return std::nullopt;
}

ProjectedPoint TwoStageProjector::Project(const glm::dvec3& p, const glm::dvec3& n) const
{
  ProjectedPoint result;
  if (auto hit = this->Cast(p, n))
  {
    result.Hit = *hit;
  }
  else
  {
    result.Hit = this->Target.ClosestPoint(p);
    result.Missed = true;
  }
  result.UV = this->Target.Map(result.Hit);
  result.Pole = this->Target.IsPole(result.Hit);
  return result;
}

} // namespace txk
