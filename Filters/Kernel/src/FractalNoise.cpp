#include "txk/FractalNoise.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace txk
{

std::string FractalParameters::Validate() const
{
  std::ostringstream error;
  if (this->Octaves < 1 || this->Octaves > MaxOctaves)
  {
    error << "Octaves is " << this->Octaves << "; it must be in 1.." << MaxOctaves << '.';
  }
  else if (!(this->Lacunarity > 1.0) || !std::isfinite(this->Lacunarity))
  {
    error << "Lacunarity is " << this->Lacunarity << "; it must be finite and > 1.";
  }
  else if (!(this->Gain > 0.0 && this->Gain <= 1.0))
  {
    error << "Gain is " << this->Gain << "; it must be in (0, 1].";
  }
  else if (!(this->Frequency > 0.0) || !std::isfinite(this->Frequency))
  {
    error << "Frequency is " << this->Frequency << "; it must be finite and > 0.";
  }
  else if (!(this->Frequency * std::pow(this->Lacunarity, this->Octaves - 1) <= MaxFrequency))
  {
    error << "Frequency x Lacunarity^(Octaves-1) exceeds " << MaxFrequency
          << " (the noise gradient would overflow).";
  }
  return error.str();
}

FractalParameters FractalParameters::Clamped() const
{
  FractalParameters c = *this;
  const FractalParameters defaults;
  c.Octaves = std::clamp(c.Octaves, 1, MaxOctaves);
  c.Lacunarity = std::isfinite(c.Lacunarity) ? std::clamp(c.Lacunarity, 1.0 + 1e-6, 1e3) : defaults.Lacunarity;
  c.Gain = c.Gain == c.Gain ? std::clamp(c.Gain, 1e-6, 1.0) : defaults.Gain;
  c.Frequency = std::isfinite(c.Frequency) ? std::clamp(c.Frequency, 1e-300, MaxFrequency) : defaults.Frequency;
  while (c.Octaves > 1 && !(c.Frequency * std::pow(c.Lacunarity, c.Octaves - 1) <= MaxFrequency))
  {
    --c.Octaves;
  }
  return c;
}

double OctaveWeight(double wavelengthPerFootprint)
{
  if (!(wavelengthPerFootprint > 2.0)) // also NaN
  {
    return 0.0;
  }
  if (wavelengthPerFootprint >= 4.0)
  {
    return 1.0;
  }
  const double t = 0.5 * (wavelengthPerFootprint - 2.0);
  return t * t * (3.0 - 2.0 * t);
}

double BandLimitWeight(double wavelength, double footprint)
{
  if (!(footprint > 0.0))
  {
    return 1.0;
  }
  return OctaveWeight(wavelength / footprint);
}

FractalNoise::FractalNoise(GradientNoise noise, const FractalParameters& parameters)
  : Base(std::move(noise))
  , Params(parameters.Clamped())
{
  double sum = 0.0, amplitude = 1.0;
  for (int k = 0; k < this->Params.Octaves; ++k)
  {
    sum += amplitude;
    amplitude *= this->Params.Gain;
  }
  this->Normalization = 1.0 / sum;
}

namespace
{
// Per-octave lattice offsets: irrational-looking, fixed, so the octaves' lattices never coincide.
inline glm::dvec3 OctaveOffset(int k)
{
  return glm::dvec3(0.6180339887 * k, 0.4142135624 * k + 0.3, 0.7320508076 * k + 0.7) * 17.0;
}
} // namespace

template <bool Turbulent, bool WithGradient>
NoiseSample FractalNoise::Sum(const glm::dvec3& p, double footprint) const
{
  NoiseSample result;
  const double meanAbs = this->Base.MeanAbsoluteValue();
  double frequency = this->Params.Frequency, amplitude = 1.0;
  for (int k = 0; k < this->Params.Octaves; ++k)
  {
    const double weight = BandLimitWeight(NoiseWavelength / frequency, footprint);
    if (weight <= 0.0)
    {
      // This and every finer octave are unresolved: they contribute their mean.
      if (Turbulent)
      {
        double rest = 0.0;
        for (int j = k; j < this->Params.Octaves; ++j)
        {
          rest += amplitude;
          amplitude *= this->Params.Gain;
        }
        result.Value += rest * meanAbs;
      }
      break;
    }
    const glm::dvec3 q = p * frequency + OctaveOffset(k);
    NoiseSample octave;
    if (WithGradient)
    {
      octave = this->Base.EvaluateWithGradient(q);
    }
    else
    {
      octave.Value = this->Base.Evaluate(q);
    }
    if (Turbulent)
    {
      const double sign = octave.Value < 0.0 ? -1.0 : 1.0;
      result.Value += amplitude * (weight * std::abs(octave.Value) + (1.0 - weight) * meanAbs);
      if (WithGradient)
      {
        result.Gradient += (amplitude * weight * sign * frequency) * octave.Gradient;
      }
    }
    else
    {
      result.Value += amplitude * weight * octave.Value;
      if (WithGradient)
      {
        result.Gradient += (amplitude * weight * frequency) * octave.Gradient;
      }
    }
    frequency *= this->Params.Lacunarity;
    amplitude *= this->Params.Gain;
  }
  result.Value *= this->Normalization;
  result.Gradient *= this->Normalization;
  return result;
}

double FractalNoise::FBm(const glm::dvec3& p, double footprint) const
{
  return this->Sum<false, false>(p, footprint).Value;
}

NoiseSample FractalNoise::FBmWithGradient(const glm::dvec3& p, double footprint) const
{
  return this->Sum<false, true>(p, footprint);
}

double FractalNoise::Turbulence(const glm::dvec3& p, double footprint) const
{
  return this->Sum<true, false>(p, footprint).Value;
}

NoiseSample FractalNoise::TurbulenceWithGradient(const glm::dvec3& p, double footprint) const
{
  return this->Sum<true, true>(p, footprint);
}

int FractalNoise::OctavesEvaluated(double footprint) const
{
  double frequency = this->Params.Frequency;
  for (int k = 0; k < this->Params.Octaves; ++k)
  {
    if (BandLimitWeight(NoiseWavelength / frequency, footprint) <= 0.0)
    {
      return k;
    }
    frequency *= this->Params.Lacunarity;
  }
  return this->Params.Octaves;
}

} // namespace txk
