#include "vtkTxkImageSolidTexture.h"

#include "vtkTxkVolumeConversion.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include "txk/ColorSpline.h"
#include "txk/DenseVolume.h"
#include "txk/TextureImage.h"
#include "txk/VolumeFootprint.h"
#include "txk/VolumeMipSampler.h"
#include "txk/VolumePyramid.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <vector>

vtkStandardNewMacro(vtkTxkImageSolidTexture);

namespace
{
// Everything an evaluation reads, rebuilt as a whole (never changed while evaluating).
struct Snapshot
{
  std::uint64_t Id = 0; // unique per snapshot: keys the per-thread samplers
  std::shared_ptr<const txk::VolumePyramid> Pyramid;
  txk::VolumeTransform Transform;
  txk::VolumeSampleOptions Options;
  int Channels = 0;
  double Range[2] = { 0.0, 0.0 };    // scalar range
  double ColorLo = 0.0, ColorHi = 1.0; // 1 component: values mapped to t = 0, 1
  txk::ColorSpline Spline;
  std::string Error;
};

std::atomic<std::uint64_t> NextSnapshotId{ 1 };

// Per-thread samplers over the last few snapshots this thread evaluated (a sampler holds one
// accessor per level, too costly to build per lookup). Holding the pyramid keeps it alive while
// a slot refers to it.
struct SamplerSlot
{
  std::uint64_t Id = 0;
  std::shared_ptr<const txk::VolumePyramid> Pyramid;
  std::unique_ptr<txk::VolumeMipSampler> Sampler;
};

txk::VolumeMipSampler& ThreadSampler(const Snapshot& s)
{
  thread_local std::array<SamplerSlot, 4> slots;
  thread_local unsigned next = 0;
  for (SamplerSlot& slot : slots)
  {
    if (slot.Id == s.Id)
    {
      return *slot.Sampler;
    }
  }
  SamplerSlot& slot = slots[next++ % slots.size()];
  slot.Sampler.reset();
  slot.Pyramid = s.Pyramid;
  slot.Sampler = std::make_unique<txk::VolumeMipSampler>(*slot.Pyramid);
  slot.Id = s.Id;
  return *slot.Sampler;
}

// 3-4 component colours scaled to [0,1] (integer types) and decoded from sRGB, into a new volume.
std::shared_ptr<const txk::DenseVolume> NormalizeColors(
  const txk::DenseVolume& raw, double scale, bool srgb)
{
  const glm::ivec3 dims = raw.Dims();
  const int c = raw.Channels();
  auto out = std::make_shared<txk::DenseVolume>(dims, c, raw.Geometry());
  for (int k = 0; k < dims.z; ++k)
  {
    for (int j = 0; j < dims.y; ++j)
    {
      for (int i = 0; i < dims.x; ++i)
      {
        const float* in = raw.Voxel(i, j, k);
        float* o = out->MutableVoxel(i, j, k);
        for (int ch = 0; ch < c; ++ch)
        {
          float v = static_cast<float>(in[ch] * scale);
          if (srgb && ch < 3)
          {
            v = txk::SRGBToLinear(v);
          }
          o[ch] = v;
        }
      }
    }
  }
  return out;
}

vtkDataArray* ImageScalars(vtkImageData* image)
{
  vtkPointData* pd = image->GetPointData();
  if (vtkDataArray* s = pd->GetScalars())
  {
    return s;
  }
  vtkDataArray* only = nullptr;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array->GetNumberOfComponents() >= 1 && array->GetNumberOfComponents() <= 4)
    {
      if (only)
      {
        return nullptr;
      }
      only = array;
    }
  }
  return only;
}
}

struct vtkTxkImageSolidTexture::Internals
{
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkAlgorithm> Source;
  std::vector<txk::ColorSpline::ControlPoint> ColorPoints;

