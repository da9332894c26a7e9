// Gallery scenes of issue 6, procedural half: wood and marble solid textures on surfaces
// (vtkTxkApplySolidTexture), a minified marble plane point-sampled and band-limited (software
// rendered, the same on any machine), and hypertexture cloud and fire volumes
// (vtkTxkSolidTextureSource into an RGBA volume, VTK's GPU ray-cast volume mapper).
#include "TxkGalleryScenes.h"

#include "vtkTxkApplySolidTexture.h"
#include "vtkTxkHypertexture.h"
#include "vtkTxkProceduralTexture.h"
#include "vtkTxkSolidTextureSource.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkAdaptiveSubdivisionFilter.h"
#include "vtkCamera.h"
#include "vtkCleanPolyData.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkImageMapper.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace txkgallery
{
namespace
{

// The Wuson, smoothed by two Loop subdivisions and then split until no edge is longer than
// 1/400 of its length, so that per-vertex colours can carry rings and veins everywhere (on the
// coarse mesh the band limit rightly fades them to the mean colour on the large flank triangles),
// with smooth normals.
vtkSmartPointer<vtkPolyData> SubdividedWuson(std::string* error)
{
  const std::string path = std::string(TEXKIT_ASSIMP_MODELS) + "/PLY/Wuson.ply";
  if (!std::ifstream(path).good())
  {
    *error = "mesh " + path + " is missing (install the Debian package assimp-testmodels)";
    return nullptr;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkCleanPolyData> clean; // the PLY repeats corner points per face: merge them first
  clean->SetInputConnection(reader->GetOutputPort());
  clean->SetTolerance(0.0);
  vtkNew<vtkLoopSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(clean->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(2);
  subdivide->Update();
  double bounds[6];
  subdivide->GetOutput()->GetBounds(bounds);
  vtkNew<vtkAdaptiveSubdivisionFilter> split;
  split->SetInputConnection(subdivide->GetOutputPort());
  split->SetMaximumEdgeLength((bounds[5] - bounds[4]) / 400.0);
  split->SetMaximumNumberOfPasses(20);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(split->GetOutputPort());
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

// Colours the mesh with the texture (footprint: mean edge length) and shows it lit.
void AddSolidTexturedMesh(vtkRenderWindow* window, vtkPolyData* mesh, vtkTxkSolidTexture* texture,
  double azimuth, double elevation)
{
  vtkNew<vtkTxkApplySolidTexture> apply;
  apply->SetInputData(mesh);
  apply->SetTexture(texture);
  apply->SetFootprintModeToEdgeLength();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(apply->GetOutputPort());
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.15);
  actor->GetProperty()->SetSpecularPower(30.0);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.13, 0.14, 0.17);
  window->AddRenderer(renderer);
  window->SetSize(SceneWidth, SceneHeight);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(azimuth);
  renderer->GetActiveCamera()->Elevation(elevation);
  renderer->GetActiveCamera()->OrthogonalizeViewUp();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
}

// Wood with its ring axis across the Wuson's body (along x, seen end-on from the side), so the
// flank shows the rings as concentric ellipses around a centre just above the belly, as if the
// Wuson had been carved out of a log lying crosswise.
bool WusonWood(vtkRenderWindow* window, const std::string&, std::string* error)
{
  auto mesh = SubdividedWuson(error);
  if (!mesh)
  {
    return false;
  }
  double b[6];
  mesh->GetBounds(b);
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkTxkProceduralTexture> wood;
  wood->SetPatternToWood();
  wood->SetSeed(2);
  // Texture space: the Wuson scaled to unit length about a point in its middle; the ring axis
  // (through the texture origin) runs across the body, tilted a little.
  wood->SetTextureTransformToScale(1.0 / size, 0.5 * (b[0] + b[1]),
    0.5 * (b[2] + b[3]) - 0.05 * size, 0.5 * (b[4] + b[5]) + 0.05 * size);
  wood->SetWoodAxis(1.0, 0.1, 0.15);
  wood->SetRingSpacing(0.025);
  AddSolidTexturedMesh(window, mesh, wood, -70.0, 20.0);
  return true;
}

bool WusonMarble(vtkRenderWindow* window, const std::string&, std::string* error)
{
  auto mesh = SubdividedWuson(error);
  if (!mesh)
  {
    return false;
  }
  double b[6];
  mesh->GetBounds(b);
  const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkTxkProceduralTexture> marble;
  marble->SetPatternToMarble();
  marble->SetSeed(5);
  marble->SetTextureTransformToScale(2.0 / size, b[0], b[2], b[4]);
  marble->SetMarbleDirection(1.0, 0.4, 0.2);
  marble->SetStripeFrequency(1.5);
  AddSolidTexturedMesh(window, mesh, marble, 50.0, 15.0);
  return true;
}

// A unit sphere of white marble: the veins run through the object, so they continue across the
// silhouette and the poles without any seam.
bool SphereMarble(vtkRenderWindow* window, const std::string&, std::string*)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(240);
  sphere->SetPhiResolution(120);
  sphere->Update();
  vtkNew<vtkTxkProceduralTexture> marble;
  marble->SetPatternToMarble();
  marble->SetSeed(1);
  marble->SetStripeFrequency(1.2);
  marble->SetMarbleDirection(1.0, 0.5, 0.3);
  AddSolidTexturedMesh(window, sphere->GetOutput(), marble, 30.0, 25.0);
  return true;
}

// ---- the minified marble plane: a pinhole camera 1 unit above z = 0, pitched down 10°, 60° fov

// Ray through pixel (x, y) (y up, pixel units) hits z = 0 at p; false for sky.
bool PlaneHit(double x, double y, int width, int height, double p[3])
{
  const double pitch = -10.0 * 3.14159265358979323846 / 180.0;
  const double tanHalf = std::tan(30.0 * 3.14159265358979323846 / 180.0);
  const double forward[3] = { 0.0, std::cos(pitch), std::sin(pitch) };
  const double up[3] = { 0.0, -std::sin(pitch), std::cos(pitch) };
  const double sx = (2.0 * x / width - 1.0) * tanHalf * width / height;
  const double sy = (2.0 * y / height - 1.0) * tanHalf;
  const double d[3] = { sx, forward[1] + sy * up[1], forward[2] + sy * up[2] };
  if (!(d[2] < -1e-9))
  {
    return false;
  }
  const double t = -1.0 / d[2];
  if (t > 1e4)
  {
    return false;
  }
  p[0] = t * d[0];
  p[1] = t * d[1];
  p[2] = 0.0;
  return true;
}

double EncodeSRGB(double linear)
{
  linear = std::clamp(linear, 0.0, 1.0);
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

bool MarblePlane(vtkRenderWindow* window, bool bandLimit)
{
  const int width = SceneWidth, height = SceneHeight;
  vtkNew<vtkTxkProceduralTexture> marble;
  marble->SetPatternToMarble();
  marble->SetSeed(7);
  marble->SetStripeFrequency(4.0);
  marble->SetMarbleDirection(1.0, 0.3, 0.0);
  marble->SetOctaves(6);
  marble->SetBandLimit(bandLimit);
  vtkNew<vtkImageData> picture;
  picture->SetDimensions(width, height, 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(picture->GetScalarPointer());
  vtkSMPTools::For(0, height, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType y = begin; y < end; ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        unsigned char* out = pixels + 3 * (y * width + x);
        double c[3], l[3], r[3], b[3], t[3];
        if (!PlaneHit(x + 0.5, y + 0.5, width, height, c) || !PlaneHit(x, y + 0.5, width, height, l) ||
          !PlaneHit(x + 1.0, y + 0.5, width, height, r) || !PlaneHit(x + 0.5, y, width, height, b) ||
          !PlaneHit(x + 0.5, y + 1.0, width, height, t))
        {
          out[0] = 77; // sky
          out[1] = 115;
          out[2] = 191;
          continue;
        }
        auto distance = [](const double* a, const double* q) {
          return std::sqrt((a[0] - q[0]) * (a[0] - q[0]) + (a[1] - q[1]) * (a[1] - q[1]));
        };
        const double footprint = std::max(distance(l, r), distance(b, t));
        float rgba[4];
        marble->EvaluateRGBA(c, footprint, rgba);
        for (int k = 0; k < 3; ++k)
        {
          out[k] = static_cast<unsigned char>(std::lround(255.0 * EncodeSRGB(rgba[k])));
        }
      }
    }
  });
  ShowPicture(window, picture);
  return true;
}

bool MarblePlanePoint(vtkRenderWindow* window, const std::string&, std::string*)
{
  return MarblePlane(window, false);
}

bool MarblePlaneBandLimited(vtkRenderWindow* window, const std::string&, std::string*)
{
  return MarblePlane(window, true);
}

// ---- hypertexture volumes: the texture sampled into a 96³ RGBA volume (footprint = voxel size)

bool HypertextureVolume(vtkRenderWindow* window, int preset, std::string* error)
{
  vtkNew<vtkTxkHypertexture> hyper;
  hyper->SetPreset(preset);
  hyper->SetSeed(3);
  const int n = 96;
  vtkNew<vtkTxkSolidTextureSource> source;
  source->SetTexture(hyper);
  source->SetWholeExtent(0, n - 1, 0, n - 1, 0, n - 1);
  const double half = preset == vtkTxkHypertexture::FIRE ? 1.3 : 1.25;
  source->SetOrigin(-half, -half, -half);
  source->SetSpacing(2.0 * half / (n - 1), 2.0 * half / (n - 1), 2.0 * half / (n - 1));
  source->SetOutputModeToRGBASRGBUChar();
  source->Update();
  vtkImageData* volumeData = source->GetOutput();
  if (volumeData->GetNumberOfPoints() == 0)
  {
    *error = "sampling the hypertexture failed";
    return false;
  }
  // The GPU ray caster (Mesa llvmpipe under Xvfb). VTK 9.2's CPU fixed-point caster drew
  // blocky squares through these sparse RGBA volumes (its space leaping, seen here), and the GPU
  // caster shades by the gradient of the red component, so shading stays off: the density
  // spline's colours carry the form.
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(volumeData);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5 * 2.0 * half / (n - 1));
  vtkNew<vtkPiecewiseFunction> alpha;
  alpha->AddPoint(0.0, 0.0);
  if (preset == vtkTxkHypertexture::FIRE)
  {
    alpha->AddPoint(60.0, 0.7); // thin fire still glows: a steep ramp over low densities
    alpha->AddPoint(255.0, 1.0);
  }
  else
  {
    alpha->AddPoint(255.0, 0.6);
  }
  vtkNew<vtkVolumeProperty> property;
  property->IndependentComponentsOff();
  property->SetScalarOpacity(alpha);
  property->SetScalarOpacityUnitDistance(preset == vtkTxkHypertexture::FIRE ? 0.04 : 0.1);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  if (preset == vtkTxkHypertexture::FIRE)
  {
    renderer->SetBackground(0.02, 0.02, 0.03);
  }
  else
  {
    renderer->SetBackground(0.32, 0.48, 0.78); // sky
  }
  window->AddRenderer(renderer);
  window->SetSize(SceneWidth, SceneHeight);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -4.6, 1.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
  return true;
}

