// ProvedInjective, the flattening check's quick path, and ProvedOverlapFree, the pair search's
// (internal pieces of ComputeAtlas).
#include "AtlasInternal.h"
#include "ZigzagStrip.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

// A flattened chart: uv per point, counter-clockwise triangles, and its boundary half-edges
// (those whose reverse no triangle has), as ScaleAndCheck gets them from IsDisk.
struct Chart
{
  std::vector<double> UV;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::vector<std::int32_t> Starts, Ends;

  std::int32_t Add(double u, double v)
  {
    this->UV.push_back(u);
    this->UV.push_back(v);
    return static_cast<std::int32_t>(this->UV.size() / 2) - 1;
  }

  void FindBoundary()
  {
    std::map<std::pair<std::int32_t, std::int32_t>, int> directed;
    for (const auto& t : this->Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        ++directed[{ t[k], t[(k + 1) % 3] }];
      }
    }
    this->Starts.clear();
    this->Ends.clear();
    for (const auto& entry : directed)
    {
      if (!directed.count({ entry.first.second, entry.first.first }))
      {
        this->Starts.push_back(entry.first.first);
        this->Ends.push_back(entry.first.second);
      }
    }
  }

  bool Proved() const
  {
    return txk::atlas::ProvedInjective(
      this->UV.data(), this->Triangles.data(), this->Triangles.size(), this->Starts, this->Ends);
  }

  txk::SeamIndex Overlaps() const
  {
    std::vector<txk::SeamIndex> flat;
    for (const auto& t : this->Triangles)
    {
      flat.push_back(t[0]);
      flat.push_back(t[1]);
      flat.push_back(t[2]);
    }
    // The pair search alone, not the proofs it starts with: the reference.
    return txk::atlas::SearchOverlaps(this->UV.data(),
      static_cast<txk::SeamIndex>(this->Triangles.size()), flat.data(), nullptr);
  }
};

