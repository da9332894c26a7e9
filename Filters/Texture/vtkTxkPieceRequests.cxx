#include "vtkTxkPieceRequests.h"
#include "vtkTxkRankReduction.h"

#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerRequestKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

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

bool IsPieceOfSeveral(vtkInformation* outputInfo)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  return outputInfo && outputInfo->Has(Pipeline::UPDATE_NUMBER_OF_PIECES()) &&
    outputInfo->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()) > 1;
}

namespace
{
int RequestedGhostLevels(vtkInformation* info)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  return info && info->Has(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? info->Get(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
}
}

bool RequestNeighbourGhostLevel(vtkInformation* inputInfo, vtkInformation* outputInfo)
{
  if (!inputInfo || !IsPieceOfSeveral(outputInfo))
  {
    return false;
  }
  inputInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
    RequestedGhostLevels(outputInfo) + 1);
  return true;
}

namespace
{
// A piece's part of the input's whole extent, by vtkExtentTranslator in the input's split mode
// (block by default): every rank computes the same split, so the pieces tile the whole extent.
bool PieceExtent(vtkInformation* inputInfo, vtkInformation* outputInfo, int ghostLevels, int extent[6])
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  if (!inputInfo || !inputInfo->Has(Pipeline::WHOLE_EXTENT()) || !IsPieceOfSeveral(outputInfo))
  {
    return false;
  }
  int whole[6];
  inputInfo->Get(Pipeline::WHOLE_EXTENT(), whole);
  const int splitMode = inputInfo->Has(vtkExtentTranslator::UPDATE_SPLIT_MODE())
    ? inputInfo->Get(vtkExtentTranslator::UPDATE_SPLIT_MODE())
    : vtkExtentTranslator::BLOCK_MODE;
  vtkNew<vtkExtentTranslator> translator;
  translator->PieceToExtentThreadSafe(outputInfo->Get(Pipeline::UPDATE_PIECE_NUMBER()),
    outputInfo->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()), ghostLevels, whole, extent, splitMode, 0);
  return true;
}
}

bool RequestNeighbourGhostExtent(vtkInformation* inputInfo, vtkInformation* outputInfo)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  int extent[6];
  if (!PieceExtent(inputInfo, outputInfo, RequestedGhostLevels(outputInfo) + 1, extent))
  {
    return false;
  }
  return RequestExtentAsWhole(inputInfo, outputInfo, extent);
}

bool RequestExtentAsWhole(vtkInformation* inputInfo, vtkInformation* outputInfo, const int extent[6])
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  if (!IsPieceOfSeveral(outputInfo))
  {
    return false;
  }
  // As one whole request: a structured producer asked for a piece splits the extent again.
  inputInfo->Set(Pipeline::UPDATE_EXTENT(), extent, 6);
  inputInfo->Set(Pipeline::UPDATE_PIECE_NUMBER(), 0);
  inputInfo->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inputInfo->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return true;
}

bool OwnedPieceExtent(vtkInformation* inputInfo, vtkInformation* outputInfo, int extent[6])
{
  return PieceExtent(inputInfo, outputInfo, 0, extent);
}

bool MissesNeighbourGhostLevel(vtkDataSet* input, vtkInformation* outputInfo)
{
  return input && input->GetNumberOfCells() > 0 && !input->GetCellGhostArray() &&
    RankReduction::ForRequest(outputInfo).IsDistributed();
}

void RemoveNeighbourGhostLevel(vtkDataSet* output, vtkInformation* outputInfo)
{
  if (!output || !IsPieceOfSeveral(outputInfo) || RequestedGhostLevels(outputInfo) > 0)
  {
    return;
  }
  vtkUnsignedCharArray* ghosts = output->GetCellGhostArray();
  bool hasGhostCells = false;
  for (vtkIdType id = 0; ghosts && id < ghosts->GetNumberOfTuples() && !hasGhostCells; ++id)
  {
    hasGhostCells = (ghosts->GetValue(id) & vtkDataSetAttributes::DUPLICATECELL) != 0;
  }
  if (!hasGhostCells)
  {
    return; // the input had no ghost cells to give: nothing was added
  }
  vtkNew<vtkFieldData> field; // a copy: removing the ghost cells empties the field data
  field->ShallowCopy(output->GetFieldData());
  if (auto* polyData = vtkPolyData::SafeDownCast(output))
  {
    polyData->RemoveGhostCells(); // also drops the points only ghost cells use
  }
  else if (auto* grid = vtkUnstructuredGrid::SafeDownCast(output))
  {
    grid->RemoveGhostCells();
  }
  else
  {
    return; // structured pieces keep their extent and ghost marks
  }
  output->SetFieldData(field);
  output->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  output->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
}

} // namespace vtkTxk
