// Stateless 3D lookups in one volume level, templated on an accessor (OpenVDB's tools/
// Interpolation.h has the same split between "how to find a voxel" and "how to filter").
//
// An Accessor provides
//   const glm::ivec3& Dims() const;      // sides >= 1
//   int Channels() const;                // 1..4
//   const float* Voxel(int64 i, int64 j, int64 k);  // 0 <= i < Dims.x ...: Channels() floats
// and optionally (the trilinear fast path for the 2x2x2 block at (i, j, k), inside the grid):
//   const float* Block(int64 i, int64 j, int64 k, std::int64_t stride[3]);
//     // voxel (i, j, k) and the floats from it to (i+1, j, k), (i, j+1, k), (i, j, k+1), or
//     // nullptr when the block cannot be addressed that way (it straddles bricks)
//   void Corners(int64 i, int64 j, int64 k, const float* v[8]);  // optional: the 8 voxels of an
//     // interior block, corner c = (i + (c&1), j + (c>>1&1), k + (c>>2&1))
// (DenseVolume::Accessor, SparseVolume::Accessor, VolumePyramid::Accessor). Accessors that cache
// the last brick are per thread; the functions here keep no state.
//
// Index coordinates: voxel centres are integers (VolumeGeometry.h). Coordinates stay double
// until split into an int64 voxel index and a fraction; the wrap mode (WrapMode.h) is applied
// per axis to the integer indices, so repeating a tile 1e7 voxels away loses nothing.
//  Nearest    the voxel whose centre is closest (round half up: floor(x + 0.5))
//  Trilinear  the 8 voxels around x, weights (1-t) and t per axis; a corner whose index is outside
//             with the Border mode takes the border value (so the border fades in over the last
//             voxel of the outside; Clamp matches vtkImageInterpolator's Clamp mode everywhere).
// Bad input: a NaN or infinite coordinate gives the border value. Output is never NaN unless the
// voxels or the border are.
#ifndef txk_VolumeSampler_h
#define txk_VolumeSampler_h

#include "txk/WrapMode.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

// The trilinear fast path must be inlined into the caller's loop, also from a shared library
// (where GCC would otherwise call it through the PLT).
#if defined(__GNUC__) || defined(__clang__)
#define TXK_VOLUME_INLINE inline __attribute__((always_inline))
#else
#define TXK_VOLUME_INLINE inline
#endif

