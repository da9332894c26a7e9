#include "vtkTxkCarveVolume.h"

#include "vtkTxkCarvingHelpers.h"
#include "vtkTxkPieceRequests.h"
#include "vtkTxkSolidTexture.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <txk/TextureImage.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkTxkCarveVolume);

namespace
{
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Opacity of a density from a table built once (vtkPiecewiseFunction's lookups are not meant to
// be called from many threads): one exact entry per value for integer data of a modest range,
// otherwise 8192 samples over the range with linear interpolation.
class OpacityTable
{
public:
  void Build(vtkPiecewiseFunction* function, double low, double high, bool integral)
  {
    this->Low = low;
    if (integral && high - low <= 65535.0)
    {
      this->Exact = true;
      this->Values.resize(static_cast<std::size_t>(high - low) + 1);
      for (std::size_t i = 0; i < this->Values.size(); ++i)
      {
        this->Values[i] = function->GetValue(low + static_cast<double>(i));
      }
    }
    else
    {
      this->Exact = false;
      const int size = high > low ? 8192 : 1;
      this->Values.resize(size);
      function->GetTable(low, high > low ? high : low, size, this->Values.data());
      this->Scale = high > low ? (size - 1) / (high - low) : 0.0;
    }
    for (double& v : this->Values)
    {
      v = std::isfinite(v) ? std::min(std::max(v, 0.0), 1.0) : 0.0;
    }
  }

  double operator()(double density) const
  {
    if (this->Exact)
    {
      return this->Values[static_cast<std::size_t>(density - this->Low)];
    }
    const double t = (density - this->Low) * this->Scale;
    const std::size_t i = static_cast<std::size_t>(t);
    if (i + 1 >= this->Values.size())
    {
      return this->Values.back();
    }
    const double f = t - static_cast<double>(i);
    return this->Values[i] + f * (this->Values[i + 1] - this->Values[i]);
  }

  // True when no density of the range gets an opacity that survives rounding to a byte.
  bool IsInvisible() const
  {
    return *std::max_element(this->Values.begin(), this->Values.end()) * 255.0 < 0.5;
  }

private:
  std::vector<double> Values;
  double Low = 0.0;
  double Scale = 0.0;
  bool Exact = false;
};

// Alpha of every voxel of the input extent: opacity(density) x mask x carving coverage, as a byte.
struct AlphaPass
{
  const OpacityTable* Opacity;
  const unsigned char* Mask; // nullptr: none
  vtkImplicitFunction* Carving;
  double RampWidth; // physical length of the coverage ramp; 0 = hard cut
  const int* Extent;
  vtkTxkCarving::IndexToPhysical ToPhysical;
  unsigned char* Alpha;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    vtkSMPTools::For(0, values.size(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType v = begin; v < end; ++v)
      {
        double opacity = (*this->Opacity)(static_cast<double>(values[v]));
        if (opacity > 0.0 && this->Mask && !this->Mask[v])
        {
          opacity = 0.0;
        }
        if (opacity > 0.0 && this->Carving)
        {
          double p[3];
          this->ToPhysical(static_cast<double>(this->Extent[0] + v % nx),
            static_cast<double>(this->Extent[2] + (v / nx) % ny),
            static_cast<double>(this->Extent[4] + v / (nx * ny)), p);
          opacity *= this->Coverage(p);
        }
        this->Alpha[v] = static_cast<unsigned char>(opacity * 255.0 + 0.5);
      }
    });
  }

  double Coverage(double p[3]) const
  {
    if (this->RampWidth <= 0.0)
    {
      return this->Carving->FunctionValue(p) >= 0.0 ? 1.0 : 0.0;
    }
    const double distance = vtkTxkCarving::SignedDistance(this->Carving, p);
    return std::min(std::max(0.5 + distance / this->RampWidth, 0.0), 1.0);
  }
};

