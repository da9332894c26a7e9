// Fractal sums of gradient noise: fBm (signed) and turbulence (sum of |noise|), with band limiting.
//
// Octave k (k = 0 .. Octaves−1) is the noise at p·Frequency·Lacunarity^k, weighted Gain^k, and
// shifted by a per-octave offset so that the octaves' lattices (and their zeros) do not line up.
// Both sums are divided by Σ Gain^k: fBm stays in [-1, 1], turbulence in [0, 1].
//
// Band limiting (the procedural analogue of mip-mapping): an octave's wavelength is
// NoiseWavelength/(Frequency·Lacunarity^k), i.e. two lattice cells, where gradient noise has
// most of its energy (its spectrum peaks near half a cycle per cell). With a sample footprint f > 0 (same units as p) the octave
// is weighted by OctaveWeight(wavelength / f), which is 1 down to 4 footprints per wavelength and
// falls smoothly to 0 at 2; a faded octave is replaced by its mean (0 for fBm, E|noise| for
// turbulence), which is what an average over the footprint converges to. Octaves past the first
// fully faded one are not evaluated at all. f = 0 is point sampling (every octave at weight 1).
#ifndef txk_FractalNoise_h
#define txk_FractalNoise_h

#include "txk/GradientNoise.h"

#include <string>

namespace txk
{

struct FractalParameters
{
  int Octaves = 5;         // 1 .. MaxOctaves
  double Lacunarity = 2.0; // frequency ratio between octaves, > 1
  double Gain = 0.5;       // amplitude ratio between octaves, in (0, 1]
  double Frequency = 1.0;  // of octave 0, > 0

  static constexpr int MaxOctaves = 16;
  // The highest octave's frequency at most: the gradient it scales (a few units) stays finite.
  static constexpr double MaxFrequency = 1e300;
  // Empty when usable, else which parameter is wrong and why.
  std::string Validate() const;
  // The nearest usable parameters (NaN becomes the default).
  FractalParameters Clamped() const;
};

// The wavelength of gradient noise in lattice cells, for band limiting.
constexpr double NoiseWavelength = 2.0;

// Weight of a detail with `wavelengthPerFootprint` = wavelength / footprint: smoothstep from 0 at
// 2 to 1 at 4; +inf (footprint 0) gives 1.
double OctaveWeight(double wavelengthPerFootprint);

// Band-limit weight for a wavelength and footprint (footprint <= 0 or NaN: 1).
double BandLimitWeight(double wavelength, double footprint);

class FractalNoise
{
public:
  FractalNoise(GradientNoise noise, const FractalParameters& parameters);
  FractalNoise(std::uint64_t seed, const FractalParameters& parameters)
    : FractalNoise(GradientNoise(seed), parameters)
  {
  }

  const FractalParameters& Parameters() const { return this->Params; }
  const GradientNoise& Noise() const { return this->Base; }

  double FBm(const glm::dvec3& p, double footprint = 0.0) const;
  NoiseSample FBmWithGradient(const glm::dvec3& p, double footprint = 0.0) const;
  double Turbulence(const glm::dvec3& p, double footprint = 0.0) const;
  NoiseSample TurbulenceWithGradient(const glm::dvec3& p, double footprint = 0.0) const;

  // How many octaves a footprint evaluates (partly or fully); Octaves for footprint 0.
  int OctavesEvaluated(double footprint) const;

  // Mean of Turbulence over space (for fading the whole sum, e.g. colour fallbacks).
  double TurbulenceMean() const { return this->Base.MeanAbsoluteValue(); }

private:
  template <bool Turbulent, bool WithGradient>
  NoiseSample Sum(const glm::dvec3& p, double footprint) const;

  GradientNoise Base;
  FractalParameters Params;
  double Normalization = 1.0;
};

} // namespace txk

#endif
