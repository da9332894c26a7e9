#include "vtkTxkApplySolidTexture.h"

#include "vtkTxkArrayChecks.h"
#include "vtkTxkOutputArrays.h"
#include "vtkTxkPieceRequests.h"
#include "vtkTxkRankReduction.h"
#include "vtkTxkSolidTexture.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include "txk/TextureImage.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTxkApplySolidTexture);
vtkCxxSetObjectMacro(vtkTxkApplySolidTexture, Texture, vtkTxkSolidTexture);

vtkTxkApplySolidTexture::vtkTxkApplySolidTexture()
{
  this->SetOutputArrayName("SolidTextureColor");
}

vtkTxkApplySolidTexture::~vtkTxkApplySolidTexture()
{
  this->SetTexture(nullptr);
  this->SetObjectCoordinatesArrayName(nullptr);
  this->SetOutputArrayName(nullptr);
}

vtkMTimeType vtkTxkApplySolidTexture::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Texture)
  {
    time = std::max(time, this->Texture->GetMTime());
  }
  return time;
}

namespace
{
// Calls edge(a, b) for every edge of a cell (point ids in the dataset).
template <typename EdgeFunction>
void ForEachEdge(vtkDataSet* input, vtkIdType cellId, vtkGenericCell* cell, vtkIdList* ids, EdgeFunction&& edge)
{
  const int type = input->GetCellType(cellId);
  if (type == VTK_EMPTY_CELL || type == VTK_VERTEX || type == VTK_POLY_VERTEX)
  {
    return;
  }
  input->GetCellPoints(cellId, ids);
  const vtkIdType n = ids->GetNumberOfIds();
  if (type == VTK_LINE || type == VTK_POLY_LINE)
  {
    for (vtkIdType k = 0; k + 1 < n; ++k)
    {
      edge(ids->GetId(k), ids->GetId(k + 1));
    }
    return;
  }
  if (type == VTK_TRIANGLE_STRIP)
  {
    for (vtkIdType k = 0; k + 1 < n; ++k)
    {
      edge(ids->GetId(k), ids->GetId(k + 1));
      if (k + 2 < n)
      {
        edge(ids->GetId(k), ids->GetId(k + 2));
      }
    }
    return;
  }
  if (type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      edge(ids->GetId(k), ids->GetId((k + 1) % n));
    }
    return;
  }
  input->GetCell(cellId, cell);
  for (int e = 0; e < cell->GetNumberOfEdges(); ++e)
  {
    vtkIdList* edgeIds = cell->GetEdge(e)->GetPointIds();
    if (edgeIds->GetNumberOfIds() >= 2)
    {
      edge(edgeIds->GetId(0), edgeIds->GetId(edgeIds->GetNumberOfIds() - 1));
    }
  }
}

double Distance(const double* a, const double* b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
} // namespace

int vtkTxkApplySolidTexture::RequestDataObject(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTxk::GiveWrongInputAnEmptyOutput(inputVector, outputVector)
    ? 1
    : this->Superclass::RequestDataObject(request, inputVector, outputVector);
}

bool vtkTxkApplySolidTexture::ReadsNeighbourCells() const
{
  // A point's footprint is the mean of all its edges; a cell's comes from the cell alone.
  return this->FootprintMode == FOOTPRINT_EDGE_LENGTH && this->OutputAssociation == POINTS;
}

int vtkTxkApplySolidTexture::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->ReadsNeighbourCells())
  {
    // A point on a piece boundary has edges in the next piece: ask for its cells.
    vtkTxk::RequestNeighbourGhostLevel(
      inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  }
  return 1;
}

