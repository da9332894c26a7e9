#include "txk/SolidPatterns.h"

#include "PowerOfTwo.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace txk
{

namespace
{
constexpr double TwoPi = 6.283185307179586;

bool FiniteVector(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::dvec3 UnitOr(const glm::dvec3& v, const glm::dvec3& fallback)
{
  const double length = detail::OverflowFreeLength(v);
  return FiniteVector(v) && length > 0.0 && std::isfinite(length) ? v / length : fallback;
}

// x − floor(x), in [0, 1). A double of magnitude 2^52 or more is an integer, so its fraction is
// 0; so is an infinite one's (a phase that overflowed), which x − floor(x) would make NaN.
double Fraction(double x)
{
  if (!(std::abs(x) < 0x1p52))
  {
    return 0.0;
  }
  const double fraction = x - std::floor(x);
  return fraction < 1.0 ? fraction : 0.0; // rounds up to 1 just below an integer
}

// A point far from everything: the pattern faded to its mean, as an unresolved one is.
PatternSample MeanSample(const glm::dvec4& mean)
{
  PatternSample sample;
  sample.Color = mean;
  sample.Parameter = 0.5;
  return sample;
}

double SmoothStep(double x)
{
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

std::string Positive(const char* name, double value, double minimum, bool inclusive)
{
  if (!std::isfinite(value) || (inclusive ? value < minimum : value <= minimum))
  {
    std::ostringstream error;
    error << name << " is " << value << "; it must be finite and " << (inclusive ? ">= " : "> ")
          << minimum << '.';
    return error.str();
  }
  return std::string();
}
} // namespace

std::string WoodParameters::Validate() const
{
  if (!FiniteVector(this->Center))
  {
    return "The wood Center is not finite.";
  }
  if (!FiniteVector(this->Axis) || !(detail::OverflowFreeLength(this->Axis) > 0.0))
  {
    return "The wood Axis must be a finite, non-zero direction.";
  }
  for (const std::string& e : { Positive("RingSpacing", this->RingSpacing, 0.0, false),
         Positive("RingNoise", this->RingNoise, 0.0, true),
         Positive("GrainFrequency", this->GrainFrequency, 0.0, false),
         Positive("GrainStretch", this->GrainStretch, 1.0, true) })
  {
    if (!e.empty())
    {
      return e;
    }
  }
  if (!(this->Grain >= 0.0 && this->Grain <= 1.0))
  {
    return "Grain must be in [0, 1].";
  }
  return this->Noise.Validate();
}

double WoodPattern::RingProfile(double x)
{
  return x < 0.8 ? SmoothStep(x / 0.8) : SmoothStep((1.0 - x) / 0.2);
}

WoodPattern::WoodPattern(std::uint64_t seed, const WoodParameters& parameters, ColorSpline colors)
  : Params(parameters)
  , UnitAxis(UnitOr(parameters.Axis, { 0.0, 0.0, 1.0 }))
  , Perturbation(seed, parameters.Noise)
  , GrainNoise(MixBits(seed + 0x6772616eULL), FractalParameters{ 3, 2.0, 0.5, 1.0 })
  , Colors(std::move(colors))
{
  auto& p = this->Params;
  p.RingSpacing = std::isfinite(p.RingSpacing) && p.RingSpacing > 0.0 ? p.RingSpacing : 0.1;
  p.RingNoise = std::isfinite(p.RingNoise) ? std::max(p.RingNoise, 0.0) : 0.0;
  p.Grain = p.Grain == p.Grain ? std::clamp(p.Grain, 0.0, 1.0) : 0.0;
  p.GrainFrequency = std::isfinite(p.GrainFrequency) && p.GrainFrequency > 0.0 ? p.GrainFrequency : 40.0;
  p.GrainStretch = std::isfinite(p.GrainStretch) ? std::max(p.GrainStretch, 1.0) : 10.0;
  if (!FiniteVector(p.Center))
  {
    p.Center = glm::dvec3(0.0);
  }
  // Mean over one ring of the spline through the profile, with the grain at its mean darkening.
  glm::dvec4 sum(0.0);
  const int n = 512;
  for (int k = 0; k < n; ++k)
  {
    sum += this->Colors.Evaluate(RingProfile((k + 0.5) / n));
  }
  this->Mean = sum / double(n);
}

PatternSample WoodPattern::Evaluate(const glm::dvec3& p, double footprint) const
{
  if (!FiniteVector(p))
  {
    return MeanSample(this->Mean);
  }
  const auto& params = this->Params;
  // The point relative to the axis at a quarter of its size: exact, and neither the difference
  // to Center, nor its projection on the axis, nor the radial part overflows for any finite
  // point and Center (up to ±1.8e308).
  const glm::dvec3 quarter = 0.25 * p - 0.25 * params.Center;
  const double alongQuarter = glm::dot(quarter, this->UnitAxis);
  const glm::dvec3 radialQuarter = quarter - alongQuarter * this->UnitAxis;
  const double r = 4.0 * detail::OverflowFreeLength(radialQuarter); // infinite past 1.8e308
  const NoiseSample n = this->Perturbation.FBmWithGradient(p, footprint);
  // s = (r + RingNoise·RingSpacing·n)/RingSpacing, without the product, which can overflow.
  const double s = r / params.RingSpacing + params.RingNoise * n.Value;
  // |∇s| <= |∇r|/RingSpacing + RingNoise·|∇n| with |∇r| = 1 (also on the axis, where r has no
  // gradient but the rings are densest): a bound that cannot cancel (see MarblePattern).
  const double gradLength =
    1.0 / params.RingSpacing + params.RingNoise * detail::OverflowFreeLength(n.Gradient);
  const double wavelength = gradLength > 0.0 ? 1.0 / gradLength : INFINITY;
  const double weight = BandLimitWeight(wavelength, footprint);

  PatternSample result;
  const double t = RingProfile(Fraction(s));
  glm::dvec4 color = weight > 0.0 ? this->Colors.Evaluate(t) : this->Mean;
  if (weight < 1.0)
  {
    color = weight * color + (1.0 - weight) * this->Mean;
  }
  result.Parameter = weight * t + (1.0 - weight) * 0.5;
  if (params.Grain > 0.0)
  {
    // Grain coordinates: across the axis at GrainFrequency, along it GrainStretch times slower.
    // From the quarter-size parts: (radial + along/GrainStretch·axis)·GrainFrequency, where a
    // coordinate that overflows is infinite and the noise reads 0 there.
    const glm::dvec3 g = (radialQuarter + (alongQuarter / params.GrainStretch) * this->UnitAxis) *
      (4.0 * params.GrainFrequency);
    const double grain = this->GrainNoise.FBm(g, footprint * params.GrainFrequency);
    const double darkening = params.Grain * std::clamp(0.5 + 2.0 * grain, 0.0, 1.0);
    color = glm::dvec4(glm::dvec3(color) * (1.0 - darkening), color.a);
  }
  result.Color = color;
  return result;
}

std::string MarbleParameters::Validate() const
{
  if (!FiniteVector(this->Direction) || !(detail::OverflowFreeLength(this->Direction) > 0.0))
  {
    return "The marble Direction must be a finite, non-zero direction.";
  }
  for (const std::string& e : { Positive("StripeFrequency", this->StripeFrequency, 0.0, true),
         Positive("Strength", this->Strength, 0.0, true) })
  {
    if (!e.empty())
    {
      return e;
    }
  }
  return this->Noise.Validate();
}

MarblePattern::MarblePattern(std::uint64_t seed, const MarbleParameters& parameters, ColorSpline colors)
  : Params(parameters)
  , UnitDirection(UnitOr(parameters.Direction, { 1.0, 0.0, 0.0 }))
  , Turbulence(seed, parameters.Noise)
  , Colors(std::move(colors))
{
  auto& p = this->Params;
  p.StripeFrequency = std::isfinite(p.StripeFrequency) ? std::max(p.StripeFrequency, 0.0) : 1.0;
  p.Strength = std::isfinite(p.Strength) ? std::max(p.Strength, 0.0) : 0.0;
  glm::dvec4 sum(0.0);
  const int n = 1024;
  for (int k = 0; k < n; ++k)
  {
    sum += this->Colors.Evaluate(0.5 + 0.5 * std::sin(TwoPi * (k + 0.5) / n));
  }
  this->Mean = sum / double(n);
}

PatternSample MarblePattern::Evaluate(const glm::dvec3& p, double footprint) const
{
  if (!FiniteVector(p))
  {
    return MeanSample(this->Mean);
  }
  const auto& params = this->Params;
  const NoiseSample turbulence = this->Turbulence.TurbulenceWithGradient(p, footprint);
  // The stripes' phase reduced to one period before it is scaled by 2π: 2π times the stripe
  // count StripeFrequency·(p·d̂) overflows at 1e308, and loses the fraction long before.
  const double stripes = params.StripeFrequency * glm::dot(p, this->UnitDirection);
  const double phase = TwoPi * Fraction(stripes) + params.Strength * turbulence.Value;
  // The local frequency bound |∇φ| <= 2π·StripeFrequency + Strength·|∇turbulence|: the plain
  // |∇φ| can cancel to near zero at single points amid unresolved stripes and would leave
  // full-contrast speckles there.
  const double gradLength = TwoPi * params.StripeFrequency +
    params.Strength * detail::OverflowFreeLength(turbulence.Gradient);
  const double wavelength = gradLength > 0.0 ? TwoPi / gradLength : INFINITY;
  const double weight = BandLimitWeight(wavelength, footprint);
  PatternSample result;
  // sin of a large phase (a strong turbulence): reduce it first.
  const double t = 0.5 + 0.5 * std::sin(std::remainder(phase, TwoPi));
  result.Parameter = weight * t + (1.0 - weight) * 0.5;
  glm::dvec4 color = weight > 0.0 ? this->Colors.Evaluate(t) : this->Mean;
  if (weight < 1.0)
  {
    color = weight * color + (1.0 - weight) * this->Mean;
  }
  result.Color = color;
  return result;
}

ColorSpline DefaultWoodColors()
{
  return ColorSpline({ { 0.0, { 0.22, 0.09, 0.025, 1.0 } }, { 0.35, { 0.42, 0.20, 0.07, 1.0 } },
    { 0.7, { 0.62, 0.36, 0.15, 1.0 } }, { 1.0, { 0.72, 0.46, 0.22, 1.0 } } });
}

ColorSpline DefaultMarbleColors()
{
  return ColorSpline({ { 0.0, { 0.10, 0.12, 0.11, 1.0 } }, { 0.08, { 0.30, 0.34, 0.32, 1.0 } },
    { 0.25, { 0.70, 0.72, 0.70, 1.0 } }, { 0.5, { 0.86, 0.86, 0.84, 1.0 } },
    { 1.0, { 0.95, 0.94, 0.92, 1.0 } } });
}

ColorSpline GreyRamp()
{
  return ColorSpline({ { 0.0, { 0.0, 0.0, 0.0, 1.0 } }, { 1.0, { 1.0, 1.0, 1.0, 1.0 } } });
}

ColorSpline FireColors()
{
  // Emissive: even thin fire is bright red-orange (its alpha, the density, keeps it faint).
  return ColorSpline({ { 0.0, { 0.55, 0.04, 0.0, 1.0 } }, { 0.3, { 1.0, 0.28, 0.0, 1.0 } },
    { 0.6, { 1.0, 0.62, 0.08, 1.0 } }, { 1.0, { 1.0, 0.95, 0.7, 1.0 } } });
}

ColorSpline CloudColors()
{
  return ColorSpline({ { 0.0, { 0.55, 0.6, 0.7, 1.0 } }, { 0.5, { 0.85, 0.87, 0.9, 1.0 } },
    { 1.0, { 1.0, 1.0, 1.0, 1.0 } } });
}

} // namespace txk