// A grid of across x around cells, two triangles each, counter-clockwise in (i, j), with point
// (i, j) at place(i, j) (an array of u and v).
template <typename Place>
Chart GridOf(int across, int around, const Place& place)
{
  Chart chart;
  for (int j = 0; j <= around; ++j)
  {
    for (int i = 0; i <= across; ++i)
    {
      const std::array<double, 2> uv = place(i, j);
      chart.Add(uv[0], uv[1]);
    }
  }
  auto id = [across](int i, int j) { return static_cast<std::int32_t>(j * (across + 1) + i); };
  for (int j = 0; j < around; ++j)
  {
    for (int i = 0; i < across; ++i)
    {
      chart.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      chart.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  chart.FindBoundary();
  return chart;
}

// An n x n grid of unit squares at an offset.
Chart Grid(int n, double offsetU = 0.0, double offsetV = 0.0)
{
  return GridOf(n, n, [=](int i, int j) { return std::array<double, 2>{ offsetU + i, offsetV + j }; });
}

// A fan of positive wedges around a hub whose rim turns `turns` times outwards (a spiral).
Chart Spiral(double turns, int wedges)
{
  Chart chart;
  const std::int32_t hub = chart.Add(0.0, 0.0);
  for (int k = 0; k <= wedges; ++k)
  {
    const double angle = 2.0 * Pi * turns * k / wedges;
    const double radius = 1.0 + static_cast<double>(k) / wedges;
    chart.Add(radius * std::cos(angle), radius * std::sin(angle));
  }
  for (int k = 0; k < wedges; ++k)
  {
    chart.Triangles.push_back({ hub, hub + 1 + k, hub + 2 + k });
  }
  chart.FindBoundary();
  return chart;
}

TEST(AtlasInjective, GridsAreProvedAtEveryOffset)
{
  // Straight sides: consecutive boundary edges along one line go on along it.
  for (const double offset : { 0.0, -3.5, 1e7, 1e12, -1e15 })
  {
    const Chart grid = Grid(6, offset, 0.5 * offset);
    EXPECT_TRUE(grid.Proved()) << offset;
  }
  // Tiny and huge charts: the rounding bounds are relative.
  for (const double scale : { 1e-100, 1e-30, 1e30, 1e100 })
  {
    Chart grid = Grid(4);
    for (double& x : grid.UV)
    {
      x *= scale;
    }
    EXPECT_TRUE(grid.Proved()) << scale;
  }
  Chart single;
  single.Add(0, 0);
  single.Add(1, 0);
  single.Add(0, 1);
  single.Triangles.push_back({ 0, 1, 2 });
  single.FindBoundary();
  EXPECT_TRUE(single.Proved());
}

TEST(AtlasInjective, OverlapsAreNeverProved)
{
  // Every wedge positive, yet past one turn the rim crosses the fan's last side: no proof,
  // and the pair search finds the overlaps.
  const Chart spiral = Spiral(1.5, 48);
  EXPECT_FALSE(spiral.Proved());
  EXPECT_GT(spiral.Overlaps(), 0);
  // Under one turn the same fan is proved.
  const Chart open = Spiral(0.9, 48);
  EXPECT_TRUE(open.Proved());
  EXPECT_EQ(open.Overlaps(), 0);
  // A flipped triangle, and a triangle squashed to a line: no proof.
  Chart flipped = Grid(3);
  std::swap(flipped.Triangles[4][1], flipped.Triangles[4][2]);
  EXPECT_FALSE(flipped.Proved());
  Chart flat = Grid(3);
  flat.UV[2 * 5] = 0.5; // point (1, 1) onto the side from (0, 0) to (1, 0)
  flat.UV[2 * 5 + 1] = 0.0;
  EXPECT_FALSE(flat.Proved());
}

// A regular polygon of up to 20,000 sides fanned from one corner: consecutive boundary edges
// turn by as little as 3e-4 rad, the triangles are slivers around a hub of 20,000, and the
// sweep sees the nearly vertical edges at the polygon's left and right ends together. All are
// proved.
TEST(AtlasInjective, LargeRegularPolygonsAreProved)
{
  for (const int n : { 100, 1000, 20000 })
  {
    Chart chart;
    for (int k = 0; k < n; ++k)
    {
      chart.Add(std::cos(2.0 * Pi * k / n), std::sin(2.0 * Pi * k / n));
    }
    for (int k = 1; k + 1 < n; ++k)
    {
      chart.Triangles.push_back({ 0, k, k + 1 });
    }
    chart.FindBoundary();
    EXPECT_TRUE(chart.Proved()) << n;
    if (n <= 1000)
    {
      EXPECT_EQ(chart.Overlaps(), 0) << n;
    }
  }
}

TEST(AtlasInjective, TouchingBoundariesAreNotProved)
{
  // A fan of one full turn whose last rim point is its first: the chart touches itself along
  // the fan's first side. Touching is not overlapping, but it is no simple loop, so the pair
  // search decides.
  Chart pinched;
  const std::int32_t hub = pinched.Add(0.0, 0.0);
  const int wedges = 12;
  for (int k = 0; k <= wedges; ++k)
  {
    const double angle = 2.0 * Pi * k / wedges;
    pinched.Add(std::cos(angle), std::sin(angle));
  }
  for (int k = 0; k < wedges; ++k)
  {
    pinched.Triangles.push_back({ hub, hub + 1 + k, hub + 2 + k });
  }
  pinched.FindBoundary();
  // cos and sin of 2 pi leave the last rim point 2.4e-16 below the first: a gap that narrow is
  // still a gap, and the tests decide it exactly.
  EXPECT_TRUE(pinched.Proved());
  EXPECT_EQ(pinched.Overlaps(), 0);
  pinched.UV[2 * (hub + 1 + wedges)] = pinched.UV[2 * (hub + 1)];
  pinched.UV[2 * (hub + 1 + wedges) + 1] = pinched.UV[2 * (hub + 1) + 1];
  EXPECT_FALSE(pinched.Proved());
  EXPECT_EQ(pinched.Overlaps(), 0);
}

// The proof holds wherever it is given. Annuli sectors turned through up to one and a half
// turns, their radius growing with the angle by up to twice their width: past one turn some
// overlap themselves without a single flipped triangle, others wind outwards clear of
// themselves. Every proved one is free of overlaps by the pair search, and the test sees both
// kinds past one turn.
TEST(AtlasInjective, ProvedChartsHaveNoOverlaps)
{
  std::mt19937_64 random(20261225);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int overlappingUnflipped = 0, provedPastOneTurn = 0, provedUnderOneTurn = 0, underOneTurn = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const double span = 2.0 * Pi * (0.3 + 1.2 * unit(random));
    const double width = 0.2 + 0.8 * unit(random);
    const double growth = 2.0 * width * unit(random) / (2.0 * Pi);
    const int across = 2 + static_cast<int>(4 * unit(random));
    const int around = 24 + static_cast<int>(72 * unit(random));
    // The grid bent round the origin: i across the band, j along the angle.
    const Chart chart = GridOf(across, around, [&](int i, int j) {
      const double angle = span * j / around;
      const double radius = 1.0 + width * i / across + growth * angle;
      return std::array<double, 2>{ radius * std::cos(angle), radius * std::sin(angle) };
    });
    bool flipped = false;
    for (const auto& t : chart.Triangles)
    {
      const double* a = &chart.UV[2 * t[0]];
      const double* b = &chart.UV[2 * t[1]];
      const double* c = &chart.UV[2 * t[2]];
      flipped |= !((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0.0);
    }
    ASSERT_FALSE(flipped) << trial; // the bend keeps every triangle counter-clockwise
    const bool proved = chart.Proved();
    const txk::SeamIndex overlaps = chart.Overlaps();
    if (proved)
    {
      EXPECT_EQ(overlaps, 0) << trial;
    }
    overlappingUnflipped += overlaps > 0 ? 1 : 0;
    provedPastOneTurn += proved && span > 2.0 * Pi ? 1 : 0;
    underOneTurn += span < 1.9 * Pi ? 1 : 0;
    provedUnderOneTurn += proved && span < 1.9 * Pi ? 1 : 0;
  }
  EXPECT_GT(overlappingUnflipped, 20);
  EXPECT_GT(provedPastOneTurn, 20);
  EXPECT_EQ(provedUnderOneTurn, underOneTurn); // short of a turn, every sector is simple
}

// Triangles of several charts in one index space (as EvaluateAtlas gets them), for
// ProvedOverlapFree.
struct Scene
{
  std::vector<double> UV;
  std::vector<txk::SeamIndex> Triangles;

  // Adds a chart's points and triangles, its uv moved through `place`.
  template <typename Place>
  void Add(const Chart& chart, const Place& place)
  {
    const auto base = static_cast<txk::SeamIndex>(this->UV.size() / 2);
    for (std::size_t i = 0; i < chart.UV.size(); i += 2)
    {
      const std::array<double, 2> uv = place(chart.UV[i], chart.UV[i + 1]);
      this->UV.push_back(uv[0]);
      this->UV.push_back(uv[1]);
    }
    for (const auto& t : chart.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Triangles.push_back(base + t[k]);
      }
    }
  }
  void Add(const Chart& chart)
  {
    this->Add(chart, [](double u, double v) { return std::array<double, 2>{ u, v }; });
  }

  txk::SeamIndex Count() const { return static_cast<txk::SeamIndex>(this->Triangles.size() / 3); }
  bool Proved() const
  {
    return txk::atlas::ProvedOverlapFree(this->UV.data(), this->Count(), this->Triangles.data());
  }
  // Every pair tested (the reference; small scenes only).
  int PairsThatIntersect() const
  {
    int pairs = 0;
    for (txk::SeamIndex a = 0; a < this->Count(); ++a)
    {
      for (txk::SeamIndex b = a + 1; b < this->Count(); ++b)
      {
        pairs += txk::atlas::InteriorsIntersect(
                   this->UV.data(), &this->Triangles[3 * a], &this->Triangles[3 * b])
          ? 1
          : 0;
      }
    }
    return pairs;
  }
};

// A ring of `around` quads between radii inner and outer about (cu, cv), counter-clockwise:
// one chart with two boundary loops, the hole's running clockwise.
Chart Annulus(double inner, double outer, int around, double cu = 0.0, double cv = 0.0)
{
  return GridOf(around, 1, [=](int i, int j) {
    const double angle = 2.0 * Pi * (i % around) / around;
    const double radius = j == 0 ? outer : inner;
    return std::array<double, 2>{ cu + radius * std::cos(angle), cv + radius * std::sin(angle) };
  });
}

TEST(AtlasInjective, ChartsSideBySideAndNestedInHolesAreProved)
{
  // An annulus alone: its hole winds clockwise, so the hole has winding 0, not 2.
  // GridOf's last column repeats the first one's place with its own points: weld them.
  auto ring = [](double inner, double outer, double cu, double cv) {
    const int around = 24;
    Chart chart = Annulus(inner, outer, around, cu, cv);
    for (auto& t : chart.Triangles)
    {
      for (auto& p : t)
      {
        const int i = p % (around + 1), j = p / (around + 1);
        p = j * (around + 1) + (i == around ? 0 : i);
      }
    }
    return chart;
  };
  Scene annulus;
  annulus.Add(ring(1.0, 2.0, 0.0, 0.0));
  EXPECT_TRUE(annulus.Proved());
  EXPECT_EQ(annulus.PairsThatIntersect(), 0);
  // A chart in the hole: the three loops nest with windings 1, 0, 1.
  Scene nested = annulus;
  nested.Add(Grid(2),
    [](double u, double v) { return std::array<double, 2>{ 0.3 * u - 0.3, 0.3 * v - 0.3 }; });
  EXPECT_TRUE(nested.Proved());
  EXPECT_EQ(nested.PairsThatIntersect(), 0);
  // The same chart on the ring itself overlaps it: winding 2 inside it.
  Scene onTheRing = annulus;
  onTheRing.Add(Grid(2),
    [](double u, double v) { return std::array<double, 2>{ 0.1 * u + 1.4, 0.1 * v - 0.1 }; });
  EXPECT_FALSE(onTheRing.Proved());
  EXPECT_GT(onTheRing.PairsThatIntersect(), 0);
  // Charts side by side, and a ring apart from both.
  Scene apart;
  apart.Add(Grid(3));
  apart.Add(Grid(3), [](double u, double v) { return std::array<double, 2>{ u + 3.5, v + 0.25 }; });
  apart.Add(ring(0.2, 0.4, 5.0, 5.0));
  EXPECT_TRUE(apart.Proved());
  EXPECT_EQ(apart.PairsThatIntersect(), 0);
  // Touching charts (a shared corner place, two points) are left to the pair search.
  Scene touching;
  touching.Add(Grid(2));
  touching.Add(
    Grid(2), [](double u, double v) { return std::array<double, 2>{ u + 2.0, v + 2.0 }; });
  EXPECT_FALSE(touching.Proved());
  EXPECT_EQ(touching.PairsThatIntersect(), 0);
  // A chart wholly inside another (boundaries apart): winding 2.
  Scene inside;
  inside.Add(Grid(4));
  inside.Add(Grid(1),
    [](double u, double v) { return std::array<double, 2>{ 0.5 * u + 1.2, 0.5 * v + 1.3 }; });
  EXPECT_FALSE(inside.Proved());
  EXPECT_GT(inside.PairsThatIntersect(), 0);
  // The same triangle twice: its edges are used twice in one direction.
  Scene twice;
  twice.Add(Grid(1));
  twice.Triangles.insert(
    twice.Triangles.end(), twice.Triangles.begin(), twice.Triangles.begin() + 3);
  EXPECT_FALSE(twice.Proved());
}

// The proof holds wherever it is given: random scenes of up to four small charts (grids and
// rings, moved, scaled and turned at random, their inner points jittered so that some fold
// over), many of them overlapping, touching or nested. Every scene proved has no pair that the
// pair test finds, and most scenes without one are proved.
TEST(AtlasInjective, ProvedScenesHaveNoIntersectingPair)
{
  std::mt19937_64 random(20261225);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int proved = 0, clear = 0, provedClear = 0;
  for (int trial = 0; trial < 600; ++trial)
  {
    Scene scene;
    const int charts = 1 + static_cast<int>(4 * unit(random));
    for (int c = 0; c < charts; ++c)
    {
      Chart chart = unit(random) < 0.7 ? Grid(2 + static_cast<int>(3 * unit(random)))
                                       : Annulus(1.0, 2.0, 8 + static_cast<int>(8 * unit(random)));
      const double jitter = 0.45 * unit(random);
      for (double& x : chart.UV)
      {
        x += jitter * (unit(random) - 0.5);
      }
      const double angle = 2.0 * Pi * unit(random), size = 0.2 + unit(random);
      const double du = 6.0 * unit(random), dv = 6.0 * unit(random);
      scene.Add(chart, [&](double u, double v) {
        return std::array<double, 2>{ du + size * (std::cos(angle) * u - std::sin(angle) * v),
          dv + size * (std::sin(angle) * u + std::cos(angle) * v) };
      });
    }
    const bool isProved = scene.Proved();
    const int pairs = scene.PairsThatIntersect();
    if (isProved)
    {
      EXPECT_EQ(pairs, 0) << trial;
    }
    proved += isProved ? 1 : 0;
    clear += pairs == 0 ? 1 : 0;
    provedClear += isProved && pairs == 0 ? 1 : 0;
  }
  std::printf(
    "600 scenes: %d without an intersecting pair, %d of them proved\n", clear, provedClear);
  EXPECT_EQ(proved, provedClear);
  EXPECT_GT(600 - clear, 100); // many scenes overlap
  EXPECT_GT(provedClear, clear / 2);
}

// A disc of long slivers side by side (a strip zigzagging across a regular polygon), the pair
// search's worst case: its cells each hold about the square root of n slivers. The proof takes
// a time that grows with n log n (about 0.1 s for 200,000 triangles here; the pair search
// would test about 10^10 pairs).
TEST(AtlasInjective, SliverDiscsAreProvedQuickly)
{
  for (const int n : { 1000, 200000 })
  {
    Scene disc;
    for (int k = 0; k < n; ++k)
    {
      disc.UV.push_back(std::cos(2.0 * Pi * k / n));
      disc.UV.push_back(std::sin(2.0 * Pi * k / n));
    }
    for (const auto& t : txktest::ZigzagStrip(n))
    {
      disc.Triangles.insert(disc.Triangles.end(), t.begin(), t.end());
    }
    ASSERT_EQ(disc.Count(), n - 2);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(disc.Proved()) << n;
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (n <= 1000)
    {
      EXPECT_EQ(disc.PairsThatIntersect(), 0);
    }
    std::printf("sliver disc of %d triangles proved in %.3f s\n", n, seconds);
  }
}

} // namespace
