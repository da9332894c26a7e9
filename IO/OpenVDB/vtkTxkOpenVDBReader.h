/**
 * @class   vtkTxkOpenVDBReader
 * @brief   reads one grid of an OpenVDB file (.vdb) as dense image data or as sparse bricks
 *
 * After UpdateInformation() the reader lists the file's grids, in OpenVDB's order (by name):
 * GetNumberOfGrids(), GetGridName(i),
 * GetGridType(i) (OpenVDB's value type name: "float", "double", "vec3s", "int32", ...),
 * GetGridActiveVoxelCount(i) (-1 when the file does not record it) and GetGridNames(). GridName
 * chooses the grid read (empty, the default: the first listed). Float, double and Vec3f ("vec3s")
 * grids are read, into point scalars named after the grid: float, double, or float with 3
 * components.
 *
 * OutputMode Dense (the default) gives a vtkImageData covering the grid's active bounding box, or
 * the index box Region when UseRegion is on; inactive voxels hold the grid's background. Only the
 * requested update extent is read: RequestInformation advertises the whole extent and RequestData
 * reads from the file just the leaf nodes that overlap the requested extent. OutputMode Sparse gives
 * a vtkMultiBlockDataSet of vtkImageData bricks of one grid, one per leaf node (8x8x8 voxels, extents
 * at multiples of 8) that holds an active voxel, and one per 8x8x8 block of an active tile; every
 * block has the same origin, spacing and direction, and the multiblock's field data holds the
 * background as the double array "TxkBackground". Each brick also has the point array "TxkActive"
 * (unsigned char, 1 for an active voxel), so that the writer can give the voxels back their state.
 * Inactive tiles whose value is not the background (such as the inside of a level set, at minus
 * the background) are listed in the field-data double array "TxkTiles", one tuple per tile: its
 * index box (xmin, ymin, zmin, xmax, ymax, zmax, inclusive, at multiples of 8) and its value (1 or 3
 * components), so that a sparse volume made from the bricks reads those values where OpenVDB does
 * (vtkTxkProbeVolumeTexture gives the bricks under each tile its value). With UseRegion on, only bricks overlapping the Region are kept. When the pipeline
 * asks for piece p of n (as a parallel ParaView does), every piece has all the block slots and
 * piece p fills a contiguous p-th share of them; the others are empty (nullptr).
 *
 * Point (i,j,k) of the output is voxel (i,j,k) of the grid: the extent is in the grid's own index
 * space, and the grid's voxel size and linear transform become the image's origin (the world
 * position of index (0,0,0)), spacing and direction. A frustum or other non-affine transform, or an
 * affine one that shears the axes, is refused.
 *
 * The output's field data tells what was read: "TxkLeafNodesRead" (leaf nodes loaded from the file),
 * "TxkVoxelsCopied" (voxels written into the output), "TxkBackground" and "TxkGridName".
 *
 * A missing, empty, truncated or corrupt file, a grid name the file does not have, a grid of
 * another value type, or a non-affine transform gives one error message, an error code and an
 * empty output. So does a dense read of an extent with more voxels than vtkIdType can count, or
 * whose memory cannot be allocated (error code UserError): read such a grid sparsely, or a Region
 * of it.
 */
#ifndef vtkTxkOpenVDBReader_h
#define vtkTxkOpenVDBReader_h

#include "vtkDataObjectAlgorithm.h"
#include "vtkTxkIOOpenVDBModule.h"

#include <memory>
#include <string>
#include <vector>

class vtkStringArray;

class VTKTXKIOOPENVDB_EXPORT vtkTxkOpenVDBReader : public vtkDataObjectAlgorithm
{
public:
  static vtkTxkOpenVDBReader* New();
  vtkTypeMacro(vtkTxkOpenVDBReader, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OutputModes
  {
    Dense = 0,
    Sparse = 1
  };

  ///@{
  /// The .vdb file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The grid to read; empty (the default) reads the file's first grid.
  vtkSetStringMacro(GridName);
  vtkGetStringMacro(GridName);
  ///@}

  ///@{
  /// Dense (vtkImageData) or Sparse (vtkMultiBlockDataSet of 8^3 bricks).
  vtkSetClampMacro(OutputMode, int, Dense, Sparse);
  vtkGetMacro(OutputMode, int);
  void SetOutputModeToDense() { this->SetOutputMode(Dense); }
  void SetOutputModeToSparse() { this->SetOutputMode(Sparse); }
  ///@}

  ///@{
  /// An index box (imin, imax, jmin, jmax, kmin, kmax, inclusive) read instead of the active bounding
  /// box, when UseRegion is on (default off).
  vtkSetVector6Macro(Region, int);
  vtkGetVector6Macro(Region, int);
  vtkSetMacro(UseRegion, vtkTypeBool);
  vtkGetMacro(UseRegion, vtkTypeBool);
  vtkBooleanMacro(UseRegion, vtkTypeBool);
  ///@}

  ///@{
  /// The file's grids, known after UpdateInformation(); an index out of range gives "" or -1.
  int GetNumberOfGrids() const { return static_cast<int>(this->Grids.size()); }
  const char* GetGridName(int index) const;
  const char* GetGridType(int index) const;
  vtkIdType GetGridActiveVoxelCount(int index) const;
  /// All grid names, in the order listed (the list ParaView offers for GridName).
  vtkStringArray* GetGridNames();
  ///@}

  /// 1 when the file starts like an OpenVDB file, else 0 (used by ParaView's reader factory).
  int CanReadFile(const char* fileName);

protected:
  vtkTxkOpenVDBReader();
  ~vtkTxkOpenVDBReader() override;

  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  char* GridName = nullptr;
  int OutputMode = Dense;
  int Region[6] = { 0, -1, 0, -1, 0, -1 };
  vtkTypeBool UseRegion = 0;

private:
  vtkTxkOpenVDBReader(const vtkTxkOpenVDBReader&) = delete;
  void operator=(const vtkTxkOpenVDBReader&) = delete;

  struct GridEntry
  {
    std::string Name;
    std::string Type;
    long long ActiveVoxels = -1;
  };
  // What RequestInformation learnt from the file; HeaderValid is false when it failed (and said so).
  bool HeaderValid = false;
  std::vector<GridEntry> Grids;
  std::string ChosenGrid; // the grid RequestData reads
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  vtkStringArray* GridNamesArray = nullptr;
};

#endif
