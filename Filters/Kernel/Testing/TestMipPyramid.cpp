#include "txk/MipPyramid.h"

#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace
{

txk::TextureImage RandomImage(int w, int h, int c, unsigned seed)
{
  txk::TextureImage image(w, h, c);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int ch = 0; ch < c; ++ch)
      {
        image.Texel(x, y)[ch] = uni(rng);
      }
    }
  }
  return image;
}

double Mean(const txk::TextureImage& image, int ch)
{
  double sum = 0.0;
  for (int y = 0; y < image.Height(); ++y)
  {
    for (int x = 0; x < image.Width(); ++x)
    {
      sum += image.Texel(x, y)[ch];
    }
  }
  return sum / (static_cast<double>(image.Width()) * image.Height());
}

TEST(MipPyramid, LevelCountAndSizes)
{
  EXPECT_EQ(txk::MipLevelCount(1, 1), 1);
  EXPECT_EQ(txk::MipLevelCount(2, 2), 2);
  EXPECT_EQ(txk::MipLevelCount(256, 256), 9);
  EXPECT_EQ(txk::MipLevelCount(5, 3), 3);
  EXPECT_EQ(txk::MipLevelCount(7, 1), 3);
  EXPECT_EQ(txk::MipLevelCount(1, 8), 4);
  EXPECT_EQ(txk::MipLevelCount(1000, 3), 10);

  const txk::MipPyramid odd(RandomImage(5, 3, 1, 1));
  ASSERT_EQ(odd.NumberOfLevels(), 3);
  EXPECT_EQ(odd.LevelWidth(1), 2);
  EXPECT_EQ(odd.LevelHeight(1), 1);
  EXPECT_EQ(odd.LevelWidth(2), 1);
  EXPECT_EQ(odd.LevelHeight(2), 1);
  EXPECT_EQ(odd.NumberOfLevelsBuilt(), 1); // sizes are known without building

  const txk::MipPyramid column(RandomImage(1, 8, 2, 2));
  ASSERT_EQ(column.NumberOfLevels(), 4);
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_EQ(column.Level(k).Width(), 1);
    EXPECT_EQ(column.Level(k).Height(), 8 >> k);
    EXPECT_EQ(column.Level(k).Channels(), 2);
  }
  // Out-of-range levels are clamped.
  EXPECT_EQ(&column.Level(100), &column.Level(3));
  EXPECT_EQ(&column.Level(-3), &column.Level(0));
}

TEST(MipPyramid, PowerOfTwoParentIsTheAverageOfFourChildren)
{
  const txk::MipPyramid pyramid(RandomImage(16, 8, 3, 3));
  ASSERT_EQ(pyramid.NumberOfLevels(), 5);
  for (int k = 1; k < pyramid.NumberOfLevels(); ++k)
  {
    const txk::TextureImage& child = pyramid.Level(k - 1);
    const txk::TextureImage& parent = pyramid.Level(k);
    for (int y = 0; y < parent.Height(); ++y)
    {
      for (int x = 0; x < parent.Width(); ++x)
      {
        for (int ch = 0; ch < 3; ++ch)
        {
          const int y0 = child.Height() > 1 ? 2 * y : 0;
          const int y1 = child.Height() > 1 ? 2 * y + 1 : 0;
          const double expected = 0.25 *
            (double(child.Texel(2 * x, y0)[ch]) + child.Texel(2 * x + 1, y0)[ch] +
              child.Texel(2 * x, y1)[ch] + child.Texel(2 * x + 1, y1)[ch]);
          EXPECT_FLOAT_EQ(parent.Texel(x, y)[ch], static_cast<float>(expected));
        }
      }
    }
  }
}

TEST(MipPyramid, OddSizesUseTheThreeTapRule)
{
  // w = 3 (m = 1): weights 1/3, 1/3, 1/3.
  const float three[] = { 3.0f, 6.0f, 30.0f };
  const txk::MipPyramid p3(txk::TextureImage::FromFloat(three, 3, 1, 1));
  EXPECT_FLOAT_EQ(p3.Level(1).Texel(0, 0)[0], 13.0f);
  // w = 5 (m = 2): parent 0 = (2 x0 + 2 x1 + x2)/5, parent 1 = (x2 + 2 x3 + 2 x4)/5.
  const float five[] = { 1.0f, 2.0f, 4.0f, 8.0f, 16.0f };
  const txk::MipPyramid p5(txk::TextureImage::FromFloat(five, 5, 1, 1));
  ASSERT_EQ(p5.Level(1).Width(), 2);
  EXPECT_FLOAT_EQ(p5.Level(1).Texel(0, 0)[0], (2 * 1 + 2 * 2 + 4) / 5.0f);
  EXPECT_FLOAT_EQ(p5.Level(1).Texel(1, 0)[0], (4 + 2 * 8 + 2 * 16) / 5.0f);
  // Same rule along y for a column.
  const txk::MipPyramid p5y(txk::TextureImage::FromFloat(five, 1, 5, 1));
  EXPECT_FLOAT_EQ(p5y.Level(1).Texel(0, 1)[0], (4 + 2 * 8 + 2 * 16) / 5.0f);
}

