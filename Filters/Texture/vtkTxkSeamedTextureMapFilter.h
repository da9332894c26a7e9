/**
 * @class   vtkTxkSeamedTextureMapFilter
 * @brief   a texture-coordinate filter whose u wraps around: the seam and pole policies
 *
 * Mappings that turn about an axis (cylinder, sphere, and two-stage mappings through them) have
 * a seam where u wraps from its period back to 0, and points where u is undefined (poles, the
 * axis). SeamMode SPLIT_SEAM (default) duplicates the points of cells that straddle the seam so
 * that no cell interpolates across it; NO_SPLIT keeps one coordinate per point as VTK's own
 * filters do. With SPLIT_SEAM, PoleMode SPLIT_POLES (default) gives each cell touching a pole its
 * own copy of the pole point, with u the mean of the cell's other points; KEEP_POLES shares it.
 * Splitting applies to vtkPolyData and vtkUnstructuredGrid; other datasets keep their topology.
 */
#ifndef vtkTxkSeamedTextureMapFilter_h
#define vtkTxkSeamedTextureMapFilter_h

#include "vtkTxkFiltersTextureModule.h"
#include "vtkTxkTextureMapFilter.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkSeamedTextureMapFilter : public vtkTxkTextureMapFilter
{
public:
  vtkTypeMacro(vtkTxkSeamedTextureMapFilter, vtkTxkTextureMapFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SeamModes
  {
    SPLIT_SEAM = 0,
    NO_SPLIT = 1
  };

  ///@{
  /// SPLIT_SEAM (default) duplicates points along the seam; NO_SPLIT leaves the topology as is.
  vtkSetClampMacro(SeamMode, int, SPLIT_SEAM, NO_SPLIT);
  vtkGetMacro(SeamMode, int);
  ///@}

  enum PoleModes
  {
    SPLIT_POLES = 0,
    KEEP_POLES = 1
  };

  ///@{
  /// With SPLIT_SEAM: SPLIT_POLES (default) gives each cell its own copy of a pole point;
  /// KEEP_POLES shares it.
  vtkSetClampMacro(PoleMode, int, SPLIT_POLES, KEEP_POLES);
  vtkGetMacro(PoleMode, int);
  ///@}

protected:
  vtkTxkSeamedTextureMapFilter() = default;
  ~vtkTxkSeamedTextureMapFilter() override = default;

  int SeamMode = SPLIT_SEAM;
  int PoleMode = SPLIT_POLES;

private:
  vtkTxkSeamedTextureMapFilter(const vtkTxkSeamedTextureMapFilter&) = delete;
  void operator=(const vtkTxkSeamedTextureMapFilter&) = delete;
};

#endif
