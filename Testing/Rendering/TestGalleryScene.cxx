// Renders one gallery scene and compares it with its baseline:
//   TestGalleryScene <scene> [--exact N] -D <Data> -V <baseline.png> -T <temporary folder>
// Every scene goes through VTK's regression comparison (which forgives small shifts and local
// averages, as GPU and Mesa differences need). Scenes drawn pixel for pixel from Texkit's own
// software filtering (vtkTxkTextureRenderer, the procedural plane) are deterministic, and so are
// the bump and displacement scenes on Mesa's llvmpipe, so with --exact N their pixels must also
// equal the baseline's within N levels of 255 in every channel: VTK's tolerant metric alone passed
// a changed EWA filter (8 % of pixels more than 8 levels off) and the bumped sphere against the
// displaced one's baseline.
#include "TxkGalleryScenes.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkTesting.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"
#include "vtkPointData.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
// The largest channel difference between the window's RGB and the baseline's; -1 when the sizes
// or formats differ or the baseline cannot be read.
int LargestPixelDifference(vtkRenderWindow* window, const char* baseline, long long* differing)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline);
  reader->Update();
  vtkImageData* a = grab->GetOutput();
  vtkImageData* b = reader->GetOutput();
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!pa || !pb || da[0] != db[0] || da[1] != db[1] || pb->GetNumberOfComponents() < 3)
  {
    return -1;
  }
  int largest = 0;
  *differing = 0;
  for (vtkIdType p = 0; p < pa->GetNumberOfTuples(); ++p)
  {
    int pixel = 0;
    for (int c = 0; c < 3; ++c)
    {
      pixel = std::max(pixel, std::abs(int(pa->GetValue(p * pa->GetNumberOfComponents() + c)) -
                                int(pb->GetValue(p * pb->GetNumberOfComponents() + c))));
    }
    largest = std::max(largest, pixel);
    *differing += pixel > 0;
  }
  return largest;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestGalleryScene <scene> [--exact N] -D <data> -V <baseline> -T <temp>\n";
    return EXIT_FAILURE;
  }
  const txkgallery::Scene* scene = txkgallery::FindScene(argv[1]);
  if (!scene)
  {
    std::cerr << "no scene named '" << argv[1] << "'\n";
    return EXIT_FAILURE;
  }
  int exactTolerance = -1; // off
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--exact" && i + 1 < argc)
    {
      exactTolerance = std::atoi(argv[++i]);
      continue;
    }
    args.push_back(argv[i]);
  }
  vtkNew<vtkTesting> testing;
  testing->AddArguments(static_cast<int>(args.size()), args.data());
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
  if (result != vtkTesting::PASSED)
  {
    return EXIT_FAILURE;
  }
  if (exactTolerance >= 0)
  {
    long long differing = 0;
    const int largest = LargestPixelDifference(window, testing->GetValidImageFileName(), &differing);
    std::cout << scene->Name << ": largest channel difference from the baseline " << largest << ", "
              << differing << " pixels differ (allowed: " << exactTolerance << ")\n";
    if (largest < 0 || largest > exactTolerance)
    {
      std::cerr << scene->Name << ": the image differs pixel for pixel from its baseline by "
                << largest << " levels (more than " << exactTolerance << ")\n";
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
