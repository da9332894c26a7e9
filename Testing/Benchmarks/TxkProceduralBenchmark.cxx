// TxkProceduralBenchmark: aliasing and cost of Texkit's procedural solid textures, point-sampled,
// band-limited and supersampled, against a heavily supersampled reference.
//
// Build Release, then run (about a minute on 2 cores at the default size):
//   ninja -C build TxkProceduralBenchmark && build/bin/TxkProceduralBenchmark --csv procedural.csv
// Options: --size N (pixels per image side, default 256), --reference K (K x K stratified
// samples per pixel for the reference, default 16), --threads T (reference only, default 2),
// --repeat R (timed runs, median reported, default 3), --csv FILE.
//
// Scene: the grazing-plane view of the texture benchmarks — a pinhole camera 1 unit above the
// plane z = 0, pitch −10°, 60° field of view — with the texture evaluated at the hit point
// (object space = the plane, so every sample is a solid-texture lookup). The pixel footprint is
// the longer of the two pixel edges projected onto the plane (ray differentials by exact ray
// casts through the pixel's edge midpoints). Pixels whose area reaches the horizon are excluded.
// Patterns: "fbm" (8 octaves, frequency 4, gain 0.5, grey = ½ + 2·fBm) and "marble" (default
// marble colours, 4 stripes per unit, turbulence 6 octaves). Methods:
//   point        one sample at the pixel centre, footprint 0 (what a shader without filtering does)
//   band-limited one sample at the pixel centre with the pixel footprint (octaves, stripes fade)
//   band sqrt-area the same with the footprint sqrt(projected pixel area) instead of the longer
//                edge (the isotropic footprint of a grazing pixel is a compromise either way)
//   band half-fp the longer edge halved: moves the fade from 4..2 to 2..1 footprints per
//                wavelength (closer to what a one-pixel box still passes)
//   super 2x2    4 stratified point samples per pixel, box-averaged
//   super 4x4    16 samples
// Reference: K x K stratified (jittered, different jitter from the supersampling methods) point
// samples per pixel, box-averaged: the pixel-box filtered texture. Scores: PSNR (peak 1) and RMS
// over all ground pixels and over the "minified" ones (footprint above the finest octave's
// wavelength, where point sampling can alias). Timing: ns per pixel, one thread, median of R runs.
// Timings are never asserted; the bench-smoke test only checks that a tiny run works.
#include "txk/FractalNoise.h"
#include "txk/GradientNoise.h"
#include "txk/SolidPatterns.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace
{

struct Options
{
  int Size = 256;
  int Reference = 16;
  int Threads = 2;
  int Repeat = 3;
  std::string Csv;
};

struct Camera
{
  int Size = 256;
  glm::dvec3 Eye{ 0.0, 0.0, 1.0 };
  glm::dvec3 Forward, Right, Up;
  double TanHalf = std::tan(30.0 * 3.14159265358979323846 / 180.0);

  explicit Camera(int size)
    : Size(size)
  {
    const double pitch = -10.0 * 3.14159265358979323846 / 180.0;
    this->Forward = { 0.0, std::cos(pitch), std::sin(pitch) };
    this->Right = { 1.0, 0.0, 0.0 };
    this->Up = glm::cross(this->Right, this->Forward);
  }

  // Hit point on z = 0 of the ray through pixel coordinates (x, y) (0..Size, y down); false for sky.
  bool Hit(double x, double y, glm::dvec3& p) const
  {
    const double sx = (2.0 * x / this->Size - 1.0) * this->TanHalf;
    const double sy = (1.0 - 2.0 * y / this->Size) * this->TanHalf;
    const glm::dvec3 d = this->Forward + sx * this->Right + sy * this->Up;
    if (!(d.z < -1e-9))
    {
      return false;
    }
    const double t = -this->Eye.z / d.z;
    if (t > 1e4)
    {
      return false;
    }
    p = this->Eye + t * d;
    return true;
  }
};

struct Pixel
{
  int X, Y;
  glm::dvec3 Centre;
  double Footprint;     // the longer projected pixel edge
  double AreaFootprint; // sqrt of the projected pixel's area (sharper, aliases a little along the long axis)
};

// Ground pixels: all four corners hit the plane.
std::vector<Pixel> GroundPixels(const Camera& camera)
{
  std::vector<Pixel> pixels;
  for (int y = 0; y < camera.Size; ++y)
  {
    for (int x = 0; x < camera.Size; ++x)
    {
      glm::dvec3 c, l, r, t, b, corner;
      bool ok = camera.Hit(x + 0.5, y + 0.5, c) && camera.Hit(x, y + 0.5, l) &&
        camera.Hit(x + 1.0, y + 0.5, r) && camera.Hit(x + 0.5, y, t) && camera.Hit(x + 0.5, y + 1.0, b);
      ok = ok && camera.Hit(x, y, corner) && camera.Hit(x + 1.0, y, corner);
      if (ok)
      {
        pixels.push_back({ x, y, c, std::max(glm::length(r - l), glm::length(b - t)),
          std::sqrt(glm::length(glm::cross(r - l, b - t))) });
      }
    }
  }
  return pixels;
}

using Shader = std::function<glm::dvec3(const glm::dvec3&, double)>;

struct Pattern
{
  std::string Name;
  Shader Shade;
  double FinestWavelength;
};

glm::dvec3 Supersample(const Camera& camera, const Pixel& px, int k, std::mt19937_64& rng, const Shader& shade)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  glm::dvec3 sum(0.0);
  int n = 0;
  for (int j = 0; j < k; ++j)
  {
    for (int i = 0; i < k; ++i)
    {
      glm::dvec3 p;
      if (camera.Hit(px.X + (i + u(rng)) / k, px.Y + (j + u(rng)) / k, p))
      {
        sum += shade(p, 0.0);
        ++n;
      }
    }
  }
  return n ? sum / double(n) : glm::dvec3(0.0);
}

