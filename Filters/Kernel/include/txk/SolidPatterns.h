// Wood and marble: solid textures built from fractal noise and a colour spline, band-limited.
//
// Both reduce to a pattern parameter t in [0, 1] that feeds a colour spline, and both bound the
// local frequency of their pattern from the analytic noise gradient (|∇(a + b)| <= |∇a| + |∇b|,
// so that it never cancels to zero at single points), so with a footprint f they
// fade the pattern to its mean colour (the average of the spline over one period of the pattern)
// as its wavelength falls from 4f to 2f — the same weight the noise octaves use
// (txk::OctaveWeight). Points are in texture units; footprint 0 is point sampling.
//
// No sample is NaN: every finite point (up to ±1.8e308) and finite parameters of any size give a
// colour in [0, 1] (where a ring or stripe count overflows, its fraction is taken as 0), a NaN or
// infinite point gives the faded sample (mean colour, parameter ½), and the constructors clamp
// invalid parameters to the nearest usable value.
#ifndef txk_SolidPatterns_h
#define txk_SolidPatterns_h

#include "txk/ColorSpline.h"
#include "txk/FractalNoise.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <string>

namespace txk
{

struct PatternSample
{
  glm::dvec4 Color{ 0.0, 0.0, 0.0, 1.0 }; // linear RGBA in [0, 1]
  double Parameter = 0.0;                 // t, faded to its mean as the colour is
};

// Growth rings around an axis: the distance r from the axis, perturbed by fBm
// (r' = r + RingNoise·RingSpacing·fBm(p)), gives the ring phase s = r'/RingSpacing; each ring
// rises smoothly from latewood (t = 0) to earlywood (t = 1) over 80 % of its width and falls
// back over the last 20 %. Grain: fine fBm stretched GrainStretch times along the axis darkens
// the colour by up to Grain.
struct WoodParameters
{
  glm::dvec3 Center{ 0.0 };          // a point on the ring axis
  glm::dvec3 Axis{ 0.0, 0.0, 1.0 };  // direction of the axis (any length > 0)
  double RingSpacing = 0.1;          // distance between rings, > 0
  double RingNoise = 0.5;            // perturbation amplitude in ring spacings, >= 0
  double Grain = 0.3;                // grain darkening in [0, 1]
  double GrainFrequency = 40.0;      // across the axis, > 0
  double GrainStretch = 10.0;        // grain is this many times longer along the axis, >= 1
  FractalParameters Noise{ 3, 2.0, 0.5, 1.5 }; // the ring perturbation
  std::string Validate() const;
};

class WoodPattern
{
public:
  WoodPattern(std::uint64_t seed, const WoodParameters& parameters, ColorSpline colors);
  PatternSample Evaluate(const glm::dvec3& p, double footprint = 0.0) const;
  // The ring profile t(x) for x = fract(s).
  static double RingProfile(double x);
  const glm::dvec4& MeanColor() const { return this->Mean; }

private:
  WoodParameters Params;
  glm::dvec3 UnitAxis;
  FractalNoise Perturbation;
  FractalNoise GrainNoise;
  ColorSpline Colors;
  glm::dvec4 Mean;
};

// Stripes: phase φ = 2π·StripeFrequency·(p·d̂) + Strength·turbulence(p), t = ½ + ½·sin φ.
struct MarbleParameters
{
  glm::dvec3 Direction{ 1.0, 0.0, 0.0 }; // across the stripes (any length > 0)
  double StripeFrequency = 1.0;          // stripes per unit along Direction, >= 0
  double Strength = 20.0;                // turbulence amplitude of the phase, radians, >= 0
  FractalParameters Noise{ 6, 2.0, 0.5, 1.0 }; // the turbulence
  std::string Validate() const;
};

class MarblePattern
{
public:
  MarblePattern(std::uint64_t seed, const MarbleParameters& parameters, ColorSpline colors);
  PatternSample Evaluate(const glm::dvec3& p, double footprint = 0.0) const;
  const glm::dvec4& MeanColor() const { return this->Mean; }

private:
  MarbleParameters Params;
  glm::dvec3 UnitDirection;
  FractalNoise Turbulence;
  ColorSpline Colors;
  glm::dvec4 Mean;
};

// Default colour splines (linear RGB): light/dark browns for wood (t = 0 latewood), white marble
// with grey-green veins (t = 0 vein core), a grey ramp, and fire (dark red to pale yellow) and
// cloud (blue-grey to white) ramps for densities.
ColorSpline DefaultWoodColors();
ColorSpline DefaultMarbleColors();
ColorSpline GreyRamp();
ColorSpline FireColors();
ColorSpline CloudColors();

} // namespace txk

#endif
