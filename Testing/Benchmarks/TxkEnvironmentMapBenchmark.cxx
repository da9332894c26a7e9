// Environment-map lookups of a mirror sphere against a supersampled reference, and their cost.
//
// Mirror: the hemisphere of a sphere (radius 0.5) facing the eye at (0, 0, 3), as a grid of
// N x N points with normals n(a, b) = (cos b sin a, sin b, cos b cos a), a, b in (−pi/2, pi/2),
// each point's 1-ring being its 8 grid neighbours. Its reflection directions cover most of the
// sphere of directions, the seam (+Z, behind the eye: the grid's centre column) and both poles
// (b = ±45°) included. Environment: f(d) = 0.5 + 0.5·sin(k·dx)·sin(k·dy)·sin(k·dz), smooth over
// the sphere of directions (no seam, no pole in it), in a lat-long texture whose texels are 4 x 4
// averages of f. Reference: per point, the mean of f over 8 x 8 reflections of the grid cell
// around it (a box of one grid spacing, the sample a vertex stands for). Error: RMS and maximum
// over the visible points, and RMS over those that reflect near the seam (|rx| < 0.05, rz > 0)
// and near a pole (|ry| > 0.97). Footprints: txk::LatLongFootprint (u the shorter way round, u
// scaled by cos(latitude)); "naive": plain u differences and no scaling; "none": a zero footprint
// (level 0). Cost: ns per point on one thread (footprint and lookup, median of 5 runs).
//
// TxkEnvironmentMapBenchmark [--smoke]   (--smoke: a tiny run that only checks the program works)
#include "txk/EnvironmentMap.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

double F(const glm::dvec3& d, double k)
{
  return 0.5 + 0.5 * std::sin(k * d.x) * std::sin(k * d.y) * std::sin(k * d.z);
}

txk::MipPyramid Environment(int width, int height, double k)
{
  txk::TextureImage image(width, height, 1);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      double sum = 0;
      for (int s = 0; s < 16; ++s)
      {
        const glm::dvec2 uv((i + (s % 4 + 0.5) / 4) / width, (j + (s / 4 + 0.5) / 4) / height);
        sum += F(txk::LatLongDirection(uv), k);
      }
      image.Texel(i, j)[0] = static_cast<float>(sum / 16);
    }
  }
  return txk::MipPyramid(std::move(image));
}

const glm::dvec3 Eye(0.0, 0.0, 3.0);

glm::dvec3 Normal(double a, double b)
{
  return { std::cos(b) * std::sin(a), std::sin(b), std::cos(b) * std::cos(a) };
}

// The reflection of the view ray at the mirror point of normal n(a, b).
glm::dvec3 Reflection(double a, double b)
{
  const glm::dvec3 n = Normal(a, b);
  return glm::normalize(txk::Reflect(0.5 * n - Eye, n));
}

// The ablation: plain u differences, no cos(latitude).
txk::Footprint NaiveFootprint(const glm::dvec2& uv, const glm::dvec2* ring, int count)
{
  glm::dvec2 lo(0.0), hi(0.0);
  for (int k = 0; k < count; ++k)
  {
    lo = glm::min(lo, ring[k] - uv);
    hi = glm::max(hi, ring[k] - uv);
  }
  txk::Footprint footprint;
  footprint.dUVdx = { 0.5 * (hi.x - lo.x), 0.0 };
  footprint.dUVdy = { 0.0, 0.5 * (hi.y - lo.y) };
  return footprint;
}

struct Point
{
  glm::dvec3 R;
  glm::dvec2 UV;
  glm::dvec2 Ring[8];
  double Reference;
};

enum class FootprintKind
{
  LatLong,
  Naive,
  None
};

} // namespace

