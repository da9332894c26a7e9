// TxkTextureBenchmark: speed against accuracy of every Texkit 2D texture filter, and of
// OpenImageIO's TextureSystem in the matching modes, measured in the same run on the same
// textures, lookups and references.
//
// Build Release, then run (about 10 minutes on 2 cores; the references are cached in --temp):
//   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C build TxkTextureBenchmark
//   build/bin/TxkTextureBenchmark --repeat 5 --csv texture-benchmark.csv
//     --plot texture-benchmark.png --montage texture-montage.png      (one command line)
// Options: --size N (pixels per image side, default 512), --repeat R (timed runs per order,
// median reported, default 5), --threads T (the "all cores" column, default all), --scenes a,b,c,
// --photo FILE (scene c, default assimp's 3DS/IMAGE2.jpg), --temp DIR (texture files and cached
// references, default ./txk-texture-benchmark), --csv FILE, --plot FILE.png, --montage FILE.png,
// --clock wall|cpu (the one-thread columns in wall time, the default, or in the thread's CPU
// time: steadier on a loaded machine), --methods SUBSTR,... (only the rows naming one).
//
// Scenes (all seen through a pinhole camera above a textured plane; uv and their exact per-pixel
// derivatives come from ray differentials; pixels whose 1-pixel filter support sees the sky are
// excluded from scores and timings):
//  a  checker: an infinitely repeating 1024² checkerboard (32-texel squares, Repeat) under a
//     camera 1 unit above the plane, pitch -10°, 60° field of view (footprints 1 texel to ∞);
//  b  zoneplate: a 1024² zone plate cos(π r²/1024) (Clamp), looked at steeply (about 1-4 texels);
//  c  photo: a 512² crop of a real photograph (Mirror), rotated 30° and tilted so that the bottom
//     is magnified and the top minified about 30×.
// References (computed once per scene, cached): "area" = Texkit's FilterMethod::Area, the exact
// box average of the pixel's footprint parallelogram; "gauss" = 20x20 stratified samples over the
// disc of radius 3σ around the pixel centre through the exact perspective mapping, weighted by a
// Gaussian of σ = 1/√12 pixel (GaussSigmaPixels: the variance of the one-pixel box, so both
// references have the same width and differ only in shape), each sample the exact box average over
// its stratum's footprint (so even strongly minified strata do not alias).
// Columns: ns per lookup on one thread in scanline order and in random order (medians), millions
// of lookups per second with --threads std::threads over interleaved rows, PSNR (peak 1) and max
// |error| against both references, and the texture memory (Texkit: the built pyramid; OIIO: the
// float texels of all MIP levels of the .exr it reads).
// Rows: every method; the trilinear and one-level methods also with the LOD rules of Footprint.h
// ("lecture-d" is the lecture's d = max(|ex|, |ey|); "axis-blend" is LodRule::AxisWidthBlend, the
// most accurate one here; on the anisotropic rows it blends the probes' levels linearly in
// width; "gauss-probes" is ProbeWeighting::Gaussian, the probe weighting that matches the
// Gaussian reference). The target lines compare each OIIO mode with Texkit's most accurate
// variant of it, under each reference; the anisotropic summary lines compare Texkit's most
// accurate anisotropic row with OIIO's anisotropic mode and with Texkit's most accurate trilinear
// row, chosen separately under each reference (the rows are named).
// The whole-picture comparison with VTK's vtkTexture is TxkRendererBenchmark.cxx.
// Timings are never asserted; the bench-smoke test only checks that a tiny run works.
#include "TxkBenchmarkScore.h"

#include "txk/Footprint.h"
#include "txk/MipPyramid.h"
#include "txk/TextureImage.h"
#include "txk/TextureSampler.h"
#include "txk/WrapMode.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef TXK_BENCHMARK_BUILD_TYPE
#define TXK_BENCHMARK_BUILD_TYPE "unknown"
#endif

namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr double Pi = 3.14159265358979323846;
constexpr const char* DefaultPhoto = "/usr/share/assimp/models/3DS/IMAGE2.jpg";
constexpr const char* LabelFont = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

struct Options
{
  int Size = 512;
  int Repeat = 5;
  int Threads = std::max(1u, std::thread::hardware_concurrency());
  std::string Scenes = "a,b,c";
  std::string Methods; // comma-separated substrings of "engine method"; empty: all
  std::string Photo = DefaultPhoto;
  std::string Temp = "txk-texture-benchmark";
  std::string Csv, Plot, Montage;
  bool CpuTime = false; // one-thread columns in the thread's CPU time instead of wall time
};

// ---- scenes ----

// A pinhole camera above the plane y = 0 whose texture repeats every Period world units.
struct PlaneCamera
{
  double Height = 1, PitchDeg = -10, YawDeg = 0, FovDeg = 60;
  double Period = 2;            // world units per texture repeat
  glm::dvec2 Offset{ 0.0, 0.0 }; // uv of the point below the camera
  int Size = 512;

  // uv and its derivatives per pixel at continuous pixel position (px, py), y down. Ray
  // differentials (Igehy 1999): for P = O + tD on the plane, dP = t dD + dt D with
  // dt = -t dD.y / D.y. Returns false where the ray misses the plane (the sky).
  bool Map(double px, double py, glm::dvec2& uv, txk::Footprint& fp) const
  {
    const double pitch = PitchDeg * Pi / 180, yaw = YawDeg * Pi / 180;
    const double scale = std::tan(0.5 * FovDeg * Pi / 180);
    // Camera basis: forward pitched about x, then the whole camera turned about y.
    const glm::dvec3 f0{ 0, std::sin(pitch), -std::cos(pitch) };
    const glm::dvec3 u0{ 0, std::cos(pitch), std::sin(pitch) };
    auto turn = [&](const glm::dvec3& v) {
      return glm::dvec3{ std::cos(yaw) * v.x + std::sin(yaw) * v.z, v.y,
        -std::sin(yaw) * v.x + std::cos(yaw) * v.z };
    };
    const glm::dvec3 forward = turn(f0), up = turn(u0), right = turn({ 1, 0, 0 });
    const double a = (2 * px / Size - 1) * scale, b = (1 - 2 * py / Size) * scale;
    const glm::dvec3 d = forward + a * right + b * up;
    if (!(d.y < -1e-12))
    {
      return false;
    }
    const glm::dvec3 ddx = (2 * scale / Size) * right, ddy = (-2 * scale / Size) * up;
    const double t = -Height / d.y;
    const glm::dvec3 p = glm::dvec3{ 0, Height, 0 } + t * d;
    auto dP = [&](const glm::dvec3& dd) { return t * dd + (-t * dd.y / d.y) * d; };
    const glm::dvec3 px3 = dP(ddx), py3 = dP(ddy);
    uv = Offset + glm::dvec2{ p.x, -p.z } / Period;
    fp.dUVdx = glm::dvec2{ px3.x, -px3.z } / Period;
    fp.dUVdy = glm::dvec2{ py3.x, -py3.z } / Period;
    return true;
  }
};

