#include "txk/DenseVolume.h"
#include "txk/SparseVolume.h"
#include "txk/VolumeSampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{

using txk::WrapMode;

// v(i, j, k) = 1 + i + 10 j + 100 k: trilinear interpolation of a linear function is exact.
txk::DenseVolume Linear(const glm::ivec3& dims)
{
  txk::DenseVolume v(dims, 1);
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i)
        v.MutableVoxel(i, j, k)[0] = static_cast<float>(1 + i + 10 * j + 100 * k);
  return v;
}

txk::VolumeSampleOptions Options(WrapMode mode, float border = -7.0f)
{
  txk::VolumeSampleOptions o;
  o.Wrap[0] = o.Wrap[1] = o.Wrap[2] = mode;
  o.Border[0] = o.Border[1] = o.Border[2] = o.Border[3] = border;
  return o;
}

float Tri(const txk::DenseVolume& v, const txk::VolumeSampleOptions& o, glm::dvec3 x)
{
  txk::DenseVolume::Accessor a(v);
  float out[4] = { 0, 0, 0, 0 };
  txk::SampleTrilinear(a, o, x, out);
  return out[0];
}

float Near(const txk::DenseVolume& v, const txk::VolumeSampleOptions& o, glm::dvec3 x)
{
  txk::DenseVolume::Accessor a(v);
  float out[4] = { 0, 0, 0, 0 };
  txk::SampleNearest(a, o, x, out);
  return out[0];
}

TEST(VolumeSampler, TrilinearIsExactOnALinearFunctionAndAtVoxelCentres)
{
  const txk::DenseVolume v = Linear({ 4, 3, 5 });
  const auto o = Options(WrapMode::Clamp);
  EXPECT_FLOAT_EQ(Tri(v, o, { 2, 1, 3 }), 1 + 2 + 10 + 300);
  EXPECT_FLOAT_EQ(Tri(v, o, { 0.25, 1.5, 2.75 }), 1 + 0.25f + 15 + 275);
  EXPECT_FLOAT_EQ(Tri(v, o, { 3, 2, 4 }), 1 + 3 + 20 + 400); // last voxel, t = 0 on the far side
}

TEST(VolumeSampler, NearestRoundsHalfUp)
{
  const txk::DenseVolume v = Linear({ 4, 3, 5 });
  const auto o = Options(WrapMode::Clamp);
  EXPECT_EQ(Near(v, o, { 0.49, 0.5, 1.51 }), 1 + 0 + 10 + 200);
  EXPECT_EQ(Near(v, o, { 2.5, 1.49, 0 }), 1 + 3 + 10);
}

TEST(VolumeSampler, WrapModesPerAxis)
{
  const txk::DenseVolume v = Linear({ 4, 3, 5 });
  // Clamp: outside takes the edge voxel
  EXPECT_FLOAT_EQ(Tri(v, Options(WrapMode::Clamp), { -3, 1, 2 }), 1 + 0 + 10 + 200);
  EXPECT_FLOAT_EQ(Tri(v, Options(WrapMode::Clamp), { 9, 1, 2 }), 1 + 3 + 10 + 200);
  // Repeat: period = the side; between the last voxel and the next copy's first it blends them
  const auto rep = Options(WrapMode::Repeat);
  EXPECT_FLOAT_EQ(Tri(v, rep, { 4 + 1.25, 1, 2 }), Tri(v, rep, { 1.25, 1, 2 }));
  EXPECT_FLOAT_EQ(Tri(v, rep, { -4 + 1.25, 1, 2 }), Tri(v, rep, { 1.25, 1, 2 }));
  EXPECT_FLOAT_EQ(Tri(v, rep, { 3.5, 1, 2 }), 0.5f * 214 + 0.5f * 211);
  // Mirror: index -1 is voxel 0, index 4 is voxel 3, index 5 voxel 2
  const auto mir = Options(WrapMode::Mirror);
  EXPECT_FLOAT_EQ(Tri(v, mir, { -1, 1, 2 }), 1 + 0 + 10 + 200);
  EXPECT_FLOAT_EQ(Tri(v, mir, { 5, 1, 2 }), 1 + 2 + 10 + 200);
  // Border: outside is the border value, which fades in over the last voxel's outside
  const auto bor = Options(WrapMode::Border, -7.0f);
  EXPECT_FLOAT_EQ(Tri(v, bor, { -1, 1, 2 }), -7.0f);
  EXPECT_FLOAT_EQ(Tri(v, bor, { 3.5, 1, 2 }), 0.5f * (1 + 3 + 210) + 0.5f * -7.0f);
  EXPECT_FLOAT_EQ(Near(v, bor, { 3.49, 1, 2 }), 1 + 3 + 10 + 200);
  EXPECT_FLOAT_EQ(Near(v, bor, { 3.5, 1, 2 }), -7.0f);
  // Different modes per axis: x repeats, y clamps, z border
  txk::VolumeSampleOptions mixed = Options(WrapMode::Clamp);
  mixed.Wrap[0] = WrapMode::Repeat;
  mixed.Wrap[2] = WrapMode::Border;
  EXPECT_FLOAT_EQ(Tri(v, mixed, { 5, -2, 1 }), 1 + 1 + 0 + 100);
  EXPECT_FLOAT_EQ(Tri(v, mixed, { 5, -2, 5 }), -7.0f);
}

