#include "vtkTxkSurfaceDetailInput.h"

#include "vtkTxkArrayChecks.h"
#include "vtkTxkPieceRequests.h"
#include "vtkTxkRankReduction.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include "txk/SurfaceDetail.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <sstream>

namespace vtkTxk
{
namespace
{

std::string NonFiniteMessage(const char* what, vtkIdType tuple)
{
  std::ostringstream message;
  message << "The " << what << " are not all finite (tuple " << tuple << " has a NaN or infinite value)";
  return message.str();
}

void AppendTriangles(vtkCellArray* cells, bool strips, std::vector<std::array<vtkIdType, 3>>& out)
{
  if (!cells)
  {
    return;
  }
  auto iter = vtk::TakeSmartPointer(cells->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    iter->GetCurrentCell(count, ids);
    for (vtkIdType k = 0; k + 2 < count; ++k)
    {
      if (strips)
      {
        // Every other triangle of a strip is wound the other way round.
        if (k % 2 == 0)
        {
          out.push_back({ ids[k], ids[k + 1], ids[k + 2] });
        }
        else
        {
          out.push_back({ ids[k + 1], ids[k], ids[k + 2] });
        }
      }
      else
      {
        out.push_back({ ids[0], ids[k + 1], ids[k + 2] });
      }
    }
  }
}

} // namespace

bool ReadSurfaceDetailInput(vtkPolyData* input, vtkImageData* image, TexturePyramidCache& cache,
  int minChannels, SurfaceDetailInput& out, std::string* error, bool needsTCoords,
  TextureColorSpace space)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints == 0)
  {
    *error = "The input has no points";
    return false;
  }
  *error = vtkTxk::DescribeIndexMismatch(input);
  if (!error->empty())
  {
    return false;
  }
  vtkDataArray* tcoords = needsTCoords ? input->GetPointData()->GetTCoords() : nullptr;
  if (needsTCoords &&
    (!tcoords || tcoords->GetNumberOfComponents() < 2 || tcoords->GetNumberOfComponents() > 3))
  {
    *error = tcoords ? "The active texture coordinates need 2 or 3 components"
                     : "The input has no active texture coordinates: map them first, e.g. with "
                       "vtkTxkTextureMapToSphere";
    return false;
  }
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  if (!normals || normals->GetNumberOfComponents() != 3)
  {
    *error = normals ? "The active point normals need 3 components"
                     : "The input has no active point normals: compute them first, e.g. with "
                       "vtkPolyDataNormals";
    return false;
  }
  if (!image)
  {
    *error = "No texture: connect a vtkImageData to input port 1 (SetTextureConnection)";
    return false;
  }
  for (const auto& check : { std::make_pair(input->GetPoints()->GetData(), "point coordinates"),
         std::make_pair(normals, "point normals"), std::make_pair(tcoords, "texture coordinates") })
  {
    if (!check.first)
    {
      continue; // no texture coordinates asked for
    }
    const vtkIdType bad = FindFirstNonFiniteTuple(check.first);
    if (bad >= 0)
    {
      *error = NonFiniteMessage(check.second, bad);
      return false;
    }
  }
  std::string textureError;
  out.Pyramid = cache.Get(image, space, &textureError);
  if (!out.Pyramid)
  {
    *error = "Bad texture: " + textureError;
    return false;
  }
  const int channels = out.Pyramid->Level(0).Channels();
  if (channels < minChannels)
  {
    std::ostringstream message;
    message << "The texture has " << channels << " channel" << (channels == 1 ? "" : "s") << "; "
            << minChannels << " are needed (a normal map is RGB)";
    *error = message.str();
    return false;
  }

  out.Points.resize(static_cast<std::size_t>(numPoints));
  out.Normals.resize(out.Points.size());
  out.UVs.resize(tcoords ? out.Points.size() : 0);
  vtkPoints* points = input->GetPoints();
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    double p[3], n[3];
    for (vtkIdType id = begin; id < end; ++id)
    {
      points->GetPoint(id, p);
      normals->GetTuple(id, n);
      out.Points[id] = { p[0], p[1], p[2] };
      out.Normals[id] = { n[0], n[1], n[2] };
      if (tcoords)
      {
        out.UVs[id] = { tcoords->GetComponent(id, 0), tcoords->GetComponent(id, 1) };
      }
    }
  });
  out.Triangles.clear();
  AppendTriangles(input->GetPolys(), false, out.Triangles);
  AppendTriangles(input->GetStrips(), true, out.Triangles);
  return true;
}

