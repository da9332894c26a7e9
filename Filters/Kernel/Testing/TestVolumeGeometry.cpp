#include "txk/DenseVolume.h"
#include "txk/SparseVolume.h"
#include "txk/VolumeGeometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace
{

txk::VolumeGeometry Rotated(const glm::dvec3& origin)
{
  txk::VolumeGeometry g;
  g.Origin = origin;
  g.Spacing = glm::dvec3(0.5, 2.0, 0.25);
  const double c = std::cos(0.3);
  const double s = std::sin(0.3);
  // rotation about z by 0.3 rad, columns are the axes
  g.Direction = glm::dmat3(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
  return g;
}

TEST(VolumeGeometry, IndexWorldRoundTripWithDirectionAndSpacing)
{
  const txk::VolumeTransform t(Rotated({ 1, 2, 3 }));
  ASSERT_TRUE(t.Valid());
  // voxel (1, 0, 0) is 0.5 along the rotated x axis
  const glm::dvec3 w = t.IndexToWorld({ 1, 0, 0 });
  EXPECT_NEAR(w.x, 1 + 0.5 * std::cos(0.3), 1e-15);
  EXPECT_NEAR(w.y, 2 + 0.5 * std::sin(0.3), 1e-15);
  EXPECT_NEAR(w.z, 3, 1e-15);
  const glm::dvec3 index(3.25, -1.5, 7.75);
  const glm::dvec3 back = t.WorldToIndex(t.IndexToWorld(index));
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(back[a], index[a], 1e-13);
  }
  const glm::dvec3 step = t.WorldVectorToIndex(glm::dvec3(0, 0, 1));
  EXPECT_NEAR(step.z, 4.0, 1e-15); // 1 world unit = 4 voxels of spacing 0.25
}

TEST(VolumeGeometry, FarFromOriginKeepsSubVoxelPrecision)
{
  // A volume 1e7 away: world coordinates near 1e7 carry ~2e-9 of double rounding; the index must
  // come back with that accuracy, not with what the far coordinate would cost in float (~1).
  const glm::dvec3 origin(1.0e7, -1.0e7, 1.0e7);
  const txk::VolumeTransform far(Rotated(origin));
  const txk::VolumeTransform near(Rotated({ 0, 0, 0 }));
  const glm::dvec3 index(10.125, 3.0625, 0.5);
  const glm::dvec3 worldFar = far.IndexToWorld(index);
  const glm::dvec3 backFar = far.WorldToIndex(worldFar);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(backFar[a], index[a], 1e-8);
  }
  // Relative position identical to the volume at the origin.
  const glm::dvec3 offset = worldFar - origin;
  const glm::dvec3 backNear = near.WorldToIndex(offset);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(backNear[a], backFar[a], 1e-8);
  }
}

TEST(VolumeGeometry, SingularOrNonFiniteGeometryIsInvalid)
{
  txk::VolumeGeometry g;
  g.Spacing = glm::dvec3(1, 0, 1);
  const txk::VolumeTransform zero(g);
  EXPECT_FALSE(zero.Valid());
  EXPECT_TRUE(std::isnan(zero.WorldToIndex({ 1, 1, 1 }).x));
  g.Spacing = glm::dvec3(1);
  g.Origin.x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(txk::VolumeTransform(g).Valid());
  EXPECT_TRUE(txk::VolumeTransform(txk::VolumeGeometry{}).Valid());
}

TEST(DenseVolume, TypedDataIsConvertedOnceXFastest)
{
  const std::int16_t values[2 * 3 * 2 * 2] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
    15, 16, 17, 18, 19, 20, 21, 22, -23 };
  const txk::DenseVolume v = txk::DenseVolume::FromTyped(values, { 2, 3, 2 }, 2);
  EXPECT_EQ(v.Dims(), glm::ivec3(2, 3, 2));
  EXPECT_FALSE(v.IsView());
  // voxel (i, j, k) starts at value 2·(i + 2j + 6k)
  EXPECT_EQ(v.Voxel(1, 0, 0)[0], 2.0f);
  EXPECT_EQ(v.Voxel(0, 1, 0)[1], 5.0f);
  EXPECT_EQ(v.Voxel(1, 2, 1)[1], -23.0f);
  EXPECT_EQ(v.MemoryBytes(), 24 * sizeof(float));
}

