/**
 * @class   vtkTxkSheppLoganSource
 * @brief   the 3D Shepp–Logan head phantom as a float density volume
 *
 * The phantom is the sum of ten uniform ellipsoids in the cube [-1, 1]³, with the centres,
 * semi-axes, rotations about z and densities of Kak & Slaney's 3D version (A. C. Kak and
 * M. Slaney, "Principles of Computerized Tomographic Imaging", IEEE Press 1988, table 3.2,
 * p. 102). KAK_SLANEY (default) uses their densities (skull 2.0, brain 1.02, ventricles 1.0,
 * the small tumours 1.03–1.04); YU_YE_WANG uses the higher-contrast densities of Yu, Ye and
 * Wang (SPIE 5535, 2004) on the same geometry (brain 0.2, ventricles 0.0, tumours 0.3–0.4).
 * A point is inside ellipsoid k when |R(−β_k)(p − c_k) / (a_k, b_k, c_k)| ≤ 1, where R(−β_k)
 * rotates by −β_k about z; the density at a point is the sum over the ellipsoids containing it.
 *
 * The output is a vtkImageData with one float point array "Density" whose WholeExtent is
 * chosen with SetWholeExtent (or SetDimensions); the phantom's cube [-1, 1]³ is scaled by
 * Scale (physical units per phantom unit; e.g. 100 for a head of ±100 mm) and sampled so that
 * the first and last index of each axis lie on its faces (an axis of one sample lies at 0).
 * Only the update extent a consumer requests is computed and allocated.
 *
 * SamplesPerAxis > 1 averages SamplesPerAxis³ sub-samples inside each voxel (a partial-volume
 * density, as a scanner would see it); 1 (default) point-samples at the voxel centres.
 *
 * An empty whole extent (a maximum below its minimum) or a Scale that is not finite and
 * positive gives one error and an empty output.
 */
#ifndef vtkTxkSheppLoganSource_h
#define vtkTxkSheppLoganSource_h

#include "vtkImageAlgorithm.h"
#include "vtkTxkFiltersCarvingModule.h"

class VTKTXKFILTERSCARVING_EXPORT vtkTxkSheppLoganSource : public vtkImageAlgorithm
{
public:
  static vtkTxkSheppLoganSource* New();
  vtkTypeMacro(vtkTxkSheppLoganSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Variants
  {
    KAK_SLANEY = 0, // the densities of Kak & Slaney's table
    YU_YE_WANG = 1  // the same ellipsoids with higher-contrast densities
  };

  ///@{
  /// Which densities (default KAK_SLANEY).
  vtkSetClampMacro(Variant, int, KAK_SLANEY, YU_YE_WANG);
  vtkGetMacro(Variant, int);
  void SetVariantToKakSlaney() { this->SetVariant(KAK_SLANEY); }
  void SetVariantToYuYeWang() { this->SetVariant(YU_YE_WANG); }
  ///@}

  ///@{
  /// The index extent of the whole volume (default 0 63 0 63 0 63).
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  /// WholeExtent 0..nx-1, 0..ny-1, 0..nz-1.
  void SetDimensions(int nx, int ny, int nz);
  ///@}

  ///@{
  /// Physical units per phantom unit (default 1): the volume spans [-Scale, Scale]³.
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /// Sub-samples per axis averaged in each voxel (default 1: point sampling).
  vtkSetClampMacro(SamplesPerAxis, int, 1, 16);
  vtkGetMacro(SamplesPerAxis, int);
  ///@}

  /// The phantom's density at a point of the phantom cube [-1, 1]³ (not scaled by Scale).
  static double EvaluateDensity(const double point[3], int variant);

protected:
  vtkTxkSheppLoganSource();
  ~vtkTxkSheppLoganSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Variant = KAK_SLANEY;
  int WholeExtent[6] = { 0, 63, 0, 63, 0, 63 };
  double Scale = 1.0;
  int SamplesPerAxis = 1;

private:
  bool HasValidParameters() const;
  void ComputeGeometry(double origin[3], double spacing[3]) const;

  vtkTxkSheppLoganSource(const vtkTxkSheppLoganSource&) = delete;
  void operator=(const vtkTxkSheppLoganSource&) = delete;
};

#endif
