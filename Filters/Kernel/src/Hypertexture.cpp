#include "txk/Hypertexture.h"

#include "PowerOfTwo.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace txk
{

double Bias(double b, double t)
{
  // std::clamp passes NaN through, and pow would spread it.
  t = t == t ? std::clamp(t, 0.0, 1.0) : 0.0;
  b = b == b ? std::clamp(b, 1e-6, 1.0 - 1e-6) : 0.5;
  if (t <= 0.0)
  {
    return 0.0;
  }
  return std::pow(t, std::log(b) / std::log(0.5));
}

double Gain(double g, double t)
{
  t = t == t ? std::clamp(t, 0.0, 1.0) : 0.0;
  g = g == g ? std::clamp(g, 0.0, 1.0) : 0.5;
  return t < 0.5 ? 0.5 * Bias(1.0 - g, 2.0 * t) : 1.0 - 0.5 * Bias(1.0 - g, 2.0 - 2.0 * t);
}

namespace
{
bool FiniteVector(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The largest NoiseAmplitude used: 4·amplitude·noise stays finite.
constexpr double MaxNoiseAmplitude = 1e300;
} // namespace

std::string HypertextureParameters::Validate() const
{
  std::ostringstream error;
  if (!FiniteVector(this->Center) || !FiniteVector(this->Displacement))
  {
    error << "The hypertexture Center and Displacement must be finite.";
  }
  else if (!(this->Radius > 0.0) || !std::isfinite(this->Radius))
  {
    error << "Radius is " << this->Radius << "; it must be finite and > 0.";
  }
  else if (!(this->Scale.x > 0.0 && this->Scale.y > 0.0 && this->Scale.z > 0.0) ||
    !FiniteVector(this->Scale))
  {
    error << "Every Scale component must be finite and > 0.";
  }
  else if (!(this->Softness > 0.0 && this->Softness <= 1.0))
  {
    error << "Softness is " << this->Softness << "; it must be in (0, 1].";
  }
  else if (!(this->BaseDensity >= 0.0 && this->BaseDensity <= 1.0))
  {
    error << "BaseDensity is " << this->BaseDensity << "; it must be in [0, 1].";
  }
  else if (!(this->NoiseAmplitude >= 0.0) || !std::isfinite(this->NoiseAmplitude))
  {
    error << "NoiseAmplitude is " << this->NoiseAmplitude << "; it must be finite and >= 0.";
  }
  else if (!(this->DensityGain >= 0.0 && this->DensityGain <= 1.0))
  {
    error << "DensityGain is " << this->DensityGain << "; it must be in [0, 1].";
  }
  else if (!(this->DensityBias > 0.0 && this->DensityBias < 1.0))
  {
    error << "DensityBias is " << this->DensityBias << "; it must be in (0, 1).";
  }
  else
  {
    return this->Noise.Validate();
  }
  return error.str();
}

Hypertexture::Hypertexture(std::uint64_t seed, const HypertextureParameters& parameters)
  : Params(parameters)
  , Noise(seed, parameters.Noise)
  , Flames(MixBits(seed + 0x666c616dULL), FractalParameters{ 4, 2.0, 0.5, parameters.Noise.Frequency })
{
  auto& p = this->Params;
  if (!FiniteVector(p.Center))
  {
    p.Center = glm::dvec3(0.0);
  }
  if (!FiniteVector(p.Displacement))
  {
    p.Displacement = glm::dvec3(0.0);
  }
  p.Radius = std::isfinite(p.Radius) && p.Radius > 0.0 ? p.Radius : 1.0;
  for (int c = 0; c < 3; ++c)
  {
    p.Scale[c] = std::isfinite(p.Scale[c]) && p.Scale[c] > 0.0 ? p.Scale[c] : 1.0;
  }
  p.Softness = p.Softness == p.Softness ? std::clamp(p.Softness, 1e-6, 1.0) : 0.5;
  p.BaseDensity = p.BaseDensity == p.BaseDensity ? std::clamp(p.BaseDensity, 0.0, 1.0) : 0.5;
  // Capped so that 4·NoiseAmplitude·noise stays finite (a larger one saturates the density anyway).
  p.NoiseAmplitude =
    std::isfinite(p.NoiseAmplitude) ? std::clamp(p.NoiseAmplitude, 0.0, MaxNoiseAmplitude) : 0.0;
  p.DensityGain = p.DensityGain == p.DensityGain ? std::clamp(p.DensityGain, 0.0, 1.0) : 0.5;
  p.DensityBias = p.DensityBias == p.DensityBias ? std::clamp(p.DensityBias, 0.0, 1.0) : 0.5;
  this->Displaced = detail::OverflowFreeLength(p.Displacement) > 0.0;
}

double Hypertexture::SignedShape(const glm::dvec3& p) const
{
  const auto& params = this->Params;
  if (params.Shape == HypertextureShape::Everywhere)
  {
    return params.BaseDensity;
  }
  // At a quarter of its size, p − Center cannot overflow; divided by Scale and Radius in turn
  // (their product can overflow) it is finite or infinite (far outside), never NaN.
  const glm::dvec3 quarter = (0.25 * p - 0.25 * params.Center) / params.Scale / params.Radius;
  // 1 at (1 − Softness)·Radius, 0 on the surface, negative outside: far from the ball no noise
  // can lift the density above 0, so no stray puffs appear in empty space.
  return (1.0 - 4.0 * detail::OverflowFreeLength(quarter)) / params.Softness;
}

namespace
{
double SmoothUnit(double x)
{
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}
} // namespace

double Hypertexture::ShapeDensity(const glm::dvec3& p) const
{
  if (!FiniteVector(p))
  {
    return 0.0;
  }
  const double s = this->SignedShape(p);
  return this->Params.Shape == HypertextureShape::Everywhere ? s : SmoothUnit(s);
}

double Hypertexture::Finish(const glm::dvec3& p, double base, bool smooth, double footprint) const
{
  const auto& params = this->Params;
  double modulation = 0.0;
  if (params.NoiseAmplitude > 0.0)
  {
    modulation = params.Turbulent
      ? this->Noise.Turbulence(p, footprint) - this->Noise.TurbulenceMean()
      : this->Noise.FBm(p, footprint);
  }
  // fBm has a standard deviation of about 0.13; scale by 4 so NoiseAmplitude 1 is a strong
  // modulation of order one density unit.
  const double sum = base + 4.0 * params.NoiseAmplitude * modulation;
  const double d = smooth ? SmoothUnit(sum) : std::clamp(sum, 0.0, 1.0);
  return Gain(params.DensityGain, Bias(params.DensityBias, d));
}

double Hypertexture::Density(const glm::dvec3& p, double footprint) const
{
  if (!FiniteVector(p))
  {
    return 0.0;
  }
  glm::dvec3 lookup = p;
  if (this->Displaced)
  {
    lookup -= this->Params.Displacement * this->Flames.Turbulence(p, footprint);
  }
  return this->Finish(p, this->SignedShape(lookup),
    this->Params.Shape == HypertextureShape::SoftSphere, footprint);
}

double Hypertexture::Modulate(const glm::dvec3& p, double baseDensity, double footprint) const
{
  if (!FiniteVector(p))
  {
    return 0.0;
  }
  const double base = baseDensity == baseDensity ? std::clamp(baseDensity, 0.0, 1.0) : 0.0;
  return this->Finish(p, base, false, footprint);
}

HypertextureParameters CloudPreset()
{
  HypertextureParameters p;
  p.Shape = HypertextureShape::SoftSphere;
  p.Radius = 1.0;
  p.Scale = { 1.0, 1.0, 0.7 };
  p.Softness = 0.6;
  p.NoiseAmplitude = 0.8;
  p.Turbulent = true;
  p.DensityBias = 0.4;
  p.DensityGain = 0.7;
  p.Noise = { 5, 2.0, 0.5, 1.5 };
  return p;
}

HypertextureParameters FogPreset()
{
  HypertextureParameters p;
  p.Shape = HypertextureShape::Everywhere;
  p.BaseDensity = 0.3;
  p.NoiseAmplitude = 0.6;
  p.Turbulent = false;
  p.DensityBias = 0.35;
  p.Noise = { 4, 2.0, 0.5, 0.8 };
  return p;
}

HypertextureParameters FirePreset()
{
  HypertextureParameters p;
  p.Shape = HypertextureShape::SoftSphere;
  p.Center = { 0.0, 0.0, -0.35 };
  p.Radius = 0.5;
  p.Scale = { 1.0, 1.0, 1.8 };
  p.Softness = 1.0;
  p.NoiseAmplitude = 0.3;
  p.Turbulent = true;
  p.Displacement = { 0.0, 0.0, 2.5 }; // flames lick upwards where the turbulence is strong
  p.DensityGain = 0.6;
  p.DensityBias = 0.65;
  p.Noise = { 5, 2.0, 0.5, 2.5 };
  return p;
}

} // namespace txk
