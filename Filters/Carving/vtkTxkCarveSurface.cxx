#include "vtkTxkCarveSurface.h"

#include "vtkTxkCarvingHelpers.h"
#include "vtkTxkPieceRequests.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataArrayRange.h"
#include "vtkFlyingEdges3D.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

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

// Marks as ghost cells the triangles of voxels outside the owned point extent. A triangle lies in
// the closed voxel that made it, so it goes to its centre's voxel; a centre on a voxel face goes
// to the voxel above it, the same choice on every piece, so that exactly one piece keeps it.
void MarkTrianglesOutside(vtkPolyData* surface, vtkImageData* volume, const int owned[6], const int whole[6])
{
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(surface->GetNumberOfCells());
  vtkCellArray* triangles = surface->GetPolys();
  vtkPoints* points = surface->GetPoints();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    triangles->GetCellAtId(c, ids);
    double centre[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double x[3];
      points->GetPoint(ids->GetId(k), x);
      for (int d = 0; d < 3; ++d)
      {
        centre[d] += x[d] / static_cast<double>(ids->GetNumberOfIds());
      }
    }
    double index[3];
    volume->TransformPhysicalPointToContinuousIndex(centre, index);
    bool inside = true;
    for (int d = 0; d < 3 && inside; ++d)
    {
      const double voxel = std::clamp(std::floor(index[d]), static_cast<double>(whole[2 * d]),
        static_cast<double>(whole[2 * d + 1] - 1));
      inside = voxel >= owned[2 * d] && voxel < owned[2 * d + 1];
    }
    ghosts->SetValue(c, inside ? 0 : vtkDataSetAttributes::DUPLICATECELL);
  }
  surface->GetCellData()->AddArray(ghosts);
}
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

int vtkTxkCarveSurface::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  // The normals at a piece's boundary are central differences reaching one voxel into the next
  // piece: ask for that layer.
  vtkTxk::RequestNeighbourGhostExtent(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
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
  // The piece's range tells whether it reaches IsoValue; the cut's slope comes from the whole
  // volume's, so that pieces meet.
  vtkTxkCarving::DensityRange whole = range;
  vtkTxkCarving::WholeVolumeRange(outputVector->GetInformationObject(0), volumeError.empty(), &whole);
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
  // A cut is given the slope of a density edge spanning the whole volume's range over 4 voxels.
  const double slope = std::max(whole.Max - whole.Min, 1e-30) / (4.0 * largestSpacing);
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

  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int owned[6];
  if (vtkTxk::OwnedPieceExtent(inInfo, outInfo, owned))
  {
    int requested[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
    bool complete = true;
    for (int d = 0; d < 3; ++d)
    {
      complete = complete && extent[2 * d] <= requested[2 * d] && extent[2 * d + 1] >= requested[2 * d + 1];
    }
    if (!complete)
    {
      vtkWarningMacro("The input brought less than the voxel layer asked for around this piece: "
                      "normals on the piece's boundary see only this piece.");
    }
    MarkTrianglesOutside(output, input, owned, inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
    vtkTxk::RemoveNeighbourGhostLevel(output, outInfo);
  }
  return 1;
}

void vtkTxkCarveSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "CarvingFunction: " << this->CarvingFunction.GetPointer() << "\n";
}
