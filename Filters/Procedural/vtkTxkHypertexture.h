/**
 * @class   vtkTxkHypertexture
 * @brief   Perlin–Hoffert hypertexture: a density volume of fog, cloud or fire as a solid texture
 *
 * The density (EvaluateScalar, in [0, 1]) is a base density — a soft ellipsoid (Center, Radius,
 * Scale, Softness) or BaseDensity everywhere — modulated by fBm or turbulence (NoiseAmplitude,
 * Turbulent, Seed, Octaves, Lacunarity, Gain, Frequency), its lookup optionally displaced by
 * turbulence along Displacement (flames), then shaped by Perlin's bias and gain
 * (DensityBias, DensityGain; 0.5 = unchanged). EvaluateRGBA gives the colour spline at the
 * density (fire: black-red-yellow-white; cloud and fog: blue-grey to white) with alpha = density.
 * ModulateDensity applies the same modulation to a density the caller supplies, e.g. a CT
 * volume's own normalised density, to carve fog or fire out of real data.
 *
 * SetPreset(CLOUD / FOG / FIRE) sets every shape and noise parameter to a preset (and clears
 * the colour points, so the preset's colours apply); change any of them afterwards.
 * The noise parameters, BandLimit and the colour points are vtkTxkNoiseTexture's; BandLimit
 * fades octaves finer than about twice the footprint (the voxel spacing when the texture is
 * sampled into a volume).
 */
#ifndef vtkTxkHypertexture_h
#define vtkTxkHypertexture_h

#include "vtkTxkFiltersProceduralModule.h"
#include "vtkTxkNoiseTexture.h"

class VTKTXKFILTERSPROCEDURAL_EXPORT vtkTxkHypertexture : public vtkTxkNoiseTexture
{
public:
  static vtkTxkHypertexture* New();
  vtkTypeMacro(vtkTxkHypertexture, vtkTxkNoiseTexture);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Presets
  {
    CLOUD = 0,
    FOG = 1,
    FIRE = 2
  };
  /// Sets all shape, noise and density parameters to the preset (default: CLOUD).
  void SetPreset(int preset);
  void SetPresetToCloud() { this->SetPreset(CLOUD); }
  void SetPresetToFog() { this->SetPreset(FOG); }
  void SetPresetToFire() { this->SetPreset(FIRE); }
  /// The last preset applied (its colours are the default colour spline).
  vtkGetMacro(Preset, int);

  enum Shapes
  {
    SOFT_SPHERE = 0,
    EVERYWHERE = 1
  };
  ///@{
  vtkSetMacro(Shape, int);
  vtkGetMacro(Shape, int);
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetVector3Macro(Scale, double);
  vtkGetVector3Macro(Scale, double);
  vtkSetMacro(Softness, double);
  vtkGetMacro(Softness, double);
  vtkSetMacro(BaseDensity, double);
  vtkGetMacro(BaseDensity, double);
  ///@}

  ///@{
  vtkSetMacro(NoiseAmplitude, double);
  vtkGetMacro(NoiseAmplitude, double);
  vtkSetMacro(Turbulent, bool);
  vtkGetMacro(Turbulent, bool);
  vtkBooleanMacro(Turbulent, bool);
  vtkSetVector3Macro(Displacement, double);
  vtkGetVector3Macro(Displacement, double);
  vtkSetMacro(DensityGain, double);
  vtkGetMacro(DensityGain, double);
  vtkSetMacro(DensityBias, double);
  vtkGetMacro(DensityBias, double);
  ///@}

  /// The modulated density for a caller-supplied base density (clamped to [0, 1], NaN = 0) at a
  /// point in data coordinates. Thread-safe like EvaluateScalar.
  double ModulateDensity(const double point[3], double baseDensity, double footprint) const;

  void GetScalarRange(double range[2]) const override;
  std::string GetParameterError() const override;

protected:
  vtkTxkHypertexture();
  ~vtkTxkHypertexture() override;

  void EvaluateTextureRGBA(const double point[3], double footprint, float rgba[4]) const override;
  double EvaluateTextureScalar(const double point[3], double footprint) const override;
  void ParametersChanged() override;

  int Preset = CLOUD;
  int Shape = SOFT_SPHERE;
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Radius = 1.0;
  double Scale[3] = { 1.0, 1.0, 1.0 };
  double Softness = 0.5;
  double BaseDensity = 0.5;
  double NoiseAmplitude = 0.6;
  bool Turbulent = false;
  double Displacement[3] = { 0.0, 0.0, 0.0 };
  double DensityGain = 0.5;
  double DensityBias = 0.5;

private:
  struct Internals;
  Internals* Impl;

  vtkTxkHypertexture(const vtkTxkHypertexture&) = delete;
  void operator=(const vtkTxkHypertexture&) = delete;
};

#endif
