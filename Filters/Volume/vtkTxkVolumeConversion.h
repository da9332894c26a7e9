// vtkImageData and the bricked vtkMultiBlockDataSet form of a sparse volume -> Texkit's kernel
// volumes (private to Texkit::FiltersVolume; the only place that knows both sides).
//
// The sparse form, agreed with IO/OpenVDB: a vtkMultiBlockDataSet whose leaves are vtkImageData
// bricks of one grid (same origin, spacing and direction matrix; disjoint extents whose first
// point is a multiple of 8 in index space; the same point-scalars array: name, 1..4 components),
// and a field-data vtkDoubleArray "TxkBackground" on the multiblock, one tuple with one value per
// component (missing: 0). Optionally a field-data vtkDataArray "TxkTiles" lists inactive tiles of
// their own value (OpenVDB's, e.g. a level set's inside at -background): per tuple an index box
// (xmin, ymin, zmin, xmax, ymax, zmax, inclusive, xmin a multiple of 8 and xmax + 1 too) and the
// value's components; the inactive bricks under a tile read its value. Index space is VTK's
// structured index (extents); the volume's voxel (0,0,0) is the first point of the union of the
// extents.
#ifndef vtkTxkVolumeConversion_h
#define vtkTxkVolumeConversion_h

#include "txk/DenseVolume.h"
#include "txk/SparseVolume.h"

#include <memory>
#include <string>

class vtkDataArray;
class vtkDataObject;
class vtkImageData;
class vtkMultiBlockDataSet;

namespace vtkTxk
{

/// Name of the field-data array with a sparse volume's background value.
constexpr const char* BackgroundArrayName = "TxkBackground";
/// Name of the field-data array with a sparse volume's inactive tiles (box, value).
constexpr const char* TilesArrayName = "TxkTiles";

/// A kernel volume made from a VTK data object: exactly one of the two is set.
struct KernelVolume
{
  std::shared_ptr<const txk::DenseVolume> Dense;
  std::shared_ptr<const txk::SparseVolume> Sparse;
};

/// The image's point scalars (the active scalars, else the only point array with 1..4 components)
/// as a dense volume: float arrays are viewed without a copy, other types converted once. Nothing,
/// with a sentence in *error, for an image without points or scalars, scalars with another number
/// of tuples than the image has points, more than 4 components or a non-finite value.
KernelVolume VolumeFromImage(vtkImageData* image, std::string* error);

/// The bricked multiblock as a sparse volume (see above); nothing, with a sentence in *error, for
/// no bricks, leaves that are not vtkImageData, bricks of different grids or arrays, a brick whose
/// scalars have another number of tuples than it has points, unaligned extents or tiles, more than
/// 4 components or non-finite values.
KernelVolume VolumeFromBricks(vtkMultiBlockDataSet* bricks, std::string* error);

/// Either of the above, by type; anything else is an error.
KernelVolume VolumeFromDataObject(vtkDataObject* object, std::string* error);

}

#endif
