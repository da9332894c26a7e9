/**
 * @class   vtkTxkOpenVDBWriter
 * @brief   writes image data, or sparse bricks of one grid, as one grid of an OpenVDB file (.vdb)
 *
 * The input is a vtkImageData, or a vtkMultiBlockDataSet whose leaves are vtkImageData bricks of one
 * grid (the same origin, spacing and direction; the Sparse output of vtkTxkOpenVDBReader). The point
 * array written is ArrayName, or the point scalars when ArrayName is empty (then the first point
 * array). Any scalar type is accepted: 1 component gives a float grid, 3 components a Vec3f grid.
 *
 * Point (i,j,k) of the image becomes voxel (i,j,k) of the grid, and the image's origin, spacing and
 * direction become the grid's linear transform. The reader gives an axis-aligned image's origin and
 * spacing back exactly, except that spacings within 1e-15 of each other (OpenVDB's tolerance) are
 * stored as one voxel size, the first; with another direction OpenVDB stores the direction times
 * the spacing, so the origin comes back exactly and the spacing and direction to within a few
 * units in the last place. A voxel whose
 * value is within Tolerance of the Background (every component, for vectors) is left inactive, so
 * the file holds only what differs from the background and reads back as the background there.
 * An image or brick that carries the point array "TxkActive" (as the reader's sparse bricks do)
 * gives its voxels that state instead: active where it is nonzero, inactive elsewhere, keeping
 * their value (such as minus the background inside a level set).
 * For a multiblock input whose field data has the array "TxkBackground", that array is the
 * background; otherwise the Background property is (each component of a Vec3f grid). Its array
 * "TxkTiles" (the reader's inactive tiles: index box, then value) is written as inactive tiles.
 *
 * The grid is named GridName, or after the array when GridName is empty. An input without a
 * suitable array, with NaN or infinite values, with 2 or 4+ components, with bricks of different
 * grids, or a file that cannot be written gives one error message and writes nothing.
 */
#ifndef vtkTxkOpenVDBWriter_h
#define vtkTxkOpenVDBWriter_h

#include "vtkTxkIOOpenVDBModule.h"
#include "vtkWriter.h"

class VTKTXKIOOPENVDB_EXPORT vtkTxkOpenVDBWriter : public vtkWriter
{
public:
  static vtkTxkOpenVDBWriter* New();
  vtkTypeMacro(vtkTxkOpenVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .vdb file to write.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The grid's name; empty (the default) names it after the array written.
  vtkSetStringMacro(GridName);
  vtkGetStringMacro(GridName);
  ///@}

  ///@{
  /// The point array written; empty (the default) writes the point scalars.
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  ///@{
  /// The grid's background value (default 0), unless a multiblock input carries "TxkBackground".
  vtkSetMacro(Background, double);
  vtkGetMacro(Background, double);
  ///@}

  ///@{
  /// Voxels within this distance of the background are left inactive (default 0: only exact ones).
  vtkSetClampMacro(Tolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Tolerance, double);
  ///@}

  /// After a write: how many voxels were written as active.
  vtkGetMacro(ActiveVoxelCount, vtkIdType);

protected:
  vtkTxkOpenVDBWriter();
  ~vtkTxkOpenVDBWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  char* GridName = nullptr;
  char* ArrayName = nullptr;
  double Background = 0.0;
  double Tolerance = 0.0;
  vtkIdType ActiveVoxelCount = 0;

private:
  vtkTxkOpenVDBWriter(const vtkTxkOpenVDBWriter&) = delete;
  void operator=(const vtkTxkOpenVDBWriter&) = delete;
};

#endif
