#include "TxkGalleryScenes.h"

#include "vtkTxkImageReader.h"
#include "vtkTxkTextureMapToPlane.h"
#include "vtkTxkApplyTexture.h"
#include "vtkTxkTextureRenderer.h"
#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToSphere.h"
#include "vtkTxkTwoStageTextureMap.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkImageMapper.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkFloatArray.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"

#include <cmath>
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

// An image through Texkit's reader, or nullptr with a message.
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path, std::string* error)
{
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    *error = "texture " + path + " could not be read";
    return nullptr;
  }
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  return image;
}

// A texture through Texkit's reader, sampled by the GL driver with nearest texels only: the scene
// tests texture coordinates, and nearest sampling of the same coordinates is the same on any driver.
vtkSmartPointer<vtkTexture> LoadTexture(const std::string& path, std::string* error)
{
  auto image = ReadImage(path, error);
  if (!image)
  {
    return nullptr;
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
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
vtkSmartPointer<vtkPolyData> MapOnceOntoFlank(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(b[0], b[2], b[4]);
  map->SetAxisI(0.0, 0.0, b[5] - b[4]);
  map->SetAxisJ(0.0, b[3] - b[2], 0.0);
  map->Update();
  vtkSmartPointer<vtkPolyData> mapped = map->GetPolyDataOutput();
  return mapped;
}

bool PlaneMapWusonGrid(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  auto mesh = LoadWuson(error);
  auto texture = mesh ? LoadTexture(dataDirectory + "/Textures/uv-grid.png", error) : nullptr;
  if (!texture)
  {
    return false;
  }
  AddTexturedMesh(window, MapOnceOntoFlank(mesh), texture, 70.0, 15.0);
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

// ---- cylinder and sphere maps, seen where a seam or a pole artefact would show ----

// Points the scene's camera from direction (x, y, z) towards the mesh, with the given view-up.
void LookFrom(vtkRenderWindow* window, double x, double y, double z, double upX, double upY, double upZ,
  double zoom)
{
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(x, y, z);
  camera->SetViewUp(upX, upY, upZ);
  renderer->ResetCamera();
  camera->Zoom(zoom);
}

// The gallery's 48 x 24 globe (UprightGlobe).
vtkSmartPointer<vtkPolyData> LatLongGlobe(std::string* error)
{
  return UprightGlobe(48, 24, error);
}

// A closed cylinder about y (radius 0.6, from y = -1 to 1) whose caps are fans around a centre
// point on the axis, with the grid once around and the seam at +z. v runs from 0 at y = -1.1 to 1
// at y = 1.1, so the caps sit inside the texture rather than on its wrapping edge v = 0 = 1.
vtkSmartPointer<vtkPolyData> LatLongCan(std::string* error)
{
  constexpr int sides = 48;
  constexpr double radius = 0.6, pi = 3.14159265358979323846;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  for (int k = 0; k < sides; ++k)
  {
    const double angle = 2.0 * pi * k / sides;
    points->InsertNextPoint(radius * std::sin(angle), -1.0, radius * std::cos(angle));
    points->InsertNextPoint(radius * std::sin(angle), 1.0, radius * std::cos(angle));
  }
  const vtkIdType bottom = points->InsertNextPoint(0.0, -1.0, 0.0);
  const vtkIdType top = points->InsertNextPoint(0.0, 1.0, 0.0);
  for (vtkIdType k = 0; k < sides; ++k)
  {
    const vtkIdType next = (k + 1) % sides;
    const vtkIdType quad[4] = { 2 * k, 2 * next, 2 * next + 1, 2 * k + 1 };
    const vtkIdType low[3] = { bottom, 2 * next, 2 * k };
    const vtkIdType high[3] = { top, 2 * k + 1, 2 * next + 1 };
    polys->InsertNextCell(4, quad);
    polys->InsertNextCell(3, low);
    polys->InsertNextCell(3, high);
  }
  vtkNew<vtkPolyData> can;
  can->SetPoints(points);
  can->SetPolys(polys);
  vtkNew<vtkPolyDataNormals> normals; // sharp rims: their points are split, each side shaded flat
  normals->SetInputData(can);
  normals->SetFeatureAngle(60.0);
  vtkNew<vtkTxkTextureMapToCylinder> map;
  map->SetInputConnection(normals->GetOutputPort());
  map->AutomaticFrameOff();
  map->SetBase(0.0, -1.1, 0.0);
  map->SetAxis(0.0, 1.0, 0.0);
  map->SetReferenceDirection(0.0, 0.0, 1.0);
  map->SetHeight(2.2);
  map->Update();
  vtkSmartPointer<vtkPolyData> mapped = map->GetPolyDataOutput();
  if (mapped->GetNumberOfPoints() == 0)
  {
    *error = "the cylinder map produced no output";
    return nullptr;
  }
  return mapped;
}

using MeshMaker = vtkSmartPointer<vtkPolyData> (*)(std::string*);

bool LatLongScene(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error,
  MeshMaker make, const double eye[3], const double up[3], double zoom)
{
  auto mesh = make(error);
  auto texture = mesh ? LoadTexture(dataDirectory + "/Textures/latlong-grid.png", error) : nullptr;
  if (!texture)
  {
    return false;
  }
  AddTexturedMesh(window, mesh, texture, 0.0, 0.0);
  LookFrom(window, eye[0], eye[1], eye[2], up[0], up[1], up[2], zoom);
  return true;
}

// The seam (u = 0 = 1) runs down the middle of the view: the grid must continue across it.
bool SphereMapSeam(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  const double eye[3] = { 0.0, 0.35, 1.0 }, up[3] = { 0.0, 1.0, 0.0 };
  return LatLongScene(window, dataDirectory, error, &LatLongGlobe, eye, up, 1.3);
}

// Looking down on the north pole, the seam running from it towards the viewer: the meridians must
// meet in one point and the pole triangles must not fan out into a colour smear.
bool SphereMapPole(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  const double eye[3] = { 0.0, 1.0, 0.25 }, up[3] = { 0.0, 0.0, -1.0 };
  return LatLongScene(window, dataDirectory, error, &LatLongGlobe, eye, up, 1.3);
}

bool CylinderMapSeam(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  const double eye[3] = { 0.0, 0.3, 1.0 }, up[3] = { 0.0, 1.0, 0.0 };
  return LatLongScene(window, dataDirectory, error, &LatLongCan, eye, up, 1.0);
}

// From above: the top cap's fan centre lies on the axis, where theta is undefined; each fan
// triangle gets its own centre, so the cap shows a clean colour wheel.
bool CylinderMapTop(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  const double eye[3] = { 0.0, 1.0, 0.55 }, up[3] = { 0.0, 0.0, -1.0 };
  return LatLongScene(window, dataDirectory, error, &LatLongCan, eye, up, 1.0);
}

// Where AddTexturedMesh's camera will stand for these angles, so that a reflection map can be
// computed for the very view the scene shows.
void CameraPositionFor(vtkPolyData* mesh, double azimuth, double elevation, double position[3])
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(azimuth);
  renderer->GetActiveCamera()->Elevation(elevation);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->GetPosition(position);
}

// Two-stage map of the Wuson with an automatically placed intermediate surface around it.
bool TwoStageWuson(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error,
  int surface, int projection, double azimuth, double elevation)
{
  auto mesh = LoadWuson(error);
  auto texture = mesh ? LoadTexture(dataDirectory + "/Textures/uv-grid.png", error) : nullptr;
  if (!texture)
  {
    return false;
  }
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputData(mesh);
  map->SetIntermediateSurface(surface);
  map->SetProjection(projection);
  map->SetCentroidMode(vtkTxkTwoStageTextureMap::BOUNDING_BOX);
  double eye[3];
  CameraPositionFor(mesh, azimuth, elevation, eye);
  map->SetViewPoint(eye);
  map->Update();
  vtkPolyData* out = map->GetPolyDataOutput();
  if (!out || out->GetNumberOfPoints() == 0)
  {
    *error = "the two-stage texture map failed";
    return false;
  }
  AddTexturedMesh(window, out, texture, azimuth, elevation);
  return true;
}

// Cylinder around the long axis, reached along the mesh's own normals: flanks facing sideways get
// the grid like a cylinder map, while the legs, snout and ears, whose normals run along the axis,
// pick up stretched pieces from far along the cylinder.
bool TwoStageWusonObjectNormal(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  return TwoStageWuson(window, dataDirectory, error, vtkTxkTwoStageTextureMap::CYLINDER,
    vtkTxkTwoStageTextureMap::OBJECT_NORMAL, 70.0, 15.0);
}

// Box around the Wuson, reached along its own normals (a cube map onto the 3x2 atlas): each cell
// takes one face's tile, so the UV grid's colours change cleanly where the body turns past a box
// edge, without strips smeared across the atlas.
bool TwoStageWusonBox(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  return TwoStageWuson(window, dataDirectory, error, vtkTxkTwoStageTextureMap::BOX,
    vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL, 70.0, 15.0);
}

// Cylinder around the long axis, reached along its own (radial) normals: the plain cylinder map.
bool TwoStageWusonIntermediateNormal(
  vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  return TwoStageWuson(window, dataDirectory, error, vtkTxkTwoStageTextureMap::CYLINDER,
    vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL, 70.0, 15.0);
}

// Cylinder around the long axis, reached along rays from the bounding-box centre: the body looks
// like the cylinder map, but towards the head and tail the rays run nearly along the axis and meet
// the (unbounded) cylinder far away, so v grows fast and the grid repeats densely there.
bool TwoStageWusonCentroidRay(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  return TwoStageWuson(window, dataDirectory, error, vtkTxkTwoStageTextureMap::CYLINDER,
    vtkTxkTwoStageTextureMap::CENTROID_RAY, 70.0, 15.0);
}

// Sphere around the mesh as an environment: the view ray from the camera reflected about the
// normal picks the texel, so the grid swims over the curved surface like a mirror image.
bool TwoStageWusonReflectedRay(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error)
{
  return TwoStageWuson(window, dataDirectory, error, vtkTxkTwoStageTextureMap::SPHERE,
    vtkTxkTwoStageTextureMap::REFLECTED_RAY, 70.0, 15.0);
}

// ---- 2D image textures filtered by Texkit (vtkTxkTextureRenderer, software rendered) ----


// The classic benchmark: an infinitely repeating 1024 x 1024 checkerboard of 16 x 16 squares
// (64 texels each, one repeat per 4 world units) seen from 1 unit above the plane, pitched down
// 10 degrees, with a 60 degree field of view, 512 x 512 pixels, no shading.
constexpr int CheckerTexels = 1024;
constexpr int CheckerSquares = 16;

vtkSmartPointer<vtkImageData> CheckerboardTexture()
{
  static vtkSmartPointer<vtkImageData> texture; // made once per program: 1 M texels
  if (!texture)
  {
    texture = vtkSmartPointer<vtkImageData>::New();
    texture->SetDimensions(CheckerTexels, CheckerTexels, 1);
    vtkNew<vtkUnsignedCharArray> texels;
    texels->SetNumberOfTuples(CheckerTexels * CheckerTexels);
    const int square = CheckerTexels / CheckerSquares;
    for (int y = 0; y < CheckerTexels; ++y)
    {
      for (int x = 0; x < CheckerTexels; ++x)
      {
        texels->SetValue(y * CheckerTexels + x, (x / square + y / square) % 2 ? 255 : 0);
      }
    }
    texture->GetPointData()->SetScalars(texels);
  }
  return texture;
}

bool GrazingCheckerboard(vtkRenderWindow* window, int filterMethod)
{
  const double pitch = vtkMath::RadiansFromDegrees(-10.0);
  vtkNew<vtkTxkTextureRenderer> renderer;
  renderer->SetGeometryMode(vtkTxkTextureRenderer::INFINITE_PLANE);
  renderer->SetTextureData(CheckerboardTexture());
  renderer->SetTextureColorSpace(vtkTxkApplyTexture::SRGB);
  renderer->SetOutputSize(512, 512);
  renderer->SetCameraPosition(0.0, 1.0, 0.0);
  renderer->SetCameraFocalPoint(0.0, 1.0 + std::sin(pitch), -std::cos(pitch));
  renderer->SetCameraViewUp(0.0, 1.0, 0.0);
  renderer->SetViewAngle(60.0);
  renderer->SetPlaneTileSize(4.0);
  renderer->SetShading(vtkTxkTextureRenderer::NO_SHADING);
  renderer->SetBackground(0.30, 0.45, 0.75, 1.0);
  renderer->SetFilterMethod(filterMethod);
  renderer->SetMaxAnisotropy(16);
  renderer->Update();
  ShowPicture(window, renderer->GetOutput());
  return true;
}

bool CheckerPoint(vtkRenderWindow* w, const std::string&, std::string*)
{
  return GrazingCheckerboard(w, vtkTxkApplyTexture::POINT);
}
bool CheckerBilinear(vtkRenderWindow* w, const std::string&, std::string*)
{
  return GrazingCheckerboard(w, vtkTxkApplyTexture::BILINEAR);
}
bool CheckerMip1(vtkRenderWindow* w, const std::string&, std::string*)
{
  return GrazingCheckerboard(w, vtkTxkApplyTexture::MIP_NEAREST_LEVEL_POINT);
}
bool CheckerMip2(vtkRenderWindow* w, const std::string&, std::string*)
{
  return GrazingCheckerboard(w, vtkTxkApplyTexture::MIP_BOTH_LEVELS_POINT);
}
bool CheckerMip3(vtkRenderWindow* w, const std::string&, std::string*)
{
  return GrazingCheckerboard(w, vtkTxkApplyTexture::MIP_NEAREST_LEVEL_BILINEAR);
}
bool CheckerMip4(vtkRenderWindow* w, const std::string&, std::string*)
{
  return GrazingCheckerboard(w, vtkTxkApplyTexture::TRILINEAR);
}
bool CheckerAnisotropic(vtkRenderWindow* w, const std::string&, std::string*)
{
  return GrazingCheckerboard(w, vtkTxkApplyTexture::ANISOTROPIC);
}
bool CheckerEWA(vtkRenderWindow* w, const std::string&, std::string*)
{
  return GrazingCheckerboard(w, vtkTxkApplyTexture::EWA);
}

// The camera VTK would choose for the mesh in the plane-map scenes (azimuth 70, elevation 15, zoom
// 1.4), handed to a software renderer of the scene's size.
void AimLikeThePlaneMapScenes(vtkTxkTextureRenderer* renderer, vtkPolyData* mesh)
{
  vtkNew<vtkPolyDataMapper> probeMapper;
  probeMapper->SetInputData(mesh);
  vtkNew<vtkActor> probe;
  probe->SetMapper(probeMapper);
  vtkNew<vtkRenderer> view;
  view->AddActor(probe);
  view->ResetCamera();
  view->GetActiveCamera()->Azimuth(70.0);
  view->GetActiveCamera()->Elevation(15.0);
  view->ResetCamera();
  view->GetActiveCamera()->Zoom(1.4);
  vtkCamera* camera = view->GetActiveCamera();
  renderer->SetOutputSize(SceneWidth, SceneHeight);
  renderer->SetCameraPosition(camera->GetPosition());
  renderer->SetCameraFocalPoint(camera->GetFocalPoint());
  renderer->SetCameraViewUp(camera->GetViewUp());
  renderer->SetViewAngle(camera->GetViewAngle());
}

// A photograph of wood on the Wuson, plane-mapped with short, skewed axes so that it repeats many
// times and the flanks seen at grazing angles shrink it strongly; anisotropic filtering, Lambert
// shading from the mesh normals, the camera of the plane-map scenes.
bool WusonPhotoAnisotropic(vtkRenderWindow* window, const std::string&, std::string* error)
{
  auto mesh = LoadWuson(error);
  auto photo =
    mesh ? ReadImage(std::string(TEXKIT_ASSIMP_MODELS) + "/OBJ/wal67ar_small.jpg", error) : nullptr;
  if (!photo)
  {
    return false;
  }
  double b[6];
  mesh->GetBounds(b);
  const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetOrigin(b[0], b[2], b[4]);
  map->SetAxisI(0.05 * dx, 0.0, 0.25 * dz);
  map->SetAxisJ(0.0, 0.25 * dy, 0.0);
  map->Update();

  vtkNew<vtkTxkTextureRenderer> renderer;
  renderer->SetInputConnection(map->GetOutputPort());
  renderer->SetTextureData(photo);
  AimLikeThePlaneMapScenes(renderer, mesh);
  renderer->SetShading(vtkTxkTextureRenderer::LAMBERT);
  renderer->SetBackground(0.02, 0.022, 0.03, 1.0);
  renderer->SetFilterMethod(vtkTxkApplyTexture::ANISOTROPIC);
  renderer->Update();
  ShowPicture(window, renderer->GetOutput());
  return true;
}

// ---- wrap and application modes, filtered by Texkit (vtkTxkTextureRenderer, software rendered) ----

// A square of the plane y = 0, 3 x 3 world units around the origin, whose uv covers [-1, 2]^2 (the
// texture once in the middle, v growing away from the camera): the eight squares around the middle
// one show what the wrap mode does outside [0, 1].
vtkSmartPointer<vtkPolyData> WrapTestSquare()
{
  auto square = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> uv;
  uv->SetName("UV");
  uv->SetNumberOfComponents(2);
  const double corners[4][2] = { { -1.5, 1.5 }, { 1.5, 1.5 }, { 1.5, -1.5 }, { -1.5, -1.5 } };
  for (const auto& c : corners)
  {
    points->InsertNextPoint(c[0], 0.0, c[1]);
    uv->InsertNextTuple2(c[0] + 0.5, 0.5 - c[1]);
  }
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(4, ids);
  square->SetPoints(points);
  square->SetPolys(polys);
  square->GetPointData()->SetTCoords(uv);
  return square;
}

// The UV grid (its four corners differ) on the wrap test square seen obliquely from in front,
// anisotropic filtering; the border colour is white, a colour the grid does not have.
bool WrapScene(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error, int wrap)
{
  auto grid = ReadImage(dataDirectory + "/Textures/uv-grid.png", error);
  if (!grid)
  {
    return false;
  }
  vtkNew<vtkTxkTextureRenderer> renderer;
  renderer->SetInputData(WrapTestSquare());
  renderer->SetTextureData(grid);
  renderer->SetOutputSize(SceneWidth, SceneHeight);
  renderer->SetCameraPosition(0.0, 2.6, 3.2);
  renderer->SetCameraFocalPoint(0.0, 0.0, -0.15);
  renderer->SetCameraViewUp(0.0, 1.0, 0.0);
  renderer->SetViewAngle(45.0);
  renderer->SetShading(vtkTxkTextureRenderer::NO_SHADING);
  renderer->SetBackground(0.30, 0.45, 0.75, 1.0);
  renderer->SetFilterMethod(vtkTxkApplyTexture::ANISOTROPIC);
  renderer->SetWrapU(wrap);
  renderer->SetWrapV(wrap);
  renderer->SetBorderColor(1.0, 1.0, 1.0, 1.0);
  renderer->Update();
  ShowPicture(window, renderer->GetOutput());
  return true;
}

bool WrapClamp(vtkRenderWindow* w, const std::string& d, std::string* e)
{
  return WrapScene(w, d, e, vtkTxkApplyTexture::CLAMP);
}
bool WrapRepeat(vtkRenderWindow* w, const std::string& d, std::string* e)
{
  return WrapScene(w, d, e, vtkTxkApplyTexture::REPEAT);
}
bool WrapMirror(vtkRenderWindow* w, const std::string& d, std::string* e)
{
  return WrapScene(w, d, e, vtkTxkApplyTexture::MIRROR);
}
bool WrapBorder(vtkRenderWindow* w, const std::string& d, std::string* e)
{
  return WrapScene(w, d, e, vtkTxkApplyTexture::BORDER);
}

// The UV grid once on the Wuson's flank (as plane-map-wuson-grid), applied to an orange surface lit
// by Lambert shading, with the given application mode; BLEND's colour is a sky blue. Anisotropic
// filtering, the camera of the plane-map scenes.
bool ApplicationScene(vtkRenderWindow* window, const std::string& dataDirectory, std::string* error, int mode)
{
  auto mesh = LoadWuson(error);
  auto grid = mesh ? ReadImage(dataDirectory + "/Textures/uv-grid.png", error) : nullptr;
  if (!grid)
  {
    return false;
  }
  vtkNew<vtkTxkTextureRenderer> renderer;
  renderer->SetInputData(MapOnceOntoFlank(mesh));
  renderer->SetTextureData(grid);
  AimLikeThePlaneMapScenes(renderer, mesh);
  renderer->SetShading(vtkTxkTextureRenderer::LAMBERT);
  renderer->SetBackground(0.02, 0.022, 0.03, 1.0);
  renderer->SetFilterMethod(vtkTxkApplyTexture::ANISOTROPIC);
  renderer->SetApplicationMode(mode);
  renderer->SetSurfaceColor(0.85, 0.30, 0.05, 1.0);
  renderer->SetBlendColor(0.15, 0.55, 1.0);
  renderer->Update();
  ShowPicture(window, renderer->GetOutput());
  return true;
}

bool ApplyDecal(vtkRenderWindow* w, const std::string& d, std::string* e)
{
  return ApplicationScene(w, d, e, vtkTxkApplyTexture::DECAL);
}
bool ApplyModulate(vtkRenderWindow* w, const std::string& d, std::string* e)
{
  return ApplicationScene(w, d, e, vtkTxkApplyTexture::MODULATE);
}
bool ApplyBlend(vtkRenderWindow* w, const std::string& d, std::string* e)
{
  return ApplicationScene(w, d, e, vtkTxkApplyTexture::BLEND);
}
bool ApplyAdd(vtkRenderWindow* w, const std::string& d, std::string* e)
{
  return ApplicationScene(w, d, e, vtkTxkApplyTexture::ADD);
}

} // namespace

vtkSmartPointer<vtkPolyData> UprightGlobe(int thetaResolution, int phiResolution, std::string* error)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(thetaResolution);
  sphere->SetPhiResolution(phiResolution);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputConnection(sphere->GetOutputPort());
  map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  map->SetPolarAxis(0.0, 1.0, 0.0);
  map->SetReferenceDirection(0.0, 0.0, 1.0);
  map->SetB(-1.0);
  map->SetPhi0(180.0);
  map->Update();
  vtkSmartPointer<vtkPolyData> globe = map->GetPolyDataOutput();
  if (globe->GetNumberOfPoints() == 0)
  {
    *error = "the sphere map produced no output";
    return nullptr;
  }
  return globe;
}

