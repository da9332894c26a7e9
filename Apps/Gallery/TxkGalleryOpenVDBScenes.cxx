// Issue 5, OpenVDB: a level-set torus written to a .vdb file by vtkTxkOpenVDBWriter (sparse: only
// the narrow band is active), read back by vtkTxkOpenVDBReader twice, densely (contoured at 0) and
// sparsely (the outline of every 8^3 brick the file holds), so the picture shows both the surface
// and how little of the grid the file keeps.
#include "TxkGalleryScenes.h"

#include "vtkTxkOpenVDBReader.h"
#include "vtkTxkOpenVDBWriter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOutlineFilter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace txkgallery
{
namespace
{
// A torus (ring radius 1, tube radius 0.35, axis tilted 30 degrees about x) as a signed distance,
// clamped to a band of 3 voxels: a narrow-band level set like those OpenVDB files hold.
vtkSmartPointer<vtkImageData> TorusLevelSet(double voxel, double band)
{
  const int n = static_cast<int>(std::ceil(1.5 / voxel));
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(-n, n, -n, n, -n, n);
  image->SetSpacing(voxel, voxel, voxel);
  image->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkFloatArray> distance;
  distance->SetName("torus");
  distance->SetNumberOfTuples(image->GetNumberOfPoints());
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  vtkIdType id = 0;
  for (int k = -n; k <= n; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i, ++id)
      {
        const double x = i * voxel, y = c * j * voxel - s * k * voxel, z = s * j * voxel + c * k * voxel;
        const double ring = std::sqrt(x * x + y * y) - 1.0;
        const double d = std::sqrt(ring * ring + z * z) - 0.35;
        distance->SetValue(id, static_cast<float>(std::max(-band, std::min(band, d))));
      }
  image->GetPointData()->SetScalars(distance);
  // Only the band is active; the inside keeps its value (-band) but inactive, as in a level set.
  vtkNew<vtkUnsignedCharArray> active;
  active->SetName("TxkActive");
  active->SetNumberOfTuples(image->GetNumberOfPoints());
  for (id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    active->SetValue(id, std::abs(distance->GetValue(id)) < band ? 1 : 0);
  }
  image->GetPointData()->AddArray(active);
  return image;
}

bool OpenVDBTorus(vtkRenderWindow* window, const std::string&, std::string* error)
{
  const double voxel = 0.025, band = 3.0 * voxel;
  const std::string path = (std::filesystem::temp_directory_path() /
    ("txk-gallery-torus-" + std::to_string(static_cast<long>(getpid())) + ".vdb")).string();
  vtkNew<vtkTxkOpenVDBWriter> writer;
  writer->SetInputData(TorusLevelSet(voxel, band));
  writer->SetFileName(path.c_str());
  writer->SetBackground(band);
  if (writer->Write() != 1 || writer->GetActiveVoxelCount() == 0)
  {
    *error = "writing " + path + " failed";
    return false;
  }

  vtkNew<vtkTxkOpenVDBReader> dense;
  dense->SetFileName(path.c_str());
  dense->Update();
  vtkNew<vtkTxkOpenVDBReader> sparse;
  sparse->SetFileName(path.c_str());
  sparse->SetOutputModeToSparse();
  sparse->Update();
  std::remove(path.c_str());
  auto image = vtkImageData::SafeDownCast(dense->GetOutputDataObject(0));
  auto bricks = vtkMultiBlockDataSet::SafeDownCast(sparse->GetOutputDataObject(0));
  if (!image || image->GetNumberOfPoints() == 0 || !bricks || bricks->GetNumberOfBlocks() == 0)
  {
    *error = "reading " + path + " back failed";
    return false;
  }

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(contour->GetOutputPort());
  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputConnection(normals->GetOutputPort());
  surfaceMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> surface;
  surface->SetMapper(surfaceMapper);
  surface->GetProperty()->SetColor(0.85, 0.55, 0.25);
  surface->GetProperty()->SetSpecular(0.3);
  surface->GetProperty()->SetSpecularPower(30.0);

  vtkNew<vtkOutlineFilter> outlines;
  outlines->SetInputData(bricks);
  outlines->SetCompositeStyleToLeafs(); // one box per 8^3 brick
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outlines->GetOutputPort());
  vtkNew<vtkActor> boxes;
  boxes->SetMapper(outlineMapper);
  boxes->GetProperty()->SetColor(0.45, 0.65, 0.95);
  boxes->GetProperty()->SetOpacity(0.35);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(surface);
  renderer->AddActor(boxes);
  renderer->SetBackground(0.08, 0.09, 0.12);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1.2, 3.0, 3.6);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Zoom(1.25);
  return true;
}
} // namespace

std::vector<Scene> OpenVDBScenes()
{
  return {
    { "openvdb-torus",
      "A level-set torus written to .vdb and read back: the contour at 0, and the file's 8^3 bricks",
      &OpenVDBTorus },
  };
}

} // namespace txkgallery
