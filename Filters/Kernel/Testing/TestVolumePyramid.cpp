#include "txk/VolumeMipSampler.h"
#include "txk/VolumePyramid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <thread>
#include <vector>

namespace
{

std::shared_ptr<txk::DenseVolume> Random(const glm::ivec3& dims, int channels, unsigned seed)
{
  auto v = std::make_shared<txk::DenseVolume>(dims, channels);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i)
        for (int c = 0; c < channels; ++c)
          v->MutableVoxel(i, j, k)[c] = uni(rng);
  return v;
}

// Mean of channel c over level k, read through the pyramid's accessor (builds the level).
double LevelMean(const txk::VolumePyramid& p, int k, int c)
{
  txk::VolumePyramid::Accessor a(p, k);
  const glm::ivec3 d = a.Dims();
  double sum = 0.0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x)
        sum += a.Voxel(x, y, z)[c];
  return sum / (static_cast<double>(d.x) * d.y * d.z);
}

txk::VolumeSampleOptions Mip(double bias = 0.0)
{
  txk::VolumeSampleOptions o;
  o.Method = txk::VolumeFilter::MipTrilinear;
  o.LodBias = bias;
  return o;
}

TEST(VolumePyramid, LevelSizesHalveDownToOneVoxel)
{
  const txk::VolumePyramid p(Random({ 5, 3, 1 }, 1, 1));
  ASSERT_EQ(p.NumberOfLevels(), 3);
  EXPECT_EQ(p.LevelDims(1), glm::ivec3(2, 1, 1));
  EXPECT_EQ(p.LevelDims(2), glm::ivec3(1, 1, 1));
  EXPECT_EQ(p.LevelDims(99), glm::ivec3(1, 1, 1));
  const txk::VolumePyramid one(Random({ 1, 1, 1 }, 2, 2));
  EXPECT_EQ(one.NumberOfLevels(), 1);
}

TEST(VolumePyramid, OneVoxelVolumeSamplesItsValueAtAnyFootprint)
{
  const float value = 2.5f;
  const txk::VolumePyramid p(
    std::make_shared<txk::DenseVolume>(txk::DenseVolume::FromTyped(&value, { 1, 1, 1 }, 1)));
  txk::VolumeMipSampler sampler(p);
  for (double d : { 0.0, 1.0, 7.0, 1e300, std::numeric_limits<double>::infinity(),
         std::numeric_limits<double>::quiet_NaN() })
  {
    float out = 0.0f;
    sampler.Sample(Mip(), { 0.3, -0.2, 5.0 }, d, &out);
    EXPECT_EQ(out, 2.5f) << d;
  }
  EXPECT_EQ(p.BuiltBytes(), 0u);
}

TEST(VolumePyramid, EvenParentIsTheAverageOfItsEightChildren)
{
  auto v = Random({ 4, 2, 2 }, 2, 3);
  const txk::VolumePyramid p(v);
  txk::VolumePyramid::Accessor level1(p, 1);
  ASSERT_EQ(level1.Dims(), glm::ivec3(2, 1, 1));
  for (int c = 0; c < 2; ++c)
  {
    double sum = 0.0;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 2; i < 4; ++i)
          sum += v->Voxel(i, j, k)[c];
    EXPECT_NEAR(level1.Voxel(1, 0, 0)[c], sum / 8.0, 1e-7);
  }
}

TEST(VolumePyramid, OddSizesPreserveEveryLevelsMean)
{
  for (const glm::ivec3 dims : { glm::ivec3(7, 5, 3), glm::ivec3(9, 1, 1), glm::ivec3(33, 17, 3),
         glm::ivec3(1, 1, 3) })
  {
    const txk::VolumePyramid p(Random(dims, 2, 4));
    const double mean0 = LevelMean(p, 0, 1);
    for (int k = 1; k < p.NumberOfLevels(); ++k)
    {
      EXPECT_NEAR(LevelMean(p, k, 1), mean0, 1e-6) << dims.x << "x" << dims.y << "x" << dims.z
                                                   << " level " << k;
    }
    EXPECT_EQ(p.LevelDims(p.NumberOfLevels() - 1), glm::ivec3(1, 1, 1));
  }
}

