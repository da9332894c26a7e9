/**
 * @class   vtkTxkApplyTexture
 * @brief   samples a 2D image texture at every point (or cell) of a dataset with Texkit's filtering
 *
 * Input port 0 takes any vtkDataSet with texture coordinates (the active TCoords, or the point array
 * named TCoordsArrayName; 2 or 3 components, the first two are u and v). Input port 1 takes the
 * texture: a vtkImageData with 1 to 4 component point scalars of any type over a 2D extent, such as
 * the output of vtkTxkImageReader (x and y are u and v, so a 1 x N image is a column; an image in
 * the xz or yz plane has z as v). Its colour space comes from the reader's "IsSRGB" flag
 * (TextureColorSpace = AUTOMATIC) or is set: sRGB colour is linearised before filtering, DATA images
 * (height or normal maps) never are.
 *
 * The output is a shallow copy of the input with one more array, OutputArrayName (default
 * "TextureColor"): point data, or cell data sampled at the mean uv of each cell's points when
 * OutputAssociation is CELLS. With ApplicationMode NONE it holds the filtered texel (float, as many
 * components as the texture); otherwise the RGBA of the texture applied to the surface colour (the
 * point array SurfaceColorArrayName, or the constant SurfaceColor) with the OpenGL fixed-function
 * equations of DECAL, MODULATE, BLEND (with BlendColor) or ADD. OutputEncoding SRGB_8BIT stores
 * unsigned char for display, colour channels sRGB-encoded (DATA textures are quantised only).
 * An input array with the output's name is replaced, and loses any role it had (with the name of
 * the input's texture coordinates or normals, the output has none).
 *
 * The mip-mapped methods need a footprint, the texture-coordinate derivatives of one sample:
 * - FOOTPRINT_NONE: none (level 0 everywhere);
 * - FOOTPRINT_DERIVATIVE_ARRAYS: the 2-component point arrays DUVDXArrayName and DUVDYArrayName;
 * - FOOTPRINT_JACOBIAN: the mapping's 6-component point array "TCoordsJacobian" (du/dx du/dy du/dz
 *   dv/dx dv/dy dv/dz, written by the Texkit mappings with ComputeJacobian on) applied to two
 *   orthogonal tangent vectors of length SampleSpacing (world units per sample); the tangent plane
 *   is ⟂ to the point normals when there are some, else the one spanned by the gradients of u and v
 *   (any magnitude; as for derivative arrays, NaN entries count as 0 and infinite ones give the
 *   coarsest level);
 * - FOOTPRINT_MESH: the uv extent of each point's 1-ring (the points of its cells), divided by the
 *   ring's world size (twice the mean distance to its neighbours) and multiplied by SampleSpacing
 *   (SampleSpacing <= 0: the mean neighbour distance, one sample per vertex). When the request
 *   is one piece of several (pvbatch with MPI), the filter asks its input for one ghost level more,
 *   so that a point on a piece boundary gets its whole 1-ring as in a serial run, and removes
 *   those ghost cells from a vtkPolyData or vtkUnstructuredGrid output asked for none. An input
 *   that cannot make ghost cells needs a Ghost Cells Generator upstream.
 * Cell samples use the mean of their points' footprints.
 *
 * The texture's mip pyramid is made once and kept while the image is unchanged (same object, same
 * MTime, same colour space); its levels are built when first sampled. When PyramidFileName is set,
 * the pyramid is instead the one stored in that mip-mapped file (a tiled .tx or OpenEXR file from
 * OpenImageIO's maketx or oiiotool -otex), read level by level with vtkTxkImageReader (colour
 * space from its "oiio:ColorSpace" as the reader decides, unless TextureColorSpace says otherwise),
 * and input port 1 is not used. The output's field data reports "TextureLevels",
 * "TextureLevelsBuilt", "TextureMemoryBytes" and "TexturePyramidSource" ("built" or "file", with
 * "TexturePyramidFile").
 *
 * Texture coordinates that are NaN give the border colour. Missing texture coordinates or texture,
 * arrays of the wrong size, a texture that is not a 2D image of finite values, a pyramid file that
 * is missing, not mip-mapped or whose level sizes do not halve, or a non-positive SampleSpacing with
 * the Jacobian give one error message and an empty output.
 */
#ifndef vtkTxkApplyTexture_h
#define vtkTxkApplyTexture_h

