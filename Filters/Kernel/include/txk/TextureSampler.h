// Texture lookups: every filter method of the lecture, plus anisotropic, EWA and exact area.
//
// Coordinates: texel i of a side of n texels covers u in [i/n, (i+1)/n) with its centre at
// (i + 0.5)/n. Coordinates stay in double until they are split into an integer texel index and a
// fraction, then wrapped (see WrapMode.h), so u = ±1e7 samples exactly the texel a small u does.
// Filter arithmetic is in float (EWA and Area weights in double where sums need it).
//
// Methods (L = levels, lod = LevelOfDetail with the options' rule and bias):
//  Point                    the texel containing uv on level 0 (footprint ignored)
//  Bilinear                 lerp of lerps of the 4 level-0 texels whose centres surround uv
//  MipNearestLevelPoint     Point on level round(lod)                       (lecture option 1)
//  MipBothLevelsPoint       Point on levels floor(lod) and floor(lod)+1, lerp by frac(lod)  (2)
//  MipNearestLevelBilinear  Bilinear on level round(lod)                    (3)
//  Trilinear                Bilinear on both adjacent levels, lerp by frac(lod)  (4)
//  Anisotropic              N = min(ceil(Major/Minor), MaxAnisotropy) trilinear probes with equal
//                           weights (a ratio within 1e-3 of an integer rounds down, so an isotropic
//                           footprint is exactly one trilinear probe), spaced evenly over the major
//                           axis (probe i at offset ((i+0.5)/N - 0.5)·Major along it, Major
//                           being the pixel's length along that axis), all at the LOD of
//                           max(Minor, Major/N) + bias: when the anisotropy is
//                           clamped the probes get wider instead of the footprint shorter.
//                           With Rule = LectureWidthBlend or AxisWidthBlend the probes' two
//                           levels are blended linearly in width (as those rules do; sharper),
//                           otherwise by log2(width). ProbeWeights = Gaussian instead puts
//                           2h+1 probes (h <= 64), at most `width` texels apart, over ±2.5 sigma
//                           with Gaussian weights (precomputed per h), sigma² = Major²/12 - 0.1·width²
//                           (the one-pixel box's variance less what the probes' own filter adds): the
//                           pixel filtered by a Gaussian of the box's variance. Where that gives
//                           h = 1, two equal probes at ±sigma' instead, sigma'² = Major²/12 -
//                           0.15·width² (one probe when sigma'² <= 0). On TxkTextureBenchmark's
//                           Gaussian reference (sigma = 1/sqrt(12) px) it scores 41.1 / 21.15 /
//                           42.4 dB on scenes a / b / c (box probes: 30.2 / 20.8 / 39.8) in 0.8-1.5
//                           times the box's time; on the box reference the box probes win (43.5
//                           against 30.4 dB on a).
//  EWA                      Heckbert's elliptical weighted average with the pixel filter mapped to
//                           texel space: a Gaussian of covariance J Jᵀ/12 (a screen-space Gaussian
//                           of the one-pixel box's variance, sigma = 1/sqrt(12) px; the minor axis
//                           widened to >= Major/MaxAnisotropy) plus the texel square's own 1/12
//                           texel² on each axis (the exact weight of a constant square is the
//                           Gaussian's integral over it), truncated at 3 sigma, shifted to reach 0
//                           there (its variance scaled to make up for the cut), renormalised. One
//                           level: the finest where the minor sigma
//                           spans >= 0.4 of its texels (LOD bias added). Magnified lookups are
//                           smooth with no holes and tend to the texel under uv (as the exact box
//                           average does) as the footprint shrinks. A Gaussian wider than the
//                           texture on both axes reads the 1x1 level (capped at sigma = 4 texels
//                           there: only the Border mode can tell). See TextureSampler.cpp for the
//                           measurements behind the constants.
//  Area                     the reference: the exact coverage-weighted average of the level-0
//                           texels under the footprint parallelogram (centre uv, edges dUVdx, dUVdy),
//                           by clipping it against every texel square it touches, with the wrap
//                           modes applied to the texel indices. A footprint of area below 1e-10
//                           texel² gives Bilinear. A footprint touching more than AreaMaxTexels
//                           texels is integrated on the finest mip level where it touches fewer.
//
// Bad input: NaN or infinite uv (or a Method outside the enum) gives the border colour. Footprints follow Footprint.h (NaN
// components count as 0; infinite footprints, and those too large for the ellipse math, give the
// coarsest level, i.e. the texture's average, filtered with the method's in-level filter). The
// Point and Bilinear methods ignore the footprint. The output is never NaN unless texels are.
#ifndef txk_TextureSampler_h
#define txk_TextureSampler_h

#include "txk/Footprint.h"
#include "txk/MipPyramid.h"
#include "txk/WrapMode.h"

#include <glm/vec2.hpp>

namespace txk
{

enum class FilterMethod
{
  Point,
  Bilinear,
  MipNearestLevelPoint,    // lecture option 1
  MipBothLevelsPoint,      // option 2: point sample both adjacent levels, lerp
  MipNearestLevelBilinear, // option 3
  Trilinear,               // option 4
  Anisotropic,             // several trilinear probes along the major axis (Feline-style)
  EWA,                     // Heckbert's elliptical weighted average, Gaussian weights
  Area,                    // exact box-weighted average of the texels under the footprint
};

// How the Anisotropic method weights its probes along the major axis.
enum class ProbeWeighting
{
  Box,      // equal weights over the pixel's extent (matches a box-filtered pixel)
  Gaussian, // Gaussian weights (matches a Gaussian-filtered pixel of the same variance)
};

struct SampleOptions
{
  FilterMethod Method = FilterMethod::Trilinear;
  WrapMode WrapU = WrapMode::Repeat;
  WrapMode WrapV = WrapMode::Repeat;
  float Border[4] = { 0, 0, 0, 0 };
  LodRule Rule = LodRule::LectureMaxAxis; // isotropic mip methods; Anisotropic: level blend
  double LodBias = 0;                     // added to every method's LOD (not Point/Bilinear/Area)
  int MaxAnisotropy = 16;                 // clamped to [1, 64]
  ProbeWeighting ProbeWeights = ProbeWeighting::Box; // Anisotropic only (see above)
};

// Area integrates at most this many texels of one level per lookup.
constexpr double AreaMaxTexels = 4194304.0;

// Writes pyramid.Level(0).Channels() floats to out. Thread-safe; allocates nothing once the
// levels it needs are built.
void Sample(const MipPyramid& pyramid, const SampleOptions& options, const glm::dvec2& uv,
  const Footprint& footprint, float* out);

} // namespace txk

#endif
