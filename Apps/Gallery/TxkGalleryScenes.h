// The demo gallery's scenes. Each one fills a render window; txk-gallery writes them to PNG and
// the regression-image tests compare them with baselines, so the two can never drift apart.
#ifndef TxkGalleryScenes_h
#define TxkGalleryScenes_h

#include <string>
#include <vector>

#include "vtkSmartPointer.h"

class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;

namespace txkgallery
{

struct Scene
{
  std::string Name;        // file-name friendly, e.g. "plane-map-wuson-grid"
  std::string Description; // one line for the gallery's index
  // Adds a renderer with the scene to the window; false with a message in *error when it cannot.
  bool (*Build)(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error);
};

// The scenes of each topic (surface maps and 2D textures here; one file per topic).
std::vector<Scene> SurfaceScenes();
std::vector<Scene> AtlasScenes(); // TxkGalleryAtlasScenes.cxx
std::vector<Scene> ProceduralScenes(); // TxkGalleryProceduralScenes.cxx
std::vector<Scene> CarvingScenes(); // TxkGalleryCarvingScenes.cxx
std::vector<Scene> OpenVDBScenes(); // TxkGalleryOpenVDBScenes.cxx
std::vector<Scene> VolumeScenes(); // TxkGalleryVolumeScenes.cxx
std::vector<Scene> DetailScenes(); // TxkGalleryDetailScenes.cxx

// Every scene, in gallery order.
const std::vector<Scene>& AllScenes();

// The scene with that name, or nullptr.
const Scene* FindScene(const std::string& name);

// Shows a picture made in software (e.g. by vtkTxkTextureRenderer) pixel for pixel: a 2D image
// mapper draws it 1:1 into a window of its size, so the window holds exactly that image.
void ShowPicture(vtkRenderWindow* window, vtkImageData* picture);

// A vtkSphereSource globe (radius 0.5, with normals) with the latitude/longitude grid upright
// (v = 1 - phi/pi: B = -1, Phi0 = 180 degrees), its polar axis up (y) and the seam (theta = 0)
// facing +z; nullptr with a message in *error when the map gives no points.
vtkSmartPointer<vtkPolyData> UprightGlobe(int thetaResolution, int phiResolution, std::string* error);

// Window size every scene is rendered at.
constexpr int SceneWidth = 480;
constexpr int SceneHeight = 360;

} // namespace txkgallery

#endif