TEST(VolumeSampler, RepeatFarAwayLosesNoPrecision)
{
  const txk::DenseVolume v = Linear({ 4, 3, 5 });
  const auto rep = Options(WrapMode::Repeat);
  const double far = 4.0 * 2.5e6; // 1e7 voxels away, a whole number of tiles
  EXPECT_EQ(Tri(v, rep, { far + 1.25, 1.5, 2 }), Tri(v, rep, { 1.25, 1.5, 2 }));
  EXPECT_EQ(Tri(v, rep, { -far + 2.75, 1, 2.25 }), Tri(v, rep, { 2.75, 1, 2.25 }));
}

TEST(VolumeSampler, OneVoxelVolume)
{
  const float value = 5.0f;
  const txk::DenseVolume v = txk::DenseVolume::FromTyped(&value, { 1, 1, 1 }, 1);
  for (WrapMode m : { WrapMode::Clamp, WrapMode::Repeat, WrapMode::Mirror })
  {
    EXPECT_EQ(Tri(v, Options(m), { 0, 0, 0 }), 5.0f);
    EXPECT_EQ(Tri(v, Options(m), { 0.3, -12.7, 1e6 }), 5.0f);
    EXPECT_EQ(Near(v, Options(m), { -0.7, 0.2, 3 }), 5.0f);
  }
  EXPECT_EQ(Tri(v, Options(WrapMode::Border, 1.0f), { 0, 0, 0 }), 5.0f);
  EXPECT_EQ(Tri(v, Options(WrapMode::Border, 1.0f), { 0.5, 0, 0 }), 3.0f);
  EXPECT_EQ(Tri(v, Options(WrapMode::Border, 1.0f), { 2, 0, 0 }), 1.0f);
}

TEST(VolumeSampler, NonFinitePositionsGiveTheBorderNeverNaN)
{
  const txk::DenseVolume v = Linear({ 4, 3, 5 });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (WrapMode m : { WrapMode::Clamp, WrapMode::Repeat, WrapMode::Mirror, WrapMode::Border })
  {
    EXPECT_EQ(Tri(v, Options(m, 9.0f), { nan, 1, 1 }), 9.0f);
    EXPECT_EQ(Tri(v, Options(m, 9.0f), { 1, inf, 1 }), 9.0f);
    EXPECT_EQ(Near(v, Options(m, 9.0f), { 1, 1, -inf }), 9.0f);
    // huge but finite: a real voxel (or the border), never garbage from int overflow
    const float huge = Tri(v, Options(m, 9.0f), { 1e300, -1e300, 1 });
    EXPECT_TRUE(std::isfinite(huge));
    EXPECT_GE(huge, 1.0f);
  }
}

TEST(VolumeSampler, SparseAccessorMatchesDenseEverywhere)
{
  txk::DenseVolume dense({ 19, 10, 9 }, 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 19; ++i)
        for (int c = 0; c < 3; ++c)
          dense.MutableVoxel(i, j, k)[c] = (i < 8 && j < 8) ? uni(rng) : 0.0f;
  const float zero[3] = { 0, 0, 0 };
  const txk::SparseVolume sparse = txk::SparseVolume::FromDense(dense, zero);
  EXPECT_EQ(sparse.NumberOfActiveBricks(), 2u); // bricks (0,0,0) and (0,0,1)
  txk::DenseVolume::Accessor da(dense);
  txk::SparseVolume::Accessor sa(sparse);
  std::uniform_real_distribution<double> pos(-3.0, 22.0);
  for (WrapMode m : { WrapMode::Clamp, WrapMode::Repeat, WrapMode::Mirror, WrapMode::Border })
  {
    const auto o = Options(m, 0.5f);
    for (int n = 0; n < 2000; ++n)
    {
      const glm::dvec3 x(pos(rng), pos(rng), pos(rng));
      float a[3], b[3];
      txk::SampleTrilinear(da, o, x, a);
      txk::SampleTrilinear(sa, o, x, b);
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(a[c], b[c]);
      }
      txk::SampleNearest(da, o, x, a);
      txk::SampleNearest(sa, o, x, b);
      ASSERT_EQ(a[0], b[0]);
    }
  }
}

