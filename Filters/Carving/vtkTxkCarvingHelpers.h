// Pieces shared by the carving filters (private to Texkit::FiltersCarving).
#ifndef vtkTxkCarvingHelpers_h
#define vtkTxkCarvingHelpers_h

#include "vtkType.h"

#include <string>

class vtkDataArray;
class vtkImageData;
class vtkInformation;
class vtkImplicitFunction;

namespace vtkTxkCarving
{
/// Range of a volume's densities (finite values only).
struct DensityRange
{
  double Min = 0.0;
  double Max = 0.0;
};

/// Checks that the volume has points, all finite, and one finite scalar component per point.
/// Returns "" and sets *density and *range when it does, else one sentence for the caller's error
/// message.
std::string CheckDensityVolume(vtkImageData* volume, vtkDataArray** density, DensityRange* range);

/// The whole volume's density range in a distributed run (outputInfo: the filter's output
/// information during RequestData): every piece's range reduced over the ranks, so that
/// parameters taken from it are the same on every rank (a piece's own range would carve each
/// piece differently). A rank whose piece failed CheckDensityVolume (pieceChecked false) adds
/// nothing and gets *range unchanged. Collective: every rank calls it once, right after the
/// check, also one about to report an error. Serial: *range unchanged.
void WholeVolumeRange(vtkInformation* outputInfo, bool pieceChecked, DensityRange* range);

/// Index -> physical position of a vtkImageData (origin, spacing and direction), copied so
/// threads can use it freely.
struct IndexToPhysical
{
  double M[16];
  explicit IndexToPhysical(vtkImageData* image);
  void operator()(double i, double j, double k, double p[3]) const
  {
    p[0] = this->M[0] * i + this->M[1] * j + this->M[2] * k + this->M[3];
    p[1] = this->M[4] * i + this->M[5] * j + this->M[6] * k + this->M[7];
    p[2] = this->M[8] * i + this->M[9] * j + this->M[10] * k + this->M[11];
  }
};

/// The carving function's first-order signed distance F/|grad F| at p (positive = kept); when
/// the gradient vanishes or is not finite, +/-infinity by the sign of F.
double SignedDistance(vtkImplicitFunction* function, double p[3]);

/// Evaluates the function once outside any thread, so a transform or a composite function
/// finishes its lazy set-up before threads call it.
void PrepareForThreads(vtkImplicitFunction* function, const double p[3]);
}

#endif