struct Lookup
{
  glm::dvec2 UV;
  txk::Footprint Fp;
};

struct Scene
{
  std::string Key, Name;
  txk::WrapMode Wrap = txk::WrapMode::Repeat;
  PlaneCamera Camera;
  std::unique_ptr<txk::MipPyramid> Pyramid;
  int Channels = 1;
  std::vector<Lookup> Lookups;   // per pixel, row-major, y down
  std::vector<char> Valid;       // scored (and timed) pixels
  std::vector<int> Scanline;     // valid pixels in scanline order
  std::vector<int> Random;       // the same, shuffled
  std::vector<float> AreaRef, GaussRef;
  std::string TexturePath;       // OIIO's copy
  std::size_t OIIOBytes = 0;
  std::size_t PyramidBytes = 0;  // all levels built
};

txk::TextureImage Checkerboard(int n, int square)
{
  txk::TextureImage image(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      image.Texel(x, y)[0] = ((x / square + y / square) % 2) ? 1.0f : 0.0f;
  return image;
}

txk::TextureImage ZonePlate(int n)
{
  txk::TextureImage image(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
    {
      const double dx = x + 0.5 - 0.5 * n, dy = y + 0.5 - 0.5 * n;
      // Local frequency r/n cycles per texel: the Nyquist limit half-way to the edge (r = n/2).
      image.Texel(x, y)[0] = static_cast<float>(0.5 + 0.5 * std::cos(Pi * (dx * dx + dy * dy) / n));
    }
  return image;
}

// A 512² centre crop of an 8-bit photograph, decoded from sRGB to linear float.
bool Photo(const std::string& file, txk::TextureImage& out)
{
  OIIO::ImageBuf in(file);
  if (!in.read(0, 0, true, OIIO::TypeDesc::UINT8))
  {
    std::cerr << "cannot read the photograph " << file << ": " << in.geterror() << "\n";
    return false;
  }
  const OIIO::ImageSpec& spec = in.spec();
  const int side = std::min({ 512, spec.width, spec.height });
  const int x0 = (spec.width - side) / 2, y0 = (spec.height - side) / 2;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(side) * side * 3);
  OIIO::ROI roi(spec.x + x0, spec.x + x0 + side, spec.y + y0, spec.y + y0 + side, 0, 1, 0, 3);
  in.get_pixels(roi, OIIO::TypeDesc::UINT8, pixels.data());
  // Row 0 of a TextureImage is v = 0 (the bottom): flip.
  std::vector<std::uint8_t> flipped(pixels.size());
  for (int y = 0; y < side; ++y)
    std::memcpy(&flipped[static_cast<std::size_t>(y) * side * 3],
      &pixels[static_cast<std::size_t>(side - 1 - y) * side * 3], side * 3);
  out = txk::TextureImage::FromUInt8(flipped.data(), side, side, 3, txk::ColorEncoding::SRGB);
  return true;
}

// Now, in ns, for the one-thread columns: wall time, or with cpuTime the calling thread's CPU
// time, which a machine shared with other jobs inflates far less (caches are still shared).
double OneThreadNs(bool cpuTime)
{
  if (cpuTime)
  {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e9 * double(t.tv_sec) + double(t.tv_nsec);
  }
  return std::chrono::duration<double, std::nano>(Clock::now().time_since_epoch()).count();
}

// ---- threads ----
void ParallelRows(int rows, int threads, const std::function<void(int)>& row)
{
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int y = t; y < rows; y += threads)
        row(y);
    });
  for (auto& th : pool)
    th.join();
}

// ---- references ----
void ComputeAreaReference(Scene& s, int threads)
{
  const int n = s.Camera.Size, c = s.Channels;
  s.AreaRef.assign(static_cast<std::size_t>(n) * n * c, 0.0f);
  txk::SampleOptions o;
  o.Method = txk::FilterMethod::Area;
  o.WrapU = o.WrapV = s.Wrap;
  ParallelRows(n, threads, [&](int y) {
    for (int x = 0; x < n; ++x)
    {
      const int i = y * n + x;
      if (s.Valid[i])
        txk::Sample(*s.Pyramid, o, s.Lookups[i].UV, s.Lookups[i].Fp, &s.AreaRef[std::size_t(i) * c]);
    }
  });
}

// The Gaussian reference's standard deviation, in pixels: the Gaussian with the variance of the
// one-pixel box the "area" reference integrates (1/12 per axis, σ = 1/√12 px), so that the two
// references filter pixels of the same size and differ only in the kernel's shape (a wider
// Gaussian would reward blur, whatever the method's shape). Truncated at GaussRadiusSigmas·σ.
constexpr double GaussSigmaPixels = 0.28867513459481287;
constexpr double GaussRadiusSigmas = 3.0; // the weight there is e^-4.5 = 1.1 % of the centre's

