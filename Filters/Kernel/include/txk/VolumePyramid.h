// A 3D mip pyramid over a dense or sparse volume, built lazily per level AND per brick, safely
// from several threads.
//
// Level 0 is the source volume (not copied). Level k+1 halves level k on every side (floor; a side
// of 1 stays 1) with the per-axis weights of txk/MipTaps.h (the 3D weights are their products),
// so a parent of an even-sided level is the average of its 8 children, odd sides use the
// mean-preserving 3-tap rule, and there are VolumeMipLevelCount(dims) levels down to 1x1x1.
//
// Levels >= 1 are stored as 8^3 bricks (SparseVolume.h's layout). A brick is computed the first
// time a lookup (or BuildLevel) needs it, once (std::call_once per brick), from the child bricks
// it covers, which are built on demand the same way: a query confined to a small region builds
// only the bricks over that region on every level it touches.
//
// Sparse-aware: only active voxels carry weight. A voxel of level 0 is active when its brick is
// (every voxel of a dense volume is); a parent is the weighted average over its active children
// (weights renormalised), active when it has any. A parent with no active child is inactive and
// keeps the inactive children's value: exactly their value when they all hold the same one (the
// background, or a tile value such as a level set's -background inside), else their weighted
// mean (where tiles of different values meet, so each level keeps its child level's mean there).
// A parent brick with no active voxel and one value is not stored (it points at a shared constant
// brick: the background's or that value's), so the pyramid of a sparse grid stays sparse and
// inactive values never bleed into active data while averaging. (Trilinear lookups next to the
// active region still blend with the inactive values, as on level 0 and in OpenVDB.)
//
// Index spaces: level k's voxels are cell-centred on the same domain as level 0's: level-0
// index x maps to level-k index (x + 0.5) · n_k / n_0 - 0.5 per axis (LevelIndex).
#ifndef txk_VolumePyramid_h
#define txk_VolumePyramid_h

#include "txk/DenseVolume.h"
#include "txk/SparseVolume.h"
#include "txk/VolumeGeometry.h"

