#include "vtkTxkSeamedTextureMapFilter.h"

void vtkTxkSeamedTextureMapFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeamMode: " << (this->SeamMode == SPLIT_SEAM ? "split" : "no split") << '\n';
  os << indent << "PoleMode: " << (this->PoleMode == SPLIT_POLES ? "split" : "keep") << '\n';
}
