#include "txk/DenseVolume.h"

#include <stdexcept>
#include <string>

namespace txk
{

namespace
{
void CheckShape(const glm::ivec3& dims, int channels)
{
  if (dims.x < 1 || dims.y < 1 || dims.z < 1 || channels < 1 || channels > 4)
  {
    throw std::invalid_argument("a volume needs sides >= 1 and 1..4 channels, not " +
      std::to_string(dims.x) + " x " + std::to_string(dims.y) + " x " + std::to_string(dims.z) +
      " with " + std::to_string(channels));
  }
}
} // namespace

DenseVolume::DenseVolume(const glm::ivec3& dims, int channels, const VolumeGeometry& geometry)
  : Size(dims)
  , C(channels)
  , Placement(geometry)
{
  CheckShape(dims, channels);
  this->Owned.assign(this->NumberOfValues(), 0.0f);
  this->Values = this->Owned.data();
}

DenseVolume DenseVolume::View(const float* values, const glm::ivec3& dims, int channels,
  const VolumeGeometry& geometry, std::shared_ptr<const void> keepAlive)
{
  CheckShape(dims, channels);
  DenseVolume volume;
  volume.Size = dims;
  volume.C = channels;
  volume.Placement = geometry;
  volume.Values = values;
  volume.KeepAlive = std::move(keepAlive);
  return volume;
}

} // namespace txk