TEST(VolumeSampler, SparseTilesReadTheirOwnValue)
{
  // Background 3, brick (1,0,0) a tile of -3 (a level set's inside), brick (0,0,0) active.
  const float background[2] = { 3.0f, 30.0f };
  const float inside[2] = { -3.0f, -30.0f };
  txk::SparseVolume sparse({ 24, 8, 8 }, 2, background);
  const std::size_t empty = sparse.MemoryBytes();
  ASSERT_TRUE(sparse.SetTile({ 1, 0, 0 }, inside));
  EXPECT_EQ(sparse.StateOf({ 1, 0, 0 }), txk::BrickState::Tile);
  EXPECT_FALSE(sparse.IsBrickActive({ 1, 0, 0 }));
  EXPECT_EQ(sparse.NumberOfTileBricks(), 1u);
  EXPECT_EQ(sparse.NumberOfActiveBricks(), 0u);
  // One constant brick per distinct value, however many tiles share it.
  const std::size_t oneTile = sparse.MemoryBytes();
  EXPECT_EQ(oneTile - empty, txk::BrickVoxels * 2 * sizeof(float));
  ASSERT_TRUE(sparse.SetTile({ 2, 0, 0 }, inside));
  EXPECT_EQ(sparse.MemoryBytes(), oneTile);
  EXPECT_EQ(sparse.NumberOfTileBricks(), 2u);
  // Refused: outside the grid, NaN; the background value makes it a background brick again.
  EXPECT_FALSE(sparse.SetTile({ 3, 0, 0 }, inside));
  EXPECT_FALSE(sparse.SetTile({ -1, 0, 0 }, inside));
  const float nan[2] = { std::numeric_limits<float>::quiet_NaN(), 0.0f };
  EXPECT_FALSE(sparse.SetTile({ 0, 0, 0 }, nan));
  ASSERT_TRUE(sparse.SetTile({ 2, 0, 0 }, background));
  EXPECT_EQ(sparse.StateOf({ 2, 0, 0 }), txk::BrickState::Background);
  EXPECT_EQ(sparse.NumberOfTileBricks(), 1u);
  float* active = sparse.ActivateBrick({ 0, 0, 0 });
  for (int v = 0; v < txk::BrickVoxels; ++v)
  {
    active[2 * v] = 1.0f;
    active[2 * v + 1] = 10.0f;
  }
  EXPECT_FALSE(sparse.SetTile({ 0, 0, 0 }, inside)); // active bricks keep their voxels
  EXPECT_EQ(sparse.Voxel(0, 0, 0)[0], 1.0f);
  EXPECT_EQ(sparse.Voxel(12, 5, 7)[0], -3.0f);
  EXPECT_EQ(sparse.Voxel(12, 5, 7)[1], -30.0f);
  EXPECT_EQ(sparse.Voxel(20, 5, 7)[1], 30.0f);
  // Trilinear across the active brick / tile face: the lerp of 1 and -3; inside the tile exactly -3.
  txk::SparseVolume::Accessor a(sparse);
  float out[2];
  txk::SampleTrilinear(a, txk::VolumeSampleOptions{}, { 7.25, 3.5, 3.5 }, out);
  EXPECT_FLOAT_EQ(out[0], 1.0f + 0.25f * (-3.0f - 1.0f));
  txk::SampleTrilinear(a, txk::VolumeSampleOptions{}, { 10.5, 3.5, 3.5 }, out);
  EXPECT_EQ(out[0], -3.0f);
  EXPECT_EQ(out[1], -30.0f);
  // Activating a tile starts from the tile's value; the dense form agrees voxel by voxel.
  float* former = sparse.ActivateBrick({ 1, 0, 0 });
  EXPECT_EQ(former[2 * 77], -3.0f);
  EXPECT_EQ(sparse.NumberOfTileBricks(), 0u);
  EXPECT_EQ(sparse.NumberOfActiveBricks(), 2u);
  const txk::DenseVolume dense = sparse.ToDense();
  EXPECT_EQ(dense.Voxel(12, 5, 7)[0], -3.0f);
  EXPECT_EQ(dense.Voxel(20, 5, 7)[0], 3.0f);
}

} // namespace