void ComputeGaussReference(Scene& s, int threads)
{
  const int n = s.Camera.Size, c = s.Channels;
  constexpr int Strata = 20; // over [-R, R]²: 314 of the 400 fall inside the r < R disc
  constexpr double Radius = GaussRadiusSigmas * GaussSigmaPixels;
  const double cell = 2.0 * Radius / Strata;
  s.GaussRef.assign(static_cast<std::size_t>(n) * n * c, 0.0f);
  txk::SampleOptions o;
  o.Method = txk::FilterMethod::Area;
  o.WrapU = o.WrapV = s.Wrap;
  // A stratum is integrated exactly on the finest MIP level where it covers at most
  // StratumTexels texels (Area on a pyramid whose level 0 is that level): the extra box blur of
  // that level's texel is then below 1/30 of the stratum's size, and strata near the horizon
  // cost thousands instead of millions of texels. Level k's texels are exact box averages.
  constexpr double StratumTexels = 1024;
  const int levels = s.Pyramid->NumberOfLevels();
  std::vector<std::unique_ptr<txk::MipPyramid>> coarse(levels);
  for (int k = 0; k < levels; ++k)
    coarse[k] = std::make_unique<txk::MipPyramid>(s.Pyramid->Level(k));
  const double w0 = s.Pyramid->Level(0).Width(), h0 = s.Pyramid->Level(0).Height();
  ParallelRows(n, threads, [&](int y) {
    std::mt19937 rng(1234u + y);
    std::uniform_real_distribution<double> jitter(0.0, 1.0);
    for (int x = 0; x < n; ++x)
    {
      const int i = y * n + x;
      if (!s.Valid[i])
        continue;
      double sum[4] = { 0, 0, 0, 0 }, weights = 0;
      for (int sy = 0; sy < Strata; ++sy)
        for (int sx = 0; sx < Strata; ++sx)
        {
          const double ox = -Radius + (sx + jitter(rng)) * cell;
          const double oy = -Radius + (sy + jitter(rng)) * cell;
          const double r2 = ox * ox + oy * oy;
          if (r2 >= Radius * Radius)
            continue;
          glm::dvec2 uv;
          txk::Footprint fp;
          if (!s.Camera.Map(x + 0.5 + ox, y + 0.5 + oy, uv, fp))
            continue;
          fp.dUVdx *= cell;
          fp.dUVdy *= cell;
          const double texels = std::abs(fp.dUVdx.x * fp.dUVdy.y - fp.dUVdx.y * fp.dUVdy.x) * w0 * h0;
          const double perimeter = (std::abs(fp.dUVdx.x) + std::abs(fp.dUVdy.x)) * w0 +
            (std::abs(fp.dUVdx.y) + std::abs(fp.dUVdy.y)) * h0;
          int k = 0;
          for (double scale = 1; k + 1 < levels && texels * scale * scale + 2 * perimeter * scale > StratumTexels;
               scale *= 0.5)
            ++k;
          float v[4];
          txk::Sample(*coarse[k], o, uv, fp, v);
          const double w = std::exp(-r2 / (2.0 * GaussSigmaPixels * GaussSigmaPixels));
          for (int ch = 0; ch < c; ++ch)
            sum[ch] += w * v[ch];
          weights += w;
        }
      for (int ch = 0; ch < c; ++ch)
        s.GaussRef[std::size_t(i) * c + ch] = weights > 0 ? float(sum[ch] / weights) : 0.0f;
    }
  });
}

bool LoadCache(const std::string& file, std::vector<float>& data, std::size_t count)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return false;
  data.resize(count);
  in.read(reinterpret_cast<char*>(data.data()), std::streamsize(count * sizeof(float)));
  return static_cast<std::size_t>(in.gcount()) == count * sizeof(float) && in.peek() == EOF;
}

void SaveCache(const std::string& file, const std::vector<float>& data)
{
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size() * sizeof(float)));
}

// ---- OpenImageIO's copy of the texture ----
OIIO::TextureOpt::Wrap OIIOWrap(txk::WrapMode mode)
{
  switch (mode)
  {
    case txk::WrapMode::Clamp:
      return OIIO::TextureOpt::WrapClamp;
    case txk::WrapMode::Mirror:
      return OIIO::TextureOpt::WrapMirror;
    case txk::WrapMode::Border:
      return OIIO::TextureOpt::WrapBlack;
    default:
      return OIIO::TextureOpt::WrapPeriodic;
  }
}

// Writes level 0 as a tiled, MIP-mapped float OpenEXR; scanline y = TextureImage row y, so
// OIIO's t equals Texkit's v. Returns the bytes of the float texels of all its MIP levels.
bool WriteOIIOTexture(const txk::TextureImage& image, const std::string& file, std::size_t& bytes)
{
  OIIO::ImageSpec spec(image.Width(), image.Height(), image.Channels(), OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buffer(spec);
  buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.Data());
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = 64;
  config.set_format(OIIO::TypeDesc::FLOAT);
  config.attribute("compression", "zip");
  if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, buffer, file, config))
  {
    std::cerr << "make_texture failed: " << OIIO::geterror() << "\n";
    return false;
  }
  auto in = OIIO::ImageInput::open(file);
  if (!in)
    return false;
  bytes = 0;
  for (int level = 0; in->seek_subimage(0, level); ++level)
    bytes += in->spec(0, level).image_bytes(true);
  return true;
}

// ---- methods ----
struct Method
{
  std::string Engine, Name, Match; // Match: the OIIO mode this Texkit method is compared with
  txk::SampleOptions Txk;
  OIIO::TextureOpt Oiio;
};

