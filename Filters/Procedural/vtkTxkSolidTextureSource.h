/**
 * @class   vtkTxkSolidTextureSource
 * @brief   samples a solid texture into a 2D or 3D vtkImageData
 *
 * Acquisition for the image-texture paths: the texture (any vtkTxkSolidTexture) is evaluated
 * at the points of an image with WholeExtent, Origin and Spacing (a 2D image is an extent one
 * sample thick). Only the requested update extent is computed, so a streamed or sliced consumer
 * pays only for what it asks for (GetNumberOfEvaluatedSamples reports the last update's count).
 *
 * The footprint of every sample is the largest spacing among the axes with more than one
 * sample (the largest spacing for a single voxel), so a band-limited texture is filtered for the
 * image's resolution; set BandLimit off on the texture to point-sample instead.
 *
 * OutputMode: RGBA_SRGB_UCHAR (default; colour sRGB-encoded for display, alpha linear),
 * RGBA_LINEAR_FLOAT, or SCALAR_FLOAT (EvaluateScalar: noise, pattern or density). The array is
 * named OutputArrayName (default "SolidTexture") and set as the active scalars.
 *
 * Bad input (no texture, invalid texture parameters, an empty or inverted extent, a spacing
 * that is not finite and > 0, a non-finite origin) gives one error and an empty image.
 */
#ifndef vtkTxkSolidTextureSource_h
#define vtkTxkSolidTextureSource_h

#include "vtkImageAlgorithm.h"
#include "vtkTxkFiltersProceduralModule.h"

#include <string>

class vtkTxkSolidTexture;

class VTKTXKFILTERSPROCEDURAL_EXPORT vtkTxkSolidTextureSource : public vtkImageAlgorithm
{
public:
  static vtkTxkSolidTextureSource* New();
  vtkTypeMacro(vtkTxkSolidTextureSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The texture to sample (required).
  virtual void SetTexture(vtkTxkSolidTexture* texture);
  vtkGetObjectMacro(Texture, vtkTxkSolidTexture);
  ///@}

  ///@{
  /// The image geometry (default extent 0 63 0 63 0 63, origin 0, spacing 1/63: the unit cube).
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  ///@}

  enum OutputModes
  {
    RGBA_SRGB_UCHAR = 0,
    RGBA_LINEAR_FLOAT = 1,
    SCALAR_FLOAT = 2
  };
  ///@{
  vtkSetClampMacro(OutputMode, int, RGBA_SRGB_UCHAR, SCALAR_FLOAT);
  vtkGetMacro(OutputMode, int);
  void SetOutputModeToRGBASRGBUChar() { this->SetOutputMode(RGBA_SRGB_UCHAR); }
  void SetOutputModeToRGBALinearFloat() { this->SetOutputMode(RGBA_LINEAR_FLOAT); }
  void SetOutputModeToScalarFloat() { this->SetOutputMode(SCALAR_FLOAT); }
  ///@}

  ///@{
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  /// Samples evaluated by the last update (the update extent's size, 0 after an error).
  vtkGetMacro(NumberOfEvaluatedSamples, vtkIdType);

  /// Includes the texture's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkTxkSolidTextureSource();
  ~vtkTxkSolidTextureSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  vtkTxkSolidTexture* Texture = nullptr;
  int WholeExtent[6] = { 0, 63, 0, 63, 0, 63 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0 / 63, 1.0 / 63, 1.0 / 63 };
  int OutputMode = RGBA_SRGB_UCHAR;
  char* OutputArrayName = nullptr;
  vtkIdType NumberOfEvaluatedSamples = 0;

private:
  // Empty when the parameters are usable.
  std::string CheckParameters() const;
  std::string InformationError;

  vtkTxkSolidTextureSource(const vtkTxkSolidTextureSource&) = delete;
  void operator=(const vtkTxkSolidTextureSource&) = delete;
};

#endif
