#include "txk/TextureSampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace txk
{

namespace
{
// The small functions of the hot paths are forced inline: the compiler's size heuristics otherwise
// keep several of them out of line in the many method x channel x wrap instantiations.
#if defined(__GNUC__)
#define TXK_HOT inline __attribute__((always_inline))
#else
#define TXK_HOT inline
#endif

// Texel coordinates are clamped to ±2^62 before conversion to int64: far beyond any precision a
// double keeps in its fraction, and index + 1 or 2n cannot overflow.
constexpr double CoordinateLimit = 4.611686018427388e18;

// Splits a texel coordinate into floor (int64) and fraction in [0, 1).
// The floor is an int64 conversion and a correction: std::floor is a library call on plain
// x86-64, and lookups do two of these per bilinear tap. Exact: below 2^53 the conversion
// truncates exactly, above it every double is an integer.
TXK_HOT std::int64_t SplitCoordinate(double x, double& fraction)
{
  x = std::min(std::max(x, -CoordinateLimit), CoordinateLimit);
  std::int64_t i = static_cast<std::int64_t>(x);
  i -= static_cast<double>(i) > x ? 1 : 0;
  fraction = x - static_cast<double>(i);
  return i;
}

// One pyramid level as the lookups see it (precomputed by the pyramid).
using Level = MipLevelView;

// WrapTexel without the 64-bit division for the power-of-two sides of Repeat and Mirror (the
// common case of out-of-range indices, e.g. a repeating texture seen far away).
inline std::int64_t WrapFast(std::int64_t i, std::int64_t n, std::int64_t mask, WrapMode mode)
{
  if (static_cast<std::uint64_t>(i) < static_cast<std::uint64_t>(n))
  {
    return i;
  }
  if (mask >= 0)
  {
    if (mode == WrapMode::Repeat)
    {
      return i & mask; // two's complement: also right for negative i
    }
    if (mode == WrapMode::Mirror)
    {
      const std::int64_t r = i & (2 * mask + 1);
      return r < n ? r : 2 * n - 1 - r;
    }
  }
  return WrapTexel(i, n, mode);
}

// The wrapped indices of i and i + 1 (one division at most).
inline void WrapPair(std::int64_t i, std::int64_t n, std::int64_t mask, WrapMode mode,
  std::int64_t& a, std::int64_t& b)
{
  a = WrapFast(i, n, mask, mode);
  if (mode == WrapMode::Repeat && a >= 0)
  {
    b = a + 1 == n ? 0 : a + 1;
  }
  else
  {
    b = WrapFast(i + 1, n, mask, mode);
  }
}

// The per-call constants every lookup needs.
struct Context
{
  const MipPyramid* Pyramid;
  WrapMode WrapU;
  WrapMode WrapV;
  const float* Border;
  int Levels;
  const MipLevelView* Complete; // all levels, if all are built (the usual case): no checks

  // Level k in [0, Levels - 1].
  TXK_HOT const Level& At(int k) const
  {
    return this->Complete ? this->Complete[k] : this->Pyramid->View(k);
  }
};

// Texel (x, y) after wrapping, or the border colour. RepeatMask: both axes Repeat on power-of-two
// sides, where every level wraps by a bit mask (no branches, no Border).
template <int C, bool RepeatMask>
TXK_HOT const float* Fetch(const Context& ctx, const Level& level, std::int64_t x, std::int64_t y)
{
  if constexpr (RepeatMask)
  {
    return level.Data + ((y & level.MaskY) * level.Width + (x & level.MaskX)) * C;
  }
  x = WrapFast(x, level.Width, level.MaskX, ctx.WrapU);
  y = WrapFast(y, level.Height, level.MaskY, ctx.WrapV);
  if ((x | y) < 0)
  {
    return ctx.Border;
  }
  return level.Data + (y * level.Width + x) * C;
}

template <int C>
TXK_HOT void Accumulate(float* acc, const float* texel, float weight)
{
  for (int ch = 0; ch < C; ++ch)
  {
    acc[ch] += weight * texel[ch];
  }
}

// acc += weight · (texel containing uv).
template <int C, bool RepeatMask>
TXK_HOT void PointAdd(const Context& ctx, const Level& level, const glm::dvec2& uv, float weight,
  float* acc)
{
  double fx, fy;
  const std::int64_t x = SplitCoordinate(uv.x * level.DWidth, fx);
  const std::int64_t y = SplitCoordinate(uv.y * level.DHeight, fy);
  Accumulate<C>(acc, Fetch<C, RepeatMask>(ctx, level, x, y), weight);
}

// acc += weight · (the lecture's lerp of lerps around the texel centres).
// Same, at texel-space coordinates (tx, ty) = uv · size - 0.5 (texel centres at integers).
template <int C, bool RepeatMask>
TXK_HOT void BilinearAtTexel(const Context& ctx, const Level& level, double tx, double ty,
  float weight, float* acc)
{
  double fxd, fyd;
  const std::int64_t x0 = SplitCoordinate(tx, fxd);
  const std::int64_t y0 = SplitCoordinate(ty, fyd);
  const float fx = static_cast<float>(fxd);
  const float fy = static_cast<float>(fyd);
  const float* t00;
  const float* t10;
  const float* t01;
  const float* t11;
  if constexpr (RepeatMask)
  {
    const std::int64_t xa = x0 & level.MaskX, xb = (x0 + 1) & level.MaskX;
    const float* rowA = level.Data + (y0 & level.MaskY) * level.Width * C;
    const float* rowB = level.Data + ((y0 + 1) & level.MaskY) * level.Width * C;
    t00 = rowA + xa * C;
    t10 = rowA + xb * C;
    t01 = rowB + xa * C;
    t11 = rowB + xb * C;
  }
  else
  {
    // Wrap each of the two columns and rows once (not once per tap).
    std::int64_t xa, xb, ya, yb;
    WrapPair(x0, level.Width, level.MaskX, ctx.WrapU, xa, xb);
    WrapPair(y0, level.Height, level.MaskY, ctx.WrapV, ya, yb);
    const std::int64_t rowA = ya * level.Width;
    const std::int64_t rowB = yb * level.Width;
    t00 = (xa | ya) < 0 ? ctx.Border : level.Data + (rowA + xa) * C;
    t10 = (xb | ya) < 0 ? ctx.Border : level.Data + (rowA + xb) * C;
    t01 = (xa | yb) < 0 ? ctx.Border : level.Data + (rowB + xa) * C;
    t11 = (xb | yb) < 0 ? ctx.Border : level.Data + (rowB + xb) * C;
  }
  for (int ch = 0; ch < C; ++ch)
  {
    const float bottom = t00[ch] + fx * (t10[ch] - t00[ch]);
    const float top = t01[ch] + fx * (t11[ch] - t01[ch]);
    acc[ch] += weight * (bottom + fy * (top - bottom));
  }
}

template <int C, bool RepeatMask = false>
TXK_HOT void BilinearAdd(const Context& ctx, const Level& level, const glm::dvec2& uv,
  float weight, float* acc)
{
  BilinearAtTexel<C, RepeatMask>(ctx, level, uv.x * level.DWidth - 0.5, uv.y * level.DHeight - 0.5, weight, acc);
}

// acc += weight · Σ bilinear at first + i·step (uv), i < count: the anisotropic probes on one
// level, stepping in texel space.
template <int C, bool RepeatMask>
inline void BilinearLineAdd(const Context& ctx, const Level& level, const glm::dvec2& first,
  const glm::dvec2& step, int count, float weight, float* acc)
{
  const double x0 = first.x * level.DWidth - 0.5, y0 = first.y * level.DHeight - 0.5;
  const double dx = step.x * level.DWidth, dy = step.y * level.DHeight;
  for (int i = 0; i < count; ++i)
  {
    BilinearAtTexel<C, RepeatMask>(ctx, level, x0 + i * dx, y0 + i * dy, weight, acc);
  }
}

// The adjacent levels of a (clamped) LOD and the weight of the coarser one.
struct LevelPair
{
  int Fine;
  int Coarse;
  float T;
};

TXK_HOT LevelPair PairFor(double lod, int levels)
{
  const double k = static_cast<double>(static_cast<int>(lod)); // lod >= 0: floor
  LevelPair pair;
  pair.Fine = static_cast<int>(k);
  pair.Coarse = std::min(pair.Fine + 1, levels - 1);
  pair.T = static_cast<float>(lod - k);
  if (pair.Coarse == pair.Fine || !(pair.T > 0.0f))
  {
    pair.Coarse = pair.Fine; // an integer LOD touches (and builds) one level only
    pair.T = 0.0f;
  }
  return pair;
}

TXK_HOT int NearestLevel(double lod)
{
  return static_cast<int>(lod + 0.5); // lod >= 0: round half up
}

TXK_HOT double SafeBias(double bias)
{
  return std::isfinite(bias) ? bias : 0.0;
}

// log2(x) for finite x > 0 to about 1e-8 (exact at powers of two), without the library call:
// x = 2^e · m with m in [√½, √2), log2(m) = 2/ln2 · atanh(t), t = (m-1)/(m+1), |t| < 0.172.
// Anything else goes to std::log2 (0 -> -inf, inf -> inf, subnormals).
TXK_HOT double FastLog2(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0 || biased == 0x7ff || (bits >> 63) != 0)
  {
    return std::log2(x);
  }
  int e = biased - 1023;
  bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL; // m in [1, 2)
  double m;
  std::memcpy(&m, &bits, sizeof m);
  if (m > 1.4142135623730951)
  {
    m *= 0.5;
    ++e;
  }
  const double t = (m - 1.0) / (m + 1.0);
  const double t2 = t * t;
  const double series = t * (2.0 + t2 * (2.0 / 3 + t2 * (2.0 / 5 + t2 * (2.0 / 7 + t2 * (2.0 / 9)))));
  return e + series * 1.4426950408889634; // ln(m) · 1/ln2
}

// Trilinear (or its one-level form) at a given LOD into acc with a weight.
template <int C, bool RepeatMask>
TXK_HOT void TrilinearAdd(const Context& ctx, const Level& fine, const Level& coarse,
  const LevelPair& pair, const glm::dvec2& uv, float weight, float* acc)
{
  BilinearAdd<C, RepeatMask>(ctx, fine, uv, weight * (1.0f - pair.T), acc);
  if (pair.T > 0.0f)
  {
    BilinearAdd<C, RepeatMask>(ctx, coarse, uv, weight * pair.T, acc);
  }
}

// ---- Anisotropic ----
// The width-blend LOD (Footprint.h, LectureWidthBlend) of a width d >= 0 (not NaN), as the levels
// it lerps: d·2^bias = m·2^e gives levels e and e+1 with weight m - 1 on e+1 (clamped to the
// pyramid), straight from the bits of the double.
TXK_HOT LevelPair WidthBlendPair(double d, double bias, int levels)
{
  if (bias != 0.0 && d > 0.0 && !std::isinf(d)) // the bias does not move 0 or inf (no 0·inf)
  {
    d *= std::exp2(bias);
  }
  std::uint64_t bits;
  std::memcpy(&bits, &d, sizeof bits);
  const int e = static_cast<int>(bits >> 52) - 1023; // d >= 0: no sign bit
  if (e < 0)
  {
    return { 0, 0, 0.0f }; // d < 1 (also 0 and subnormals): level 0
  }
  if (e >= levels - 1)
  {
    return { levels - 1, levels - 1, 0.0f }; // also inf
  }
  bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
  double m;
  std::memcpy(&m, &bits, sizeof m);
  const float t = static_cast<float>(m - 1.0);
  return { e, t > 0.0f ? e + 1 : e, t }; // m = 1: one level only (as PairFor)
}

// Gaussian-weighted probes (ProbeWeighting::Gaussian). Along the major axis the target is a
// Gaussian of the one-pixel box's variance, sigma² = Major²/12; the probes' own filter (a level-k
// bilinear tap is a 2^k box convolved with a 2^k tent) already adds about ProbeVariance·width²
// along it, so the probe positions get sigma² = Major²/12 - ProbeVariance·width² (none left: one
// probe). 2·h + 1 probes, one every <= `width` texels over ±GaussianProbeReach·sigma (h <= 64),
// weighted by exp(-x²/2sigma²) and renormalised. ProbeVariance = 0.1 (not the 0.25 of a bare
// level-k tap: the tent's tails are shared with the neighbouring probes) and the reach 2.5 were
// the most accurate on TxkTextureBenchmark's Gaussian reference (0.25, 0.15, 0.05 and reach 3
// measured lower or slower).
constexpr double GaussianProbeReach = 2.5;
constexpr double GaussianProbeVariance = 0.1;

template <int C, bool RepeatMask>
void GaussianProbesAdd(const Context& ctx, const glm::dvec2& uv, const FootprintAxes& axes,
  double width, const Level& fine, const Level& coarse, const LevelPair& pair, float* acc)
{
  const Level& base = ctx.At(0);
  const double sigma2 =
    axes.Major * axes.Major / 12.0 - GaussianProbeVariance * width * width;
  // width > 0 here unless Major is 0 too (then sigma2 = 0): no division by 0.
  const int half = sigma2 > 0.0
    ? static_cast<int>(std::min(64.0, std::ceil(GaussianProbeReach * std::sqrt(sigma2) / width)))
    : 0;
  if (half == 0)
  {
    TrilinearAdd<C, RepeatMask>(ctx, fine, coarse, pair, uv, 1.0f, acc);
    return;
  }
  const double sigma = std::sqrt(sigma2);
  const double spacing = GaussianProbeReach * sigma / half; // texels, <= width
  const glm::dvec2 step{ axes.MajorDirection.x * spacing / base.DWidth,
    axes.MajorDirection.y * spacing / base.DHeight };
  float weights[2 * 64 + 1];
  double total = 0.0;
  for (int i = -half; i <= half; ++i)
  {
    const double x = i * spacing / sigma;
    const double w = std::exp(-0.5 * x * x);
    weights[i + half] = static_cast<float>(w);
    total += w;
  }
  const glm::dvec2 first = uv - step * static_cast<double>(half);
  for (int i = 0; i <= 2 * half; ++i)
  {
    const float w = static_cast<float>(weights[i] / total);
    TrilinearAdd<C, RepeatMask>(ctx, fine, coarse, pair, first + step * static_cast<double>(i), w, acc);
  }
}

template <int C, bool RepeatMask>
void AnisotropicAdd(const Context& ctx, const SampleOptions& options, const glm::dvec2& uv,
  const Footprint& footprint, float* acc)
{
  const Level& base = ctx.At(0);
  const FootprintAxes axes =
    EllipseAxes(footprint, static_cast<int>(base.Width), static_cast<int>(base.Height));
  if (!axes.Finite())
  {
    BilinearAdd<C>(ctx, ctx.At(ctx.Levels - 1), uv, 1.0f, acc);
    return;
  }
  const int maxAniso = std::clamp(options.MaxAnisotropy, 1, 64);
  int probes = 1;
  if (axes.Minor * maxAniso <= axes.Major)
  {
    probes = axes.Major > 0.0 ? maxAniso : 1;
  }
  else
  {
    probes = std::max(1, static_cast<int>(std::ceil(axes.Major / axes.Minor)));
  }
  const double width = std::max(axes.Minor, axes.Major / maxAniso);
  // The width-blend rules also blend the probes' levels linearly in width (sharper, see
  // LodRule::LectureWidthBlend); the other rules by log2(width).
  const bool widthBlend =
    options.Rule == LodRule::LectureWidthBlend || options.Rule == LodRule::AxisWidthBlend;
  const LevelPair pair = widthBlend
    ? WidthBlendPair(width, SafeBias(options.LodBias), ctx.Levels)
    : PairFor(std::clamp(FastLog2(width) + SafeBias(options.LodBias), 0.0, double(ctx.Levels - 1)),
        ctx.Levels);
  const Level& fine = ctx.At(pair.Fine);
  const Level& coarse = ctx.At(pair.Coarse);
  // Probe spacing in uv: Major texels along the axis, split into `probes` equal parts.
  const double spacing = axes.Major / probes;
  const glm::dvec2 step{ axes.MajorDirection.x * spacing / base.DWidth,
    axes.MajorDirection.y * spacing / base.DHeight };
  const glm::dvec2 first = uv - step * (0.5 * (probes - 1));
  if (options.ProbeWeights == ProbeWeighting::Gaussian)
  {
    GaussianProbesAdd<C, RepeatMask>(ctx, uv, axes, width, fine, coarse, pair, acc);
    return;
  }
  const float weight = 1.0f / static_cast<float>(probes);
  // Level by level (the same as trilinear per probe, with better locality).
  BilinearLineAdd<C, RepeatMask>(ctx, fine, first, step, probes, weight * (1.0f - pair.T), acc);
  if (pair.T > 0.0f)
  {
    BilinearLineAdd<C, RepeatMask>(ctx, coarse, first, step, probes, weight * pair.T, acc);
  }
}

// ---- EWA ----
constexpr int GaussianTableSize = 1024;
constexpr double GaussianAlpha = 2.0;

// exp(-α r²) - exp(-α) for r² in [0, 1], sampled at r² = i / GaussianTableSize, plus a guard.
const std::array<float, GaussianTableSize + 2>& GaussianTable()
{
  static const std::array<float, GaussianTableSize + 2> table = [] {
    std::array<float, GaussianTableSize + 2> t{};
    const double floor = std::exp(-GaussianAlpha);
    for (int i = 0; i <= GaussianTableSize; ++i)
    {
      const double r2 = static_cast<double>(i) / GaussianTableSize;
      t[i] = static_cast<float>(std::exp(-GaussianAlpha * r2) - floor);
    }
    t[GaussianTableSize + 1] = 0.0f;
    return t;
  }();
  return table;
}

inline float GaussianWeight(const float* table, double r2)
{
  const double x = r2 * GaussianTableSize;
  const int i = static_cast<int>(x);
  const float f = static_cast<float>(x - i);
  return table[i] + f * (table[i + 1] - table[i]);
}

// Normalised EWA over one level; the ellipse is given by its covariance in level-0 texels.
// Returns false if no texel got weight (cannot happen with semi-axes >= 1, kept as a guard).
template <int C>
bool EWALevel(const Context& ctx, int k, const glm::dvec2& uv, double c00, double c01,
  double c11, float* out)
{
  const Level& base = ctx.At(0);
  const Level& level = ctx.At(k);
  const bool coarsest = level.Width == 1 && level.Height == 1;
  if (coarsest && ctx.WrapU != WrapMode::Border && ctx.WrapV != WrapMode::Border)
  {
    std::copy(level.Data, level.Data + C, out); // every texel the ellipse can touch is this one
    return true;
  }
  // The covariance in this level's texels.
  const double sx = level.DWidth / base.DWidth;
  const double sy = level.DHeight / base.DHeight;
  c00 *= sx * sx;
  c01 *= sx * sy;
  c11 *= sy * sy;
  // Widen to >= 1 texel per semi-axis (no holes when magnifying) and bound the work (only the
  // coarsest level can get large ellipses: elsewhere the LOD keeps them to a few texels).
  const double maxVariance = coarsest ? 64.0 : 262144.0;
  const double half = 0.5 * (c00 - c11);
  const double root = std::sqrt(half * half + c01 * c01);
  const double mean = 0.5 * (c00 + c11);
  const double l1 = std::clamp(mean + root, 1.0, maxVariance);
  const double l2 = std::clamp(mean - root, 1.0, maxVariance);
  glm::dvec2 v1 = half >= 0.0 ? glm::dvec2{ half + root, c01 } : glm::dvec2{ c01, root - half };
  const double n1 = std::sqrt(v1.x * v1.x + v1.y * v1.y);
  v1 = n1 > 0.0 ? v1 / n1 : glm::dvec2{ 1.0, 0.0 };
  const glm::dvec2 v2{ -v1.y, v1.x };
  // Covariance after widening (for the row extent) and its inverse, the quadratic form r².
  const double e11 = l1 * v1.y * v1.y + l2 * v2.y * v2.y;
  const double qa = v1.x * v1.x / l1 + v2.x * v2.x / l2;
  const double qb = v1.x * v1.y / l1 + v2.x * v2.y / l2;
  const double qc = v1.y * v1.y / l1 + v2.y * v2.y / l2;
  // Centre relative to the integer texel base (texel centres at integer local coordinates).
  double fx, fy;
  const std::int64_t bx = SplitCoordinate(uv.x * level.DWidth - 0.5, fx);
  const std::int64_t by = SplitCoordinate(uv.y * level.DHeight - 0.5, fy);
  const double extentY = std::sqrt(e11);
  const float* table = GaussianTable().data();
  double sum[C] = {};
  double weightSum = 0.0;
  const int rowFirst = static_cast<int>(std::ceil(fy - extentY));
  const int rowLast = static_cast<int>(std::floor(fy + extentY));
  for (int j = rowFirst; j <= rowLast; ++j)
  {
    const double dy = j - fy;
    // qa dx² + 2 qb dy dx + (qc dy² - 1) <= 0
    const double b = qb * dy;
    const double disc = b * b - qa * (qc * dy * dy - 1.0);
    if (!(disc > 0.0))
    {
      continue;
    }
    const double s = std::sqrt(disc);
    const int colFirst = static_cast<int>(std::ceil(fx + (-b - s) / qa));
    const int colLast = static_cast<int>(std::floor(fx + (-b + s) / qa));
    const std::int64_t y = WrapFast(by + j, level.Height, level.MaskY, ctx.WrapV);
    for (int i = colFirst; i <= colLast; ++i)
    {
      const double dx = i - fx;
      const double r2 = qa * dx * dx + 2.0 * b * dx + qc * dy * dy;
      if (!(r2 < 1.0))
      {
        continue;
      }
      const float w = GaussianWeight(table, r2);
      const std::int64_t x = WrapFast(bx + i, level.Width, level.MaskX, ctx.WrapU);
      const float* texel =
        (x | y) < 0 ? ctx.Border : level.Data + (y * level.Width + x) * C;
      for (int ch = 0; ch < C; ++ch)
      {
        sum[ch] += static_cast<double>(w) * texel[ch];
      }
      weightSum += w;
    }
  }
  if (!(weightSum > 0.0))
  {
    return false;
  }
  for (int ch = 0; ch < C; ++ch)
  {
    out[ch] = static_cast<float>(sum[ch] / weightSum);
  }
  return true;
}

template <int C>
void EWAAdd(const Context& ctx, const SampleOptions& options, const glm::dvec2& uv,
  const Footprint& footprint, float* acc)
{
  const Level& base = ctx.At(0);
  const FootprintAxes axes =
    EllipseAxes(footprint, static_cast<int>(base.Width), static_cast<int>(base.Height));
  if (!axes.Finite() || axes.Major > 1e150)
  {
    BilinearAdd<C>(ctx, ctx.At(ctx.Levels - 1), uv, 1.0f, acc);
    return;
  }
  const int maxAniso = std::clamp(options.MaxAnisotropy, 1, 64);
  const double major = axes.Major;
  const double minor = std::max(axes.Minor, major / maxAniso);
  const double lod =
    std::clamp(std::log2(minor) + SafeBias(options.LodBias), 0.0, double(ctx.Levels - 1));
  const LevelPair pair = PairFor(lod, ctx.Levels);
  // Covariance of the ellipse in level-0 texels: major² e1 e1ᵀ + minor² e2 e2ᵀ.
  const glm::dvec2 e1 = axes.MajorDirection;
  const glm::dvec2 e2{ -e1.y, e1.x };
  const double a2 = major * major;
  const double b2 = minor * minor;
  const double c00 = a2 * e1.x * e1.x + b2 * e2.x * e2.x;
  const double c01 = a2 * e1.x * e1.y + b2 * e2.x * e2.y;
  const double c11 = a2 * e1.y * e1.y + b2 * e2.y * e2.y;
  float fine[C];
  if (!EWALevel<C>(ctx, pair.Fine, uv, c00, c01, c11, fine))
  {
    BilinearAdd<C>(ctx, ctx.At(pair.Fine), uv, 1.0f, acc);
    return;
  }
  float coarse[C];
  if (pair.T > 0.0f && EWALevel<C>(ctx, pair.Coarse, uv, c00, c01, c11, coarse))
  {
    for (int ch = 0; ch < C; ++ch)
    {
      acc[ch] += fine[ch] + pair.T * (coarse[ch] - fine[ch]);
    }
    return;
  }
  Accumulate<C>(acc, fine, 1.0f);
}

// ---- Area ----
struct Polygon
{
  static constexpr int Capacity = 12;
  double X[Capacity];
  double Y[Capacity];
  int Count = 0;
};

// Sutherland-Hodgman against one axis-aligned half-plane: keeps sign·(coord - bound) <= 0.
template <bool AlongX>
void ClipHalfPlane(const Polygon& in, double bound, double sign, Polygon& out)
{
  out.Count = 0;
  if (in.Count == 0)
  {
    return;
  }
  int prev = in.Count - 1;
  double prevSide = sign * ((AlongX ? in.X[prev] : in.Y[prev]) - bound);
  for (int i = 0; i < in.Count; ++i)
  {
    const double side = sign * ((AlongX ? in.X[i] : in.Y[i]) - bound);
    if ((side <= 0.0) != (prevSide <= 0.0))
    {
      const double t = prevSide / (prevSide - side);
      double x = in.X[prev] + t * (in.X[i] - in.X[prev]);
      double y = in.Y[prev] + t * (in.Y[i] - in.Y[prev]);
      (AlongX ? x : y) = bound; // exact on the clip line
      out.X[out.Count] = x;
      out.Y[out.Count] = y;
      ++out.Count;
    }
    if (side <= 0.0)
    {
      out.X[out.Count] = in.X[i];
      out.Y[out.Count] = in.Y[i];
      ++out.Count;
    }
    prev = i;
    prevSide = side;
  }
}

double PolygonArea(const Polygon& p)
{
  double twice = 0.0;
  for (int i = 0, j = p.Count - 1; i < p.Count; j = i++)
  {
    twice += p.X[j] * p.Y[i] - p.X[i] * p.Y[j];
  }
  return 0.5 * std::abs(twice);
}

// The footprint parallelogram around local centre (cx, cy) with edges ex, ey.
Polygon Parallelogram(double cx, double cy, const glm::dvec2& ex, const glm::dvec2& ey)
{
  Polygon p;
  const double hx[4] = { -0.5, 0.5, 0.5, -0.5 };
  const double hy[4] = { -0.5, -0.5, 0.5, 0.5 };
  for (int i = 0; i < 4; ++i)
  {
    p.X[i] = cx + hx[i] * ex.x + hy[i] * ey.x;
    p.Y[i] = cy + hx[i] * ex.y + hy[i] * ey.y;
  }
  p.Count = 4;
  return p;
}

// The x interval where the horizontal line at height y crosses a convex polygon; false if it
// does not.
bool Chord(const Polygon& p, double y, double& lo, double& hi)
{
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (int i = 0, j = p.Count - 1; i < p.Count; j = i++)
  {
    const double y0 = p.Y[j], y1 = p.Y[i];
    if ((y0 <= y && y <= y1) || (y1 <= y && y <= y0))
    {
      double x;
      if (y0 == y1)
      {
        lo = std::min({ lo, p.X[i], p.X[j] });
        hi = std::max({ hi, p.X[i], p.X[j] });
        continue;
      }
      x = p.X[j] + (y - y0) / (y1 - y0) * (p.X[i] - p.X[j]);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  return lo <= hi;
}

// Exact coverage-weighted texel average on one level (edges in this level's texels).
template <int C>
void AreaLevel(const Context& ctx, const Level& level, const glm::dvec2& uv,
  const glm::dvec2& ex, const glm::dvec2& ey, float* out)
{
  // Texel i covers [i, i+1] in local coordinates relative to the centre's texel.
  double fx, fy;
  const std::int64_t bx = SplitCoordinate(uv.x * level.DWidth, fx);
  const std::int64_t by = SplitCoordinate(uv.y * level.DHeight, fy);
  const Polygon shape = Parallelogram(fx, fy, ex, ey);
  const bool single = level.Width == 1 && level.Height == 1;
  if (single)
  {
    // One texel: only Border axes tell cells apart, so the integral is one clip.
    Polygon a = shape, b;
    if (ctx.WrapU == WrapMode::Border)
    {
      ClipHalfPlane<true>(a, static_cast<double>(-bx), -1.0, b);
      ClipHalfPlane<true>(b, static_cast<double>(1 - bx), 1.0, a);
    }
    if (ctx.WrapV == WrapMode::Border)
    {
      ClipHalfPlane<false>(a, static_cast<double>(-by), -1.0, b);
      ClipHalfPlane<false>(b, static_cast<double>(1 - by), 1.0, a);
    }
    const double total = PolygonArea(shape);
    const double inside = std::min(PolygonArea(a), total);
    const double w = total > 0.0 ? inside / total : 1.0;
    for (int ch = 0; ch < C; ++ch)
    {
      out[ch] = static_cast<float>(w * level.Data[ch] + (1.0 - w) * ctx.Border[ch]);
    }
    return;
  }
  double minY = shape.Y[0], maxY = shape.Y[0];
  for (int i = 1; i < 4; ++i)
  {
    minY = std::min(minY, shape.Y[i]);
    maxY = std::max(maxY, shape.Y[i]);
  }
  double sum[C] = {};
  double weightSum = 0.0;
  const std::int64_t rowFirst = static_cast<std::int64_t>(std::floor(minY));
  const std::int64_t rowEnd = static_cast<std::int64_t>(std::ceil(maxY));
  Polygon strip, tmp, left;
  for (std::int64_t j = rowFirst; j < rowEnd; ++j)
  {
    ClipHalfPlane<false>(shape, static_cast<double>(j), -1.0, tmp);
    ClipHalfPlane<false>(tmp, static_cast<double>(j + 1), 1.0, strip);
    if (strip.Count < 3)
    {
      continue;
    }
    const double rowArea = PolygonArea(strip);
    if (!(rowArea > 0.0))
    {
      continue;
    }
    double minX = strip.X[0], maxX = strip.X[0];
    for (int i = 1; i < strip.Count; ++i)
    {
      minX = std::min(minX, strip.X[i]);
      maxX = std::max(maxX, strip.X[i]);
    }
    const std::int64_t y = WrapFast(by + j, level.Height, level.MaskY, ctx.WrapV);
    const std::int64_t colFirst = static_cast<std::int64_t>(std::floor(minX));
    const std::int64_t colEnd = static_cast<std::int64_t>(std::ceil(maxX));
    // Cells the shape covers completely (weight exactly 1) need no clipping: they lie between
    // the largest left end and the smallest right end of the shape's chords at y = j and j + 1
    // (the left boundary of a convex shape is convex, the right one concave).
    std::int64_t fullFirst = colEnd, fullEnd = colEnd;
    double lo0, hi0, lo1, hi1;
    if (Chord(shape, static_cast<double>(j), lo0, hi0) &&
      Chord(shape, static_cast<double>(j + 1), lo1, hi1))
    {
      const std::int64_t a = static_cast<std::int64_t>(std::ceil(std::max(lo0, lo1)));
      const std::int64_t b = static_cast<std::int64_t>(std::floor(std::min(hi0, hi1)));
      if (a < b)
      {
        fullFirst = std::max(a, colFirst);
        fullEnd = std::min(b, colEnd);
      }
    }
    // Cell i gets A(i+1) - A(i), A(t) = area of the strip left of x = t.
    double areaBefore = 0.0;
    for (std::int64_t i = colFirst; i < colEnd; ++i)
    {
      if (i == fullFirst && fullFirst < fullEnd)
      {
        // areaBefore is A(fullFirst) already: the previous cell's A(i+1), or 0 at colFirst.
        for (; i < fullEnd; ++i)
        {
          const std::int64_t x = WrapFast(bx + i, level.Width, level.MaskX, ctx.WrapU);
          const float* texel =
            (x | y) < 0 ? ctx.Border : level.Data + (y * level.Width + x) * C;
          for (int ch = 0; ch < C; ++ch)
          {
            sum[ch] += texel[ch];
          }
        }
        weightSum += static_cast<double>(fullEnd - fullFirst);
        areaBefore += static_cast<double>(fullEnd - fullFirst);
        --i; // the for loop's ++i moves on to fullEnd
        continue;
      }
      double areaAfter = rowArea;
      if (static_cast<double>(i + 1) < maxX)
      {
        ClipHalfPlane<true>(strip, static_cast<double>(i + 1), 1.0, left);
        areaAfter = std::min(PolygonArea(left), rowArea);
      }
      const double w = areaAfter - areaBefore;
      areaBefore = areaAfter;
      if (!(w > 0.0))
      {
        continue;
      }
      const std::int64_t x = WrapFast(bx + i, level.Width, level.MaskX, ctx.WrapU);
      const float* texel =
        (x | y) < 0 ? ctx.Border : level.Data + (y * level.Width + x) * C;
      for (int ch = 0; ch < C; ++ch)
      {
        sum[ch] += w * texel[ch];
      }
      weightSum += w;
    }
  }
  if (!(weightSum > 0.0))
  {
    float zero[C] = {};
    BilinearAdd<C>(ctx, level, uv, 1.0f, zero);
    std::copy(zero, zero + C, out);
    return;
  }
  for (int ch = 0; ch < C; ++ch)
  {
    out[ch] = static_cast<float>(sum[ch] / weightSum);
  }
}

template <int C>
void AreaAdd(const Context& ctx, const glm::dvec2& uv, const Footprint& footprint, float* acc)
{
  const Level& base = ctx.At(0);
  glm::dvec2 ex, ey;
  TexelEdges(footprint, static_cast<int>(base.Width), static_cast<int>(base.Height), ex, ey);
  const double det = std::abs(ex.x * ey.y - ex.y * ey.x);
  const double perimeter = std::abs(ex.x) + std::abs(ex.y) + std::abs(ey.x) + std::abs(ey.y);
  if (!std::isfinite(det) || !std::isfinite(perimeter))
  {
    BilinearAdd<C>(ctx, ctx.At(ctx.Levels - 1), uv, 1.0f, acc);
    return;
  }
  if (!(det >= 1e-10))
  {
    BilinearAdd<C>(ctx, base, uv, 1.0f, acc);
    return;
  }
  // The finest level where the cells touched (about area + perimeter) stay within the budget.
  int k = 0;
  double scale = 1.0;
  while (k + 1 < ctx.Levels && det * scale * scale + 2.0 * perimeter * scale + 4.0 > AreaMaxTexels)
  {
    ++k;
    scale *= 0.5;
  }
  const Level& level = ctx.At(k);
  const double sx = level.DWidth / base.DWidth;
  const double sy = level.DHeight / base.DHeight;
  float value[C];
  AreaLevel<C>(ctx, level, uv, { ex.x * sx, ex.y * sy }, { ey.x * sx, ey.y * sy }, value);
  Accumulate<C>(acc, value, 1.0f);
}

// ---- dispatch ----

// The lecture's d² = max(|ex|², |ey|²) in level-0 texels², NaN if a derivative is NaN.
TXK_HOT double LectureWidthSquared(const Level& base, const Footprint& f)
{
  const double ux = f.dUVdx.x * base.DWidth, vx = f.dUVdx.y * base.DHeight;
  const double uy = f.dUVdy.x * base.DWidth, vy = f.dUVdy.y * base.DHeight;
  const double ex = ux * ux + vx * vx, ey = uy * uy + vy * vy;
  if (std::isnan(ex + ey))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return ex > ey ? ex : ey;
}

// The binary exponent of a finite x > 0 (x = m·2^e, m in [1, 2)) and m; false for 0, subnormal,
// inf (or NaN, negative).
TXK_HOT bool Exponent(double x, int& e, double& m)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>(bits >> 52); // sign 0 for x >= 0
  if (biased == 0 || biased >= 0x7ff)
  {
    return false;
  }
  e = biased - 1023;
  bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
  std::memcpy(&m, &bits, sizeof m);
  return true;
}

// AxisWidthBlend's d = max |component| of the texel-space edges, NaN if a derivative is NaN.
TXK_HOT double AxisWidth(const Level& base, const Footprint& f)
{
  const double ux = std::abs(f.dUVdx.x * base.DWidth), vx = std::abs(f.dUVdx.y * base.DHeight);
  const double uy = std::abs(f.dUVdy.x * base.DWidth), vy = std::abs(f.dUVdy.y * base.DHeight);
  if (std::isnan(ux + vx + uy + vy))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double a = ux > vx ? ux : vx, b = uy > vy ? uy : vy;
  return a > b ? a : b;
}

// LevelOfDetail (Footprint.h) for the level-0 size, without its per-call overheads: the lecture's
// and the area-root rules straight from the derivatives, the others through Footprint.cpp (as are
// NaN derivatives, which count as 0 there, and inf - inf determinants).
TXK_HOT double IsotropicLod(const Context& ctx, const SampleOptions& options, const Footprint& raw)
{
  const Level& base = ctx.At(0);
  // Both fast rules give d² (log2(d) = log2(d²)/2; log2(0) = -inf, clamped to level 0).
  double d2 = std::numeric_limits<double>::quiet_NaN();
  if (options.Rule == LodRule::LectureMaxAxis)
  {
    d2 = LectureWidthSquared(base, raw);
  }
  else if (options.Rule == LodRule::AreaRoot)
  {
    // d² = |det J| in texels².
    d2 = std::abs((raw.dUVdx.x * base.DWidth) * (raw.dUVdy.y * base.DHeight) -
      (raw.dUVdx.y * base.DHeight) * (raw.dUVdy.x * base.DWidth));
  }
  if (!std::isnan(d2))
  {
    return std::clamp(0.5 * FastLog2(d2) + SafeBias(options.LodBias), 0.0,
      static_cast<double>(ctx.Levels - 1));
  }
  return LevelOfDetail(raw, static_cast<int>(base.Width), static_cast<int>(base.Height),
    options.Rule, options.LodBias);
}

// The width d of the width-blend rules, NaN for the other rules or NaN derivatives.
TXK_HOT double BlendWidth(const Context& ctx, const SampleOptions& options, const Footprint& raw)
{
  if (options.Rule == LodRule::AxisWidthBlend)
  {
    return AxisWidth(ctx.At(0), raw);
  }
  if (options.Rule == LodRule::LectureWidthBlend)
  {
    return std::sqrt(LectureWidthSquared(ctx.At(0), raw));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The two levels (and the coarser one's weight) of the isotropic rules.
TXK_HOT LevelPair IsotropicPair(const Context& ctx, const SampleOptions& options, const Footprint& raw)
{
  const double d = BlendWidth(ctx, options, raw);
  if (!std::isnan(d))
  {
    return WidthBlendPair(d, SafeBias(options.LodBias), ctx.Levels);
  }
  return PairFor(IsotropicLod(ctx, options, raw), ctx.Levels);
}

// The nearest level of the isotropic rules: round(lod) half up. For the lecture's rule without a
// bias straight from the exponent of d² = m·2^e: round(log2(d²)/2) = floor((e + 1) / 2); for the
// width-blend rules the level of the larger weight (the coarser one from m >= 1.5).
TXK_HOT int IsotropicNearestLevel(const Context& ctx, const SampleOptions& options, const Footprint& raw)
{
  if (options.Rule == LodRule::LectureMaxAxis && options.LodBias == 0.0)
  {
    const double d2 = LectureWidthSquared(ctx.At(0), raw);
    int e;
    double m;
    if (Exponent(d2, e, m))
    {
      return std::clamp((e + 1) >> 1, 0, ctx.Levels - 1); // >> 1 floors negative e too
    }
    if (d2 >= 0.0) // not NaN: 0, subnormal or inf
    {
      return d2 > 1.0 ? ctx.Levels - 1 : 0;
    }
  }
  const double d = BlendWidth(ctx, options, raw);
  if (!std::isnan(d))
  {
    const LevelPair pair = WidthBlendPair(d, SafeBias(options.LodBias), ctx.Levels);
    return pair.T >= 0.5f ? pair.Coarse : pair.Fine;
  }
  return NearestLevel(IsotropicLod(ctx, options, raw));
}

// One method for C channels, fully inlined: Sample() calls exactly one of these.
template <int C, bool RepeatMask, FilterMethod M>
void SampleMethod(const Context& ctx, const SampleOptions& options, const glm::dvec2& uv,
  const Footprint& rawFootprint, float* out)
{
  float acc[C] = {};
  if constexpr (M == FilterMethod::Point)
  {
    PointAdd<C, RepeatMask>(ctx, ctx.At(0), uv, 1.0f, acc);
  }
  else if constexpr (M == FilterMethod::Bilinear)
  {
    BilinearAdd<C, RepeatMask>(ctx, ctx.At(0), uv, 1.0f, acc);
  }
  else if constexpr (M == FilterMethod::MipNearestLevelPoint)
  {
    PointAdd<C, RepeatMask>(
      ctx, ctx.At(IsotropicNearestLevel(ctx, options, rawFootprint)), uv, 1.0f, acc);
  }
  else if constexpr (M == FilterMethod::MipNearestLevelBilinear)
  {
    BilinearAdd<C, RepeatMask>(
      ctx, ctx.At(IsotropicNearestLevel(ctx, options, rawFootprint)), uv, 1.0f, acc);
  }
  else if constexpr (M == FilterMethod::MipBothLevelsPoint)
  {
    const LevelPair pair = IsotropicPair(ctx, options, rawFootprint);
    PointAdd<C, RepeatMask>(ctx, ctx.At(pair.Fine), uv, 1.0f - pair.T, acc);
    if (pair.T > 0.0f)
    {
      PointAdd<C, RepeatMask>(ctx, ctx.At(pair.Coarse), uv, pair.T, acc);
    }
  }
  else if constexpr (M == FilterMethod::Trilinear)
  {
    const LevelPair pair = IsotropicPair(ctx, options, rawFootprint);
    TrilinearAdd<C, RepeatMask>(ctx, ctx.At(pair.Fine), ctx.At(pair.Coarse), pair, uv, 1.0f, acc);
  }
  else if constexpr (M == FilterMethod::Anisotropic)
  {
    AnisotropicAdd<C, RepeatMask>(ctx, options, uv, SanitizeFootprint(rawFootprint), acc);
  }
  else if constexpr (M == FilterMethod::EWA)
  {
    EWAAdd<C>(ctx, options, uv, SanitizeFootprint(rawFootprint), acc);
  }
  else
  {
    AreaAdd<C>(ctx, uv, SanitizeFootprint(rawFootprint), acc);
  }
  for (int ch = 0; ch < C; ++ch)
  {
    out[ch] = acc[ch];
  }
}

using SampleFunction = void (*)(
  const Context&, const SampleOptions&, const glm::dvec2&, const Footprint&, float*);
constexpr int MethodCount = static_cast<int>(FilterMethod::Area) + 1;

template <int C, bool RepeatMask>
struct MethodTable
{
  static constexpr SampleFunction Functions[MethodCount] = {
    &SampleMethod<C, RepeatMask, FilterMethod::Point>,
    &SampleMethod<C, RepeatMask, FilterMethod::Bilinear>,
    &SampleMethod<C, RepeatMask, FilterMethod::MipNearestLevelPoint>,
    &SampleMethod<C, RepeatMask, FilterMethod::MipBothLevelsPoint>,
    &SampleMethod<C, RepeatMask, FilterMethod::MipNearestLevelBilinear>,
    &SampleMethod<C, RepeatMask, FilterMethod::Trilinear>,
    &SampleMethod<C, RepeatMask, FilterMethod::Anisotropic>,
    &SampleMethod<C, RepeatMask, FilterMethod::EWA>,
    &SampleMethod<C, RepeatMask, FilterMethod::Area>,
  };
};

// [channels - 1][RepeatMask][method]. RepeatMask: both axes Repeat on power-of-two sides (then
// every level's sides are powers of two), where wrapping is a bit mask.
const SampleFunction* const Dispatch[4][2] = {
  { MethodTable<1, false>::Functions, MethodTable<1, true>::Functions },
  { MethodTable<2, false>::Functions, MethodTable<2, true>::Functions },
  { MethodTable<3, false>::Functions, MethodTable<3, true>::Functions },
  { MethodTable<4, false>::Functions, MethodTable<4, true>::Functions },
};
} // namespace

void Sample(const MipPyramid& pyramid, const SampleOptions& options, const glm::dvec2& uv,
  const Footprint& footprint, float* out)
{
  const int channels = pyramid.Channels(); // 1..4 (TextureImage refuses others)
  const unsigned method = static_cast<unsigned>(options.Method);
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y) || method >= MethodCount)
  {
    std::copy(options.Border, options.Border + channels, out);
    return;
  }
  const Context ctx{ &pyramid, options.WrapU, options.WrapV, options.Border,
    pyramid.NumberOfLevels(), pyramid.ViewsIfComplete() };
  const MipLevelView& base = pyramid.View(0);
  const bool repeatMask = options.WrapU == WrapMode::Repeat && options.WrapV == WrapMode::Repeat &&
    (base.MaskX | base.MaskY) >= 0;
  Dispatch[channels - 1][repeatMask ? 1 : 0][method](ctx, options, uv, footprint, out);
}

} // namespace txk