TEST(DenseVolume, FloatViewIsNotCopied)
{
  auto values = std::make_shared<std::vector<float>>(8, 2.5f);
  const txk::DenseVolume v =
    txk::DenseVolume::View(values->data(), { 2, 2, 2 }, 1, txk::VolumeGeometry{}, values);
  EXPECT_TRUE(v.IsView());
  EXPECT_EQ(v.Data(), values->data());
  EXPECT_EQ(v.MemoryBytes(), 0u);
  EXPECT_EQ(v.Voxel(1, 1, 1)[0], 2.5f);
}

TEST(DenseVolume, EmptyOrTooManyChannelsThrows)
{
  EXPECT_THROW(txk::DenseVolume({ 0, 1, 1 }, 1), std::invalid_argument);
  EXPECT_THROW(txk::DenseVolume({ 1, 1, 1 }, 5), std::invalid_argument);
  EXPECT_THROW(txk::SparseVolume({ 1, 1, 1 }, 0), std::invalid_argument);
  EXPECT_NO_THROW(txk::DenseVolume({ 1, 1, 1 }, 4));
}

TEST(SparseVolume, InactiveBricksHoldNothingAndReadAsBackground)
{
  const float background[2] = { 3.0f, -1.0f };
  txk::SparseVolume v({ 20, 9, 8 }, 2, background);
  EXPECT_EQ(v.BrickGridDims(), glm::ivec3(3, 2, 1));
  EXPECT_EQ(v.NumberOfActiveBricks(), 0u);
  EXPECT_EQ(v.Voxel(19, 8, 7)[0], 3.0f);
  EXPECT_EQ(v.Voxel(0, 0, 0)[1], -1.0f);
  float* brick = v.ActivateBrick({ 2, 1, 0 });
  ASSERT_NE(brick, nullptr);
  EXPECT_EQ(brick[0], 3.0f); // pre-filled with the background
  brick[txk::SparseVolume::VoxelInBrick(19, 8, 7) * 2 + 1] = 42.0f;
  EXPECT_EQ(v.Voxel(19, 8, 7)[1], 42.0f);
  EXPECT_EQ(v.ActivateBrick({ 2, 1, 0 }), brick);
  EXPECT_EQ(v.ActivateBrick({ 3, 0, 0 }), nullptr);
  EXPECT_EQ(v.NumberOfActiveBricks(), 1u);
  EXPECT_TRUE(v.IsBrickActive({ 2, 1, 0 }));
  EXPECT_FALSE(v.IsBrickActive({ 0, 0, 0 }));
  // one stored brick + the shared background brick + 6 table pointers and brick states
  EXPECT_EQ(v.MemoryBytes(), 2 * 512 * 2 * sizeof(float) + 6 * (sizeof(void*) + sizeof(txk::BrickState)));
}

TEST(SparseVolume, FromDenseKeepsOnlyBricksThatDifferAndRoundTrips)
{
  txk::DenseVolume dense({ 24, 16, 8 }, 1);
  dense.MutableVoxel(3, 3, 3)[0] = 1.0f;     // brick (0,0,0)
  dense.MutableVoxel(17, 9, 0)[0] = 0.001f;  // brick (2,1,0): below a tolerance of 0.01
  dense.MutableVoxel(9, 1, 7)[0] = std::nanf(""); // brick (1,0,0): NaN always differs
  const float zero = 0.0f;
  const txk::SparseVolume exact = txk::SparseVolume::FromDense(dense, &zero);
  EXPECT_EQ(exact.NumberOfActiveBricks(), 3u);
  const txk::SparseVolume tolerant = txk::SparseVolume::FromDense(dense, &zero, 0.01f);
  EXPECT_EQ(tolerant.NumberOfActiveBricks(), 2u);
  EXPECT_FALSE(tolerant.IsBrickActive({ 2, 1, 0 }));
  const txk::DenseVolume back = exact.ToDense();
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 24; ++i)
      {
        const float a = dense.Voxel(i, j, k)[0];
        const float b = back.Voxel(i, j, k)[0];
        EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << i << " " << j << " " << k;
      }
}

} // namespace
