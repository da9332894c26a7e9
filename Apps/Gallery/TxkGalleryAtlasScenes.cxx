// Gallery scenes of issue 7: texture atlases (vtkTxkTextureAtlas) of the Wuson.
#include "TxkGalleryScenes.h"

#include "vtkTxkTextureAtlas.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <fstream>

namespace txkgallery
{
namespace
{

constexpr int AtlasResolution = 1024;

// The Wuson (assimp-testmodels), exact duplicate points merged, smooth normals without splitting
// (the atlas then carries them into every seam copy), and its atlas at 1024^2 with 2 mip levels.
vtkSmartPointer<vtkPolyData> WusonAtlas(std::string* error)
{
  const std::string path = std::string(TEXKIT_ASSIMP_MODELS) + "/PLY/Wuson.ply";
  if (!std::ifstream(path).good())
  {
    *error = "mesh " + path + " is missing (install the Debian package assimp-testmodels)";
    return nullptr;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(reader->GetOutputPort());
  clean->SetTolerance(0.0);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(clean->GetOutputPort());
  normals->SplittingOff();
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputConnection(normals->GetOutputPort());
  atlas->SetResolution(AtlasResolution);
  atlas->SetMipLevels(2);
  atlas->Update();
  vtkSmartPointer<vtkPolyData> result = atlas->GetOutput();
  if (result->GetNumberOfCells() == 0)
  {
    *error = "the Wuson's atlas is empty";
    return nullptr;
  }
  return result;
}

// A checkerboard of 16-texel squares over the whole atlas texture, sampled nearest (the same on
// any driver): on a low-distortion atlas the squares come out square and of one size everywhere.
vtkSmartPointer<vtkTexture> Checkerboard()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(AtlasResolution, AtlasResolution, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < AtlasResolution; ++y)
  {
    for (int x = 0; x < AtlasResolution; ++x)
    {
      const bool light = ((x / 16) + (y / 16)) % 2 == 0;
      unsigned char* p = pixels + 3 * (y * AtlasResolution + x);
      p[0] = light ? 235 : 40;
      p[1] = light ? 225 : 70;
      p[2] = light ? 200 : 140;
    }
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOff();
  texture->MipmapOff();
  return texture;
}

vtkSmartPointer<vtkRenderer> NewRenderer(vtkRenderWindow* window)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0.16, 0.17, 0.2);
  window->AddRenderer(renderer);
  window->SetSize(SceneWidth, SceneHeight);
  window->SetMultiSamples(0); // multisampling differs between drivers
  return renderer;
}

void FrameWuson(vtkRenderer* renderer)
{
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(-60.0);
  renderer->GetActiveCamera()->Elevation(15.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.4);
}

bool AtlasChecker(vtkRenderWindow* window, const std::string&, std::string* error)
{
  vtkSmartPointer<vtkPolyData> mesh = WusonAtlas(error);
  if (!mesh)
  {
    return false;
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(Checkerboard());
  actor->GetProperty()->SetAmbient(0.3);
  actor->GetProperty()->SetDiffuse(0.8);
  vtkSmartPointer<vtkRenderer> renderer = NewRenderer(window);
  renderer->AddActor(actor);
  FrameWuson(renderer);
  return true;
}

// The packed atlas as a picture: every uv triangle in the plane, one colour per chart, chart
// outlines in black on a white page, the unit square's border in grey.
bool AtlasLayout(vtkRenderWindow* window, const std::string&, std::string* error)
{
  vtkSmartPointer<vtkPolyData> mesh = WusonAtlas(error);
  if (!mesh)
  {
    return false;
  }
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  vtkNew<vtkPoints> flat;
  flat->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    flat->SetPoint(p, tcoords->GetComponent(p, 0), tcoords->GetComponent(p, 1), 0.0);
  }
  vtkNew<vtkPolyData> layout;
  layout->SetPoints(flat);
  layout->SetPolys(mesh->GetPolys());
  // A colour per chart from a fixed hash of its id (neighbouring ids get unrelated hues).
  vtkDataArray* chartIds = mesh->GetCellData()->GetArray("ChartId");
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const auto id = static_cast<unsigned>(chartIds->GetTuple1(c));
    const unsigned hash = (id + 1) * 2654435761U;
    for (int k = 0; k < 3; ++k)
    {
      colours->SetValue(3 * c + k, static_cast<unsigned char>(90 + ((hash >> (8 * k + 3)) % 150)));
    }
  }
  layout->GetCellData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> fill;
  fill->SetInputData(layout);
  fill->SetColorModeToDirectScalars();
  fill->SetScalarModeToUseCellData();
  vtkNew<vtkActor> fillActor;
  fillActor->SetMapper(fill);
  fillActor->GetProperty()->LightingOff();