struct Score
{
  double PsnrAll = 0, RmsAll = 0, PsnrMinified = 0, RmsMinified = 0;
  std::size_t Minified = 0;
};

Score Compare(const std::vector<glm::dvec3>& image, const std::vector<glm::dvec3>& reference,
  const std::vector<Pixel>& pixels, double finest)
{
  double all = 0.0, minified = 0.0;
  std::size_t minifiedCount = 0;
  for (std::size_t k = 0; k < pixels.size(); ++k)
  {
    const glm::dvec3 d = image[k] - reference[k];
    const double e = glm::dot(d, d) / 3.0;
    all += e;
    if (pixels[k].Footprint > finest)
    {
      minified += e;
      ++minifiedCount;
    }
  }
  Score s;
  all /= std::max<std::size_t>(pixels.size(), 1);
  minified /= std::max<std::size_t>(minifiedCount, 1);
  s.RmsAll = std::sqrt(all);
  s.RmsMinified = std::sqrt(minified);
  s.PsnrAll = -10.0 * std::log10(std::max(all, 1e-30));
  s.PsnrMinified = -10.0 * std::log10(std::max(minified, 1e-30));
  s.Minified = minifiedCount;
  return s;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int ParseInt(const char* text, const char* name)
{
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (!end || *end || value <= 0 || value > 100000)
  {
    std::fprintf(stderr, "Bad value for %s: %s\n", name, text);
    std::exit(2);
  }
  return static_cast<int>(value);
}

} // namespace

