// Gallery scenes of surface detail from image textures: a brick height field on a sphere, once as
// a bump map (vtkTxkBumpMap: only the normals change, the silhouette stays round) and once as a
// displacement map (vtkTxkDisplacementMap: the points move, the silhouette shows the bricks),
// both lit by one light from the upper left; and a chrome sphere (vtkTxkEnvironmentMap) mirroring
// a procedural latitude/longitude environment, shown unlit.
#include "TxkGalleryScenes.h"

#include "vtkTxkBumpMap.h"
#include "vtkTxkDisplacementMap.h"
#include "vtkTxkEnvironmentMap.h"
#include "vtkTxkTextureMapToSphere.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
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
#include "vtkUnsignedCharArray.h"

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

// A linear-light latitude/longitude environment (+Y up, the centre column looking along −Z, the
// edges along +Z): a sky from pale at the horizon to deep blue at the zenith, a sun disc of 5°
// radius 12 times as bright as white (up to the left, behind the camera of ChromeScene, so that the
// sphere shows it), and a ground of 1 x 1 checks one unit below the eye, hazy towards the horizon.
// Each texel averages 4 x 4 directions so that the checks do not alias near the horizon.
vtkSmartPointer<vtkImageData> ProceduralEnvironment()
{
  constexpr int width = 1024, height = 512, sub = 4;
  constexpr double pi = 3.14159265358979323846;
  const double sun[3] = { -0.45, 0.5, 0.74 }; // normalized below
  const double sunLength = std::sqrt(sun[0] * sun[0] + sun[1] * sun[1] + sun[2] * sun[2]);
  const double sunCos = std::cos(5.0 * pi / 180.0);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> rgb;
  rgb->SetName("Environment");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      double sum[3] = { 0, 0, 0 };
      for (int sj = 0; sj < sub; ++sj)
      {
        for (int si = 0; si < sub; ++si)
        {
          const double u = (i + (si + 0.5) / sub) / width, v = (j + (sj + 0.5) / sub) / height;
          const double longitude = (u - 0.5) * 2 * pi, latitude = (v - 0.5) * pi;
          const double d[3] = { std::cos(latitude) * std::sin(longitude), std::sin(latitude),
            -std::cos(latitude) * std::cos(longitude) };
          double c[3];
          if (d[1] >= 0.0)
          {
            const double t = std::sqrt(d[1]); // the pale band hugs the horizon
            const double horizon[3] = { 0.85, 0.88, 0.95 }, zenith[3] = { 0.08, 0.22, 0.62 };
            for (int k = 0; k < 3; ++k)
            {
              c[k] = (1 - t) * horizon[k] + t * zenith[k];
            }
            const double toSun = (d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2]) / sunLength;
            if (toSun > sunCos)
            {
              c[0] = 12.0, c[1] = 11.0, c[2] = 9.0;
            }
          }
          else
          {
            // Where the ray meets the plane y = −1.
            const double x = d[0] / -d[1], z = d[2] / -d[1];
            const long long checkIndex =
              static_cast<long long>(std::floor(x)) + static_cast<long long>(std::floor(z));
            const bool light = checkIndex % 2 != 0;
            const double check[3] = { light ? 0.62 : 0.06, light ? 0.5 : 0.05,
              light ? 0.34 : 0.04 };
            const double haze = std::exp(-8.0 * -d[1]); // 1 at the horizon
            const double hazeColor[3] = { 0.6, 0.62, 0.66 };
            for (int k = 0; k < 3; ++k)
            {
              c[k] = haze * hazeColor[k] + (1 - haze) * check[k];
            }
          }
          for (int k = 0; k < 3; ++k)
          {
            sum[k] += c[k];
          }
        }
      }
      const float texel[3] = { static_cast<float>(sum[0] / (sub * sub)),
        static_cast<float>(sum[1] / (sub * sub)), static_cast<float>(sum[2] / (sub * sub)) };
      rgb->SetTypedTuple(static_cast<vtkIdType>(j) * width + i, texel);
    }
  }
  image->GetPointData()->SetScalars(rgb);
  return image;
}

// Linear colour in [0, 1] (clamped) as an sRGB byte, for display.
unsigned char SRGBByte(float linear)
{
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  const double encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<unsigned char>(std::lround(255.0 * encoded));
}

bool ChromeScene(vtkRenderWindow* window, std::string* error)
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(0.5);
  source->SetThetaResolution(256);
  source->SetPhiResolution(128);
  const double eye[3] = { 0.0, 0.0, 3.0 };
  vtkNew<vtkTxkEnvironmentMap> chrome;
  chrome->SetInputConnection(source->GetOutputPort());
  chrome->SetTextureData(ProceduralEnvironment());
  chrome->SetCameraPosition(eye[0], eye[1], eye[2]);
  chrome->SetFilterMethod(7); // EWA: the footprints near the silhouette are long and thin
  chrome->Update();
  vtkPolyData* out = chrome->GetOutput();
  vtkDataArray* linear = out->GetPointData()->GetArray("EnvironmentColor");
  if (out->GetNumberOfPoints() == 0 || !linear)
  {
    *error = "the environment map produced no output";
    return false;
  }
  auto shown = vtkSmartPointer<vtkPolyData>::New();
  shown->ShallowCopy(out);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Display");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(linear->GetNumberOfTuples());
  for (vtkIdType id = 0; id < linear->GetNumberOfTuples(); ++id)
  {
    for (int k = 0; k < 3; ++k)
    {
      colors->SetTypedComponent(id, k, SRGBByte(static_cast<float>(linear->GetComponent(id, k))));
    }
  }
  shown->GetPointData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(shown);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff(); // the colours are the reflection itself
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0.16, 0.17, 0.2);
  renderer->AddActor(actor);
  window->SetSize(SceneWidth, SceneHeight);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  // The render camera is the filter's eye: no ResetCamera, which would move it.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(eye[0], eye[1], eye[2]);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(26.0);
  renderer->ResetCameraClippingRange();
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
    { "detail-sphere-chrome-environment",
      "A chrome sphere (vtkTxkEnvironmentMap) mirroring a sky, a sun and a checker ground, unlit",
      [](vtkRenderWindow* w, const std::string&, std::string* e) { return ChromeScene(w, e); } },
  };
}

} // namespace txkgallery
