#include "TxkGalleryScenes.h"

#include "vtkTxkImageReader.h"
#include "vtkTxkTextureMapToPlane.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"

#include <fstream>

namespace txkgallery
{
namespace
{

bool FileExists(const std::string& path)
{
  return std::ifstream(path).good();
}

// The Wuson model from Debian's assimp-testmodels, with smooth normals for shading.
vtkSmartPointer<vtkPolyData> LoadWuson(std::string* error)
{
  const std::string path = std::string(TEXKIT_ASSIMP_MODELS) + "/PLY/Wuson.ply";
  if (!FileExists(path))
  {
    *error = "mesh " + path + " is missing (install the Debian package assimp-testmodels)";
    return nullptr;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->SetFeatureAngle(60.0);
  normals->Update();
  vtkSmartPointer<vtkPolyData> mesh = normals->GetOutput();
  if (mesh->GetNumberOfPoints() == 0)
  {
    *error = "mesh " + path + " could not be read";
    return nullptr;
  }
  return mesh;
}

// A texture through Texkit's reader, sampled by the GL driver with nearest texels only: the scene
// tests texture coordinates, and nearest sampling of the same coordinates is the same on any driver.
vtkSmartPointer<vtkTexture> LoadTexture(const std::string& path, std::string* error)
{
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    *error = "texture " + path + " could not be read";
    return nullptr;
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(reader->GetOutput());
  texture->InterpolateOff();
  texture->MipmapOff();
  texture->RepeatOn();
  return texture;
}

void AddTexturedMesh(vtkRenderWindow* window, vtkPolyData* mesh, vtkTexture* texture, double azimuth,
  double elevation)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.85);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.16, 0.17, 0.2);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(azimuth);
  renderer->GetActiveCamera()->Elevation(elevation);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.4);
  window->AddRenderer(renderer);
  window->SetSize(SceneWidth, SceneHeight);
  window->SetMultiSamples(0); // multisampling differs between drivers
}

// Texture coordinates from a plane: the side (z, y) of the mesh's bounding box holds the texture once,
// so the flank shows the grid undistorted and the surfaces seen edge-on show it stretched.
bool PlaneMapWusonGrid(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  auto mesh = LoadWuson(error);
  auto texture = mesh ? LoadTexture(dataDirectory + "/Textures/uv-grid.png", error) : nullptr;
  if (!texture)
  {
    return false;
  }
  double b[6];
  mesh->GetBounds(b);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(b[0], b[2], b[4]);
  map->SetAxisI(0.0, 0.0, b[5] - b[4]);
  map->SetAxisJ(0.0, b[3] - b[2], 0.0);
  map->Update();
  AddTexturedMesh(window, map->GetPolyDataOutput(), texture, 70.0, 15.0);
  return true;
}

// Skewed, non-orthogonal axes shorter than the mesh, with a repeating photograph of wood.
bool PlaneMapWusonWood(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  (void)dataDirectory;
  auto mesh = LoadWuson(error);
  auto texture =
    mesh ? LoadTexture(std::string(TEXKIT_ASSIMP_MODELS) + "/OBJ/drkwood2.jpg", error) : nullptr;
  if (!texture)
  {
    return false;
  }
  double b[6];
  mesh->GetBounds(b);
  const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(b[0], b[2], b[4]);
  map->SetAxisI(0.2 * dx, 0.1 * dy, 0.5 * dz);
  map->SetAxisJ(0.0, 0.6 * dy, -0.15 * dz);
  map->Update();
  AddTexturedMesh(window, map->GetPolyDataOutput(), texture, -110.0, 15.0);
  return true;
}

} // namespace

const std::vector<Scene>& AllScenes()
{
  static const std::vector<Scene> scenes = {
    { "plane-map-wuson-grid", "Plane map: the side of the bounding box carries a UV grid once",
      &PlaneMapWusonGrid },
    { "plane-map-wuson-wood", "Plane map with skewed, non-orthogonal axes and a repeating wood photograph",
      &PlaneMapWusonWood },
  };
  return scenes;
}

const Scene* FindScene(const std::string& name)
{
  for (const Scene& scene : AllScenes())
  {
    if (scene.Name == name)
    {
      return &scene;
    }
  }
  return nullptr;
}

} // namespace txkgallery