std::vector<Method> AllMethods()
{
  std::vector<Method> m;
  auto txkMethod = [&](const char* name, txk::FilterMethod f, const char* match,
                     txk::LodRule rule = txk::LodRule::LectureMaxAxis, int aniso = 16) {
    Method x;
    x.Engine = "txk";
    x.Name = name;
    x.Match = match;
    x.Txk.Method = f;
    x.Txk.Rule = rule;
    x.Txk.MaxAnisotropy = aniso;
    m.push_back(x);
  };
  using F = txk::FilterMethod;
  using R = txk::LodRule;
  txkMethod("point", F::Point, "closest");
  txkMethod("bilinear", F::Bilinear, "bilinear");
  txkMethod("mip1 nearest-level point", F::MipNearestLevelPoint, "");
  txkMethod("mip2 both-levels point", F::MipBothLevelsPoint, "");
  txkMethod("mip3 nearest-level bilinear", F::MipNearestLevelBilinear, "one-level");
  txkMethod("mip3 axis-blend", F::MipNearestLevelBilinear, "one-level", R::AxisWidthBlend);
  txkMethod("mip4 trilinear lecture-d", F::Trilinear, "trilinear", R::LectureMaxAxis);
  txkMethod("trilinear width-blend", F::Trilinear, "trilinear", R::LectureWidthBlend);
  txkMethod("trilinear axis-blend", F::Trilinear, "trilinear", R::AxisWidthBlend);
  txkMethod("trilinear major-axis", F::Trilinear, "trilinear", R::MajorAxis);
  txkMethod("trilinear area-root", F::Trilinear, "trilinear", R::AreaRoot);
  txkMethod("anisotropic 4", F::Anisotropic, "", R::LectureMaxAxis, 4);
  txkMethod("anisotropic 8", F::Anisotropic, "", R::LectureMaxAxis, 8);
  txkMethod("anisotropic 16", F::Anisotropic, "anisotropic", R::LectureMaxAxis, 16);
  txkMethod("anisotropic 16 axis-blend", F::Anisotropic, "anisotropic", R::AxisWidthBlend, 16);
  txkMethod("anisotropic 16 gauss-probes", F::Anisotropic, "anisotropic", R::LectureMaxAxis, 16);
  m.back().Txk.ProbeWeights = txk::ProbeWeighting::Gaussian;
  txkMethod("anisotropic 16 gauss-probes axis-blend", F::Anisotropic, "anisotropic", R::AxisWidthBlend, 16);
  m.back().Txk.ProbeWeights = txk::ProbeWeighting::Gaussian;
  txkMethod("ewa 16", F::EWA, "", R::LectureMaxAxis, 16);
  auto oiio = [&](const char* name, OIIO::TextureOpt::MipMode mip, OIIO::TextureOpt::InterpMode interp) {
    Method x;
    x.Engine = "oiio";
    x.Name = name;
    x.Match = name;
    x.Oiio.mipmode = mip;
    x.Oiio.interpmode = interp;
    x.Oiio.anisotropic = 16;
    m.push_back(x);
  };
  using T = OIIO::TextureOpt;
  oiio("closest", T::MipModeNoMIP, T::InterpClosest);
  oiio("bilinear", T::MipModeNoMIP, T::InterpBilinear);
  oiio("one-level", T::MipModeOneLevel, T::InterpBilinear);
  oiio("trilinear", T::MipModeTrilinear, T::InterpBilinear);
  oiio("anisotropic", T::MipModeAniso, T::InterpBilinear);
  return m;
}

// Runs one method over a list of pixels; one object per thread.
class Runner
{
public:
  virtual ~Runner() = default;
  virtual void Run(const Scene& s, const int* pixels, std::size_t count, float* image) = 0;
};

class TxkRunner : public Runner
{
public:
  explicit TxkRunner(const txk::SampleOptions& o) : Opt(o) {}
  void Run(const Scene& s, const int* pixels, std::size_t count, float* image) override
  {
    const int c = s.Channels;
    const txk::MipPyramid& pyramid = *s.Pyramid;
    for (std::size_t k = 0; k < count; ++k)
    {
      const Lookup& l = s.Lookups[pixels[k]];
      txk::Sample(pyramid, this->Opt, l.UV, l.Fp, image + std::size_t(pixels[k]) * c);
    }
  }
  txk::SampleOptions Opt;
};

class OIIORunner : public Runner
{
public:
  OIIORunner(OIIO::TextureSystem* ts, OIIO::TextureSystem::TextureHandle* handle,
    const OIIO::TextureOpt& o)
    : TS(ts), Handle(handle), Opt(o), Thread(ts->create_thread_info())
  {
  }
  ~OIIORunner() override { this->TS->destroy_thread_info(this->Thread); }
  void Run(const Scene& s, const int* pixels, std::size_t count, float* image) override
  {
    const int c = s.Channels;
    for (std::size_t k = 0; k < count; ++k)
    {
      const Lookup& l = s.Lookups[pixels[k]];
      this->TS->texture(this->Handle, this->Thread, this->Opt, float(l.UV.x), float(l.UV.y),
        float(l.Fp.dUVdx.x), float(l.Fp.dUVdx.y), float(l.Fp.dUVdy.x), float(l.Fp.dUVdy.y), c,
        image + std::size_t(pixels[k]) * c);
    }
  }
  OIIO::TextureSystem* TS;
  OIIO::TextureSystem::TextureHandle* Handle;
  OIIO::TextureOpt Opt;
  OIIO::TextureSystem::Perthread* Thread;
};

struct Result
{
  std::string Scene, Engine, Method, Match;
  double NsCoherent = 0, NsRandom = 0, MlpsAll = 0;
  double PsnrArea = 0, MaxArea = 0, PsnrGauss = 0, MaxGauss = 0;
  double MemoryMB = 0;
  std::vector<float> Image;
};

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

void Score(const Scene& s, const std::vector<float>& image, const std::vector<float>& ref,
  double& psnr, double& maxError)
{
  const txkbench::ImageScore score = txkbench::ScoreImage(image, ref, s.Valid, s.Channels);
  psnr = score.Psnr;
  maxError = score.MaxError;
}

// ---- images ----
// A scene image (row-major, y down) as an 8-bit-ready sRGB float ImageBuf; invalid pixels sky blue.
OIIO::ImageBuf SceneImage(const Scene& s, const std::vector<float>& image)
{
  const int n = s.Camera.Size;
  OIIO::ImageBuf out(OIIO::ImageSpec(n, n, 3, OIIO::TypeDesc::FLOAT));
  std::vector<float> rgb(std::size_t(n) * n * 3);
  for (int i = 0; i < n * n; ++i)
    for (int ch = 0; ch < 3; ++ch)
    {
      const float sky[3] = { 0.55f, 0.7f, 0.9f };
      const float v = s.Valid[i] ? image[std::size_t(i) * s.Channels + (s.Channels == 3 ? ch : 0)] : sky[ch];
      rgb[std::size_t(i) * 3 + ch] = s.Valid[i] ? txk::LinearToSRGB(std::clamp(v, 0.0f, 1.0f)) : v;
    }
  out.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, rgb.data());
  return out;
}

