#include "txk/SparseVolume.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace txk
{

SparseVolume::SparseVolume(
  const glm::ivec3& dims, int channels, const float* background, const VolumeGeometry& geometry)
  : Size(dims)
  , Grid(BrickCount(dims.x), BrickCount(dims.y), BrickCount(dims.z))
  , C(channels)
  , Placement(geometry)
{
  if (dims.x < 1 || dims.y < 1 || dims.z < 1 || channels < 1 || channels > 4)
  {
    throw std::invalid_argument("a sparse volume needs sides >= 1 and 1..4 channels");
  }
  for (int c = 0; c < channels; ++c)
  {
    this->BackgroundValue[c] = background ? background[c] : 0.0f;
  }
  this->BackgroundBrick.reset(new float[static_cast<std::size_t>(BrickVoxels) * channels]);
  for (int v = 0; v < BrickVoxels; ++v)
  {
    std::memcpy(this->BackgroundBrick.get() + static_cast<std::size_t>(v) * channels,
      this->BackgroundValue, sizeof(float) * channels);
  }
  const std::size_t slots = static_cast<std::size_t>(this->Grid.x) * this->Grid.y * this->Grid.z;
  this->Table.assign(slots, this->BackgroundBrick.get());
  this->States.assign(slots, BrickState::Background);
}

float* SparseVolume::ActivateBrick(const glm::ivec3& b)
{
  if (b.x < 0 || b.y < 0 || b.z < 0 || b.x >= this->Grid.x || b.y >= this->Grid.y ||
    b.z >= this->Grid.z)
  {
    return nullptr;
  }
  const std::size_t slot = this->Slot(b);
  if (this->States[slot] == BrickState::Active)
  {
    return const_cast<float*>(this->Table[slot]); // our own storage
  }
  const std::size_t n = static_cast<std::size_t>(BrickVoxels) * this->C;
  std::unique_ptr<float[]> brick(new float[n]);
  std::memcpy(brick.get(), this->Table[slot], n * sizeof(float)); // background or tile value
  float* values = brick.get();
  this->Bricks.push_back(std::move(brick));
  this->TileCount -= this->States[slot] == BrickState::Tile ? 1 : 0;
  this->Table[slot] = values;
  this->States[slot] = BrickState::Active;
  return values;
}

bool SparseVolume::SetTile(const glm::ivec3& b, const float* value)
{
  if (b.x < 0 || b.y < 0 || b.z < 0 || b.x >= this->Grid.x || b.y >= this->Grid.y ||
    b.z >= this->Grid.z || !value)
  {
    return false;
  }
  const std::size_t slot = this->Slot(b);
  if (this->States[slot] == BrickState::Active)
  {
    return false;
  }
  for (int ch = 0; ch < this->C; ++ch)
  {
    if (std::isnan(value[ch]))
    {
      return false;
    }
  }
  const std::size_t bytes = sizeof(float) * this->C;
  this->TileCount -= this->States[slot] == BrickState::Tile ? 1 : 0;
  if (std::memcmp(value, this->BackgroundValue, bytes) == 0)
  {
    this->Table[slot] = this->BackgroundBrick.get();
    this->States[slot] = BrickState::Background;
    return true;
  }
  const float* constant = nullptr;
  for (const auto& tile : this->TileBricks)
  {
    if (std::memcmp(tile.get(), value, bytes) == 0)
    {
      constant = tile.get();
      break;
    }
  }
  if (!constant)
  {
    std::unique_ptr<float[]> tile(new float[static_cast<std::size_t>(BrickVoxels) * this->C]);
    for (int v = 0; v < BrickVoxels; ++v)
    {
      std::memcpy(tile.get() + static_cast<std::size_t>(v) * this->C, value, bytes);
    }
    constant = tile.get();
    this->TileBricks.push_back(std::move(tile));
  }
  this->Table[slot] = constant;
  this->States[slot] = BrickState::Tile;
  ++this->TileCount;
  return true;
}

SparseVolume SparseVolume::FromDense(
  const DenseVolume& dense, const float* background, float tolerance)
{
  SparseVolume sparse(dense.Dims(), dense.Channels(), background, dense.Geometry());
  const int c = dense.Channels();
  const glm::ivec3 dims = dense.Dims();
  const glm::ivec3 grid = sparse.Grid;
  for (int bz = 0; bz < grid.z; ++bz)
  {
    for (int by = 0; by < grid.y; ++by)
    {
      for (int bx = 0; bx < grid.x; ++bx)
      {
        const glm::ivec3 lo(bx * BrickSide, by * BrickSide, bz * BrickSide);
        const glm::ivec3 hi = glm::min(lo + BrickSide, dims);
        bool differs = false;
        for (int k = lo.z; k < hi.z && !differs; ++k)
        {
          for (int j = lo.y; j < hi.y && !differs; ++j)
          {
            for (int i = lo.x; i < hi.x && !differs; ++i)
            {
              const float* v = dense.Voxel(i, j, k);
              for (int ch = 0; ch < c; ++ch)
              {
                // !(a <= tol) also catches NaN
                if (!(std::fabs(v[ch] - sparse.BackgroundValue[ch]) <= tolerance))
                {
                  differs = true;
                }
              }
            }
          }
        }
        if (!differs)
        {
          continue;
        }
        float* brick = sparse.ActivateBrick({ bx, by, bz });
        for (int k = lo.z; k < hi.z; ++k)
        {
          for (int j = lo.y; j < hi.y; ++j)
          {
            for (int i = lo.x; i < hi.x; ++i)
            {
              std::memcpy(brick + VoxelInBrick(i, j, k) * c, dense.Voxel(i, j, k),
                sizeof(float) * c);
            }
          }
        }
      }
    }
  }
  return sparse;
}

DenseVolume SparseVolume::ToDense() const
{
  DenseVolume dense(this->Size, this->C, this->Placement);
  for (int k = 0; k < this->Size.z; ++k)
  {
    for (int j = 0; j < this->Size.y; ++j)
    {
      for (int i = 0; i < this->Size.x; ++i)
      {
        std::memcpy(dense.MutableVoxel(i, j, k), this->Voxel(i, j, k), sizeof(float) * this->C);
      }
    }
  }
  return dense;
}

std::size_t SparseVolume::MemoryBytes() const
{
  const std::size_t brick = static_cast<std::size_t>(BrickVoxels) * this->C * sizeof(float);
  return (this->Bricks.size() + 1 + this->TileBricks.size()) * brick +
    this->Table.size() * (sizeof(const float*) + sizeof(BrickState));
}

} // namespace txk