  mutable std::mutex Lock; // guards refreshes (GetParameterError is const and may race a reader)
  mutable std::shared_ptr<const Snapshot> Current;
  mutable vtkImageData* BuiltFrom = nullptr;
  mutable vtkMTimeType BuiltImageTime = 0;
  mutable vtkMTimeType BuiltSelfTime = 0;
};

vtkTxkImageSolidTexture::vtkTxkImageSolidTexture()
  : Impl(new Internals)
{
  this->Refresh();
}

vtkTxkImageSolidTexture::~vtkTxkImageSolidTexture() = default;

void vtkTxkImageSolidTexture::SetImage(vtkImageData* image)
{
  if (this->Impl->Image != image)
  {
    this->Impl->Image = image;
    this->Modified();
  }
}

vtkImageData* vtkTxkImageSolidTexture::GetImage()
{
  return this->Impl->Image;
}

void vtkTxkImageSolidTexture::SetImageSource(vtkAlgorithm* source)
{
  if (this->Impl->Source != source)
  {
    this->Impl->Source = source;
    this->Modified();
  }
}

vtkAlgorithm* vtkTxkImageSolidTexture::GetImageSource()
{
  return this->Impl->Source;
}

void vtkTxkImageSolidTexture::AddColorPoint(double t, double r, double g, double b, double a)
{
  txk::ColorSpline::ControlPoint p;
  p.T = t;
  p.Color = glm::dvec4(r, g, b, a);
  this->Impl->ColorPoints.push_back(p);
  this->Modified();
}

void vtkTxkImageSolidTexture::RemoveAllColorPoints()
{
  if (!this->Impl->ColorPoints.empty())
  {
    this->Impl->ColorPoints.clear();
    this->Modified();
  }
}

int vtkTxkImageSolidTexture::GetNumberOfColorPoints() const
{
  return static_cast<int>(this->Impl->ColorPoints.size());
}

vtkMTimeType vtkTxkImageSolidTexture::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Impl->Image)
  {
    t = std::max(t, this->Impl->Image->GetMTime());
  }
  if (this->Impl->Source)
  {
    t = std::max(t, this->Impl->Source->GetMTime());
  }
  return t;
}

void vtkTxkImageSolidTexture::ParametersChanged()
{
  if (this->Impl)
  {
    this->Refresh();
  }
}

bool vtkTxkImageSolidTexture::NeedsRefresh() const
{
  const Internals& impl = *this->Impl;
  vtkImageData* image = impl.Image;
  if (!image && impl.Source && impl.Source->GetNumberOfOutputPorts() > 0)
  {
    impl.Source->Update(); // cheap when up to date
    image = vtkImageData::SafeDownCast(impl.Source->GetOutputDataObject(0));
  }
  return !impl.Current || impl.BuiltFrom != image ||
    (image && impl.BuiltImageTime != image->GetMTime()) ||
    impl.BuiltSelfTime != const_cast<vtkTxkImageSolidTexture*>(this)->vtkObject::GetMTime();
}

