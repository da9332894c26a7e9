// A 2D texture image: width x height texels of 1..4 float channels, stored row by row.
//
// The values are in the space filtering happens in: linear light for colour images (sRGB-encoded
// 8/16-bit data is decoded on the way in), raw values for data images. Row 0 is the bottom of the
// image (v = 0); texel (i, j) has its centre at uv = ((i + 0.5) / width, (j + 0.5) / height).
// Channel layouts follow OpenGL's: 1 = luminance, 2 = luminance + alpha, 3 = RGB, 4 = RGBA.
#ifndef txk_TextureImage_h
#define txk_TextureImage_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace txk
{

enum class ColorEncoding
{
  Linear, // values are used as they are (scaled to [0, 1] for integer data)
  SRGB,   // colour channels are decoded from sRGB to linear light; alpha stays linear
};

// The exact IEC 61966-2-1 sRGB transfer curves (piecewise: linear toe, 2.4 power segment).
// Negative inputs go through the linear toe; NaN stays NaN.
float SRGBToLinear(float encoded);
float LinearToSRGB(float linear);

class TextureImage
{
public:
  // A zero-filled image. Throws std::invalid_argument unless width, height >= 1 and
  // channels is 1..4 (callers refuse empty textures before getting here).
  TextureImage(int width, int height, int channels);

  // 8-bit and 16-bit data, scaled to [0, 1]; with SRGB the colour channels (all of 1 and 3,
  // the first 1 or 3 of 2 and 4) are decoded to linear light. Pixels are row-major, row 0 first.
  static TextureImage FromUInt8(
    const std::uint8_t* pixels, int width, int height, int channels, ColorEncoding encoding);
  static TextureImage FromUInt16(
    const std::uint16_t* pixels, int width, int height, int channels, ColorEncoding encoding);
  // Float data, copied as given (linear colour or raw data values).
  static TextureImage FromFloat(const float* pixels, int width, int height, int channels);

  int Width() const { return this->W; }
  int Height() const { return this->H; }
  int Channels() const { return this->C; }

  // The Channels() floats of texel (x, y); no bounds checks.
  const float* Texel(int x, int y) const
  {
    return this->Values.data() + (static_cast<std::size_t>(y) * this->W + x) * this->C;
  }
  float* Texel(int x, int y)
  {
    return this->Values.data() + (static_cast<std::size_t>(y) * this->W + x) * this->C;
  }
  // All texels, row-major.
  const float* Data() const { return this->Values.data(); }

  std::size_t MemoryBytes() const { return this->Values.size() * sizeof(float); }

private:
  int W = 0;
  int H = 0;
  int C = 0;
  std::vector<float> Values;
};

} // namespace txk

#endif
