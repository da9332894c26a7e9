#include "vtkTxkTextureMapToCylinder.h"

#include "vtkTxkAutomaticFrame.h"
#include "vtkTxkAxisMapping.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"

#include "txk/CylinderMapping.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkTxkTextureMapToCylinder);


vtkTxkTextureMapToCylinder::vtkTxkTextureMapToCylinder()
  : Base{ 0.0, 0.0, 0.0 }
  , Axis{ 0.0, 0.0, 1.0 }
  , ReferenceDirection{ 1.0, 0.0, 0.0 }
{
}

vtkTxkTextureMapToCylinder::~vtkTxkTextureMapToCylinder()
{
}

int vtkTxkTextureMapToCylinder::MapTextureCoordinates(vtkDataSet* input, vtkDataSet* output)
{
  txk::CylinderFrame frame{ vtkTxk::ToVec3(this->Base), vtkTxk::ToVec3(this->Axis), vtkTxk::ToVec3(this->ReferenceDirection) };
  txk::CylinderCover cover{ this->A, vtkTxk::PeriodicDegreesToRadians(this->Theta0), this->B,
    this->Z0, this->Height };
  if (this->AutomaticFrame)
  {
    const vtkTxk::AutomaticFrame fit = vtkTxk::ComputeAutomaticFrame(input,
      vtkTxk::CenterRule::AreaWeightedCentroid,
      vtkTxk::FrameScope::ForRequest(this->InputInformation, this->OutputInformation));
    if (!fit.Valid)
    {
      vtkErrorMacro("No automatic cylinder frame fits the input (its points are coincident or "
                    "colinear): set AutomaticFrame off and give Base, Axis and ReferenceDirection.");
      return 1;
    }
    // A cylinder is symmetric about its axis, so its axis is the principal axis whose variance
    // stands apart from the other two: the largest for a tall shape, the smallest for a flat one.
    // (Variances rather than extents: a polygonal ring's extent depends on the direction.)
    std::array<int, 3> order{ 0, 1, 2 };
    std::sort(order.begin(), order.end(),
      [&fit](int a, int b) { return fit.Variance[a] > fit.Variance[b]; });
    const double l0 = fit.Variance[order[0]], l1 = fit.Variance[order[1]], l2 = fit.Variance[order[2]];
    const int axisIndex = (l0 - l1 >= l1 - l2) ? order[0] : order[2];
    const int referenceIndex = axisIndex == order[0] ? order[1] : order[0];
    const glm::dvec3 center = vtkTxk::ToVec3(fit.Center);
    const glm::dvec3 axis = glm::normalize(vtkTxk::ToVec3(fit.Axes[axisIndex]));
    const double low = fit.AxisRange[axisIndex][0], high = fit.AxisRange[axisIndex][1];
    const double largestExtent = std::max({ fit.Extent[0], fit.Extent[1], fit.Extent[2] });
    frame.Base = center + low * axis;
    frame.Axis = axis;
    frame.Reference = vtkTxk::ToVec3(fit.Axes[referenceIndex]);
    double height = high - low;
    if (!(height > 1e-12 * largestExtent))
    {
      // Flat input (an annulus): v is constant anyway; keep the cover valid.
      height = largestExtent > 0.0 ? largestExtent : 1.0;
    }
    cover.Height = height;
  }

  txk::FrameError frameError = txk::FrameError::None;
  auto mapping = txk::CylinderMapping::Create(frame, cover, &frameError);
  if (!mapping)
  {
    std::ostringstream what;
    what << "Base " << frame.Base.x << ' ' << frame.Base.y << ' ' << frame.Base.z << ", Axis "
         << frame.Axis.x << ' ' << frame.Axis.y << ' ' << frame.Axis.z << ", ReferenceDirection "
         << frame.Reference.x << ' ' << frame.Reference.y << ' ' << frame.Reference.z << ", A "
         << cover.A << ", B " << cover.B << ", Height " << cover.Height;
    vtkErrorMacro("Invalid cylinder: " << txk::Describe(frameError) << " (" << what.str() << ").");
    return 1;
  }

  vtkTxk::AxisMappingRequest request;
  request.DoublePrecision = this->OutputPrecision == DOUBLE_PRECISION;
  request.Jacobian = this->ComputeJacobian;
  request.ObjectCoordinates = this->ComputeObjectCoordinates;
  const txk::CylinderMapping& m = *mapping;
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

std::vector<std::string> vtkTxkTextureMapToCylinder::GetComputedPointArrayNames() const
{
  return vtkTxk::ComputedArrayNames(
    this->GetTCoordsArrayNameOrDefault(), this->ComputeJacobian, this->ComputeObjectCoordinates);
}

void vtkTxkTextureMapToCylinder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Base: " << this->Base[0] << ' ' << this->Base[1] << ' ' << this->Base[2] << '\n';
  os << indent << "Axis: " << this->Axis[0] << ' ' << this->Axis[1] << ' ' << this->Axis[2] << '\n';
  os << indent << "ReferenceDirection: " << this->ReferenceDirection[0] << ' '
     << this->ReferenceDirection[1] << ' ' << this->ReferenceDirection[2] << '\n';
  os << indent << "Height: " << this->Height << '\n';
  os << indent << "A: " << this->A << '\n';
  os << indent << "Theta0 (degrees): " << this->Theta0 << '\n';
  os << indent << "B: " << this->B << '\n';
  os << indent << "Z0: " << this->Z0 << '\n';
  os << indent << "AutomaticFrame: " << this->AutomaticFrame << '\n';
  os << indent << "ComputeJacobian: " << this->ComputeJacobian << '\n';
  os << indent << "ComputeObjectCoordinates: " << this->ComputeObjectCoordinates << '\n';
}
