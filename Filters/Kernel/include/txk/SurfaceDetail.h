// Surface detail from image textures: bump maps (Blinn), tangent-space normal maps and
// displacement maps. Pure functions over positions, normals and a mip-mapped texture.
//
// Conventions:
//  - u grows to the right of the texture and v upwards (row 0 is the bottom, as in TextureImage).
//  - Height grows outwards, along the given normal n: a larger texel value is a bump, not a dent.
//  - dP/du and dP/dv are the surface's derivatives with respect to the texture coordinates. For
//    texture coordinates laid out counter-clockwise seen from n ("right-handed", (dP/du × dP/dv)·n
//    > 0) the tangent frame is T = dP/du, B = dP/dv; a mirrored layout (clockwise, negative
//    handedness) flips B.
//
// Bump mapping: the surface displaced by a height h(u, v) along the unit normal n, P' = P + h·n,
// has (ignoring h times the curvature, as Blinn does) dP'/du = dP/du + h_u·n and
// dP'/dv = dP/dv + h_v·n, so
//     dP'/du × dP'/dv = dP/du × dP/dv + h_u·(n × dP/dv) − h_v·(n × dP/du).
// Dividing by D = (dP/du × dP/dv)·n (signed: negative for a mirrored layout, whose cross product
// points inwards) keeps the result on n's side:
//     n' = normalize(n + (h_u·(n × dP/dv) − h_v·(n × dP/du)) / D),
// which is n minus the surface gradient of h (h_u·∇u + h_v·∇v, with ∇u = (dP/dv × n)/D and
// ∇v = (n × dP/du)/D). On the plane P = (a·u, b·v, 0) this is the exact normal
// (−h_u/a, −h_v/b, 1)/|…| of the height field z = h(x/a, y/b). Only the tangential parts of dP/du
// and dP/dv matter, so vertex normals need not be perpendicular to them.
//
// Bad input never gives NaN: a non-finite or zero n gives (0, 0, 0); a non-finite or degenerate
// frame (|D| below 1e-12·|dP/du|·|dP/dv|, or either zero), non-finite uv, footprint or height
// derivatives give normalize(n), the unperturbed normal.
#ifndef txk_SurfaceDetail_h
#define txk_SurfaceDetail_h

#include "txk/Footprint.h"
#include "txk/MipPyramid.h"
#include "txk/TextureSampler.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace txk
{

// dP/du and dP/dv of one triangle, constant over it.
struct TangentFrame
{
  glm::dvec3 dPdu{ 0.0 };
  glm::dvec3 dPdv{ 0.0 };
  // False (and both vectors 0) for a triangle whose texture coordinates span no area
  // (|det| <= 1e-12 · |uv1 − uv0| · |uv2 − uv0|), whose positions span none (the same test on the
  // edges' cross product), or that has non-finite input: such triangles define no frame.
  bool Valid = false;
};

// With e1 = p1 − p0, e2 = p2 − p0, d1 = uv1 − uv0, d2 = uv2 − uv0 the triangle satisfies
// [e1 e2] = [dP/du dP/dv]·[d1 d2], so [dP/du dP/dv] = [e1 e2]·[d1 d2]⁻¹ by the 2x2 inverse.
// Edges are taken relative to p0 and uv0, so far-from-origin triangles lose no precision.
TangentFrame TriangleTangentFrame(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
  const glm::dvec2& uv0, const glm::dvec2& uv1, const glm::dvec2& uv2);

// The handedness of a frame relative to n: +1 when (dP/du × dP/dv)·n >= 0, else −1.
double Handedness(const glm::dvec3& n, const glm::dvec3& dPdu, const glm::dvec3& dPdv);

// An orthonormal tangent basis: N = normalize(n), T = dP/du made perpendicular to N (Gram-Schmidt)
// and normalized, B = handedness·(N × T). Valid is false (and T, B any orthonormal pair
// perpendicular to N) when dP/du is zero, parallel to n or non-finite; N is (0, 0, 0) and Valid
// false when n is zero or non-finite.
struct TangentBasis
{
  glm::dvec3 T{ 1.0, 0.0, 0.0 };
  glm::dvec3 B{ 0.0, 1.0, 0.0 };
  glm::dvec3 N{ 0.0, 0.0, 1.0 };
  bool Valid = false;
};
TangentBasis OrthonormalTangentBasis(
  const glm::dvec3& n, const glm::dvec3& dPdu, const glm::dvec3& dPdv);

// Height derivatives per unit of u and v (in texel-value units).
struct HeightGradient
{
  double dHdu = 0.0;
  double dHdv = 0.0;
};

// Channel 0 of the texture, filtered with the options at uv for the footprint (0 for non-finite
// uv, whatever the border colour).
double SampleHeight(
  const MipPyramid& heights, const SampleOptions& options, const glm::dvec2& uv, const Footprint& footprint);

// h_u and h_v by central differences of Sample (channel 0) at the footprint's scale: the step
// along u is δu = max(extent_u / 2, 1 texel), extent_u = |du/dx| + |du/dy| of the (sanitized)
// footprint, likewise for v, and every one of the four lookups is filtered with the footprint
// itself. A minified lookup thus differentiates a mip level as wide as the footprint, so bumps
// finer than the footprint fade instead of aliasing. A 1x1 texture gives (0, 0); non-finite uv or
// an infinite footprint gives (0, 0).
HeightGradient SampleHeightGradient(
  const MipPyramid& heights, const SampleOptions& options, const glm::dvec2& uv, const Footprint& footprint);

// Blinn's perturbed normal (see above) for height derivatives in world units per unit of u and v.
glm::dvec3 BumpNormal(const glm::dvec3& n, const glm::dvec3& dPdu, const glm::dvec3& dPdv,
  double dHdu, double dHdv);

// BumpNormal for the height texture's gradient at uv, heights scaled by `scale` (world units per
// unit texel value).
glm::dvec3 BumpMappedNormal(const MipPyramid& heights, const SampleOptions& options,
  const glm::dvec2& uv, const Footprint& footprint, const glm::dvec3& n, const glm::dvec3& dPdu,
  const glm::dvec3& dPdv, double scale);

// A tangent-space normal from a normal-map texel: RGB in [0, 1] are data (never sRGB-decoded),
// mapped to 2·c − 1 in [−1, 1] and renormalized. A texel that decodes to (nearly) zero length or is
// non-finite gives (0, 0, 1), the unperturbed normal.
glm::dvec3 DecodeTangentNormal(const float rgb[3]);

// The world normal T·x + B·y + N·z of a decoded tangent-space normal (x, y, z) in the orthonormal
// basis of n, dP/du, dP/dv (OrthonormalTangentBasis). An invalid basis gives normalize(n).
glm::dvec3 NormalMappedNormal(const glm::dvec3& n, const glm::dvec3& dPdu, const glm::dvec3& dPdv,
  const glm::dvec3& tangentNormal);

// The normal map's texel (channels 0..2, filtered with the options and footprint) at uv, decoded and
// mapped to world space. A texture of fewer than 3 channels, non-finite uv or footprint give normalize(n).
glm::dvec3 SampleNormalMap(const MipPyramid& normals, const SampleOptions& options,
  const glm::dvec2& uv, const Footprint& footprint, const glm::dvec3& n, const glm::dvec3& dPdu,
  const glm::dvec3& dPdv);

// Displacement: p' = p + scale·(h − midLevel)·normalize(n). Non-finite input, or a zero n,
// leaves p unchanged.
glm::dvec3 Displace(const glm::dvec3& p, const glm::dvec3& n, double h, double scale, double midLevel);

} // namespace txk

#endif