bool HypertextureCloud(vtkRenderWindow* window, const std::string&, std::string* error)
{
  return HypertextureVolume(window, vtkTxkHypertexture::CLOUD, error);
}

bool HypertextureFire(vtkRenderWindow* window, const std::string&, std::string* error)
{
  return HypertextureVolume(window, vtkTxkHypertexture::FIRE, error);
}

} // namespace

std::vector<Scene> ProceduralScenes()
{
  return {
    { "procedural-wuson-wood", "Wood solid texture on the Wuson: rings around an axis through the body, with grain",
      WusonWood },
    { "procedural-wuson-marble", "Marble solid texture on the Wuson", WusonMarble },
    { "procedural-sphere-marble", "Marble sphere: veins run through the object, no seam or pole", SphereMarble },
    { "procedural-marble-plane-point", "Minified marble plane, point-sampled: stripes alias into moire",
      MarblePlanePoint },
    { "procedural-marble-plane-bandlimited",
      "Minified marble plane, band-limited: unresolved stripes and octaves fade to the mean colour",
      MarblePlaneBandLimited },
    { "procedural-hypertexture-cloud", "Hypertexture cloud (soft ball + turbulence), 96^3 RGBA volume",
      HypertextureCloud },
    { "procedural-hypertexture-fire", "Hypertexture fire (turbulence-displaced ball), 96^3 RGBA volume",
      HypertextureFire },
  };
}

} // namespace txkgallery
