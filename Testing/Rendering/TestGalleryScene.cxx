// Renders one gallery scene and compares it with its baseline:
//   TestGalleryScene <scene> -D <Data> -V <baseline.png> -T <temporary folder>
#include "TxkGalleryScenes.h"

#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkTesting.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestGalleryScene <scene> -D <data> -V <baseline> -T <temp>\n";
    return EXIT_FAILURE;
  }
  const txkgallery::Scene* scene = txkgallery::FindScene(argv[1]);
  if (!scene)
  {
    std::cerr << "no scene named '" << argv[1] << "'\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArguments(argc, argv);
  const std::string dataDirectory = testing->GetDataRoot() ? testing->GetDataRoot() : "";

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  std::string error;
  if (!scene->Build(window, dataDirectory, &error))
  {
    std::cerr << scene->Name << ": " << error << "\n";
    return EXIT_FAILURE;
  }
  window->Render();
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return result == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
