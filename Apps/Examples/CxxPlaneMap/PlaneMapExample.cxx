// Reads a texture, gives a sphere plane-mapped texture coordinates and writes it as .vtp.
//   txk-example-plane-map texture.png out.vtp
#include "vtkTxkImageReader.h"
#include "vtkTxkTextureMapToPlane.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkXMLPolyDataWriter.h>

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " texture.png out.vtp\n";
    return 2;
  }
  vtkNew<vtkTxkImageReader> texture;
  texture->SetFileName(argv[1]);
  texture->Update();
  int dims[3];
  texture->GetOutput()->GetDimensions(dims);
  std::cout << "texture " << dims[0] << " x " << dims[1] << ", colour space '" << texture->GetColorSpace()
            << "'\n";

  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputConnection(sphere->GetOutputPort());
  map->SetOrigin(-0.5, -0.5, 0.0); // the sphere's silhouette fills the unit square of (u, v)
  map->SetAxisI(1.0, 0.0, 0.0);
  map->SetAxisJ(0.0, 1.0, 0.0);

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(map->GetOutputPort());
  writer->SetFileName(argv[2]);
  writer->Write();

  double range[2][2];
  vtkDataArray* tcoords = map->GetPolyDataOutput()->GetPointData()->GetTCoords();
  tcoords->GetRange(range[0], 0);
  tcoords->GetRange(range[1], 1);
  std::cout << "u in [" << range[0][0] << ", " << range[0][1] << "], v in [" << range[1][0] << ", "
            << range[1][1] << "]\n";
  return dims[0] > 0 && tcoords ? 0 : 1;
}