int vtkTxkApplySolidTexture::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
  {
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints == 0 && this->Texture && vtkTxk::RankReduction::ForRequest(outInfo).IsDistributed())
  {
    output->ShallowCopy(input); // an empty piece of a distributed dataset is no error
    return 1;
  }
  const bool atCells = this->OutputAssociation == CELLS;
  vtkDataArray* objectCoordinates = nullptr;
  std::ostringstream error;
  const std::string mismatch = vtkTxk::DescribeArrayLengthMismatch(input);
  if (!this->Texture)
  {
    error << "No Texture is set.";
  }
  else if (numPoints == 0)
  {
    error << "The input has no points.";
  }
  else if (!mismatch.empty())
  {
    error << mismatch << '.';
  }
  else if (atCells && input->GetNumberOfCells() == 0)
  {
    error << "OutputAssociation is CELLS but the input has no cells.";
  }
  else if (this->FootprintMode == FOOTPRINT_GLOBAL &&
    (!std::isfinite(this->SampleSpacing) || this->SampleSpacing < 0.0))
  {
    error << "SampleSpacing is " << this->SampleSpacing << "; it must be finite and >= 0.";
  }
  else
  {
    const std::string textureError = this->Texture->GetParameterError();
    if (!textureError.empty())
    {
      error << "Invalid texture (" << this->Texture->GetClassName() << "): " << textureError;
    }
  }
  if (error.str().empty() && this->ObjectCoordinatesArrayName && this->ObjectCoordinatesArrayName[0])
  {
    objectCoordinates = input->GetPointData()->GetArray(this->ObjectCoordinatesArrayName);
    if (!objectCoordinates || objectCoordinates->GetNumberOfComponents() != 3)
    {
      error << "The input has no 3-component point array named \"" << this->ObjectCoordinatesArrayName
            << "\"" << (objectCoordinates ? " (it has " + std::to_string(objectCoordinates->GetNumberOfComponents()) + " components)" : "") << '.';
    }
  }
  // The evaluation positions of the points, in double.
  vtkNew<vtkDoubleArray> positions;
  if (error.str().empty())
  {
    positions->SetNumberOfComponents(3);
    positions->SetNumberOfTuples(numPoints);
    if (objectCoordinates)
    {
      positions->DeepCopy(objectCoordinates);
    }
    else
    {
      input->GetPoint(0); // implicit-point datasets build lazily: not inside the threads
      double* out = positions->GetPointer(0);
      vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType id = begin; id < end; ++id)
        {
          input->GetPoint(id, out + 3 * id);
        }
      });
    }
    const vtkIdType bad = vtkTxk::FindFirstNonFiniteTuple(positions);
    if (bad >= 0)
    {
      error << (objectCoordinates ? "Object coordinate " : "Point ") << bad << " is NaN or infinite.";
    }
  }
  if (!error.str().empty())
  {
    vtkErrorMacro(<< error.str());
    return 1; // the output stays empty
  }

  if (this->ReadsNeighbourCells() && vtkTxk::MissesNeighbourGhostLevel(input, outInfo))
  {
    vtkWarningMacro("The input brought no ghost cells: edge-length footprints on this piece's "
                    "boundary see only this piece's edges (add a Ghost Cells Generator upstream).");
  }
  output->ShallowCopy(input);
  const double* p = positions->GetPointer(0);
  const vtkIdType numCells = input->GetNumberOfCells();

  // Footprints: per point (mean adjacent edge length), per cell (mean edge length), or one value.
  std::vector<double> footprints;
  double globalFootprint = this->FootprintMode == FOOTPRINT_GLOBAL ? this->SampleSpacing : 0.0;
  if (this->FootprintMode == FOOTPRINT_EDGE_LENGTH)
  {
    const vtkIdType samples = atCells ? numCells : numPoints;
    std::vector<double> sum(samples, 0.0);
    std::vector<int> count(samples, 0);
    double totalLength = 0.0;
    vtkIdType totalEdges = 0;
    vtkNew<vtkGenericCell> cell;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      ForEachEdge(input, c, cell, ids, [&](vtkIdType a, vtkIdType b) {
        const double length = Distance(p + 3 * a, p + 3 * b);
        totalLength += length;
        ++totalEdges;
        if (atCells)
        {
          sum[c] += length;
          ++count[c];
        }
        else
        {
          sum[a] += length;
          sum[b] += length;
          ++count[a];
          ++count[b];
        }
      });
    }
    const double meanLength = totalEdges > 0 ? totalLength / totalEdges : 0.0;
    footprints.resize(samples);
    for (vtkIdType k = 0; k < samples; ++k)
    {
      footprints[k] = count[k] > 0 ? sum[k] / count[k] : meanLength;
    }
  }

  // Cell centres: the mean of the cell's evaluation positions.
  std::vector<double> centres;
  if (atCells)
  {
    centres.resize(3 * numCells);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      input->GetCellPoints(c, ids);
      double centre[3] = { 0.0, 0.0, 0.0 };
      const vtkIdType n = ids->GetNumberOfIds();
      for (vtkIdType k = 0; k < n; ++k)
      {
        for (int d = 0; d < 3; ++d)
        {
          centre[d] += p[3 * ids->GetId(k) + d];
        }
      }
      for (int d = 0; d < 3; ++d)
      {
        centres[3 * c + d] = n > 0 ? centre[d] / n : 0.0;
      }
    }
  }

  const vtkIdType samples = atCells ? numCells : numPoints;
  const double* where = atCells ? centres.data() : p;
  const bool srgb = this->OutputEncoding == SRGB_8BIT;
  vtkSmartPointer<vtkDataArray> colors;
  if (srgb)
  {
    colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  else
  {
    colors = vtkSmartPointer<vtkFloatArray>::New();
  }
  colors->SetNumberOfComponents(4);
  colors->SetNumberOfTuples(samples);
  colors->SetName(this->OutputArrayName ? this->OutputArrayName : "SolidTextureColor");
  vtkSmartPointer<vtkFloatArray> scalars;
  if (this->ComputeScalar)
  {
    scalars = vtkSmartPointer<vtkFloatArray>::New();
    scalars->SetNumberOfTuples(samples);
    scalars->SetName("SolidTextureScalar");
  }
  void* raw = colors->GetVoidPointer(0);
  float* scalarOut = scalars ? scalars->GetPointer(0) : nullptr;
  const vtkTxkSolidTexture* texture = this->Texture;
  vtkSMPTools::For(0, samples, [&](vtkIdType begin, vtkIdType end) {
    float rgba[4];
    for (vtkIdType k = begin; k < end; ++k)
    {
      const double footprint = footprints.empty() ? globalFootprint : footprints[k];
      texture->EvaluateRGBA(where + 3 * k, footprint, rgba);
      if (srgb)
      {
        unsigned char* out = static_cast<unsigned char*>(raw) + 4 * k;
        for (int c = 0; c < 3; ++c)
        {
          out[c] = static_cast<unsigned char>(
            std::lround(255.0f * std::clamp(txk::LinearToSRGB(rgba[c]), 0.0f, 1.0f)));
        }
        out[3] = static_cast<unsigned char>(std::lround(255.0f * std::clamp(rgba[3], 0.0f, 1.0f)));
      }
      else
      {
        std::copy(rgba, rgba + 4, static_cast<float*>(raw) + 4 * k);
      }
      if (scalarOut)
      {
        scalarOut[k] = static_cast<float>(texture->EvaluateScalar(where + 3 * k, footprint));
      }
    }
  });
  vtkDataSetAttributes* attributes = atCells
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  vtkTxk::ReplaceArray(attributes, colors, /*asScalars=*/true);
  if (scalars)
  {
    vtkTxk::ReplaceArray(attributes, scalars);
  }
  if (this->ReadsNeighbourCells())
  {
    vtkTxk::RemoveNeighbourGhostLevel(output, outInfo);
  }
  return 1;
}

void vtkTxkApplySolidTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Texture: " << (this->Texture ? this->Texture->GetClassName() : "(none)") << '\n';
  os << indent << "ObjectCoordinatesArrayName: "
     << (this->ObjectCoordinatesArrayName ? this->ObjectCoordinatesArrayName : "") << '\n';
  os << indent << "FootprintMode: " << this->FootprintMode << '\n';
  os << indent << "SampleSpacing: " << this->SampleSpacing << '\n';
  os << indent << "OutputAssociation: " << (this->OutputAssociation == CELLS ? "CELLS" : "POINTS") << '\n';
  os << indent << "OutputEncoding: " << (this->OutputEncoding == SRGB_8BIT ? "SRGB_8BIT" : "LINEAR_FLOAT") << '\n';
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "") << '\n';
  os << indent << "ComputeScalar: " << this->ComputeScalar << '\n';
}
