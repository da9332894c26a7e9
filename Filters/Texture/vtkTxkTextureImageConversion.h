// Conversions between vtkImageData and the kernel's txk::TextureImage (private to Texkit::FiltersTexture).
#ifndef vtkTxkTextureImageConversion_h
#define vtkTxkTextureImageConversion_h

#include "vtkSmartPointer.h"

#include "txk/TextureImage.h"

#include <cstdint>
#include <optional>
#include <string>

class vtkImageData;

namespace vtkTxk
{
/// How the texels of an image are to be read. Values match the TextureColorSpace properties of the
/// Texkit filters.
enum class TextureColorSpace
{
  Automatic = 0, // the "IsSRGB" field-data flag of vtkTxkImageReader; without one, 8-bit is sRGB
  SRGB = 1,      // sRGB-encoded colour: decoded to linear light before filtering
  Linear = 2,    // linear colour: filtered as given
  Data = 3       // not a colour (height, normal, mask ...): never linearised, never sRGB-encoded
};

/// True when the colour space chosen for this image means its values are sRGB-encoded.
bool IsSRGBEncoded(vtkImageData* image, TextureColorSpace space);

/// The texture held by the image's point scalars: any scalar type, 1 to 4 components, a 2D extent
/// (z of size 1: x and y are width and height, so a 1 x N image is a column; else x or y of size
/// 1: the other one and z are), the first one varying fastest.
/// unsigned char and unsigned short are normalised to [0, 1]; every other type is used as given.
/// sRGB-encoded colour channels (alpha excluded) are decoded to linear light. Returns nothing and
/// a sentence in *error for an image that cannot be a texture (no scalars, no texels, a 3D extent,
/// more than 4 components, a NaN or infinite texel).
std::optional<txk::TextureImage> ToTextureImage(
  vtkImageData* image, TextureColorSpace space, std::string* error);

/// How values are stored when they leave the kernel.
enum class OutputEncoding
{
  LinearFloat = 0, // float, linear (or raw data) values
  SRGB8 = 1        // unsigned char for display: colour channels sRGB-encoded, alpha and data quantised
};

/// A value in [0, 1] (clamped) as a byte: sRGB-encoded when srgb is true, else quantised linearly.
std::uint8_t EncodeByte(float value, bool srgb);

/// The texture as a vtkImageData (width x height x 1, point scalars named "TextureImage"): float
/// values as they are, or bytes with the colour channels sRGB-encoded (SRGB8; alpha stays linear).
vtkSmartPointer<vtkImageData> ToImageData(const txk::TextureImage& texture, OutputEncoding encoding);

/// True for the channels that carry colour (not alpha) in a texture of that many channels.
inline bool IsColorChannel(int channel, int channels)
{
  return !((channels == 2 || channels == 4) && channel == channels - 1);
}
}

#endif
