/**
 * @class   vtkTxkBumpMap
 * @brief   perturbs the point normals by a bump (height) map or a tangent-space normal map
 *
 * Each point's tangent frame dP/du, dP/dv is the area-weighted mean of the frames of its
 * triangles (polygons are fanned, strips split; triangles whose texture coordinates or positions
 * span no area are skipped). Then, with the texture on port 1 (see vtkTxkSurfaceDetailFilter):
 * - HEIGHT: Blinn's bump mapping. The height is Scale times channel 0 (height up = outwards); its
 *   derivatives h_u, h_v are central differences of filtered lookups at the point's footprint, and
 *   n' = normalize(n + (h_u·(n × dP/dv) − h_v·(n × dP/du)) / ((dP/du × dP/dv)·n)), the exact normal
 *   of the displaced surface for a plane (see txk/SurfaceDetail.h).
 * - NORMAL_MAP: a tangent-space normal map: RGB in [0, 1] (data, not sRGB) decoded to 2·c − 1,
 *   renormalized and mapped by the orthonormal frame T = dP/du made perpendicular to n
 *   (Gram-Schmidt), B = ±n × T (minus for a mirrored uv layout), N = n. Scale is not used.
 * The output is the input with its active point normals replaced by a float array "Normals" of
 * unit normals. Points with no frame (only degenerate triangles, or none) keep their normal
 * (normalized); a zero input normal stays (0, 0, 0). The per-point frames are means over each
 * point's triangles: on a sphere of 64 x 32 facets a ramp's bump tilt is within 0.3 % of the
 * analytic one and the frame leans sideways by up to 4.03 % of the tilt (2.03 % at 128 x 64;
 * measured by the test RampOnASphereTiltsAlongTheMeridian, against the analytic normal at each
 * vertex; other references, e.g. the facets' own normals, give other figures).
 * An 8-bit normal map cannot hold 0.5 exactly: its "flat" texel (128, 128, 255) tilts by 0.32°.
 */
#ifndef vtkTxkBumpMap_h
#define vtkTxkBumpMap_h

#include "vtkTxkFiltersTextureModule.h"
#include "vtkTxkSurfaceDetailFilter.h"

class VTKTXKFILTERSTEXTURE_EXPORT vtkTxkBumpMap : public vtkTxkSurfaceDetailFilter
{
public:
  static vtkTxkBumpMap* New();
  vtkTypeMacro(vtkTxkBumpMap, vtkTxkSurfaceDetailFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    HEIGHT = 0,    // the texture is a height (bump) map
    NORMAL_MAP = 1 // the texture is a tangent-space normal map
  };

  ///@{
  /// What the texture holds (default HEIGHT).
  vtkSetClampMacro(Mode, int, HEIGHT, NORMAL_MAP);
  vtkGetMacro(Mode, int);
  ///@}

protected:
  vtkTxkBumpMap() = default;
  ~vtkTxkBumpMap() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = HEIGHT;

private:
  vtkTxkBumpMap(const vtkTxkBumpMap&) = delete;
  void operator=(const vtkTxkBumpMap&) = delete;
};

#endif