// One pass of a 3-wide maximum along one axis of an nx x ny x nz byte grid.
void DilateAlong(int axis, const vtkIdType n[3], const unsigned char* in, unsigned char* out)
{
  const vtkIdType stride = axis == 0 ? 1 : axis == 1 ? n[0] : n[0] * n[1];
  const vtkIdType total = n[0] * n[1] * n[2];
  vtkSMPTools::For(0, total, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      const vtkIdType coordinate = (v / stride) % n[axis];
      unsigned char m = in[v];
      if (coordinate > 0)
      {
        m |= in[v - stride];
      }
      if (coordinate + 1 < n[axis])
      {
        m |= in[v + stride];
      }
      out[v] = m;
    }
  });
}

// 16385-entry table of the sRGB encoding of linear values in [0, 1], as bytes.
const std::vector<unsigned char>& SRGBBytes()
{
  static const std::vector<unsigned char> table = [] {
    std::vector<unsigned char> t(16385);
    for (std::size_t i = 0; i < t.size(); ++i)
    {
      const float encoded = txk::LinearToSRGB(static_cast<float>(i) / 16384.0f);
      t[i] = static_cast<unsigned char>(std::min(std::max(encoded, 0.0f), 1.0f) * 255.0f + 0.5f);
    }
    return t;
  }();
  return table;
}

unsigned char EncodeSRGB(const std::vector<unsigned char>& table, float linear)
{
  const float clamped = std::min(std::max(linear, 0.0f), 1.0f); // NaN -> 0
  return table[static_cast<std::size_t>(clamped * 16384.0f + 0.5f)];
}

bool SameExtent(const int a[6], const int b[6])
{
  return std::equal(a, a + 6, b);
}
} // namespace

vtkTxkCarveVolume::vtkTxkCarveVolume()
{
  this->SetNumberOfInputPorts(2);
}

vtkTxkCarveVolume::~vtkTxkCarveVolume() = default;

void vtkTxkCarveVolume::SetSolidTexture(vtkTxkSolidTexture* texture)
{
  if (this->SolidTexture != texture)
  {
    this->SolidTexture = texture;
    this->Modified();
  }
}
vtkTxkSolidTexture* vtkTxkCarveVolume::GetSolidTexture()
{
  return this->SolidTexture;
}

void vtkTxkCarveVolume::SetOpacityFunction(vtkPiecewiseFunction* function)
{
  if (this->OpacityFunction != function)
  {
    this->OpacityFunction = function;
    this->Modified();
  }
}
vtkPiecewiseFunction* vtkTxkCarveVolume::GetOpacityFunction()
{
  return this->OpacityFunction;
}

void vtkTxkCarveVolume::SetCarvingFunction(vtkImplicitFunction* function)
{
  if (this->CarvingFunction != function)
  {
    this->CarvingFunction = function;
    this->Modified();
  }
}
vtkImplicitFunction* vtkTxkCarveVolume::GetCarvingFunction()
{
  return this->CarvingFunction;
}

vtkMTimeType vtkTxkCarveVolume::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->SolidTexture)
  {
    time = std::max(time, this->SolidTexture->GetMTime());
  }
  if (this->OpacityFunction)
  {
    time = std::max(time, this->OpacityFunction->GetMTime());
  }
  if (this->CarvingFunction)
  {
    time = std::max(time, this->CarvingFunction->GetMTime());
  }
  return time;
}

int vtkTxkCarveVolume::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkTxkCarveVolume::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Whole extent, origin, spacing and direction are the input's (copied by the executive).
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_UNSIGNED_CHAR, 4);
  return 1;
}

int vtkTxkCarveVolume::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int extent[6], whole[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const bool empty = extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4];
  if (!empty)
  {
    // One voxel more on each side: the neighbours decide which invisible voxels need a colour.
    for (int axis = 0; axis < 3; ++axis)
    {
      extent[2 * axis] = std::max(extent[2 * axis] - 1, whole[2 * axis]);
      extent[2 * axis + 1] = std::min(extent[2 * axis + 1] + 1, whole[2 * axis + 1]);
    }
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  // One piece of several (ParaView asks for it by piece number, with the whole extent): the
  // piece's extent grown by that voxel, as one request; the output is the piece's own extent.
  vtkTxk::RequestNeighbourGhostExtent(inInfo, outInfo);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* maskInfo = inputVector[1]->GetInformationObject(0);
    int maskWhole[6];
    maskInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), maskWhole);
    // A mask of another extent is reported in RequestData; ask only for what it has.
    const int* maskExtent = SameExtent(maskWhole, whole) ? extent : maskWhole;
    maskInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), maskExtent, 6);
    vtkTxk::RequestExtentAsWhole(maskInfo, outInfo, maskExtent);
  }
  return 1;
}

