// What vtkTxkBumpMap, vtkTxkDisplacementMap and vtkTxkEnvironmentMap share (private to
// Texkit::FiltersTexture): the input checks, the surface's triangles, the points' 1-rings, and
// per-point footprints and tangent frames from the triangles.
#ifndef vtkTxkSurfaceDetailInput_h
#define vtkTxkSurfaceDetailInput_h

#include "vtkTxkTextureSampling.h"

#include "vtkType.h"

#include "txk/Footprint.h"
#include "txk/MipPyramid.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkImageData;
class vtkInformation;
class vtkPolyData;

namespace vtkTxk
{
/// The checked input of a surface-detail filter, read once into plain arrays so that the threads
/// never touch VTK's storage.
struct SurfaceDetailInput
{
  std::vector<glm::dvec3> Points;
  std::vector<glm::dvec3> Normals;
  std::vector<glm::dvec2> UVs;
  /// Polygons fanned and strips split into triangles, wound as their cells.
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::shared_ptr<const txk::MipPyramid> Pyramid;
};

/// Reads and checks the input: points, the active point normals (3 components), the active
/// TCoords (2 or 3 components, the first two are u, v; only when needsTCoords, else UVs stays
/// empty), all finite, and the image (a 2D texture of finite texels with at least minChannels
/// channels, read in the given colour space: data, never sRGB-decoded, unless told otherwise).
/// Returns false with one sentence in *error for the first thing that is missing or wrong.
bool ReadSurfaceDetailInput(vtkPolyData* input, vtkImageData* image, TexturePyramidCache& cache,
  int minChannels, SurfaceDetailInput& out, std::string* error, bool needsTCoords = true,
  TextureColorSpace space = TextureColorSpace::Data);

/// What every surface-detail filter does first: an empty piece of a distributed run is passed
/// through to `output` (no error); otherwise the input is read and checked (ReadSurfaceDetailInput)
/// into `out`, and bad input gets one error reported for `filter`, with `output` left empty; a
/// request for one piece of several whose input brought no ghost cells (so that footprints at the
/// piece's boundary see only its own cells) gets `ghostWarning`. True when the filter goes on.
bool PrepareSurfaceDetailInput(vtkAlgorithm* filter, vtkPolyData* input, vtkImageData* image,
  vtkInformation* outputRequest, vtkPolyData* output, TexturePyramidCache& cache, int minChannels,
  SurfaceDetailInput& out, const char* ghostWarning, bool needsTCoords = true,
  TextureColorSpace space = TextureColorSpace::Data);

/// The 1-ring of each point: the other points of its triangles (a point shared by two of them is
/// listed twice), those of point i at Neighbours[Offsets[i]] .. Neighbours[Offsets[i + 1] - 1].
struct VertexRings
{
  std::vector<vtkIdType> Offsets;
  std::vector<vtkIdType> Neighbours;
};
VertexRings MakeVertexRings(const SurfaceDetailInput& input);

/// One sample per vertex: the footprint of each point is half the uv extent of its 1-ring (the
/// points of its triangles), i.e. the uv distance to its neighbours on a regular grid; isolated
/// points get a zero footprint (the finest level).
std::vector<txk::Footprint> VertexFootprints(const SurfaceDetailInput& input);

/// dP/du and dP/dv of each point: the world-area-weighted mean of the frames of its triangles
/// that have one (txk::TriangleTangentFrame). Points without such a triangle get (0, 0, 0), which
/// the kernel treats as "no frame": their normal stays as it was.
void VertexTangentFrames(
  const SurfaceDetailInput& input, std::vector<glm::dvec3>& dPdu, std::vector<glm::dvec3>& dPdv);
}

#endif