TEST(MipPyramid, OddSizesPreserveTheMean)
{
  const int sizes[][2] = { { 5, 3 }, { 7, 1 }, { 1, 7 }, { 9, 7 }, { 13, 6 }, { 3, 3 } };
  unsigned seed = 10;
  for (const auto& size : sizes)
  {
    const txk::MipPyramid pyramid(RandomImage(size[0], size[1], 2, seed++));
    const double mean0 = Mean(pyramid.Level(0), 0);
    const double mean1 = Mean(pyramid.Level(0), 1);
    for (int k = 1; k < pyramid.NumberOfLevels(); ++k)
    {
      EXPECT_NEAR(Mean(pyramid.Level(k), 0), mean0, 1e-6) << size[0] << "x" << size[1] << " k=" << k;
      EXPECT_NEAR(Mean(pyramid.Level(k), 1), mean1, 1e-6) << size[0] << "x" << size[1] << " k=" << k;
    }
    const txk::TextureImage& top = pyramid.Level(pyramid.NumberOfLevels() - 1);
    EXPECT_EQ(top.Width(), 1);
    EXPECT_EQ(top.Height(), 1);
  }
}

TEST(MipPyramid, BuildsOnlyTheLevelsThatAreUsed)
{
  const txk::MipPyramid pyramid(RandomImage(64, 32, 4, 4));
  ASSERT_EQ(pyramid.NumberOfLevels(), 7);
  const std::size_t level0 = 64u * 32u * 4u * sizeof(float);
  EXPECT_EQ(pyramid.NumberOfLevelsBuilt(), 1);
  EXPECT_EQ(pyramid.MemoryBytes(), level0);
  pyramid.Level(0);
  EXPECT_EQ(pyramid.NumberOfLevelsBuilt(), 1);
  pyramid.Level(2); // needs level 1 too
  EXPECT_EQ(pyramid.NumberOfLevelsBuilt(), 3);
  EXPECT_EQ(pyramid.MemoryBytes(), level0 + level0 / 4 + level0 / 16);
  pyramid.Level(2);
  EXPECT_EQ(pyramid.NumberOfLevelsBuilt(), 3);
  pyramid.Level(6);
  EXPECT_EQ(pyramid.NumberOfLevelsBuilt(), 7);
  // 64x32, 32x16, 16x8, 8x4, 4x2, 2x1, 1x1 texels of 4 floats.
  EXPECT_EQ(pyramid.MemoryBytes(),
    (2048u + 512u + 128u + 32u + 8u + 2u + 1u) * 4u * sizeof(float));
}

TEST(MipPyramid, ConcurrentFirstUseGivesIdenticalLevels)
{
  const txk::MipPyramid serial(RandomImage(37, 23, 3, 5));
  std::vector<std::vector<float>> expected;
  for (int k = 0; k < serial.NumberOfLevels(); ++k)
  {
    const txk::TextureImage& level = serial.Level(k);
    expected.emplace_back(level.Data(),
      level.Data() + static_cast<std::size_t>(level.Width()) * level.Height() * level.Channels());
  }
  for (int trial = 0; trial < 20; ++trial)
  {
    const txk::MipPyramid shared(RandomImage(37, 23, 3, 5));
    std::atomic<int> ready{ 0 };
    constexpr int threads = 6;
    std::vector<const txk::TextureImage*> seen(threads * shared.NumberOfLevels());
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
    {
      pool.emplace_back([&, t] {
        ready.fetch_add(1);
        while (ready.load() < threads)
        {
        }
        // Half the threads go coarse-first, the others fine-first.
        const int n = shared.NumberOfLevels();
        for (int i = 0; i < n; ++i)
        {
          const int k = t % 2 ? n - 1 - i : i;
          seen[t * n + k] = &shared.Level(k);
        }
      });
    }
    for (auto& thread : pool)
    {
      thread.join();
    }
    const int n = shared.NumberOfLevels();
    EXPECT_EQ(shared.NumberOfLevelsBuilt(), n);
    for (int k = 0; k < n; ++k)
    {
      for (int t = 1; t < threads; ++t)
      {
        EXPECT_EQ(seen[t * n + k], seen[k]); // one build per level
      }
      const txk::TextureImage& level = shared.Level(k);
      const std::vector<float> got(level.Data(), level.Data() + expected[k].size());
      EXPECT_EQ(got, expected[k]) << "level " << k;
    }
  }
}

