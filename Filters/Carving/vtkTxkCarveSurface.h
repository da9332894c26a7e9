/**
 * @class   vtkTxkCarveSurface
 * @brief   the closed surface of an object cut by carving tools: isosurface plus cut faces
 *
 * Input: a density volume (vtkImageData, one scalar component). The kept solid is the region
 * where the density is at least IsoValue and, when a CarvingFunction is set, where that
 * function is non-negative (vtkPlane, vtkPlanes, vtkBox, vtkSphere, vtkImplicitBoolean...; the
 * same convention as vtkTxkCarveVolume: the negative region is cut away). The output is that
 * solid's boundary as triangles with point normals: the isosurface where it was not cut, and
 * the cut faces (caps) where the tools went through the object, so the object looks carved,
 * not hollow.
 *
 * It is the zero isosurface (vtkFlyingEdges3D) of min(density − IsoValue, s · F / |∇F|) on the
 * input's grid, where F / |∇F| is the tool's first-order signed distance and
 * s = (density range) / (4 · largest spacing) gives the cut the slope of a sharp density edge.
 * F is evaluated only at voxels whose density reaches IsoValue (elsewhere the minimum is the
 * density term anyway). The normals come from the gradient of that field, so the caps' normals
 * are the tools' normals.
 *
 * Colour it with a solid texture in object space through vtkTxkApplySolidTexture (module
 * Texkit::FiltersProcedural), whose EDGE_LENGTH footprint mode filters the texture by the
 * surface's own edge lengths:
 *
 *   vtkTxkCarveSurface -> vtkTxkApplySolidTexture (FootprintMode EDGE_LENGTH) -> mapper
 *
 * Because the texture is evaluated at the surface points' positions, the grain on a cap is the
 * interior of the same material that the isosurface shows outside.
 *
 * A piece of a distributed volume asks its input for one voxel layer more than its output was
 * asked for (a ghost level), so that the normals on the piece boundary see the next piece's
 * voxels, and keeps only the triangles of the voxels its piece owns (ghost cells, marked, when
 * the output was asked for ghost levels).
 *
 * Bad input gives one error and an empty output: no input or an empty volume, no scalars or
 * more than one component, a NaN or infinite density, a non-finite IsoValue. An IsoValue
 * outside the density range, or tools that cut everything away, give an empty surface without
 * an error (there is no boundary to show).
 */
#ifndef vtkTxkCarveSurface_h
#define vtkTxkCarveSurface_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"
#include "vtkTxkFiltersCarvingModule.h"

class vtkImplicitFunction;

class VTKTXKFILTERSCARVING_EXPORT vtkTxkCarveSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkTxkCarveSurface* New();
  vtkTypeMacro(vtkTxkCarveSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The density at the object's surface (default 0.5).
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  ///@}

  ///@{
  /// The carving tool (optional): the region where it is negative is cut away.
  void SetCarvingFunction(vtkImplicitFunction* function);
  vtkImplicitFunction* GetCarvingFunction();
  ///@}

  ///@{
  /// Voxels at which the carving function was evaluated in the last update, out of all.
  vtkGetMacro(NumberOfCarvingEvaluations, vtkIdType);
  vtkGetMacro(NumberOfVoxels, vtkIdType);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkTxkCarveSurface();
  ~vtkTxkCarveSurface() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double IsoValue = 0.5;
  vtkSmartPointer<vtkImplicitFunction> CarvingFunction;
  vtkIdType NumberOfCarvingEvaluations = 0;
  vtkIdType NumberOfVoxels = 0;

private:
  vtkTxkCarveSurface(const vtkTxkCarveSurface&) = delete;
  void operator=(const vtkTxkCarveSurface&) = delete;
};

#endif
