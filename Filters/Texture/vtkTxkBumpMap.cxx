#include "vtkTxkBumpMap.h"

#include "vtkTxkPieceRequests.h"
#include "vtkTxkSurfaceDetailCache.h"
#include "vtkTxkSurfaceDetailInput.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include "txk/SurfaceDetail.h"

#include <array>
#include <cmath>

vtkStandardNewMacro(vtkTxkBumpMap);

int vtkTxkBumpMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize(); // every early return below leaves an empty output
  if (this->Mode == HEIGHT && !std::isfinite(this->Scale))
  {
    vtkErrorMacro("Scale (" << this->Scale << ") must be finite.");
    return 1;
  }
  const char* const ghostWarning =
    "The input brought no ghost cells: footprints and tangent frames on this piece's "
    "boundary see only this piece's cells. Add a Ghost Cells Generator.";
  vtkTxk::SurfaceDetailInput surface;
  if (!vtkTxk::PrepareSurfaceDetailInput(this, input, image, outputVector->GetInformationObject(0),
        output, this->TextureCache->Pyramids, this->Mode == NORMAL_MAP ? 3 : 1, surface,
        ghostWarning))
  {
    return 1;
  }
  const std::vector<txk::Footprint> footprints = vtkTxk::VertexFootprints(surface);
  std::vector<glm::dvec3> dPdu, dPdv;
  vtkTxk::VertexTangentFrames(surface, dPdu, dPdv);
  const double border[4] = { 0, 0, 0, 0 };
  const txk::SampleOptions options = vtkTxk::MakeSampleOptions(
    this->FilterMethod, this->WrapU, this->WrapV, border, 0, this->LodBias, 16);

  const vtkIdType numPoints = static_cast<vtkIdType>(surface.Points.size());
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(numPoints);
  const txk::MipPyramid& pyramid = *surface.Pyramid;
  const bool heights = this->Mode == HEIGHT;
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      const glm::dvec3& n = surface.Normals[id];
      const glm::dvec3 perturbed = heights
        ? txk::BumpMappedNormal(pyramid, options, surface.UVs[id], footprints[id], n, dPdu[id],
            dPdv[id], this->Scale)
        : txk::SampleNormalMap(pyramid, options, surface.UVs[id], footprints[id], n, dPdu[id], dPdv[id]);
      normals->SetTypedTuple(id,
        std::array<float, 3>{ static_cast<float>(perturbed.x), static_cast<float>(perturbed.y),
          static_cast<float>(perturbed.z) }
          .data());
    }
  });
  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  if (vtkDataArray* old = pd->GetNormals())
  {
    if (old->GetName())
    {
      pd->RemoveArray(old->GetName());
    }
  }
  pd->RemoveArray("Normals");
  pd->SetNormals(normals);
  vtkTxk::RemoveNeighbourGhostLevel(output, outputVector->GetInformationObject(0));
  return 1;
}

void vtkTxkBumpMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == NORMAL_MAP ? "normal map" : "height") << '\n';
}