bool PrepareSurfaceDetailInput(vtkAlgorithm* filter, vtkPolyData* input, vtkImageData* image,
  vtkInformation* outputRequest, vtkPolyData* output, TexturePyramidCache& cache, int minChannels,
  SurfaceDetailInput& out, const char* ghostWarning, bool needsTCoords, TextureColorSpace space)
{
  if (input->GetNumberOfPoints() == 0 && RankReduction::ForRequest(outputRequest).IsDistributed())
  {
    output->ShallowCopy(input); // an empty piece of a distributed dataset is no error
    return false;
  }
  std::string error;
  if (!ReadSurfaceDetailInput(input, image, cache, minChannels, out, &error, needsTCoords, space))
  {
    vtkErrorWithObjectMacro(filter, << error << ".");
    return false;
  }
  if (MissesNeighbourGhostLevel(input, outputRequest))
  {
    vtkWarningWithObjectMacro(filter, << ghostWarning);
  }
  return true;
}

std::vector<txk::Footprint> VertexFootprints(const SurfaceDetailInput& input)
{
  const std::size_t numPoints = input.Points.size();
  std::vector<glm::dvec2> lo(input.UVs), hi(input.UVs);
  for (const auto& triangle : input.Triangles)
  {
    for (const vtkIdType a : triangle)
    {
      for (const vtkIdType b : triangle)
      {
        lo[a] = glm::min(lo[a], input.UVs[b]);
        hi[a] = glm::max(hi[a], input.UVs[b]);
      }
    }
  }
  std::vector<txk::Footprint> footprints(numPoints);
  vtkSMPTools::For(0, static_cast<vtkIdType>(numPoints), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      footprints[id].dUVdx = { 0.5 * (hi[id].x - lo[id].x), 0.0 };
      footprints[id].dUVdy = { 0.0, 0.5 * (hi[id].y - lo[id].y) };
    }
  });
  return footprints;
}

VertexRings MakeVertexRings(const SurfaceDetailInput& input)
{
  VertexRings rings;
  rings.Offsets.assign(input.Points.size() + 1, 0);
  for (const auto& triangle : input.Triangles)
  {
    for (const vtkIdType a : triangle)
    {
      rings.Offsets[a + 1] += 2;
    }
  }
  for (std::size_t i = 0; i < input.Points.size(); ++i)
  {
    rings.Offsets[i + 1] += rings.Offsets[i];
  }
  rings.Neighbours.resize(static_cast<std::size_t>(rings.Offsets.back()));
  std::vector<vtkIdType> next(rings.Offsets.begin(), rings.Offsets.end() - 1);
  for (const auto& triangle : input.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = triangle[k];
      rings.Neighbours[next[a]++] = triangle[(k + 1) % 3];
      rings.Neighbours[next[a]++] = triangle[(k + 2) % 3];
    }
  }
  return rings;
}

void VertexTangentFrames(
  const SurfaceDetailInput& input, std::vector<glm::dvec3>& dPdu, std::vector<glm::dvec3>& dPdv)
{
  dPdu.assign(input.Points.size(), glm::dvec3(0.0));
  dPdv.assign(input.Points.size(), glm::dvec3(0.0));
  std::vector<double> areas(input.Points.size(), 0.0);
  for (const auto& t : input.Triangles)
  {
    const glm::dvec3 &p0 = input.Points[t[0]], &p1 = input.Points[t[1]], &p2 = input.Points[t[2]];
    const txk::TangentFrame frame =
      txk::TriangleTangentFrame(p0, p1, p2, input.UVs[t[0]], input.UVs[t[1]], input.UVs[t[2]]);
    if (!frame.Valid)
    {
      continue;
    }
    const double area = 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
    for (const vtkIdType id : t)
    {
      dPdu[id] += area * frame.dPdu;
      dPdv[id] += area * frame.dPdv;
      areas[id] += area;
    }
  }
  // The means, not the sums: their length is the surface's stretch per uv unit, which scales the
  // bump slopes.
  vtkSMPTools::For(0, static_cast<vtkIdType>(areas.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      if (areas[id] > 0.0)
      {
        dPdu[id] /= areas[id];
        dPdv[id] /= areas[id];
      }
    }
  });
}
}