void vtkTxkImageSolidTexture::Refresh() const
{
  Internals& impl = *this->Impl;
  std::lock_guard<std::mutex> guard(impl.Lock);
  vtkImageData* image = impl.Image;
  if (!image && impl.Source)
  {
    if (impl.Source->GetNumberOfOutputPorts() > 0)
    {
      impl.Source->Update();
      image = vtkImageData::SafeDownCast(impl.Source->GetOutputDataObject(0));
    }
  }
  auto s = std::make_shared<Snapshot>();
  s->Id = NextSnapshotId++;
  impl.BuiltFrom = image;
  impl.BuiltImageTime = image ? image->GetMTime() : 0;
  impl.BuiltSelfTime = const_cast<vtkTxkImageSolidTexture*>(this)->vtkObject::GetMTime();

  auto fail = [&](const std::string& why) {
    s->Error = "Bad image texture: " + why + ".";
    impl.Current = s;
  };
  if (!image)
  {
    fail(impl.Source ? "the image source did not produce a vtkImageData" : "no image was set");
    return;
  }
  vtkDataArray* scalars = ImageScalars(image);
  if (scalars && (scalars->GetNumberOfComponents() == 2 || scalars->GetNumberOfComponents() > 4))
  {
    fail("the image has " + std::to_string(scalars->GetNumberOfComponents()) +
      " components; 1 (scalar), 3 (RGB) or 4 (RGBA) are supported");
    return;
  }
  std::string error;
  vtkTxk::KernelVolume kernel = vtkTxk::VolumeFromImage(image, &error);
  if (!kernel.Dense)
  {
    fail(error.empty() ? std::string("the image has no usable point scalars") : error);
    return;
  }
  std::shared_ptr<const txk::DenseVolume> volume = kernel.Dense;
  const int c = volume->Channels();
  if (c == 2)
  {
    fail("the image has 2 components; 1 (scalar), 3 (RGB) or 4 (RGBA) are supported");
    return;
  }
  const txk::VolumeTransform transform(volume->Geometry());
  if (!transform.Valid())
  {
    fail("its spacing or direction matrix is singular or not finite");
    return;
  }
  const std::string splineError =
    impl.ColorPoints.empty() ? std::string() : txk::ColorSpline(impl.ColorPoints).Validate();
  if (!splineError.empty())
  {
    fail("the colour points are unusable: " + splineError);
    return;
  }

  if (c == 1)
  {
    const float* v = volume->Data();
    const auto minmax = std::minmax_element(v, v + volume->NumberOfValues());
    s->Range[0] = *minmax.first;
    s->Range[1] = *minmax.second;
    const bool ownRange = this->ValueRange[0] < this->ValueRange[1];
    s->ColorLo = ownRange ? this->ValueRange[0] : s->Range[0];
    s->ColorHi = ownRange ? this->ValueRange[1] : s->Range[1];
    s->Spline = txk::ColorSpline(impl.ColorPoints);
  }
  else
  {
    const int type = scalars ? scalars->GetDataType() : VTK_FLOAT;
    const double scale =
      type == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : (type == VTK_UNSIGNED_SHORT ? 1.0 / 65535.0 : 1.0);
    const bool srgb = this->ColorEncoding == SRGB ||
      (this->ColorEncoding == AUTOMATIC && type == VTK_UNSIGNED_CHAR);
    if (scale != 1.0 || srgb)
    {
      volume = NormalizeColors(*volume, scale, srgb);
    }
    s->Range[0] = 0.0;
    s->Range[1] = 1.0;
  }
  s->Channels = c;
  s->Transform = transform;
  s->Pyramid = std::make_shared<txk::VolumePyramid>(volume);
  s->Options.Method = static_cast<txk::VolumeFilter>(this->Filter);
  s->Options.Wrap[0] = static_cast<txk::WrapMode>(this->WrapX);
  s->Options.Wrap[1] = static_cast<txk::WrapMode>(this->WrapY);
  s->Options.Wrap[2] = static_cast<txk::WrapMode>(this->WrapZ);
  s->Options.LodBias = std::isfinite(this->LodBias) ? this->LodBias : 0.0;
  impl.Current = s;
}

std::string vtkTxkImageSolidTexture::GetParameterError() const
{
  std::string error = this->Superclass::GetParameterError();
  if (this->NeedsRefresh())
  {
    this->Refresh();
  }
  std::shared_ptr<const Snapshot> s;
  {
    std::lock_guard<std::mutex> guard(this->Impl->Lock);
    s = this->Impl->Current;
  }
  if (error.empty() && s)
  {
    error = s->Error;
  }
  return error;
}

void vtkTxkImageSolidTexture::GetScalarRange(double range[2]) const
{
  const Snapshot* s = this->Impl->Current.get();
  range[0] = s && s->Error.empty() ? s->Range[0] : 0.0;
  range[1] = s && s->Error.empty() ? s->Range[1] : 0.0;
}

