// Environment maps in the latitude/longitude (equirectangular) layout: a direction, e.g. the
// reflected view ray or the normal itself, looked up in a texture that covers the whole sphere
// of directions.
//
// Convention (+Y up; the default view direction −Z is the image's centre):
//   longitude  phi   = atan2(x, −z) in [−pi, pi]        (−Z: 0, +X: pi/2, −X: −pi/2, +Z: ±pi)
//   latitude   theta = atan2(y, sqrt(x² + z²)) in [−pi/2, pi/2]
//   u = 0.5 + phi / (2 pi),   v = 0.5 + theta / pi
// So −Z maps to (0.5, 0.5), +X to (0.75, 0.5), −X to (0.25, 0.5), +Z to the seam u = 0 ≡ 1 (both
// occur, by the sign of x), +Y (the zenith) to v = 1, the image's top edge (row 0 is the bottom, as
// in TextureImage), −Y to v = 0. On the polar axis (x = z = 0) the longitude is undefined and u is
// taken as 0.5. The length of a direction does not matter.
//
// Seam and poles: lookups wrap u with Repeat (the columns u = 0 and u = 1 are neighbours) and clamp
// v (nothing lies beyond a pole), whatever the options passed in say. Footprints take u differences
// modulo 1, the shorter way round, so a spread of directions across the seam stays small.
//
// Bad input never gives NaN: a zero or non-finite direction (or normal for Reflect) has no uv and
// is looked up as the options' border colour.
#ifndef txk_EnvironmentMap_h
#define txk_EnvironmentMap_h

#include "txk/Footprint.h"
#include "txk/MipPyramid.h"
#include "txk/TextureSampler.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <optional>

namespace txk
{

// The mirror direction d − 2(d·n)n of d about the plane of normal n (normalized first). d keeps
// its length unless its components are all below 2^-1021 (4.5e-308) or reach 2^1022 (4.5e307):
// then the length changes by a power of two, so that the mirror image neither overflows nor goes
// subnormal, and the direction is as exact as for a unit d. A zero or non-finite d or n gives
// (0, 0, 0), which has no uv.
glm::dvec3 Reflect(const glm::dvec3& d, const glm::dvec3& n);

// The lat-long (u, v) of a direction (see above), u in [0, 1], v in [0, 1]; nothing for a zero or
// non-finite direction.
std::optional<glm::dvec2> LatLongUV(const glm::dvec3& direction);

// The unit direction of (u, v), the inverse of LatLongUV (u taken modulo 1, v clamped to [0, 1]);
// (0, 0, 0) for non-finite uv.
glm::dvec3 LatLongDirection(const glm::dvec2& uv);

// u1 − u0 taken modulo 1 into [−0.5, 0.5]: the shorter way round the seam (0 for non-finite input).
double LongitudeDifference(double u1, double u0);

// The footprint of a spread of directions around the one at uv, given by their lat-long uvs (the
// point's 1-ring, say): half the extent of the neighbours' uv relative to uv (uv itself included),
// with u differences from LongitudeDifference, as an axis-aligned footprint (dUVdx = (extent_u/2,
// 0), dUVdy = (0, extent_v/2)) — the rule of the surface-detail filters' vertex footprints.
// The u extent is then scaled by cos(latitude) at uv, the width of a texel row there relative to
// the equator: the footprint covers the spread's angle, not its longitudes. Near a pole a small
// spread covers every longitude, and the unscaled footprint (half the map wide) would make the
// isotropic mip methods read the map's average there; the scaled one reads the few rows near the
// pole, whose texels all point nearly the same way. Non-finite neighbours are skipped; a
// non-finite uv gives a zero footprint.
Footprint LatLongFootprint(const glm::dvec2& uv, const glm::dvec2* neighbours, std::size_t count);

// The options with the lat-long wrap modes: Repeat in u, Clamp in v.
SampleOptions LatLongSampleOptions(SampleOptions options);

// The environment's colour (pyramid.Level(0).Channels() floats to out) in the given direction,
// filtered with the options (wrap modes replaced by LatLongSampleOptions) over the footprint. A
// zero or non-finite direction gives the options' border colour.
void SampleEnvironment(const MipPyramid& environment, const SampleOptions& options,
  const glm::dvec3& direction, const Footprint& footprint, float* out);

} // namespace txk

#endif
