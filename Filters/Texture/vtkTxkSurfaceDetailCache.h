// The texture cache of vtkTxkSurfaceDetailFilter (private to Texkit::FiltersTexture).
#ifndef vtkTxkSurfaceDetailCache_h
#define vtkTxkSurfaceDetailCache_h

#include "vtkTxkSurfaceDetailFilter.h"
#include "vtkTxkTextureSampling.h"

struct vtkTxkSurfaceDetailFilter::Cache
{
  vtkTxk::TexturePyramidCache Pyramids;
};

#endif
