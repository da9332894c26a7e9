// A pixel's footprint in texture space and the level of detail (mip level) it asks for.
//
// dUVdx and dUVdy are the changes of (u, v) for one pixel step in screen x and y. Scaled by the
// texture size they give the texel-space Jacobian J = [ex ey], ex = (du/dx·w, dv/dx·h),
// ey = (du/dy·w, dv/dy·h). A pixel (1 x 1) maps to the parallelogram with edges ex, ey; the unit
// circle maps to the ellipse with semi-axes Major, Minor (the singular values of J) — the ellipse
// of Heckbert's EWA, and the axes anisotropic filtering works along.
//
// Bad derivatives: a NaN component counts as 0 (that direction gives no footprint), so a NaN
// footprint samples the finest level; an infinite component makes the footprint infinite, which
// selects the coarsest level (the texture's average). No function here returns NaN.
#ifndef txk_Footprint_h
#define txk_Footprint_h

#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace txk
{

struct Footprint
{
  glm::dvec2 dUVdx{ 0.0 };
  glm::dvec2 dUVdy{ 0.0 };
};

// How the isotropic mip methods turn a footprint into a width d in texels (LOD = log2(d)).
enum class LodRule
{
  // The lecture's rule, as in OpenGL: d = max(|ex|, |ey|), the longer of the two pixel edges.
  LectureMaxAxis,
  // d = Major, the longest extent of the footprint in any direction (rotation invariant, never
  // below LectureMaxAxis; blurs a little more for skewed footprints).
  MajorAxis,
  // d = sqrt(|det J|) = sqrt(Major·Minor), the side of the square of the footprint's area: sharper
  // under anisotropy, at the price of some aliasing along the major axis.
  AreaRoot,
  // The lecture's d, but the LOD's fraction is linear in d instead of in log2(d): for
  // d = m·2^k (m in [1, 2)) the LOD is k + (m - 1). Lerping level k (box width 2^k) and level k+1
  // (width 2^(k+1)) with weight t gives a filter of width (1-t)·2^k + t·2^(k+1), which is d
  // exactly for t = m - 1; t = log2(m) gives up to 6 % more (at m ≈ 1.44), i.e. extra blur
  // between levels. OpenImageIO's trilinear blends the same way (its d is the largest |component|
  // of the derivatives, which equals the lecture's d for axis-aligned footprints). A bias b scales d
  // by 2^b first. The nearest level rounds this LOD (k+1 from m >= 1.5).
  LectureWidthBlend,
  // d = the largest |component| of ex and ey (the longest extent of a pixel edge along a texel
  // axis, never above the lecture's d and up to √2 below it for rotated footprints), with the
  // width-linear blend of LectureWidthBlend: OpenImageIO's trilinear rule (TextureOpt's default
  // conservative_filter). It is sharper than the lecture's rule where that one over-blurs: the
  // level-k lookup is a 2^k box convolved with a bilinear tent of the same width, so it is wider
  // than 2^k, and a footprint rotated against the texel axes needs a mip box no wider than its
  // extent along each axis. Against TxkTextureBenchmark's box reference it is the most accurate
  // trilinear rule on scenes a (grazing checker, 22.20 dB; lecture 21.44, LectureWidthBlend 21.80)
  // and b (zone plate, 20.25 dB; lecture 19.89), equal to OpenImageIO's trilinear there; on the
  // rotated photo c AreaRoot is sharper still (35.50 against 34.00 dB) but aliases on a (20.33).
  AxisWidthBlend,
};

// The footprint with NaN components replaced by 0.
Footprint SanitizeFootprint(const Footprint& footprint);

// Texel-space edges ex, ey of a (sanitized) footprint for a width x height texture.
void TexelEdges(const Footprint& footprint, int width, int height, glm::dvec2& ex, glm::dvec2& ey);

// The footprint ellipse in texel space (image of the unit circle under J).
struct FootprintAxes
{
  glm::dvec2 MajorDirection{ 1.0, 0.0 }; // unit vector in texel space
  double Major = 0.0;                    // semi-axis lengths in texels, Major >= Minor >= 0
  double Minor = 0.0;
  bool Finite() const
  {
    return std::isfinite(this->Major) && std::isfinite(this->Minor) &&
      std::isfinite(this->MajorDirection.x) && std::isfinite(this->MajorDirection.y);
  }
};

// The ellipse {J p : |p| = 1} before its axes are normalised: its semi-axes are the square roots
// of the eigenvalues of M = J Jᵀ. What the anisotropic lookups need of it costs one root here
// (Major/Minor = Large/Det needs no other); EllipseAxes takes the rest.
struct EllipseShape
{
  double Large = 0.0;        // the large eigenvalue of M, Major²
  double Det = 0.0;          // |det J| = Major · Minor
  glm::dvec2 Direction{ 1.0, 0.0 }; // along the major axis, not normalised (never (0, 0))
  bool Finite() const { return std::isfinite(this->Large); }
};

inline EllipseShape EllipseShapeOf(const glm::dvec2& ex, const glm::dvec2& ey)
{
  EllipseShape shape;
  const double m00 = ex.x * ex.x + ey.x * ey.x;
  const double m01 = ex.x * ex.y + ey.x * ey.y;
  const double m11 = ex.y * ex.y + ey.y * ey.y;
  const double half = 0.5 * (m00 - m11);
  const double root = std::sqrt(half * half + m01 * m01);
  shape.Large = 0.5 * (m00 + m11) + root;
  if (!std::isfinite(root))
  {
    shape.Large = std::numeric_limits<double>::infinity();
    return shape;
  }
  // The small eigenvalue would cancel; det(M) = det(J)² does not.
  shape.Det = std::abs(ex.x * ey.y - ex.y * ey.x);
  // Eigenvector of the large eigenvalue; (half + root, m01) is (0, 0) only when M is a multiple
  // of the identity, where any direction will do.
  if (half >= 0.0)
  {
    if (half + root > 0.0 || m01 != 0.0)
    {
      shape.Direction = glm::dvec2{ half + root, m01 };
    }
  }
  else
  {
    shape.Direction = glm::dvec2{ m01, root - half };
  }
  return shape;
}

// v / |v| for v != (0, 0), also when v's components underflow when squared.
inline glm::dvec2 UnitVector(glm::dvec2 v)
{
  double n = std::sqrt(v.x * v.x + v.y * v.y);
  if (!(n > 0.0))
  {
    const double largest = std::max(std::abs(v.x), std::abs(v.y));
    v = glm::dvec2{ v.x / largest, v.y / largest };
    n = std::sqrt(v.x * v.x + v.y * v.y);
  }
  return v * (1.0 / n);
}

// Inline: the EWA lookups call it once per sample.
inline FootprintAxes EllipseAxes(const glm::dvec2& ex, const glm::dvec2& ey)
{
  FootprintAxes axes;
  const EllipseShape shape = EllipseShapeOf(ex, ey);
  if (!shape.Finite())
  {
    axes.Major = axes.Minor = std::numeric_limits<double>::infinity();
    return axes;
  }
  axes.Major = std::sqrt(shape.Large);
  axes.Minor = axes.Major > 0.0 ? std::min(shape.Det / axes.Major, axes.Major) : 0.0;
  axes.MajorDirection = UnitVector(shape.Direction);
  return axes;
}
FootprintAxes EllipseAxes(const Footprint& footprint, int width, int height);

// The width d in texels that a rule gives (may be +inf; never NaN).
double FootprintWidth(const Footprint& footprint, int width, int height, LodRule rule);

// log2(d) + bias, clamped to [0, MipLevelCount(width, height) - 1]: zero derivatives give 0,
// infinite ones the coarsest level.
double LevelOfDetail(
  const Footprint& footprint, int width, int height, LodRule rule, double bias);

} // namespace txk

#endif
