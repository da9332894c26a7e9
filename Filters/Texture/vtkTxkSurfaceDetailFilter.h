/**
 * @class   vtkTxkSurfaceDetailFilter
 * @brief   base of the filters that add surface detail from an image: bump, normal and displacement maps
 *
 * Input port 0 takes a vtkPolyData with active point normals and active texture coordinates (2 or
 * 3 components; u grows to the right of the image, v upwards). Input port 1 takes the texture, a
 * vtkImageData over a 2D extent (1 to 4 components of any type, e.g. from vtkTxkImageReader). Its
 * values are data (heights or tangent-space normals), never sRGB-decoded: unsigned char and
 * unsigned short are read as [0, 1], other types as given.
 *
 * Lookups are filtered with Texkit's sampler (FilterMethod, WrapU, WrapV, LodBias, numbered as in
 * vtkTxkApplyTexture) with one sample per vertex: each point's footprint is half the uv extent of
 * its 1-ring, so detail finer than the mesh fades instead of aliasing. The mip pyramid is kept
 * while the image is unchanged.
 *
 * Bad input (no points, no texture coordinates, no normals, no texture or an empty one,
 * NaN or infinite points, normals, texture coordinates or texels, a NaN or infinite Scale or
 * MidLevel where they are used, a normal map of fewer than 3 components) gives one error and an
 * empty output. An empty piece of a distributed run is no error. When the request is one piece of
 * several (pvbatch with MPI) the filter asks its input for one ghost level more, so that a point
 * on a piece boundary gets its whole 1-ring, and removes those ghost cells again from an output
 * asked for none; an input that brings no ghost cells gives a warning (add a Ghost Cells
 * Generator).
 */
#ifndef vtkTxkSurfaceDetailFilter_h
#define vtkTxkSurfaceDetailFilter_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkSurfaceDetailFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkTxkSurfaceDetailFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The texture image (input port 1).
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTextureData(vtkDataObject* image) { this->SetInputData(1, image); }

  ///@{
  /// The filtering method, numbered as vtkTxkApplyTexture::FilterMethods (default 5, trilinear).
  vtkSetClampMacro(FilterMethod, int, 0, 8);
  vtkGetMacro(FilterMethod, int);
  ///@}

  ///@{
  /// Wrap modes per axis, numbered as vtkTxkApplyTexture::WrapModes (default 1, repeat).
  vtkSetClampMacro(WrapU, int, 0, 3);
  vtkGetMacro(WrapU, int);
  vtkSetClampMacro(WrapV, int, 0, 3);
  vtkGetMacro(WrapV, int);
  ///@}

  ///@{
  /// Added to the level of detail of the mip-mapped methods (default 0).
  vtkSetMacro(LodBias, double);
  vtkGetMacro(LodBias, double);
  ///@}

  ///@{
  /// World units per unit of texture value (bump and displacement heights; default 1).
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  /// How many times a mip pyramid has been made from a texture image (it is kept across updates).
  int GetNumberOfPyramidBuilds() const;

protected:
  vtkTxkSurfaceDetailFilter();
  ~vtkTxkSurfaceDetailFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int FilterMethod = 5;
  int WrapU = 1;
  int WrapV = 1;
  double LodBias = 0.0;
  double Scale = 1.0;

  struct Cache;
  Cache* TextureCache;

private:
  vtkTxkSurfaceDetailFilter(const vtkTxkSurfaceDetailFilter&) = delete;
  void operator=(const vtkTxkSurfaceDetailFilter&) = delete;
};

#endif