#include <glm/vec3.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace txk
{

// What one level holds so far.
struct VolumeLevelStats
{
  glm::ivec3 Dims{ 0 };
  glm::ivec3 BrickGrid{ 0 };   // bricks on this level's domain
  std::size_t BricksBuilt = 0; // bricks computed so far (level 0: its active bricks)
  std::size_t ActiveBricks = 0; // of those, the ones with active voxels (stored)
  std::size_t TileBricks = 0;   // of those, inactive ones of one non-background value (not stored)
  std::size_t VoxelsBuilt = 0; // in-domain voxels of the computed bricks
  std::size_t Bytes = 0;       // memory of the stored bricks (level 0: the source's own bytes)
};

class VolumePyramid
{
public:
  explicit VolumePyramid(std::shared_ptr<const DenseVolume> level0);
  explicit VolumePyramid(std::shared_ptr<const SparseVolume> level0);
  ~VolumePyramid();
  VolumePyramid(const VolumePyramid&) = delete;
  VolumePyramid& operator=(const VolumePyramid&) = delete;

  int NumberOfLevels() const { return static_cast<int>(this->Levels.size()); }
  // Level k's size (k clamped to [0, NumberOfLevels()-1]); builds nothing.
  glm::ivec3 LevelDims(int k) const;
  int Channels() const { return this->C; }
  const VolumeGeometry& Geometry() const { return this->Placement; }
  bool IsSparse() const { return this->Sparse != nullptr; }
  // The background (zeros for a dense source).
  const float* Background() const { return this->BackgroundValue; }

  // Level-k continuous index of the level-0 continuous index x.
  glm::dvec3 LevelIndex(int k, const glm::dvec3& x) const;

  // Computes every brick of levels 1..k not built yet, level by level, on `threads` threads
  // (std::thread; 1: the calling thread only). Every brick is computed from its finished child
  // bricks by the same arithmetic, so the result is bit-identical for any number of threads and to
  // lazy builds. For benchmarks and for callers that want the whole pyramid; lookups never need it.
  void BuildLevel(int k, int threads = 1) const;

  VolumeLevelStats LevelStats(int k) const;
  // Bytes of the levels >= 1 built so far.
  std::size_t BuiltBytes() const;

  // The sampler's view of level k (see VolumeSampler.h): builds bricks as it reaches them;
  // caches the last brick, so one per thread.
  class Accessor
  {
  public:
    Accessor(const VolumePyramid& pyramid, int level);
    const glm::ivec3& Dims() const { return this->Size; }
    int Channels() const { return this->C; }
    const float* Voxel(std::int64_t i, std::int64_t j, std::int64_t k)
    {
      if (this->DenseValues)
      {
        return this->DenseValues + i * this->C + j * this->StrideY + k * this->StrideZ;
      }
      return this->BrickOf(i, j, k) +
        SparseVolume::VoxelInBrick(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)) *
        this->C;
    }
    // The block at (i, j, k) (VolumeSampler.h): always on a dense level 0; on bricks when its 8
    // voxels lie in one brick, else nullptr.
    const float* Block(std::int64_t i, std::int64_t j, std::int64_t k, std::int64_t stride[3])
    {
      if (this->DenseValues)
      {
        stride[0] = this->C;
        stride[1] = this->StrideY;
        stride[2] = this->StrideZ;
        return this->DenseValues + i * this->C + j * this->StrideY + k * this->StrideZ;
      }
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
      if (this->DenseValues)
      {
        for (int c = 0; c < 8; ++c)
        {
          v[c] = this->Voxel(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        }
        return;
      }
      detail::BrickCorners(i, j, k, this->C,
        [this](std::int64_t x, std::int64_t y, std::int64_t z) { return this->BrickOf(x, y, z); }, v);
    }

  private:
    const VolumePyramid* Pyramid;
    int LevelNumber;
    glm::ivec3 Size;
    int C;
    const float* DenseValues = nullptr; // level 0 of a dense source
    std::int64_t StrideY = 0;
    std::int64_t StrideZ = 0;
    glm::ivec3 LastBrick{ -1 };
    const float* LastValues = nullptr;
    // Direct views of the brick tables (no call on the hot path): level 0 of a sparse source, or
    // the table of a level >= 1 (nullptr entries are not built yet: VolumePyramid builds them).
    const SparseVolume* SparseLevel0 = nullptr;
    const std::atomic<const float*>* Table = nullptr;
    glm::ivec3 Grid{ 0 };

    const float* BrickOf(std::int64_t i, std::int64_t j, std::int64_t k)
    {
      const glm::ivec3 b(static_cast<int>(i >> BrickLog2), static_cast<int>(j >> BrickLog2),
        static_cast<int>(k >> BrickLog2));
      if (b != this->LastBrick)
      {
        this->LastBrick = b;
        const float* values = nullptr;
        if (this->SparseLevel0)
        {
          values = this->SparseLevel0->BrickAt(b);
        }
        else
        {
          // Built bricks are never replaced: one acquire load (a plain load on x86) and no
          // call_once unless the brick is missing.
          values = this->Table[(static_cast<std::size_t>(b.z) * this->Grid.y + b.y) * this->Grid.x + b.x]
                     .load(std::memory_order_acquire);
          if (!values)
          {
            values = this->Pyramid->BrickValues(this->LevelNumber, b);
          }
        }
        this->LastValues = values;
      }
      return this->LastValues;
    }
  };

private:
  struct Level;
  void Initialise(const glm::ivec3& dims);
  // Brick b of level k >= 0 (built if needed); the background brick when inactive.
  const float* BrickValues(int k, const glm::ivec3& b) const;
  void BuildBrick(int k, std::size_t brick) const;
  void ComputeBrick(int k, std::size_t brick) const;
  // The shared brick whose voxels all hold value (the background brick for the background).
  const float* ConstantBrick(const float* value, bool* created) const;
  // Makes brick `slot` of `level` the shared constant brick of value (stats, state and table).
  void StoreConstantBrick(Level& level, std::size_t slot, const float* value) const;

  std::shared_ptr<const DenseVolume> Dense;
  std::shared_ptr<const SparseVolume> Sparse;
  int C = 0;
  VolumeGeometry Placement;
  float BackgroundValue[4] = { 0, 0, 0, 0 };
  std::unique_ptr<float[]> BackgroundBrick;
  std::vector<std::unique_ptr<Level>> Levels;
  mutable std::mutex ConstantLock; // guards ConstantBricks (bricks are built from several threads)
  mutable std::vector<std::unique_ptr<float[]>> ConstantBricks;
};

} // namespace txk

#endif
