#include "vtkTxkSheppLoganSource.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <array>
#include <cmath>

vtkStandardNewMacro(vtkTxkSheppLoganSource);

namespace
{
struct Ellipsoid
{
  double Center[3];
  double SemiAxes[3];
  double BetaDegrees; // rotation of the first semi-axis about z, from x towards y
  double Density[2];  // KAK_SLANEY, YU_YE_WANG
};

// Kak & Slaney, table 3.2 (densities of the second column: Yu, Ye & Wang).
constexpr std::array<Ellipsoid, 10> Phantom{ {
  { { 0.0, 0.0, 0.0 }, { 0.69, 0.92, 0.9 }, 0.0, { 2.0, 1.0 } },          // skull
  { { 0.0, 0.0, 0.0 }, { 0.6624, 0.874, 0.88 }, 0.0, { -0.98, -0.8 } },   // brain
  { { -0.22, 0.0, -0.25 }, { 0.41, 0.16, 0.21 }, 108.0, { -0.02, -0.2 } }, // ventricles
  { { 0.22, 0.0, -0.25 }, { 0.31, 0.11, 0.22 }, 72.0, { -0.02, -0.2 } },
  { { 0.0, 0.35, -0.25 }, { 0.21, 0.25, 0.5 }, 0.0, { 0.02, 0.2 } },
  { { 0.0, 0.1, -0.25 }, { 0.046, 0.046, 0.046 }, 0.0, { 0.02, 0.2 } },
  { { -0.08, -0.65, -0.25 }, { 0.046, 0.023, 0.02 }, 0.0, { 0.01, 0.1 } },
  { { 0.06, -0.65, -0.25 }, { 0.046, 0.023, 0.02 }, 90.0, { 0.01, 0.1 } },
  { { 0.06, -0.105, 0.625 }, { 0.056, 0.04, 0.1 }, 90.0, { 0.02, 0.2 } },
  { { 0.0, 0.1, 0.625 }, { 0.056, 0.056, 0.1 }, 0.0, { -0.02, -0.2 } },
} };

// The ellipsoids in the form the inner loop wants: inverse semi-axes and the rotation's cosine/sine.
struct PreparedEllipsoid
{
  double Center[3];
  double InverseAxes[3];
  double Cos, Sin;
  double Density;
};

std::array<PreparedEllipsoid, 10> Prepare(int variant)
{
  std::array<PreparedEllipsoid, 10> prepared{};
  for (std::size_t k = 0; k < Phantom.size(); ++k)
  {
    const Ellipsoid& e = Phantom[k];
    PreparedEllipsoid& p = prepared[k];
    const double beta = e.BetaDegrees * 3.14159265358979323846 / 180.0;
    // Exact values at the multiples of 90 degrees, so on-axis points are classified exactly.
    p.Cos = e.BetaDegrees == 90.0 ? 0.0 : std::cos(beta);
    p.Sin = e.BetaDegrees == 0.0 ? 0.0 : e.BetaDegrees == 90.0 ? 1.0 : std::sin(beta);
    for (int i = 0; i < 3; ++i)
    {
      p.Center[i] = e.Center[i];
      p.InverseAxes[i] = 1.0 / e.SemiAxes[i];
    }
    p.Density = e.Density[variant];
  }
  return prepared;
}

double Density(const std::array<PreparedEllipsoid, 10>& ellipsoids, const double q[3])
{
  double density = 0.0;
  for (const PreparedEllipsoid& e : ellipsoids)
  {
    const double dx = q[0] - e.Center[0];
    const double dy = q[1] - e.Center[1];
    const double dz = q[2] - e.Center[2];
    // Rotate by -beta about z into the ellipsoid's own axes.
    const double u = (e.Cos * dx + e.Sin * dy) * e.InverseAxes[0];
    const double v = (-e.Sin * dx + e.Cos * dy) * e.InverseAxes[1];
    const double w = dz * e.InverseAxes[2];
    if (u * u + v * v + w * w <= 1.0)
    {
      density += e.Density;
    }
  }
  return density;
}
} // namespace

vtkTxkSheppLoganSource::vtkTxkSheppLoganSource()
{
  this->SetNumberOfInputPorts(0);
}

void vtkTxkSheppLoganSource::SetDimensions(int nx, int ny, int nz)
{
  this->SetWholeExtent(0, nx - 1, 0, ny - 1, 0, nz - 1);
}

double vtkTxkSheppLoganSource::EvaluateDensity(const double point[3], int variant)
{
  return Density(Prepare(variant == YU_YE_WANG ? YU_YE_WANG : KAK_SLANEY), point);
}

