#include "vtkTxkCarveSurface.h"

#include "vtkTxkCarvingHelpers.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkFlyingEdges3D.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkTxkCarveSurface);

namespace
{
// field = min(density - iso, slope * distance to the cut), with the distance evaluated only
// where the density term is non-negative (elsewhere it is the minimum anyway).
struct CarvedField
{
  double IsoValue;
  double Slope;
  vtkImplicitFunction* Carving;
  const int* Extent;
  const vtkTxkCarving::IndexToPhysical* ToPhysical;
  float* Field;
  vtkIdType Evaluations = 0;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    vtkSMPThreadLocal<vtkIdType> evaluations(0);
    vtkSMPTools::For(0, values.size(), [&](vtkIdType begin, vtkIdType end) {
      vtkIdType& count = evaluations.Local();
      for (vtkIdType v = begin; v < end; ++v)
      {
        double field = static_cast<double>(values[v]) - this->IsoValue;
        if (field >= 0.0 && this->Carving)
        {
          double p[3];
          (*this->ToPhysical)(static_cast<double>(this->Extent[0] + v % nx),
            static_cast<double>(this->Extent[2] + (v / nx) % ny),
            static_cast<double>(this->Extent[4] + v / (nx * ny)), p);
          field = std::min(field, this->Slope * vtkTxkCarving::SignedDistance(this->Carving, p));
          ++count;
        }
        this->Field[v] = static_cast<float>(field);
      }
    });
    for (vtkIdType c : evaluations)
    {
      this->Evaluations += c;
    }
  }
};
} // namespace

vtkTxkCarveSurface::vtkTxkCarveSurface() = default;
vtkTxkCarveSurface::~vtkTxkCarveSurface() = default;

void vtkTxkCarveSurface::SetCarvingFunction(vtkImplicitFunction* function)
{
  if (this->CarvingFunction != function)
  {
    this->CarvingFunction = function;
    this->Modified();
  }
}

vtkImplicitFunction* vtkTxkCarveSurface::GetCarvingFunction()
{
  return this->CarvingFunction;
}

vtkMTimeType vtkTxkCarveSurface::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->CarvingFunction)
  {
    time = std::max(time, this->CarvingFunction->GetMTime());
  }
  return time;
}

int vtkTxkCarveSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTxkCarveSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize(); // every early return leaves an empty output
  this->NumberOfCarvingEvaluations = 0;
  this->NumberOfVoxels = 0;

  vtkDataArray* density = nullptr;
  vtkTxkCarving::DensityRange range;
  const std::string volumeError = vtkTxkCarving::CheckDensityVolume(input, &density, &range);
  if (!volumeError.empty())
  {
    vtkErrorMacro(<< volumeError);
    return 1;
  }
  int dimensions[3];
  input->GetDimensions(dimensions);
  if (std::min({ dimensions[0], dimensions[1], dimensions[2] }) < 2)
  {
    vtkErrorMacro("The density volume is " << dimensions[0] << " x " << dimensions[1] << " x "
                                           << dimensions[2]
                                           << " samples: a surface needs at least two along every axis.");
    return 1;
  }
  const double* step = input->GetSpacing();
  if (step[0] == 0.0 || step[1] == 0.0 || step[2] == 0.0)
  {
    // Coincident samples along an axis: the surface's triangles would have no area, and no normal.
    vtkErrorMacro("The density volume's spacing is "
      << step[0] << ", " << step[1] << ", " << step[2]
      << ": a surface needs a nonzero one along every axis.");
    return 1;
  }
  if (!std::isfinite(this->IsoValue))
  {
    vtkErrorMacro("IsoValue is " << this->IsoValue << ": the surface's density must be finite.");
    return 1;
  }
  this->NumberOfVoxels = input->GetNumberOfPoints();
  if (this->IsoValue > range.Max)
  {
    return 1; // nothing reaches the surface density: no boundary
  }

  int extent[6];
  input->GetExtent(extent);
  double spacing[3];
  input->GetSpacing(spacing);
  const double largestSpacing =
    std::max({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  const vtkTxkCarving::IndexToPhysical toPhysical(input);
  if (this->CarvingFunction)
  {
    double p[3];
    toPhysical(extent[0], extent[2], extent[4], p);
    vtkTxkCarving::PrepareForThreads(this->CarvingFunction, p);
  }

  vtkNew<vtkFloatArray> field;
  field->SetName("CarvedDensity");
  field->SetNumberOfTuples(input->GetNumberOfPoints());
  // A cut is given the slope of a density edge spanning the whole range over 4 voxels.
  const double slope = std::max(range.Max - range.Min, 1e-30) / (4.0 * largestSpacing);
  CarvedField worker{ this->IsoValue, slope, this->CarvingFunction, extent, &toPhysical,
    field->GetPointer(0) };
  if (!vtkArrayDispatch::Dispatch::Execute(density, worker))
  {
    worker(density);
  }
  this->NumberOfCarvingEvaluations = worker.Evaluations;

  vtkNew<vtkImageData> carved;
  carved->CopyStructure(input);
  carved->GetPointData()->SetScalars(field);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(carved);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOn();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  output->ShallowCopy(contour->GetOutput());
  return 1;
}

void vtkTxkCarveSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "CarvingFunction: " << this->CarvingFunction.GetPointer() << "\n";
}
