/**
 * @class   vtkTxkImageSolidTexture
 * @brief   a solid texture read from a 3D image (vtkImageData), mip-filtered by the footprint
 *
 * Texture space is the image's world space (origin, spacing and direction matrix honoured): the
 * TextureTransform of vtkTxkSolidTexture maps data points there. Lookups are trilinear on a lazy
 * 3D mip pyramid (only the 8^3 bricks that lookups reach are built); the footprint, converted
 * from texture units into voxels through the image geometry, picks and blends two levels, so a
 * coarse sampling sees the local mean instead of aliasing.
 *
 * The image's point scalars (active scalars, else the only point array with 1..4 components):
 *  - 1 component: EvaluateScalar is the raw (filtered) value, any type; GetScalarRange is the
 *    image's value range. Colour: t = (v - lo) / (hi - lo) clamped to [0,1], with [lo, hi] the
 *    ValueRange (or the image's range when ValueRange is empty, min >= max), then the colour
 *    points (AddColorPoint) or grey (t, t, t, 1) when there are none. The value is filtered before
 *    it is coloured.
 *  - 3 or 4 components: RGB(A) colour. unsigned char / unsigned short are scaled to [0,1], other
 *    types are used as they are; ColorEncoding AUTOMATIC decodes sRGB for unsigned char only
 *    (what vtkTxkSolidTextureSource writes by default), LINEAR / SRGB force it. Decoding and
 *    scaling happen once, before filtering (filtering in linear light). Colours are clamped to
 *    [0,1]; a missing alpha is 1. EvaluateScalar is the Rec. 709 luminance of the linear colour.
 *  - none, no points, 2 or more than 4 components, non-finite values: GetParameterError() says so.
 *
 * Wrap mode per axis: REPEAT by default, so a small solid texture tiles space; CLAMP, MIRROR,
 * BORDER (transparent black / scalar 0 outside) as in txk::WrapMode.
 *
 * The image can also come from an algorithm (SetImageSource, for ParaView): its first output is
 * updated when the cached volume is refreshed. The volume is cached and refreshed by Modified()
 * and by GetParameterError() whenever the image (or source) changed since; consumers call
 * GetParameterError() before evaluating, which keeps the const evaluation build-free.
 *
 * Threads: evaluation is const and thread-safe; each thread keeps its own mip sampler (a small
 * thread-local cache), so no lock is taken per lookup.
 */
#ifndef vtkTxkImageSolidTexture_h
#define vtkTxkImageSolidTexture_h

#include "vtkSmartPointer.h"
#include "vtkTxkFiltersVolumeModule.h"
#include "vtkTxkSolidTexture.h"

#include <memory>

class vtkAlgorithm;
class vtkImageData;

class VTKTXKFILTERSVOLUME_EXPORT vtkTxkImageSolidTexture : public vtkTxkSolidTexture
{
public:
  static vtkTxkImageSolidTexture* New();
  vtkTypeMacro(vtkTxkImageSolidTexture, vtkTxkSolidTexture);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum WrapModes
  {
    CLAMP = 0,
    REPEAT = 1,
    MIRROR = 2,
    BORDER = 3
  };
  enum FilterModes
  {
    NEAREST = 0,
    TRILINEAR = 1,
    MIP_TRILINEAR = 2
  };
  enum ColorEncodings
  {
    AUTOMATIC = 0,
    LINEAR = 1,
    SRGB = 2
  };

  ///@{
  /// The 3D image (takes precedence over ImageSource).
  void SetImage(vtkImageData* image);
  vtkImageData* GetImage();
  ///@}

  ///@{
  /// An algorithm whose first output (a vtkImageData) is the image; updated on refresh.
  void SetImageSource(vtkAlgorithm* source);
  vtkAlgorithm* GetImageSource();
  ///@}

  ///@{
  /// Wrap mode per axis of the image (default REPEAT).
  vtkSetClampMacro(WrapX, int, CLAMP, BORDER);
  vtkGetMacro(WrapX, int);
  vtkSetClampMacro(WrapY, int, CLAMP, BORDER);
  vtkGetMacro(WrapY, int);
  vtkSetClampMacro(WrapZ, int, CLAMP, BORDER);
  vtkGetMacro(WrapZ, int);
  void SetWrap(int mode)
  {
    this->SetWrapX(mode);
    this->SetWrapY(mode);
    this->SetWrapZ(mode);
  }
  ///@}

  ///@{
  /// Filtering (default MIP_TRILINEAR; NEAREST and TRILINEAR ignore the footprint).
  vtkSetClampMacro(Filter, int, NEAREST, MIP_TRILINEAR);
  vtkGetMacro(Filter, int);
  ///@}

  ///@{
  /// Added to the level of detail log2(footprint in voxels) (default 0).
  vtkSetMacro(LodBias, double);
  vtkGetMacro(LodBias, double);
  ///@}

  ///@{
  /// How 3-4 component colours are encoded (default AUTOMATIC: sRGB for unsigned char).
  vtkSetClampMacro(ColorEncoding, int, AUTOMATIC, SRGB);
  vtkGetMacro(ColorEncoding, int);
  ///@}

  ///@{
  /// Values mapped to t = 0 and 1 for 1-component colour (empty, min >= max: the image's range).
  vtkSetVector2Macro(ValueRange, double);
  vtkGetVector2Macro(ValueRange, double);
  ///@}

  ///@{
  /// Colour ramp for 1-component images: linear RGBA in [0,1] at t in [0,1]; none = grey.
  void AddColorPoint(double t, double r, double g, double b, double a);
  void RemoveAllColorPoints();
  int GetNumberOfColorPoints() const;
  ///@}

  /// Image range for 1 component, [0, 1] for colour; [0, 0] when unusable.
  void GetScalarRange(double range[2]) const override;
  std::string GetParameterError() const override;
  /// Includes the image's and the source's modification times.
  vtkMTimeType GetMTime() override;

  /// Number of channels of the cached volume (0 when unusable), for tests.
  int GetNumberOfChannels() const;
  /// Bytes of mip levels built so far (>= 1), to show lookups build lazily.
  std::size_t GetPyramidBuiltBytes() const;

protected:
  vtkTxkImageSolidTexture();
  ~vtkTxkImageSolidTexture() override;

  void EvaluateTextureRGBA(const double point[3], double footprint, float rgba[4]) const override;
  double EvaluateTextureScalar(const double point[3], double footprint) const override;
  void ParametersChanged() override;

  int WrapX = REPEAT;
  int WrapY = REPEAT;
  int WrapZ = REPEAT;
  int Filter = MIP_TRILINEAR;
  double LodBias = 0.0;
  int ColorEncoding = AUTOMATIC;
  double ValueRange[2] = { 0.0, 0.0 };

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;

  void Refresh() const;
  bool NeedsRefresh() const;
  void Sample(const double point[3], double footprint, float values[4]) const;

  vtkTxkImageSolidTexture(const vtkTxkImageSolidTexture&) = delete;
  void operator=(const vtkTxkImageSolidTexture&) = delete;
};

#endif
