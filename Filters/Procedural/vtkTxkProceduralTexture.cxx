#include "vtkTxkProceduralTexture.h"

#include "vtkTxkColorPoints.h"

#include "vtkObjectFactory.h"

#include "txk/FractalNoise.h"
#include "txk/SolidPatterns.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

vtkStandardNewMacro(vtkTxkProceduralTexture);

struct vtkTxkProceduralTexture::Internals
{
  // Rebuilt by ParametersChanged from the parameters (clamped to usable values).
  std::unique_ptr<txk::FractalNoise> Noise;
  std::unique_ptr<txk::WoodPattern> Wood;
  std::unique_ptr<txk::MarblePattern> Marble;
  txk::ColorSpline Spline;
};

namespace
{
glm::dvec3 Vec(const double v[3])
{
  return { v[0], v[1], v[2] };
}

void StoreColor(const glm::dvec4& c, float rgba[4])
{
  for (int k = 0; k < 4; ++k)
  {
    rgba[k] = static_cast<float>(std::clamp(c[k], 0.0, 1.0));
  }
}
} // namespace

vtkTxkProceduralTexture::vtkTxkProceduralTexture()
  : Impl(new Internals)
{
  this->ParametersChanged();
}

vtkTxkProceduralTexture::~vtkTxkProceduralTexture()
{
  delete this->Impl;
}

void vtkTxkProceduralTexture::ParametersChanged()
{
  if (!this->Impl)
  {
    return;
  }
  auto& impl = *this->Impl;
  const txk::FractalParameters fractal{ this->Octaves, this->Lacunarity, this->Gain, this->Frequency };
  const std::uint64_t seed = this->SeedBits();
  impl.Noise.reset();
  impl.Wood.reset();
  impl.Marble.reset();
  switch (this->Pattern)
  {
    case WOOD:
    {
      impl.Spline = this->GetColorPoints().ToSpline(txk::DefaultWoodColors());
      txk::WoodParameters wood;
      wood.Center = Vec(this->WoodCenter);
      wood.Axis = Vec(this->WoodAxis);
      wood.RingSpacing = this->RingSpacing;
      wood.RingNoise = this->RingNoise;
      wood.Grain = this->Grain;
      wood.GrainFrequency = this->GrainFrequency;
      wood.GrainStretch = this->GrainStretch;
      wood.Noise = fractal;
      impl.Wood = std::make_unique<txk::WoodPattern>(seed, wood, impl.Spline);
      break;
    }
    case MARBLE:
    {
      impl.Spline = this->GetColorPoints().ToSpline(txk::DefaultMarbleColors());
      txk::MarbleParameters marble;
      marble.Direction = Vec(this->MarbleDirection);
      marble.StripeFrequency = this->StripeFrequency;
      marble.Strength = this->MarbleStrength;
      marble.Noise = fractal;
      impl.Marble = std::make_unique<txk::MarblePattern>(seed, marble, impl.Spline);
      break;
    }
    default: // NOISE, FBM, TURBULENCE; an invalid Pattern also lands here (and is reported)
    {
      impl.Spline = this->GetColorPoints().ToSpline(txk::GreyRamp());
      txk::FractalParameters parameters = fractal;
      if (this->Pattern == NOISE)
      {
        parameters.Octaves = 1;
      }
      impl.Noise = std::make_unique<txk::FractalNoise>(seed, parameters);
      break;
    }
  }
}

