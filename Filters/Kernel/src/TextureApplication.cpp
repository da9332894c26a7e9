#include "txk/TextureApplication.h"

#include <algorithm>

namespace txk
{

void ApplyTexture(ApplicationMode mode, const float* surface, const float* texel, int channels,
  const float* blendColor, float* out)
{
  channels = std::clamp(channels, 1, 4);
  // Texture colour (luminance spread to RGB) and whether the texture has alpha.
  const bool luminance = channels <= 2;
  const bool hasAlpha = channels == 2 || channels == 4;
  const float ct[3] = { texel[0], luminance ? texel[0] : texel[1],
    luminance ? texel[0] : texel[2] };
  const float at = hasAlpha ? texel[channels - 1] : 1.0f;
  const float cf[3] = { surface[0], surface[1], surface[2] };
  const float af = surface[3];
  float c[3];
  float a = af;
  switch (mode)
  {
    case ApplicationMode::Decal:
      // RGB: C = Ct; RGBA: C = Cf(1-At) + Ct·At (At = 1 without alpha gives the RGB rule).
      for (int i = 0; i < 3; ++i)
      {
        c[i] = cf[i] * (1.0f - at) + ct[i] * at;
      }
      a = af;
      break;
    case ApplicationMode::Modulate:
      for (int i = 0; i < 3; ++i)
      {
        c[i] = cf[i] * ct[i];
      }
      a = af * at;
      break;
    case ApplicationMode::Blend:
    {
      const float cc[3] = { blendColor ? blendColor[0] : 0.0f, blendColor ? blendColor[1] : 0.0f,
        blendColor ? blendColor[2] : 0.0f };
      for (int i = 0; i < 3; ++i)
      {
        c[i] = cf[i] * (1.0f - ct[i]) + cc[i] * ct[i];
      }
      a = af * at;
      break;
    }
    case ApplicationMode::Add:
      for (int i = 0; i < 3; ++i)
      {
        c[i] = std::clamp(cf[i] + ct[i], 0.0f, 1.0f);
      }
      a = af * at;
      break;
    default:
      std::copy(cf, cf + 3, c);
      break;
  }
  out[0] = c[0];
  out[1] = c[1];
  out[2] = c[2];
  out[3] = a;
}

} // namespace txk