int main(int argc, char** argv)
{
  Options options;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    auto next = [&]() -> const char* {
      if (a + 1 >= argc)
      {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--size")
      options.Size = ParseInt(next(), "--size");
    else if (arg == "--reference")
      options.Reference = ParseInt(next(), "--reference");
    else if (arg == "--threads")
      options.Threads = ParseInt(next(), "--threads");
    else if (arg == "--repeat")
      options.Repeat = ParseInt(next(), "--repeat");
    else if (arg == "--csv")
      options.Csv = next();
    else
    {
      std::fprintf(stderr, "Unknown option %s (see the comment at the top of the source)\n", arg.c_str());
      return 2;
    }
  }

  const txk::FractalNoise fbm(7, { 8, 2.0, 0.5, 4.0 });
  const txk::MarbleParameters marbleParameters{ { 1.0, 0.3, 0.0 }, 4.0, 20.0, { 6, 2.0, 0.5, 1.0 } };
  const txk::MarblePattern marble(7, marbleParameters, txk::DefaultMarbleColors());
  std::vector<Pattern> patterns = {
    { "fbm",
      [&](const glm::dvec3& p, double f) {
        return glm::dvec3(std::clamp(0.5 + 2.0 * fbm.FBm(p, f), 0.0, 1.0));
      },
      txk::NoiseWavelength / (4.0 * 128.0) },
    { "marble", [&](const glm::dvec3& p, double f) { return glm::dvec3(marble.Evaluate(p, f).Color); },
      txk::NoiseWavelength / (1.0 * 32.0) },
  };

  const Camera camera(options.Size);
  const std::vector<Pixel> pixels = GroundPixels(camera);
  std::printf("TxkProceduralBenchmark: %dx%d pixels, %zu on the ground, reference %dx%d samples per pixel\n",
    options.Size, options.Size, pixels.size(), options.Reference, options.Reference);
  std::printf("%-8s %-13s %9s %8s %8s %9s %8s %9s\n", "pattern", "method", "ns/pixel", "dB all", "rms all",
    "dB minif", "rms min", "minified");
  std::FILE* csv = nullptr;
  if (!options.Csv.empty())
  {
    csv = std::fopen(options.Csv.c_str(), "w");
    if (!csv)
    {
      std::fprintf(stderr, "Cannot write %s\n", options.Csv.c_str());
      return 1;
    }
    std::fprintf(csv, "pattern,method,ns_per_pixel,psnr_all_db,rms_all,psnr_minified_db,rms_minified,minified_pixels,ground_pixels\n");
  }

  for (const Pattern& pattern : patterns)
  {
    // Reference, on several threads over interleaved pixels.
    std::vector<glm::dvec3> reference(pixels.size());
    std::vector<std::thread> workers;
    for (int t = 0; t < options.Threads; ++t)
    {
      workers.emplace_back([&, t]() {
        std::mt19937_64 rng(1000 + t);
        for (std::size_t k = t; k < pixels.size(); k += options.Threads)
        {
          reference[k] = Supersample(camera, pixels[k], options.Reference, rng, pattern.Shade);
        }
      });
    }
    for (auto& w : workers)
    {
      w.join();
    }

    struct Method
    {
      std::string Name;
      std::function<glm::dvec3(const Pixel&, std::mt19937_64&)> Run;
    };
    const std::vector<Method> methods = {
      { "point", [&](const Pixel& px, std::mt19937_64&) { return pattern.Shade(px.Centre, 0.0); } },
      { "band-limited", [&](const Pixel& px, std::mt19937_64&) { return pattern.Shade(px.Centre, px.Footprint); } },
      { "band sqrt-area", [&](const Pixel& px, std::mt19937_64&) { return pattern.Shade(px.Centre, px.AreaFootprint); } },
      { "band half-fp", [&](const Pixel& px, std::mt19937_64&) { return pattern.Shade(px.Centre, 0.5 * px.Footprint); } },
      { "super 2x2", [&](const Pixel& px, std::mt19937_64& rng) { return Supersample(camera, px, 2, rng, pattern.Shade); } },
      { "super 4x4", [&](const Pixel& px, std::mt19937_64& rng) { return Supersample(camera, px, 4, rng, pattern.Shade); } },
    };
    for (const Method& method : methods)
    {
      std::vector<glm::dvec3> image(pixels.size());
      std::vector<double> times;
      for (int r = 0; r < options.Repeat; ++r)
      {
        std::mt19937_64 rng(7 + r);
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t k = 0; k < pixels.size(); ++k)
        {
          image[k] = method.Run(pixels[k], rng);
        }
        times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
          std::max<std::size_t>(pixels.size(), 1));
      }
      const Score s = Compare(image, reference, pixels, pattern.FinestWavelength);
      const double ns = Median(times);
      std::printf("%-8s %-13s %9.0f %8.2f %8.4f %9.2f %8.4f %9zu\n", pattern.Name.c_str(), method.Name.c_str(), ns,
        s.PsnrAll, s.RmsAll, s.PsnrMinified, s.RmsMinified, s.Minified);
      if (csv)
      {
        std::fprintf(csv, "%s,%s,%.1f,%.3f,%.5f,%.3f,%.5f,%zu,%zu\n", pattern.Name.c_str(), method.Name.c_str(), ns,
          s.PsnrAll, s.RmsAll, s.PsnrMinified, s.RmsMinified, s.Minified, pixels.size());
      }
    }
  }

  // Raw evaluation cost: noise, fBm 8 octaves point-sampled and band-limited at a few footprints
  // (band limiting also skips the octaves it fades out completely).
  std::printf("\n%-34s %9s %9s\n", "evaluation (random points, 1 thread)", "ns/eval", "octaves");
  const txk::GradientNoise noise(3);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  std::vector<glm::dvec3> points(200000);
  for (auto& p : points)
  {
    p = { u(rng), u(rng), u(rng) };
  }
  const txk::FractalNoise fbm8(3, { 8, 2.0, 0.5, 1.0 });
  struct Eval
  {
    std::string Name;
    std::function<double(const glm::dvec3&)> F;
    double Octaves;
  };
  const std::vector<Eval> evals = {
    { "noise", [&](const glm::dvec3& p) { return noise.Evaluate(p); }, 1 },
    { "noise + gradient", [&](const glm::dvec3& p) { return noise.EvaluateWithGradient(p).Value; }, 1 },
    { "fbm 8 octaves, footprint 0", [&](const glm::dvec3& p) { return fbm8.FBm(p, 0.0); }, 8 },
    { "fbm 8 octaves, footprint 1/32", [&](const glm::dvec3& p) { return fbm8.FBm(p, 1.0 / 32); },
      double(fbm8.OctavesEvaluated(1.0 / 32)) },
    { "fbm 8 octaves, footprint 1/4", [&](const glm::dvec3& p) { return fbm8.FBm(p, 0.25); },
      double(fbm8.OctavesEvaluated(0.25)) },
    { "turbulence 8 octaves + gradient", [&](const glm::dvec3& p) { return fbm8.TurbulenceWithGradient(p, 0.0).Value; }, 8 },
    { "marble (6-octave turbulence)", [&](const glm::dvec3& p) { return marble.Evaluate(p, 0.0).Color.r; }, 6 },
  };
  for (const Eval& e : evals)
  {
    std::vector<double> times;
    double sink = 0.0;
    for (int r = 0; r < options.Repeat; ++r)
    {
      const auto start = std::chrono::steady_clock::now();
      for (const auto& p : points)
      {
        sink += e.F(p);
      }
      times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / points.size());
    }
    const double ns = Median(times);
    std::printf("%-34s %9.1f %9.0f%s\n", e.Name.c_str(), ns, e.Octaves, sink == 12345.678 ? " " : "");
    if (csv)
    {
      std::fprintf(csv, "eval,%s,%.2f,,,,,%g,\n", e.Name.c_str(), ns, e.Octaves);
    }
  }
  if (csv)
  {
    std::fclose(csv);
  }
  return 0;
}
