#include "txk/SurfaceDetail.h"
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

bool IsFinite(const glm::dvec2& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y);
}

// Two unit vectors completing the unit vector n to a right-handed orthonormal basis.
void AnyPerpendicularPair(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b)
{
  const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  t = glm::normalize(axis - n * glm::dot(axis, n));
  b = glm::cross(n, t);
}

bool IsFinite(const Footprint& footprint)
{
  return IsFinite(footprint.dUVdx) && IsFinite(footprint.dUVdy);
}

} // namespace

TangentFrame TriangleTangentFrame(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
  const glm::dvec2& uv0, const glm::dvec2& uv1, const glm::dvec2& uv2)
{
  TangentFrame frame;
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
  if (!IsFinite(e1) || !IsFinite(e2) || !IsFinite(d1) || !IsFinite(d2))
  {
    return frame;
  }
  const double det = d1.x * d2.y - d2.x * d1.y;
  const double uvScale = glm::length(d1) * glm::length(d2);
  const double area = glm::length(glm::cross(e1, e2));
  const double edgeScale = glm::length(e1) * glm::length(e2);
  if (!(std::abs(det) > 1e-12 * uvScale) || !(area > 1e-12 * edgeScale))
  {
    return frame; // no uv area or no world area: no frame
  }
  // [d1 d2]⁻¹ = [[d2.y, −d2.x], [−d1.y, d1.x]] / det.
  frame.dPdu = (e1 * d2.y - e2 * d1.y) / det;
  frame.dPdv = (e2 * d1.x - e1 * d2.x) / det;
  frame.Valid = IsFinite(frame.dPdu) && IsFinite(frame.dPdv);
  if (!frame.Valid)
  {
    frame.dPdu = frame.dPdv = glm::dvec3(0.0);
  }
  return frame;
}

double Handedness(const glm::dvec3& n, const glm::dvec3& dPdu, const glm::dvec3& dPdv)
{
  return glm::dot(glm::cross(dPdu, dPdv), n) < 0.0 ? -1.0 : 1.0;
}

TangentBasis OrthonormalTangentBasis(
  const glm::dvec3& n, const glm::dvec3& dPdu, const glm::dvec3& dPdv)
{
  TangentBasis basis;
  basis.N = detail::UnitVector(n);
  if (basis.N == glm::dvec3(0.0))
  {
    return basis;
  }
  AnyPerpendicularPair(basis.N, basis.T, basis.B);
  if (!IsFinite(dPdu) || !IsFinite(dPdv))
  {
    return basis;
  }
  const glm::dvec3 tangential = dPdu - basis.N * glm::dot(dPdu, basis.N);
  // A dP/du (nearly) parallel to n has no usable tangential direction.
  if (!(glm::length(tangential) > 1e-9 * glm::length(dPdu)))
  {
    return basis;
  }
  basis.T = detail::UnitVector(tangential);
  basis.B = Handedness(basis.N, dPdu, dPdv) * glm::cross(basis.N, basis.T);
  basis.Valid = true;
  return basis;
}

double SampleHeight(
  const MipPyramid& heights, const SampleOptions& options, const glm::dvec2& uv, const Footprint& footprint)
{
  if (!IsFinite(uv))
  {
    return 0.0;
  }
  float texel[4];
  Sample(heights, options, uv, footprint, texel);
  return texel[0];
}

HeightGradient SampleHeightGradient(
  const MipPyramid& heights, const SampleOptions& options, const glm::dvec2& uv, const Footprint& footprint)
{
  HeightGradient gradient;
  const Footprint clean = SanitizeFootprint(footprint);
  if (!IsFinite(uv) || !IsFinite(clean))
  {
    return gradient;
  }
  const TextureImage& level0 = heights.Level(0);
  const double texelU = 1.0 / level0.Width(), texelV = 1.0 / level0.Height();
  const double stepU =
    std::max(0.5 * (std::abs(clean.dUVdx.x) + std::abs(clean.dUVdy.x)), texelU);
  const double stepV =
    std::max(0.5 * (std::abs(clean.dUVdx.y) + std::abs(clean.dUVdy.y)), texelV);
  float plusU[4], minusU[4], plusV[4], minusV[4];
  Sample(heights, options, { uv.x + stepU, uv.y }, clean, plusU);
  Sample(heights, options, { uv.x - stepU, uv.y }, clean, minusU);
  Sample(heights, options, { uv.x, uv.y + stepV }, clean, plusV);
  Sample(heights, options, { uv.x, uv.y - stepV }, clean, minusV);
  const double dHdu = (static_cast<double>(plusU[0]) - minusU[0]) / (2.0 * stepU);
  const double dHdv = (static_cast<double>(plusV[0]) - minusV[0]) / (2.0 * stepV);
  if (std::isfinite(dHdu) && std::isfinite(dHdv))
  {
    gradient.dHdu = dHdu;
    gradient.dHdv = dHdv;
  }
  return gradient;
}