#include "vtkDataSetAlgorithm.h"
#include "vtkTxkFiltersTextureModule.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkApplyTexture : public vtkDataSetAlgorithm
{
public:
  static vtkTxkApplyTexture* New();
  vtkTypeMacro(vtkTxkApplyTexture, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The texture image (input port 1).
  void SetTextureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTextureData(vtkDataObject* image) { this->SetInputData(1, image); }

  /// Filtering methods, numbered as txk::FilterMethod.
  enum FilterMethods
  {
    POINT = 0,
    BILINEAR = 1,
    MIP_NEAREST_LEVEL_POINT = 2,    // lecture option 1
    MIP_BOTH_LEVELS_POINT = 3,      // option 2
    MIP_NEAREST_LEVEL_BILINEAR = 4, // option 3
    TRILINEAR = 5,                  // option 4
    ANISOTROPIC = 6,
    EWA = 7,
    AREA = 8
  };

  /// Wrap modes, numbered as txk::WrapMode.
  enum WrapModes
  {
    CLAMP = 0,
    REPEAT = 1,
    MIRROR = 2,
    BORDER = 3
  };

  enum ApplicationModes
  {
    APPLY_NONE = 0, // the filtered texel itself
    DECAL = 1,
    MODULATE = 2,
    BLEND = 3,
    ADD = 4
  };

  enum ColorSpaces
  {
    AUTOMATIC = 0,
    SRGB = 1,
    LINEAR = 2,
    DATA = 3
  };

  enum OutputEncodings
  {
    LINEAR_FLOAT = 0,
    SRGB_8BIT = 1
  };

  enum FootprintSources
  {
    FOOTPRINT_NONE = 0,
    FOOTPRINT_DERIVATIVE_ARRAYS = 1,
    FOOTPRINT_JACOBIAN = 2,
    FOOTPRINT_MESH = 3
  };

  enum Associations
  {
    POINTS = 0,
    CELLS = 1
  };

  ///@{
  /// The filtering method (default TRILINEAR).
  vtkSetClampMacro(FilterMethod, int, POINT, AREA);
  vtkGetMacro(FilterMethod, int);
  ///@}

  ///@{
  /// What happens outside [0, 1] in u and in v (default REPEAT).
  vtkSetClampMacro(WrapU, int, CLAMP, BORDER);
  vtkGetMacro(WrapU, int);
  vtkSetClampMacro(WrapV, int, CLAMP, BORDER);
  vtkGetMacro(WrapV, int);
  ///@}

  ///@{
  /// The colour of the BORDER wrap mode and of NaN texture coordinates (default 0 0 0 0), in the
  /// texture's filtering space (linear light for colour).
  vtkSetVector4Macro(BorderColor, double);
  vtkGetVector4Macro(BorderColor, double);
  ///@}

  ///@{
  /// Added to the level of detail (default 0): positive blurs, negative sharpens.
  vtkSetMacro(LodBias, double);
  vtkGetMacro(LodBias, double);
  ///@}

  ///@{
  /// Largest ratio of the footprint's axes ANISOTROPIC and EWA honour (default 16).
  vtkSetClampMacro(MaxAnisotropy, int, 1, 1024);
  vtkGetMacro(MaxAnisotropy, int);
  ///@}

  /// Level-of-detail rules of the isotropic mip methods, numbered as txk::LodRule.
  enum LodRules
  {
    LOD_LECTURE_MAX_AXIS = 0, // max(|ex|, |ey|), as OpenGL
    LOD_MAJOR_AXIS = 1,       // the footprint ellipse's major axis
    LOD_AREA_ROOT = 2,        // sqrt(|det J|)
    LOD_LECTURE_WIDTH_BLEND = 3, // the lecture's d, levels lerped linearly in d
    LOD_AXIS_WIDTH_BLEND = 4  // largest |derivative component|, lerped linearly in d (as OIIO)
  };

  ///@{
  /// The level-of-detail rule (default LOD_LECTURE_MAX_AXIS).
  vtkSetClampMacro(LodRule, int, LOD_LECTURE_MAX_AXIS, LOD_AXIS_WIDTH_BLEND);
  vtkGetMacro(LodRule, int);
  ///@}

  /// Weights of the ANISOTROPIC method's probes, numbered as txk::ProbeWeighting.
  enum ProbeWeightings
  {
    PROBES_BOX = 0,     // equal weights over the footprint: best against a box-filtered pixel
    PROBES_GAUSSIAN = 1 // Gaussian weights of the box's variance: best against a Gaussian pixel filter
  };

  ///@{
  /// How the ANISOTROPIC method weights its probes (default PROBES_BOX).
  vtkSetClampMacro(ProbeWeights, int, PROBES_BOX, PROBES_GAUSSIAN);
  vtkGetMacro(ProbeWeights, int);
  ///@}

  ///@{
  /// How the texel meets the surface colour (default APPLY_NONE: the texel itself).
  vtkSetClampMacro(ApplicationMode, int, APPLY_NONE, ADD);
  vtkGetMacro(ApplicationMode, int);
  ///@}

  ///@{
  /// The constant colour of BLEND (default 1 1 1).
  vtkSetVector3Macro(BlendColor, double);
  vtkGetVector3Macro(BlendColor, double);
  ///@}

  ///@{
  /// The surface colour (RGBA, linear; default 1 1 1 1) used when SurfaceColorArrayName is not set.
  vtkSetVector4Macro(SurfaceColor, double);
  vtkGetVector4Macro(SurfaceColor, double);
  ///@}

  ///@{
  /// A point array with the surface colour (1 to 4 components: grey, grey+alpha, RGB, RGBA; unsigned
  /// char is read as sRGB-encoded 0..255, other types as linear values). Empty: SurfaceColor.
  vtkSetStringMacro(SurfaceColorArrayName);
  vtkGetStringMacro(SurfaceColorArrayName);
  ///@}

  ///@{
  /// How to read the texture's values (default AUTOMATIC: the "IsSRGB" field-data flag).
  vtkSetClampMacro(TextureColorSpace, int, AUTOMATIC, DATA);
  vtkGetMacro(TextureColorSpace, int);
  ///@}

  ///@{
  /// A mip-mapped file whose stored levels are the texture's pyramid instead of one built from the
  /// image on port 1 (default empty: build it).
  vtkSetStringMacro(PyramidFileName);
  vtkGetStringMacro(PyramidFileName);
  ///@}

  ///@{
  /// Storage of the output array: LINEAR_FLOAT (default) or SRGB_8BIT.
  vtkSetClampMacro(OutputEncoding, int, LINEAR_FLOAT, SRGB_8BIT);
  vtkGetMacro(OutputEncoding, int);
  ///@}

  ///@{
  /// Where the footprint comes from (default FOOTPRINT_NONE).
  vtkSetClampMacro(FootprintSource, int, FOOTPRINT_NONE, FOOTPRINT_MESH);
  vtkGetMacro(FootprintSource, int);
  ///@}

  ///@{
  /// Names of the 2-component point arrays dUV/dx and dUV/dy (FOOTPRINT_DERIVATIVE_ARRAYS;
  /// defaults "dUVdx" and "dUVdy").
  vtkSetStringMacro(DUVDXArrayName);
  vtkGetStringMacro(DUVDXArrayName);
  vtkSetStringMacro(DUVDYArrayName);
  vtkGetStringMacro(DUVDYArrayName);
  ///@}

  ///@{
  /// Name of the Jacobian point array (FOOTPRINT_JACOBIAN; default "TCoordsJacobian").
  vtkSetStringMacro(JacobianArrayName);
  vtkGetStringMacro(JacobianArrayName);
  ///@}

  ///@{
  /// World units between two samples (FOOTPRINT_JACOBIAN and FOOTPRINT_MESH; default 0).
  vtkSetMacro(SampleSpacing, double);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /// The texture-coordinate point array (default empty: the active TCoords).
  vtkSetStringMacro(TCoordsArrayName);
  vtkGetStringMacro(TCoordsArrayName);
  ///@}

  ///@{
  /// Name of the output array (default "TextureColor").
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  ///@{
  /// Sample at the points (POINTS, default) or at the cells (CELLS).
  vtkSetClampMacro(OutputAssociation, int, POINTS, CELLS);
  vtkGetMacro(OutputAssociation, int);
  ///@}

  /// How many times a mip pyramid has been made from a texture image (it is kept across updates).
  int GetNumberOfPyramidBuilds() const;

protected:
  vtkTxkApplyTexture();
  ~vtkTxkApplyTexture() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// No input or a non-dataset one gets an empty output, so the executive names the problem.
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int FilterMethod = TRILINEAR;
  int WrapU = REPEAT;
  int WrapV = REPEAT;
  double BorderColor[4] = { 0.0, 0.0, 0.0, 0.0 };
  double LodBias = 0.0;
  int MaxAnisotropy = 16;
  int LodRule = 0;
  int ProbeWeights = 0;
  int ApplicationMode = APPLY_NONE;
  double BlendColor[3] = { 1.0, 1.0, 1.0 };
  double SurfaceColor[4] = { 1.0, 1.0, 1.0, 1.0 };
  char* SurfaceColorArrayName = nullptr;
  int TextureColorSpace = AUTOMATIC;
  char* PyramidFileName = nullptr;
  int OutputEncoding = LINEAR_FLOAT;
  int FootprintSource = FOOTPRINT_NONE;
  char* DUVDXArrayName = nullptr;
  char* DUVDYArrayName = nullptr;
  char* JacobianArrayName = nullptr;
  double SampleSpacing = 0.0;
  char* TCoordsArrayName = nullptr;
  char* OutputArrayName = nullptr;
  int OutputAssociation = POINTS;

private:
  vtkTxkApplyTexture(const vtkTxkApplyTexture&) = delete;
  void operator=(const vtkTxkApplyTexture&) = delete;

  struct Cache;
  Cache* TextureCache;
};

#endif