TEST(VolumePyramid, OddThreeTapWeights)
{
  // 3 voxels along x: the single parent takes 1/3 of each (m = 1: weights 1/3, 1/3, 1/3)
  const float values[3] = { 3.0f, 6.0f, 12.0f };
  auto v = std::make_shared<txk::DenseVolume>(txk::DenseVolume::FromTyped(values, { 3, 1, 1 }, 1));
  const txk::VolumePyramid p(v);
  txk::VolumePyramid::Accessor a(p, 1);
  EXPECT_NEAR(a.Voxel(0, 0, 0)[0], 7.0f, 1e-6);
  // 5 voxels (m = 2): parent 0 = (2·v0 + 2·v1 + 1·v2)/5, parent 1 = (1·v2 + 2·v3 + 2·v4)/5
  const float five[5] = { 5, 10, 20, 40, 80 };
  const txk::VolumePyramid q(
    std::make_shared<txk::DenseVolume>(txk::DenseVolume::FromTyped(five, { 5, 1, 1 }, 1)));
  txk::VolumePyramid::Accessor b(q, 1);
  EXPECT_NEAR(b.Voxel(0, 0, 0)[0], (2 * 5 + 2 * 10 + 20) / 5.0, 1e-5);
  EXPECT_NEAR(b.Voxel(1, 0, 0)[0], (20 + 2 * 40 + 2 * 80) / 5.0, 1e-5);
}

TEST(VolumePyramid, QueryInASmallRegionBuildsOnlyThatRegion)
{
  const txk::VolumePyramid p(Random({ 64, 64, 64 }, 1, 5));
  ASSERT_EQ(p.NumberOfLevels(), 7);
  txk::VolumeMipSampler sampler(p);
  float out;
  // d = 2 -> exactly level 1, near level-0 voxel (5, 6, 7): level-1 index ~ (2.75, 3.25, 3.75)
  sampler.Sample(Mip(), { 5, 6, 7 }, 2.0, &out);
  EXPECT_EQ(p.LevelStats(1).BricksBuilt, 1u);
  EXPECT_EQ(p.LevelStats(1).VoxelsBuilt, 512u);
  EXPECT_EQ(p.LevelStats(2).BricksBuilt, 0u);
  EXPECT_EQ(p.LevelStats(1).BrickGrid, glm::ivec3(4, 4, 4));
  // d = 3: levels 1 and 2; the level-2 brick (0,0,0) covers level-1 bricks (0..1)^3
  sampler.Sample(Mip(), { 5, 6, 7 }, 3.0, &out);
  EXPECT_EQ(p.LevelStats(2).BricksBuilt, 1u);
  EXPECT_EQ(p.LevelStats(1).BricksBuilt, 8u);
  EXPECT_EQ(p.LevelStats(3).BricksBuilt, 0u);
  EXPECT_EQ(p.LevelStats(1).Bytes, 8u * 512 * sizeof(float));
  EXPECT_EQ(p.BuiltBytes(), 9u * 512 * sizeof(float));
  // Plain trilinear builds nothing.
  const txk::VolumePyramid q(Random({ 64, 64, 64 }, 1, 5));
  txk::VolumeMipSampler plain(q);
  txk::VolumeSampleOptions tri;
  plain.Sample(tri, { 5, 6, 7 }, 1000.0, &out);
  EXPECT_EQ(q.BuiltBytes(), 0u);
  // Building everything: level 1 has 64 bricks, the whole pyramid 64 + 8 + 1 + 1 + 1 + 1
  q.BuildLevel(q.NumberOfLevels() - 1);
  EXPECT_EQ(q.LevelStats(1).BricksBuilt, 64u);
  EXPECT_EQ(q.LevelStats(1).VoxelsBuilt, 32u * 32 * 32);
  EXPECT_EQ(q.LevelStats(6).VoxelsBuilt, 1u);
}

