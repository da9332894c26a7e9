#include "vtkTxkDisplacementMap.h"

#include "vtkTxkArrayChecks.h"
#include "vtkTxkPieceRequests.h"
#include "vtkTxkSurfaceDetailCache.h"
#include "vtkTxkSurfaceDetailInput.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include "txk/SurfaceDetail.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkTxkDisplacementMap);

int vtkTxkDisplacementMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize(); // every early return below leaves an empty output
  if (!std::isfinite(this->Scale) || !std::isfinite(this->MidLevel))
  {
    vtkErrorMacro("Scale (" << this->Scale << ") and MidLevel (" << this->MidLevel
                            << ") must be finite.");
    return 1;
  }
  const char* const ghostWarning =
    "The input brought no ghost cells: footprints and tangent frames on this piece's "
    "boundary see only this piece's cells. Add a Ghost Cells Generator.";
  vtkTxk::SurfaceDetailInput surface;
  if (!vtkTxk::PrepareSurfaceDetailInput(this, input, image, outputVector->GetInformationObject(0),
        output, this->TextureCache->Pyramids, 1, surface, ghostWarning))
  {
    return 1;
  }
  const std::vector<txk::Footprint> footprints = vtkTxk::VertexFootprints(surface);
  const double border[4] = { 0, 0, 0, 0 };
  const txk::SampleOptions options = vtkTxk::MakeSampleOptions(
    this->FilterMethod, this->WrapU, this->WrapV, border, 0, this->LodBias, 16);

  const vtkIdType numPoints = static_cast<vtkIdType>(surface.Points.size());
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkFloatArray> offsets;
  offsets->SetName("Displacement");
  offsets->SetNumberOfTuples(numPoints);
  const txk::MipPyramid& pyramid = *surface.Pyramid;
  // A double beyond the float range is stored as an infinite float (its cast alone would be
  // undefined), which the check below then finds.
  const bool floatPoints = points->GetDataType() == VTK_FLOAT;
  auto stored = [](double value, bool asFloat) {
    constexpr double largest = std::numeric_limits<float>::max();
    return asFloat && std::abs(value) > largest ? std::copysign(HUGE_VAL, value) : value;
  };
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      const double h = txk::SampleHeight(pyramid, options, surface.UVs[id], footprints[id]);
      const glm::dvec3 moved = txk::Displace(
        surface.Points[id], surface.Normals[id], h, this->Scale, this->MidLevel);
      points->SetPoint(
        id, stored(moved.x, floatPoints), stored(moved.y, floatPoints), stored(moved.z, floatPoints));
      // A zero normal moves nothing: report what really happened. An offset beyond the doubles
      // (Displace then leaves the point) stays infinite, for the check below.
      const double offset = this->Scale * (h - this->MidLevel);
      offsets->SetValue(id, moved == surface.Points[id] && std::isfinite(offset)
          ? 0.0f
          : static_cast<float>(stored(offset, true)));
    }
  });
  // The points and the heights are finite, so a value that is not finite overflowed its storage (float
  // points pass 3.4e38 at a Scale of 1e39): one error and an empty output, not inf handed on.
  const vtkIdType badPoint = vtkTxk::FindFirstNonFiniteTuple(points->GetData());
  const vtkIdType badOffset = vtkTxk::FindFirstNonFiniteTuple(offsets);
  if (badPoint >= 0 || badOffset >= 0)
  {
    if (badPoint >= 0)
    {
      vtkErrorMacro("The displaced point " << badPoint << " overflows its "
                                           << (floatPoints ? "float" : "double")
                                           << " storage: no output (use a smaller Scale"
                                           << (floatPoints ? ", or double points)." : ")."));
    }
    else
    {
      vtkErrorMacro("The Displacement of point " << badOffset << ", Scale·(h − MidLevel), overflows "
                                                 << "its float storage: no output (use a smaller "
                                                 << "Scale).");
    }
    return 1;
  }
  output->ShallowCopy(input);
  output->SetPoints(points);
  output->GetPointData()->AddArray(offsets);
  vtkTxk::RemoveNeighbourGhostLevel(output, outputVector->GetInformationObject(0));
  return 1;
}

void vtkTxkDisplacementMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MidLevel: " << this->MidLevel << '\n';
}
