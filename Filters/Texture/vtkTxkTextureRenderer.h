/**
 * @class   vtkTxkTextureRenderer
 * @brief   a software renderer whose every pixel is textured by Texkit's sampler
 *
 * Renders a picture (vtkImageData of OutputSize, 4-component RGBA point scalars, row 0 at the
 * bottom) seen by a pinhole camera (CameraPosition, CameraFocalPoint, CameraViewUp and the vertical
 * ViewAngle in degrees, as vtkCamera has them). Each pixel's texture value comes from the Texkit
 * sampler at the uv seen through the pixel centre, with that pixel's exact screen-space derivatives
 * dUV/dx and dUV/dy as the footprint, so the filtering methods can be compared on one picture. There
 * is one sample per pixel and no other anti-aliasing: the image is the same on any machine.
 *
 * Geometry (GeometryMode):
 * - MESH: input port 0, a vtkPolyData with texture coordinates (polygons are fanned into triangles,
 *   strips split). Triangles are rasterised with a z-buffer; uv (and point normals) are
 *   interpolated perspective-correctly, and the derivatives are those of that rational function at
 *   the pixel centre. Triangles reaching behind the camera are left out.
 * - INFINITE_PLANE: the plane y = 0 repeated forever, uv = (x, z) / PlaneTileSize; rays are
 *   intersected analytically and the derivatives come from ray differentials. Input port 0 is not
 *   needed. Rays that miss (the sky) get the background.
 *
 * Input port 1 is the texture (vtkImageData as vtkTxkApplyTexture takes it), or PyramidFileName
 * names a mip-mapped file whose stored levels are used as they are (as in vtkTxkApplyTexture).
 *
 * The surface is SurfaceColor (linear RGBA, default white) lit by Shading: NO_SHADING, FLAT (face
 * normals) or LAMBERT (point normals when the mesh has them), a two-sided light at the camera with
 * Ambient; the lit colour is the fragment colour the texel is applied to with ApplicationMode, the
 * OpenGL texture-environment equations numbered as in vtkTxkApplyTexture (default MODULATE; DECAL,
 * BLEND with BlendColor, ADD; APPLY_NONE shows the filtered texel unlit). OutputEncoding SRGB_8BIT
 * (default) gives unsigned char for display, LINEAR_FLOAT float linear values. Background is linear
 * RGBA.
 *
 * Bad input (no texture or a bad one, a bad pyramid file, a mesh without texture coordinates in
 * MESH mode, a degenerate camera or one whose focal point is too far away to subtract, an
 * OutputSize below 1 x 1 or too large to count or allocate, a NaN or infinite CameraPosition,
 * CameraFocalPoint, CameraViewUp, ViewAngle, Ambient, Background, BorderColor, LodBias,
 * SurfaceColor, BlendColor or, in INFINITE_PLANE mode, PlaneTileSize) gives one error message and
 * an empty output. A camera may be as far away as the doubles allow.
 */
#ifndef vtkTxkTextureRenderer_h
#define vtkTxkTextureRenderer_h

