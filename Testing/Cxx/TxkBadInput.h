// Test helper: datasets made invalid on purpose, for the filters' bad-input tests.
#ifndef TxkBadInput_h
#define TxkBadInput_h

#include "vtkCellArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <vector>

namespace txktest
{
// Adds a 1-component float array of `tuples` ones named `name` (other than the points' or
// cells' count: an array VTK accepts but that does not match the geometry).
inline void AddArrayOfLength(vtkDataSetAttributes* attributes, const char* name, vtkIdType tuples)
{
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(tuples);
  array->FillValue(1.0f);
  attributes->AddArray(array);
}

// Makes the first polygon's second point index the number of points plus `beyond` (with 0, the
// first index past the points): a cell that names a missing point, which the filters that read
// cells read past the points' end for, and crashed on. Returns the index, for the message.
inline vtkIdType ReferToMissingPoint(vtkPolyData* mesh, vtkIdType beyond = 1000)
{
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  mesh->GetPolys()->GetCellAtId(0, npts, pts);
  std::vector<vtkIdType> ids(pts, pts + npts);
  ids[1] = mesh->GetNumberOfPoints() + beyond;
  mesh->GetPolys()->ReplaceCellAtId(0, npts, ids.data());
  return ids[1];
}

// Multiplies every point by `factor` (meshes far beyond the float range, or far below it).
inline void ScalePoints(vtkPolyData* mesh, double factor)
{
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
  {
    double p[3];
    points->GetPoint(id, p);
    points->SetPoint(id, factor * p[0], factor * p[1], factor * p[2]);
  }
}
} // namespace txktest

#endif