std::string vtkTxkProceduralTexture::GetParameterError() const
{
  std::string error = this->Superclass::GetParameterError();
  if (!error.empty())
  {
    return error;
  }
  if (this->Pattern < NOISE || this->Pattern > MARBLE)
  {
    return "Pattern is " + std::to_string(this->Pattern) + "; it must be 0 (NOISE) .. 4 (MARBLE).";
  }
  const txk::FractalParameters fractal{ this->Octaves, this->Lacunarity, this->Gain, this->Frequency };
  if (this->Pattern == WOOD)
  {
    txk::WoodParameters wood;
    wood.Center = Vec(this->WoodCenter);
    wood.Axis = Vec(this->WoodAxis);
    wood.RingSpacing = this->RingSpacing;
    wood.RingNoise = this->RingNoise;
    wood.Grain = this->Grain;
    wood.GrainFrequency = this->GrainFrequency;
    wood.GrainStretch = this->GrainStretch;
    wood.Noise = fractal;
    error = wood.Validate();
  }
  else if (this->Pattern == MARBLE)
  {
    txk::MarbleParameters marble;
    marble.Direction = Vec(this->MarbleDirection);
    marble.StripeFrequency = this->StripeFrequency;
    marble.Strength = this->MarbleStrength;
    marble.Noise = fractal;
    error = marble.Validate();
  }
  else
  {
    error = fractal.Validate();
  }
  if (error.empty() && !this->GetColorPoints().Points.empty())
  {
    error = this->GetColorPoints().ToSpline(txk::GreyRamp()).Validate();
  }
  return error;
}

void vtkTxkProceduralTexture::GetScalarRange(double range[2]) const
{
  range[0] = this->Pattern == NOISE || this->Pattern == FBM ? -1.0 : 0.0;
  range[1] = 1.0;
}

void vtkTxkProceduralTexture::EvaluateColorSpline(double t, float rgba[4]) const
{
  StoreColor(this->Impl->Spline.Evaluate(t), rgba);
}

void vtkTxkProceduralTexture::EvaluateTextureRGBA(
  const double point[3], double footprint, float rgba[4]) const
{
  const auto& impl = *this->Impl;
  const glm::dvec3 p = Vec(point);
  const double f = this->BandLimited(footprint);
  if (impl.Wood)
  {
    StoreColor(impl.Wood->Evaluate(p, f).Color, rgba);
    return;
  }
  if (impl.Marble)
  {
    StoreColor(impl.Marble->Evaluate(p, f).Color, rgba);
    return;
  }
  const double value = this->EvaluateTextureScalar(point, footprint);
  double t = 0.0;
  switch (this->Pattern)
  {
    case NOISE:
      t = 0.5 + value;
      break;
    case TURBULENCE:
      t = 2.0 * value;
      break;
    default:
      t = 0.5 + 2.0 * value;
      break;
  }
  StoreColor(impl.Spline.Evaluate(std::clamp(t, 0.0, 1.0)), rgba);
}

double vtkTxkProceduralTexture::EvaluateTextureScalar(const double point[3], double footprint) const
{
  const auto& impl = *this->Impl;
  const glm::dvec3 p = Vec(point);
  const double f = this->BandLimited(footprint);
  if (impl.Wood)
  {
    return impl.Wood->Evaluate(p, f).Parameter;
  }
  if (impl.Marble)
  {
    return impl.Marble->Evaluate(p, f).Parameter;
  }
  return this->Pattern == TURBULENCE ? impl.Noise->Turbulence(p, f) : impl.Noise->FBm(p, f);
}

void vtkTxkProceduralTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const names[] = { "NOISE", "FBM", "TURBULENCE", "WOOD", "MARBLE" };
  os << indent << "Pattern: "
     << (this->Pattern >= NOISE && this->Pattern <= MARBLE ? names[this->Pattern] : "invalid") << '\n';
  os << indent << "WoodCenter: " << this->WoodCenter[0] << ' ' << this->WoodCenter[1] << ' '
     << this->WoodCenter[2] << '\n';
  os << indent << "WoodAxis: " << this->WoodAxis[0] << ' ' << this->WoodAxis[1] << ' ' << this->WoodAxis[2] << '\n';
  os << indent << "RingSpacing: " << this->RingSpacing << "\n" << indent << "RingNoise: " << this->RingNoise << '\n';
  os << indent << "Grain: " << this->Grain << "\n" << indent << "GrainFrequency: " << this->GrainFrequency << '\n';
  os << indent << "GrainStretch: " << this->GrainStretch << '\n';
  os << indent << "MarbleDirection: " << this->MarbleDirection[0] << ' ' << this->MarbleDirection[1] << ' '
     << this->MarbleDirection[2] << '\n';
  os << indent << "StripeFrequency: " << this->StripeFrequency << "\n"
     << indent << "MarbleStrength: " << this->MarbleStrength << '\n';
}