#include "vtkImageAlgorithm.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkTextureRenderer : public vtkImageAlgorithm
{
public:
  static vtkTxkTextureRenderer* New();
  vtkTypeMacro(vtkTxkTextureRenderer, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The texture image (input port 1); the mesh is input port 0.
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTextureData(vtkDataObject* image) { this->SetInputData(1, image); }

  enum GeometryModes
  {
    MESH = 0,
    INFINITE_PLANE = 1
  };
  enum ShadingModes
  {
    NO_SHADING = 0,
    FLAT = 1,
    LAMBERT = 2
  };

  ///@{
  /// What is rendered (default MESH).
  vtkSetClampMacro(GeometryMode, int, MESH, INFINITE_PLANE);
  vtkGetMacro(GeometryMode, int);
  ///@}

  ///@{
  /// Picture size in pixels (default 512 x 512; both at least 1).
  vtkSetVector2Macro(OutputSize, int);
  vtkGetVector2Macro(OutputSize, int);
  ///@}

  ///@{
  /// The camera, as vtkCamera describes it (defaults: at 0 0 1 looking at 0 0 0, up 0 1 0, 30°).
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetClampMacro(ViewAngle, double, 0.01, 179.0);
  vtkGetMacro(ViewAngle, double);
  ///@}

  ///@{
  /// INFINITE_PLANE: world units per texture repeat (default 1).
  vtkSetMacro(PlaneTileSize, double);
  vtkGetMacro(PlaneTileSize, double);
  ///@}

  ///@{
  /// Shading (default LAMBERT) and its ambient term (default 0.25).
  vtkSetClampMacro(Shading, int, NO_SHADING, LAMBERT);
  vtkGetMacro(Shading, int);
  vtkSetClampMacro(Ambient, double, 0.0, 1.0);
  vtkGetMacro(Ambient, double);
  ///@}

  ///@{
  /// Linear RGBA of pixels that see nothing (default 0.02 0.02 0.03 1).
  vtkSetVector4Macro(Background, double);
  vtkGetVector4Macro(Background, double);
  ///@}

  ///@{
  /// Sampler settings, numbered and meant as in vtkTxkApplyTexture (defaults TRILINEAR, REPEAT,
  /// border 0 0 0 0, bias 0, anisotropy 16, rule 0, AUTOMATIC colour space).
  vtkSetClampMacro(FilterMethod, int, 0, 8);
  vtkGetMacro(FilterMethod, int);
  vtkSetClampMacro(WrapU, int, 0, 3);
  vtkGetMacro(WrapU, int);
  vtkSetClampMacro(WrapV, int, 0, 3);
  vtkGetMacro(WrapV, int);
  vtkSetVector4Macro(BorderColor, double);
  vtkGetVector4Macro(BorderColor, double);
  vtkSetMacro(LodBias, double);
  vtkGetMacro(LodBias, double);
  vtkSetClampMacro(MaxAnisotropy, int, 1, 1024);
  vtkGetMacro(MaxAnisotropy, int);
  vtkSetClampMacro(LodRule, int, 0, 4);
  vtkGetMacro(LodRule, int);
  ///@}

  ///@{
  /// Weights of the anisotropic method's probes: 0 box (default), 1 Gaussian (see vtkTxkApplyTexture).
  vtkSetClampMacro(ProbeWeights, int, 0, 1);
  vtkGetMacro(ProbeWeights, int);
  vtkSetClampMacro(TextureColorSpace, int, 0, 3);
  vtkGetMacro(TextureColorSpace, int);
  ///@}

  ///@{
  /// How the texel meets the lit surface colour, numbered as vtkTxkApplyTexture::ApplicationModes
  /// (default 2, MODULATE), the surface colour (linear RGBA, default 1 1 1 1) and the constant
  /// colour of BLEND (default 1 1 1).
  vtkSetClampMacro(ApplicationMode, int, 0, 4);
  vtkGetMacro(ApplicationMode, int);
  vtkSetVector4Macro(SurfaceColor, double);
  vtkGetVector4Macro(SurfaceColor, double);
  vtkSetVector3Macro(BlendColor, double);
  vtkGetVector3Macro(BlendColor, double);
  ///@}

  ///@{
  /// A mip-mapped file whose stored levels are the texture's pyramid (default empty: build it from
  /// the image on port 1).
  vtkSetStringMacro(PyramidFileName);
  vtkGetStringMacro(PyramidFileName);
  ///@}

  ///@{
  /// MESH: the texture-coordinate point array (default empty: the active TCoords).
  vtkSetStringMacro(TCoordsArrayName);
  vtkGetStringMacro(TCoordsArrayName);
  ///@}

  ///@{
  /// Storage of the picture: 0 = float linear RGBA, 1 = sRGB-encoded unsigned char RGBA (default).
  vtkSetClampMacro(OutputEncoding, int, 0, 1);
  vtkGetMacro(OutputEncoding, int);
  ///@}

  /// How many times a mip pyramid has been made from a texture image (it is kept across updates).
  int GetNumberOfPyramidBuilds() const;

protected:
  vtkTxkTextureRenderer();
  ~vtkTxkTextureRenderer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int GeometryMode = MESH;
  int OutputSize[2] = { 512, 512 };
  double CameraPosition[3] = { 0.0, 0.0, 1.0 };
  double CameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double CameraViewUp[3] = { 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0;
  double PlaneTileSize = 1.0;
  int Shading = LAMBERT;
  double Ambient = 0.25;
  double Background[4] = { 0.02, 0.02, 0.03, 1.0 };
  int FilterMethod = 5;
  int WrapU = 1;
  int WrapV = 1;
  double BorderColor[4] = { 0.0, 0.0, 0.0, 0.0 };
  double LodBias = 0.0;
  int MaxAnisotropy = 16;
  int LodRule = 0;
  int ProbeWeights = 0;
  int TextureColorSpace = 0;
  int ApplicationMode = 2;
  double SurfaceColor[4] = { 1.0, 1.0, 1.0, 1.0 };
  double BlendColor[3] = { 1.0, 1.0, 1.0 };
  char* PyramidFileName = nullptr;
  char* TCoordsArrayName = nullptr;
  int OutputEncoding = 1;

private:
  vtkTxkTextureRenderer(const vtkTxkTextureRenderer&) = delete;
  void operator=(const vtkTxkTextureRenderer&) = delete;

  struct Cache;
  Cache* TextureCache;
};

#endif
