// Kernel tests' textures given as a function of the texel centres' (u, v).
#ifndef txk_TextureFromFunction_h
#define txk_TextureFromFunction_h

#include "txk/MipPyramid.h"
#include "txk/TextureImage.h"

#include <functional>
#include <utility>

namespace txktest
{
// A width x height texture of `channels` channels whose texel (i, j) is f at its centre.
inline txk::MipPyramid MakeTexture(int width, int height, int channels,
  const std::function<void(double u, double v, float* out)>& f)
{
  txk::TextureImage image(width, height, channels);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      f((i + 0.5) / width, (j + 0.5) / height, image.Texel(i, j));
    }
  }
  return txk::MipPyramid(std::move(image));
}
} // namespace txktest

#endif
