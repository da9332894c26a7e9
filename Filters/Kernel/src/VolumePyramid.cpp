#include "txk/VolumePyramid.h"

#include "txk/MipTaps.h"
#include "txk/VolumeFootprint.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <thread>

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
  std::unique_ptr<unsigned char[]> State;              // per brick, a ChildKind, set before Table
  std::vector<MipTaps> Taps[3];                        // from the child level, per axis
  bool EvenChild = false;                              // the child level's sides are all even
  std::atomic<std::size_t> BricksBuilt{ 0 };
  std::atomic<std::size_t> ActiveBricks{ 0 };
  std::atomic<std::size_t> TileBricks{ 0 };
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
      level->EvenChild = size.x % 2 == 0 && size.y % 2 == 0 && size.z % 2 == 0;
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
      level->State.reset(new unsigned char[level->BrickTotal]());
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

namespace
{
// What a child brick holds, as the parent's computation sees it.
enum ChildKind : unsigned char
{
  ChildConstant, // inactive, every voxel one value (the background or a tile value)
  ChildFull,     // every voxel active
  ChildMasked,   // the active voxels are the mask's bits (possibly none)
};

bool MaskBit(const std::uint64_t* mask, int voxel)
{
  return (mask[voxel >> 6] >> (voxel & 63)) & 1u;
}

bool SameValue(const float* a, const float* b, int channels)
{
  return std::memcmp(a, b, sizeof(float) * channels) == 0;
}

// One child brick (or the dense level 0) as the parents of one even-sided sub-box read it.
struct ChildView
{
  const float* Base = nullptr;         // the child voxel under the sub-box's first parent
  std::int64_t Stride[3] = { 0, 0, 0 }; // floats to the next child voxel per axis
  const std::uint64_t* Mask = nullptr;  // ChildMasked only
  glm::ivec3 InBrick{ 0 };              // Base's voxel inside its brick (for the mask)
  ChildKind Kind = ChildFull;
};

// The parents [lo, hi) of a brick (brick-local coordinates) over an even child level, each the
// mean of its 2x2x2 children, which lie in `child`. The arithmetic is the general path's (below)
// for weights 1/8: sum of w·v in z, y, x order, over the active children, divided by their
// weight, so both paths give the same bits. Returns the number of active parents; sets their
// mask bits.
int AverageEvenBlock(const ChildView& child, const glm::ivec3& lo, const glm::ivec3& hi, int c,
  float* brick, std::uint64_t* mask)
{
  constexpr double w = 0.125;
  const std::int64_t sx = child.Stride[0], sy = child.Stride[1], sz = child.Stride[2];
  const std::int64_t offsets[8] = { 0, sx, sy, sx + sy, sz, sx + sz, sy + sz, sx + sy + sz };
  int active = 0;
  for (int z = lo.z; z < hi.z; ++z)
  {
    for (int y = lo.y; y < hi.y; ++y)
    {
      for (int x = lo.x; x < hi.x; ++x)
      {
        const int inBrick = SparseVolume::VoxelInBrick(x, y, z);
        const glm::ivec3 d(2 * (x - lo.x), 2 * (y - lo.y), 2 * (z - lo.z));
        const float* p = child.Base + d.x * sx + d.y * sy + d.z * sz;
        float* out = brick + static_cast<std::size_t>(inBrick) * c;
        if (child.Kind == ChildFull)
        {
          for (int ch = 0; ch < c; ++ch)
          {
            double sum = 0.0;
            for (int n = 0; n < 8; ++n)
            {
              sum += w * p[offsets[n] + ch];
            }
            out[ch] = static_cast<float>(sum); // the weights sum to exactly 1
          }
          mask[inBrick >> 6] |= std::uint64_t(1) << (inBrick & 63);
          ++active;
          continue;
        }
        // Masked: which of the 8 children are active.
        int on = 0;
        for (int n = 0; n < 8; ++n)
        {
          const int v = SparseVolume::VoxelInBrick(
            child.InBrick.x + d.x + (n & 1), child.InBrick.y + d.y + ((n >> 1) & 1),
            child.InBrick.z + d.z + ((n >> 2) & 1));
          on |= MaskBit(child.Mask, v) ? 1 << n : 0;
        }
        if (on)
        {
          for (int ch = 0; ch < c; ++ch)
          {
            double sum = 0.0, weight = 0.0;
            for (int n = 0; n < 8; ++n)
            {
              if (on & (1 << n))
              {
                sum += w * p[offsets[n] + ch];
                weight += w;
              }
            }
            out[ch] = static_cast<float>(sum / weight);
          }
          mask[inBrick >> 6] |= std::uint64_t(1) << (inBrick & 63);
          ++active;
          continue;
        }
        // No active child: their value if they share one, else their mean.
        bool uniform = true;
        for (int n = 1; n < 8 && uniform; ++n)
        {
          uniform = SameValue(p + offsets[n], p, c);
        }
        for (int ch = 0; ch < c; ++ch)
        {
          if (uniform)
          {
            out[ch] = p[ch];
            continue;
          }
          double sum = 0.0;
          for (int n = 0; n < 8; ++n)
          {
            sum += w * p[offsets[n] + ch];
          }
          out[ch] = static_cast<float>(sum);
        }
      }
    }
  }
  return active;
}

// Fills the parents [lo, hi) of a brick with one value.
void FillBlock(const float* value, const glm::ivec3& lo, const glm::ivec3& hi, int c, float* brick)
{
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x)
        std::memcpy(brick + static_cast<std::size_t>(SparseVolume::VoxelInBrick(x, y, z)) * c, value,
          sizeof(float) * c);
}
} // namespace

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