OIIO::cspan<float> Colour(const float* rgb)
{
  return { rgb, 3 };
}

bool HaveFont()
{
  return fs::exists(LabelFont);
}

void Label(OIIO::ImageBuf& image, int x, int y, const std::string& text, int size,
  const float* colour)
{
  if (HaveFont())
    OIIO::ImageBufAlgo::render_text(image, x, y, text, size, LabelFont, Colour(colour));
}

bool WriteMontage(const Scene& s, const std::vector<Result>& results, const std::string& file)
{
  std::vector<std::pair<std::string, const std::vector<float>*>> tiles;
  tiles.emplace_back("reference area", &s.AreaRef);
  tiles.emplace_back("reference gauss", &s.GaussRef);
  for (const Result& r : results)
    if (r.Scene == s.Key)
      tiles.emplace_back(r.Engine + " " + r.Method, &r.Image);
  const int n = s.Camera.Size, label = std::max(14, n / 20), columns = 5;
  const int rows = int(tiles.size() + columns - 1) / columns;
  const int tw = n + 4, th = n + label + 8;
  OIIO::ImageBuf montage(OIIO::ImageSpec(columns * tw, rows * th, 3, OIIO::TypeDesc::FLOAT));
  const float white[3] = { 1, 1, 1 };
  OIIO::ImageBufAlgo::fill(montage, white);
  const float black[3] = { 0, 0, 0 };
  for (std::size_t t = 0; t < tiles.size(); ++t)
  {
    const int x0 = int(t % columns) * tw + 2, y0 = int(t / columns) * th + 2;
    OIIO::ImageBuf tile = SceneImage(s, *tiles[t].second);
    OIIO::ImageBufAlgo::paste(montage, x0, y0, 0, 0, tile);
    Label(montage, x0 + 2, y0 + n + label, tiles[t].first, label, black);
  }
  return montage.write(file, OIIO::TypeDesc::UINT8);
}

// PSNR (against the Gaussian reference) over ns per lookup (log scale) for one scene.
bool WritePlot(const Scene& s, const std::vector<Result>& results, const std::string& file)
{
  const int w = 1100, h = 700, left = 80, right = 330, top = 40, bottom = 60;
  OIIO::ImageBuf plot(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT));
  const float white[3] = { 1, 1, 1 }, black[3] = { 0, 0, 0 }, grey[3] = { 0.85f, 0.85f, 0.85f };
  const float txkColour[3] = { 0.1f, 0.35f, 0.9f }, oiioColour[3] = { 0.9f, 0.3f, 0.1f };
  OIIO::ImageBufAlgo::fill(plot, white);
  double tmin = 1e30, tmax = 0, pmin = 1e30, pmax = -1e30;
  for (const Result& r : results)
    if (r.Scene == s.Key)
    {
      tmin = std::min(tmin, r.NsCoherent);
      tmax = std::max(tmax, r.NsCoherent);
      pmin = std::min(pmin, r.PsnrGauss);
      pmax = std::max(pmax, r.PsnrGauss);
    }
  if (!(tmax > 0))
    return false;
  const double lx0 = std::floor(std::log10(std::max(tmin, 1e-3))), lx1 = std::ceil(std::log10(tmax));
  const double py0 = std::floor(pmin / 5) * 5, py1 = std::ceil(pmax / 5) * 5 + (pmax == pmin ? 5 : 0);
  auto X = [&](double ns) {
    return left + int((std::log10(std::max(ns, 1e-3)) - lx0) / std::max(lx1 - lx0, 1.0) * (w - left - right));
  };
  auto Y = [&](double p) { return h - bottom - int((p - py0) / (py1 - py0) * (h - top - bottom)); };
  for (double l = lx0; l <= lx1; ++l)
  {
    const int x = X(std::pow(10, l));
    OIIO::ImageBufAlgo::render_line(plot, x, top, x, h - bottom, Colour(grey));
    Label(plot, x - 20, h - bottom + 22, std::to_string(int(std::pow(10, l))) + " ns", 16, black);
  }
  for (double p = py0; p <= py1; p += 5)
  {
    OIIO::ImageBufAlgo::render_line(plot, left, Y(p), w - right, Y(p), Colour(grey));
    Label(plot, 10, Y(p) + 6, std::to_string(int(p)) + " dB", 16, black);
  }
  OIIO::ImageBufAlgo::render_box(plot, left, top, w - right, h - bottom, Colour(black));
  Label(plot, left, 28, "scene " + s.Name + ": PSNR vs gauss reference over ns per lookup (1 thread, scanline)", 16, black);
  Label(plot, left + 150, h - 15, "ns per lookup (log scale)", 16, black);
  int legend = top + 10;
  int index = 0;
  for (const Result& r : results)
  {
    if (r.Scene != s.Key)
      continue;
    const float* colour = r.Engine == "txk" ? txkColour : oiioColour;
    const int x = X(r.NsCoherent), y = Y(r.PsnrGauss);
    OIIO::ImageBufAlgo::render_box(plot, x - 4, y - 4, x + 4, y + 4, Colour(colour), true);
    const std::string tag = std::to_string(++index);
    Label(plot, x + 6, y - 6, tag, 14, colour);
    Label(plot, w - right + 10, legend += 20, tag + " " + r.Engine + " " + r.Method, 14, colour);
  }
  return plot.write(file, OIIO::TypeDesc::UINT8);
}

std::vector<std::string> Split(const std::string& s)
{
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string p; std::getline(in, p, ',');)
    if (!p.empty())
      parts.push_back(p);
  return parts;
}

// PSNRs closer than this count as equal (float rounding differs between the libraries).
constexpr double Tie = 0.01;

const char* Met(bool met)
{
  return met ? "met" : "NOT met";
}

