#include "txk/TextureImage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace
{

TEST(TextureImage, SRGBCurvesMatchTheStandard)
{
  EXPECT_EQ(txk::SRGBToLinear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(txk::SRGBToLinear(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(txk::LinearToSRGB(1.0f), 1.0f);
  // Linear toe below 0.04045 (encoded) / 0.0031308 (linear).
  EXPECT_FLOAT_EQ(txk::SRGBToLinear(0.02f), 0.02f / 12.92f);
  EXPECT_FLOAT_EQ(txk::LinearToSRGB(0.001f), 0.001f * 12.92f);
  // Power segment: ((c + 0.055) / 1.055)^2.4.
  EXPECT_NEAR(txk::SRGBToLinear(0.5f), std::pow((0.5 + 0.055) / 1.055, 2.4), 1e-7);
  EXPECT_NEAR(txk::LinearToSRGB(0.5f), 1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055, 1e-7);
  // The two segments meet (the standard's constants make the curve continuous to ~1e-8).
  EXPECT_NEAR(txk::SRGBToLinear(0.04045f), 0.04045f / 12.92f, 1e-7);
  EXPECT_NEAR(txk::LinearToSRGB(0.0031308f), 0.04045f, 1e-6);
  EXPECT_TRUE(std::isnan(txk::SRGBToLinear(NAN)));
}

TEST(TextureImage, SRGBRoundTrip)
{
  for (int i = 0; i <= 255; ++i)
  {
    const float encoded = i / 255.0f;
    const float back = txk::LinearToSRGB(txk::SRGBToLinear(encoded));
    EXPECT_NEAR(back, encoded, 2e-7f) << i;
    EXPECT_EQ(static_cast<int>(std::lround(back * 255.0f)), i);
  }
  for (int i = 0; i <= 1000; ++i)
  {
    const float linear = i / 1000.0f;
    EXPECT_NEAR(txk::SRGBToLinear(txk::LinearToSRGB(linear)), linear, 1e-6f) << i;
  }
  // Monotonic.
  float previous = -1.0f;
  for (int i = 0; i <= 4096; ++i)
  {
    const float value = txk::SRGBToLinear(i / 4096.0f);
    EXPECT_GT(value, previous);
    previous = value;
  }
}

TEST(TextureImage, ZeroFilledAndRowMajor)
{
  txk::TextureImage image(3, 2, 2);
  EXPECT_EQ(image.Width(), 3);
  EXPECT_EQ(image.Height(), 2);
  EXPECT_EQ(image.Channels(), 2);
  EXPECT_EQ(image.MemoryBytes(), 3u * 2u * 2u * sizeof(float));
  for (int y = 0; y < 2; ++y)
  {
    for (int x = 0; x < 3; ++x)
    {
      EXPECT_EQ(image.Texel(x, y)[0], 0.0f);
      EXPECT_EQ(image.Texel(x, y)[1], 0.0f);
    }
  }
  image.Texel(2, 1)[1] = 5.0f;
  EXPECT_EQ(image.Data()[(1 * 3 + 2) * 2 + 1], 5.0f);
}

TEST(TextureImage, RefusesEmptyOrBadChannelCounts)
{
  EXPECT_THROW(txk::TextureImage(0, 4, 1), std::invalid_argument);
  EXPECT_THROW(txk::TextureImage(4, 0, 1), std::invalid_argument);
  EXPECT_THROW(txk::TextureImage(4, 4, 0), std::invalid_argument);
  EXPECT_THROW(txk::TextureImage(4, 4, 5), std::invalid_argument);
  EXPECT_THROW(txk::TextureImage::FromFloat(nullptr, 1, 1, 1), std::invalid_argument);
  EXPECT_NO_THROW(txk::TextureImage(1, 1, 1));
  EXPECT_NO_THROW(txk::TextureImage(1, 7, 4));
}

TEST(TextureImage, FromUInt8DecodesColourButNotAlpha)
{
  const std::uint8_t rgba[] = { 0, 128, 255, 128 };
  const auto srgb = txk::TextureImage::FromUInt8(rgba, 1, 1, 4, txk::ColorEncoding::SRGB);
  EXPECT_EQ(srgb.Texel(0, 0)[0], 0.0f);
  EXPECT_FLOAT_EQ(srgb.Texel(0, 0)[1], txk::SRGBToLinear(128.0f / 255.0f));
  EXPECT_FLOAT_EQ(srgb.Texel(0, 0)[2], 1.0f);
  EXPECT_FLOAT_EQ(srgb.Texel(0, 0)[3], 128.0f / 255.0f); // alpha stays linear

  const auto linear = txk::TextureImage::FromUInt8(rgba, 1, 1, 4, txk::ColorEncoding::Linear);
  EXPECT_FLOAT_EQ(linear.Texel(0, 0)[1], 128.0f / 255.0f);

  // Luminance + alpha: the first channel is colour, the second alpha.
  const std::uint8_t la[] = { 64, 64 };
  const auto grey = txk::TextureImage::FromUInt8(la, 1, 1, 2, txk::ColorEncoding::SRGB);
  EXPECT_FLOAT_EQ(grey.Texel(0, 0)[0], txk::SRGBToLinear(64.0f / 255.0f));
  EXPECT_FLOAT_EQ(grey.Texel(0, 0)[1], 64.0f / 255.0f);
  // RGB and L: every channel is colour.
  const std::uint8_t rgb[] = { 64, 64, 64 };
  const auto colour = txk::TextureImage::FromUInt8(rgb, 1, 1, 3, txk::ColorEncoding::SRGB);
  EXPECT_FLOAT_EQ(colour.Texel(0, 0)[2], txk::SRGBToLinear(64.0f / 255.0f));
  const auto lum = txk::TextureImage::FromUInt8(rgb, 3, 1, 1, txk::ColorEncoding::SRGB);
  EXPECT_FLOAT_EQ(lum.Texel(2, 0)[0], txk::SRGBToLinear(64.0f / 255.0f));
}

TEST(TextureImage, FromUInt16AndFloat)
{
  const std::uint16_t values[] = { 0, 32768, 65535, 1000 };
  const auto image = txk::TextureImage::FromUInt16(values, 2, 2, 1, txk::ColorEncoding::Linear);
  EXPECT_EQ(image.Texel(0, 0)[0], 0.0f);
  EXPECT_FLOAT_EQ(image.Texel(1, 0)[0], 32768.0f / 65535.0f);
  EXPECT_FLOAT_EQ(image.Texel(0, 1)[0], 1.0f);
  const auto decoded = txk::TextureImage::FromUInt16(values, 2, 2, 1, txk::ColorEncoding::SRGB);
  EXPECT_FLOAT_EQ(decoded.Texel(1, 1)[0], txk::SRGBToLinear(1000.0f / 65535.0f));

  const float data[] = { -2.0f, 1e6f, 0.25f, 3.0f, 4.0f, 5.0f };
  const auto raw = txk::TextureImage::FromFloat(data, 3, 1, 2);
  EXPECT_EQ(raw.Texel(0, 0)[0], -2.0f); // data values are kept as they are
  EXPECT_EQ(raw.Texel(0, 0)[1], 1e6f);
  EXPECT_EQ(raw.Texel(2, 0)[1], 5.0f);
}

} // namespace