const float* VolumePyramid::ConstantBrick(const float* value, bool* created) const
{
  *created = false;
  if (SameValue(value, this->BackgroundValue, this->C))
  {
    return this->BackgroundBrick.get();
  }
  std::lock_guard<std::mutex> lock(this->ConstantLock);
  for (const auto& brick : this->ConstantBricks)
  {
    if (SameValue(brick.get(), value, this->C))
    {
      return brick.get();
    }
  }
  std::unique_ptr<float[]> brick(new float[static_cast<std::size_t>(BrickVoxels) * this->C]);
  for (int v = 0; v < BrickVoxels; ++v)
  {
    std::memcpy(brick.get() + static_cast<std::size_t>(v) * this->C, value, sizeof(float) * this->C);
  }
  this->ConstantBricks.push_back(std::move(brick));
  *created = true;
  return this->ConstantBricks.back().get();
}

void VolumePyramid::StoreConstantBrick(Level& level, std::size_t slot, const float* value) const
{
  bool created = false;
  const float* constant = this->ConstantBrick(value, &created);
  if (constant != this->BackgroundBrick.get())
  {
    level.TileBricks.fetch_add(1, std::memory_order_relaxed);
  }
  if (created)
  {
    level.Bytes.fetch_add(sizeof(float) * BrickVoxels * this->C, std::memory_order_relaxed);
  }
  level.State[slot] = ChildConstant;
  level.Table[slot].store(constant, std::memory_order_release);
}

void VolumePyramid::BuildBrick(int k, std::size_t slot) const
{
  Level& level = *this->Levels[k];
  std::call_once(level.Once[slot], [this, k, slot] { this->ComputeBrick(k, slot); });
}