TEST(VolumePyramid, MipTrilinearBlendsLevelsAndHandlesExtremeFootprints)
{
  auto v = Random({ 16, 16, 16 }, 1, 6);
  const txk::VolumePyramid p(v);
  txk::VolumeMipSampler sampler(p);
  const glm::dvec3 x(6.3, 7.1, 8.9);
  float l0, l1, half, nanFootprint, infFootprint, tri;
  txk::VolumeSampleOptions o;
  txk::DenseVolume::Accessor direct(*v);
  txk::SampleTrilinear(direct, o, x, &tri);
  sampler.Sample(Mip(), x, 1.0, &l0);
  EXPECT_EQ(l0, tri);
  sampler.Sample(Mip(), x, 2.0, &l1);
  txk::VolumePyramid::Accessor level1(p, 1);
  float expected1;
  txk::SampleTrilinear(level1, o, p.LevelIndex(1, x), &expected1);
  EXPECT_EQ(l1, expected1);
  sampler.Sample(Mip(), x, std::sqrt(2.0), &half);
  EXPECT_NEAR(half, 0.5f * (l0 + l1), 1e-6);
  sampler.Sample(Mip(-1.0), x, 2.0, &half); // bias -1: back to level 0
  EXPECT_EQ(half, l0);
  sampler.Sample(Mip(), x, std::numeric_limits<double>::quiet_NaN(), &nanFootprint);
  EXPECT_EQ(nanFootprint, l0);
  sampler.Sample(Mip(), x, std::numeric_limits<double>::infinity(), &infFootprint);
  EXPECT_NEAR(infFootprint, LevelMean(p, 0, 0), 1e-6); // the 1x1x1 level is the mean
  // NaN/inf position: the border value
  txk::VolumeSampleOptions b = Mip();
  b.Border[0] = 0.25f;
  float border;
  sampler.Sample(b, { std::nan(""), 1, 1 }, 4.0, &border);
  EXPECT_EQ(border, 0.25f);
  sampler.Sample(b, { 1, std::numeric_limits<double>::infinity(), 1 }, 4.0, &border);
  EXPECT_EQ(border, 0.25f);
}

TEST(VolumePyramid, LevelIndexKeepsTheDomain)
{
  const txk::VolumePyramid p(Random({ 16, 10, 5 }, 1, 7));
  // the domain's low face (-0.5) and high face (n - 0.5) stay the faces on every level
  const glm::dvec3 lo = p.LevelIndex(2, { -0.5, -0.5, -0.5 });
  const glm::dvec3 hi = p.LevelIndex(2, { 15.5, 9.5, 4.5 });
  const glm::ivec3 d2 = p.LevelDims(2);
  EXPECT_EQ(d2, glm::ivec3(4, 2, 1));
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_DOUBLE_EQ(lo[a], -0.5);
    EXPECT_DOUBLE_EQ(hi[a], d2[a] - 0.5);
  }
}

// A 64^3 grid whose active data fills the bricks of [0,16)^3 (values in [0,1]); background b.
std::shared_ptr<txk::DenseVolume> Block(float background)
{
  auto v = std::make_shared<txk::DenseVolume>(glm::ivec3(64, 64, 64), 1);
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int k = 0; k < 64; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i)
        v->MutableVoxel(i, j, k)[0] = (i < 16 && j < 16 && k < 16) ? uni(rng) : background;
  return v;
}

TEST(VolumePyramid, SparseEqualsDenseOnActiveRegionsAndStaysSparse)
{
  auto dense = Block(0.0f);
  const float zero = 0.0f;
  auto sparse = std::make_shared<txk::SparseVolume>(txk::SparseVolume::FromDense(*dense, &zero));
  ASSERT_EQ(sparse->NumberOfActiveBricks(), 8u);
  const txk::VolumePyramid pd(dense);
  const txk::VolumePyramid ps(sparse);
  EXPECT_TRUE(ps.IsSparse());
  pd.BuildLevel(6);
  ps.BuildLevel(6);
  // Level 1: [0,8)^3 comes from [0,16)^3 only: equal. Level 2: [0,4)^3, level 3: [0,2)^3.
  for (int k = 1; k <= 3; ++k)
  {
    txk::VolumePyramid::Accessor a(pd, k);
    txk::VolumePyramid::Accessor b(ps, k);
    const int n = 16 >> k;
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
          ASSERT_EQ(a.Voxel(x, y, z)[0], b.Voxel(x, y, z)[0]) << k;
  }
  // Sparse stays sparse: one active brick per level, dense builds them all.
  EXPECT_EQ(ps.LevelStats(1).ActiveBricks, 1u);
  EXPECT_EQ(ps.LevelStats(1).BricksBuilt, 64u);
  EXPECT_EQ(pd.LevelStats(1).ActiveBricks, 64u);
  EXPECT_EQ(ps.LevelStats(2).ActiveBricks, 1u);
  EXPECT_EQ(ps.LevelStats(1).Bytes * 64, pd.LevelStats(1).Bytes);
  EXPECT_LT(ps.BuiltBytes() * 10, pd.BuiltBytes());
}

