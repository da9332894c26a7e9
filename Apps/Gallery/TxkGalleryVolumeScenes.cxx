// Gallery scenes of issue 5: a real head MRI's skin surface coloured through
// vtkTxkProbeVolumeTexture from a different, high-frequency volume (a repeating 3D checker tile),
// with nearest and trilinear lookups (aliased: the surface's ~3 mm vertex spacing undersamples the
// 4 mm checker period) and with the 3D mip pyramid at three footprint sizes.
#include "TxkGalleryScenes.h"

#include "vtkTxkProbeVolumeTexture.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageShrink3D.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace txkgallery
{
namespace
{

// Colin Holmes' 1 mm T1 template (Debian package mricron-data), 181 x 217 x 181 bytes.
constexpr const char* HeadMRI = "/usr/share/mricron/templates/ch2.nii.gz";

// The skin: the MRI averaged down 3x (3 mm voxels) and contoured at 40, so that the surface's
// vertices are ~3 mm apart, coarser than the texture's 4 mm checker period.
vtkSmartPointer<vtkPolyData> HeadSurface(std::string* error)
{
  if (!std::ifstream(HeadMRI).good())
  {
    *error = std::string("volume ") + HeadMRI + " is missing (install the Debian package mricron-data)";
    return nullptr;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(HeadMRI);
  vtkNew<vtkImageShrink3D> shrink;
  shrink->SetInputConnection(reader->GetOutputPort());
  shrink->SetShrinkFactors(3, 3, 3);
  shrink->AveragingOn();
  vtkNew<vtkFlyingEdges3D> skin;
  skin->SetInputConnection(shrink->GetOutputPort());
  skin->SetValue(0, 40.0);
  skin->ComputeNormalsOn();
  skin->Update();
  vtkSmartPointer<vtkPolyData> surface = skin->GetOutput();
  if (surface->GetNumberOfPoints() == 0)
  {
    *error = std::string("the skin isosurface of ") + HeadMRI + " is empty";
    return nullptr;
  }
  return surface;
}

// A 64^3 RGB tile with 1 mm voxels: a checker of 2-voxel cells (orange / blue) whose brightness
// varies slowly along z. Repeated in every direction it covers the head. Its level 2 (4-voxel
// parents) averages every checker cell pair to the mean colour, so the pyramid keeps only the slow
// variation.
vtkSmartPointer<vtkImageData> CheckerTile()
{
  constexpr int n = 64;
  auto tile = vtkSmartPointer<vtkImageData>::New();
  tile->SetDimensions(n, n, n);
  tile->SetSpacing(1.0, 1.0, 1.0);
  vtkNew<vtkFloatArray> rgb;
  rgb->SetName("rgb");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  const float orange[3] = { 0.95f, 0.55f, 0.15f };
  const float blue[3] = { 0.15f, 0.35f, 0.85f };
  for (int k = 0; k < n; ++k)
  {
    const float light = 0.75f + 0.25f * static_cast<float>(std::cos(2.0 * 3.141592653589793 * k / n));
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const float* c = ((i / 2 + j / 2 + k / 2) % 2) ? orange : blue;
        const vtkIdType id = (static_cast<vtkIdType>(k) * n + j) * n + i;
        for (int ch = 0; ch < 3; ++ch)
        {
          rgb->SetTypedComponent(id, ch, light * c[ch]);
        }
      }
    }
  }
  tile->GetPointData()->SetScalars(rgb);
  return tile;
}

bool HeadScene(vtkRenderWindow* window, int method, double sampleSpacing, std::string* error)
{
  vtkSmartPointer<vtkPolyData> surface = HeadSurface(error);
  if (!surface)
  {
    return false;
  }
  vtkNew<vtkTxkProbeVolumeTexture> probe;
  probe->SetInputData(0, surface);
  probe->SetVolumeData(CheckerTile());
  probe->SetMethod(method);
  probe->SetWrapX(vtkTxkProbeVolumeTexture::REPEAT);
  probe->SetWrapY(vtkTxkProbeVolumeTexture::REPEAT);
  probe->SetWrapZ(vtkTxkProbeVolumeTexture::REPEAT);
  probe->SetSampleSpacing(sampleSpacing);
  probe->Update();
  vtkDataArray* sampled = probe->GetOutput()->GetPointData()->GetArray("VolumeTexture");
  if (!sampled)
  {
    *error = "the probe produced no colours";
    return false;
  }
  // Display colours: the linear values, clamped and quantised (no colour map).
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(sampled->GetNumberOfTuples());
  for (vtkIdType id = 0; id < sampled->GetNumberOfTuples(); ++id)
  {
    for (int ch = 0; ch < 3; ++ch)
    {
      const double v = std::min(1.0, std::max(0.0, sampled->GetComponent(id, ch)));
      colors->SetTypedComponent(id, ch, static_cast<unsigned char>(std::lround(255.0 * v)));
    }
  }
  vtkNew<vtkPolyData> shown;
  shown->ShallowCopy(probe->GetOutput());
  shown->GetPointData()->SetScalars(colors);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(shown);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.8);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0.16, 0.17, 0.2);
  renderer->AddActor(actor);
  window->AddRenderer(renderer);
  // From the right, in front and a little above (voxel axes: +x right, +y anterior, +z up).
  double bounds[6];
  surface->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + 350.0, centre[1] + 550.0, centre[2] + 40.0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  camera->Zoom(1.6);
  renderer->ResetCameraClippingRange();
  return true;
}

} // namespace

std::vector<Scene> VolumeScenes()
{
  return {
    { "volume-head-nearest",
      "Head MRI skin coloured from a repeating 4 mm 3D checker tile, nearest voxel: aliased",
      [](vtkRenderWindow* w, const std::string&, std::string* e) {
        return HeadScene(w, vtkTxkProbeVolumeTexture::NEAREST, 0.0, e);
      } },
    { "volume-head-trilinear",
      "The same with trilinear lookups: still aliased (the ~3 mm vertices undersample the checker)",
      [](vtkRenderWindow* w, const std::string&, std::string* e) {
        return HeadScene(w, vtkTxkProbeVolumeTexture::TRILINEAR, 0.0, e);
      } },
    { "volume-head-mip-fine",
      "3D mip pyramid, footprint 1.5 mm (half the vertex spacing): less, but some aliasing left",
      [](vtkRenderWindow* w, const std::string&, std::string* e) {
        return HeadScene(w, vtkTxkProbeVolumeTexture::MIP_TRILINEAR, 1.5, e);
      } },
    { "volume-head-mip-vertex",
      "3D mip pyramid, footprint 3 mm (the vertex spacing): no aliasing, the slow shading stays",
      [](vtkRenderWindow* w, const std::string&, std::string* e) {
        return HeadScene(w, vtkTxkProbeVolumeTexture::MIP_TRILINEAR, 3.0, e);
      } },
    { "volume-head-mip-coarse",
      "3D mip pyramid, footprint 12 mm: the checker's mean colour, shading blurred",
      [](vtkRenderWindow* w, const std::string&, std::string* e) {
        return HeadScene(w, vtkTxkProbeVolumeTexture::MIP_TRILINEAR, 12.0, e);
      } },
  };
}

} // namespace txkgallery