void ShowPicture(vtkRenderWindow* window, vtkImageData* picture)
{
  int dims[3];
  picture->GetDimensions(dims);
  vtkNew<vtkImageMapper> mapper;
  mapper->SetInputData(picture);
  mapper->SetColorWindow(255.0);
  mapper->SetColorLevel(127.5);
  vtkNew<vtkActor2D> actor;
  actor->SetMapper(mapper);
  actor->SetPosition(0, 0);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor2D(actor);
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);
  window->SetSize(dims[0], dims[1]);
  window->SetMultiSamples(0);
}

std::vector<Scene> SurfaceScenes()
{
  return {
    { "plane-map-wuson-grid", "Plane map: the side of the bounding box carries a UV grid once",
      &PlaneMapWusonGrid },
    { "plane-map-wuson-wood", "Plane map with skewed, non-orthogonal axes and a repeating wood photograph",
      &PlaneMapWusonWood },
    { "sphere-map-seam", "Sphere map seen across the seam: the latitude/longitude grid continues",
      &SphereMapSeam },
    { "sphere-map-pole", "Sphere map seen from above the north pole: meridians meet cleanly",
      &SphereMapPole },
    { "cylinder-map-seam", "Cylinder map seen across the seam", &CylinderMapSeam },
    { "cylinder-map-top", "Cylinder map from above: fan cap centres on the axis, split per triangle",
      &CylinderMapTop },
    { "two-stage-wuson-object-normal",
      "Two-stage map: cylinder intermediate reached along the object's normals", &TwoStageWusonObjectNormal },
    { "two-stage-wuson-intermediate-normal",
      "Two-stage map: cylinder intermediate reached along its own normals (the cylinder map)",
      &TwoStageWusonIntermediateNormal },
    { "two-stage-wuson-centroid-ray",
      "Two-stage map: cylinder intermediate reached along rays from the centre", &TwoStageWusonCentroidRay },
    { "two-stage-wuson-reflected-ray",
      "Two-stage map: sphere intermediate reached by reflected view rays (environment map)",
      &TwoStageWusonReflectedRay },
    { "two-stage-wuson-box",
      "Two-stage map: box intermediate, each cell on one face tile of the 3x2 atlas",
      &TwoStageWusonBox },
    { "texture-checker-point", "Grazing checkerboard, point sampling: moire and crawling squares",
      &CheckerPoint },
    { "texture-checker-bilinear", "Grazing checkerboard, bilinear: smooth edges, the same aliasing far away",
      &CheckerBilinear },
    { "texture-checker-mip1", "Grazing checkerboard, mip option 1 (nearest level, point)", &CheckerMip1 },
    { "texture-checker-mip2", "Grazing checkerboard, mip option 2 (both levels point, lerp)", &CheckerMip2 },
    { "texture-checker-mip3", "Grazing checkerboard, mip option 3 (nearest level, bilinear)", &CheckerMip3 },
    { "texture-checker-mip4", "Grazing checkerboard, mip option 4 (trilinear): clean but blurred far away",
      &CheckerMip4 },
    { "texture-checker-anisotropic", "Grazing checkerboard, anisotropic (trilinear probes along the major axis)",
      &CheckerAnisotropic },
    { "texture-checker-ewa", "Grazing checkerboard, EWA (elliptical Gaussian)", &CheckerEWA },
    { "texture-wuson-photo", "A repeating photograph on the Wuson, anisotropic filtering, software rendered",
      &WusonPhotoAnisotropic },
    { "texture-wrap-clamp", "UV grid over uv [-1, 2]^2, clamp: the edge texels stretch outwards",
      &WrapClamp },
    { "texture-wrap-repeat", "UV grid over uv [-1, 2]^2, repeat: nine identical copies", &WrapRepeat },
    { "texture-wrap-mirror", "UV grid over uv [-1, 2]^2, mirror: the neighbours are reflections",
      &WrapMirror },
    { "texture-wrap-border", "UV grid over uv [-1, 2]^2, border: white outside the middle copy",
      &WrapBorder },
    { "texture-apply-decal", "UV grid decal on a lit orange Wuson: the RGB texture replaces colour and light",
      &ApplyDecal },
    { "texture-apply-modulate", "UV grid modulating a lit orange Wuson: texel times shaded colour",
      &ApplyModulate },
    { "texture-apply-blend", "UV grid blending a lit orange Wuson towards sky blue where the texel is bright",
      &ApplyBlend },
    { "texture-apply-add", "UV grid added to a lit orange Wuson, clamped at 1", &ApplyAdd },
  };
}

const std::vector<Scene>& AllScenes()
{
  // One list per topic, each in its own file (TxkGallery<Topic>Scenes.cxx), in gallery order.
  static const std::vector<Scene> scenes = []() {
    std::vector<Scene> all;
    for (const auto& topic : { SurfaceScenes(), AtlasScenes(), ProceduralScenes(), CarvingScenes(),
           VolumeScenes(), OpenVDBScenes(), DetailScenes() })
    {
      all.insert(all.end(), topic.begin(), topic.end());
    }
    return all;
  }();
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
