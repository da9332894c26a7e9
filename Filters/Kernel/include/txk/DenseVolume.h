// A dense 3D volume: Dims.x · Dims.y · Dims.z voxels of 1..4 float channels, x fastest, then y,
// then z (the point layout of vtkImageData), with its world placement.
//
// The values are either owned (converted once from any scalar type) or a view of float data owned
// elsewhere (a vtkFloatArray, an mmap'ed file), kept alive by a shared_ptr, so float volumes are
// not copied.
#ifndef txk_DenseVolume_h
#define txk_DenseVolume_h

#include "txk/VolumeGeometry.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace txk
{

class DenseVolume
{
public:
  // A zero-filled volume. Throws std::invalid_argument unless every side is >= 1 and channels is
  // 1..4 (callers refuse empty volumes before getting here).
  DenseVolume(const glm::ivec3& dims, int channels, const VolumeGeometry& geometry = {});
  // Moves keep Data() valid (a vector's buffer moves with it); copies would not, so there are none.
  DenseVolume(const DenseVolume&) = delete;
  DenseVolume& operator=(const DenseVolume&) = delete;
  DenseVolume(DenseVolume&&) = default;
  DenseVolume& operator=(DenseVolume&&) = default;

  // Values of any arithmetic type, converted to float once (no scaling: raw data values).
  template <typename T>
  static DenseVolume FromTyped(
    const T* values, const glm::ivec3& dims, int channels, const VolumeGeometry& geometry = {})
  {
    DenseVolume volume(dims, channels, geometry);
    const std::size_t n = volume.NumberOfValues();
    for (std::size_t i = 0; i < n; ++i)
    {
      volume.Owned[i] = static_cast<float>(values[i]);
    }
    return volume;
  }

  // A view of float values owned by keepAlive's object (no copy). keepAlive may be empty when the
  // caller guarantees that values outlive the volume.
  static DenseVolume View(const float* values, const glm::ivec3& dims, int channels,
    const VolumeGeometry& geometry, std::shared_ptr<const void> keepAlive);

  const glm::ivec3& Dims() const { return this->Size; }
  int Channels() const { return this->C; }
  const VolumeGeometry& Geometry() const { return this->Placement; }
  void SetGeometry(const VolumeGeometry& geometry) { this->Placement = geometry; }

  std::size_t NumberOfVoxels() const
  {
    return static_cast<std::size_t>(this->Size.x) * this->Size.y * this->Size.z;
  }
  std::size_t NumberOfValues() const { return this->NumberOfVoxels() * this->C; }

  // The Channels() floats of voxel (i, j, k); no bounds checks.
  const float* Voxel(int i, int j, int k) const
  {
    return this->Values + this->Offset(i, j, k);
  }
  // Writable only for owned volumes (nullptr for views).
  float* MutableVoxel(int i, int j, int k)
  {
    return this->Owned.empty() ? nullptr : this->Owned.data() + this->Offset(i, j, k);
  }
  const float* Data() const { return this->Values; }
  bool IsView() const { return this->Owned.empty(); }

  // Bytes this object owns (0 for a view).
  std::size_t MemoryBytes() const { return this->Owned.size() * sizeof(float); }

  // The sampler's view of the volume (see VolumeSampler.h); cheap to copy, thread-safe.
  class Accessor
  {
  public:
    explicit Accessor(const DenseVolume& volume)
      : Values(volume.Values)
      , Size(volume.Size)
      , C(volume.C)
      , StrideY(static_cast<std::int64_t>(volume.Size.x) * volume.C)
      , StrideZ(static_cast<std::int64_t>(volume.Size.x) * volume.Size.y * volume.C)
    {
    }
    const glm::ivec3& Dims() const { return this->Size; }
    int Channels() const { return this->C; }
    const float* Voxel(std::int64_t i, std::int64_t j, std::int64_t k) const
    {
      return this->Values + i * this->C + j * this->StrideY + k * this->StrideZ;
    }
    std::int64_t Stride(int axis) const
    {
      return axis == 0 ? this->C : (axis == 1 ? this->StrideY : this->StrideZ);
    }
    // Contiguous storage: every block inside the grid (VolumeSampler.h).
    const float* Block(std::int64_t i, std::int64_t j, std::int64_t k, std::int64_t stride[3]) const
    {
      stride[0] = this->C;
      stride[1] = this->StrideY;
      stride[2] = this->StrideZ;
      return this->Voxel(i, j, k);
    }

  private:
    const float* Values;
    glm::ivec3 Size;
    int C;
    std::int64_t StrideY;
    std::int64_t StrideZ;
  };

private:
  DenseVolume() = default;
  std::size_t Offset(int i, int j, int k) const
  {
    return ((static_cast<std::size_t>(k) * this->Size.y + j) * this->Size.x + i) * this->C;
  }

  glm::ivec3 Size{ 0 };
  int C = 0;
  VolumeGeometry Placement;
  std::vector<float> Owned;
  const float* Values = nullptr;
  std::shared_ptr<const void> KeepAlive;
};

} // namespace txk

#endif