  // Seams are split, so chart outlines are the boundary edges of the flattened mesh.
  vtkNew<vtkPolyData> plain;
  plain->SetPoints(flat);
  plain->SetPolys(mesh->GetPolys());
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(plain);
  edges->BoundaryEdgesOn();
  edges->FeatureEdgesOff();
  edges->NonManifoldEdgesOff();
  edges->ManifoldEdgesOff();
  edges->ColoringOff();
  vtkNew<vtkPolyDataMapper> outline;
  outline->SetInputConnection(edges->GetOutputPort());
  outline->ScalarVisibilityOff();
  vtkNew<vtkActor> outlineActor;
  outlineActor->SetMapper(outline);
  outlineActor->GetProperty()->SetColor(0.0, 0.0, 0.0);
  outlineActor->GetProperty()->LightingOff();
  outlineActor->SetPosition(0.0, 0.0, 1e-3);

  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(0, 0, 0);
  corners->InsertNextPoint(1, 0, 0);
  corners->InsertNextPoint(1, 1, 0);
  corners->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> loop;
  const vtkIdType ids[5] = { 0, 1, 2, 3, 0 };
  loop->InsertNextCell(5, ids);
  vtkNew<vtkPolyData> square;
  square->SetPoints(corners);
  square->SetLines(loop);
  vtkNew<vtkPolyDataMapper> squareMapper;
  squareMapper->SetInputData(square);
  vtkNew<vtkActor> squareActor;
  squareActor->SetMapper(squareMapper);
  squareActor->GetProperty()->SetColor(0.45, 0.45, 0.45);
  squareActor->GetProperty()->LightingOff();

  vtkSmartPointer<vtkRenderer> renderer = NewRenderer(window);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(fillActor);
  renderer->AddActor(outlineActor);
  renderer->AddActor(squareActor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.5, 0.5, 0.0);
  camera->SetPosition(0.5, 0.5, 5.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.52);
  renderer->ResetCameraClippingRange();
  return true;
}

// The Wuson coloured by its per-triangle L2 stretch: blue at 1 (no stretch) to red at 1.5 and
// above.
bool AtlasStretch(vtkRenderWindow* window, const std::string&, std::string* error)
{
  vtkSmartPointer<vtkPolyData> mesh = WusonAtlas(error);
  if (!mesh)
  {
    return false;
  }
  vtkNew<vtkLookupTable> colours;
  colours->SetHueRange(0.667, 0.0);
  colours->SetTableRange(1.0, 1.5);
  colours->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("L2Stretch");
  mapper->SetLookupTable(colours);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.3);
  actor->GetProperty()->SetDiffuse(0.8);
  vtkSmartPointer<vtkRenderer> renderer = NewRenderer(window);
  renderer->AddActor(actor);
  FrameWuson(renderer);
  return true;
}

} // namespace

std::vector<Scene> AtlasScenes()
{
  return {
    { "atlas-wuson-checker",
      "Checkerboard on the Wuson's texture atlas: squares nearly square and of one size mean low "
      "distortion",
      &AtlasChecker },
    { "atlas-wuson-layout",
      "The Wuson's packed atlas: uv triangles coloured by chart, black chart outlines, the unit square in grey",
      &AtlasLayout },
    { "atlas-wuson-stretch",
      "The Wuson coloured by per-triangle L2 stretch of its atlas: blue 1 (none) to red 1.5",
      &AtlasStretch },
  };
}

} // namespace txkgallery
