// Bump and normal maps against the analytic normal of the displaced surface, and their cost.
//
// Surface: the plane P(u, v) = (u, v, 0) displaced by z = s·h(u, v), h = 0.5 + 0.5·sin(2πfu)·sin(2πfv)
// (f periods over the texture), whose exact normal is normalize(−s·h_u, −s·h_v, 1). The height
// texture holds h at the texel centres; the normal map holds the exact tangent-space normal
// encoded to RGB in [0, 1] (float, so the only error is the sampling's). At random uv, with a
// footprint of one texel (one sample per texel, the 1:1 regime where the analytic normal is the
// right reference), each method's normal is compared with the exact one: mean, RMS and maximum
// angle in degrees. Cost: ns per point on one thread (median of 5 runs), the lookups included.
//
// TxkSurfaceDetailBenchmark [--smoke]   (--smoke: a tiny run that only checks the program works)
#include "txk/SurfaceDetail.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

struct Field
{
  double Frequency;
  double Scale;
  double H(double u, double v) const
  {
    return 0.5 + 0.5 * std::sin(2 * Pi * Frequency * u) * std::sin(2 * Pi * Frequency * v);
  }
  glm::dvec3 Normal(double u, double v) const
  {
    const double w = 2 * Pi * Frequency;
    const double hu = 0.5 * w * std::cos(w * u) * std::sin(w * v);
    const double hv = 0.5 * w * std::sin(w * u) * std::cos(w * v);
    return glm::normalize(glm::dvec3(-this->Scale * hu, -this->Scale * hv, 1.0));
  }
};

txk::MipPyramid HeightTexture(const Field& field, int size)
{
  txk::TextureImage image(size, size, 1);
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      image.Texel(i, j)[0] = static_cast<float>(field.H((i + 0.5) / size, (j + 0.5) / size));
    }
  }
  return txk::MipPyramid(std::move(image));
}

txk::MipPyramid NormalTexture(const Field& field, int size)
{
  txk::TextureImage image(size, size, 3);
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      // The plane's frame is T = x, B = y, N = z: tangent space is world space here.
      const glm::dvec3 n = field.Normal((i + 0.5) / size, (j + 0.5) / size);
      for (int c = 0; c < 3; ++c)
      {
        image.Texel(i, j)[c] = static_cast<float>(0.5 * (n[c] + 1.0));
      }
    }
  }
  return txk::MipPyramid(std::move(image));
}

struct Score
{
  double Mean = 0, Rms = 0, Max = 0, NsPerPoint = 0;
  bool Finite = true;
};

template <typename F>
Score Measure(const Field& field, const std::vector<glm::dvec2>& uvs, F normalAt)
{
  Score score;
  for (const glm::dvec2& uv : uvs)
  {
    const glm::dvec3 n = normalAt(uv);
    if (!(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)))
    {
      score.Finite = false;
      continue;
    }
    const double c = std::clamp(glm::dot(n, field.Normal(uv.x, uv.y)), -1.0, 1.0);
    const double degrees = std::acos(c) * 180.0 / Pi;
    score.Mean += degrees;
    score.Rms += degrees * degrees;
    score.Max = std::max(score.Max, degrees);
  }
  score.Mean /= uvs.size();
  score.Rms = std::sqrt(score.Rms / uvs.size());
  std::vector<double> times;
  double sink = 0;
  for (int run = 0; run < 5; ++run)
  {
    const auto start = std::chrono::steady_clock::now();
    for (const glm::dvec2& uv : uvs)
    {
      sink += normalAt(uv).z;
    }
    const auto stop = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / uvs.size());
  }
  std::sort(times.begin(), times.end());
  score.NsPerPoint = times[2] + 0.0 * sink;
  return score;
}

const char* MethodName(txk::FilterMethod method)
{
  switch (method)
  {
    case txk::FilterMethod::Bilinear:
      return "bilinear";
    case txk::FilterMethod::Trilinear:
      return "trilinear";
    case txk::FilterMethod::Anisotropic:
      return "anisotropic";
    case txk::FilterMethod::EWA:
      return "ewa";
    default:
      return "other";
  }
}

} // namespace

int main(int argc, char** argv)
{
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  const int points = smoke ? 2000 : 200000;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<glm::dvec2> uvs(points);
  for (auto& uv : uvs)
  {
    uv = { uniform(rng), uniform(rng) };
  }
  bool allFinite = true;
  std::printf("kind,size,periods,scale,method,mean_deg,rms_deg,max_deg,ns_per_point\n");
  const int sizes[] = { 256, 1024 };
  const double periods[] = { 4.0, 16.0 };
  for (const int size : sizes)
  {
    if (smoke && size > 256)
    {
      continue;
    }
    for (const double f : periods)
    {
      // Slopes up to s·π·f: keep the steepest tilt near 45°-60° whatever f.
      const Field field{ f, 0.5 / f };
      const txk::MipPyramid heights = HeightTexture(field, size);
      const txk::MipPyramid normals = NormalTexture(field, size);
      txk::Footprint footprint;
      footprint.dUVdx = { 1.0 / size, 0.0 };
      footprint.dUVdy = { 0.0, 1.0 / size };
      const glm::dvec3 n{ 0, 0, 1 }, dPdu{ 1, 0, 0 }, dPdv{ 0, 1, 0 };
      for (const txk::FilterMethod method : { txk::FilterMethod::Bilinear, txk::FilterMethod::Trilinear,
             txk::FilterMethod::Anisotropic, txk::FilterMethod::EWA })
      {
        txk::SampleOptions options;
        options.Method = method;
        const Score bump = Measure(field, uvs, [&](const glm::dvec2& uv) {
          return txk::BumpMappedNormal(heights, options, uv, footprint, n, dPdu, dPdv, field.Scale);
        });
        const Score mapped = Measure(field, uvs, [&](const glm::dvec2& uv) {
          return txk::SampleNormalMap(normals, options, uv, footprint, n, dPdu, dPdv);
        });
        allFinite = allFinite && bump.Finite && mapped.Finite;
        std::printf("bump,%d,%g,%g,%s,%.4f,%.4f,%.4f,%.1f\n", size, f, field.Scale,
          MethodName(method), bump.Mean, bump.Rms, bump.Max, bump.NsPerPoint);
        std::printf("normal-map,%d,%g,%g,%s,%.4f,%.4f,%.4f,%.1f\n", size, f, field.Scale,
          MethodName(method), mapped.Mean, mapped.Rms, mapped.Max, mapped.NsPerPoint);
      }
      // Displacement: the point against the exact displaced point (height error in world units).
      txk::SampleOptions options;
      double maxError = 0;
      for (const glm::dvec2& uv : uvs)
      {
        const double h = txk::SampleHeight(heights, options, uv, footprint);
        const glm::dvec3 p = txk::Displace({ uv.x, uv.y, 0 }, { 0, 0, 1 }, h, field.Scale, 0.0);
        maxError = std::max(maxError, std::abs(p.z - field.Scale * field.H(uv.x, uv.y)));
      }
      // Reported in the degree columns' places: the largest height error in world units and as a
      // fraction of the height range (Scale).
      std::printf("displacement,%d,%g,%g,trilinear,max_abs_error=%.3g,max_relative_error=%.3g,,\n",
        size, f, field.Scale, maxError, maxError / field.Scale);
    }
  }
  if (!allFinite)
  {
    std::fprintf(stderr, "a method gave a non-finite normal\n");
    return 1;
  }
  return 0;
}
