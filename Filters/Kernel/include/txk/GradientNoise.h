// Seeded 3D gradient noise (Perlin's improved noise: quintic fade, hashed lattice gradients) with
// its analytic gradient.
//
// The seed decides everything random: a permutation of 0..255 (the lattice hash) and the
// orientation of 256 gradient directions (128 evenly spread on the unit sphere, randomly rotated,
// plus their negatives), so that the gradients average to exactly zero, the noise has mean zero
// over its period and no direction is preferred. The noise is 0 at every
// lattice point, C2-continuous everywhere and periodic with period 256 along each axis.
//
// Values: divided by the largest value any unit-gradient lattice can reach (Bound), so
// |Evaluate(p)| <= 1 for every seed and point. Coordinates: the integer part is reduced modulo the
// period in double precision before any integer conversion, so no finite coordinate (1e7, 1e300)
// overflows or gives NaN; a NaN or infinite coordinate gives value 0 and gradient 0.
#ifndef txk_GradientNoise_h
#define txk_GradientNoise_h

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>

namespace txk
{

struct NoiseSample
{
  double Value = 0.0;
  glm::dvec3 Gradient{ 0.0 }; // d Value / d p
};

class GradientNoise
{
public:
  explicit GradientNoise(std::uint64_t seed = 0);

  std::uint64_t Seed() const { return this->SeedValue; }

  double Evaluate(const glm::dvec3& p) const;
  NoiseSample EvaluateWithGradient(const glm::dvec3& p) const;

  // max over the unit cell of sum_i w_i(x)·|x − corner_i| for the quintic-fade trilinear weights
  // w_i: no choice of unit gradients can exceed it, so raw/Bound lies in [-1, 1].
  static double Bound();

  // E|noise| over the period, estimated once per seed on a fixed 32³ grid of a jittered
  // 8-cell block (turbulence fades its unresolved octaves to this value).
  double MeanAbsoluteValue() const { return this->MeanAbs; }

  static constexpr int Period = 256;

private:
  std::uint64_t SeedValue;
  std::array<std::uint8_t, 2 * Period> Permutation;
  std::array<glm::dvec3, Period> Gradients;
  double MeanAbs = 0.0;
};

// A 64-bit mixer (SplitMix64) used to derive per-seed and per-octave random numbers.
std::uint64_t MixBits(std::uint64_t x);

} // namespace txk

#endif
