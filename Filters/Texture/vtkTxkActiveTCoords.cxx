#include "vtkTxkActiveTCoords.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"

#include <cstring>

namespace vtkTxk
{

void SetActiveTCoordsKeepingOthers(vtkPointData* pointData, vtkDataArray* tcoords)
{
  vtkDataArray* current = pointData->GetTCoords();
  const bool sameName = current && current->GetName() && tcoords->GetName() &&
    std::strcmp(current->GetName(), tcoords->GetName()) == 0;
  if (current && !sameName)
  {
    // No longer active, so SetTCoords leaves it where it is.
    pointData->SetActiveAttribute(-1, vtkDataSetAttributes::TCOORDS);
  }
  pointData->SetTCoords(tcoords);
}

} // namespace vtkTxk
