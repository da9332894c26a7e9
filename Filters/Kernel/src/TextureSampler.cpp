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
// Interior: the caller knows that all 4 texels lie inside the level (no wrap, no border).
template <int C, bool RepeatMask, bool Interior = false>
TXK_HOT void BilinearAtTexel(const Context& ctx, const Level& level, double tx, double ty,
  float weight, float* acc)
{
  double fxd, fyd;
  std::int64_t x0, y0;
  if constexpr (Interior)
  {
    // 0 <= tx, ty < side - 1: the conversion is the floor.
    x0 = static_cast<std::int64_t>(tx);
    y0 = static_cast<std::int64_t>(ty);
    fxd = tx - static_cast<double>(x0);
    fyd = ty - static_cast<double>(y0);
  }
  else
  {
    x0 = SplitCoordinate(tx, fxd);
    y0 = SplitCoordinate(ty, fyd);
  }
  const float fx = static_cast<float>(fxd);
  const float fy = static_cast<float>(fyd);
  const float* t00;
  const float* t10;
  const float* t01;
  const float* t11;
  if constexpr (Interior)
  {
    t00 = level.Data + (y0 * level.Width + x0) * C;
    t10 = t00 + C;
    t01 = t00 + level.Width * C;
    t11 = t01 + C;
  }
  else if constexpr (RepeatMask)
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

// Whether every bilinear tap on the segment between texel coordinates (xa, ya) and (xb, yb) reads
// texels inside the level only, so that a probe line can skip the wrapping. The taps in between
// are inside too: x + i·dx rounds monotonically in i. NaN and huge coordinates fail the test.
TXK_HOT bool TapsInside(const Level& level, double xa, double ya, double xb, double yb)
{
  return std::min(xa, xb) >= 0.0 && std::min(ya, yb) >= 0.0 &&
    std::max(xa, xb) < level.DWidth - 1.0 && std::max(ya, yb) < level.DHeight - 1.0;
}

// acc += weight · Σ bilinear at first + i·step (uv), i < count: the anisotropic probes on one
// level, stepping in texel space.
template <int C, bool RepeatMask>
TXK_HOT void BilinearLineAdd(const Context& ctx, const Level& level, const glm::dvec2& first,
  const glm::dvec2& step, int count, float weight, float* acc)
{
  const double x0 = first.x * level.DWidth - 0.5, y0 = first.y * level.DHeight - 0.5;
  const double dx = step.x * level.DWidth, dy = step.y * level.DHeight;
  if (TapsInside(level, x0, y0, x0 + (count - 1) * dx, y0 + (count - 1) * dy))
  {
    for (int i = 0; i < count; ++i)
    {
      BilinearAtTexel<C, RepeatMask, true>(ctx, level, x0 + i * dx, y0 + i * dy, weight, acc);
    }
    return;
  }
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

TXK_HOT double SafeBias(double bias)
{
  return std::isfinite(bias) ? bias : 0.0;
}

// log2(x) for the LODs, within 4e-7 (exact at powers of two), without the library call and
// without a data-dependent branch: x = 2^e · m with m in [1, 2), log2(m) = t·P(t) with t = m - 1
// and P a degree-6 least-squares fit over Chebyshev nodes (fitted for Texkit, P(1) = 1 so that
// the LOD is continuous across powers of two). Zero, subnormals, inf and negative numbers go to
// std::log2 (0 -> -inf, inf -> inf).
TXK_HOT double FastLog2(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>(bits >> 52); // includes the sign bit: negative x is >= 0x800
  if (biased == 0 || biased >= 0x7ff)
  {
    return std::log2(x);
  }
  bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL; // m in [1, 2)
  double m;
  std::memcpy(&m, &bits, sizeof m);
  const double t = m - 1.0, t2 = t * t, t4 = t2 * t2;
  // Estrin's scheme: three short chains instead of one of seven multiply-adds.
  const double low = 1.4426627646241632 - 0.7204878271500493 * t;
  const double mid = 0.47291558103406395 - 0.3239718194977484 * t;
  const double high = (0.191330313582602 - 0.07731441525765065 * t) + 0.014865402664962724 * t2;
  return (biased - 1023) + t * (low + t2 * mid + t4 * high);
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

// The footprint's texel-space edges on level 0, ex = (Ux, Vx), ey = (Uy, Vy), with NaN components
// counted as 0 (Footprint.h).
struct TexelJacobian
{
  double Ux, Vx, Uy, Vy;
};

TXK_HOT double ZeroIfNaN(double x)
{
  return x == x ? x : 0.0;
}

TXK_HOT TexelJacobian JacobianOf(const Level& base, const Footprint& f)
{
  TexelJacobian j{ f.dUVdx.x * base.DWidth, f.dUVdx.y * base.DHeight, f.dUVdy.x * base.DWidth,
    f.dUVdy.y * base.DHeight };
  if (std::isnan(j.Ux + j.Vx + j.Uy + j.Vy)) // rare: one test instead of four
  {
    j = { ZeroIfNaN(j.Ux), ZeroIfNaN(j.Vx), ZeroIfNaN(j.Uy), ZeroIfNaN(j.Vy) };
  }
  return j;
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

// What an isotropic LOD rule measures of the footprint: the width d for the width-blend rules
// (levels lerped linearly in d), d² for the others (levels lerped by the fraction of
// log2(d) = log2(d²)/2, so no square root). Every rule is one small expression of the Jacobian:
// LevelOfDetail (Footprint.h) without its calls. An infinite component gives an infinite d (the
// coarsest level), as in FootprintWidth; inf - inf, the only NaN left once NaN components are 0,
// counts as infinite.
struct RuleMeasure
{
  double Value; // d or d², >= 0 or +inf
  bool WidthBlend;
};

TXK_HOT RuleMeasure MeasureFor(const TexelJacobian& j, LodRule rule)
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double ex2 = j.Ux * j.Ux + j.Vx * j.Vx;
  const double ey2 = j.Uy * j.Uy + j.Vy * j.Vy;
  switch (rule)
  {
    case LodRule::AxisWidthBlend:
      return { std::max(std::max(std::abs(j.Ux), std::abs(j.Vx)),
                 std::max(std::abs(j.Uy), std::abs(j.Vy))),
        true };
    case LodRule::LectureWidthBlend:
      return { std::sqrt(ex2 > ey2 ? ex2 : ey2), true };
    case LodRule::AreaRoot:
    {
      const double d2 = std::abs(j.Ux * j.Vy - j.Vx * j.Uy);
      return { d2 == d2 ? d2 : inf, false };
    }
    case LodRule::MajorAxis:
    {
      // The large eigenvalue of J Jᵀ (as EllipseAxes).
      const double m00 = j.Ux * j.Ux + j.Uy * j.Uy, m11 = j.Vx * j.Vx + j.Vy * j.Vy;
      const double m01 = j.Ux * j.Vx + j.Uy * j.Vy, half = 0.5 * (m00 - m11);
      const double d2 = 0.5 * (m00 + m11) + std::sqrt(half * half + m01 * m01);
      return { d2 == d2 ? d2 : inf, false };
    }
    default: // LectureMaxAxis
      return { ex2 > ey2 ? ex2 : ey2, false };
  }
}

// The two levels (and the coarser one's weight) of a rule's measure.
TXK_HOT LevelPair MeasurePair(const RuleMeasure& measure, double bias, int levels)
{
  if (measure.WidthBlend)
  {
    return WidthBlendPair(measure.Value, bias, levels);
  }
  return PairFor(
    std::clamp(0.5 * FastLog2(measure.Value) + bias, 0.0, static_cast<double>(levels - 1)), levels);
}

// How many box probes an anisotropic lookup takes: N = ceil(Major/Minor - ProbeCountSlack),
// clamped to [1, MaxAnisotropy], each probe as wide as the N-th part of the major axis and never
// narrower than the minor one. The slack only absorbs rounding, so that an isotropic footprint
// (whose computed ratio may come out as 1 + 1e-16) is one trilinear probe. A larger slack (one
// probe of width Major for footprints up to 1 + slack times longer than wide) was measured on
// TxkTextureBenchmark's zone plate (b, ratios mostly 1-1.4): 0.1, 0.25 and 0.5 lost 0.3, 1.4 and
// 1.4 dB against the box reference for 10-20 % less time, and left the anisotropic method below
// OpenImageIO's there; two probes of width Minor approximate the pixel's box better than one.
constexpr double ProbeCountSlack = 1e-3;

// Gaussian-weighted probes (ProbeWeighting::Gaussian). Along the major axis the target is a
// Gaussian of the one-pixel box's variance, sigma² = Major²/12; the probes' own filter (a level-k
// bilinear tap is a 2^k box convolved with a 2^k tent) already adds about ProbeVariance·width²
// along it, so the probe positions get sigma² = Major²/12 - ProbeVariance·width² (none left: one
// probe). 2·h + 1 probes, one every <= `width` texels over ±GaussianProbeReach·sigma (h <= 64),
// weighted by exp(-x²/2sigma²) and renormalised. ProbeVariance = 0.1 (not the 0.25 of a bare
// level-k tap: the tent's tails are shared with the neighbouring probes) and the reach 2.5 were
// the most accurate on TxkTextureBenchmark's Gaussian reference (0.25, 0.15, 0.05 and reach 3
// measured lower or slower).
//
// Where that rule would take h = 1 (three probes, the outer two weighted 0.04: they realise only
// half of sigma² and cost two taps more), two probes at ±sigma' with equal weights are taken
// instead, sigma'² = Major²/12 - TwoProbeVariance·width² (the 2-point Gauss-Hermite rule has
// sigma'² as its variance exactly; none left: one probe). TwoProbeVariance = 0.15 measured best on
// the Gaussian reference among 0, 0.05, 0.1, 0.15, 0.2, 0.25 (scenes a / b / c: 41.07 / 21.15 /
// 42.44 dB, against 40.39 / 21.15 / 42.31 with three probes, and 4 taps where those took 6 on
// most of scene b's lookups).
constexpr double GaussianProbeReach = 2.5;
constexpr double GaussianProbeVariance = 0.1;
constexpr double GaussianTwoProbeVariance = 0.15;
constexpr int GaussianProbeMaxHalf = 64;

// Probe i of 2h + 1 sits at i·reach·sigma/h, so its normalised weight depends on h and |i| only:
// all of them, computed once. Row h - 1 holds the weights of |i| = 0 .. h.
struct GaussianProbeWeights
{
  float W[GaussianProbeMaxHalf][GaussianProbeMaxHalf + 1];
};

const GaussianProbeWeights& ProbeWeightTable()
{
  static const GaussianProbeWeights table = [] {
    GaussianProbeWeights t{};
    for (int h = 1; h <= GaussianProbeMaxHalf; ++h)
    {
      double w[GaussianProbeMaxHalf + 1];
      double total = 0.0;
      for (int i = 0; i <= h; ++i)
      {
        const double x = GaussianProbeReach * i / h; // in sigmas
        w[i] = std::exp(-0.5 * x * x);
        total += i == 0 ? w[i] : 2.0 * w[i];
      }
      for (int i = 0; i <= h; ++i)
      {
        t.W[h - 1][i] = static_cast<float>(w[i] / total);
      }
    }
    return t;
  }();
  return table;
}

// acc += weight · Σ_i w_i · bilinear at centre + i·step (uv), |i| <= half: the Gaussian probes on
// one level, weights from the table.
template <int C, bool RepeatMask>
inline void BilinearGaussianLineAdd(const Context& ctx, const Level& level, const glm::dvec2& centre,
  const glm::dvec2& step, int half, const float* weights, float weight, float* acc)
{
  const double x0 = centre.x * level.DWidth - 0.5, y0 = centre.y * level.DHeight - 0.5;
  const double dx = step.x * level.DWidth, dy = step.y * level.DHeight;
  if (TapsInside(level, x0 - half * dx, y0 - half * dy, x0 + half * dx, y0 + half * dy))
  {
    for (int i = -half; i <= half; ++i)
    {
      BilinearAtTexel<C, RepeatMask, true>(
        ctx, level, x0 + i * dx, y0 + i * dy, weight * weights[i < 0 ? -i : i], acc);
    }
    return;
  }
  for (int i = -half; i <= half; ++i)
  {
    BilinearAtTexel<C, RepeatMask>(
      ctx, level, x0 + i * dx, y0 + i * dy, weight * weights[i < 0 ? -i : i], acc);
  }
}

// ceil(x) for x in [0, 2^31) without the library call (std::ceil is one on plain x86-64).
TXK_HOT int CeilSmall(double x)
{
  const int i = static_cast<int>(x);
  return i + (static_cast<double>(i) < x ? 1 : 0);
}

// 1/p for the probe counts p = 1 .. 64 (index p), so that a lookup divides only where it must.
struct Reciprocals
{
  double R[GaussianProbeMaxHalf + 1];
  constexpr Reciprocals() : R{}
  {
    for (int p = 1; p <= GaussianProbeMaxHalf; ++p)
    {
      R[p] = 1.0 / p;
    }
  }
};
constexpr Reciprocals ProbeReciprocals{};

// The probe count, the probes' width and the axis they step along, from the footprint ellipse
// (Footprint.h's EllipseShape) with two square roots and two divisions: the lookup's time is
// mostly this dependency chain before the first texel is read.
struct ProbeLayout
{
  int Probes;                 // box probes, N above
  double Major;               // texels
  double Width;               // each probe's width, texels: max(Minor, Major/N)
  glm::dvec2 StepPerMajor;    // the major axis' unit vector (level-0 texels)
};

TXK_HOT ProbeLayout LayoutProbes(const EllipseShape& e, int maxAniso)
{
  ProbeLayout layout;
  // Major/Minor = Major²/(Major·Minor): inf for a flat footprint, NaN for a zero one. Ratios up
  // to 2 (most footprints of a surface seen at a moderate angle) are told apart by products, off
  // the chain of divisions.
  if (e.Large <= (1.0 + ProbeCountSlack) * e.Det || !(e.Large > 0.0))
  {
    layout.Probes = 1;
  }
  else if (e.Large <= (2.0 + ProbeCountSlack) * e.Det)
  {
    layout.Probes = std::min(2, maxAniso);
  }
  else
  {
    const double ratio = e.Large / e.Det - ProbeCountSlack; // > 2 here, unless NaN
    layout.Probes = ratio > maxAniso ? maxAniso : (ratio > 1.0 ? CeilSmall(ratio) : 1);
  }
  layout.Major = std::sqrt(e.Large);
  // max(Minor, Major/N) = max(Det, Major²/N)/Major; the min keeps Minor <= Major under rounding.
  // A NaN Det (overflowed products) leaves Major/N.
  layout.Width = layout.Major > 0.0
    ? std::min(std::max(e.Large * ProbeReciprocals.R[layout.Probes], e.Det) / layout.Major, layout.Major)
    : 0.0;
  layout.StepPerMajor = UnitVector(e.Direction);
  return layout;
}

template <int C, bool RepeatMask>
void AnisotropicAdd(const Context& ctx, const SampleOptions& options, const glm::dvec2& uv,
  const Footprint& raw, float* acc)
{
  const Level& base = ctx.At(0);
  const TexelJacobian j = JacobianOf(base, raw);
  const EllipseShape shape = EllipseShapeOf(glm::dvec2{ j.Ux, j.Vx }, glm::dvec2{ j.Uy, j.Vy });
  if (!shape.Finite())
  {
    BilinearAdd<C>(ctx, ctx.At(ctx.Levels - 1), uv, 1.0f, acc);
    return;
  }
  const ProbeLayout layout = LayoutProbes(shape, std::clamp(options.MaxAnisotropy, 1, 64));
  const int probes = layout.Probes;
  const double width = layout.Width;
  // The width-blend rules also blend the probes' levels linearly in width (sharper, see
  // LodRule::LectureWidthBlend); the other rules by log2(width).
  const bool widthBlend =
    options.Rule == LodRule::LectureWidthBlend || options.Rule == LodRule::AxisWidthBlend;
  const LevelPair pair = MeasurePair(widthBlend ? RuleMeasure{ width, true } : RuleMeasure{ width * width, false },
    SafeBias(options.LodBias), ctx.Levels);
  const Level& fine = ctx.At(pair.Fine);
  const Level& coarse = ctx.At(pair.Coarse);
  if (probes == 1 && options.ProbeWeights == ProbeWeighting::Box)
  {
    // One probe: plain trilinear, no probe line to set up.
    TrilinearAdd<C, RepeatMask>(ctx, fine, coarse, pair, uv, 1.0f, acc);
    return;
  }
  // Probe spacing (level-0 texels) -> uv.
  const auto toUV = [&](double spacing) {
    return glm::dvec2{ layout.StepPerMajor.x * spacing * (1.0 / base.DWidth),
      layout.StepPerMajor.y * spacing * (1.0 / base.DHeight) };
  };
  if (options.ProbeWeights == ProbeWeighting::Gaussian)
  {
    const double sigma2 = shape.Large / 12.0 - GaussianProbeVariance * width * width;
    if (GaussianProbeReach * GaussianProbeReach * sigma2 <= width * width) // h <= 1 (or none)
    {
      const double twoPoint2 = shape.Large / 12.0 - GaussianTwoProbeVariance * width * width;
      if (!(twoPoint2 > 0.0))
      {
        TrilinearAdd<C, RepeatMask>(ctx, fine, coarse, pair, uv, 1.0f, acc);
        return;
      }
      const glm::dvec2 step = toUV(2.0 * std::sqrt(twoPoint2));
      const glm::dvec2 first = uv - 0.5 * step;
      BilinearLineAdd<C, RepeatMask>(ctx, fine, first, step, 2, 0.5f * (1.0f - pair.T), acc);
      if (pair.T > 0.0f)
      {
        BilinearLineAdd<C, RepeatMask>(ctx, coarse, first, step, 2, 0.5f * pair.T, acc);
      }
      return;
    }
    // width > 0 and sigma2 > 0 here (the test above fails for width = 0 only if sigma2 > 0,
    // which needs Major > 0 and so width > 0).
    const double reach = GaussianProbeReach * std::sqrt(sigma2);
    const int half = std::min(GaussianProbeMaxHalf, CeilSmall(std::min(reach / width, 64.0)));
    const glm::dvec2 step = toUV(reach * ProbeReciprocals.R[half]); // <= width texels apart
    const float* weights = ProbeWeightTable().W[half - 1];
    BilinearGaussianLineAdd<C, RepeatMask>(ctx, fine, uv, step, half, weights, 1.0f - pair.T, acc);
    if (pair.T > 0.0f)
    {
      BilinearGaussianLineAdd<C, RepeatMask>(ctx, coarse, uv, step, half, weights, pair.T, acc);
    }
    return;
  }
  // Probe spacing: Major texels along the axis, split into `probes` equal parts.
  const glm::dvec2 step = toUV(layout.Major * ProbeReciprocals.R[probes]);
  const glm::dvec2 first = uv - step * (0.5 * (probes - 1));
  const float weight = static_cast<float>(ProbeReciprocals.R[probes]);
  // Level by level (the same as trilinear per probe, with better locality).
  BilinearLineAdd<C, RepeatMask>(ctx, fine, first, step, probes, weight * (1.0f - pair.T), acc);
  if (pair.T > 0.0f)
  {
    BilinearLineAdd<C, RepeatMask>(ctx, coarse, first, step, probes, weight * pair.T, acc);
  }
}

// ---- EWA ----
// The pixel filter EWA approximates: a Gaussian of variance EWAPixelVariance per screen axis (the
// one-pixel box's 1/12: sigma = 1/√12 px, as TxkTextureBenchmark's Gaussian reference), mapped to
// texel space: Σ = EWAPixelVariance · J Jᵀ = EWAPixelVariance (Major² e1 e1ᵀ + Minor² e2 e2ᵀ), the
// minor axis widened to >= Major/MaxAnisotropy. One level is read: the finest one where the minor
// sigma spans at least EWAMinorSigma of its texels, so that a lookup touches about
// π·EWACutoffSigmas²·(2..4)·EWAMinorSigma²·anisotropy texels. A texel is a square of constant
// value, so its exact weight is the Gaussian's integral over its square, close to the Gaussian
// widened by the square's own variance, EWAReconstructionVariance = 1/12 texel². That term also
// keeps magnified lookups smooth with no holes, and as the footprint shrinks to a point the lookup
// tends to the texel under uv, as the exact box average does. Weights are truncated at
// EWACutoffSigmas sigmas, shifted to reach 0 there (continuous) and renormalised; the nominal
// variance is scaled so that the cut, shifted weight keeps the wanted variance.
// Measured on TxkTextureBenchmark (dB against the area / Gaussian references, scenes a / b / c):
// with all of the above 31.2 / 42.0, 31.5 / 41.0, 44.6 / 52.8. The cut-off at 3 sigmas (the Gaussian
// reference's own) against 2.5 gained 1.8-2.6 / 6-8 dB on every scene for 20-50 % more time;
// EWAMinorSigma 0.4 against 0.5 gave the same dB in 20-30 % less time, 0.3 lost 3 dB on the zone
// plate (its coarser levels have lost the fine rings); blending the next coarser level as well
// (pbrt's trilinear EWA) cost 50 % more time for +0.1 to -0.4 dB; without the variance scaling the
// scores were 29.5 / 41.4, 28.8 / 39.6, 42.6 / 52.9 (a reconstruction term of 0.11 made up for it
// partly, 0.06 or 0.1 with the scaling scored lower).
constexpr double EWAPixelVariance = 1.0 / 12.0;
constexpr double EWAMinorSigma = 0.4;
constexpr double EWAReconstructionVariance = 1.0 / 12.0;
constexpr double EWACutoffSigmas = 3.0;

// The variance per axis of the weight exp(-r²/2) - exp(-c²/2) on the disc r < c (2D), as a
// fraction of the untruncated Gaussian's: cutting and shifting narrow the filter (0.880 at c = 3),
// so the Gaussian's nominal variance is divided by this to keep the wanted one.
inline double CutGaussianVarianceFactor(double c)
{
  const double e = std::exp(-0.5 * c * c), c2 = c * c;
  const double weightedR2 = 0.5 * (2.0 - (c2 + 2.0) * e - 0.25 * c2 * c2 * e); // ∫ w r³/2 dr
  const double weight = 1.0 - e - 0.5 * c2 * e;                                 // ∫ w r dr
  return weightedR2 / weight;
}
const double EWAVarianceScale = 1.0 / CutGaussianVarianceFactor(EWACutoffSigmas);
constexpr int GaussianTableSize = 1024;

// exp(-α u) - exp(-α) for u = r²/cutoff² in [0, 1] (α = cutoff²/2, so that the weight is
// exp(-r²/2) in sigmas), sampled at u = i / GaussianTableSize, plus a guard.
const std::array<float, GaussianTableSize + 2>& GaussianTable()
{
  static const std::array<float, GaussianTableSize + 2> table = [] {
    std::array<float, GaussianTableSize + 2> t{};
    const double alpha = 0.5 * EWACutoffSigmas * EWACutoffSigmas;
    const double floor = std::exp(-alpha);
    for (int i = 0; i <= GaussianTableSize; ++i)
    {
      const double u = static_cast<double>(i) / GaussianTableSize;
      t[i] = static_cast<float>(std::exp(-alpha * u) - floor);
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

// Normalised EWA over level k; the Gaussian's covariance is given in level-0 texels.
// Returns false if no texel got weight (cannot happen with variances >= the reconstruction term,
// kept as a guard).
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
  // The covariance in this level's texels, plus the texel square's own variance.
  const double sx = level.DWidth / base.DWidth;
  const double sy = level.DHeight / base.DHeight;
  c00 = EWAVarianceScale * (c00 * sx * sx + EWAReconstructionVariance);
  c01 *= EWAVarianceScale * sx * sy;
  c11 = EWAVarianceScale * (c11 * sy * sy + EWAReconstructionVariance);
  // Bound the variances below (rounding only: both are >= the reconstruction term) and above (the
  // work; only the coarsest level can get large ones: elsewhere the level choice keeps the minor
  // sigma within 2·EWAMinorSigma texels).
  const double maxVariance = coarsest ? 16.0 : 65536.0;
  const double half = 0.5 * (c00 - c11);
  const double root = std::sqrt(half * half + c01 * c01);
  const double mean = 0.5 * (c00 + c11);
  const double cut2 = EWACutoffSigmas * EWACutoffSigmas;
  // Eigenvalues scaled so that r = 1 is the cut-off.
  const double l1 = cut2 * std::clamp(mean + root, EWAReconstructionVariance, maxVariance);
  const double l2 = cut2 * std::clamp(mean - root, EWAReconstructionVariance, maxVariance);
  glm::dvec2 v1 = half >= 0.0 ? glm::dvec2{ half + root, c01 } : glm::dvec2{ c01, root - half };
  const double n1 = std::sqrt(v1.x * v1.x + v1.y * v1.y);
  v1 = n1 > 0.0 ? v1 / n1 : glm::dvec2{ 1.0, 0.0 };
  const glm::dvec2 v2{ -v1.y, v1.x };
  // The cut-off ellipse's covariance (for the row extent) and its inverse, the quadratic form r².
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
    float rowSum[C] = {};
    float rowWeight = 0.0f;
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
        rowSum[ch] += w * texel[ch];
      }
      rowWeight += w;
    }
    // Rows in float, the total in double: a row holds at most a few hundred texels.
    for (int ch = 0; ch < C; ++ch)
    {
      sum[ch] += rowSum[ch];
    }
    weightSum += rowWeight;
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
  const Footprint& raw, float* acc)
{
  const Level& base = ctx.At(0);
  const TexelJacobian j = JacobianOf(base, raw);
  const FootprintAxes axes = EllipseAxes(glm::dvec2{ j.Ux, j.Vx }, glm::dvec2{ j.Uy, j.Vy });
  if (!axes.Finite() || axes.Major > 1e150)
  {
    BilinearAdd<C>(ctx, ctx.At(ctx.Levels - 1), uv, 1.0f, acc);
    return;
  }
  const int maxAniso = std::clamp(options.MaxAnisotropy, 1, 64);
  const double major = axes.Major;
  const double minor = std::max(axes.Minor, major / maxAniso); // widened, never shortened
  // The finest level where the minor sigma spans >= EWAMinorSigma texels (log2(0) = -inf: 0).
  const double minorSigma = std::sqrt(EWAPixelVariance) * minor;
  const double lod = std::clamp(
    std::log2(minorSigma / EWAMinorSigma) + SafeBias(options.LodBias), 0.0, double(ctx.Levels - 1));
  // Σ in level-0 texels.
  const glm::dvec2 e1 = axes.MajorDirection;
  const glm::dvec2 e2{ -e1.y, e1.x };
  const double a2 = EWAPixelVariance * major * major;
  const double b2 = EWAPixelVariance * minor * minor;
  const double c00 = a2 * e1.x * e1.x + b2 * e2.x * e2.x;
  const double c01 = a2 * e1.x * e1.y + b2 * e2.x * e2.y;
  const double c11 = a2 * e1.y * e1.y + b2 * e2.y * e2.y;
  // A Gaussian wider than the texture along both of its axes (sigma >= the side) averages the
  // periods of a repeating texture alike: its average (to about 1 % of the contrast, from the
  // cut-off), i.e. the coarsest level, far cheaper.
  const bool wholeTexture = c00 >= base.DWidth * base.DWidth && c11 >= base.DHeight * base.DHeight;
  const int level = wholeTexture ? ctx.Levels - 1 : static_cast<int>(lod); // lod >= 0: floor
  float value[C];
  if (!EWALevel<C>(ctx, level, uv, c00, c01, c11, value))
  {
    BilinearAdd<C>(ctx, ctx.At(level), uv, 1.0f, acc);
    return;
  }
  Accumulate<C>(acc, value, 1.0f);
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

// The nearest level of a rule's measure, the level of the larger lerp weight: for the width-blend
// rules the coarser level from m >= 1.5; for the others
// round(log2(d²·4^bias)/2) half up straight from the exponent e of d²·4^bias = m·2^e
// (m in [1, 2)): floor((e + 1) / 2), no logarithm.
TXK_HOT int MeasureNearestLevel(const RuleMeasure& measure, double bias, int levels)
{
  if (measure.WidthBlend)
  {
    const LevelPair pair = WidthBlendPair(measure.Value, bias, levels);
    return pair.T >= 0.5f ? pair.Coarse : pair.Fine;
  }
  double scaled = measure.Value;
  if (bias != 0.0 && scaled > 0.0 && !std::isinf(scaled)) // the bias does not move 0 or inf
  {
    scaled *= std::exp2(2.0 * bias);
  }
  std::uint64_t bits;
  std::memcpy(&bits, &scaled, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff); // scaled >= 0 (a -0 counts as 0)
  if (biased == 0)
  {
    return 0; // 0 and subnormals: far below one texel
  }
  return std::clamp((biased - 1023 + 1) >> 1, 0, levels - 1); // >> 1 floors negative e too; inf: e = 1024
}

TXK_HOT RuleMeasure IsotropicMeasure(const Context& ctx, const SampleOptions& options, const Footprint& raw)
{
  return MeasureFor(JacobianOf(ctx.At(0), raw), options.Rule);
}

TXK_HOT LevelPair IsotropicPair(const Context& ctx, const SampleOptions& options, const Footprint& raw)
{
  return MeasurePair(IsotropicMeasure(ctx, options, raw), SafeBias(options.LodBias), ctx.Levels);
}

TXK_HOT int IsotropicNearestLevel(const Context& ctx, const SampleOptions& options, const Footprint& raw)
{
  return MeasureNearestLevel(IsotropicMeasure(ctx, options, raw), SafeBias(options.LodBias), ctx.Levels);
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
    AnisotropicAdd<C, RepeatMask>(ctx, options, uv, rawFootprint, acc);
  }
  else if constexpr (M == FilterMethod::EWA)
  {
    EWAAdd<C>(ctx, options, uv, rawFootprint, acc);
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
