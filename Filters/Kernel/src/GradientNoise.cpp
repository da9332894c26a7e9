#include "txk/GradientNoise.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace txk
{

std::uint64_t MixBits(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

namespace
{
// Uniform double in [0, 1) from a 64-bit state, advancing it.
double NextUniform(std::uint64_t& state)
{
  state = MixBits(state);
  return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
}

inline double Fade(double t)
{
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

inline double FadeDerivative(double t)
{
  return 30.0 * t * t * (t * (t - 2.0) + 1.0);
}

// The lattice cell index (mod Period) and the fractional position of one coordinate. floor and
// fmod are exact in double, so huge coordinates reduce without overflow.
inline void Split(double x, int& cell, double& fraction)
{
  const double floored = std::floor(x);
  fraction = x - floored;
  if (std::abs(floored) < 4.0e18)
  {
    // Two's complement & keeps the residue mod 256 right for negative cells too.
    cell = static_cast<int>(static_cast<std::int64_t>(floored) & (GradientNoise::Period - 1));
  }
  else
  {
    double reduced = std::fmod(floored, static_cast<double>(GradientNoise::Period));
    if (reduced < 0.0)
    {
      reduced += GradientNoise::Period;
    }
    cell = static_cast<int>(reduced) & (GradientNoise::Period - 1);
  }
  if (!(fraction < 1.0))
  {
    fraction = 0.0; // x − floor(x) can round up to 1 just below an integer
    cell = (cell + 1) & (GradientNoise::Period - 1);
  }
}

double ComputeBound()
{
  // The sum of weight·distance is symmetric under the cube's reflections; search one octant
  // finely. It peaks at the cell centre (√3/2) — kept general in case the fade changes.
  double best = 0.0;
  const int n = 64;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= i; ++j)
    {
      for (int k = 0; k <= j; ++k)
      {
        const double x = 0.5 * i / n, y = 0.5 * j / n, z = 0.5 * k / n;
        const double u = Fade(x), v = Fade(y), w = Fade(z);
        double sum = 0.0;
        for (int c = 0; c < 8; ++c)
        {
          const int cx = c & 1, cy = (c >> 1) & 1, cz = c >> 2;
          const double weight = (cx ? u : 1 - u) * (cy ? v : 1 - v) * (cz ? w : 1 - w);
          sum += weight * glm::length(glm::dvec3(x - cx, y - cy, z - cz));
        }
        best = std::max(best, sum);
      }
    }
  }
  return best;
}
} // namespace

double GradientNoise::Bound()
{
  static const double bound = ComputeBound();
  return bound;
}

GradientNoise::GradientNoise(std::uint64_t seed)
  : SeedValue(seed)
{
  std::uint64_t state = MixBits(seed ^ 0x5452584b4e4f4953ULL);
  std::array<std::uint8_t, Period> perm;
  for (int i = 0; i < Period; ++i)
  {
    perm[i] = static_cast<std::uint8_t>(i);
  }
  for (int i = Period - 1; i > 0; --i) // Fisher–Yates
  {
    const int j = static_cast<int>(NextUniform(state) * (i + 1));
    std::swap(perm[i], perm[std::min(j, i)]);
  }
  for (int i = 0; i < 2 * Period; ++i)
  {
    this->Permutation[i] = perm[i & (Period - 1)];
  }
  // Directions: a Fibonacci sphere of Period/2 points, whose second moments are isotropic to
  // about 1e-4 (128 independent random directions would be anisotropic by ~10 %, which shows as
  // noise that varies faster along some axes), turned by a random rotation of the seed, plus
  // the negatives so the gradients average to exactly zero.
  const double w = 2.0 * NextUniform(state) - 1.0;
  glm::dvec4 q(w, 2.0 * NextUniform(state) - 1.0, 2.0 * NextUniform(state) - 1.0,
    2.0 * NextUniform(state) - 1.0);
  q /= std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  // Rotation matrix of the unit quaternion (x = real part).
  const double a = q.x, b = q.y, c = q.z, d = q.w;
  const glm::dmat3 rotation(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c),
    2 * (b * c - a * d), a * a - b * b + c * c - d * d, 2 * (c * d + a * b), 2 * (b * d + a * c),
    2 * (c * d - a * b), a * a - b * b - c * c + d * d);
  const int half = Period / 2;
  const double goldenAngle = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < half; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / half;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const glm::dvec3 g = rotation * glm::dvec3(r * std::cos(goldenAngle * i), r * std::sin(goldenAngle * i), z);
    this->Gradients[2 * i] = glm::normalize(g);
    this->Gradients[2 * i + 1] = -this->Gradients[2 * i];
  }
  // Pair members must not sit next to each other in hash order: shuffle the table too.
  for (int i = Period - 1; i > 0; --i)
  {
    const int j = static_cast<int>(NextUniform(state) * (i + 1));
    std::swap(this->Gradients[i], this->Gradients[std::min(j, i)]);
  }
  double sum = 0.0;
  const int n = 32;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int k = 0; k < n; ++k)
      {
        // 8 cells per axis, offset by irrational steps so no sample lands on the lattice.
        sum += std::abs(this->Evaluate(
          { 8.0 * (i + 0.318) / n, 8.0 * (j + 0.577) / n + 11.0, 8.0 * (k + 0.731) / n + 23.0 }));
      }
    }
  }
  this->MeanAbs = sum / (n * n * n);
}

double GradientNoise::Evaluate(const glm::dvec3& p) const
{
  return this->EvaluateWithGradient(p).Value;
}

NoiseSample GradientNoise::EvaluateWithGradient(const glm::dvec3& p) const
{
  NoiseSample result;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
  {
    return result;
  }
  int ix, iy, iz;
  glm::dvec3 f;
  Split(p.x, ix, f.x);
  Split(p.y, iy, f.y);
  Split(p.z, iz, f.z);
  const glm::dvec3 fade(Fade(f.x), Fade(f.y), Fade(f.z));
  const glm::dvec3 dfade(FadeDerivative(f.x), FadeDerivative(f.y), FadeDerivative(f.z));
  const auto& perm = this->Permutation;
  double value = 0.0;
  glm::dvec3 gradient(0.0);
  for (int c = 0; c < 8; ++c)
  {
    const int cx = c & 1, cy = (c >> 1) & 1, cz = c >> 2;
    const int hash = perm[perm[perm[ix + cx] + iy + cy] + iz + cz];
    const glm::dvec3& g = this->Gradients[hash];
    const glm::dvec3 d(f.x - cx, f.y - cy, f.z - cz);
    const double dot = glm::dot(g, d);
    const double wx = cx ? fade.x : 1.0 - fade.x;
    const double wy = cy ? fade.y : 1.0 - fade.y;
    const double wz = cz ? fade.z : 1.0 - fade.z;
    const double sx = cx ? dfade.x : -dfade.x;
    const double sy = cy ? dfade.y : -dfade.y;
    const double sz = cz ? dfade.z : -dfade.z;
    const double weight = wx * wy * wz;
    value += weight * dot;
    gradient += weight * g + dot * glm::dvec3(sx * wy * wz, wx * sy * wz, wx * wy * sz);
  }
  const double scale = 1.0 / Bound();
  result.Value = value * scale;
  result.Gradient = gradient * scale;
  return result;
}

} // namespace txk
