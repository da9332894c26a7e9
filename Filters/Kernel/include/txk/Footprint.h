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
  bool Finite() const;
};
FootprintAxes EllipseAxes(const glm::dvec2& ex, const glm::dvec2& ey);
FootprintAxes EllipseAxes(const Footprint& footprint, int width, int height);

// The width d in texels that a rule gives (may be +inf; never NaN).
double FootprintWidth(const Footprint& footprint, int width, int height, LodRule rule);

// log2(d) + bias, clamped to [0, MipLevelCount(width, height) - 1]: zero derivatives give 0,
// infinite ones the coarsest level.
double LevelOfDetail(
  const Footprint& footprint, int width, int height, LodRule rule, double bias);

} // namespace txk

#endif