namespace txk
{

enum class VolumeFilter
{
  Nearest,      // level 0, the nearest voxel
  Trilinear,    // level 0, 8 voxels
  MipTrilinear, // trilinear in the two pyramid levels around the footprint's LOD, lerp between
};

struct VolumeSampleOptions
{
  VolumeFilter Method = VolumeFilter::Trilinear;
  WrapMode Wrap[3] = { WrapMode::Clamp, WrapMode::Clamp, WrapMode::Clamp };
  float Border[4] = { 0, 0, 0, 0 };
  double LodBias = 0; // added to log2(d) by MipTrilinear
};

namespace detail
{
// floor(x) as an int64 and the fraction, for finite x (|x| is clamped far outside any volume).
inline std::int64_t SplitCoordinate(double x, double& fraction)
{
  constexpr double limit = 4.0e18;
  x = x < -limit ? -limit : (x > limit ? limit : x);
  // floor without the libm call (std::floor is not inlined without SSE4.1)
  std::int64_t i = static_cast<std::int64_t>(x);
  i -= static_cast<double>(i) > x ? 1 : 0;
  fraction = x - static_cast<double>(i);
  return i;
}

// The trilinear blend of 8 voxel values (lerps of lerps: exact where the 8 are equal).
template <int Channels>
inline void Blend8(const float* const v[8], const float t[3], float* out, int channels)
{
  const int n = Channels > 0 ? Channels : channels;
  for (int c = 0; c < n; ++c)
  {
    const float x00 = v[0][c] + t[0] * (v[1][c] - v[0][c]);
    const float x10 = v[2][c] + t[0] * (v[3][c] - v[2][c]);
    const float x01 = v[4][c] + t[0] * (v[5][c] - v[4][c]);
    const float x11 = v[6][c] + t[0] * (v[7][c] - v[6][c]);
    const float y0 = x00 + t[1] * (x10 - x00);
    const float y1 = x01 + t[1] * (x11 - x01);
    out[c] = y0 + t[2] * (y1 - y0);
  }
}

// The same blend read from one base pointer and three strides (the 8 voxels of a block in
// contiguous storage or in one brick): the same operations in the same order as Blend8.
template <int Channels>
inline void BlendStrided(const float* base, std::int64_t sx, std::int64_t sy, std::int64_t sz,
  const float t[3], float* out, int channels)
{
  const int n = Channels > 0 ? Channels : channels;
  const std::int64_t sxy = sx + sy, sxz = sx + sz, syz = sy + sz, sxyz = sxy + sz;
  for (int c = 0; c < n; ++c)
  {
    const float* p = base + c;
    const float x00 = p[0] + t[0] * (p[sx] - p[0]);
    const float x10 = p[sy] + t[0] * (p[sxy] - p[sy]);
    const float x01 = p[sz] + t[0] * (p[sxz] - p[sz]);
    const float x11 = p[syz] + t[0] * (p[sxyz] - p[syz]);
    const float y0 = x00 + t[1] * (x10 - x00);
    const float y1 = x01 + t[1] * (x11 - x01);
    out[c] = y0 + t[2] * (y1 - y0);
  }
}

// Accessors that can address a 2x2x2 block by a base pointer and strides offer Block().
template <class A, class = void>
struct HasBlock : std::false_type
{
};
template <class A>
struct HasBlock<A,
  std::void_t<decltype(std::declval<A&>().Block(std::int64_t(), std::int64_t(), std::int64_t(),
    std::declval<std::int64_t*>()))>> : std::true_type
{
};

// Bricked accessors give the 8 voxels of an interior block at once (each brick fetched once).
template <class A, class = void>
struct HasCorners : std::false_type
{
};
template <class A>
struct HasCorners<A,
  std::void_t<decltype(std::declval<A&>().Corners(std::int64_t(), std::int64_t(), std::int64_t(),
    std::declval<const float**>()))>> : std::true_type
{
};

// isfinite for three doubles with one test: v - v is 0 for finite v, NaN otherwise.
inline bool AllFinite(const glm::dvec3& v)
{
  return ((v.x - v.x) + (v.y - v.y) + (v.z - v.z)) == 0.0;
}

inline void CopyBorder(const float* border, int channels, float* out)
{
  for (int c = 0; c < channels; ++c)
  {
    out[c] = border[c];
  }
}
} // namespace detail

template <class Accessor>
void SampleNearest(
  Accessor& voxels, const VolumeSampleOptions& options, const glm::dvec3& index, float* out)
{
  const int channels = voxels.Channels();
  if (!(std::isfinite(index.x) && std::isfinite(index.y) && std::isfinite(index.z)))
  {
    detail::CopyBorder(options.Border, channels, out);
    return;
  }
  const glm::ivec3& dims = voxels.Dims();
  std::int64_t ijk[3];
  for (int a = 0; a < 3; ++a)
  {
    double unused;
    ijk[a] = WrapTexel(detail::SplitCoordinate(index[a] + 0.5, unused), dims[a], options.Wrap[a]);
    if (ijk[a] < 0)
    {
      detail::CopyBorder(options.Border, channels, out);
      return;
    }
  }
  const float* v = voxels.Voxel(ijk[0], ijk[1], ijk[2]);
  for (int c = 0; c < channels; ++c)
  {
    out[c] = v[c];
  }
}

namespace detail
{
// Every case: wrap modes, borders, blocks that straddle bricks, non-finite positions.
template <class Accessor>
void SampleTrilinearGeneral(
  Accessor& voxels, const VolumeSampleOptions& options, const glm::dvec3& index, float* out)
{
  const int channels = voxels.Channels();
  if (!AllFinite(index))
  {
    CopyBorder(options.Border, channels, out);
    return;
  }
  const glm::ivec3& dims = voxels.Dims();
  std::int64_t lo[3];
  float t[3];
  bool interior = true; // all 8 voxels inside: no wrapping at all
  for (int a = 0; a < 3; ++a)
  {
    double fraction;
    lo[a] = SplitCoordinate(index[a], fraction);
    t[a] = static_cast<float>(fraction);
    interior = interior && static_cast<std::uint64_t>(lo[a]) < static_cast<std::uint64_t>(dims[a] - 1);
  }
  const float* v[8];
  if (interior)
  {
    if constexpr (HasCorners<Accessor>::value)
    {
      voxels.Corners(lo[0], lo[1], lo[2], v);
    }
    else
    {
      for (int corner = 0; corner < 8; ++corner)
      {
        v[corner] = voxels.Voxel(
          lo[0] + (corner & 1), lo[1] + ((corner >> 1) & 1), lo[2] + ((corner >> 2) & 1));
      }
    }
  }
  else
  {
    std::int64_t hi[3];
    for (int a = 0; a < 3; ++a)
    {
      hi[a] = WrapTexel(lo[a] + 1, dims[a], options.Wrap[a]);
      lo[a] = WrapTexel(lo[a], dims[a], options.Wrap[a]);
    }
    for (int corner = 0; corner < 8; ++corner)
    {
      const std::int64_t i = (corner & 1) ? hi[0] : lo[0];
      const std::int64_t j = (corner & 2) ? hi[1] : lo[1];
      const std::int64_t k = (corner & 4) ? hi[2] : lo[2];
      v[corner] = (i < 0 || j < 0 || k < 0) ? options.Border : voxels.Voxel(i, j, k);
    }
  }
  switch (channels)
  {
    case 1:
      Blend8<1>(v, t, out, 1);
      break;
    case 3:
      Blend8<3>(v, t, out, 3);
      break;
    default:
      Blend8<0>(v, t, out, channels);
  }
}

} // namespace detail

// Small enough to be inlined into the caller's loop (a call per lookup costs about a third of a
// random-order lookup): the block inside the grid and addressable by strides is blended here, every
// other case goes to detail::SampleTrilinearGeneral. Both give the same bits for the same voxels.
template <class Accessor>
TXK_VOLUME_INLINE void SampleTrilinear(
  Accessor& voxels, const VolumeSampleOptions& options, const glm::dvec3& index, float* out)
{
  if constexpr (detail::HasBlock<Accessor>::value)
  {
    const glm::ivec3& dims = voxels.Dims();
    const double x = index.x, y = index.y, z = index.z;
    // All 8 voxels inside, i.e. floor(x) in [0, dims.x - 2]: x in [0, dims.x - 1) (false for NaN
    // and infinities). Then floor is the truncation and no wrap mode applies.
    if ((x >= 0.0) & (y >= 0.0) & (z >= 0.0) & (x < static_cast<double>(dims.x - 1)) &
      (y < static_cast<double>(dims.y - 1)) & (z < static_cast<double>(dims.z - 1)))
    {
      const std::int64_t i = static_cast<std::int64_t>(x);
      const std::int64_t j = static_cast<std::int64_t>(y);
      const std::int64_t k = static_cast<std::int64_t>(z);
      std::int64_t s[3];
      if (const float* base = voxels.Block(i, j, k, s))
      {
        // The same fractions as detail::SplitCoordinate.
        const float t[3] = { static_cast<float>(x - static_cast<double>(i)),
          static_cast<float>(y - static_cast<double>(j)),
          static_cast<float>(z - static_cast<double>(k)) };
        const int channels = voxels.Channels();
        if (channels == 1)
        {
          detail::BlendStrided<1>(base, s[0], s[1], s[2], t, out, 1);
        }
        else
        {
          detail::BlendStrided<0>(base, s[0], s[1], s[2], t, out, channels);
        }
        return;
      }
    }
  }
  detail::SampleTrilinearGeneral(voxels, options, index, out);
}

} // namespace txk

#endif
