// Hypertextures (Perlin & Hoffert 1989): a density in [0, 1] made from a base density — a soft
// shape, a constant, or a density the caller supplies (e.g. a CT volume's own) — modulated by
// noise, then shaped by Perlin's bias and gain functions.
//
//   p'      = p − Displacement·turbulence(p)                 (fire: flames lick along Displacement)
//   base    = (1 − |p' − Center|/Radius)/Softness (ellipsoid; negative outside), BaseDensity
//             (Everywhere) or the given base density
//   d       = S(base + 4·NoiseAmplitude·(n(p) − mean n)),   n = fBm or turbulence, S = smoothstep
//             on [0, 1] for the ellipsoid, clamp to [0, 1] otherwise
//   density = Gain(DensityGain, Bias(DensityBias, d))
//
// The noise is band-limited with the footprint like txk::FractalNoise (an unresolved octave
// contributes its mean), so a coarse voxel grid gets a smooth, alias-free density.
//
// Every density is in [0, 1], never NaN: a NaN or infinite point gives 0, every finite point
// (up to ±1.8e308) and finite parameters of any size give a density, and the constructor clamps
// invalid parameters to the nearest usable value (NaN to the default).
#ifndef txk_Hypertexture_h
#define txk_Hypertexture_h

#include "txk/FractalNoise.h"

#include <glm/vec3.hpp>

#include <string>

namespace txk
{

// Perlin's bias: t^(ln b / ln ½); Bias(b, ½) = b, Bias(½, t) = t. t and b in [0, 1] (clamped
// into it; a NaN t counts as 0, a NaN b as ½).
double Bias(double b, double t);
// Perlin's gain: an S-curve (g > ½) or its inverse (g < ½) through (½, ½); Gain(½, t) = t
// (clamped like Bias; a NaN g counts as ½).
double Gain(double g, double t);

enum class HypertextureShape
{
  SoftSphere, // 1 inside (1 − Softness)·Radius, smooth fall to 0 at Radius (an ellipsoid with Scale)
  Everywhere  // BaseDensity everywhere (fog)
};

struct HypertextureParameters
{
  HypertextureShape Shape = HypertextureShape::SoftSphere;
  glm::dvec3 Center{ 0.0 };
  double Radius = 1.0;                 // > 0
  glm::dvec3 Scale{ 1.0, 1.0, 1.0 };   // ellipsoid semi-axes in Radius units, each > 0
  double Softness = 0.5;               // (0, 1]: fraction of the radius the edge falls over
  double BaseDensity = 0.5;            // [0, 1], for Everywhere
  double NoiseAmplitude = 0.6;         // >= 0 (at most 1e300 is used: more saturates anyway)
  bool Turbulent = false;              // modulate by turbulence (cloud puffs) instead of fBm
  glm::dvec3 Displacement{ 0.0 };      // turbulence displacement of the lookup (fire), finite
  double DensityGain = 0.5;            // [0, 1]
  double DensityBias = 0.5;            // (0, 1)
  FractalParameters Noise{ 5, 2.0, 0.5, 2.0 };
  std::string Validate() const;
};

class Hypertexture
{
public:
  Hypertexture(std::uint64_t seed, const HypertextureParameters& parameters);
  const HypertextureParameters& Parameters() const { return this->Params; }

  // The density of the parameters' own shape.
  double Density(const glm::dvec3& p, double footprint = 0.0) const;
  // The density with the caller's base density instead of the shape (clamped into [0, 1]; NaN
  // counts as 0).
  double Modulate(const glm::dvec3& p, double baseDensity, double footprint = 0.0) const;
  // The shape alone (no noise, no displacement).
  double ShapeDensity(const glm::dvec3& p) const;

private:
  // The base before noise: the ramp (1 − r)/Softness of the ellipsoid (negative outside), or
  // BaseDensity.
  double SignedShape(const glm::dvec3& p) const;
  double Finish(const glm::dvec3& p, double base, bool smooth, double footprint) const;

  HypertextureParameters Params;
  FractalNoise Noise;
  FractalNoise Flames;
  bool Displaced = false;
};

// Presets: a puffy cloud ball, a layer of fog filling space, and a fire ball with rising flames.
HypertextureParameters CloudPreset();
HypertextureParameters FogPreset();
HypertextureParameters FirePreset();

} // namespace txk

#endif
