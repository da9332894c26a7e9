#include "vtkTxkSolidTextureSource.h"

#include "vtkTxkSolidTexture.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "txk/TextureImage.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkTxkSolidTextureSource);
vtkCxxSetObjectMacro(vtkTxkSolidTextureSource, Texture, vtkTxkSolidTexture);

vtkTxkSolidTextureSource::vtkTxkSolidTextureSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetOutputArrayName("SolidTexture");
}

vtkTxkSolidTextureSource::~vtkTxkSolidTextureSource()
{
  this->SetTexture(nullptr);
  this->SetOutputArrayName(nullptr);
}

vtkMTimeType vtkTxkSolidTextureSource::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Texture)
  {
    time = std::max(time, this->Texture->GetMTime());
  }
  return time;
}

std::string vtkTxkSolidTextureSource::CheckParameters() const
{
  std::ostringstream error;
  const int* e = this->WholeExtent;
  if (!this->Texture)
  {
    error << "No Texture is set.";
  }
  else if (e[1] < e[0] || e[3] < e[2] || e[5] < e[4])
  {
    error << "The WholeExtent " << e[0] << ' ' << e[1] << ' ' << e[2] << ' ' << e[3] << ' ' << e[4]
          << ' ' << e[5] << " is empty (a maximum below its minimum).";
  }
  else if (!(this->Spacing[0] > 0.0 && this->Spacing[1] > 0.0 && this->Spacing[2] > 0.0) ||
    !std::isfinite(this->Spacing[0]) || !std::isfinite(this->Spacing[1]) ||
    !std::isfinite(this->Spacing[2]))
  {
    error << "The Spacing " << this->Spacing[0] << ' ' << this->Spacing[1] << ' '
          << this->Spacing[2] << " must be finite and > 0 on every axis.";
  }
  else if (!std::isfinite(this->Origin[0]) || !std::isfinite(this->Origin[1]) ||
    !std::isfinite(this->Origin[2]))
  {
    error << "The Origin is not finite.";
  }
  else
  {
    const std::string textureError = this->Texture->GetParameterError();
    if (!textureError.empty())
    {
      error << "Invalid texture (" << this->Texture->GetClassName() << "): " << textureError;
    }
  }
  return error.str();
}

int vtkTxkSolidTextureSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // Checked here (the pipeline may skip RequestData for an empty extent) and reported once in
  // the data pass.
  this->InformationError = this->CheckParameters();
  static const int empty[6] = { 0, -1, 0, -1, 0, -1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(),
    this->InformationError.empty() ? this->WholeExtent : empty, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  // Any sub-extent: a distributed run's pieces become extents, each rank evaluating its own.
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  if (this->OutputMode == RGBA_SRGB_UCHAR)
  {
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 4);
  }
  else
  {
    vtkDataObject::SetPointDataActiveScalarInfo(
      outInfo, VTK_FLOAT, this->OutputMode == SCALAR_FLOAT ? 1 : 4);
  }
  if (!this->InformationError.empty())
  {
    vtkErrorMacro(<< this->InformationError);
  }
  return 1;
}

void vtkTxkSolidTextureSource::ExecuteDataWithInformation(vtkDataObject* outputObject, vtkInformation* outInfo)
{
  vtkImageData* output = vtkImageData::SafeDownCast(outputObject);
  this->NumberOfEvaluatedSamples = 0;
  output->Initialize();
  if (!this->InformationError.empty())
  {
    return; // reported by RequestInformation
  }
  // The parameters may have changed without a new information pass only through the texture,
  // whose MTime is ours, so the check above is current.
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    return; // nothing requested
  }
  output->SetExtent(extent);
  output->SetOrigin(this->Origin);
  output->SetSpacing(this->Spacing);
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1,
                  nz = extent[5] - extent[4] + 1;
  const vtkIdType count = nx * ny * nz;

  // Footprint: the largest spacing along an axis that has more than one sample in the WHOLE
  // extent (a slice of a volume is filtered like the volume).
  double footprint = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (this->WholeExtent[2 * axis + 1] > this->WholeExtent[2 * axis])
    {
      footprint = std::max(footprint, this->Spacing[axis]);
    }
  }
  if (footprint == 0.0)
  {
    footprint = std::max({ this->Spacing[0], this->Spacing[1], this->Spacing[2] });
  }

  vtkSmartPointer<vtkDataArray> array;
  const int components = this->OutputMode == SCALAR_FLOAT ? 1 : 4;
  if (this->OutputMode == RGBA_SRGB_UCHAR)
  {
    array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  else
  {
    array = vtkSmartPointer<vtkFloatArray>::New();
  }
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(count);
  array->SetName(this->OutputArrayName ? this->OutputArrayName : "SolidTexture");
  void* raw = array->GetVoidPointer(0);
  const vtkTxkSolidTexture* texture = this->Texture;
  const int mode = this->OutputMode;
  const double* origin = this->Origin;
  const double* spacing = this->Spacing;
  // One row (fixed j, k) per task index, so the work splits evenly across threads.
  vtkSMPTools::For(0, ny * nz, [&](vtkIdType begin, vtkIdType end) {
    double p[3];
    float rgba[4];
    for (vtkIdType row = begin; row < end; ++row)
    {
      const vtkIdType j = row % ny, k = row / ny;
      p[1] = origin[1] + spacing[1] * (extent[2] + j);
      p[2] = origin[2] + spacing[2] * (extent[4] + k);
      vtkIdType id = row * nx;
      for (vtkIdType i = 0; i < nx; ++i, ++id)
      {
        p[0] = origin[0] + spacing[0] * (extent[0] + i);
        if (mode == SCALAR_FLOAT)
        {
          static_cast<float*>(raw)[id] = static_cast<float>(texture->EvaluateScalar(p, footprint));
          continue;
        }
        texture->EvaluateRGBA(p, footprint, rgba);
        if (mode == RGBA_LINEAR_FLOAT)
        {
          std::copy(rgba, rgba + 4, static_cast<float*>(raw) + 4 * id);
        }
        else
        {
          unsigned char* out = static_cast<unsigned char*>(raw) + 4 * id;
          for (int c = 0; c < 3; ++c)
          {
            out[c] = static_cast<unsigned char>(
              std::lround(255.0f * std::clamp(txk::LinearToSRGB(rgba[c]), 0.0f, 1.0f)));
          }
          out[3] = static_cast<unsigned char>(std::lround(255.0f * std::clamp(rgba[3], 0.0f, 1.0f)));
        }
      }
    }
  });
  output->GetPointData()->SetScalars(array);
  this->NumberOfEvaluatedSamples = count;
}

void vtkTxkSolidTextureSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Texture: " << (this->Texture ? this->Texture->GetClassName() : "(none)") << '\n';
  os << indent << "WholeExtent:";
  for (int v : this->WholeExtent)
  {
    os << ' ' << v;
  }
  os << '\n' << indent << "Origin: " << this->Origin[0] << ' ' << this->Origin[1] << ' ' << this->Origin[2] << '\n';
  os << indent << "Spacing: " << this->Spacing[0] << ' ' << this->Spacing[1] << ' ' << this->Spacing[2] << '\n';
  os << indent << "OutputMode: " << this->OutputMode << '\n';
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "") << '\n';
  os << indent << "NumberOfEvaluatedSamples: " << this->NumberOfEvaluatedSamples << '\n';
}
