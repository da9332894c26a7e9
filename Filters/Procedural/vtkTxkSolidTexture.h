/**
 * @class   vtkTxkSolidTexture
 * @brief   abstract solid (3D) texture: a colour and a scalar defined at every point of space
 *
 * A solid texture is evaluated in object space, so a surface or volume looks carved out of the
 * material rather than wrapped in a picture. Points are given in data coordinates; the
 * TextureTransform (a 4x4 affine matrix, identity by default) maps them into texture space,
 * where the subclass defines the material.
 *
 * Footprint: the spacing between neighbouring samples in data units (0 = point sampling). It is
 * scaled by the transform's largest stretch into texture units; a subclass fades out every detail
 * smaller than about twice the footprint instead of aliasing it (the procedural analogue of
 * mip-mapping). A negative or non-finite footprint is treated as 0 by the point functions.
 *
 * Threads: the point functions are const and may be called from any number of threads at once
 * (vtkSMPTools), as long as no parameter is changed meanwhile. Subclasses rebuild their lookup
 * tables in ParametersChanged(), which Modified() calls, so an evaluation never builds anything.
 *
 * Errors: GetParameterError() is empty when the parameters are usable and otherwise says what is
 * wrong (e.g. an octave count out of range). Filters check it once and report it with one
 * vtkErrorMacro. The point functions never produce NaN: a non-finite point gives transparent
 * black and a scalar of 0, and invalid parameters are clamped to the nearest usable value.
 * The array functions check their input, report one error and leave empty outputs on failure.
 */
#ifndef vtkTxkSolidTexture_h
#define vtkTxkSolidTexture_h

#include "vtkObject.h"
#include "vtkTxkFiltersProceduralModule.h"

#include <string>

class vtkDataArray;
class vtkFloatArray;
class vtkMatrix4x4;

class VTKTXKFILTERSPROCEDURAL_EXPORT vtkTxkSolidTexture : public vtkObject
{
public:
  vtkTypeMacro(vtkTxkSolidTexture, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Linear (not sRGB-encoded) RGBA in [0,1] at a point in data coordinates.
  void EvaluateRGBA(const double point[3], double footprint, float rgba[4]) const;

  /// The texture's scalar at a point in data coordinates: the noise value (Noise, FBm), the
  /// turbulence, the pattern parameter that feeds the colour spline (Wood, Marble), or the
  /// density (hypertextures). GetScalarRange() bounds it.
  double EvaluateScalar(const double point[3], double footprint) const;

  ///@{
  /// Array versions (for Python and whole meshes; run with vtkSMPTools). points: 3 components,
  /// any real type. footprints: nullptr (every footprint 0), one tuple (the same footprint for
  /// all), or one value per point. Output: resized to one tuple per point (4 components for
  /// RGBA, 1 for the scalar). Returns false after one error message for a missing or mis-shaped
  /// array, a NaN or infinite point or footprint, a negative footprint or invalid parameters;
  /// the output then has no tuples.
  bool EvaluateRGBA(vtkDataArray* points, vtkDataArray* footprints, vtkFloatArray* rgba);
  bool EvaluateScalar(vtkDataArray* points, vtkDataArray* footprints, vtkFloatArray* scalars);
  ///@}

  ///@{
  /// The affine map from data coordinates to texture coordinates, as a row-major 4x4 matrix
  /// (default identity; the last row must be 0 0 0 1). The values are copied: changing the
  /// vtkMatrix4x4 afterwards has no effect until it is set again. A singular, non-affine or
  /// non-finite matrix makes GetParameterError() non-empty.
  void SetTextureTransform(const double elements[16]);
  void SetTextureTransform(vtkMatrix4x4* matrix); // nullptr = identity
  void GetTextureTransform(double elements[16]) const;
  /// Convenience: texture = (data − origin) · scale, i.e. a uniform scale about a point.
  void SetTextureTransformToScale(double scale, double originX, double originY, double originZ);
  /// How much the transform stretches lengths at most (its largest singular value): footprints
  /// are multiplied by it.
  double GetFootprintScale() const { return this->FootprintScale; }
  ///@}

  /// Bounds of EvaluateScalar for the current parameters (for transfer functions and images).
  virtual void GetScalarRange(double range[2]) const = 0;

  /// Empty when every parameter is usable; otherwise one sentence naming the bad parameter.
  /// Subclasses append their own checks to the base class's (the transform).
  virtual std::string GetParameterError() const;

  /// Rebuilds the lookup tables too (see ParametersChanged).
  void Modified() override;

protected:
  vtkTxkSolidTexture();
  ~vtkTxkSolidTexture() override;

  ///@{
  /// The material, at a point already in texture space with a footprint in texture units
  /// (finite, >= 0). Must be thread-safe and must not return NaN.
  virtual void EvaluateTextureRGBA(const double point[3], double footprint, float rgba[4]) const = 0;
  virtual double EvaluateTextureScalar(const double point[3], double footprint) const = 0;
  ///@}

  /// Called by Modified() (and by subclass constructors): rebuild any cached evaluation state.
  virtual void ParametersChanged() {}

  /// Data point -> texture point; false (and no output) when the point is not finite.
  bool ToTextureSpace(const double point[3], double footprint, double texturePoint[3],
    double* textureFootprint) const;

private:
  double Transform[16];
  double FootprintScale = 1.0;
  bool TransformIsIdentity = true;

  bool EvaluateArray(vtkDataArray* points, vtkDataArray* footprints, vtkFloatArray* out, bool rgba);

  vtkTxkSolidTexture(const vtkTxkSolidTexture&) = delete;
  void operator=(const vtkTxkSolidTexture&) = delete;
};

#endif
