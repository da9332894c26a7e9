#include "vtkTxkProbeVolumeTexture.h"
#include "vtkTxkArrayChecks.h"
#include "vtkTxkOutputArrays.h"
#include "vtkTxkPieceRequests.h"

#include "vtkTxkVolumeConversion.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "txk/VolumeFootprint.h"
#include "txk/VolumeMipSampler.h"
#include "txk/VolumePyramid.h"

#include <atomic>
#include <cmath>
#include <memory>
#include <string>

vtkStandardNewMacro(vtkTxkProbeVolumeTexture);

// The pyramid of the last volume, kept while that volume object and its MTime are unchanged.
struct vtkTxkProbeVolumeTexture::Cache
{
  vtkDataObject* Volume = nullptr; // identity only, never dereferenced
  vtkMTimeType VolumeTime = 0;
  std::shared_ptr<txk::VolumePyramid> Pyramid;
};

vtkTxkProbeVolumeTexture::vtkTxkProbeVolumeTexture()
  : VolumeCache(new Cache)
{
  this->SetNumberOfInputPorts(2);
  this->SetOutputArrayName("VolumeTexture");
}

vtkTxkProbeVolumeTexture::~vtkTxkProbeVolumeTexture()
{
  this->SetFootprintArrayName(nullptr);
  this->SetOutputArrayName(nullptr);
}

int vtkTxkProbeVolumeTexture::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // so that a missing volume is our one clear error
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkTxkProbeVolumeTexture::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTxk::RequestPieceAndWholeTexture(inputVector, outputVector);
  return 1;
}

namespace
{
void AddLevelArray(vtkFieldData* fd, const char* name, const txk::VolumePyramid& pyramid,
  std::size_t txk::VolumeLevelStats::*member)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(pyramid.NumberOfLevels());
  for (int k = 0; k < pyramid.NumberOfLevels(); ++k)
  {
    array->SetValue(k, static_cast<vtkIdType>(pyramid.LevelStats(k).*member));
  }
  fd->AddArray(array);
}
} // namespace

int vtkTxkProbeVolumeTexture::RequestDataObject(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTxk::GiveWrongInputAnEmptyOutput(inputVector, outputVector)
    ? 1
    : this->Superclass::RequestDataObject(request, inputVector, outputVector);
}