void VolumePyramid::ComputeBrick(int k, std::size_t slot) const
{
  Level& level = *this->Levels[k];
  const Level& child = *this->Levels[k - 1];
  const int c = this->C;
  const bool denseChild = k - 1 == 0 && this->Dense;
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
  std::size_t parentVoxels = 1;
  for (int a = 0; a < 3; ++a)
  {
    parentVoxels *= static_cast<std::size_t>(p1[a] - p0[a]);
  }

  // 1. Make sure every child brick exists before reading (building them may recurse, and the
  //    gather buffers below must not be in use then); note what each holds.
  const glm::ivec3 cb0 = c0 / BrickSide;
  const glm::ivec3 cb1 = (c1 - 1) / BrickSide;
  const float* childBricks[3][3][3] = {};
  const std::uint64_t* childMasks[3][3][3] = {};
  ChildKind childKinds[3][3][3] = {};
  // All children inactive with one value: the parent brick is that constant, no arithmetic.
  const float* constantValue = nullptr;
  bool oneConstant = !denseChild;
  if (!denseChild)
  {
    for (int z = cb0.z; z <= cb1.z; ++z)
    {
      for (int y = cb0.y; y <= cb1.y; ++y)
      {
        for (int x = cb0.x; x <= cb1.x; ++x)
        {
          const glm::ivec3 cb(x, y, z);
          const float* values = this->BrickValues(k - 1, cb);
          ChildKind kind;
          const std::uint64_t* mask = nullptr;
          if (k - 1 == 0)
          {
            kind = this->Sparse->IsBrickActive(cb) ? ChildFull : ChildConstant;
          }
          else
          {
            kind = static_cast<ChildKind>(child.State[child.Slot(cb)]);
            mask = child.Masks[child.Slot(cb)].get();
          }
          childBricks[z - cb0.z][y - cb0.y][x - cb0.x] = values;
          childMasks[z - cb0.z][y - cb0.y][x - cb0.x] = mask;
          childKinds[z - cb0.z][y - cb0.y][x - cb0.x] = kind;
          if (kind != ChildConstant)
          {
            oneConstant = false;
          }
          else if (!constantValue)
          {
            constantValue = values;
          }
          else if (!SameValue(values, constantValue, c))
          {
            oneConstant = false;
          }
        }
      }
    }
  }
  level.BricksBuilt.fetch_add(1, std::memory_order_relaxed);
  level.VoxelsBuilt.fetch_add(parentVoxels, std::memory_order_relaxed);
  if (oneConstant)
  {
    this->StoreConstantBrick(level, slot, constantValue);
    return;
  }

  std::unique_ptr<float[]> brick(new float[static_cast<std::size_t>(BrickVoxels) * c]);
  std::memcpy(brick.get(), this->BackgroundBrick.get(), sizeof(float) * BrickVoxels * c);
  std::uint64_t mask[BrickVoxels / 64] = {};
  std::size_t activeCount = 0;

  if (level.EvenChild)
  {
    // 2a. Even child sides: the 8 children of a parent lie in one child brick, so each octant
    //     of this brick reads one child brick in place (no gather).
    for (int o = 0; o < 8; ++o)
    {
      const glm::ivec3 octant(o & 1, (o >> 1) & 1, (o >> 2) & 1);
      const glm::ivec3 lo = octant * (BrickSide / 2);
      const glm::ivec3 hi = glm::min(lo + BrickSide / 2, p1 - p0);
      if (lo.x >= hi.x || lo.y >= hi.y || lo.z >= hi.z)
      {
        continue;
      }
      const glm::ivec3 first = 2 * (p0 + lo); // the child under the octant's first parent
      ChildView view;
      if (denseChild)
      {
        view.Base = this->Dense->Voxel(first.x, first.y, first.z);
        view.Stride[0] = c;
        view.Stride[1] = static_cast<std::int64_t>(child.Dims.x) * c;
        view.Stride[2] = view.Stride[1] * child.Dims.y;
        view.Kind = ChildFull;
      }
      else
      {
        const glm::ivec3 cb = first / BrickSide - cb0;
        view.InBrick = first - (first / BrickSide) * BrickSide;
        view.Kind = childKinds[cb.z][cb.y][cb.x];
        view.Mask = childMasks[cb.z][cb.y][cb.x];
        view.Base = childBricks[cb.z][cb.y][cb.x] +
          static_cast<std::size_t>(SparseVolume::VoxelInBrick(view.InBrick.x, view.InBrick.y, view.InBrick.z)) * c;
        view.Stride[0] = c;
        view.Stride[1] = static_cast<std::int64_t>(BrickSide) * c;
        view.Stride[2] = static_cast<std::int64_t>(BrickSide) * BrickSide * c;
        if (view.Kind == ChildMasked && !view.Mask)
        {
          view.Kind = ChildFull;
        }
      }
      if (view.Kind == ChildConstant)
      {
        FillBlock(view.Base, lo, hi, c, brick.get()); // inactive children of one value
        continue;
      }
      activeCount += static_cast<std::size_t>(AverageEvenBlock(view, lo, hi, c, brick.get(), mask));
    }
  }
  else
  {
    // 2b. Any sides: gather the child region (values and activity), then weighted averages.
    //     Per-thread buffers (not on the stack: step 1 recurses through this function).
    thread_local std::vector<float> valueBuffer(MaxChildSpan * MaxChildSpan * MaxChildSpan * 4);
    thread_local std::vector<unsigned char> activeBuffer(MaxChildSpan * MaxChildSpan * MaxChildSpan);
    float* values = valueBuffer.data();
    unsigned char* active = activeBuffer.data();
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
          if (denseChild)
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
            const ChildKind kind = childKinds[bz][by][bx];
            const std::uint64_t* childMask = childMasks[bz][by][bx];
            on = kind == ChildFull || (kind == ChildMasked && (!childMask || MaskBit(childMask, inBrick)));
          }
          std::memcpy(values + static_cast<std::size_t>(local) * c, v, sizeof(float) * c);
          active[local] = on ? 1 : 0;
        }
      }
    }
    for (int pz = p0.z; pz < p1.z; ++pz)
    {
      const MipTaps& tz = level.Taps[2][pz];
      for (int py = p0.y; py < p1.y; ++py)
      {
        const MipTaps& ty = level.Taps[1][py];
        for (int px = p0.x; px < p1.x; ++px)
        {
          const MipTaps& tx = level.Taps[0][px];
          // Active children (weights renormalised) and, for a parent without any, all children.
          double sum[4] = { 0, 0, 0, 0 };
          double weightSum = 0.0;
          double inactiveSum[4] = { 0, 0, 0, 0 };
          double inactiveWeight = 0.0;
          const float* firstValue = nullptr;
          bool uniform = true;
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
                const double w = wzy * tx.Weight[dx];
                const float* v = values + static_cast<std::size_t>(local) * c;
                if (active[local])
                {
                  for (int ch = 0; ch < c; ++ch)
                  {
                    sum[ch] += w * v[ch];
                  }
                  weightSum += w;
                  continue;
                }
                for (int ch = 0; ch < c; ++ch)
                {
                  inactiveSum[ch] += w * v[ch];
                }
                inactiveWeight += w;
                uniform = uniform && (!firstValue || SameValue(v, firstValue, c));
                firstValue = firstValue ? firstValue : v;
              }
            }
          }
          const int inBrick = SparseVolume::VoxelInBrick(px, py, pz);
          float* out = brick.get() + static_cast<std::size_t>(inBrick) * c;
          if (weightSum > 0.0)
          {
            for (int ch = 0; ch < c; ++ch)
            {
              out[ch] = static_cast<float>(sum[ch] / weightSum);
            }
            mask[inBrick >> 6] |= std::uint64_t(1) << (inBrick & 63);
            ++activeCount;
          }
          else
          {
            for (int ch = 0; ch < c; ++ch)
            {
              out[ch] = uniform ? firstValue[ch] : static_cast<float>(inactiveSum[ch] / inactiveWeight);
            }
          }
        }
      }
    }
  }

  // 3. Store: with a mask unless every voxel is active; an inactive brick of one value is shared.
  if (activeCount == 0)
  {
    const float* first = brick.get(); // brick-local voxel (0,0,0), always in the domain
    bool uniform = true;
    for (int z = 0; z < p1.z - p0.z && uniform; ++z)
      for (int y = 0; y < p1.y - p0.y && uniform; ++y)
        for (int x = 0; x < p1.x - p0.x && uniform; ++x)
          uniform = SameValue(brick.get() + static_cast<std::size_t>(SparseVolume::VoxelInBrick(x, y, z)) * c, first, c);
    if (uniform)
    {
      this->StoreConstantBrick(level, slot, first);
      return;
    }
  }
  std::size_t bytes = sizeof(float) * BrickVoxels * c;
  if (activeCount != parentVoxels)
  {
    level.Masks[slot].reset(new std::uint64_t[BrickVoxels / 64]);
    std::memcpy(level.Masks[slot].get(), mask, sizeof(mask));
    bytes += sizeof(mask);
  }
  if (activeCount > 0)
  {
    level.ActiveBricks.fetch_add(1, std::memory_order_relaxed);
  }
  level.Bytes.fetch_add(bytes, std::memory_order_relaxed);
  level.State[slot] = activeCount == parentVoxels ? ChildFull : ChildMasked;
  level.Storage[slot] = std::move(brick);
  level.Table[slot].store(level.Storage[slot].get(), std::memory_order_release);
}

