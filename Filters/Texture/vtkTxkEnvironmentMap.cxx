#include "vtkTxkEnvironmentMap.h"

#include "vtkTxkOutputArrays.h"
#include "vtkTxkPieceRequests.h"
#include "vtkTxkSurfaceDetailInput.h"
#include "vtkTxkTextureSampling.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include "txk/EnvironmentMap.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

struct vtkTxkEnvironmentMap::Cache
{
  vtkTxk::TexturePyramidCache Pyramids;
};

vtkStandardNewMacro(vtkTxkEnvironmentMap);

vtkTxkEnvironmentMap::vtkTxkEnvironmentMap()
  : TextureCache(new Cache)
{
  this->SetNumberOfInputPorts(2);
  this->SetOutputArrayName("EnvironmentColor");
}

vtkTxkEnvironmentMap::~vtkTxkEnvironmentMap()
{
  this->SetOutputArrayName(nullptr);
  delete this->TextureCache;
}

int vtkTxkEnvironmentMap::GetNumberOfPyramidBuilds() const
{
  return this->TextureCache->Pyramids.GetNumberOfBuilds();
}

int vtkTxkEnvironmentMap::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // a missing image is then our one clear error
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkTxkEnvironmentMap::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTxk::RequestPieceAndWholeTexture(inputVector, outputVector);
  // The footprints of a piece's boundary points need their whole 1-ring.
  vtkTxk::RequestNeighbourGhostLevel(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  return 1;
}

int vtkTxkEnvironmentMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize(); // every early return below leaves an empty output
  const glm::dvec3 eye(this->CameraPosition[0], this->CameraPosition[1], this->CameraPosition[2]);
  const bool reflection = this->Mode == REFLECTION;
  if (reflection && !(std::isfinite(eye.x) && std::isfinite(eye.y) && std::isfinite(eye.z)))
  {
    vtkErrorMacro("CameraPosition (" << eye.x << ", " << eye.y << ", " << eye.z
                                     << ") must be finite.");
    return 1;
  }
  if (!this->OutputArrayName || !*this->OutputArrayName)
  {
    vtkErrorMacro("OutputArrayName must not be empty.");
    return 1;
  }
  const char* const ghostWarning =
    "The input brought no ghost cells: footprints on this piece's boundary see only this "
    "piece's cells. Add a Ghost Cells Generator.";
  vtkTxk::SurfaceDetailInput surface;
  if (!vtkTxk::PrepareSurfaceDetailInput(this, input, image, outputVector->GetInformationObject(0),
        output, this->TextureCache->Pyramids, 1, surface, ghostWarning, false,
        static_cast<vtkTxk::TextureColorSpace>(this->TextureColorSpace)))
  {
    return 1;
  }

  // The lookup direction and its lat-long uv per point (NaN where it is undefined).
  const vtkIdType numPoints = static_cast<vtkIdType>(surface.Points.size());
  std::vector<glm::dvec3> directions(surface.Points.size());
  std::vector<glm::dvec2> uvs(surface.Points.size());
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      const glm::dvec3& n = surface.Normals[id];
      // Reflect takes any length of view ray: its direction is all the lookup uses.
      directions[id] = reflection ? txk::Reflect(surface.Points[id] - eye, n) : n;
      const std::optional<glm::dvec2> uv = txk::LatLongUV(directions[id]);
      uvs[id] = uv ? *uv : glm::dvec2(std::numeric_limits<double>::quiet_NaN());
    }
  });

  const vtkTxk::VertexRings rings = vtkTxk::MakeVertexRings(surface);
  const double border[4] = { 0, 0, 0, 0 };
  // The wrap modes given here are replaced by the lat-long ones (u repeats, v clamps).
  const txk::SampleOptions options =
    vtkTxk::MakeSampleOptions(this->FilterMethod, 1, 0, border, 0, this->LodBias, 16);
  const txk::MipPyramid& pyramid = *surface.Pyramid;
  const int channels = pyramid.Level(0).Channels();
  vtkNew<vtkFloatArray> colors;
  colors->SetName(this->OutputArrayName);
  colors->SetNumberOfComponents(channels);
  colors->SetNumberOfTuples(numPoints);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    std::vector<glm::dvec2> ring;
    float texel[4];
    for (vtkIdType id = begin; id < end; ++id)
    {
      ring.clear();
      for (vtkIdType k = rings.Offsets[id]; k < rings.Offsets[id + 1]; ++k)
      {
        ring.push_back(uvs[rings.Neighbours[k]]);
      }
      const txk::Footprint footprint = txk::LatLongFootprint(uvs[id], ring.data(), ring.size());
      txk::SampleEnvironment(pyramid, options, directions[id], footprint, texel);
      colors->SetTypedTuple(id, texel);
    }
  });
  output->ShallowCopy(input);
  vtkTxk::ReplaceArray(output->GetPointData(), colors);
  vtkTxk::RemoveNeighbourGhostLevel(output, outputVector->GetInformationObject(0));
  return 1;
}

void vtkTxkEnvironmentMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == NORMAL ? "normal" : "reflection") << '\n';
  os << indent << "CameraPosition: (" << this->CameraPosition[0] << ", " << this->CameraPosition[1]
     << ", " << this->CameraPosition[2] << ")\n";
  os << indent << "FilterMethod: " << vtkTxk::FilterMethodName(this->FilterMethod) << '\n';
  os << indent << "LodBias: " << this->LodBias << '\n';
  os << indent << "TextureColorSpace: " << this->TextureColorSpace << '\n';
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << '\n';
}
