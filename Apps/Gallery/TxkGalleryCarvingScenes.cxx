// Issue 6, carving: a real head MRI and the Shepp-Logan phantom carved out of procedural wood and
// marble, rendered as RGBA volumes (vtkTxkCarveVolume) and as a carved surface
// (vtkTxkCarveSurface + vtkTxkApplySolidTexture). The pieces are txk-carve's (Apps/Carve), so
// these images are what the app renders.
#include "TxkGalleryScenes.h"

#include "TxkCarveScene.h"

#include "vtkTxkApplySolidTexture.h"
#include "vtkTxkCarveSurface.h"
#include "vtkTxkCarveVolume.h"
#include "vtkTxkProceduralTexture.h"

#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkImplicitFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"

namespace txkgallery
{
namespace
{
vtkSmartPointer<vtkImageData> SmoothedHead(std::string* error)
{
  vtkSmartPointer<vtkImageData> head = txkcarve::ReadVolume(txkcarve::DefaultHeadFile, error);
  return head ? txkcarve::Smooth(head, 1.0) : nullptr;
}

bool CarvedVolume(vtkRenderWindow* window, vtkImageData* volume, const std::string& material,
  vtkPiecewiseFunction* opacity, bool cutAway, txkcarve::View view, double zoom, std::string* error)
{
  vtkSmartPointer<vtkTxkProceduralTexture> texture = txkcarve::MakeMaterial(material, volume);
  vtkNew<vtkTxkCarveVolume> carve;
  carve->SetInputData(volume);
  carve->SetSolidTexture(texture);
  carve->SetOpacityFunction(opacity);
  if (cutAway)
  {
    carve->SetCarvingFunction(txkcarve::MakeCutAway(volume));
  }
  carve->Update();
  if (carve->GetOutput()->GetNumberOfPoints() == 0)
  {
    *error = "carving the volume failed";
    return false;
  }
  window->SetSize(SceneWidth, SceneHeight);
  txkcarve::AddVolumeRenderer(window, carve->GetOutput(), view, zoom);
  return true;
}

bool HeadWoodCutAway(vtkRenderWindow* window, const std::string&, std::string* error)
{
  vtkSmartPointer<vtkImageData> head = SmoothedHead(error);
  return head &&
    CarvedVolume(window, head, "wood", txkcarve::MakeOpacityRamp(40.0, 70.0, 1.0), true,
      txkcarve::View::FrontLeft, 1.0, error);
}

bool HeadMarble(vtkRenderWindow* window, const std::string&, std::string* error)
{
  vtkSmartPointer<vtkImageData> head = SmoothedHead(error);
  return head &&
    CarvedVolume(window, head, "marble", txkcarve::MakeOpacityRamp(40.0, 70.0, 1.0), false,
      txkcarve::View::FrontRight, 1.0, error);
}

bool PhantomCutAway(vtkRenderWindow* window, const std::string&, std::string* error)
{
  vtkSmartPointer<vtkImageData> phantom = txkcarve::Smooth(txkcarve::MakePhantom(128), 1.0);
  return CarvedVolume(window, phantom, "marble", txkcarve::MakePhantomOpacity(), true,
    txkcarve::View::FrontLeft, 1.35, error);
}

bool HeadWoodSurface(vtkRenderWindow* window, const std::string&, std::string* error)
{
  vtkSmartPointer<vtkImageData> head = SmoothedHead(error);
  if (!head)
  {
    return false;
  }
  vtkNew<vtkTxkCarveSurface> carve;
  carve->SetInputData(head);
  carve->SetIsoValue(55.0);
  carve->SetCarvingFunction(txkcarve::MakeCutAway(head));
  vtkNew<vtkTxkApplySolidTexture> apply;
  apply->SetInputConnection(carve->GetOutputPort());
  apply->SetTexture(txkcarve::MakeMaterial("wood", head));
  apply->SetFootprintModeToEdgeLength();
  apply->Update();
  vtkPolyData* surface = vtkPolyData::SafeDownCast(apply->GetOutput());
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    *error = "the carved surface is empty";
    return false;
  }
  window->SetSize(SceneWidth, SceneHeight);
  txkcarve::AddSurfaceRenderer(window, surface, txkcarve::View::FrontLeft);
  return true;
}
} // namespace

std::vector<Scene> CarvingScenes()
{
  return {
    { "carve-head-wood-cutaway",
      "Head MRI carved out of wood, RGBA volume; a cut-away shows the rings continuing inside",
      &HeadWoodCutAway },
    { "carve-head-marble", "Head MRI carved out of marble, RGBA volume", &HeadMarble },
    { "carve-phantom-cutaway",
      "3D Shepp-Logan phantom in marble, cut away: faint brain, opaque tumours and skull",
      &PhantomCutAway },
    { "carve-head-wood-surface",
      "Head MRI as a carved wooden surface: isosurface plus cut faces, texture at the points",
      &HeadWoodSurface },
  };
}

} // namespace txkgallery
