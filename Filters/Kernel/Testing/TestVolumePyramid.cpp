#include "txk/MipTaps.h"
#include "txk/VolumeMipSampler.h"
#include "txk/VolumePyramid.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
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

namespace
{
// A level-set-like sparse grid: background `outside`, a shell of active bricks (values = signed
// distance to a sphere), the bricks inside the shell tiles of -outside; a few active bricks hold
// the background's value too, so level 1 gets masked bricks.
std::shared_ptr<txk::SparseVolume> LevelSetShell(const glm::ivec3& dims, float outside)
{
  auto sparse = std::make_shared<txk::SparseVolume>(dims, 1, &outside);
  const glm::dvec3 centre = glm::dvec3(dims) * 0.5;
  const double radius = 0.35 * std::min(dims.x, std::min(dims.y, dims.z));
  const glm::ivec3 grid = sparse->BrickGridDims();
  const float inside = -outside;
  for (int z = 0; z < grid.z; ++z)
    for (int y = 0; y < grid.y; ++y)
      for (int x = 0; x < grid.x; ++x)
      {
        const glm::dvec3 middle = glm::dvec3(x, y, z) * 8.0 + 3.5;
        const double r = glm::length(middle - centre);
        if (r < radius - 9.0)
        {
          sparse->SetTile({ x, y, z }, &inside);
        }
        else if (r < radius + 9.0)
        {
          float* brick = sparse->ActivateBrick({ x, y, z });
          for (int v = 0; v < txk::BrickVoxels; ++v)
          {
            const glm::dvec3 p = glm::dvec3(x * 8 + (v & 7), y * 8 + ((v >> 3) & 7), z * 8 + (v >> 6));
            brick[v] = static_cast<float>(std::clamp(glm::length(p - centre) - radius, -3.0, 3.0));
          }
        }
      }
  return sparse;
}

// Every voxel of every level >= 1, read through the accessors.
std::vector<float> AllLevels(const txk::VolumePyramid& p)
{
  std::vector<float> values;
  for (int k = 1; k < p.NumberOfLevels(); ++k)
  {
    txk::VolumePyramid::Accessor a(p, k);
    const glm::ivec3 d = a.Dims();
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x)
          for (int c = 0; c < p.Channels(); ++c)
            values.push_back(a.Voxel(x, y, z)[c]);
  }
  return values;
}

void ExpectSameStats(const txk::VolumePyramid& a, const txk::VolumePyramid& b)
{
  for (int k = 0; k < a.NumberOfLevels(); ++k)
  {
    const txk::VolumeLevelStats sa = a.LevelStats(k), sb = b.LevelStats(k);
    EXPECT_EQ(sa.BricksBuilt, sb.BricksBuilt) << k;
    EXPECT_EQ(sa.ActiveBricks, sb.ActiveBricks) << k;
    EXPECT_EQ(sa.TileBricks, sb.TileBricks) << k;
    EXPECT_EQ(sa.VoxelsBuilt, sb.VoxelsBuilt) << k;
    EXPECT_EQ(sa.Bytes, sb.Bytes) << k;
  }
}

// The documented rule, computed voxel by voxel from the child level: the weighted mean over the
// active children; without any, their common value or else their weighted mean.
void ExpectLevelFollowsTheRule(const txk::VolumePyramid& p, int k, const std::vector<bool>& childActive,
  std::vector<bool>* parentActive)
{
  txk::VolumePyramid::Accessor child(p, k - 1), parent(p, k);
  const glm::ivec3 cd = child.Dims(), pd = parent.Dims();
  std::vector<txk::MipTaps> taps[3];
  for (int a = 0; a < 3; ++a)
    taps[a] = txk::MipAxisTaps(cd[a]);
  parentActive->assign(static_cast<std::size_t>(pd.x) * pd.y * pd.z, false);
  for (int z = 0; z < pd.z; ++z)
    for (int y = 0; y < pd.y; ++y)
      for (int x = 0; x < pd.x; ++x)
      {
        double sum = 0, weight = 0, all = 0, allWeight = 0;
        bool uniform = true;
        float first = 0;
        bool haveFirst = false;
        for (int dz = 0; dz < taps[2][z].Count; ++dz)
          for (int dy = 0; dy < taps[1][y].Count; ++dy)
            for (int dx = 0; dx < taps[0][x].Count; ++dx)
            {
              const int cx = taps[0][x].First + dx, cy = taps[1][y].First + dy, cz = taps[2][z].First + dz;
              const double w = taps[2][z].Weight[dz] * taps[1][y].Weight[dy] * taps[0][x].Weight[dx];
              const float v = child.Voxel(cx, cy, cz)[0];
              if (childActive[(static_cast<std::size_t>(cz) * cd.y + cy) * cd.x + cx])
              {
                sum += w * v;
                weight += w;
                continue;
              }
              all += w * v;
              allWeight += w;
              uniform = uniform && (!haveFirst || v == first);
              first = haveFirst ? first : v;
              haveFirst = true;
            }
        const float got = parent.Voxel(x, y, z)[0];
        (*parentActive)[(static_cast<std::size_t>(z) * pd.y + y) * pd.x + x] = weight > 0;
        const double expected = weight > 0 ? sum / weight : (uniform ? first : all / allWeight);
        ASSERT_NEAR(got, expected, 1e-6) << "level " << k << " at " << x << " " << y << " " << z;
        if (weight == 0 && uniform)
        {
          ASSERT_EQ(got, first); // exactly the shared value, no rounding
        }
      }
}
} // namespace