bool vtkTxkSheppLoganSource::HasValidParameters() const
{
  return std::isfinite(this->Scale) && this->Scale > 0.0 &&
    this->WholeExtent[1] >= this->WholeExtent[0] && this->WholeExtent[3] >= this->WholeExtent[2] &&
    this->WholeExtent[5] >= this->WholeExtent[4];
}

void vtkTxkSheppLoganSource::ComputeGeometry(double origin[3], double spacing[3]) const
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const int samples = this->WholeExtent[2 * axis + 1] - this->WholeExtent[2 * axis] + 1;
    // A single sample sits at the centre; its "voxel" then covers the whole cube.
    spacing[axis] = samples > 1 ? 2.0 * this->Scale / (samples - 1) : 2.0 * this->Scale;
    const double first = samples > 1 ? -this->Scale : 0.0;
    origin[axis] = first - this->WholeExtent[2 * axis] * spacing[axis];
  }
}

int vtkTxkSheppLoganSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double origin[3], spacing[3];
  this->ComputeGeometry(origin, spacing);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->WholeExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

int vtkTxkSheppLoganSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  output->Initialize();
  if (!this->HasValidParameters())
  {
    vtkErrorMacro("Cannot make a phantom of whole extent ("
      << this->WholeExtent[0] << " " << this->WholeExtent[1] << ", " << this->WholeExtent[2] << " "
      << this->WholeExtent[3] << ", " << this->WholeExtent[4] << " " << this->WholeExtent[5]
      << ") and scale " << this->Scale
      << ": every axis needs at least one sample and the scale must be finite and positive.");
    return 1;
  }

  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  double origin[3], spacing[3];
  this->ComputeGeometry(origin, spacing);
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    return 1; // nothing requested
  }

  vtkNew<vtkFloatArray> density;
  density->SetName("Density");
  const vtkIdType nx = extent[1] - extent[0] + 1;
  const vtkIdType ny = extent[3] - extent[2] + 1;
  const vtkIdType nz = extent[5] - extent[4] + 1;
  density->SetNumberOfTuples(nx * ny * nz);
  float* values = density->GetPointer(0);

  const std::array<PreparedEllipsoid, 10> ellipsoids = Prepare(this->Variant);
  const int samples = this->SamplesPerAxis;
  const double inverseScale = 1.0 / this->Scale;
  const double weight = 1.0 / (samples * samples * samples);
  // In phantom units: voxel spacing, and the offsets of the sub-samples from the voxel centre.
  double step[3], offset[3][16];
  for (int axis = 0; axis < 3; ++axis)
  {
    step[axis] = spacing[axis] * inverseScale;
    for (int s = 0; s < samples; ++s)
    {
      offset[axis][s] = samples == 1 ? 0.0 : ((s + 0.5) / samples - 0.5) * step[axis];
    }
  }

  vtkSMPTools::For(0, nz * ny, [&](vtkIdType beginRow, vtkIdType endRow) {
    for (vtkIdType row = beginRow; row < endRow; ++row)
    {
      const vtkIdType k = row / ny;
      const vtkIdType j = row % ny;
      double centre[3];
      centre[1] = (origin[1] + (extent[2] + j) * spacing[1]) * inverseScale;
      centre[2] = (origin[2] + (extent[4] + k) * spacing[2]) * inverseScale;
      float* out = values + row * nx;
      for (vtkIdType i = 0; i < nx; ++i)
      {
        centre[0] = (origin[0] + (extent[0] + i) * spacing[0]) * inverseScale;
        double sum = 0.0;
        double q[3];
        for (int sz = 0; sz < samples; ++sz)
        {
          q[2] = centre[2] + offset[2][sz];
          for (int sy = 0; sy < samples; ++sy)
          {
            q[1] = centre[1] + offset[1][sy];
            for (int sx = 0; sx < samples; ++sx)
            {
              q[0] = centre[0] + offset[0][sx];
              sum += Density(ellipsoids, q);
            }
          }
        }
        out[i] = static_cast<float>(sum * weight);
      }
    }
  });
  output->GetPointData()->SetScalars(density);
  return 1;
}

void vtkTxkSheppLoganSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Variant: " << (this->Variant == YU_YE_WANG ? "Yu-Ye-Wang" : "Kak-Slaney") << "\n";
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " "
     << this->WholeExtent[2] << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " "
     << this->WholeExtent[5] << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "SamplesPerAxis: " << this->SamplesPerAxis << "\n";
}
