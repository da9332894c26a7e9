/**
 * @class   vtkTxkNoiseTexture
 * @brief   abstract solid texture driven by fractal noise and a colour spline
 *
 * The parameters every noise-based material shares: the fractal sum (Seed, Octaves, Lacunarity,
 * Gain, Frequency), band-limiting (BandLimit) and the colour spline's control points. Subclasses
 * (vtkTxkProceduralTexture, vtkTxkHypertexture) define the material on top of them.
 *
 * - Seed (default 0): each seed gives a different, reproducible texture.
 * - Octaves (5, valid 1..16), Lacunarity (2, > 1), Gain (0.5, in (0, 1]), Frequency of octave 0
 *   (1, > 0, in cycles of the noise lattice per texture unit; the last octave's at most 1e300).
 * - BandLimit (default on): fade every detail whose wavelength is below about twice the footprint
 *   to its mean instead of aliasing it; off, the footprint is ignored.
 * - Colour points (t, linear r, g, b, a in [0, 1]); none = the subclass's default spline.
 */
#ifndef vtkTxkNoiseTexture_h
#define vtkTxkNoiseTexture_h

#include "vtkTxkFiltersProceduralModule.h"
#include "vtkTxkSolidTexture.h"

#include <cstdint>

namespace vtkTxk
{
struct ColorPoints;
}

class VTKTXKFILTERSPROCEDURAL_EXPORT vtkTxkNoiseTexture : public vtkTxkSolidTexture
{
public:
  vtkTypeMacro(vtkTxkNoiseTexture, vtkTxkSolidTexture);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Noise parameters (see the class description).
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  vtkSetMacro(Octaves, int);
  vtkGetMacro(Octaves, int);
  vtkSetMacro(Lacunarity, double);
  vtkGetMacro(Lacunarity, double);
  vtkSetMacro(Gain, double);
  vtkGetMacro(Gain, double);
  vtkSetMacro(Frequency, double);
  vtkGetMacro(Frequency, double);
  ///@}

  ///@{
  /// Fade detail finer than about twice the footprint (default on).
  vtkSetMacro(BandLimit, bool);
  vtkGetMacro(BandLimit, bool);
  vtkBooleanMacro(BandLimit, bool);
  ///@}

  ///@{
  /// The colour spline's control points. None = the subclass's default spline.
  void AddColorPoint(double t, double r, double g, double b, double a = 1.0);
  void RemoveAllColorPoints();
  int GetNumberOfColorPoints() const;
  ///@}

protected:
  vtkTxkNoiseTexture();
  ~vtkTxkNoiseTexture() override;

  /// The footprint the material should honour: the given one, or 0 with BandLimit off.
  double BandLimited(double footprint) const { return this->BandLimit ? footprint : 0.0; }
  /// The seed as the kernel's 64-bit seed (negative seeds are distinct from positive ones).
  std::uint64_t SeedBits() const
  {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  }
  const vtkTxk::ColorPoints& GetColorPoints() const { return *this->Colors; }
  void ClearColorPointsQuietly(); // for presets: no Modified()

  int Seed = 0;
  int Octaves = 5;
  double Lacunarity = 2.0;
  double Gain = 0.5;
  double Frequency = 1.0;
  bool BandLimit = true;

private:
  vtkTxk::ColorPoints* Colors;

  vtkTxkNoiseTexture(const vtkTxkNoiseTexture&) = delete;
  void operator=(const vtkTxkNoiseTexture&) = delete;
};

#endif
