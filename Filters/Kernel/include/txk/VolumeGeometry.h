// Where a volume's voxels are in world space, and the exact transforms between world and index.
//
// Voxel (i, j, k) is at world = Origin + Direction · (Spacing ⊙ (i, j, k)), as in vtkImageData
// (index = VTK's structured coordinates relative to the extent's first point). Continuous index
// coordinates x put voxel centres on integers; trilinear interpolation is exact at them.
//
// Precision: WorldToIndex subtracts the origin in double BEFORE applying the inverse matrix, so a
// volume whose origin is 1e7 away from (0,0,0) resolves positions inside it as finely as one at
// the origin (the matrix never sees the large coordinate). The inverse is computed once.
#ifndef txk_VolumeGeometry_h
#define txk_VolumeGeometry_h

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace txk
{

struct VolumeGeometry
{
  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Spacing{ 1.0 };
  glm::dmat3 Direction{ 1.0 }; // columns are the world directions of the i, j, k axes
};

class VolumeTransform
{
public:
  VolumeTransform() = default;
  explicit VolumeTransform(const VolumeGeometry& geometry);

  // False when Direction · diag(Spacing) is singular or not finite (zero spacing, ...): the
  // transforms then return NaN and samplers give the border value.
  bool Valid() const { return this->IsValid; }

  glm::dvec3 IndexToWorld(const glm::dvec3& index) const
  {
    return this->GeometryValue.Origin + this->IndexToWorldMatrix * index;
  }
  glm::dvec3 WorldToIndex(const glm::dvec3& world) const
  {
    return this->WorldToIndexMatrix * (world - this->GeometryValue.Origin);
  }
  // A world-space displacement (a footprint edge, a gradient step) in index units.
  glm::dvec3 WorldVectorToIndex(const glm::dvec3& vector) const
  {
    return this->WorldToIndexMatrix * vector;
  }

  const VolumeGeometry& Geometry() const { return this->GeometryValue; }
  const glm::dmat3& IndexToWorldLinear() const { return this->IndexToWorldMatrix; }
  const glm::dmat3& WorldToIndexLinear() const { return this->WorldToIndexMatrix; }

private:
  VolumeGeometry GeometryValue;
  glm::dmat3 IndexToWorldMatrix{ 1.0 };
  glm::dmat3 WorldToIndexMatrix{ 1.0 };
  bool IsValid = true;
};

} // namespace txk

#endif
