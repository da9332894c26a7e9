// Update requests of filters that sample a texture (port 1) at the points of a dataset (port 0).
//
// The dataset follows the requested piece, extent and ghost levels; the texture is always asked for
// whole, as piece 0 of 1 with no ghosts: a streaming reader would otherwise give each piece only
// part of the texture, and the samples would differ between pieces.
//
// Not wrapped (C++ only); public so that other Texkit modules' sampling filters share it.
#ifndef vtkTxkPieceRequests_h
#define vtkTxkPieceRequests_h

#include "vtkTxkFiltersTextureModule.h"

#ifndef __VTK_WRAP__

class vtkInformationVector;

namespace vtkTxk
{
/// For RequestUpdateExtent: port 0 gets the output's request, port 1 the whole texture.
VTKTXKFILTERSTEXTURE_EXPORT void RequestPieceAndWholeTexture(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector);
}

#endif
#endif
