// How wide a 3D lookup's footprint is in voxels, and the pyramid level it asks for.
//
// The 3D analogue of the lecture's d = max(|ex|, |ey|): a sample's footprint is given by the
// world-space Jacobian J whose three columns are the world displacements of one step of the
// sampling grid (for a probe of a volume: the probe grid's spacing vectors; for a surface: two
// tangent steps and the normal step, or the same step three times). In level-0 voxel units the
// columns are M⁻¹·J_c (M = Direction·diag(Spacing)), and d = max_c |M⁻¹·J_c|.
// An isotropic sample spacing s (world units) is J = s·I.
//
// Bad footprints: a NaN component counts as 0 (no footprint in that direction), so NaN
// footprints sample level 0; an infinite one gives d = +inf, i.e. the coarsest level (the
// volume's average). Nothing here returns NaN.
#ifndef txk_VolumeFootprint_h
#define txk_VolumeFootprint_h

#include "txk/VolumeGeometry.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace txk
{

// 1 + floor(log2(max side)) for sides >= 1: levels down to 1x1x1.
int VolumeMipLevelCount(const glm::ivec3& dims);

// d in level-0 voxels for a world-space Jacobian (columns = footprint edges); >= 0, may be +inf.
double VolumeFootprintWidth(const VolumeTransform& transform, const glm::dmat3& worldJacobian);
// d for an isotropic world-space sample spacing (its absolute value is used).
double VolumeFootprintWidth(const VolumeTransform& transform, double worldSpacing);

// log2(d) + bias, clamped to [0, levelCount - 1]; d = 0 gives 0, d = +inf the coarsest level.
double VolumeLevelOfDetail(double widthVoxels, int levelCount, double bias);

} // namespace txk

#endif
