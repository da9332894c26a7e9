#include "vtkTxkTextureMapToSphere.h"

#include "vtkTxkAutomaticFrame.h"
#include "vtkTxkAxisMapping.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"

#include "txk/SphereMapping.h"

#include <sstream>

vtkStandardNewMacro(vtkTxkTextureMapToSphere);


vtkTxkTextureMapToSphere::vtkTxkTextureMapToSphere()
  : Center{ 0.0, 0.0, 0.0 }
  , PolarAxis{ 0.0, 0.0, 1.0 }
  , ReferenceDirection{ 1.0, 0.0, 0.0 }
{
}

vtkTxkTextureMapToSphere::~vtkTxkTextureMapToSphere()
{
}

int vtkTxkTextureMapToSphere::MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output)
{
  txk::SphereFrame frame{ vtkTxk::ToVec3(this->Center), vtkTxk::ToVec3(this->PolarAxis), vtkTxk::ToVec3(this->ReferenceDirection) };
  const txk::SphereCover cover{ this->A, vtkTxk::PeriodicDegreesToRadians(this->Theta0), this->B,
    this->Phi0 * vtkTxk::DegreesToRadians };
  if (this->AutomaticCenter != OFF)
  {
    const vtkTxk::AutomaticFrame fit = vtkTxk::ComputeAutomaticFrame(input,
      this->AutomaticCenter == BOUNDING_BOX ? vtkTxk::CenterRule::BoundingBox
                                            : vtkTxk::CenterRule::AreaWeightedCentroid,
      vtkTxk::FrameScope::ForRequest(this->InputInformation, this->OutputInformation));
    // Only the centre is used, and a centre exists for any non-empty input.
    frame.Center = this->AutomaticCenter == BOUNDING_BOX ? vtkTxk::ToVec3(fit.BoundsCenter) : vtkTxk::ToVec3(fit.Center);
  }

  txk::FrameError frameError = txk::FrameError::None;
  auto mapping = txk::SphereMapping::Create(frame, cover, &frameError);
  if (!mapping)
  {
    std::ostringstream what;
    what << "Center " << frame.Center.x << ' ' << frame.Center.y << ' ' << frame.Center.z
         << ", PolarAxis " << frame.PolarAxis.x << ' ' << frame.PolarAxis.y << ' '
         << frame.PolarAxis.z << ", ReferenceDirection " << frame.Reference.x << ' '
         << frame.Reference.y << ' ' << frame.Reference.z << ", A " << cover.A << ", B " << cover.B;
    vtkErrorMacro("Invalid sphere: " << txk::Describe(frameError) << " (" << what.str() << ").");
    return 1;
  }

  vtkTxk::AxisMappingRequest request;
  request.DoublePrecision = this->OutputPrecision == DOUBLE_PRECISION;
  request.Jacobian = this->ComputeJacobian;
  request.ObjectCoordinates = this->ComputeObjectCoordinates;
  const txk::SphereMapping& m = *mapping;
  // One Evaluate per point: uv, gradients, local coordinates and the pole flag together.
  std::string warning;
  const auto arrays = vtkTxk::MapAboutAxis(input, m, request,
    vtkTxk::RankReduction::ForRequest(this->OutputInformation), &warning);
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }

  std::string error;
  if (!vtkTxk::AttachAndSplit(input, output, arrays, this->GetTCoordsArrayNameOrDefault(), m.UPeriod(),
        this->SeamMode == SPLIT_SEAM, this->PoleMode == SPLIT_POLES, &error))
  {
    output->Initialize();
    vtkErrorMacro("Splitting the texture seam failed: " << error);
    return 1;
  }
  return 1;
}

std::vector<std::string> vtkTxkTextureMapToSphere::GetComputedPointArrayNames() const
{
  return vtkTxk::ComputedArrayNames(
    this->GetTCoordsArrayNameOrDefault(), this->ComputeJacobian, this->ComputeObjectCoordinates);
}

void vtkTxkTextureMapToSphere::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const centerModes[] = { "OFF", "BOUNDING_BOX", "AREA_WEIGHTED_CENTROID" };
  os << indent << "Center: " << this->Center[0] << ' ' << this->Center[1] << ' ' << this->Center[2]
     << '\n';
  os << indent << "PolarAxis: " << this->PolarAxis[0] << ' ' << this->PolarAxis[1] << ' '
     << this->PolarAxis[2] << '\n';
  os << indent << "ReferenceDirection: " << this->ReferenceDirection[0] << ' '
     << this->ReferenceDirection[1] << ' ' << this->ReferenceDirection[2] << '\n';
  os << indent << "A: " << this->A << '\n';
  os << indent << "Theta0 (degrees): " << this->Theta0 << '\n';
  os << indent << "B: " << this->B << '\n';
  os << indent << "Phi0 (degrees): " << this->Phi0 << '\n';
  os << indent << "AutomaticCenter: " << centerModes[this->AutomaticCenter] << '\n';
  os << indent << "ComputeJacobian: " << this->ComputeJacobian << '\n';
  os << indent << "ComputeObjectCoordinates: " << this->ComputeObjectCoordinates << '\n';
}
