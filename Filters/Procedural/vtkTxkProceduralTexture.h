/**
 * @class   vtkTxkProceduralTexture
 * @brief   noise, fBm, turbulence, wood and marble as solid textures
 *
 * Pattern chooses the material (all in texture space, see vtkTxkSolidTexture for the transform
 * and footprints):
 * - NOISE: seeded gradient noise n(p·Frequency) in [-1, 1] (standard deviation about 0.22);
 *   colour = spline(clamp(½ + n)).
 * - FBM: fractal sum of Octaves octaves (Lacunarity, Gain, Frequency), in [-1, 1];
 *   colour = spline(clamp(½ + 2·fBm)).
 * - TURBULENCE: the same sum of |noise|, in [0, 1]; colour = spline(clamp(2·turbulence)).
 * - WOOD: rings around the axis through WoodCenter along WoodAxis, RingSpacing apart, perturbed
 *   by fBm (amplitude RingNoise ring spacings), with fine Grain along the axis.
 * - MARBLE: stripes ½ + ½·sin(2π·StripeFrequency·(p·MarbleDirection) + MarbleStrength·turb(p)).
 * For WOOD and MARBLE the scalar is the spline parameter t in [0, 1].
 *
 * The noise parameters (Seed, Octaves, Lacunarity, Gain, Frequency), BandLimit and the colour
 * points are vtkTxkNoiseTexture's. BandLimit fades every octave, ring and stripe below about
 * twice the footprint. Without colour points, a default spline for the pattern is used (browns
 * for wood, white and grey-green veined marble, a grey ramp otherwise). Colours are linear RGBA.
 *
 * Parameter errors (GetParameterError): Octaves outside 1..16, Lacunarity <= 1, Gain outside
 * (0, 1], Frequency <= 0 or a last octave's frequency above 1e300, a zero axis or direction, a
 * non-positive ring spacing, a colour point outside [0, 1], NaN anywhere.
 */
#ifndef vtkTxkProceduralTexture_h
#define vtkTxkProceduralTexture_h

#include "vtkTxkFiltersProceduralModule.h"
#include "vtkTxkNoiseTexture.h"

class VTKTXKFILTERSPROCEDURAL_EXPORT vtkTxkProceduralTexture : public vtkTxkNoiseTexture
{
public:
  static vtkTxkProceduralTexture* New();
  vtkTypeMacro(vtkTxkProceduralTexture, vtkTxkNoiseTexture);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Patterns
  {
    NOISE = 0,
    FBM = 1,
    TURBULENCE = 2,
    WOOD = 3,
    MARBLE = 4
  };

  ///@{
  /// The material (default MARBLE).
  vtkSetMacro(Pattern, int);
  vtkGetMacro(Pattern, int);
  void SetPatternToNoise() { this->SetPattern(NOISE); }
  void SetPatternToFBm() { this->SetPattern(FBM); }
  void SetPatternToTurbulence() { this->SetPattern(TURBULENCE); }
  void SetPatternToWood() { this->SetPattern(WOOD); }
  void SetPatternToMarble() { this->SetPattern(MARBLE); }
  ///@}

  ///@{
  /// Wood: the ring axis (through WoodCenter, default origin, along WoodAxis, default z), the ring
  /// spacing (0.1), the ring perturbation in ring spacings (0.5), the grain darkening in [0, 1]
  /// (0.3), its frequency across the axis (40) and its stretch along the axis (10).
  vtkSetVector3Macro(WoodCenter, double);
  vtkGetVector3Macro(WoodCenter, double);
  vtkSetVector3Macro(WoodAxis, double);
  vtkGetVector3Macro(WoodAxis, double);
  vtkSetMacro(RingSpacing, double);
  vtkGetMacro(RingSpacing, double);
  vtkSetMacro(RingNoise, double);
  vtkGetMacro(RingNoise, double);
  vtkSetMacro(Grain, double);
  vtkGetMacro(Grain, double);
  vtkSetMacro(GrainFrequency, double);
  vtkGetMacro(GrainFrequency, double);
  vtkSetMacro(GrainStretch, double);
  vtkGetMacro(GrainStretch, double);
  ///@}

  ///@{
  /// Marble: the direction across the stripes (default x), stripes per texture unit along it
  /// (1), and the turbulence amplitude of the stripes' phase in radians (20; the turbulence
  /// itself is normalised to [0, 1] with a standard deviation of about 0.075).
  vtkSetVector3Macro(MarbleDirection, double);
  vtkGetVector3Macro(MarbleDirection, double);
  vtkSetMacro(StripeFrequency, double);
  vtkGetMacro(StripeFrequency, double);
  vtkSetMacro(MarbleStrength, double);
  vtkGetMacro(MarbleStrength, double);
  ///@}

  /// The spline colour for a pattern parameter t (the spline actually used, defaults included).
  void EvaluateColorSpline(double t, float rgba[4]) const;

  void GetScalarRange(double range[2]) const override;
  std::string GetParameterError() const override;

protected:
  vtkTxkProceduralTexture();
  ~vtkTxkProceduralTexture() override;

  void EvaluateTextureRGBA(const double point[3], double footprint, float rgba[4]) const override;
  double EvaluateTextureScalar(const double point[3], double footprint) const override;
  void ParametersChanged() override;

  int Pattern = MARBLE;
  double WoodCenter[3] = { 0.0, 0.0, 0.0 };
  double WoodAxis[3] = { 0.0, 0.0, 1.0 };
  double RingSpacing = 0.1;
  double RingNoise = 0.5;
  double Grain = 0.3;
  double GrainFrequency = 40.0;
  double GrainStretch = 10.0;
  double MarbleDirection[3] = { 1.0, 0.0, 0.0 };
  double StripeFrequency = 1.0;
  double MarbleStrength = 20.0;

private:
  struct Internals;
  Internals* Impl;

  vtkTxkProceduralTexture(const vtkTxkProceduralTexture&) = delete;
  void operator=(const vtkTxkProceduralTexture&) = delete;
};

#endif