int vtkTxkCarveVolume::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const Clock::time_point start = Clock::now();
  this->NumberOfVoxels = this->NumberOfVisibleVoxels = this->NumberOfEvaluatedVoxels = 0;
  this->TextureSeconds = this->TotalSeconds = 0.0;

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* mask = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkImageData::GetData(inputVector[1])
    : nullptr;
  output->Initialize(); // every early return leaves an empty output

  // ---- checks, each reported once ----
  vtkDataArray* density = nullptr;
  vtkTxkCarving::DensityRange range;
  const std::string volumeError = vtkTxkCarving::CheckDensityVolume(input, &density, &range);
  // The opacity table spans the whole volume's densities, the same on every rank: a piece that
  // is all air is transparent, not an error, and pieces get the same opacities.
  vtkTxkCarving::WholeVolumeRange(outInfo, volumeError.empty(), &range);
  if (!volumeError.empty())
  {
    vtkErrorMacro(<< volumeError);
    return 1;
  }
  if (!this->SolidTexture)
  {
    vtkErrorMacro("No SolidTexture is set: there is no material to carve the volume from.");
    return 1;
  }
  const std::string textureError = this->SolidTexture->GetParameterError();
  if (!textureError.empty())
  {
    vtkErrorMacro("The solid texture cannot be used: " << textureError);
    return 1;
  }
  if (!this->OpacityFunction || this->OpacityFunction->GetSize() == 0)
  {
    vtkErrorMacro("No OpacityFunction (with at least one point) is set: every voxel would be "
                  "transparent.");
    return 1;
  }
  int inExtent[6];
  input->GetExtent(inExtent);
  vtkDataArray* maskValues = nullptr;
  if (mask)
  {
    int maskExtent[6];
    mask->GetExtent(maskExtent);
    maskValues = mask->GetPointData()->GetScalars();
    double o1[3], o2[3], s1[3], s2[3];
    input->GetOrigin(o1);
    mask->GetOrigin(o2);
    input->GetSpacing(s1);
    mask->GetSpacing(s2);
    bool sameGeometry = true;
    for (int i = 0; i < 3; ++i)
    {
      const double tolerance = 1e-6 * std::max(std::abs(s1[i]), 1e-300);
      sameGeometry = sameGeometry && std::abs(o1[i] - o2[i]) <= tolerance &&
        std::abs(s1[i] - s2[i]) <= tolerance;
    }
    if (!SameExtent(maskExtent, inExtent) || !sameGeometry)
    {
      vtkErrorMacro("The mask (extent " << maskExtent[0] << " " << maskExtent[1] << " "
        << maskExtent[2] << " " << maskExtent[3] << " " << maskExtent[4] << " " << maskExtent[5]
        << ", origin " << o2[0] << " " << o2[1] << " " << o2[2] << ", spacing " << s2[0] << " "
        << s2[1] << " " << s2[2] << ") does not match the density volume (extent " << inExtent[0]
        << " " << inExtent[1] << " " << inExtent[2] << " " << inExtent[3] << " " << inExtent[4]
        << " " << inExtent[5] << ", origin " << o1[0] << " " << o1[1] << " " << o1[2]
        << ", spacing " << s1[0] << " " << s1[1] << " " << s1[2] << ").");
      return 1;
    }
    if (!maskValues || maskValues->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("The mask needs one scalar component per voxel.");
      return 1;
    }
  }

  OpacityTable opacity;
  const bool integral = density->GetDataType() != VTK_FLOAT && density->GetDataType() != VTK_DOUBLE;
  opacity.Build(this->OpacityFunction, range.Min, range.Max, integral);
  if (opacity.IsInvisible())
  {
    vtkErrorMacro("The opacity function is zero over the whole density range [" << range.Min << ", "
                                                                                << range.Max
                                                                                << "]: nothing would be visible.");
    return 1;
  }

  // ---- geometry of the output: the requested extent, the input's origin, spacing, direction ----
  int outExtent[6], owned[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  const bool piece = vtkTxk::OwnedPieceExtent(inputVector[0]->GetInformationObject(0), outInfo, owned);
  for (int axis = 0; axis < 3; ++axis)
  {
    outExtent[2 * axis] = std::max(outExtent[2 * axis], inExtent[2 * axis]);
    outExtent[2 * axis + 1] = std::min(outExtent[2 * axis + 1], inExtent[2 * axis + 1]);
    if (piece)
    {
      outExtent[2 * axis] = std::max(outExtent[2 * axis], owned[2 * axis]);
      outExtent[2 * axis + 1] = std::min(outExtent[2 * axis + 1], owned[2 * axis + 1]);
    }
  }
  output->SetExtent(outExtent);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(input->GetSpacing());
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  if (outExtent[1] < outExtent[0] || outExtent[3] < outExtent[2] || outExtent[5] < outExtent[4])
  {
    return 1;
  }

  const vtkTxkCarving::IndexToPhysical toPhysical(input);
  double spacing[3];
  input->GetSpacing(spacing);
  const double footprint = std::max({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });

  // ---- pass 1: alpha over the input extent ----
  const vtkIdType inCount = input->GetNumberOfPoints();
  std::vector<unsigned char> maskFlags;
  if (maskValues)
  {
    maskFlags.resize(inCount);
    vtkSMPTools::For(0, inCount, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType v = begin; v < end; ++v)
      {
        maskFlags[v] = maskValues->GetComponent(v, 0) != 0.0 ? 1 : 0;
      }
    });
  }
  if (this->CarvingFunction)
  {
    double p[3];
    toPhysical(inExtent[0], inExtent[2], inExtent[4], p);
    vtkTxkCarving::PrepareForThreads(this->CarvingFunction, p);
  }
  std::vector<unsigned char> alpha(inCount);
  AlphaPass alphaPass{ &opacity, maskValues ? maskFlags.data() : nullptr, this->CarvingFunction,
    this->CarvingEdgeWidth * footprint, inExtent, toPhysical, alpha.data() };
  if (!vtkArrayDispatch::Dispatch::Execute(density, alphaPass))
  {
    alphaPass(density);
  }

  // ---- pass 2: which voxels need a colour (visible ones and their 26 neighbours) ----
  const vtkIdType n[3] = { inExtent[1] - inExtent[0] + 1, inExtent[3] - inExtent[2] + 1,
    inExtent[5] - inExtent[4] + 1 };
  std::vector<unsigned char> needed;
  if (!this->EvaluateEverywhere)
  {
    std::vector<unsigned char> visible(inCount), scratch(inCount);
    vtkSMPTools::For(0, inCount, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType v = begin; v < end; ++v)
      {
        visible[v] = alpha[v] > 0 ? 1 : 0;
      }
    });
    needed.resize(inCount);
    DilateAlong(0, n, visible.data(), scratch.data());
    DilateAlong(1, n, scratch.data(), visible.data());
    DilateAlong(2, n, visible.data(), needed.data());
  }

  // ---- pass 3: colour of the needed voxels of the output extent ----
  const vtkIdType on[3] = { outExtent[1] - outExtent[0] + 1, outExtent[3] - outExtent[2] + 1,
    outExtent[5] - outExtent[4] + 1 };
  const vtkIdType outCount = on[0] * on[1] * on[2];
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(outCount);
  unsigned char* out = rgba->GetPointer(0);
  const std::vector<unsigned char>& srgb = SRGBBytes();
  const vtkTxkSolidTexture* texture = this->SolidTexture;
  const bool everywhere = this->EvaluateEverywhere;
  vtkSMPThreadLocal<vtkIdType> evaluatedCounts(0);
  vtkSMPThreadLocal<vtkIdType> visibleCounts(0);
  const Clock::time_point textureStart = Clock::now();
  vtkSMPTools::For(0, on[1] * on[2], [&](vtkIdType beginRow, vtkIdType endRow) {
    vtkIdType& evaluated = evaluatedCounts.Local();
    vtkIdType& visibleCount = visibleCounts.Local();
    for (vtkIdType row = beginRow; row < endRow; ++row)
    {
      const vtkIdType j = outExtent[2] + row % on[1];
      const vtkIdType k = outExtent[4] + row / on[1];
      const vtkIdType inRow = (j - inExtent[2]) * n[0] + (k - inExtent[4]) * n[0] * n[1];
      unsigned char* o = out + 4 * row * on[0];
      for (vtkIdType x = 0; x < on[0]; ++x, o += 4)
      {
        const vtkIdType i = outExtent[0] + x;
        const vtkIdType v = inRow + (i - inExtent[0]);
        const unsigned char a = alpha[v];
        visibleCount += a > 0 ? 1 : 0;
        if (!everywhere && !needed[v])
        {
          o[0] = o[1] = o[2] = o[3] = 0;
          continue;
        }
        double p[3];
        toPhysical(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k), p);
        float color[4];
        texture->EvaluateRGBA(p, footprint, color);
        ++evaluated;
        o[0] = EncodeSRGB(srgb, color[0]);
        o[1] = EncodeSRGB(srgb, color[1]);
        o[2] = EncodeSRGB(srgb, color[2]);
        const float textureAlpha = std::min(std::max(color[3], 0.0f), 1.0f);
        o[3] = static_cast<unsigned char>(a * textureAlpha + 0.5f);
      }
    }
  });
  this->TextureSeconds = SecondsSince(textureStart);
  for (vtkIdType c : evaluatedCounts)
  {
    this->NumberOfEvaluatedVoxels += c;
  }
  for (vtkIdType c : visibleCounts)
  {
    this->NumberOfVisibleVoxels += c;
  }
  this->NumberOfVoxels = outCount;
  output->GetPointData()->SetScalars(rgba);
  this->TotalSeconds = SecondsSince(start);

  vtkNew<vtkIdTypeArray> counts;
  counts->SetName("CarveVoxelCounts");
  counts->SetNumberOfComponents(3);
  counts->SetComponentName(0, "Total");
  counts->SetComponentName(1, "Visible");
  counts->SetComponentName(2, "Evaluated");
  const vtkIdType countValues[3] = { this->NumberOfVoxels, this->NumberOfVisibleVoxels,
    this->NumberOfEvaluatedVoxels };
  counts->InsertNextTypedTuple(countValues);
  output->GetFieldData()->AddArray(counts);
  vtkNew<vtkDoubleArray> seconds;
  seconds->SetName("CarveSeconds");
  seconds->SetNumberOfComponents(2);
  seconds->SetComponentName(0, "Texture");
  seconds->SetComponentName(1, "Total");
  const double secondValues[2] = { this->TextureSeconds, this->TotalSeconds };
  seconds->InsertNextTypedTuple(secondValues);
  output->GetFieldData()->AddArray(seconds);
  return 1;
}

void vtkTxkCarveVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SolidTexture: " << this->SolidTexture.GetPointer() << "\n";
  os << indent << "OpacityFunction: " << this->OpacityFunction.GetPointer() << "\n";
  os << indent << "CarvingFunction: " << this->CarvingFunction.GetPointer() << "\n";
  os << indent << "CarvingEdgeWidth: " << this->CarvingEdgeWidth << "\n";
  os << indent << "EvaluateEverywhere: " << this->EvaluateEverywhere << "\n";
  os << indent << "NumberOfVoxels: " << this->NumberOfVoxels << "\n";
  os << indent << "NumberOfVisibleVoxels: " << this->NumberOfVisibleVoxels << "\n";
  os << indent << "NumberOfEvaluatedVoxels: " << this->NumberOfEvaluatedVoxels << "\n";
  os << indent << "TextureSeconds: " << this->TextureSeconds << "\n";
  os << indent << "TotalSeconds: " << this->TotalSeconds << "\n";
}