int vtkTxkImageSolidTexture::GetNumberOfChannels() const
{
  const Snapshot* s = this->Impl->Current.get();
  return s && s->Error.empty() ? s->Channels : 0;
}

std::size_t vtkTxkImageSolidTexture::GetPyramidBuiltBytes() const
{
  const Snapshot* s = this->Impl->Current.get();
  return s && s->Pyramid ? s->Pyramid->BuiltBytes() : 0;
}

void vtkTxkImageSolidTexture::Sample(const double point[3], double footprint, float values[4]) const
{
  values[0] = values[1] = values[2] = values[3] = 0.0f;
  const Snapshot* s = this->Impl->Current.get();
  if (!s || !s->Pyramid)
  {
    return;
  }
  const glm::dvec3 index = s->Transform.WorldToIndex(glm::dvec3(point[0], point[1], point[2]));
  const double width =
    footprint > 0.0 ? txk::VolumeFootprintWidth(s->Transform, footprint) : 0.0;
  ThreadSampler(*s).Sample(s->Options, index, width, values);
  for (int c = 0; c < 4; ++c)
  {
    if (!std::isfinite(values[c]))
    {
      values[c] = 0.0f;
    }
  }
}

void vtkTxkImageSolidTexture::EvaluateTextureRGBA(
  const double point[3], double footprint, float rgba[4]) const
{
  float v[4];
  this->Sample(point, footprint, v);
  const Snapshot* s = this->Impl->Current.get();
  const int c = s ? s->Channels : 0;
  if (c == 1)
  {
    const double span = s->ColorHi - s->ColorLo;
    double t = span > 0.0 ? (v[0] - s->ColorLo) / span : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    if (s->Spline.Empty())
    {
      rgba[0] = rgba[1] = rgba[2] = static_cast<float>(t);
      rgba[3] = 1.0f;
    }
    else
    {
      const glm::dvec4 color = s->Spline.Evaluate(t);
      for (int k = 0; k < 4; ++k)
      {
        rgba[k] = static_cast<float>(color[k]);
      }
    }
    if (s->Options.Method != txk::VolumeFilter::Nearest)
    {
      // Border wrap outside the image: transparent, like the colour images.
      const glm::dvec3 index = s->Transform.WorldToIndex(glm::dvec3(point[0], point[1], point[2]));
      const glm::ivec3 dims = s->Pyramid->LevelDims(0);
      for (int a = 0; a < 3; ++a)
      {
        if (s->Options.Wrap[a] == txk::WrapMode::Border && (index[a] < -0.5 || index[a] > dims[a] - 0.5))
        {
          rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
        }
      }
    }
    return;
  }
  if (c >= 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgba[k] = std::min(1.0f, std::max(0.0f, v[k]));
    }
    rgba[3] = c == 4 ? std::min(1.0f, std::max(0.0f, v[3])) : 1.0f;
    return;
  }
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
}

double vtkTxkImageSolidTexture::EvaluateTextureScalar(const double point[3], double footprint) const
{
  float v[4];
  this->Sample(point, footprint, v);
  const Snapshot* s = this->Impl->Current.get();
  const int c = s ? s->Channels : 0;
  if (c == 1)
  {
    return v[0];
  }
  if (c >= 3)
  {
    return 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
  }
  return 0.0;
}

void vtkTxkImageSolidTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Image: " << this->Impl->Image.Get() << "\n";
  os << indent << "ImageSource: " << this->Impl->Source.Get() << "\n";
  os << indent << "Wrap: " << this->WrapX << " " << this->WrapY << " " << this->WrapZ << "\n";
  os << indent << "Filter: " << this->Filter << "\n";
  os << indent << "LodBias: " << this->LodBias << "\n";
  os << indent << "ColorEncoding: " << this->ColorEncoding << "\n";
  os << indent << "ValueRange: " << this->ValueRange[0] << " " << this->ValueRange[1] << "\n";
  os << indent << "ColorPoints: " << this->Impl->ColorPoints.size() << "\n";
}