TEST(VolumePyramid, ThreadedBuildIsBitIdenticalToOneThreadAndToLazyBuilds)
{
  // Even sides (the in-place path) and odd ones (the gathering path), sparse with tiles and dense.
  for (const glm::ivec3 dims : { glm::ivec3(96, 80, 64), glm::ivec3(83, 71, 50) })
  {
    auto shell = LevelSetShell(dims, 3.0f);
    const txk::VolumePyramid one(shell), four(shell), lazy(shell);
    one.BuildLevel(one.NumberOfLevels() - 1, 1);
    four.BuildLevel(four.NumberOfLevels() - 1, 4);
    const std::vector<float> a = AllLevels(one), b = AllLevels(four), c = AllLevels(lazy);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << dims.x;
    EXPECT_EQ(std::memcmp(a.data(), c.data(), a.size() * sizeof(float)), 0) << dims.x;
    ExpectSameStats(one, four);
    EXPECT_GT(shell->NumberOfTileBricks(), 0u);
  }
  auto dense = Random({ 70, 64, 41 }, 3, 12);
  const txk::VolumePyramid one(dense), two(dense);
  one.BuildLevel(one.NumberOfLevels() - 1);
  two.BuildLevel(two.NumberOfLevels() - 1, 2);
  const std::vector<float> a = AllLevels(one), b = AllLevels(two);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  ExpectSameStats(one, two);
}

TEST(VolumePyramid, LevelSetInsideTilesStayInsideOnEveryLevel)
{
  auto shell = LevelSetShell({ 96, 96, 96 }, 3.0f);
  ASSERT_GT(shell->NumberOfTileBricks(), 0u);
  const txk::VolumePyramid p(shell);
  p.BuildLevel(p.NumberOfLevels() - 1, 2);
  // Every level follows the rule from its child level (level 0: active bricks are all active).
  std::vector<bool> active(96 * 96 * 96);
  for (int z = 0; z < 96; ++z)
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x)
        active[(static_cast<std::size_t>(z) * 96 + y) * 96 + x] = shell->IsBrickActive({ x / 8, y / 8, z / 8 });
  for (int k = 1; k < p.NumberOfLevels(); ++k)
  {
    std::vector<bool> parents;
    ExpectLevelFollowsTheRule(p, k, active, &parents);
    active = parents;
  }
  // The centre reads -background on every level where it is still inside the band's hole, the
  // corner +background; the interior is not stored.
  for (int k = 1; k <= 2; ++k)
  {
    txk::VolumePyramid::Accessor a(p, k);
    const int n = a.Dims().x;
    EXPECT_EQ(a.Voxel(n / 2, n / 2, n / 2)[0], -3.0f) << k;
    EXPECT_EQ(a.Voxel(0, 0, 0)[0], 3.0f) << k;
  }
  EXPECT_GT(p.LevelStats(1).TileBricks, 0u);
  EXPECT_LT(p.LevelStats(1).ActiveBricks, 6u * 6 * 6);
  // Trilinear at level 0 inside the hole: -background, as OpenVDB reads a level set's inside.
  txk::SparseVolume::Accessor a(*shell);
  float inside = 0.0f;
  txk::SampleTrilinear(a, txk::VolumeSampleOptions{}, { 47.3, 48.1, 47.9 }, &inside);
  EXPECT_EQ(inside, -3.0f);
}

TEST(VolumePyramid, ParentOverTilesOfDifferentValuesKeepsTheLevelMean)
{
  // 17 voxels along x (3-tap parents straddle bricks): tiles of 1 and 5, then the background 0.
  const float background = 0.0f, one = 1.0f, five = 5.0f;
  auto sparse = std::make_shared<txk::SparseVolume>(glm::ivec3(17, 8, 8), 1, &background);
  ASSERT_TRUE(sparse->SetTile({ 0, 0, 0 }, &one));
  ASSERT_TRUE(sparse->SetTile({ 1, 0, 0 }, &five));
  const txk::VolumePyramid p(sparse);
  txk::VolumePyramid::Accessor l1(p, 1);
  ASSERT_EQ(l1.Dims(), glm::ivec3(8, 4, 4));
  EXPECT_EQ(l1.Voxel(1, 2, 3)[0], 1.0f);                        // children 2..4: all 1
  EXPECT_NEAR(l1.Voxel(3, 0, 0)[0], (5 * 1 + 8 * 1 + 4 * 5) / 17.0, 1e-6); // children 6, 7 | 8
  EXPECT_EQ(l1.Voxel(5, 1, 1)[0], 5.0f);
  EXPECT_NEAR(l1.Voxel(7, 0, 0)[0], (1 * 5 + 8 * 5 + 8 * 0) / 17.0, 1e-6); // children 14, 15 | 16
  for (int k = 1; k < p.NumberOfLevels(); ++k)
  {
    EXPECT_NEAR(LevelMean(p, k, 0), LevelMean(p, 0, 0), 1e-6) << k;
  }
  EXPECT_EQ(p.LevelStats(1).ActiveBricks, 0u);
}
