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

class vtkDataSet;
class vtkInformation;
class vtkInformationVector;

namespace vtkTxk
{
/// For RequestUpdateExtent: port 0 gets the output's request, port 1 the whole texture.
VTKTXKFILTERSTEXTURE_EXPORT void RequestPieceAndWholeTexture(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector);

// Filters whose value at a point depends on the point's cells (1-ring footprints, computed
// normals) see only their own piece's cells on a piece boundary. When the request is one piece of
// several, they ask their input for one ghost level more than their output was asked for, compute
// with the ghost cells, and give the output the ghost level it was asked for.

/// True when outputInfo (during a request) asks for one piece of several.
VTKTXKFILTERSTEXTURE_EXPORT bool IsPieceOfSeveral(vtkInformation* outputInfo);

/// For RequestUpdateExtent, after the input's request was set: when IsPieceOfSeveral(outputInfo),
/// asks inputInfo for one ghost level more than outputInfo. Returns whether it did.
VTKTXKFILTERSTEXTURE_EXPORT bool RequestNeighbourGhostLevel(
  vtkInformation* inputInfo, vtkInformation* outputInfo);

/// For RequestUpdateExtent of a filter with a structured input (WHOLE_EXTENT): when
/// IsPieceOfSeveral(outputInfo), asks inputInfo for the extent of outputInfo's piece grown by one
/// ghost level more than outputInfo asks for (clamped to the whole extent), as piece 0 of 1 with no
/// ghost levels, since a structured producer asked for a piece would split that extent again.
/// Returns whether it did.
VTKTXKFILTERSTEXTURE_EXPORT bool RequestNeighbourGhostExtent(
  vtkInformation* inputInfo, vtkInformation* outputInfo);

/// For RequestUpdateExtent of a filter with a structured input that sets the input's extent
/// itself: asks inputInfo for that extent as one whole request (piece 0 of 1, no ghost levels)
/// when IsPieceOfSeveral(outputInfo), for the reason above. Returns whether it did.
VTKTXKFILTERSTEXTURE_EXPORT bool RequestExtentAsWhole(
  vtkInformation* inputInfo, vtkInformation* outputInfo, const int extent[6]);

/// For RequestData of a filter that called RequestNeighbourGhostExtent: the extent of the input's
/// whole extent that outputInfo's piece owns, without ghost levels (vtkExtentTranslator's split).
/// False, and extent untouched, when the request is not one piece of several or the input has no
/// WHOLE_EXTENT. The owned extents of the pieces share their boundary points, not their cells.
VTKTXKFILTERSTEXTURE_EXPORT bool OwnedPieceExtent(
  vtkInformation* inputInfo, vtkInformation* outputInfo, int extent[6]);

/// For RequestData of a filter that called RequestNeighbourGhostLevel: true when the request is
/// one piece of several of a distributed run (see vtkTxkRankReduction.h) and the input brought no
/// ghost cells, so that neighbourhoods on the piece's boundary are cut (the filter warns then).
VTKTXKFILTERSTEXTURE_EXPORT bool MissesNeighbourGhostLevel(vtkDataSet* input, vtkInformation* outputInfo);

/// For RequestData of a filter that called RequestNeighbourGhostLevel: when its output was asked
/// for no ghost level, removes the ghost cells (and the points only they use, and the ghost
/// arrays) from a vtkPolyData or vtkUnstructuredGrid output, as vtkRemoveGhosts does. An output
/// asked for ghost levels keeps all the ghost cells it got, marked (one level more than asked).
/// Other dataset types are left as they are.
VTKTXKFILTERSTEXTURE_EXPORT void RemoveNeighbourGhostLevel(vtkDataSet* output, vtkInformation* outputInfo);
}

#endif
#endif
