#include "txk/VolumePyramid.h"

#include "txk/MipTaps.h"
#include "txk/VolumeFootprint.h"

#include <algorithm>
#include <cstring>

namespace txk
{

struct VolumePyramid::Level
{
  glm::ivec3 Dims{ 0 };
  glm::ivec3 Grid{ 0 };
  std::size_t BrickTotal = 0;
  // Levels >= 1 only.
  std::unique_ptr<std::atomic<const float*>[]> Table; // nullptr: not built yet
  std::unique_ptr<std::once_flag[]> Once;
  std::vector<std::unique_ptr<float[]>> Storage;       // per brick, written under its once_flag
  std::vector<std::unique_ptr<std::uint64_t[]>> Masks; // per brick; nullptr: every voxel active
  std::vector<MipTaps> Taps[3];                        // from the child level, per axis
  std::atomic<std::size_t> BricksBuilt{ 0 };
  std::atomic<std::size_t> ActiveBricks{ 0 };
  std::atomic<std::size_t> VoxelsBuilt{ 0 };
  std::atomic<std::size_t> Bytes{ 0 };

  std::size_t Slot(const glm::ivec3& b) const
  {
    return (static_cast<std::size_t>(b.z) * this->Grid.y + b.y) * this->Grid.x + b.x;
  }
  glm::ivec3 BrickOf(std::size_t slot) const
  {
    const std::size_t gx = this->Grid.x;
    const std::size_t gy = this->Grid.y;
    return { static_cast<int>(slot % gx), static_cast<int>((slot / gx) % gy),
      static_cast<int>(slot / (gx * gy)) };
  }
};

namespace
{
constexpr int MaxChildSpan = 2 * BrickSide + 1; // 17 children per axis cover 8 parents (3-tap)
} // namespace

VolumePyramid::VolumePyramid(std::shared_ptr<const DenseVolume> level0)
  : Dense(std::move(level0))
{
  this->C = this->Dense->Channels();
  this->Placement = this->Dense->Geometry();
  this->Initialise(this->Dense->Dims());
}

VolumePyramid::VolumePyramid(std::shared_ptr<const SparseVolume> level0)
  : Sparse(std::move(level0))
{
  this->C = this->Sparse->Channels();
  this->Placement = this->Sparse->Geometry();
  std::memcpy(this->BackgroundValue, this->Sparse->Background(), sizeof(float) * this->C);
  this->Initialise(this->Sparse->Dims());
}

VolumePyramid::~VolumePyramid() = default;

void VolumePyramid::Initialise(const glm::ivec3& dims)
{
  this->BackgroundBrick.reset(new float[static_cast<std::size_t>(BrickVoxels) * this->C]);
  for (int v = 0; v < BrickVoxels; ++v)
  {
    std::memcpy(this->BackgroundBrick.get() + static_cast<std::size_t>(v) * this->C,
      this->BackgroundValue, sizeof(float) * this->C);
  }
  const int count = VolumeMipLevelCount(dims);
  glm::ivec3 size = dims;
  for (int k = 0; k < count; ++k)
  {
    auto level = std::make_unique<Level>();
    if (k > 0)
    {
      for (int a = 0; a < 3; ++a)
      {
        level->Taps[a] = MipAxisTaps(size[a]);
        size[a] = MipHalve(size[a]);
      }
    }
    level->Dims = size;
    level->Grid = glm::ivec3(BrickCount(size.x), BrickCount(size.y), BrickCount(size.z));
    level->BrickTotal = static_cast<std::size_t>(level->Grid.x) * level->Grid.y * level->Grid.z;
    if (k > 0)
    {
      level->Table.reset(new std::atomic<const float*>[level->BrickTotal]);
      for (std::size_t s = 0; s < level->BrickTotal; ++s)
      {
        level->Table[s].store(nullptr, std::memory_order_relaxed);
      }
      level->Once.reset(new std::once_flag[level->BrickTotal]);
      level->Storage.resize(level->BrickTotal);
      level->Masks.resize(level->BrickTotal);
    }
    this->Levels.push_back(std::move(level));
  }
}

glm::ivec3 VolumePyramid::LevelDims(int k) const
{
  k = std::clamp(k, 0, this->NumberOfLevels() - 1);
  return this->Levels[k]->Dims;
}

glm::dvec3 VolumePyramid::LevelIndex(int k, const glm::dvec3& x) const
{
  k = std::clamp(k, 0, this->NumberOfLevels() - 1);
  if (k == 0)
  {
    return x;
  }
  const glm::dvec3 n0(this->Levels[0]->Dims);
  const glm::dvec3 nk(this->Levels[k]->Dims);
  return (x + 0.5) * (nk / n0) - 0.5;
}

const float* VolumePyramid::BrickValues(int k, const glm::ivec3& b) const
{
  const Level& level = *this->Levels[k];
  if (k == 0)
  {
    return this->Sparse->BrickAt(b); // dense level 0 is read directly, never through bricks
  }
  const std::size_t slot = level.Slot(b);
  const float* values = level.Table[slot].load(std::memory_order_acquire);
  if (!values)
  {
    this->BuildBrick(k, slot);
    values = level.Table[slot].load(std::memory_order_acquire);
  }
  return values;
}

void VolumePyramid::BuildBrick(int k, std::size_t slot) const
{
  Level& level = *this->Levels[k];
  std::call_once(level.Once[slot], [this, k, slot, &level] {
    const Level& child = *this->Levels[k - 1];
    const int c = this->C;
    const glm::ivec3 b = level.BrickOf(slot);
    // Parent voxels [p0, p1) of this brick and the child voxels [c0, c1) their taps read.
    glm::ivec3 p0, p1, c0, c1;
    for (int a = 0; a < 3; ++a)
    {
      p0[a] = b[a] * BrickSide;
      p1[a] = std::min(p0[a] + BrickSide, level.Dims[a]);
      c0[a] = level.Taps[a][p0[a]].First;
      const MipTaps& last = level.Taps[a][p1[a] - 1];
      c1[a] = last.First + last.Count;
    }
    const glm::ivec3 span = c1 - c0;

    // 1. Make sure every child brick exists before gathering (building them may recurse, and the
    //    gather buffers below must not be in use then).
    const glm::ivec3 cb0 = c0 / BrickSide;
    const glm::ivec3 cb1 = (c1 - 1) / BrickSide;
    //    Per child brick: its values, and its activity (every voxel, none, or a mask).
    const float* childBricks[3][3][3] = {};
    const std::uint64_t* childMasks[3][3][3] = {};
    bool childActive[3][3][3] = {};
    bool anyActive = k - 1 == 0 && this->Dense;
    if (!anyActive)
    {
      for (int z = cb0.z; z <= cb1.z; ++z)
      {
        for (int y = cb0.y; y <= cb1.y; ++y)
        {
          for (int x = cb0.x; x <= cb1.x; ++x)
          {
            const glm::ivec3 cb(x, y, z);
            const float* values = this->BrickValues(k - 1, cb);
            const bool active = k - 1 == 0 ? this->Sparse->IsBrickActive(cb)
                                           : values != this->BackgroundBrick.get();
            childBricks[z - cb0.z][y - cb0.y][x - cb0.x] = values;
            childActive[z - cb0.z][y - cb0.y][x - cb0.x] = active;
            childMasks[z - cb0.z][y - cb0.y][x - cb0.x] =
              (active && k - 1 > 0) ? child.Masks[child.Slot(cb)].get() : nullptr;
            anyActive = anyActive || active;
          }
        }
      }
    }
    std::size_t parentVoxels = 1;
    for (int a = 0; a < 3; ++a)
    {
      parentVoxels *= static_cast<std::size_t>(p1[a] - p0[a]);
    }
    if (!anyActive)
    {
      // Nothing but background below: an inactive brick, no arithmetic.
      level.BricksBuilt.fetch_add(1, std::memory_order_relaxed);
      level.VoxelsBuilt.fetch_add(parentVoxels, std::memory_order_relaxed);
      level.Table[slot].store(this->BackgroundBrick.get(), std::memory_order_release);
      return;
    }

    // 2. Gather the child region: values and activity (0 or 1).
    //    Per-thread buffers (not on the stack: step 1 recurses through this function).
    thread_local std::vector<float> valueBuffer(MaxChildSpan * MaxChildSpan * MaxChildSpan * 4);
    thread_local std::vector<float> activeBuffer(MaxChildSpan * MaxChildSpan * MaxChildSpan);
    float* values = valueBuffer.data();
    float* active = activeBuffer.data();
    for (int z = 0; z < span.z; ++z)
    {
      const int cz = c0.z + z;
      for (int y = 0; y < span.y; ++y)
      {
        const int cy = c0.y + y;
        for (int x = 0; x < span.x; ++x)
        {
          const int cx = c0.x + x;
          const int local = (z * span.y + y) * span.x + x;
          const float* v;
          bool on;
          if (k - 1 == 0 && this->Dense)
          {
            v = this->Dense->Voxel(cx, cy, cz);
            on = true;
          }
          else
          {
            const int bx = (cx >> BrickLog2) - cb0.x;
            const int by = (cy >> BrickLog2) - cb0.y;
            const int bz = (cz >> BrickLog2) - cb0.z;
            const int inBrick = SparseVolume::VoxelInBrick(cx, cy, cz);
            v = childBricks[bz][by][bx] + static_cast<std::size_t>(inBrick) * c;
            const std::uint64_t* mask = childMasks[bz][by][bx];
            on = childActive[bz][by][bx] && (!mask || ((mask[inBrick >> 6] >> (inBrick & 63)) & 1u));
          }
          std::memcpy(values + static_cast<std::size_t>(local) * c, v, sizeof(float) * c);
          active[local] = on ? 1.0f : 0.0f;
        }
      }
    }

    // 3. Weighted averages over active children.
    std::unique_ptr<float[]> brick(new float[static_cast<std::size_t>(BrickVoxels) * c]);
    std::memcpy(brick.get(), this->BackgroundBrick.get(), sizeof(float) * BrickVoxels * c);
    std::uint64_t mask[BrickVoxels / 64] = {};
    std::size_t activeCount = 0;
    std::size_t voxelCount = 0;
    for (int pz = p0.z; pz < p1.z; ++pz)
    {
      const MipTaps& tz = level.Taps[2][pz];
      for (int py = p0.y; py < p1.y; ++py)
      {
        const MipTaps& ty = level.Taps[1][py];
        for (int px = p0.x; px < p1.x; ++px)
        {
          const MipTaps& tx = level.Taps[0][px];
          double sum[4] = { 0, 0, 0, 0 };
          double weightSum = 0.0;
          for (int dz = 0; dz < tz.Count; ++dz)
          {
            const int z = tz.First + dz - c0.z;
            for (int dy = 0; dy < ty.Count; ++dy)
            {
              const int y = ty.First + dy - c0.y;
              const double wzy = tz.Weight[dz] * ty.Weight[dy];
              for (int dx = 0; dx < tx.Count; ++dx)
              {
                const int local = (z * span.y + y) * span.x + (tx.First + dx - c0.x);
                const double w = wzy * tx.Weight[dx] * active[local];
                const float* v = values + static_cast<std::size_t>(local) * c;
                for (int ch = 0; ch < c; ++ch)
                {
                  sum[ch] += w * v[ch];
                }
                weightSum += w;
              }
            }
          }
          ++voxelCount;
          if (weightSum > 0.0)
          {
            const int inBrick = SparseVolume::VoxelInBrick(px, py, pz);
            float* out = brick.get() + static_cast<std::size_t>(inBrick) * c;
            for (int ch = 0; ch < c; ++ch)
            {
              out[ch] = static_cast<float>(sum[ch] / weightSum);
            }
            mask[inBrick >> 6] |= std::uint64_t(1) << (inBrick & 63);
            ++activeCount;
          }
        }
      }
    }

    level.BricksBuilt.fetch_add(1, std::memory_order_relaxed);
    level.VoxelsBuilt.fetch_add(voxelCount, std::memory_order_relaxed);
    if (activeCount == 0)
    {
      level.Table[slot].store(this->BackgroundBrick.get(), std::memory_order_release);
      return;
    }
    std::size_t bytes = sizeof(float) * BrickVoxels * c;
    if (activeCount != voxelCount)
    {
      level.Masks[slot].reset(new std::uint64_t[BrickVoxels / 64]);
      std::memcpy(level.Masks[slot].get(), mask, sizeof(mask));
      bytes += sizeof(mask);
    }
    level.ActiveBricks.fetch_add(1, std::memory_order_relaxed);
    level.Bytes.fetch_add(bytes, std::memory_order_relaxed);
    level.Storage[slot] = std::move(brick);
    level.Table[slot].store(level.Storage[slot].get(), std::memory_order_release);
  });
}

void VolumePyramid::BuildLevel(int k) const
{
  k = std::min(k, this->NumberOfLevels() - 1);
  for (int l = 1; l <= k; ++l)
  {
    const Level& level = *this->Levels[l];
    for (std::size_t s = 0; s < level.BrickTotal; ++s)
    {
      this->BrickValues(l, level.BrickOf(s));
    }
  }
}

VolumeLevelStats VolumePyramid::LevelStats(int k) const
{
  k = std::clamp(k, 0, this->NumberOfLevels() - 1);
  const Level& level = *this->Levels[k];
  VolumeLevelStats stats;
  stats.Dims = level.Dims;
  stats.BrickGrid = level.Grid;
  if (k == 0)
  {
    const std::size_t voxels =
      static_cast<std::size_t>(level.Dims.x) * level.Dims.y * level.Dims.z;
    if (this->Dense)
    {
      stats.BricksBuilt = stats.ActiveBricks = level.BrickTotal;
      stats.VoxelsBuilt = voxels;
      stats.Bytes = this->Dense->NumberOfValues() * sizeof(float);
    }
    else
    {
      stats.BricksBuilt = stats.ActiveBricks = this->Sparse->NumberOfActiveBricks();
      stats.VoxelsBuilt = std::min(voxels, stats.ActiveBricks * BrickVoxels);
      stats.Bytes = this->Sparse->MemoryBytes();
    }
    return stats;
  }
  stats.BricksBuilt = level.BricksBuilt.load(std::memory_order_relaxed);
  stats.ActiveBricks = level.ActiveBricks.load(std::memory_order_relaxed);
  stats.VoxelsBuilt = level.VoxelsBuilt.load(std::memory_order_relaxed);
  stats.Bytes = level.Bytes.load(std::memory_order_relaxed);
  return stats;
}

std::size_t VolumePyramid::BuiltBytes() const
{
  std::size_t bytes = 0;
  for (int k = 1; k < this->NumberOfLevels(); ++k)
  {
    bytes += this->Levels[k]->Bytes.load(std::memory_order_relaxed);
  }
  return bytes;
}

VolumePyramid::Accessor::Accessor(const VolumePyramid& pyramid, int level)
  : Pyramid(&pyramid)
  , LevelNumber(std::clamp(level, 0, pyramid.NumberOfLevels() - 1))
  , Size(pyramid.LevelDims(level))
  , C(pyramid.Channels())
{
  if (this->LevelNumber == 0 && pyramid.Dense)
  {
    this->DenseValues = pyramid.Dense->Data();
    this->StrideY = static_cast<std::int64_t>(this->Size.x) * this->C;
    this->StrideZ = this->StrideY * this->Size.y;
  }
  else if (this->LevelNumber == 0)
  {
    this->SparseLevel0 = pyramid.Sparse.get();
  }
  else
  {
    const Level& level = *pyramid.Levels[this->LevelNumber];
    this->Table = level.Table.get();
    this->Grid = level.Grid;
  }
}

} // namespace txk
