// Accuracy of minified 3D texture lookups, and the 3D pyramid's build cost (printed, never tested).
//
// Scene: a coarse surface, a tilted plane through a volume texture sampled on a grid whose step is
// s voxels (s = 1 .. 16). Each sample's footprint is the cube of side s around it (the 3D analogue
// of a pixel's footprint). Reference: the box-filtered texture over that cube, supersampled with
// 8^3 trilinear level-0 lookups. Methods: nearest, trilinear (level 0) and the pyramid's
// MipTrilinear with d = s. Scores: RMS error and PSNR (peak = the texture's value range) over all
// samples. Textures: white noise (every frequency) and a 3D checker of 2-voxel cells.
//
// Then: build time and memory of the whole pyramid of a dense 256^3 grid and of a sparse shell
// (a sphere's narrow band of +-3 voxels, radius 100, in 256^3), on one thread; a query confined
// to one corner, to show what the lazy build spares; trilinear lookups/s on one thread.
//
// Usage: TxkVolumeAccuracy [--size N] [--quick]
#include "txk/VolumeFootprint.h"
#include "txk/VolumeMipSampler.h"
#include "txk/VolumePyramid.h"
#include "txk/VolumeSampler.h"

#include <ctime>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace
{

// The machine is shared: time this thread's CPU, not the wall clock.
struct Clock
{
  using time_point = double;
  static double now()
  {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }
};

double Seconds(double a, double b)
{
  return b - a;
}

std::shared_ptr<txk::DenseVolume> Noise(int n)
{
  auto v = std::make_shared<txk::DenseVolume>(glm::ivec3(n), 1);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        v->MutableVoxel(i, j, k)[0] = uni(rng);
  return v;
}

std::shared_ptr<txk::DenseVolume> Checker(int n)
{
  auto v = std::make_shared<txk::DenseVolume>(glm::ivec3(n), 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        v->MutableVoxel(i, j, k)[0] = ((i / 2 + j / 2 + k / 2) % 2) ? 1.0f : 0.0f;
  return v;
}

// Samples of a tilted plane through the volume's middle, step s voxels, inside [margin, n-margin).
std::vector<glm::dvec3> PlaneSamples(int n, double s)
{
  const glm::dvec3 centre(0.5 * (n - 1));
  const glm::dvec3 u = glm::normalize(glm::dvec3(1.0, 0.35, 0.2));
  const glm::dvec3 w = glm::normalize(glm::cross(u, glm::dvec3(0.1, 0.3, 1.0)));
  std::vector<glm::dvec3> samples;
  const double half = 0.3 * n;
  for (double a = -half; a <= half; a += s)
    for (double b = -half; b <= half; b += s)
      samples.push_back(centre + a * u + b * w + glm::dvec3(0.123, 0.456, 0.789));
  return samples;
}

void Accuracy(const char* name, std::shared_ptr<txk::DenseVolume> volume, bool quick)
{
  const int n = volume->Dims().x;
  const txk::VolumePyramid pyramid(volume);
  txk::VolumeMipSampler sampler(pyramid);
  txk::DenseVolume::Accessor level0(*volume);
  txk::VolumeSampleOptions tri;
  txk::VolumeSampleOptions nearest;
  nearest.Method = txk::VolumeFilter::Nearest;
  txk::VolumeSampleOptions mip;
  mip.Method = txk::VolumeFilter::MipTrilinear;
  std::printf("\n%s %d^3: RMS error (PSNR dB) against the %d^3-supersampled box over each sample's cube\n",
    name, n, 8);
  std::printf("%8s %10s %20s %20s %20s %20s\n", "step", "samples", "nearest", "trilinear", "pyramid",
    "pyramid bias +0.5");
  const int super = 8;
  for (double s : { 1.0, 2.0, 3.0, 4.0, 8.0, 16.0 })
  {
    const std::vector<glm::dvec3> samples = PlaneSamples(n, quick ? 2.0 * s : s);
    double err[4] = { 0, 0, 0, 0 };
    for (const glm::dvec3& x : samples)
    {
      double reference = 0.0;
      for (int c = 0; c < super; ++c)
        for (int b = 0; b < super; ++b)
          for (int a = 0; a < super; ++a)
          {
            const glm::dvec3 offset =
              (glm::dvec3(a, b, c) + 0.5) / static_cast<double>(super) - 0.5;
            float v;
            txk::SampleTrilinear(level0, tri, x + s * offset, &v);
            reference += v;
          }
      reference /= super * super * super;
      float got[4];
      txk::SampleNearest(level0, nearest, x, &got[0]);
      txk::SampleTrilinear(level0, tri, x, &got[1]);
      sampler.Sample(mip, x, s, &got[2]);
      txk::VolumeSampleOptions biased = mip;
      biased.LodBias = 0.5;
      sampler.Sample(biased, x, s, &got[3]);
      for (int m = 0; m < 4; ++m)
      {
        err[m] += (got[m] - reference) * (got[m] - reference);
      }
    }
    std::printf("%8.0f %10zu", s, samples.size());
    for (int m = 0; m < 4; ++m)
    {
      const double rms = std::sqrt(err[m] / samples.size());
      if (rms < 1e-6)
      {
        std::printf("   %9.4f (  exact )", rms); // both are the texture's local mean
        continue;
      }
      std::printf("   %9.4f (%5.1f dB)", rms, 20.0 * std::log10(1.0 / rms));
    }
    std::printf("\n");
  }
}

void ReportBuild(const char* name, const txk::VolumePyramid& pyramid, double seconds)
{
  std::printf("%s: %d levels, %.3f s CPU, %.2f MB built above level 0\n", name,
    pyramid.NumberOfLevels(), seconds, pyramid.BuiltBytes() / 1048576.0);
  for (int k = 0; k < pyramid.NumberOfLevels(); ++k)
  {
    const txk::VolumeLevelStats st = pyramid.LevelStats(k);
    std::printf("  level %d  %3d x %3d x %3d  bricks built %7zu  active %7zu  voxels %10zu  %9.2f MB\n",
      k, st.Dims.x, st.Dims.y, st.Dims.z, st.BricksBuilt, st.ActiveBricks,
      st.VoxelsBuilt, st.Bytes / 1048576.0);
  }
}

void Builds(int n)
{
  std::printf("\nPyramid builds, one thread (CPU time of this thread)\n");
  auto dense = Noise(n);
  {
    const txk::VolumePyramid pyramid(dense);
    const auto t0 = Clock::now();
    pyramid.BuildLevel(pyramid.NumberOfLevels() - 1);
    const auto t1 = Clock::now();
    ReportBuild(("dense " + std::to_string(n) + "^3").c_str(), pyramid, Seconds(t0, t1));
  }
  {
    // Lazy: MipTrilinear lookups confined to a corner of 1/8 of each side, footprints of 1 to 8
    // voxels (levels 0..3). Coarser levels cover the whole volume (the 1x1x1 level is its mean),
    // so lookups there need everything below them.
    const txk::VolumePyramid pyramid(dense);
    txk::VolumeMipSampler sampler(pyramid);
    txk::VolumeSampleOptions mip;
    mip.Method = txk::VolumeFilter::MipTrilinear;
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> corner(0.0, n / 8.0);
    std::uniform_real_distribution<double> lod(0.0, 3.0);
    const auto t0 = Clock::now();
    float v;
    for (int q = 0; q < 100000; ++q)
    {
      sampler.Sample(mip, glm::dvec3(corner(rng), corner(rng), corner(rng)), std::exp2(lod(rng)), &v);
    }
    const auto t1 = Clock::now();
    ReportBuild("dense, 100k lookups in one corner (1/512 of the volume), footprints 1-8 voxels", pyramid,
      Seconds(t0, t1));
  }
  // Sparse shell: the narrow band |r - R| <= 3 of a sphere, background 3 (a level set's outside).
  const float background = 3.0f;
  auto shell = std::make_shared<txk::SparseVolume>(glm::ivec3(n), 1, &background);
  const double c = 0.5 * n;
  const double radius = 100.0 * n / 256.0;
  for (int bz = 0; bz < txk::BrickCount(n); ++bz)
    for (int by = 0; by < txk::BrickCount(n); ++by)
      for (int bx = 0; bx < txk::BrickCount(n); ++bx)
      {
        const glm::dvec3 centre = glm::dvec3(bx, by, bz) * 8.0 + 3.5;
        const double r = glm::length(centre - c);
        if (std::fabs(r - radius) > 3.0 + 7.0)
        {
          continue;
        }
        bool any = false;
        std::vector<float> values(txk::BrickVoxels);
        for (int k = 0; k < 8; ++k)
          for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i)
            {
              const glm::dvec3 p(bx * 8 + i, by * 8 + j, bz * 8 + k);
              const double d = glm::length(p - c) - radius;
              const float v = static_cast<float>(std::max(-3.0, std::min(3.0, d)));
              values[txk::SparseVolume::VoxelInBrick(i, j, k)] = v;
              any = any || std::fabs(d) <= 3.0;
            }
        if (any)
        {
          std::memcpy(shell->ActivateBrick({ bx, by, bz }), values.data(), sizeof(float) * values.size());
        }
      }
  std::printf("sparse shell: %zu active bricks of %d, %.1f MB (dense would be %.1f MB)\n",
    shell->NumberOfActiveBricks(), txk::BrickCount(n) * txk::BrickCount(n) * txk::BrickCount(n),
    shell->MemoryBytes() / 1048576.0, static_cast<double>(n) * n * n * 4 / 1048576.0);
  {
    const txk::VolumePyramid pyramid(shell);
    const auto t0 = Clock::now();
    pyramid.BuildLevel(pyramid.NumberOfLevels() - 1);
    const auto t1 = Clock::now();
    ReportBuild("sparse shell", pyramid, Seconds(t0, t1));
  }

  // Lookups/s on one thread (the side-by-side comparison is TxkVolumeBenchmark's).
  txk::VolumeSampleOptions tri;
  const int count = 4000000;
  std::vector<glm::dvec3> random(count);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0.0, n - 1.0);
  for (glm::dvec3& p : random)
  {
    p = glm::dvec3(pos(rng), pos(rng), pos(rng));
  }
  {
    txk::DenseVolume::Accessor a(*dense);
    float sum = 0.0f, v;
    const auto t0 = Clock::now();
    for (const glm::dvec3& p : random)
    {
      txk::SampleTrilinear(a, tri, p, &v);
      sum += v;
    }
    const auto t1 = Clock::now();
    std::printf("dense trilinear, random order: %.1f M lookups/s (checksum %.1f)\n",
      count / Seconds(t0, t1) / 1e6, sum);
  }
  {
    // The practical limit: a plain contiguous-array trilinear loop (no wrap modes, no checks).
    const float* data = dense->Data();
    const std::size_t sy = n, sz = static_cast<std::size_t>(n) * n;
    float sum = 0.0f;
    const auto t0 = Clock::now();
    for (const glm::dvec3& p : random)
    {
      const int i = static_cast<int>(p.x), j = static_cast<int>(p.y), k = static_cast<int>(p.z);
      const float fx = static_cast<float>(p.x - i), fy = static_cast<float>(p.y - j),
                  fz = static_cast<float>(p.z - k);
      const int i1 = std::min(i + 1, n - 1), j1 = std::min(j + 1, n - 1), k1 = std::min(k + 1, n - 1);
      auto at = [&](int x, int y, int z) { return data[z * sz + y * sy + x]; };
      const float x00 = at(i, j, k) + fx * (at(i1, j, k) - at(i, j, k));
      const float x10 = at(i, j1, k) + fx * (at(i1, j1, k) - at(i, j1, k));
      const float x01 = at(i, j, k1) + fx * (at(i1, j, k1) - at(i, j, k1));
      const float x11 = at(i, j1, k1) + fx * (at(i1, j1, k1) - at(i, j1, k1));
      const float y0 = x00 + fy * (x10 - x00), y1 = x01 + fy * (x11 - x01);
      sum += y0 + fz * (y1 - y0);
    }
    const auto t1 = Clock::now();
    std::printf("plain contiguous loop, same points: %.1f M lookups/s (checksum %.1f)\n",
      count / Seconds(t0, t1) / 1e6, sum);
  }
  {
    // MipTrilinear on the built dense pyramid, footprints of 1 to 16 voxels (two levels each).
    const txk::VolumePyramid pyramid(dense);
    pyramid.BuildLevel(pyramid.NumberOfLevels() - 1);
    txk::VolumeMipSampler sampler(pyramid);
    txk::VolumeSampleOptions mip;
    mip.Method = txk::VolumeFilter::MipTrilinear;
    std::uniform_real_distribution<double> lod(0.0, 4.0);
    std::vector<double> widths(count);
    for (double& w : widths)
    {
      w = std::exp2(lod(rng));
    }
    float sum = 0.0f, v;
    const auto t0 = Clock::now();
    for (int q = 0; q < count; ++q)
    {
      sampler.Sample(mip, random[q], widths[q], &v);
      sum += v;
    }
    const auto t1 = Clock::now();
    std::printf("dense MipTrilinear (built pyramid), random order, footprints 1-16 voxels: %.1f M lookups/s (checksum %.1f)\n",
      count / Seconds(t0, t1) / 1e6, sum);
  }
  {
    txk::SparseVolume::Accessor a(*shell);
    float sum = 0.0f, v;
    const auto t0 = Clock::now();
    for (const glm::dvec3& p : random)
    {
      txk::SampleTrilinear(a, tri, p, &v);
      sum += v;
    }
    const auto t1 = Clock::now();
    std::printf("sparse shell trilinear, random order over the whole box: %.1f M lookups/s (checksum %.1f)\n",
      count / Seconds(t0, t1) / 1e6, sum);
  }
}

} // namespace

int main(int argc, char** argv)
{
  int n = 256;
  bool quick = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      n = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
  }
  Accuracy("white noise", Noise(quick ? 64 : 128), quick);
  Accuracy("3D checker of 2-voxel cells", Checker(quick ? 64 : 128), quick);
  Builds(n);
  return 0;
}
