/**
 * @class   vtkTxkProbeVolumeTexture
 * @brief   samples a 3D volume texture at the points of any dataset, with optional 3D mip-mapping
 *
 * Input port 0 takes any vtkDataSet: its points are the sample positions (world coordinates).
 * Input port 1 takes the volume: a vtkImageData with point scalars of any type and 1 to 4
 * components (origin, spacing, direction matrix and extent honoured), or the bricked sparse form,
 * a vtkMultiBlockDataSet of vtkImageData bricks of one grid with the field array "TxkBackground"
 * (what vtkTxkOpenVDBReader produces; see IO/OpenVDB).
 *
 * Methods (numbered as txk::VolumeFilter):
 * - NEAREST: the voxel nearest to the point;
 * - TRILINEAR: the 8 voxels around it (matches vtkProbeFilter and vtkImageInterpolator's linear
 *   mode inside the volume);
 * - MIP_TRILINEAR: trilinear in the two levels of a 3D mip pyramid around the point's level of
 *   detail log2(d) + LodBias, blended linearly. d is the footprint in voxels: the longest of the
 *   three footprint edges (world-space Jacobian columns) measured in voxels. The footprint comes
 *   from FootprintSource: SAMPLE_SPACING (the global SampleSpacing, an isotropic step in world
 *   units), SPACING_ARRAY (the 1-component point array FootprintArrayName, a per-point isotropic
 *   step) or JACOBIAN_ARRAY (the 9-component point array FootprintArrayName, the world-space
 *   Jacobian row by row: component 3·r + c is row r of column c, each column one edge).
 *   The pyramid is built lazily: only the bricks (8^3 voxels) of the levels the points reach.
 *   It is kept between executions while the volume is unchanged.
 *
 * Outside the volume each axis follows its wrap mode (WrapX/Y/Z, numbered as txk::WrapMode):
 * CLAMP repeats the face voxels (vtkImageInterpolator's Clamp), REPEAT tiles the volume with the
 * period of its point count, MIRROR reflects it, BORDER gives BorderValue for indices outside
 * [0, n) (it fades in over the half voxel past the last one). Points that are NaN or infinite
 * get BorderValue; nothing else can produce NaN (non-finite volumes are refused).
 *
 * The output is a shallow copy of input 0 with one more float point array, OutputArrayName
 * (default "VolumeTexture", as many components as the volume), and field data:
 * "TxkPyramidLevels" (1 value), and per level (one tuple per level, level 0 first)
 * "TxkPyramidBricksBuilt", "TxkPyramidActiveBricks", "TxkPyramidTileBricks" (inactive bricks of
 * one non-background value, such as a level set's inside, shared and not stored),
 * "TxkPyramidVoxelsBuilt" and "TxkPyramidBytes" (level 0: the source volume). A sparse volume's
 * inactive tiles (the field array "TxkTiles" of vtkTxkOpenVDBReader's sparse output) read their own
 * value, as in OpenVDB.
 * An input array with the output's name is replaced, and loses any role it had (with the name of
 * the input's texture coordinates or normals, the output has none).
 *
 * Bad input gives one error message and an empty output: no or empty volume, scalars with more
 * than 4 components or non-finite values, an inconsistent sparse volume, NaN/infinite points,
 * a missing footprint array or one of the wrong size, or a negative or non-finite SampleSpacing.
 */
#ifndef vtkTxkProbeVolumeTexture_h
#define vtkTxkProbeVolumeTexture_h

#include "vtkDataSetAlgorithm.h"
#include "vtkTxkFiltersVolumeModule.h"

#include <memory>

class VTKTXKFILTERSVOLUME_EXPORT vtkTxkProbeVolumeTexture : public vtkDataSetAlgorithm
{
public:
  static vtkTxkProbeVolumeTexture* New();
  vtkTypeMacro(vtkTxkProbeVolumeTexture, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The volume (input port 1).
  void SetVolumeConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetVolumeData(vtkDataObject* volume) { this->SetInputData(1, volume); }

  /// Numbered as txk::VolumeFilter.
  enum Methods
  {
    NEAREST = 0,
    TRILINEAR = 1,
    MIP_TRILINEAR = 2
  };

  /// Numbered as txk::WrapMode.
  enum WrapModes
  {
    CLAMP = 0,
    REPEAT = 1,
    MIRROR = 2,
    BORDER = 3
  };

  enum FootprintSources
  {
    SAMPLE_SPACING = 0,
    SPACING_ARRAY = 1,
    JACOBIAN_ARRAY = 2
  };

  ///@{
  /// The sampling method (default TRILINEAR).
  vtkSetClampMacro(Method, int, NEAREST, MIP_TRILINEAR);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /// Wrap mode per axis of the volume's index space (default CLAMP).
  vtkSetClampMacro(WrapX, int, CLAMP, BORDER);
  vtkGetMacro(WrapX, int);
  vtkSetClampMacro(WrapY, int, CLAMP, BORDER);
  vtkGetMacro(WrapY, int);
  vtkSetClampMacro(WrapZ, int, CLAMP, BORDER);
  vtkGetMacro(WrapZ, int);
  ///@}

  ///@{
  /// The value of BORDER and of non-finite points (default 0 0 0 0; the first components are used).
  vtkSetVector4Macro(BorderValue, double);
  vtkGetVector4Macro(BorderValue, double);
  ///@}

  ///@{
  /// Where MIP_TRILINEAR's footprint comes from (default SAMPLE_SPACING).
  vtkSetClampMacro(FootprintSource, int, SAMPLE_SPACING, JACOBIAN_ARRAY);
  vtkGetMacro(FootprintSource, int);
  ///@}

  ///@{
  /// The isotropic sample step in world units for SAMPLE_SPACING (default 0: level 0).
  vtkSetMacro(SampleSpacing, double);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /// The point array for SPACING_ARRAY (1 component) or JACOBIAN_ARRAY (9 components).
  vtkSetStringMacro(FootprintArrayName);
  vtkGetStringMacro(FootprintArrayName);
  ///@}

  ///@{
  /// Added to the level of detail (default 0): positive blurs, negative sharpens.
  vtkSetMacro(LodBias, double);
  vtkGetMacro(LodBias, double);
  ///@}

  ///@{
  /// Name of the output point array (default "VolumeTexture").
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

protected:
  vtkTxkProbeVolumeTexture();
  ~vtkTxkProbeVolumeTexture() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// No input or a non-dataset one gets an empty output, so the executive names the problem.
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = TRILINEAR;
  int WrapX = CLAMP;
  int WrapY = CLAMP;
  int WrapZ = CLAMP;
  double BorderValue[4] = { 0, 0, 0, 0 };
  int FootprintSource = SAMPLE_SPACING;
  double SampleSpacing = 0.0;
  char* FootprintArrayName = nullptr;
  double LodBias = 0.0;
  char* OutputArrayName = nullptr;

private:
  vtkTxkProbeVolumeTexture(const vtkTxkProbeVolumeTexture&) = delete;
  void operator=(const vtkTxkProbeVolumeTexture&) = delete;

  struct Cache;
  std::unique_ptr<Cache> VolumeCache;
};

#endif