int vtkTxkProbeVolumeTexture::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataObject* volume = vtkDataObject::GetData(inputVector[1]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkDataSets.");
    return 0;
  }
  // Every early return below has printed one error and leaves an empty output; returning 1 keeps
  // the executive from adding a second message.
  output->Initialize();

  // The volume (kept as a pyramid while unchanged).
  Cache& cache = *this->VolumeCache;
  if (!volume || cache.Volume != volume || cache.VolumeTime != volume->GetMTime() || !cache.Pyramid)
  {
    cache = Cache{};
    std::string error;
    const vtkTxk::KernelVolume kernel = vtkTxk::VolumeFromDataObject(volume, &error);
    if (!kernel.Dense && !kernel.Sparse)
    {
      vtkErrorMacro("Bad volume: " << error << ".");
      return 1;
    }
    cache.Pyramid = kernel.Dense ? std::make_shared<txk::VolumePyramid>(kernel.Dense)
                                 : std::make_shared<txk::VolumePyramid>(kernel.Sparse);
    cache.Volume = volume;
    cache.VolumeTime = volume->GetMTime();
  }
  const txk::VolumePyramid& pyramid = *cache.Pyramid;
  const txk::VolumeTransform transform(pyramid.Geometry());
  if (!transform.Valid())
  {
    vtkErrorMacro("Bad volume: its spacing or direction matrix is singular or not finite.");
    cache = Cache{};
    return 1;
  }

  const std::string mismatch = vtkTxk::DescribeArrayLengthMismatch(input);
  if (!mismatch.empty())
  {
    vtkErrorMacro(<< mismatch << ".");
    return 1;
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  for (vtkIdType id = 0; id < numPoints; ++id)
  {
    double p[3];
    input->GetPoint(id, p);
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
    {
      vtkErrorMacro("Point " << id << " of the input is not finite (" << p[0] << ", " << p[1]
                             << ", " << p[2] << "): there is no position to sample.");
      return 1;
    }
  }

  const bool mip = this->Method == MIP_TRILINEAR;
  vtkDataArray* footprintArray = nullptr;
  if (mip && this->FootprintSource != SAMPLE_SPACING)
  {
    const int wanted = this->FootprintSource == SPACING_ARRAY ? 1 : 9;
    const char* what = wanted == 1 ? "per-point sample spacing" : "per-point footprint Jacobian";
    const char* name = this->FootprintArrayName ? this->FootprintArrayName : "";
    footprintArray = input->GetPointData()->GetArray(name);
    if (!footprintArray)
    {
      vtkErrorMacro("The input has no point array '" << name << "' (" << what << ").");
      return 1;
    }
    if (footprintArray->GetNumberOfComponents() != wanted)
    {
      vtkErrorMacro("The point array '" << name << "' (" << what << ") has "
                                        << footprintArray->GetNumberOfComponents()
                                        << " components; it needs " << wanted << ".");
      return 1;
    }
  }
  if (mip && this->FootprintSource == SAMPLE_SPACING &&
    !(std::isfinite(this->SampleSpacing) && this->SampleSpacing >= 0.0))
  {
    vtkErrorMacro("SampleSpacing is " << this->SampleSpacing
                                      << "; it must be a finite step >= 0 in world units.");
    return 1;
  }

  output->ShallowCopy(input);
  const int channels = pyramid.Channels();
  auto result = vtkSmartPointer<vtkFloatArray>::New();
  result->SetName(this->OutputArrayName ? this->OutputArrayName : "VolumeTexture");
  result->SetNumberOfComponents(channels);
  result->SetNumberOfTuples(numPoints);

  txk::VolumeSampleOptions options;
  options.Method = static_cast<txk::VolumeFilter>(this->Method);
  options.Wrap[0] = static_cast<txk::WrapMode>(this->WrapX);
  options.Wrap[1] = static_cast<txk::WrapMode>(this->WrapY);
  options.Wrap[2] = static_cast<txk::WrapMode>(this->WrapZ);
  for (int c = 0; c < 4; ++c)
  {
    options.Border[c] = static_cast<float>(this->BorderValue[c]);
  }
  options.LodBias = this->LodBias;
  const double globalWidth = mip ? txk::VolumeFootprintWidth(transform, this->SampleSpacing) : 0.0;
  const int source = this->FootprintSource;

  float* out = result->GetPointer(0);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    txk::VolumeMipSampler sampler(pyramid);
    for (vtkIdType id = begin; id < end; ++id)
    {
      double p[3];
      input->GetPoint(id, p);
      double width = globalWidth;
      if (footprintArray && source == SPACING_ARRAY)
      {
        width = txk::VolumeFootprintWidth(transform, footprintArray->GetComponent(id, 0));
      }
      else if (footprintArray)
      {
        double j[9];
        footprintArray->GetTuple(id, j);
        glm::dmat3 jacobian;
        for (int r = 0; r < 3; ++r)
        {
          for (int c = 0; c < 3; ++c)
          {
            jacobian[c][r] = j[3 * r + c];
          }
        }
        width = txk::VolumeFootprintWidth(transform, jacobian);
      }
      sampler.Sample(options, transform.WorldToIndex(glm::dvec3(p[0], p[1], p[2])), width,
        out + static_cast<std::size_t>(id) * channels);
    }
  });
  vtkTxk::ReplaceArray(output->GetPointData(), result);

  vtkFieldData* fd = output->GetFieldData();
  auto levels = vtkSmartPointer<vtkIntArray>::New();
  levels->SetName("TxkPyramidLevels");
  levels->InsertNextValue(pyramid.NumberOfLevels());
  fd->AddArray(levels);
  AddLevelArray(fd, "TxkPyramidBricksBuilt", pyramid, &txk::VolumeLevelStats::BricksBuilt);
  AddLevelArray(fd, "TxkPyramidActiveBricks", pyramid, &txk::VolumeLevelStats::ActiveBricks);
  AddLevelArray(fd, "TxkPyramidTileBricks", pyramid, &txk::VolumeLevelStats::TileBricks);
  AddLevelArray(fd, "TxkPyramidVoxelsBuilt", pyramid, &txk::VolumeLevelStats::VoxelsBuilt);
  AddLevelArray(fd, "TxkPyramidBytes", pyramid, &txk::VolumeLevelStats::Bytes);
  return 1;
}

void vtkTxkProbeVolumeTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "Wrap: " << this->WrapX << " " << this->WrapY << " " << this->WrapZ << "\n";
  os << indent << "BorderValue: " << this->BorderValue[0] << " " << this->BorderValue[1] << " "
     << this->BorderValue[2] << " " << this->BorderValue[3] << "\n";
  os << indent << "FootprintSource: " << this->FootprintSource << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "FootprintArrayName: "
     << (this->FootprintArrayName ? this->FootprintArrayName : "(none)") << "\n";
  os << indent << "LodBias: " << this->LodBias << "\n";
  os << indent << "OutputArrayName: "
     << (this->OutputArrayName ? this->OutputArrayName : "(none)") << "\n";
}
