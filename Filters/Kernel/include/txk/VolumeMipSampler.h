// Volume texture lookups with a footprint: one object per thread over a shared VolumePyramid.
//
//  Nearest, Trilinear  level 0 (VolumeSampler.h); the footprint is ignored
//  MipTrilinear        lod = VolumeLevelOfDetail(d, levels, LodBias) (VolumeFootprint.h);
//                      trilinear on level floor(lod) and, when frac(lod) > 0, on the next coarser
//                      level, lerp by frac(lod). Level indices follow VolumePyramid::LevelIndex;
//                      wrap modes act on each level's own voxels (a repeat tile is the whole
//                      domain on every level).
// Positions are level-0 continuous indices (VolumeTransform::WorldToIndex). Bad input follows
// VolumeSampler.h and VolumeFootprint.h: NaN/inf positions give the border, NaN footprints level 0,
// infinite ones the coarsest level. Never NaN out unless voxels or the border are.
#ifndef txk_VolumeMipSampler_h
#define txk_VolumeMipSampler_h

#include "txk/VolumePyramid.h"
#include "txk/VolumeSampler.h"

#include <glm/vec3.hpp>

#include <vector>

namespace txk
{

class VolumeMipSampler
{
public:
  explicit VolumeMipSampler(const VolumePyramid& pyramid);

  // Writes pyramid.Channels() floats. footprintVoxels = d in level-0 voxels (only MipTrilinear
  // uses it).
  void Sample(const VolumeSampleOptions& options, const glm::dvec3& index, double footprintVoxels,
    float* out);

  // The level-of-detail that Sample would use (for tests and reports).
  double LevelOfDetail(const VolumeSampleOptions& options, double footprintVoxels) const;

private:
  // Level k's continuous index of the level-0 index x (VolumePyramid::LevelIndex, same arithmetic).
  glm::dvec3 LevelIndex(int k, const glm::dvec3& x) const
  {
    return k == 0 ? x : (x + 0.5) * this->Scales[k] - 0.5;
  }

  const VolumePyramid* Pyramid;
  std::vector<VolumePyramid::Accessor> Accessors; // per level (building nothing until used)
  std::vector<glm::dvec3> Scales;                 // n_k / n_0 per level
};

} // namespace txk

#endif
