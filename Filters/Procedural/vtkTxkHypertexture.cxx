#include "vtkTxkHypertexture.h"

#include "vtkTxkColorPoints.h"

#include "vtkObjectFactory.h"

#include "txk/Hypertexture.h"
#include "txk/SolidPatterns.h"

#include <algorithm>
#include <memory>

vtkStandardNewMacro(vtkTxkHypertexture);

struct vtkTxkHypertexture::Internals
{
  std::unique_ptr<txk::Hypertexture> Kernel;
  txk::ColorSpline Spline;
  bool Applying = false; // SetPreset sets many parameters: rebuild once at the end
};

namespace
{
glm::dvec3 Vec(const double v[3])
{
  return { v[0], v[1], v[2] };
}
} // namespace

vtkTxkHypertexture::vtkTxkHypertexture()
  : Impl(new Internals)
{
  this->SetPreset(CLOUD);
  this->ParametersChanged();
}

vtkTxkHypertexture::~vtkTxkHypertexture()
{
  delete this->Impl;
}

void vtkTxkHypertexture::SetPreset(int preset)
{
  txk::HypertextureParameters p;
  switch (preset)
  {
    case FOG:
      p = txk::FogPreset();
      break;
    case FIRE:
      p = txk::FirePreset();
      break;
    case CLOUD:
      p = txk::CloudPreset();
      break;
    default:
      vtkErrorMacro("Unknown hypertexture preset " << preset << " (0 CLOUD, 1 FOG, 2 FIRE).");
      return;
  }
  this->Impl->Applying = true;
  this->Preset = preset;
  this->Shape = p.Shape == txk::HypertextureShape::Everywhere ? EVERYWHERE : SOFT_SPHERE;
  for (int c = 0; c < 3; ++c)
  {
    this->Center[c] = p.Center[c];
    this->Scale[c] = p.Scale[c];
    this->Displacement[c] = p.Displacement[c];
  }
  this->Radius = p.Radius;
  this->Softness = p.Softness;
  this->BaseDensity = p.BaseDensity;
  this->NoiseAmplitude = p.NoiseAmplitude;
  this->Turbulent = p.Turbulent;
  this->DensityGain = p.DensityGain;
  this->DensityBias = p.DensityBias;
  this->Octaves = p.Noise.Octaves;
  this->Lacunarity = p.Noise.Lacunarity;
  this->Gain = p.Noise.Gain;
  this->Frequency = p.Noise.Frequency;
  this->ClearColorPointsQuietly();
  this->Impl->Applying = false;
  this->Modified();
}

namespace
{
txk::HypertextureParameters Collect(int shape, const double center[3], double radius,
  const double scale[3], double softness, double baseDensity, double amplitude, bool turbulent,
  const double displacement[3], double densityGain, double densityBias, int octaves,
  double lacunarity, double gain, double frequency)
{
  txk::HypertextureParameters p;
  p.Shape = shape == 1 ? txk::HypertextureShape::Everywhere : txk::HypertextureShape::SoftSphere;
  p.Center = Vec(center);
  p.Radius = radius;
  p.Scale = Vec(scale);
  p.Softness = softness;
  p.BaseDensity = baseDensity;
  p.NoiseAmplitude = amplitude;
  p.Turbulent = turbulent;
  p.Displacement = Vec(displacement);
  p.DensityGain = densityGain;
  p.DensityBias = densityBias;
  p.Noise = { octaves, lacunarity, gain, frequency };
  return p;
}
} // namespace

#define TXK_HYPERTEXTURE_PARAMETERS                                                                \
  Collect(this->Shape, this->Center, this->Radius, this->Scale, this->Softness, this->BaseDensity, \
    this->NoiseAmplitude, this->Turbulent, this->Displacement, this->DensityGain,                  \
    this->DensityBias, this->Octaves, this->Lacunarity, this->Gain, this->Frequency)

void vtkTxkHypertexture::ParametersChanged()
{
  if (!this->Impl || this->Impl->Applying)
  {
    return;
  }
  auto& impl = *this->Impl;
  impl.Spline =
    this->GetColorPoints().ToSpline(this->Preset == FIRE ? txk::FireColors() : txk::CloudColors());
  impl.Kernel = std::make_unique<txk::Hypertexture>(
    this->SeedBits(), TXK_HYPERTEXTURE_PARAMETERS);
}

std::string vtkTxkHypertexture::GetParameterError() const
{
  std::string error = this->Superclass::GetParameterError();
  if (!error.empty())
  {
    return error;
  }
  if (this->Shape != SOFT_SPHERE && this->Shape != EVERYWHERE)
  {
    return "Shape is " + std::to_string(this->Shape) + "; it must be 0 (SOFT_SPHERE) or 1 (EVERYWHERE).";
  }
  error = TXK_HYPERTEXTURE_PARAMETERS.Validate();
  if (error.empty() && !this->GetColorPoints().Points.empty())
  {
    error = this->GetColorPoints().ToSpline(txk::CloudColors()).Validate();
  }
  return error;
}

void vtkTxkHypertexture::GetScalarRange(double range[2]) const
{
  range[0] = 0.0;
  range[1] = 1.0;
}

double vtkTxkHypertexture::EvaluateTextureScalar(const double point[3], double footprint) const
{
  return this->Impl->Kernel->Density(Vec(point), this->BandLimited(footprint));
}

void vtkTxkHypertexture::EvaluateTextureRGBA(const double point[3], double footprint, float rgba[4]) const
{
  const double density = this->EvaluateTextureScalar(point, footprint);
  const glm::dvec4 c = this->Impl->Spline.Evaluate(density);
  for (int k = 0; k < 3; ++k)
  {
    rgba[k] = static_cast<float>(std::clamp(c[k], 0.0, 1.0));
  }
  rgba[3] = static_cast<float>(std::clamp(density * c.a, 0.0, 1.0));
}

double vtkTxkHypertexture::ModulateDensity(
  const double point[3], double baseDensity, double footprint) const
{
  double p[3], f;
  if (!this->ToTextureSpace(point, footprint, p, &f))
  {
    return 0.0;
  }
  return this->Impl->Kernel->Modulate(Vec(p), baseDensity, this->BandLimited(f));
}

void vtkTxkHypertexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const presets[] = { "CLOUD", "FOG", "FIRE" };
  os << indent << "Preset: " << presets[std::clamp(this->Preset, 0, 2)] << '\n';
  os << indent << "Shape: " << (this->Shape == EVERYWHERE ? "EVERYWHERE" : "SOFT_SPHERE") << '\n';
  os << indent << "Center: " << this->Center[0] << ' ' << this->Center[1] << ' ' << this->Center[2] << '\n';
  os << indent << "Radius: " << this->Radius << "\n" << indent << "Scale: " << this->Scale[0] << ' '
     << this->Scale[1] << ' ' << this->Scale[2] << '\n';
  os << indent << "Softness: " << this->Softness << "\n" << indent << "BaseDensity: " << this->BaseDensity << '\n';
  os << indent << "NoiseAmplitude: " << this->NoiseAmplitude << "\n" << indent << "Turbulent: " << this->Turbulent << '\n';
  os << indent << "Displacement: " << this->Displacement[0] << ' ' << this->Displacement[1] << ' '
     << this->Displacement[2] << '\n';
  os << indent << "DensityGain: " << this->DensityGain << "\n" << indent << "DensityBias: " << this->DensityBias << '\n';
}