TEST(VolumePyramid, InactiveBackgroundDoesNotBleedIntoActiveData)
{
  // Level-set-like: background 100, active values 1 in brick (1,1,1) of a 32^3 grid.
  const float background = 100.0f;
  auto sparse = std::make_shared<txk::SparseVolume>(glm::ivec3(32, 32, 32), 1, &background);
  float* brick = sparse->ActivateBrick({ 1, 1, 1 });
  for (int v = 0; v < txk::BrickVoxels; ++v)
  {
    brick[v] = 1.0f;
  }
  const txk::VolumePyramid p(sparse);
  // level 1 (16^3): voxels [4,8)^3 are exactly 1, the rest background; level 2 voxel (2,2,2) too
  txk::VolumePyramid::Accessor l1(p, 1);
  for (int z = 3; z <= 8; ++z)
    for (int y = 3; y <= 8; ++y)
      for (int x = 3; x <= 8; ++x)
      {
        const bool inside = x >= 4 && x < 8 && y >= 4 && y < 8 && z >= 4 && z < 8;
        EXPECT_EQ(l1.Voxel(x, y, z)[0], inside ? 1.0f : 100.0f) << x << " " << y << " " << z;
      }
  txk::VolumePyramid::Accessor l2(p, 2);
  EXPECT_EQ(l2.Voxel(2, 2, 2)[0], 1.0f);
  EXPECT_EQ(l2.Voxel(3, 3, 3)[0], 1.0f);
  EXPECT_EQ(l2.Voxel(1, 2, 2)[0], 100.0f);
  txk::VolumePyramid::Accessor top(p, p.NumberOfLevels() - 1);
  EXPECT_EQ(top.Voxel(0, 0, 0)[0], 1.0f); // the only active data, not 1 mixed with 511 x 100
  EXPECT_EQ(p.LevelStats(1).ActiveBricks, 1u);
}

TEST(VolumePyramid, ConcurrentLazyBuildsGiveTheEagerResult)
{
  auto v = Random({ 40, 33, 27 }, 2, 9);
  const txk::VolumePyramid lazy(v);
  const txk::VolumePyramid eager(v);
  eager.BuildLevel(eager.NumberOfLevels() - 1);
  std::vector<glm::dvec4> queries(20000); // x, y, z, footprint
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> pos(-2.0, 42.0);
  std::uniform_real_distribution<double> lod(0.0, 6.0);
  for (glm::dvec4& q : queries)
  {
    q = glm::dvec4(pos(rng), pos(rng), pos(rng), std::exp2(lod(rng)));
  }
  std::vector<float> results(queries.size() * 2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
  {
    threads.emplace_back([&, t] {
      txk::VolumeMipSampler sampler(lazy);
      for (std::size_t i = t; i < queries.size(); i += 4)
      {
        sampler.Sample(Mip(), glm::dvec3(queries[i]), queries[i].w, &results[2 * i]);
      }
    });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  txk::VolumeMipSampler reference(eager);
  for (std::size_t i = 0; i < queries.size(); ++i)
  {
    float expected[2];
    reference.Sample(Mip(), glm::dvec3(queries[i]), queries[i].w, expected);
    ASSERT_EQ(results[2 * i], expected[0]);
    ASSERT_EQ(results[2 * i + 1], expected[1]);
  }
  for (int k = 1; k < lazy.NumberOfLevels(); ++k)
  {
    EXPECT_LE(lazy.LevelStats(k).BricksBuilt, eager.LevelStats(k).BricksBuilt);
  }
}

TEST(VolumePyramid, FarFromOriginSamplesLikeNearOrigin)
{
  auto near = Random({ 16, 16, 16 }, 1, 11);
  txk::VolumeGeometry far;
  far.Origin = glm::dvec3(1e7, 1e7, -1e7);
  far.Spacing = glm::dvec3(0.1);
  txk::VolumeGeometry origin;
  origin.Spacing = glm::dvec3(0.1);
  const txk::VolumeTransform tf(far);
  const txk::VolumeTransform tn(origin);
  const txk::VolumePyramid p(near);
  txk::VolumeMipSampler sampler(p);
  const glm::dvec3 offset(0.733, 0.912, 0.345);
  float a, b;
  sampler.Sample(Mip(), tf.WorldToIndex(far.Origin + offset), 2.5, &a);
  sampler.Sample(Mip(), tn.WorldToIndex(offset), 2.5, &b);
  EXPECT_NEAR(a, b, 1e-6);
  EXPECT_NEAR(tf.WorldToIndex(far.Origin + offset).x, 7.33, 1e-8);
}

} // namespace
