#include "txk/TextureImage.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace txk
{

float SRGBToLinear(float encoded)
{
  const double c = encoded;
  if (!(c > 0.04045))
  {
    return static_cast<float>(c / 12.92); // also NaN -> NaN
  }
  return static_cast<float>(std::pow((c + 0.055) / 1.055, 2.4));
}

float LinearToSRGB(float linear)
{
  const double c = linear;
  if (!(c > 0.0031308))
  {
    return static_cast<float>(c * 12.92);
  }
  return static_cast<float>(1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

TextureImage::TextureImage(int width, int height, int channels)
{
  if (width < 1 || height < 1 || channels < 1 || channels > 4)
  {
    throw std::invalid_argument("TextureImage needs width, height >= 1 and 1..4 channels");
  }
  const std::size_t count =
    static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels;
  if (count / static_cast<std::size_t>(width) / static_cast<std::size_t>(height) !=
    static_cast<std::size_t>(channels))
  {
    throw std::invalid_argument("TextureImage size overflows");
  }
  this->W = width;
  this->H = height;
  this->C = channels;
  this->Values.assign(count, 0.0f);
}

namespace
{
// Whether channel ch of a c-channel texel is colour (decoded for sRGB) or alpha (kept linear).
bool IsColorChannel(int ch, int channels)
{
  return !(channels == 2 || channels == 4) || ch < channels - 1;
}

template <typename T>
TextureImage FromInteger(
  const T* pixels, int width, int height, int channels, ColorEncoding encoding)
{
  TextureImage image(width, height, channels);
  if (!pixels)
  {
    throw std::invalid_argument("TextureImage: null pixel data");
  }
  constexpr int levels = std::numeric_limits<T>::max() + 1;
  // One table per call: exact values, and no transfer-curve evaluation per texel.
  std::vector<float> linear(levels), decoded(levels);
  for (int i = 0; i < levels; ++i)
  {
    linear[i] = static_cast<float>(static_cast<double>(i) / (levels - 1));
    decoded[i] = encoding == ColorEncoding::SRGB ? SRGBToLinear(linear[i]) : linear[i];
  }
  const std::size_t count = static_cast<std::size_t>(width) * height;
  float* out = image.Texel(0, 0);
  for (std::size_t t = 0; t < count; ++t)
  {
    for (int ch = 0; ch < channels; ++ch)
    {
      const T value = pixels[t * channels + ch];
      out[t * channels + ch] = IsColorChannel(ch, channels) ? decoded[value] : linear[value];
    }
  }
  return image;
}
} // namespace

TextureImage TextureImage::FromUInt8(
  const std::uint8_t* pixels, int width, int height, int channels, ColorEncoding encoding)
{
  return FromInteger(pixels, width, height, channels, encoding);
}

TextureImage TextureImage::FromUInt16(
  const std::uint16_t* pixels, int width, int height, int channels, ColorEncoding encoding)
{
  return FromInteger(pixels, width, height, channels, encoding);
}

TextureImage TextureImage::FromFloat(const float* pixels, int width, int height, int channels)
{
  TextureImage image(width, height, channels);
  if (!pixels)
  {
    throw std::invalid_argument("TextureImage: null pixel data");
  }
  image.Values.assign(pixels, pixels + image.Values.size());
  return image;
}

} // namespace txk