// Equal sizes, channels and texels.
void ExpectSameImage(const txk::TextureImage& a, const txk::TextureImage& b)
{
  ASSERT_EQ(a.Width(), b.Width());
  ASSERT_EQ(a.Height(), b.Height());
  ASSERT_EQ(a.Channels(), b.Channels());
  const std::size_t n = static_cast<std::size_t>(a.Width()) * a.Height() * a.Channels();
  EXPECT_EQ(std::vector<float>(a.Data(), a.Data() + n), std::vector<float>(b.Data(), b.Data() + n));
}

TEST(MipPyramid, GivenLevelsAreKeptAndTheRestBuiltFromTheLast)
{
  // Level 1 deliberately is not the average of level 0: it must be used as given, and level 2 must
  // be built from it, not from level 0.
  const txk::TextureImage level0 = RandomImage(8, 4, 3, 20);
  const txk::TextureImage level1 = RandomImage(4, 2, 3, 21);
  std::string error;
  auto pyramid = txk::MipPyramid::FromLevels({ level0, level1 }, &error);
  ASSERT_TRUE(pyramid) << error;
  EXPECT_EQ(pyramid->NumberOfLevels(), 4);
  EXPECT_EQ(pyramid->NumberOfLevelsBuilt(), 2);
  EXPECT_EQ(pyramid->MemoryBytes(), (32u + 8u) * 3u * sizeof(float));
  ExpectSameImage(pyramid->Level(0), level0);
  ExpectSameImage(pyramid->Level(1), level1);
  EXPECT_EQ(pyramid->NumberOfLevelsBuilt(), 2);
  const txk::MipPyramid fromLevel1(level1);
  ExpectSameImage(pyramid->Level(2), fromLevel1.Level(1));
  ExpectSameImage(pyramid->Level(3), fromLevel1.Level(2));
  EXPECT_EQ(pyramid->NumberOfLevelsBuilt(), 4);
}

TEST(MipPyramid, AFullChainOfGivenLevelsBuildsNothing)
{
  // Odd sizes: 5x3 -> 2x1 -> 1x1, the floor halving of the rule.
  const txk::MipPyramid built(RandomImage(5, 3, 2, 22));
  std::vector<txk::TextureImage> levels;
  for (int k = 0; k < built.NumberOfLevels(); ++k)
  {
    levels.push_back(built.Level(k));
  }
  auto given = txk::MipPyramid::FromLevels(levels);
  ASSERT_TRUE(given);
  EXPECT_EQ(given->NumberOfLevels(), 3);
  EXPECT_EQ(given->NumberOfLevelsBuilt(), 3);
  EXPECT_EQ(given->MemoryBytes(), built.MemoryBytes());
  for (int k = 0; k < 3; ++k)
  {
    ExpectSameImage(given->Level(k), built.Level(k));
  }
  // A 1x1 image is a complete pyramid of one level.
  auto single = txk::MipPyramid::FromLevels({ RandomImage(1, 1, 4, 23) });
  ASSERT_TRUE(single);
  EXPECT_EQ(single->NumberOfLevels(), 1);
}

TEST(MipPyramid, InconsistentLevelsAreRefused)
{
  std::string error;
  EXPECT_FALSE(txk::MipPyramid::FromLevels({}, &error));
  EXPECT_NE(error.find("no mip levels"), std::string::npos) << error;

  // Rounding up instead of down (5x3 -> 3x2) is not the documented size.
  error.clear();
  EXPECT_FALSE(txk::MipPyramid::FromLevels({ RandomImage(5, 3, 1, 24), RandomImage(3, 2, 1, 25) }, &error));
  EXPECT_NE(error.find("must be 2 x 1"), std::string::npos) << error;

  // A skipped level.
  error.clear();
  EXPECT_FALSE(txk::MipPyramid::FromLevels({ RandomImage(16, 16, 1, 26), RandomImage(4, 4, 1, 27) }, &error));
  EXPECT_NE(error.find("level 1 is 4 x 4"), std::string::npos) << error;

  // Different channel counts.
  error.clear();
  EXPECT_FALSE(txk::MipPyramid::FromLevels({ RandomImage(4, 4, 3, 28), RandomImage(2, 2, 4, 29) }, &error));
  EXPECT_NE(error.find("channels"), std::string::npos) << error;

  // More levels than there are down to 1x1.
  error.clear();
  EXPECT_FALSE(txk::MipPyramid::FromLevels(
    { RandomImage(2, 1, 1, 30), RandomImage(1, 1, 1, 31), RandomImage(1, 1, 1, 32) }, &error));
  EXPECT_NE(error.find("has 2"), std::string::npos) << error;
}

} // namespace
