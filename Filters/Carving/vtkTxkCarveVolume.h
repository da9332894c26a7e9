/**
 * @class   vtkTxkCarveVolume
 * @brief   an RGBA volume of a density volume carved out of a solid texture
 *
 * Input 0 is a density volume (vtkImageData with one scalar component of any type: a CT or MRI
 * scan, or vtkTxkSheppLoganSource). The output has the same geometry and one 4-component
 * unsigned char point array "RGBA" for direct volume rendering with IndependentComponents off
 * (give the volume property's scalar opacity an identity ramp 0 -> 0, 255 -> 1 on component 3):
 *
 *   RGB   = the SolidTexture evaluated at the voxel's physical position (object space), sRGB-encoded,
 *           with the footprint of the largest voxel spacing;
 *   alpha = 255 · OpacityFunction(density) · texture alpha · carving coverage.
 *
 * Because the texture is evaluated in object space, a cut shows the material's interior: the
 * grain continues through it.
 *
 * Mapper: vtkFixedPointVolumeRayCastMapper shades dependent RGBA data by the gradient of the
 * alpha component (the object's shape and the cut faces). VTK 9.2's vtkGPUVolumeRayCastMapper
 * was seen to shade by the gradient of the red component instead (a constant colour renders
 * unshaded, and wood rings look embossed), even with ComputeNormalFromOpacity on.
 *
 * Carving: the CarvingFunction (any vtkImplicitFunction: vtkPlane, vtkPlanes, vtkBox, vtkSphere or
 * their vtkImplicitBoolean combinations) cuts away the region where it is negative (behind a
 * vtkPlane, inside a vtkBox or a convex vtkPlanes region; a vtkImplicitBoolean UNION of tools
 * removes the union of their regions). Its value divided by its gradient's length is taken as a
 * signed distance, and the coverage ramps from 0 to 1 over CarvingEdgeWidth voxels (default 1)
 * centred on the cut, so the cut face is antialiased; 0 makes a hard cut. An optional mask
 * (input 1, same extent and geometry as input 0, one component) also removes every voxel where
 * it is 0.
 *
 * Only what the scene needs is evaluated: the texture is evaluated at the visible voxels (alpha
 * > 0) and at their 26 neighbours (the renderer interpolates colours across each cell, so an
 * invisible voxel next to a visible one still shows); every other voxel is (0, 0, 0, 0). The
 * carving function is evaluated only where the opacity is non-zero. EvaluateEverywhere evaluates
 * the texture at every voxel instead (the reference the saving is measured against; the alpha
 * channel is the same). Only the requested update extent is computed (the input is requested
 * one voxel larger, for the neighbours).
 *
 * After an update, GetNumberOfVoxels(), GetNumberOfVisibleVoxels(), GetNumberOfEvaluatedVoxels(),
 * GetTextureSeconds() (wall time spent evaluating the texture) and GetTotalSeconds() report the
 * work done; the output's field data carries the same as "CarveVoxelCounts" (total, visible,
 * evaluated) and "CarveSeconds" (texture, total).
 *
 * Bad input gives one error and an empty output: no input or an empty volume, a volume without
 * scalars or with more than one component, a NaN or infinite density, no OpacityFunction or one
 * that is zero over the whole density range, no SolidTexture or one whose parameters are
 * invalid, a mask whose extent, origin or spacing differ from the volume's. A carving function
 * that removes everything is not an error: the output is then fully transparent and nothing is
 * evaluated.
 */
#ifndef vtkTxkCarveVolume_h
#define vtkTxkCarveVolume_h

#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"
#include "vtkTxkFiltersCarvingModule.h"

class vtkImplicitFunction;
class vtkPiecewiseFunction;
class vtkTxkSolidTexture;

class VTKTXKFILTERSCARVING_EXPORT vtkTxkCarveVolume : public vtkImageAlgorithm
{
public:
  static vtkTxkCarveVolume* New();
  vtkTypeMacro(vtkTxkCarveVolume, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The material (required), evaluated at voxel positions in the volume's physical coordinates.
  void SetSolidTexture(vtkTxkSolidTexture* texture);
  vtkTxkSolidTexture* GetSolidTexture();
  ///@}

  ///@{
  /// Opacity (0..1) as a function of the density (required).
  void SetOpacityFunction(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetOpacityFunction();
  ///@}

  ///@{
  /// The carving tool (optional): the region where it is negative is cut away.
  void SetCarvingFunction(vtkImplicitFunction* function);
  vtkImplicitFunction* GetCarvingFunction();
  ///@}

  ///@{
  /// Width of the cut's antialiasing ramp in voxels (default 1; 0 = hard cut).
  vtkSetClampMacro(CarvingEdgeWidth, double, 0.0, 100.0);
  vtkGetMacro(CarvingEdgeWidth, double);
  ///@}

  ///@{
  /// Evaluate the texture at every voxel (the reference; default off).
  vtkSetMacro(EvaluateEverywhere, bool);
  vtkGetMacro(EvaluateEverywhere, bool);
  vtkBooleanMacro(EvaluateEverywhere, bool);
  ///@}

  ///@{
  /// Optional mask on input port 1: voxels where it is 0 are cut away.
  void SetMaskConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetMaskData(vtkDataObject* mask) { this->SetInputData(1, mask); }
  ///@}

  ///@{
  /// What the last update did.
  vtkGetMacro(NumberOfVoxels, vtkIdType);
  vtkGetMacro(NumberOfVisibleVoxels, vtkIdType);
  vtkGetMacro(NumberOfEvaluatedVoxels, vtkIdType);
  vtkGetMacro(TextureSeconds, double);
  vtkGetMacro(TotalSeconds, double);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkTxkCarveVolume();
  ~vtkTxkCarveVolume() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkSmartPointer<vtkTxkSolidTexture> SolidTexture;
  vtkSmartPointer<vtkPiecewiseFunction> OpacityFunction;
  vtkSmartPointer<vtkImplicitFunction> CarvingFunction;
  double CarvingEdgeWidth = 1.0;
  bool EvaluateEverywhere = false;

  vtkIdType NumberOfVoxels = 0;
  vtkIdType NumberOfVisibleVoxels = 0;
  vtkIdType NumberOfEvaluatedVoxels = 0;
  double TextureSeconds = 0.0;
  double TotalSeconds = 0.0;

private:
  vtkTxkCarveVolume(const vtkTxkCarveVolume&) = delete;
  void operator=(const vtkTxkCarveVolume&) = delete;
};

#endif
