#include "vtkTxkTextureMapFilter.h"

#include "vtkTxkArrayChecks.h"
#include "vtkTxkRankReduction.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkRectilinearGrid.h"

#include <sstream>
#include <string>
#include <vector>

namespace
{

// "" when every point array the filter wrote (those named in `computed`) is finite; else the
// message that names the first overflowed one. Only those: the input's other arrays pass through
// as they are (NaN included), while an input array of a computed name has been replaced.
std::string DescribeOverflow(vtkDataSet* output, const std::vector<std::string>& computed)
{
  vtkPointData* outputArrays = output->GetPointData();
  for (const std::string& name : computed)
  {
    vtkDataArray* array = outputArrays->GetArray(name.c_str());
    const vtkIdType bad = array ? vtkTxk::FindFirstNonFiniteTuple(array) : -1;
    if (bad >= 0)
    {
      std::ostringstream message;
      const bool isFloat = array->GetDataType() == VTK_FLOAT;
      message << "The " << name << " of point " << bad << " overflow their "
              << (isFloat ? "float" : "double")
              << " storage: no texture coordinates are output (map to a smaller range"
              << (isFloat ? ", or set OutputPrecision to DOUBLE_PRECISION)." : ").");
      return message.str();
    }
  }
  return std::string();
}

} // namespace

vtkTxkTextureMapFilter::vtkTxkTextureMapFilter()
{
  this->SetTCoordsArrayName("TCoords");
}

vtkTxkTextureMapFilter::~vtkTxkTextureMapFilter()
{
  this->SetTCoordsArrayName(nullptr);
}

int vtkTxkTextureMapFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkDataSets.");
    return 0;
  }
  output->Initialize(); // every early return leaves an empty output
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const vtkTxk::RankReduction ranks = vtkTxk::RankReduction::ForRequest(outInfo);
  if (ranks.IsDistributed())
  {
    // Collective from here on: every rank must reach the subclass's reductions, or none.
    const bool bad = input->GetNumberOfPoints() > 0 && !this->ValidateInput(input);
    if (ranks.Any(bad))
    {
      vtkDebugMacro("Another piece has bad input: this piece stays empty too.");
      return 1;
    }
  }
  else if (!this->ValidateInput(input))
  {
    return 1;
  }
  this->InputInformation = inputVector[0]->GetInformationObject(0);
  this->OutputInformation = outInfo;
  const int result = this->MapTextureCoordinates(input, output);
  this->InputInformation = nullptr;
  this->OutputInformation = nullptr;
  // The point arrays the filter wrote (the input's others pass through as they are, NaN
  // included). From finite points they are finite, so a value that is not finite overflowed its
  // storage: float by default, which a plane map of a mesh 1e39 across passes. One error and an
  // empty output, not inf handed on.
  const std::string overflow = DescribeOverflow(output, this->GetComputedPointArrayNames());
  const bool overflowed = !overflow.empty();
  if (ranks.IsDistributed() ? ranks.Any(overflowed) : overflowed)
  {
    if (overflowed)
    {
      vtkErrorMacro(<< overflow);
    }
    output->Initialize();
  }
  return result;
}

int vtkTxkTextureMapFilter::RequestDataObject(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (vtkTxk::GiveWrongInputAnEmptyOutput(inputVector, outputVector))
  {
    return 1;
  }
  return this->Superclass::RequestDataObject(request, inputVector, outputVector);
}

bool vtkTxkTextureMapFilter::ValidateInput(vtkDataSet* input)
{
  if (input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input has no points: there is nothing to texture.");
    return false;
  }
  const std::string mismatch = vtkTxk::DescribeIndexMismatch(input);
  if (!mismatch.empty())
  {
    vtkErrorMacro(<< mismatch << ".");
    return false;
  }
  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  if (pointSet && pointSet->GetPoints())
  {
    const vtkIdType bad = vtkTxk::FindFirstNonFiniteTuple(pointSet->GetPoints()->GetData());
    if (bad >= 0)
    {
      double p[3];
      pointSet->GetPoint(bad, p);
      vtkErrorMacro("Input point " << bad << " is not finite (" << p[0] << ", " << p[1] << ", " << p[2]
                                   << "): no texture coordinates are computed.");
      return false;
    }
  }
  // Implicit points: finite when the image's geometry or the grid's coordinates are.
  const std::string imageError =
    vtkTxk::DescribeNonFiniteImageGeometry(vtkImageData::SafeDownCast(input));
  if (!imageError.empty())
  {
    vtkErrorMacro("The input image's points are not finite (" << imageError
                                                               << "): no texture coordinates are computed.");
    return false;
  }
  if (auto* grid = vtkRectilinearGrid::SafeDownCast(input))
  {
    vtkDataArray* coordinates[3] = { grid->GetXCoordinates(), grid->GetYCoordinates(),
      grid->GetZCoordinates() };
    for (int axis = 0; axis < 3; ++axis)
    {
      const vtkIdType bad = vtkTxk::FindFirstNonFiniteTuple(coordinates[axis]);
      if (bad >= 0)
      {
        vtkErrorMacro("The input grid's " << "xyz"[axis] << " coordinate " << bad << " is "
                                          << coordinates[axis]->GetComponent(bad, 0)
                                          << ": no texture coordinates are computed.");
        return false;
      }
    }
  }
  return true;
}

std::vector<std::string> vtkTxkTextureMapFilter::GetComputedPointArrayNames() const
{
  return { this->GetTCoordsArrayNameOrDefault() };
}

const char* vtkTxkTextureMapFilter::GetTCoordsArrayNameOrDefault() const
{
  return this->TCoordsArrayName && *this->TCoordsArrayName ? this->TCoordsArrayName : "TCoords";
}

void vtkTxkTextureMapFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TCoordsArrayName: " << (this->TCoordsArrayName ? this->TCoordsArrayName : "(none)")
     << '\n';
  os << indent << "OutputPrecision: " << (this->OutputPrecision == DOUBLE_PRECISION ? "double" : "float")
     << '\n';
}
