// How a filtered texel combines with the surface colour: OpenGL's fixed-function texture
// environment (glTexEnv) equations, in float and without the [0, 1] clamping of fixed point
// except where noted.
//
// Notation: Cf, Af surface colour and alpha (RGBA in), Ct, At texture colour and alpha,
// Lt luminance (1- and 2-channel textures), Cc the blend colour (RGB). Per texture layout:
//
//  mode      L (1)               LA (2)              RGB (3)             RGBA (4)
//  Decal     C = Lt, A = Af      C = Cf(1-At)+Lt·At  C = Ct, A = Af      C = Cf(1-At)+Ct·At
//                                A = Af                                  A = Af
//  Modulate  C = Cf·Lt, A = Af   C = Cf·Lt,          C = Cf·Ct, A = Af   C = Cf·Ct, A = Af·At
//                                A = Af·At
//  Blend     C = Cf(1-Lt)+Cc·Lt  as L, A = Af·At     C = Cf(1-Ct)+Cc·Ct  as RGB, A = Af·At
//            A = Af                                  A = Af
//  Add       C = Cf+Lt, A = Af   C = Cf+Lt,          C = Cf+Ct, A = Af   C = Cf+Ct, A = Af·At
//                                A = Af·At
//
// Decal is undefined in OpenGL for L and LA; here a luminance texture is treated as the grey
// RGB(A) texture (Lt, Lt, Lt[, At]). Add clamps the colour to [0, 1] as OpenGL does (the sum of
// two colours would otherwise leave the displayable range); the other modes need no clamping for
// inputs in [0, 1].
#ifndef txk_TextureApplication_h
#define txk_TextureApplication_h

namespace txk
{

enum class ApplicationMode
{
  Decal,
  Modulate,
  Blend,
  Add,
};

// surface: RGBA; texel: channels (1..4) floats; blendColor: RGB (only read by Blend; may be null
// otherwise); out: RGBA (may alias surface).
void ApplyTexture(ApplicationMode mode, const float* surface, const float* texel, int channels,
  const float* blendColor, float* out);

} // namespace txk

#endif