glm::dvec3 BumpNormal(const glm::dvec3& n, const glm::dvec3& dPdu, const glm::dvec3& dPdv,
  double dHdu, double dHdv)
{
  const glm::dvec3 unit = detail::UnitVector(n);
  if (unit == glm::dvec3(0.0) || !IsFinite(dPdu) || !IsFinite(dPdv) || !std::isfinite(dHdu) ||
    !std::isfinite(dHdv))
  {
    return unit;
  }
  const double d = glm::dot(glm::cross(dPdu, dPdv), unit);
  if (!(std::abs(d) > 1e-12 * glm::length(dPdu) * glm::length(dPdv)) || !std::isfinite(d))
  {
    return unit;
  }
  const glm::dvec3 offset =
    (dHdu * glm::cross(unit, dPdv) - dHdv * glm::cross(unit, dPdu)) / d;
  const glm::dvec3 perturbed = detail::UnitVector(unit + offset);
  return perturbed == glm::dvec3(0.0) ? unit : perturbed;
}

glm::dvec3 BumpMappedNormal(const MipPyramid& heights, const SampleOptions& options,
  const glm::dvec2& uv, const Footprint& footprint, const glm::dvec3& n, const glm::dvec3& dPdu,
  const glm::dvec3& dPdv, double scale)
{
  if (!std::isfinite(scale))
  {
    return detail::UnitVector(n);
  }
  const HeightGradient g = SampleHeightGradient(heights, options, uv, footprint);
  return BumpNormal(n, dPdu, dPdv, scale * g.dHdu, scale * g.dHdv);
}

glm::dvec3 DecodeTangentNormal(const float rgb[3])
{
  const glm::dvec3 decoded{ 2.0 * rgb[0] - 1.0, 2.0 * rgb[1] - 1.0, 2.0 * rgb[2] - 1.0 };
  if (!IsFinite(decoded) || !(glm::length(decoded) > 1e-6))
  {
    return { 0.0, 0.0, 1.0 };
  }
  return glm::normalize(decoded);
}

glm::dvec3 NormalMappedNormal(const glm::dvec3& n, const glm::dvec3& dPdu, const glm::dvec3& dPdv,
  const glm::dvec3& tangentNormal)
{
  const TangentBasis basis = OrthonormalTangentBasis(n, dPdu, dPdv);
  if (!basis.Valid || !IsFinite(tangentNormal))
  {
    return basis.N;
  }
  const glm::dvec3 world =
    detail::UnitVector(basis.T * tangentNormal.x + basis.B * tangentNormal.y + basis.N * tangentNormal.z);
  return world == glm::dvec3(0.0) ? basis.N : world;
}

glm::dvec3 SampleNormalMap(const MipPyramid& normals, const SampleOptions& options,
  const glm::dvec2& uv, const Footprint& footprint, const glm::dvec3& n, const glm::dvec3& dPdu,
  const glm::dvec3& dPdv)
{
  if (normals.Level(0).Channels() < 3 || !IsFinite(uv) || !IsFinite(SanitizeFootprint(footprint)))
  {
    return detail::UnitVector(n);
  }
  float texel[4];
  Sample(normals, options, uv, footprint, texel);
  return NormalMappedNormal(n, dPdu, dPdv, DecodeTangentNormal(texel));
}

glm::dvec3 Displace(const glm::dvec3& p, const glm::dvec3& n, double h, double scale, double midLevel)
{
  const glm::dvec3 unit = detail::UnitVector(n);
  const double offset = scale * (h - midLevel);
  if (!IsFinite(p) || unit == glm::dvec3(0.0) || !std::isfinite(offset))
  {
    return p;
  }
  return p + offset * unit;
}

} // namespace txk
