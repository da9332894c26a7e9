#include "vtkTxkTextureMapToPlane.h"

#include "vtkTxkArrayChecks.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include "txk/PlaneMapping.h"

vtkStandardNewMacro(vtkTxkTextureMapToPlane);

namespace
{
// Writes (s,t) for every point. Points come as any real array (explicit points) ...
struct MapPointArray
{
  template <typename PointsT, typename TCoordsT>
  void operator()(PointsT* points, TCoordsT* tcoords, const txk::PlaneMapping& mapping) const
  {
    vtkSMPTools::For(0, points->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
      const auto in = vtk::DataArrayTupleRange<3>(points, begin, end);
      auto out = vtk::DataArrayTupleRange<2>(tcoords, begin, end);
      auto o = out.begin();
      for (const auto p : in)
      {
        const glm::dvec2 st = mapping.Map({ p[0], p[1], p[2] });
        (*o)[0] = st.x;
        (*o)[1] = st.y;
        ++o;
      }
    });
  }
};

// ... or through vtkDataSet::GetPoint for implicit-point datasets such as vtkImageData.
template <typename TCoordsT>
void MapDataSetPoints(vtkDataSet* input, TCoordsT* tcoords, const txk::PlaneMapping& mapping)
{
  input->GetPoint(0); // vtkImageData/vtkRectilinearGrid build lazily; do it before threads start
  vtkSMPTools::For(0, input->GetNumberOfPoints(), [&](vtkIdType begin, vtkIdType end) {
    double p[3];
    for (vtkIdType id = begin; id < end; ++id)
    {
      input->GetPoint(id, p);
      const glm::dvec2 st = mapping.Map({ p[0], p[1], p[2] });
      tcoords->SetTypedComponent(id, 0, st.x);
      tcoords->SetTypedComponent(id, 1, st.y);
    }
  });
}

template <typename TCoordsT>
void MapPoints(vtkDataSet* input, TCoordsT* tcoords, const txk::PlaneMapping& mapping)
{
  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  vtkDataArray* points = pointSet && pointSet->GetPoints() ? pointSet->GetPoints()->GetData() : nullptr;
  MapPointArray worker;
  if (!points ||
    !vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>::Execute(
      points, worker, tcoords, mapping))
  {
    MapDataSetPoints(input, tcoords, mapping);
  }
}
} // namespace

vtkTxkTextureMapToPlane::vtkTxkTextureMapToPlane()
  : Origin{ 0.0, 0.0, 0.0 }
  , AxisI{ 1.0, 0.0, 0.0 }
  , AxisJ{ 0.0, 1.0, 0.0 }
{
  this->SetTCoordsArrayName("TCoords");
}

vtkTxkTextureMapToPlane::~vtkTxkTextureMapToPlane()
{
  this->SetTCoordsArrayName(nullptr);
}

int vtkTxkTextureMapToPlane::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkDataSets.");
    return 0;
  }
  output->Initialize(); // every early return below leaves an empty output

  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints == 0)
  {
    vtkErrorMacro("The input has no points: there is nothing to texture.");
    return 1;
  }
  txk::PlaneFrameError frameError = txk::PlaneFrameError::None;
  const auto mapping = txk::PlaneMapping::Create({ this->Origin[0], this->Origin[1], this->Origin[2] },
    { this->AxisI[0], this->AxisI[1], this->AxisI[2] },
    { this->AxisJ[0], this->AxisJ[1], this->AxisJ[2] }, &frameError);
  if (!mapping)
  {
    vtkErrorMacro("Invalid plane: " << txk::Describe(frameError) << " (Origin " << this->Origin[0] << ' '
                                    << this->Origin[1] << ' ' << this->Origin[2] << ", AxisI "
                                    << this->AxisI[0] << ' ' << this->AxisI[1] << ' ' << this->AxisI[2]
                                    << ", AxisJ " << this->AxisJ[0] << ' ' << this->AxisJ[1] << ' '
                                    << this->AxisJ[2] << ").");
    return 1;
  }
  if (vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input))
  {
    const vtkIdType bad = vtkTxk::FindFirstNonFiniteTuple(pointSet->GetPoints()->GetData());
    if (bad >= 0)
    {
      double p[3];
      pointSet->GetPoint(bad, p);
      vtkErrorMacro("Input point " << bad << " is not finite (" << p[0] << ", " << p[1] << ", " << p[2]
                                   << "): no texture coordinates are computed.");
      return 1;
    }
  }

  output->ShallowCopy(input);
  vtkSmartPointer<vtkDataArray> tcoords;
  if (this->OutputPrecision == DOUBLE_PRECISION)
  {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetNumberOfComponents(2);
    array->SetNumberOfTuples(numPoints);
    MapPoints(input, array.Get(), *mapping);
    tcoords = array;
  }
  else
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetNumberOfComponents(2);
    array->SetNumberOfTuples(numPoints);
    MapPoints(input, array.Get(), *mapping);
    tcoords = array;
  }
  tcoords->SetName(this->TCoordsArrayName ? this->TCoordsArrayName : "TCoords");
  output->GetPointData()->SetTCoords(tcoords);
  return 1;
}

void vtkTxkTextureMapToPlane::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: " << this->Origin[0] << ' ' << this->Origin[1] << ' ' << this->Origin[2] << '\n';
  os << indent << "AxisI: " << this->AxisI[0] << ' ' << this->AxisI[1] << ' ' << this->AxisI[2] << '\n';
  os << indent << "AxisJ: " << this->AxisJ[0] << ' ' << this->AxisJ[1] << ' ' << this->AxisJ[2] << '\n';
  os << indent << "TCoordsArrayName: " << (this->TCoordsArrayName ? this->TCoordsArrayName : "(none)")
     << '\n';
  os << indent << "OutputPrecision: " << (this->OutputPrecision == DOUBLE_PRECISION ? "double" : "float")
     << '\n';
}