int main(int argc, char** argv)
{
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  const int n = smoke ? 24 : 192;
  const int width = smoke ? 64 : 1024, height = width / 2;
  const double spacing = Pi / n;
  std::printf("mirror grid %d x %d (%.2f deg per cell), lat-long %d x %d (%.2f deg per texel)\n", n,
    n, spacing * 180 / Pi, width, height, 360.0 / width);
  std::printf("%-5s %-12s %-9s %9s %9s %9s %9s %9s\n", "k", "method", "footprint", "rms", "max",
    "rms-seam", "rms-pole", "ns/point");
  for (const double k : { 8.0, 32.0, 96.0 })
  {
    const txk::MipPyramid environment = Environment(width, height, k);
    std::vector<Point> points;
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double a = -Pi / 2 + (i + 0.5) * spacing, b = -Pi / 2 + (j + 0.5) * spacing;
        const glm::dvec3 normal = Normal(a, b);
        if (glm::dot(normal, glm::normalize(Eye - 0.5 * normal)) < 0.2)
        {
          continue; // unseen, or so close to the silhouette that one cell spans half the sky
        }
        Point p;
        p.R = Reflection(a, b);
        p.UV = *txk::LatLongUV(p.R);
        int r = 0;
        for (int dj = -1; dj <= 1; ++dj)
        {
          for (int di = -1; di <= 1; ++di)
          {
            if (di != 0 || dj != 0)
            {
              p.Ring[r++] = *txk::LatLongUV(Reflection(a + di * spacing, b + dj * spacing));
            }
          }
        }
        double sum = 0;
        const int s = smoke ? 2 : 8;
        for (int sj = 0; sj < s; ++sj)
        {
          for (int si = 0; si < s; ++si)
          {
            const double da = ((si + 0.5) / s - 0.5) * spacing, db = ((sj + 0.5) / s - 0.5) * spacing;
            sum += F(Reflection(a + da, b + db), k);
          }
        }
        p.Reference = sum / (s * s);
        points.push_back(p);
      }
    }
    for (const txk::FilterMethod method :
      { txk::FilterMethod::Bilinear, txk::FilterMethod::Trilinear, txk::FilterMethod::Anisotropic,
        txk::FilterMethod::EWA, txk::FilterMethod::Area })
    {
      const char* methodName = method == txk::FilterMethod::Bilinear ? "Bilinear"
        : method == txk::FilterMethod::Trilinear                     ? "Trilinear"
        : method == txk::FilterMethod::Anisotropic                   ? "Anisotropic"
        : method == txk::FilterMethod::EWA                           ? "EWA"
                                                                     : "Area";
      for (const FootprintKind kind :
        { FootprintKind::LatLong, FootprintKind::Naive, FootprintKind::None })
      {
        if ((method == txk::FilterMethod::Bilinear) != (kind == FootprintKind::None))
        {
          continue; // Bilinear ignores footprints; the others get one
        }
        txk::SampleOptions options;
        options.Method = method;
        std::vector<float> values(points.size());
        std::vector<double> times;
        for (int run = 0; run < (smoke ? 1 : 5); ++run)
        {
          const auto start = std::chrono::steady_clock::now();
          for (std::size_t id = 0; id < points.size(); ++id)
          {
            const Point& p = points[id];
            const txk::Footprint footprint = kind == FootprintKind::LatLong
              ? txk::LatLongFootprint(p.UV, p.Ring, 8)
              : kind == FootprintKind::Naive ? NaiveFootprint(p.UV, p.Ring, 8) : txk::Footprint{};
            txk::SampleEnvironment(environment, options, p.R, footprint, &values[id]);
          }
          const std::chrono::duration<double, std::nano> elapsed =
            std::chrono::steady_clock::now() - start;
          times.push_back(elapsed.count() / static_cast<double>(points.size()));
        }
        std::sort(times.begin(), times.end());
        double sum2 = 0, worst = 0, seam2 = 0, pole2 = 0;
        int seamCount = 0, poleCount = 0;
        for (std::size_t id = 0; id < points.size(); ++id)
        {
          const double e = values[id] - points[id].Reference;
          sum2 += e * e;
          worst = std::max(worst, std::abs(e));
          if (std::abs(points[id].R.x) < 0.05 && points[id].R.z > 0)
          {
            seam2 += e * e;
            ++seamCount;
          }
          if (std::abs(points[id].R.y) > 0.97)
          {
            pole2 += e * e;
            ++poleCount;
          }
        }
        std::printf("%-5g %-12s %-9s %9.4f %9.4f %9.4f %9.4f %9.1f\n", k, methodName,
          kind == FootprintKind::LatLong ? "lat-long"
            : kind == FootprintKind::Naive ? "naive"
                                           : "none",
          std::sqrt(sum2 / points.size()), worst, std::sqrt(seam2 / std::max(seamCount, 1)),
          std::sqrt(pole2 / std::max(poleCount, 1)), times[times.size() / 2]);
        if (!std::isfinite(sum2))
        {
          return 1;
        }
      }
    }
    std::printf("(k = %g: %zu points)\n", k, points.size());
  }
  return 0;
}
