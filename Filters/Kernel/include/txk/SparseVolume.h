// A sparse 3D volume: bricks of 8x8x8 voxels, only the active ones stored; every other brick is
// inactive and reads one constant value, the background or its own tile value (OpenVDB's inactive
// tiles: the inside of a level set reads -background). The layout follows OpenVDB's leaf nodes (8^3, x fastest inside a brick
// here, as in vtkImageData), so a .vdb leaf or a vtkImageData brick is one memcpy.
//
// Voxel (i, j, k), 0 <= i < Dims.x ..., lies in brick (i/8, j/8, k/8) at offset
// (i%8) + 8·(j%8) + 64·(k%8). Bricks are found through a flat coarse 3D table of brick pointers
// (ceil(Dims/8) entries, 8 bytes each: 4 KB per 512 bricks of the domain, i.e. 1/2048 of the
// dense float size). Inactive entries point at one shared constant brick per value (the
// background brick, or the brick of their tile value), so a lookup never branches on activity. Bricks on the far faces of the domain may reach past Dims; those voxels
// are never read.
//
// Construction (ActivateBrick, SetTile) is single-threaded; everything const is thread-safe.
#ifndef txk_SparseVolume_h
#define txk_SparseVolume_h

#include "txk/DenseVolume.h"
#include "txk/VolumeGeometry.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace txk
{

constexpr int BrickLog2 = 3;
constexpr int BrickSide = 1 << BrickLog2; // 8
constexpr int BrickVoxels = BrickSide * BrickSide * BrickSide; // 512

// Brick count along one axis for a side of n voxels.
inline int BrickCount(int n)
{
  return (n + BrickSide - 1) / BrickSide;
}

namespace detail
{
// The 8 voxels of the 2x2x2 block at (i, j, k) in bricked storage, fetching each distinct brick
// once (a block straddles 2, 4 or 8 bricks): brickOf(i, j, k) gives the brick holding a voxel.
template <class BrickOf>
inline void BrickCorners(
  std::int64_t i, std::int64_t j, std::int64_t k, int channels, BrickOf&& brickOf, const float* v[8])
{
  constexpr std::int64_t last = (1 << BrickLog2) - 1;
  const int straddles = ((i & last) == last ? 1 : 0) | ((j & last) == last ? 2 : 0) |
    ((k & last) == last ? 4 : 0);
  const float* bricks[8];
  for (int c = 0; c < 8; ++c)
  {
    const std::int64_t x = i + (c & 1), y = j + ((c >> 1) & 1), z = k + ((c >> 2) & 1);
    const int same = c & straddles; // the first corner in the same brick (same <= c)
    bricks[c] = same == c ? brickOf(x, y, z) : bricks[same];
    const int inBrick = static_cast<int>((x & last) | ((y & last) << BrickLog2) |
      ((z & last) << (2 * BrickLog2)));
    v[c] = bricks[c] + static_cast<std::ptrdiff_t>(inBrick) * channels;
  }
}
} // namespace detail

// What a brick of a SparseVolume holds.
enum class BrickState : unsigned char
{
  Background, // inactive, every voxel the background
  Tile,       // inactive, every voxel the brick's own constant value
  Active,     // stored voxels
};

class SparseVolume
{
public:
  // An all-background volume. background holds `channels` floats (nullptr: zeros). Throws
  // std::invalid_argument unless every side is >= 1 and channels is 1..4.
  SparseVolume(const glm::ivec3& dims, int channels, const float* background = nullptr,
    const VolumeGeometry& geometry = {});
  SparseVolume(const SparseVolume&) = delete;
  SparseVolume& operator=(const SparseVolume&) = delete;
  SparseVolume(SparseVolume&&) = default;
  SparseVolume& operator=(SparseVolume&&) = default;

  // Bricks that hold a voxel differing from the background by more than tolerance in some channel
  // become active (tolerance 0: any difference; NaN voxels always count as different).
  static SparseVolume FromDense(
    const DenseVolume& dense, const float* background, float tolerance = 0.0f);

  const glm::ivec3& Dims() const { return this->Size; }
  int Channels() const { return this->C; }
  const VolumeGeometry& Geometry() const { return this->Placement; }
  void SetGeometry(const VolumeGeometry& geometry) { this->Placement = geometry; }
  const float* Background() const { return this->BackgroundValue; }
  glm::ivec3 BrickGridDims() const { return this->Grid; }

  // Makes brick b (0 <= b < BrickGridDims()) active and returns its BrickVoxels·Channels() floats
  // (x fastest, channels interleaved), filled the first time with the value the brick had (the
  // background or its tile value). Calling it again for an active brick returns the same storage.
  // Nullptr for b outside the grid.
  float* ActivateBrick(const glm::ivec3& b);

  // Makes the inactive brick b read `value` (Channels() floats) everywhere; a value equal to the
  // background makes it a background brick again. Bricks of equal tile values share one constant
  // brick. False (and nothing changed) for b outside the grid, an active brick or a NaN value.
  bool SetTile(const glm::ivec3& b, const float* value);

  BrickState StateOf(const glm::ivec3& b) const { return this->States[this->Slot(b)]; }
  bool IsBrickActive(const glm::ivec3& b) const
  {
    return this->StateOf(b) == BrickState::Active;
  }
  // Brick b's values (a shared constant brick when b is inactive); b must be in the grid.
  const float* BrickAt(const glm::ivec3& b) const { return this->Table[this->Slot(b)]; }
  std::size_t NumberOfActiveBricks() const { return this->Bricks.size(); }
  std::size_t NumberOfTileBricks() const { return this->TileCount; }

  // The Channels() floats of voxel (i, j, k), 0 <= i < Dims.x ...; no bounds checks.
  const float* Voxel(int i, int j, int k) const
  {
    return this->BrickAt({ i >> BrickLog2, j >> BrickLog2, k >> BrickLog2 }) +
      VoxelInBrick(i, j, k) * this->C;
  }
  static int VoxelInBrick(int i, int j, int k)
  {
    constexpr int m = BrickSide - 1;
    return (i & m) | ((j & m) << BrickLog2) | ((k & m) << (2 * BrickLog2));
  }

  // The volume written densely (for tests and for densifying a region).
  DenseVolume ToDense() const;

  // Active bricks + table and states + the constant bricks (background and tile values).
  std::size_t MemoryBytes() const;

  // The sampler's view (see VolumeSampler.h). Caches the last brick it looked up, so one per
  // thread; construction is cheap.
  class Accessor
  {
  public:
    explicit Accessor(const SparseVolume& volume)
      : Volume(&volume)
      , Size(volume.Size)
      , C(volume.C)
    {
    }
    const glm::ivec3& Dims() const { return this->Size; }
    int Channels() const { return this->C; }
    const float* Voxel(std::int64_t i, std::int64_t j, std::int64_t k)
    {
      return this->BrickOf(i, j, k) +
        VoxelInBrick(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)) * this->C;
    }
    // The block at (i, j, k) when its 8 voxels lie in one brick (VolumeSampler.h), else nullptr.
    const float* Block(std::int64_t i, std::int64_t j, std::int64_t k, std::int64_t stride[3])
    {
      constexpr std::int64_t last = BrickSide - 1;
      if ((i & last) == last || (j & last) == last || (k & last) == last)
      {
        return nullptr;
      }
      stride[0] = this->C;
      stride[1] = static_cast<std::int64_t>(BrickSide) * this->C;
      stride[2] = static_cast<std::int64_t>(BrickSide) * BrickSide * this->C;
      return this->Voxel(i, j, k);
    }
    // The 8 voxels of any block inside the grid, each distinct brick fetched once.
    void Corners(std::int64_t i, std::int64_t j, std::int64_t k, const float* v[8])
    {
      detail::BrickCorners(i, j, k, this->C,
        [this](std::int64_t x, std::int64_t y, std::int64_t z) { return this->BrickOf(x, y, z); }, v);
    }

  private:
    // The brick holding voxel (i, j, k), the last one cached.
    const float* BrickOf(std::int64_t i, std::int64_t j, std::int64_t k)
    {
      const glm::ivec3 b(static_cast<int>(i >> BrickLog2), static_cast<int>(j >> BrickLog2),
        static_cast<int>(k >> BrickLog2));
      if (b != this->LastBrick)
      {
        this->LastBrick = b;
        this->LastValues = this->Volume->BrickAt(b);
      }
      return this->LastValues;
    }

    const SparseVolume* Volume;
    glm::ivec3 Size;
    int C;
    glm::ivec3 LastBrick{ -1 };
    const float* LastValues = nullptr;
  };

private:
  std::size_t Slot(const glm::ivec3& b) const
  {
    return (static_cast<std::size_t>(b.z) * this->Grid.y + b.y) * this->Grid.x + b.x;
  }

  glm::ivec3 Size{ 0 };
  glm::ivec3 Grid{ 0 };
  int C = 0;
  VolumeGeometry Placement;
  float BackgroundValue[4] = { 0, 0, 0, 0 };
  std::unique_ptr<float[]> BackgroundBrick;
  std::vector<std::unique_ptr<float[]>> Bricks; // active bricks, in activation order
  std::vector<const float*> Table;              // coarse 3D table, x fastest
  std::vector<BrickState> States;               // per table entry
  // One constant brick per distinct tile value (few: a level set has one, -background).
  std::vector<std::unique_ptr<float[]>> TileBricks;
  std::size_t TileCount = 0; // bricks in the Tile state
};

} // namespace txk

#endif
