#include "txk/TextureApplication.h"

#include <gtest/gtest.h>

namespace
{

using txk::ApplicationMode;

struct Rgba
{
  float v[4];
};

Rgba Apply(ApplicationMode mode, const float* texel, int channels)
{
  static const float surface[4] = { 0.2f, 0.4f, 0.8f, 0.5f };
  static const float blend[3] = { 1.0f, 0.5f, 0.0f };
  Rgba out{};
  txk::ApplyTexture(mode, surface, texel, channels, blend, out.v);
  return out;
}

void ExpectRgba(const Rgba& got, float r, float g, float b, float a)
{
  EXPECT_FLOAT_EQ(got.v[0], r);
  EXPECT_FLOAT_EQ(got.v[1], g);
  EXPECT_FLOAT_EQ(got.v[2], b);
  EXPECT_FLOAT_EQ(got.v[3], a);
}

// Surface Cf = (0.2, 0.4, 0.8), Af = 0.5; blend colour Cc = (1, 0.5, 0).
TEST(TextureApplication, Decal)
{
  const float rgb[] = { 0.9f, 0.1f, 0.3f };
  ExpectRgba(Apply(ApplicationMode::Decal, rgb, 3), 0.9f, 0.1f, 0.3f, 0.5f); // C = Ct, A = Af
  const float rgba[] = { 0.9f, 0.1f, 0.3f, 0.25f };                          // C = Cf(1-At)+Ct At
  ExpectRgba(Apply(ApplicationMode::Decal, rgba, 4), 0.2f * 0.75f + 0.9f * 0.25f,
    0.4f * 0.75f + 0.1f * 0.25f, 0.8f * 0.75f + 0.3f * 0.25f, 0.5f);
  const float l[] = { 0.6f };
  ExpectRgba(Apply(ApplicationMode::Decal, l, 1), 0.6f, 0.6f, 0.6f, 0.5f);
  const float la[] = { 0.6f, 0.5f };
  ExpectRgba(Apply(ApplicationMode::Decal, la, 2), 0.4f, 0.5f, 0.7f, 0.5f);
}

TEST(TextureApplication, Modulate)
{
  const float rgb[] = { 0.5f, 0.25f, 1.0f };
  ExpectRgba(Apply(ApplicationMode::Modulate, rgb, 3), 0.1f, 0.1f, 0.8f, 0.5f);
  const float rgba[] = { 0.5f, 0.25f, 1.0f, 0.5f };
  ExpectRgba(Apply(ApplicationMode::Modulate, rgba, 4), 0.1f, 0.1f, 0.8f, 0.25f);
  const float l[] = { 0.5f };
  ExpectRgba(Apply(ApplicationMode::Modulate, l, 1), 0.1f, 0.2f, 0.4f, 0.5f);
  const float la[] = { 0.5f, 0.2f };
  ExpectRgba(Apply(ApplicationMode::Modulate, la, 2), 0.1f, 0.2f, 0.4f, 0.1f);
}

TEST(TextureApplication, Blend)
{
  // C = Cf(1-Ct) + Cc Ct.
  const float rgb[] = { 0.5f, 0.25f, 1.0f };
  ExpectRgba(Apply(ApplicationMode::Blend, rgb, 3), 0.2f * 0.5f + 1.0f * 0.5f,
    0.4f * 0.75f + 0.5f * 0.25f, 0.0f, 0.5f);
  const float rgba[] = { 0.5f, 0.25f, 1.0f, 0.5f };
  ExpectRgba(Apply(ApplicationMode::Blend, rgba, 4), 0.6f, 0.4f * 0.75f + 0.5f * 0.25f, 0.0f,
    0.25f);
  const float l[] = { 0.5f };
  ExpectRgba(Apply(ApplicationMode::Blend, l, 1), 0.6f, 0.45f, 0.4f, 0.5f);
  const float la[] = { 0.5f, 0.5f };
  ExpectRgba(Apply(ApplicationMode::Blend, la, 2), 0.6f, 0.45f, 0.4f, 0.25f);
}

TEST(TextureApplication, AddClampsColour)
{
  const float rgb[] = { 0.5f, 0.1f, 0.5f };
  ExpectRgba(Apply(ApplicationMode::Add, rgb, 3), 0.7f, 0.5f, 1.0f, 0.5f); // 0.8 + 0.5 -> 1
  const float rgba[] = { 0.5f, 0.1f, 0.1f, 0.5f };
  ExpectRgba(Apply(ApplicationMode::Add, rgba, 4), 0.7f, 0.5f, 0.9f, 0.25f);
  const float l[] = { 0.1f };
  ExpectRgba(Apply(ApplicationMode::Add, l, 1), 0.3f, 0.5f, 0.9f, 0.5f);
  const float la[] = { 0.1f, 0.5f };
  ExpectRgba(Apply(ApplicationMode::Add, la, 2), 0.3f, 0.5f, 0.9f, 0.25f);
}

TEST(TextureApplication, OutputMayAliasTheSurface)
{
  float colour[4] = { 0.2f, 0.4f, 0.8f, 0.5f };
  const float rgba[] = { 0.5f, 0.25f, 1.0f, 0.5f };
  txk::ApplyTexture(ApplicationMode::Modulate, colour, rgba, 4, nullptr, colour);
  ExpectRgba(Rgba{ { colour[0], colour[1], colour[2], colour[3] } }, 0.1f, 0.1f, 0.8f, 0.25f);
}

} // namespace
