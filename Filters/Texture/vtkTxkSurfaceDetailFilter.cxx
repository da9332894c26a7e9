#include "vtkTxkSurfaceDetailFilter.h"

#include "vtkTxkPieceRequests.h"
#include "vtkTxkTextureSampling.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include "vtkTxkSurfaceDetailCache.h"

vtkTxkSurfaceDetailFilter::vtkTxkSurfaceDetailFilter()
  : TextureCache(new Cache)
{
  this->SetNumberOfInputPorts(2);
}

vtkTxkSurfaceDetailFilter::~vtkTxkSurfaceDetailFilter()
{
  delete this->TextureCache;
}

int vtkTxkSurfaceDetailFilter::GetNumberOfPyramidBuilds() const
{
  return this->TextureCache->Pyramids.GetNumberOfBuilds();
}

int vtkTxkSurfaceDetailFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // so that a missing texture is our one clear error
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkTxkSurfaceDetailFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTxk::RequestPieceAndWholeTexture(inputVector, outputVector);
  // The footprints and tangent frames of a piece's boundary points need their whole 1-ring.
  vtkTxk::RequestNeighbourGhostLevel(
    inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  return 1;
}

void vtkTxkSurfaceDetailFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FilterMethod: " << vtkTxk::FilterMethodName(this->FilterMethod) << '\n';
  os << indent << "WrapU: " << vtkTxk::WrapModeName(this->WrapU) << '\n';
  os << indent << "WrapV: " << vtkTxk::WrapModeName(this->WrapV) << '\n';
  os << indent << "LodBias: " << this->LodBias << '\n';
  os << indent << "Scale: " << this->Scale << '\n';
}
