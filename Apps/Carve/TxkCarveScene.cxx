#include "TxkCarveScene.h"

#include "TxkNIfTICheck.h"

#include "vtkTxkProceduralTexture.h"
#include "vtkTxkSheppLoganSource.h"

#include "vtkCamera.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlanes.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkDoubleArray.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkActor.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace txkcarve
{
namespace
{
void Centre(vtkImageData* volume, double centre[3])
{
  double bounds[6];
  volume->GetBounds(bounds);
  for (int i = 0; i < 3; ++i)
  {
    centre[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  }
}

double Diagonal(const double bounds[6])
{
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// A fixed camera from the bounds: the same picture on every run.
void PlaceCamera(vtkRenderer* renderer, const double bounds[6], View view)
{
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  // RAS volumes: +x right, +y front (the face), +z up.
  const double direction[3] = { view == View::FrontLeft ? -0.55 : 0.55, 0.75, 0.38 };
  const double distance = 1.6 * Diagonal(bounds);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre[0], centre[1], centre[2] - 0.06 * (bounds[5] - bounds[4]));
  camera->SetPosition(centre[0] + distance * direction[0], centre[1] + distance * direction[1],
    centre[2] - 0.06 * (bounds[5] - bounds[4]) + distance * direction[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange(bounds);
}
} // namespace

vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string* error)
{
  if (!std::ifstream(path).good())
  {
    *error = "volume " + path + " is missing (the head is in the Debian package mricron-data)";
    return nullptr;
  }
  // VTK's reader crashes on some damaged headers and reads files cut short without a word.
  const std::string refused = txkcarve::CheckNIfTIFile(path);
  if (!refused.empty())
  {
    *error = refused;
    return nullptr;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> volume = reader->GetOutput();
  if (volume->GetNumberOfPoints() == 0 || !volume->GetPointData()->GetScalars())
  {
    *error = "volume " + path + " could not be read as NIfTI";
    return nullptr;
  }
  return volume;
}

vtkSmartPointer<vtkImageData> Smooth(vtkImageData* volume, double sigma)
{
  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(volume);
  smooth->SetDimensionality(3);
  smooth->SetStandardDeviations(sigma, sigma, sigma);
  smooth->SetRadiusFactors(2.0, 2.0, 2.0);
  smooth->Update();
  return smooth->GetOutput();
}

vtkSmartPointer<vtkImageData> MakePhantom(int n)
{
  vtkNew<vtkTxkSheppLoganSource> phantom;
  phantom->SetVariantToYuYeWang();
  phantom->SetDimensions(n, n, n);
  phantom->SetScale(100.0);
  phantom->SetSamplesPerAxis(2);
  phantom->Update();
  return phantom->GetOutput();
}

vtkSmartPointer<vtkTxkProceduralTexture> MakeMaterial(const std::string& name, vtkImageData* volume)
{
  double centre[3];
  Centre(volume, centre);
  auto texture = vtkSmartPointer<vtkTxkProceduralTexture>::New();
  // Texture unit = 100 mm about the volume's centre.
  texture->SetTextureTransformToScale(0.01, centre[0], centre[1], centre[2]);
  if (name == "wood")
  {
    texture->SetPatternToWood();
    // A trunk standing slightly tilted behind the head's left ear: rings about 7 mm apart.
    texture->SetWoodCenter(-0.35, -0.45, 0.0);
    texture->SetWoodAxis(0.12, 0.08, 1.0);
    texture->SetRingSpacing(0.1);
    texture->SetRingNoise(0.45);
    texture->SetSeed(7);
    // A pale wood: early wood light, late wood (the ring lines) a warm mid-brown.
    texture->AddColorPoint(0.0, 0.30, 0.15, 0.055);
    texture->AddColorPoint(0.3, 0.48, 0.28, 0.11);
    texture->AddColorPoint(0.75, 0.66, 0.45, 0.22);
    texture->AddColorPoint(1.0, 0.74, 0.54, 0.29);
  }
  else if (name == "marble")
  {
    texture->SetPatternToMarble();
    texture->SetMarbleDirection(1.0, 0.35, 0.6);
    texture->SetStripeFrequency(3.0);
    texture->SetMarbleStrength(4.0);
    texture->SetSeed(3);
    // White Carrara-like stone with grey-green veins where the stripes' sine is lowest.
    texture->AddColorPoint(0.0, 0.10, 0.13, 0.12);
    texture->AddColorPoint(0.12, 0.32, 0.38, 0.35);
    texture->AddColorPoint(0.35, 0.72, 0.74, 0.72);
    texture->AddColorPoint(0.6, 0.88, 0.87, 0.84);
    texture->AddColorPoint(1.0, 0.95, 0.94, 0.91);
  }
  else
  {
    return nullptr;
  }
  return texture;
}

vtkSmartPointer<vtkPiecewiseFunction> MakeOpacityRamp(double low, double high, double opacity)
{
  auto function = vtkSmartPointer<vtkPiecewiseFunction>::New();
  function->AddPoint(low, 0.0);
  function->AddPoint(high, opacity);
  return function;
}

vtkSmartPointer<vtkPiecewiseFunction> MakePhantomOpacity()
{
  auto function = vtkSmartPointer<vtkPiecewiseFunction>::New();
  // A soft ramp above the brain, so the (smoothed) skull's edge gives a smooth alpha and
  // smooth shading normals instead of voxel terraces.
  function->AddPoint(0.1, 0.0);
  function->AddPoint(0.15, 0.02);
  function->AddPoint(0.26, 0.02);
  function->AddPoint(0.3, 0.5);
  function->AddPoint(0.7, 1.0);
  return function;
}

vtkSmartPointer<vtkImplicitFunction> MakeCutAway(vtkImageData* volume)
{
  double centre[3];
  Centre(volume, centre);
  // Inside both planes (x < centre, z > centre) is cut away: vtkPlanes is negative there.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(centre);
  points->InsertNextPoint(centre);
  vtkNew<vtkDoubleArray> normals;
  normals->SetNumberOfComponents(3);
  normals->InsertNextTuple3(1.0, 0.0, 0.0);
  normals->InsertNextTuple3(0.0, 0.0, -1.0);
  auto planes = vtkSmartPointer<vtkPlanes>::New();
  planes->SetPoints(points);
  planes->SetNormals(normals);
  return planes;
}

void AddVolumeRenderer(vtkRenderWindow* window, vtkImageData* rgba, View view, double zoom)
{
  // The CPU ray caster: for dependent RGBA data it shades by the gradient of the alpha component
  // (the density's shape and the cut faces), while VTK 9.2's GPU ray caster takes the gradient
  // of the red component and so embosses the texture's rings as if they were relief. It is
  // also the same on every machine.
  vtkNew<vtkFixedPointVolumeRayCastMapper> mapper;
  mapper->SetInputData(rgba);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetImageSampleDistance(1.0);
  double spacing[3];
  rgba->GetSpacing(spacing);
  mapper->SetSampleDistance(0.5 * std::min({ spacing[0], spacing[1], spacing[2] }));

  // RGB comes straight from the volume; alpha (component 3) through an identity ramp.
  vtkNew<vtkPiecewiseFunction> alpha;
  alpha->AddPoint(0.0, 0.0);
  alpha->AddPoint(255.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->IndependentComponentsOff();
  property->SetScalarOpacity(alpha);
  property->SetScalarOpacityUnitDistance(std::min({ spacing[0], spacing[1], spacing[2] }));
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.45);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.1);
  property->SetSpecularPower(20.0);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.13, 0.14, 0.17);
  window->AddRenderer(renderer);
  double bounds[6];
  rgba->GetBounds(bounds);
  PlaceCamera(renderer, bounds, view);
  renderer->GetActiveCamera()->Zoom(zoom);
}

void AddSurfaceRenderer(vtkRenderWindow* window, vtkPolyData* surface, View view)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.15);
  actor->GetProperty()->SetSpecularPower(20.0);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.13, 0.14, 0.17);
  window->AddRenderer(renderer);
  double bounds[6];
  surface->GetBounds(bounds);
  PlaceCamera(renderer, bounds, view);
}
}
