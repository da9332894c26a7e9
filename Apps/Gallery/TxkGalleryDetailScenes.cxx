// Gallery scenes of surface detail from image textures: a brick height field on a sphere, once as
// a bump map (vtkTxkBumpMap: only the normals change, the silhouette stays round) and once as a
// displacement map (vtkTxkDisplacementMap: the points move, the silhouette shows the bricks),
// both lit by one light from the upper left.
#include "TxkGalleryScenes.h"

#include "vtkTxkBumpMap.h"
#include "vtkTxkDisplacementMap.h"
#include "vtkTxkTextureMapToSphere.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCleanPolyData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>

namespace txkgallery
{
namespace
{

// Heights of a running-bond brick wall, 16 bricks around and 20 courses up, texels in [0, 1]:
// 1 on a brick's face, 0 in the mortar, with a linear bevel between so the slopes are finite.
vtkSmartPointer<vtkImageData> BrickHeights()
{
  constexpr int width = 1024, height = 512, columns = 16, courses = 20;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> heights;
  heights->SetName("BrickHeight");
  heights->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  for (int j = 0; j < height; ++j)
  {
    const double v = (j + 0.5) / height * courses;
    const int course = static_cast<int>(std::floor(v));
    const double fv = v - course; // position in the course, [0, 1)
    for (int i = 0; i < width; ++i)
    {
      // Every other course is shifted by half a brick.
      const double u = (i + 0.5) / width * columns + (course % 2 ? 0.5 : 0.0);
      const double fu = u - std::floor(u);
      // Distance to the mortar joint in brick heights (a brick is 2.5 courses' height wide).
      const double toJoint = std::min({ fv, 1.0 - fv, 2.5 * fu, 2.5 * (1.0 - fu) });
      const double mortar = 0.08, bevel = 0.12;
      const double h = std::clamp((toJoint - mortar) / bevel, 0.0, 1.0);
      heights->SetValue(static_cast<vtkIdType>(j) * width + i, static_cast<float>(h));
    }
  }
  image->GetPointData()->SetScalars(heights);
  return image;
}

// A sphere of radius 0.5 about y with upright latitude/longitude coordinates (v = 1 − φ/π), fine
// enough that a brick course spans about 12 vertices.
vtkSmartPointer<vtkPolyData> BrickSphere(std::string* error)
{
  vtkSmartPointer<vtkPolyData> globe = UprightGlobe(512, 256, error);
  if (globe && !globe->GetPointData()->GetNormals())
  {
    *error = "the sphere map produced no normals";
    return nullptr;
  }
  return globe;
}

void ShowLit(vtkRenderWindow* window, vtkPolyData* surface)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.72, 0.36, 0.26);
  actor->GetProperty()->SetAmbient(0.08);
  actor->GetProperty()->SetDiffuse(0.9);
  actor->GetProperty()->SetSpecular(0.25);
  actor->GetProperty()->SetSpecularPower(30.0);
  actor->GetProperty()->SetInterpolationToPhong();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0.16, 0.17, 0.2);
  renderer->AddActor(actor);
  renderer->AutomaticLightCreationOff();
  // One light from the upper left, in front: grazing enough to show the joints.
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetPosition(-2.0, 1.6, 1.2);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetIntensity(1.0);
  renderer->AddLight(light);
  window->SetSize(SceneWidth, SceneHeight);
  window->SetMultiSamples(0); // multisampling differs between drivers
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.6, 3.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera();
  camera->Zoom(1.35);
  renderer->ResetCameraClippingRange();
}

bool BumpScene(vtkRenderWindow* window, std::string* error)
{
  vtkSmartPointer<vtkPolyData> sphere = BrickSphere(error);
  if (!sphere)
  {
    return false;
  }
  vtkNew<vtkTxkBumpMap> bump;
  bump->SetInputData(sphere);
  bump->SetTextureData(BrickHeights());
  bump->SetScale(0.016);
  bump->Update();
  vtkPolyData* out = bump->GetOutput();
  if (out->GetNumberOfPoints() == 0)
  {
    *error = "the bump map produced no output";
    return false;
  }
  ShowLit(window, out);
  return true;
}

bool DisplacementScene(vtkRenderWindow* window, std::string* error)
{
  vtkSmartPointer<vtkPolyData> sphere = BrickSphere(error);
  if (!sphere)
  {
    return false;
  }
  vtkNew<vtkTxkDisplacementMap> displace;
  displace->SetInputData(sphere);
  displace->SetTextureData(BrickHeights());
  displace->SetScale(0.016);
  displace->SetMidLevel(0.0);
  // The seam's and poles' copies land on the same spots: merge them so the normals are shared.
  vtkNew<vtkCleanPolyData> merge;
  merge->SetInputConnection(displace->GetOutputPort());
  merge->PointMergingOn();
  merge->SetTolerance(0.0);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(merge->GetOutputPort());
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->Update();
  vtkPolyData* out = normals->GetOutput();
  if (out->GetNumberOfPoints() == 0)
  {
    *error = "the displacement map produced no output";
    return false;
  }
  ShowLit(window, out);
  return true;
}

} // namespace

std::vector<Scene> DetailScenes()
{
  return {
    { "detail-sphere-bump-bricks",
      "Brick height field as a bump map (vtkTxkBumpMap): lit joints, round silhouette",
      [](vtkRenderWindow* w, const std::string&, std::string* e) { return BumpScene(w, e); } },
    { "detail-sphere-displaced-bricks",
      "The same heights as a displacement map (vtkTxkDisplacementMap): the silhouette shows them",
      [](vtkRenderWindow* w, const std::string&, std::string* e) { return DisplacementScene(w, e); } },
  };
}

} // namespace txkgallery