const char* Target(bool met)
{
  return met ? " (met)" : " (NOT met)";
}

int Usage(const char* argv0)
{
  std::cerr << "usage: " << argv0
            << " [--size N] [--repeat R] [--threads T] [--scenes a,b,c] [--methods SUBSTR,...] [--photo FILE] [--temp DIR]"
               " [--csv FILE] [--plot FILE.png] [--montage FILE.png] [--clock wall|cpu]\n";
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  Options opt;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      return Usage(argv[0]);
    const std::string v = argv[++i];
    if (a == "--size")
      opt.Size = std::max(8, std::atoi(v.c_str()));
    else if (a == "--repeat")
      opt.Repeat = std::max(1, std::atoi(v.c_str()));
    else if (a == "--threads")
      opt.Threads = std::max(1, std::atoi(v.c_str()));
    else if (a == "--scenes")
      opt.Scenes = v;
    else if (a == "--methods")
      opt.Methods = v;
    else if (a == "--photo")
      opt.Photo = v;
    else if (a == "--temp")
      opt.Temp = v;
    else if (a == "--csv")
      opt.Csv = v;
    else if (a == "--plot")
      opt.Plot = v;
    else if (a == "--montage")
      opt.Montage = v;
    else if (a == "--clock")
    {
      if (v != "wall" && v != "cpu")
        return Usage(argv[0]);
      opt.CpuTime = v == "cpu";
    }
    else
      return Usage(argv[0]);
  }
  std::error_code ec;
  fs::create_directories(opt.Temp, ec);

  // Scenes.
  std::vector<std::unique_ptr<Scene>> scenes;
  for (const std::string& key : Split(opt.Scenes))
  {
    auto s = std::make_unique<Scene>();
    s->Key = key;
    s->Camera.Size = opt.Size;
    txk::TextureImage texture(1, 1, 1);
    if (key == "a")
    {
      s->Name = "a checker";
      texture = Checkerboard(1024, 32);
      s->Wrap = txk::WrapMode::Repeat;
      s->Camera.Period = 2.0; // 512 texels per world unit
    }
    else if (key == "b")
    {
      s->Name = "b zoneplate";
      texture = ZonePlate(1024);
      s->Wrap = txk::WrapMode::Clamp;
      s->Camera.PitchDeg = -65;
      s->Camera.FovDeg = 40;
      s->Camera.Height = 1.0;
      s->Camera.Period = 0.9; // the whole texture in view, 1.5-3 texels per pixel
      s->Camera.Offset = { 0.5, -0.05 };
    }
    else if (key == "c")
    {
      s->Name = "c photo";
      if (!Photo(opt.Photo, texture))
        return 1;
      s->Wrap = txk::WrapMode::Mirror;
      s->Camera.PitchDeg = -32;
      s->Camera.YawDeg = 30;
      s->Camera.Period = 2.0; // about 0.5 texel per pixel at the bottom, 300 x 12 at the top
      s->Camera.Offset = { 0.5, 0.5 };
    }
    else
    {
      std::cerr << "unknown scene " << key << " (a, b or c)\n";
      return 2;
    }
    s->Channels = texture.Channels();
    s->TexturePath = (fs::path(opt.Temp) / ("scene-" + key + ".exr")).string();
    if (!WriteOIIOTexture(texture, s->TexturePath, s->OIIOBytes))
      return 1;
    s->Pyramid = std::make_unique<txk::MipPyramid>(std::move(texture));
    s->Pyramid->Level(s->Pyramid->NumberOfLevels() - 1); // builds every level
    s->PyramidBytes = s->Pyramid->MemoryBytes();
    const int n = opt.Size;
    s->Lookups.resize(std::size_t(n) * n);
    s->Valid.assign(std::size_t(n) * n, 0);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
      {
        const int i = y * n + x;
        glm::dvec2 uv, uvTop;
        txk::Footprint fp, fpTop;
        // Scored only if the whole 1-pixel filter support (reaching y - 0.5) sees the plane.
        s->Valid[i] = s->Camera.Map(x + 0.5, y + 0.5, uv, fp) &&
          s->Camera.Map(x + 0.5, y - 0.5, uvTop, fpTop) &&
          s->Camera.Map(x - 0.5, y - 0.5, uvTop, fpTop) &&
          s->Camera.Map(x + 1.5, y - 0.5, uvTop, fpTop);
        s->Lookups[i] = { uv, fp };
        if (s->Valid[i])
          s->Scanline.push_back(i);
      }
    s->Random = s->Scanline;
    std::shuffle(s->Random.begin(), s->Random.end(), std::mt19937(42));
    // References, cached by scene and size (delete the folder after changing the kernel's Area).
    const std::size_t count = std::size_t(n) * n * s->Channels;
    const std::string tag = "ref-" + key + "-" + std::to_string(n);
    const std::string areaFile = (fs::path(opt.Temp) / (tag + "-v1-area.f32")).string();
    const std::string gaussFile = (fs::path(opt.Temp) / (tag + "-v2-gauss.f32")).string(); // v2: σ = 1/√12
    const auto start = Clock::now();
    if (!LoadCache(areaFile, s->AreaRef, count))
    {
      ComputeAreaReference(*s, opt.Threads);
      SaveCache(areaFile, s->AreaRef);
    }
    if (!LoadCache(gaussFile, s->GaussRef, count))
    {
      ComputeGaussReference(*s, opt.Threads);
      SaveCache(gaussFile, s->GaussRef);
    }
    std::cerr << "scene " << s->Name << ": " << s->Scanline.size() << " scored pixels, references in "
              << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
    scenes.push_back(std::move(s));
  }

  OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
  ts->attribute("max_memory_MB", 4096.0f);
  ts->attribute("autotile", 0);

  std::vector<Result> results;
  std::vector<Method> methods;
  for (const Method& m : AllMethods())
  {
    bool wanted = opt.Methods.empty();
    for (const std::string& part : Split(opt.Methods))
      wanted = wanted || (m.Engine + " " + m.Name).find(part) != std::string::npos;
    if (wanted)
      methods.push_back(m);
  }
  for (auto& sp : scenes)
  {
    Scene& s = *sp;
    const int n = s.Camera.Size, c = s.Channels;
    OIIO::TextureSystem::TextureHandle* handle = ts->get_texture_handle(OIIO::ustring(s.TexturePath));
    for (const Method& m : methods)
    {
      auto make = [&]() -> std::unique_ptr<Runner> {
        if (m.Engine == "txk")
        {
          txk::SampleOptions o = m.Txk;
          o.WrapU = o.WrapV = s.Wrap;
          return std::make_unique<TxkRunner>(o);
        }
        OIIO::TextureOpt o = m.Oiio;
        o.swrap = o.twrap = OIIOWrap(s.Wrap);
        return std::make_unique<OIIORunner>(ts, handle, o);
      };
      Result r;
      r.Scene = s.Key;
      r.Engine = m.Engine;
      r.Method = m.Name;
      r.Match = m.Match;
      r.Image.assign(std::size_t(n) * n * c, 0.0f);
      std::unique_ptr<Runner> runner = make();
      // Warm-up: builds the pyramid levels / fills OIIO's tile cache.
      runner->Run(s, s.Scanline.data(), s.Scanline.size(), r.Image.data());
      std::vector<double> coherent, random, all;
      const double lookups = double(std::max<std::size_t>(s.Scanline.size(), 1));
      std::vector<float> scratch(r.Image.size());
      for (int k = 0; k < opt.Repeat; ++k)
      {
        const double t0 = OneThreadNs(opt.CpuTime);
        runner->Run(s, s.Scanline.data(), s.Scanline.size(), r.Image.data());
        const double t1 = OneThreadNs(opt.CpuTime);
        runner->Run(s, s.Random.data(), s.Random.size(), scratch.data());
        const double t2 = OneThreadNs(opt.CpuTime);
        coherent.push_back((t1 - t0) / lookups);
        random.push_back((t2 - t1) / lookups);
      }
      // All cores: one runner per thread, interleaved rows.
      std::vector<std::unique_ptr<Runner>> runners;
      for (int t = 0; t < opt.Threads; ++t)
        runners.push_back(make());
      std::vector<std::vector<int>> rows(n);
      for (int i : s.Scanline)
        rows[i / n].push_back(i);
      for (int k = 0; k < opt.Repeat; ++k)
      {
        auto t0 = Clock::now();
        std::vector<std::thread> pool;
        for (int t = 0; t < opt.Threads; ++t)
          pool.emplace_back([&, t] {
            for (int y = t; y < n; y += opt.Threads)
              runners[t]->Run(s, rows[y].data(), rows[y].size(), scratch.data());
          });
        for (auto& th : pool)
          th.join();
        all.push_back(lookups / std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      }
      r.NsCoherent = Median(coherent);
      r.NsRandom = Median(random);
      r.MlpsAll = Median(all);
      Score(s, r.Image, s.AreaRef, r.PsnrArea, r.MaxArea);
      Score(s, r.Image, s.GaussRef, r.PsnrGauss, r.MaxGauss);
      // Memory the method needs: level 0 alone for the methods without MIP levels.
      const bool level0Only = m.Engine == "txk"
        ? (m.Txk.Method == txk::FilterMethod::Point || m.Txk.Method == txk::FilterMethod::Bilinear)
        : m.Oiio.mipmode == OIIO::TextureOpt::MipModeNoMIP;
      const std::size_t level0 = s.Pyramid->Level(0).MemoryBytes();
      r.MemoryMB = (level0Only ? level0 : (m.Engine == "txk" ? s.PyramidBytes : s.OIIOBytes)) / 1048576.0;
      results.push_back(std::move(r));
    }
  }

  // Table.
  std::printf("TxkTextureBenchmark (%s build, %d px², %d repeats, %d threads; PSNR peak 1, linear float)\n",
    TXK_BENCHMARK_BUILD_TYPE, opt.Size, opt.Repeat, opt.Threads);
  std::printf("%-12s %-4s %-28s %9s %9s %9s %8s %7s %8s %7s %7s\n", "scene", "lib", "method",
    "ns/scan", "ns/rand", "M/s all", "dB area", "max", "dB gauss", "max", "MB");
  for (const Result& r : results)
  {
    const Scene* s = nullptr;
    for (auto& sp : scenes)
      if (sp->Key == r.Scene)
        s = sp.get();
    std::printf("%-12s %-4s %-28s %9.1f %9.1f %9.2f %8.2f %7.4f %8.2f %7.4f %7.2f\n", s->Name.c_str(),
      r.Engine.c_str(), r.Method.c_str(), r.NsCoherent, r.NsRandom, r.MlpsAll, r.PsnrArea, r.MaxArea,
      r.PsnrGauss, r.MaxGauss, r.MemoryMB);
  }

  // Targets: Texkit against OpenImageIO in each matching mode, one thread, scanline order.
  std::printf("\nTargets (1 thread, scanline order; per mode Texkit's most accurate variant under each reference):\n");
  auto find = [&](const std::string& scene, const std::string& engine, const std::string& name) {
    for (const Result& r : results)
      if (r.Scene == scene && r.Engine == engine && r.Method == name)
        return &r;
    return static_cast<const Result*>(nullptr);
  };
  for (auto& sp : scenes)
  {
    const std::string& key = sp->Key;
    for (const char* mode : { "closest", "bilinear", "one-level", "trilinear", "anisotropic" })
    {
      const Result* o = find(key, "oiio", mode);
      // Texkit's best variant (LOD rule) for this mode, chosen separately under each reference.
      const Result* bestArea = nullptr;
      const Result* bestGauss = nullptr;
      for (const Result& r : results)
        if (r.Scene == key && r.Engine == "txk" && r.Match == mode)
        {
          if (!bestArea || r.PsnrArea > bestArea->PsnrArea)
            bestArea = &r;
          if (!bestGauss || r.PsnrGauss > bestGauss->PsnrGauss)
            bestGauss = &r;
        }
      if (!o || !bestArea)
        continue;
      const double upArea = o->NsCoherent / bestArea->NsCoherent;
      const double upGauss = o->NsCoherent / bestGauss->NsCoherent;
      std::printf("  %-12s %-11s area:  %5.1fx faster (%s), %6.2f vs %6.2f dB (%s) [txk %s]\n", sp->Name.c_str(),
        mode, upArea, Met(upArea >= 4), bestArea->PsnrArea, o->PsnrArea,
        Met(bestArea->PsnrArea >= o->PsnrArea - Tie), bestArea->Method.c_str());
      std::printf("  %-12s %-11s gauss: %5.1fx faster (%s), %6.2f vs %6.2f dB (%s) [txk %s]\n", sp->Name.c_str(),
        mode, upGauss, Met(upGauss >= 4), bestGauss->PsnrGauss, o->PsnrGauss,
        Met(bestGauss->PsnrGauss >= o->PsnrGauss - Tie), bestGauss->Method.c_str());
    }
    // Texkit's most accurate row matching an OIIO mode under one reference (null if none ran).
    auto best = [&](const char* mode, bool gauss) {
      const Result* b = nullptr;
      for (const Result& r : results)
        if (r.Scene == key && r.Engine == "txk" && r.Match == mode &&
          (!b || (gauss ? r.PsnrGauss > b->PsnrGauss : r.PsnrArea > b->PsnrArea)))
          b = &r;
      return b;
    };
    const Result* anArea = best("anisotropic", false);
    const Result* anGauss = best("anisotropic", true);
    const Result* triArea = best("trilinear", false);
    const Result* triGauss = best("trilinear", true);
    const Result* oa = find(key, "oiio", "anisotropic");
    const Result* ewa = find(key, "txk", "ewa 16");
    const bool a = key == "a"; // the dB targets are set for scene a
    if (anArea && anGauss && oa)
    {
      const double upArea = anArea->PsnrArea - oa->PsnrArea, upGauss = anGauss->PsnrGauss - oa->PsnrGauss;
      std::printf("  %-12s best anisotropic - OIIO anisotropic: %+6.2f dB area%s [txk %s], %+6.2f dB gauss%s [txk %s]\n",
        sp->Name.c_str(), upArea, a ? Target(upArea >= 5) : "", anArea->Method.c_str(), upGauss,
        a ? Target(upGauss >= 5) : "", anGauss->Method.c_str());
    }
    if (anArea && anGauss && triArea && triGauss)
    {
      const double upArea = anArea->PsnrArea - triArea->PsnrArea;
      const double upGauss = anGauss->PsnrGauss - triGauss->PsnrGauss;
      const double lpsArea = 1e3 / anArea->NsCoherent, lpsGauss = 1e3 / anGauss->NsCoherent;
      std::printf("  %-12s best anisotropic - best trilinear:   %+6.2f dB area%s [%s - %s], %+6.2f dB gauss%s [%s - %s]; "
                  "%.2f / %.2f M lookups/s (>= 4: %s)\n",
        sp->Name.c_str(), upArea, a ? Target(upArea >= 10) : "", anArea->Method.c_str(),
        triArea->Method.c_str(), upGauss, a ? Target(upGauss >= 10) : "", anGauss->Method.c_str(),
        triGauss->Method.c_str(), lpsArea, lpsGauss, Met(std::min(lpsArea, lpsGauss) >= 4));
    }
    if (ewa && oa)
      std::printf("  %-12s ewa 16 - OIIO anisotropic:           %+6.2f dB area (%s), %+6.2f dB gauss (%s)\n",
        sp->Name.c_str(), ewa->PsnrArea - oa->PsnrArea, Met(ewa->PsnrArea - oa->PsnrArea >= 1),
        ewa->PsnrGauss - oa->PsnrGauss, Met(ewa->PsnrGauss - oa->PsnrGauss >= 1));
    // Which method ranks first under each reference.
    const Result* firstArea = nullptr;
    const Result* firstGauss = nullptr;
    for (const Result& r : results)
      if (r.Scene == key)
      {
        if (!firstArea || r.PsnrArea > firstArea->PsnrArea)
          firstArea = &r;
        if (!firstGauss || r.PsnrGauss > firstGauss->PsnrGauss)
          firstGauss = &r;
      }
    if (firstArea && firstGauss)
      std::printf("  %-12s first vs area: %s %s (%.2f dB); first vs gauss: %s %s (%.2f dB)\n",
        sp->Name.c_str(), firstArea->Engine.c_str(), firstArea->Method.c_str(), firstArea->PsnrArea,
        firstGauss->Engine.c_str(), firstGauss->Method.c_str(), firstGauss->PsnrGauss);
  }

  if (!opt.Csv.empty())
  {
    std::ofstream csv(opt.Csv);
    csv << "scene,engine,method,matches,ns_per_lookup_scanline,ns_per_lookup_random,"
           "mlookups_per_s_all_threads,threads,psnr_area,max_error_area,psnr_gauss,max_error_gauss,"
           "memory_mb\n";
    for (const Result& r : results)
      csv << r.Scene << "," << r.Engine << ",\"" << r.Method << "\"," << r.Match << "," << r.NsCoherent
          << "," << r.NsRandom << "," << r.MlpsAll << "," << opt.Threads << "," << r.PsnrArea << ","
          << r.MaxArea << "," << r.PsnrGauss << "," << r.MaxGauss << "," << r.MemoryMB << "\n";
  }
  // The plot and the montage show scene a (or the first scene run).
  const Scene* plotScene = scenes.empty() ? nullptr : scenes.front().get();
  for (auto& sp : scenes)
    if (sp->Key == "a")
      plotScene = sp.get();
  int status = 0;
  if (!opt.Plot.empty() && plotScene && !WritePlot(*plotScene, results, opt.Plot))
  {
    std::cerr << "could not write the plot " << opt.Plot << "\n";
    status = 1;
  }
  if (!opt.Montage.empty() && plotScene && !WriteMontage(*plotScene, results, opt.Montage))
  {
    std::cerr << "could not write the montage " << opt.Montage << "\n";
    status = 1;
  }
  OIIO::TextureSystem::destroy(ts);
  return status;
}