void VolumePyramid::BuildLevel(int k, int threads) const
{
  k = std::min(k, this->NumberOfLevels() - 1);
  for (int l = 1; l <= k; ++l)
  {
    // Level l-1 is complete before level l starts, so no brick waits for another.
    const Level& level = *this->Levels[l];
    const std::size_t total = level.BrickTotal;
    // Small levels stay on this thread: a thread's start and the join cost more than their bricks.
    constexpr std::size_t minimumBricksPerThread = 64;
    const std::size_t workers = std::max<std::size_t>(
      1, std::min<std::size_t>(std::max(1, threads), total / minimumBricksPerThread));
    std::atomic<std::size_t> next{ 0 };
    std::exception_ptr failure;
    std::mutex failureLock;
    const auto work = [&] {
      constexpr std::size_t chunk = 16; // slots per grab: neighbours share child bricks in cache
      try
      {
        for (std::size_t s = next.fetch_add(chunk); s < total; s = next.fetch_add(chunk))
        {
          for (std::size_t i = s; i < std::min(s + chunk, total); ++i)
          {
            this->BrickValues(l, level.BrickOf(i));
          }
        }
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failureLock);
        failure = failure ? failure : std::current_exception();
        next.store(total);
      }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < workers; ++t)
    {
      pool.emplace_back(work);
    }
    work();
    for (std::thread& thread : pool)
    {
      thread.join();
    }
    if (failure)
    {
      std::rethrow_exception(failure);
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
      stats.TileBricks = this->Sparse->NumberOfTileBricks();
      stats.VoxelsBuilt = std::min(voxels, stats.ActiveBricks * BrickVoxels);
      stats.Bytes = this->Sparse->MemoryBytes();
    }
    return stats;
  }
  stats.BricksBuilt = level.BricksBuilt.load(std::memory_order_relaxed);
  stats.ActiveBricks = level.ActiveBricks.load(std::memory_order_relaxed);
  stats.TileBricks = level.TileBricks.load(std::memory_order_relaxed);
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
