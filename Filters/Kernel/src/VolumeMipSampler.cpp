#include "txk/VolumeMipSampler.h"

#include "txk/VolumeFootprint.h"

#include <cmath>

namespace txk
{

VolumeMipSampler::VolumeMipSampler(const VolumePyramid& pyramid)
  : Pyramid(&pyramid)
{
  const int levels = pyramid.NumberOfLevels();
  this->Accessors.reserve(levels);
  this->Scales.reserve(levels);
  const glm::dvec3 n0(pyramid.LevelDims(0));
  for (int k = 0; k < levels; ++k)
  {
    this->Accessors.emplace_back(pyramid, k);
    this->Scales.push_back(glm::dvec3(pyramid.LevelDims(k)) / n0);
  }
}

double VolumeMipSampler::LevelOfDetail(
  const VolumeSampleOptions& options, double footprintVoxels) const
{
  return VolumeLevelOfDetail(footprintVoxels, this->Pyramid->NumberOfLevels(), options.LodBias);
}

void VolumeMipSampler::Sample(
  const VolumeSampleOptions& options, const glm::dvec3& index, double footprintVoxels, float* out)
{
  switch (options.Method)
  {
    case VolumeFilter::Nearest:
      SampleNearest(this->Accessors[0], options, index, out);
      return;
    case VolumeFilter::Trilinear:
      SampleTrilinear(this->Accessors[0], options, index, out);
      return;
    case VolumeFilter::MipTrilinear:
      break;
  }
  const int c = this->Pyramid->Channels();
  if (!(std::isfinite(index.x) && std::isfinite(index.y) && std::isfinite(index.z)))
  {
    detail::CopyBorder(options.Border, c, out);
    return;
  }
  const double lod = this->LevelOfDetail(options, footprintVoxels);
  const int fine = static_cast<int>(std::floor(lod));
  const float blend = static_cast<float>(lod - fine);
  SampleTrilinear(this->Accessors[fine], options, this->LevelIndex(fine, index), out);
  if (blend > 0.0f && fine + 1 < this->Pyramid->NumberOfLevels())
  {
    float coarse[4];
    SampleTrilinear(this->Accessors[fine + 1], options, this->LevelIndex(fine + 1, index), coarse);
    for (int ch = 0; ch < c; ++ch)
    {
      out[ch] += blend * (coarse[ch] - out[ch]);
    }
  }
}

} // namespace txk
