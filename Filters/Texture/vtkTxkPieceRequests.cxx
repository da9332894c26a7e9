#include "vtkTxkPieceRequests.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

namespace vtkTxk
{

void RequestPieceAndWholeTexture(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* dataInfo = inputVector[0]->GetInformationObject(0);
  if (dataInfo)
  {
    dataInfo->CopyEntry(outInfo, Pipeline::UPDATE_PIECE_NUMBER());
    dataInfo->CopyEntry(outInfo, Pipeline::UPDATE_NUMBER_OF_PIECES());
    dataInfo->CopyEntry(outInfo, Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
    if (dataInfo->Has(Pipeline::WHOLE_EXTENT()))
    {
      dataInfo->CopyEntry(outInfo, Pipeline::UPDATE_EXTENT());
    }
  }
  vtkInformation* textureInfo = inputVector[1]->GetInformationObject(0);
  if (textureInfo)
  {
    textureInfo->Set(Pipeline::UPDATE_PIECE_NUMBER(), 0);
    textureInfo->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    textureInfo->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    if (textureInfo->Has(Pipeline::WHOLE_EXTENT()))
    {
      textureInfo->Set(Pipeline::UPDATE_EXTENT(), textureInfo->Get(Pipeline::WHOLE_EXTENT()), 6);
    }
  }
}

} // namespace vtkTxk
