/**
 * @class   vtkTxkEnvironmentMap
 * @brief   colours a surface by an environment map: the reflected view ray (chrome) or the normal
 *
 * Input port 0 takes a vtkPolyData with active point normals (no texture coordinates needed).
 * Input port 1 takes the environment, a latitude/longitude (equirectangular) vtkImageData over a
 * 2D extent (1 to 4 components of any type): +Y is up, the image's centre column looks along −Z,
 * its left and right edges along +Z (the seam), its top row is the zenith (+Y) and its bottom row
 * the nadir (−Y); see txk/EnvironmentMap.h. The lookup direction of each point is
 * - REFLECTION: the view ray d = normalize(p − CameraPosition) mirrored about the unit normal n,
 *   r = d − 2(d·n)n: what a mirror at p shows the eye;
 * - NORMAL: n itself (for maps prefiltered by the normal, such as irradiance maps).
 *
 * Lookups are filtered with Texkit's sampler (FilterMethod and LodBias numbered as in
 * vtkTxkApplyTexture); u always repeats (across the seam) and v clamps (at the poles). Each point's
 * footprint is half the spread, in lat-long uv, of the lookup directions of its 1-ring (the points
 * of its triangles; polygons are fanned, strips split), with u differences taken the shorter way
 * round the seam and scaled by cos(latitude), so a curved mirror reads a mip level as blurred as
 * the directions one vertex spacing apart, and the seam and the poles do not blur. The image's
 * colour space is chosen by TextureColorSpace as in vtkTxkApplyTexture (AUTOMATIC: the reader's
 * "IsSRGB" flag, else 8-bit images are sRGB): sRGB colour is decoded before filtering, so the
 * output is linear.
 *
 * The output is the input with one more point array, OutputArrayName (default "EnvironmentColor"),
 * float, as many components as the image. A point whose lookup direction is undefined (a zero
 * normal, or, in REFLECTION mode, a point at the camera position) gets 0 in every component.
 * An input array with the output's name is replaced, and loses any role it had (with the name of
 * the input's texture coordinates or normals, the output has none).
 *
 * Bad input (no points, no normals, no image or an empty one, NaN or infinite points, normals or
 * texels, a NaN or infinite CameraPosition in REFLECTION mode, an empty OutputArrayName) gives one
 * error and an empty output. An empty piece of a distributed run is no error. When the request is
 * one piece of several the filter asks for one ghost level more, so that the footprints of a
 * piece's boundary points see their whole 1-ring, and removes those ghost cells again.
 */
#ifndef vtkTxkEnvironmentMap_h
#define vtkTxkEnvironmentMap_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkEnvironmentMap : public vtkPolyDataAlgorithm
{
public:
  static vtkTxkEnvironmentMap* New();
  vtkTypeMacro(vtkTxkEnvironmentMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    REFLECTION = 0, // the reflected view ray
    NORMAL = 1      // the normal
  };

  /// The environment image (input port 1; named as in vtkTxkSurfaceDetailFilter).
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTextureData(vtkDataObject* image) { this->SetInputData(1, image); }

  ///@{
  /// What is looked up (default REFLECTION).
  vtkSetClampMacro(Mode, int, REFLECTION, NORMAL);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /// The eye, for the view rays of REFLECTION (default (0, 0, 10)).
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  ///@}

  ///@{
  /// The filtering method, numbered as vtkTxkApplyTexture::FilterMethods (default 5, trilinear).
  vtkSetClampMacro(FilterMethod, int, 0, 8);
  vtkGetMacro(FilterMethod, int);
  ///@}

  ///@{
  /// Added to the level of detail of the mip-mapped methods (default 0; > 0 blurs: rough metal).
  vtkSetMacro(LodBias, double);
  vtkGetMacro(LodBias, double);
  ///@}

  ///@{
  /// How the image's values are read, numbered as vtkTxkApplyTexture::ColorSpaces (default 0,
  /// AUTOMATIC).
  vtkSetClampMacro(TextureColorSpace, int, 0, 3);
  vtkGetMacro(TextureColorSpace, int);
  ///@}

  ///@{
  /// The name of the output point array (default "EnvironmentColor").
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  /// How many times a mip pyramid has been made from an image (it is kept across updates).
  int GetNumberOfPyramidBuilds() const;

protected:
  vtkTxkEnvironmentMap();
  ~vtkTxkEnvironmentMap() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = REFLECTION;
  double CameraPosition[3] = { 0.0, 0.0, 10.0 };
  int FilterMethod = 5;
  double LodBias = 0.0;
  int TextureColorSpace = 0;
  char* OutputArrayName = nullptr;

  struct Cache;
  Cache* TextureCache;

private:
  vtkTxkEnvironmentMap(const vtkTxkEnvironmentMap&) = delete;
  void operator=(const vtkTxkEnvironmentMap&) = delete;
};

#endif
