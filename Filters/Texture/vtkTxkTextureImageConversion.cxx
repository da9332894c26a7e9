#include "vtkTxkTextureImageConversion.h"

#include "vtkTxkArrayChecks.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vtkTxk
{

bool IsSRGBEncoded(vtkImageData* image, TextureColorSpace space)
{
  switch (space)
  {
    case TextureColorSpace::SRGB:
      return true;
    case TextureColorSpace::Linear:
    case TextureColorSpace::Data:
      return false;
    case TextureColorSpace::Automatic:
      break;
  }
  vtkDataArray* flag = image->GetFieldData() ? image->GetFieldData()->GetArray("IsSRGB") : nullptr;
  if (flag && flag->GetNumberOfTuples() > 0)
  {
    return flag->GetComponent(0, 0) != 0.0;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  return scalars && scalars->GetDataType() == VTK_UNSIGNED_CHAR;
}

std::optional<txk::TextureImage> ToTextureImage(
  vtkImageData* image, TextureColorSpace space, std::string* error)
{
  if (!image)
  {
    *error = "there is no texture image";
    return std::nullopt;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    *error = "the texture image has no point scalars";
    return std::nullopt;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (image->GetNumberOfPoints() == 0 || dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
  {
    *error = "the texture image has no texels";
    return std::nullopt;
  }
  // Width and height: x and y for an image in the xy plane, even one a texel wide (1 x N is a
  // column, varying along v); x and z, or y and z, for one in the xz or yz plane. The point order
  // is then row-major.
  int size[2] = { dims[0], dims[1] };
  if (dims[2] > 1)
  {
    if (dims[0] > 1 && dims[1] > 1)
    {
      *error = "the texture image is 3D (" + std::to_string(dims[0]) + " x " +
        std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + "); a 2D image is needed";
      return std::nullopt;
    }
    size[0] = dims[1] > 1 ? dims[1] : dims[0];
    size[1] = dims[2];
  }
  const int channels = scalars->GetNumberOfComponents();
  if (channels < 1 || channels > 4)
  {
    *error = "the texture image has " + std::to_string(channels) + " components; 1 to 4 are supported";
    return std::nullopt;
  }
  if (scalars->GetNumberOfTuples() != static_cast<vtkIdType>(size[0]) * size[1])
  {
    *error = "the texture image's scalars have " + std::to_string(scalars->GetNumberOfTuples()) +
      " tuples for " + std::to_string(size[0]) + " x " + std::to_string(size[1]) + " texels";
    return std::nullopt;
  }
  const vtkIdType bad = FindFirstNonFiniteTuple(scalars);
  if (bad >= 0)
  {
    *error = "texel " + std::to_string(bad % size[0]) + ", " + std::to_string(bad / size[0]) +
      " of the texture image is not finite";
    return std::nullopt;
  }

  const bool srgb = IsSRGBEncoded(image, space);
  const auto encoding = srgb ? txk::ColorEncoding::SRGB : txk::ColorEncoding::Linear;
  if (auto* bytes = vtkUnsignedCharArray::SafeDownCast(scalars))
  {
    return txk::TextureImage::FromUInt8(bytes->GetPointer(0), size[0], size[1], channels, encoding);
  }
  if (auto* shorts = vtkUnsignedShortArray::SafeDownCast(scalars))
  {
    return txk::TextureImage::FromUInt16(shorts->GetPointer(0), size[0], size[1], channels, encoding);
  }
  // Every other type: the values as they are, decoded here when they are sRGB-encoded colour.
  std::vector<float> values(static_cast<std::size_t>(scalars->GetNumberOfValues()));
  for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < channels; ++c)
    {
      float v = static_cast<float>(scalars->GetComponent(t, c));
      if (srgb && IsColorChannel(c, channels))
      {
        v = txk::SRGBToLinear(v);
      }
      values[static_cast<std::size_t>(t) * channels + c] = v;
    }
  }
  return txk::TextureImage::FromFloat(values.data(), size[0], size[1], channels);
}

std::uint8_t EncodeByte(float value, bool srgb)
{
  float v = std::isnan(value) ? 0.0f : std::min(1.0f, std::max(0.0f, value));
  if (srgb)
  {
    v = txk::LinearToSRGB(v);
  }
  return static_cast<std::uint8_t>(std::lround(std::min(1.0f, std::max(0.0f, v)) * 255.0f));
}

vtkSmartPointer<vtkImageData> ToImageData(const txk::TextureImage& texture, OutputEncoding encoding)
{
  const int w = texture.Width(), h = texture.Height(), channels = texture.Channels();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  vtkSmartPointer<vtkDataArray> scalars;
  if (encoding == OutputEncoding::SRGB8)
  {
    auto bytes = vtkSmartPointer<vtkUnsignedCharArray>::New();
    bytes->SetNumberOfComponents(channels);
    bytes->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const float* texel = texture.Texel(x, y);
        for (int c = 0; c < channels; ++c)
        {
          bytes->SetTypedComponent(static_cast<vtkIdType>(y) * w + x, c,
            EncodeByte(texel[c], IsColorChannel(c, channels)));
        }
      }
    }
    scalars = bytes;
  }
  else
  {
    auto floats = vtkSmartPointer<vtkFloatArray>::New();
    floats->SetNumberOfComponents(channels);
    floats->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const float* texel = texture.Texel(x, y);
        for (int c = 0; c < channels; ++c)
        {
          floats->SetTypedComponent(static_cast<vtkIdType>(y) * w + x, c, texel[c]);
        }
      }
    }
    scalars = floats;
  }
  scalars->SetName("TextureImage");
  image->GetPointData()->SetScalars(scalars);
  return image;
}

}
