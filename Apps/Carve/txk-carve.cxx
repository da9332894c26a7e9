// txk-carve: renders a density volume (by default the MNI "Colin 27" head) carved out of a
// procedural material, to PNG, and reports how much of the volume it had to evaluate.
// Run `txk-carve --help` for the options.
#include "TxkCarveScene.h"

#include "vtkTxkApplySolidTexture.h"
#include "vtkTxkCarveSurface.h"
#include "vtkTxkCarveVolume.h"
#include "vtkTxkProceduralTexture.h"

#include "vtkImageData.h"
#include "vtkImageShrink3D.h"
#include "vtkImplicitFunction.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const char* const Usage = R"(Usage: txk-carve [OPTIONS] --output IMAGE.png

Renders a density volume as if carved out of wood or marble: the colour is a procedural solid
texture evaluated in the volume's own coordinates, the opacity a ramp of the density, and carving
tools cut into the object to show the material inside.

Input (default: the MNI "Colin 27" T1 head, /usr/share/mricron/templates/ch2.nii.gz):
  --volume FILE       a NIfTI volume (.nii or .nii.gz)
  --phantom N         the 3D Shepp-Logan phantom (Yu-Ye-Wang contrast) with N^3 voxels, +-100 mm
  --shrink F          average FxFxF blocks of voxels first (a quicker, coarser preview)
  --smooth S          smooth the volume by a Gaussian of S voxels first (default 1, 0 = off; an
                      MRI's noise otherwise speckles the skin, the phantom's edges step)

Look:
  --material NAME     wood (default) or marble
  --opacity LOW,HIGH  densities where the opacity ramps from 0 to 1 (default 40,70 for a volume
                      file; for the phantom by default the brain is faint, tumours and skull
                      opaque)
  --surface           render the carved isosurface (at the density LOW, with cut faces) coloured
                      by the texture at its points, instead of the RGBA volume
  --size W,H          image size in pixels (default 640,480)
  --view left|right   camera from the front-left (default) or the front-right, above the centre

Carving (the region where the tool is negative is cut away):
  --cutaway           cut away the upper quadrant of the volume's left half (x below the centre,
                      z above it): two perpendicular cut faces
  --plane OX,OY,OZ,NX,NY,NZ
                      cut away the side of the plane through O opposite its normal N

Measurement:
  --no-reference      do not also evaluate the texture at every voxel (the reference the saving
                      is measured against); by default both runs are timed and compared

  --output FILE       the PNG to write (required)
  --help              this text

It prints the number of voxels whose colour it evaluated out of the total, the texture time of
the sparse run and of the reference, and the time saved. Rendering needs an X display (run it
under xvfb-run -a without one).
)";

bool ParseNumbers(const std::string& text, std::size_t count, std::vector<double>* values)
{
  values->clear();
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(value))
    {
      return false;
    }
    values->push_back(value);
  }
  return values->size() == count;
}

int Fail(const std::string& message)
{
  std::cerr << "txk-carve: " << message << "\n(txk-carve --help lists the options)\n";
  return EXIT_FAILURE;
}
} // namespace

int main(int argc, char* argv[])
{
  std::string volumePath = txkcarve::DefaultHeadFile;
  int phantomSize = 0;
  int shrink = 1;
  double smooth = -1.0;
  std::string material = "wood";
  std::vector<double> opacity;
  bool surface = false;
  int width = 640, height = 480;
  txkcarve::View view = txkcarve::View::FrontLeft;
  bool cutaway = false;
  std::vector<double> plane;
  bool reference = true;
  std::string output;

  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc)
      {
        return false;
      }
      *out = argv[++i];
      return true;
    };
    std::string text;
    std::vector<double> numbers;
    if (arg == "--help" || arg == "-h")
    {
      std::cout << Usage;
      return EXIT_SUCCESS;
    }
    else if (arg == "--volume" && value(&volumePath))
    {
    }
    else if (arg == "--phantom" && value(&text) && ParseNumbers(text, 1, &numbers) &&
      numbers[0] >= 2 && numbers[0] <= 512)
    {
      phantomSize = static_cast<int>(numbers[0]);
    }
    else if (arg == "--shrink" && value(&text) && ParseNumbers(text, 1, &numbers) && numbers[0] >= 1 &&
      numbers[0] <= 16)
    {
      shrink = static_cast<int>(numbers[0]);
    }
    else if (arg == "--smooth" && value(&text) && ParseNumbers(text, 1, &numbers) && numbers[0] >= 0 &&
      numbers[0] <= 10)
    {
      smooth = numbers[0];
    }
    else if (arg == "--material" && value(&material))
    {
    }
    else if (arg == "--opacity" && value(&text) && ParseNumbers(text, 2, &opacity) &&
      opacity[1] > opacity[0])
    {
    }
    else if (arg == "--surface")
    {
      surface = true;
    }
    else if (arg == "--size" && value(&text) && ParseNumbers(text, 2, &numbers) && numbers[0] >= 16 &&
      numbers[1] >= 16 && numbers[0] <= 8192 && numbers[1] <= 8192)
    {
      width = static_cast<int>(numbers[0]);
      height = static_cast<int>(numbers[1]);
    }
    else if (arg == "--view" && value(&text) && (text == "left" || text == "right"))
    {
      view = text == "left" ? txkcarve::View::FrontLeft : txkcarve::View::FrontRight;
    }
    else if (arg == "--cutaway")
    {
      cutaway = true;
    }
    else if (arg == "--plane" && value(&text) && ParseNumbers(text, 6, &plane))
    {
    }
    else if (arg == "--no-reference")
    {
      reference = false;
    }
    else if (arg == "--output" && value(&output))
    {
    }
    else
    {
      return Fail("cannot use the argument '" + arg + "' (a value is missing or malformed?)");
    }
  }
  if (output.empty())
  {
    return Fail("--output IMAGE.png is required");
  }
  if (cutaway && !plane.empty())
  {
    return Fail("use --cutaway or --plane, not both");
  }
  if (!plane.empty() && plane[3] == 0.0 && plane[4] == 0.0 && plane[5] == 0.0)
  {
    return Fail("--plane needs a normal that is not zero (a zero one has no side to cut away)");
  }

  std::string error;
  vtkSmartPointer<vtkImageData> volume =
    phantomSize > 0 ? txkcarve::MakePhantom(phantomSize) : txkcarve::ReadVolume(volumePath, &error);
  if (!volume)
  {
    return Fail(error);
  }
  if (shrink > 1)
  {
    vtkNew<vtkImageShrink3D> shrinker;
    shrinker->SetInputData(volume);
    shrinker->SetShrinkFactors(shrink, shrink, shrink);
    shrinker->AveragingOn();
    shrinker->Update();
    volume = shrinker->GetOutput();
  }
  if (smooth < 0.0)
  {
    smooth = 1.0;
  }
  if (smooth > 0.0)
  {
    volume = txkcarve::Smooth(volume, smooth);
  }
  vtkSmartPointer<vtkTxkProceduralTexture> texture = txkcarve::MakeMaterial(material, volume);
  if (!texture)
  {
    return Fail("unknown material '" + material + "' (wood or marble)");
  }
  const bool phantomOpacity = phantomSize > 0 && opacity.empty();
  if (opacity.empty())
  {
    opacity = phantomSize > 0 ? std::vector<double>{ 0.27, 0.29 } : std::vector<double>{ 40.0, 70.0 };
  }
  vtkSmartPointer<vtkImplicitFunction> tool;
  if (cutaway)
  {
    tool = txkcarve::MakeCutAway(volume);
  }
  else if (!plane.empty())
  {
    vtkNew<vtkPlane> p;
    p->SetOrigin(plane[0], plane[1], plane[2]);
    p->SetNormal(plane[3], plane[4], plane[5]);
    tool = p.GetPointer();
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  window->SetOffScreenRendering(1);
  if (surface)
  {
    vtkNew<vtkTxkCarveSurface> carve;
    carve->SetInputData(volume);
    carve->SetIsoValue(opacity[0]);
    carve->SetCarvingFunction(tool);
    vtkNew<vtkTxkApplySolidTexture> apply;
    apply->SetInputConnection(carve->GetOutputPort());
    apply->SetTexture(texture);
    apply->SetFootprintModeToEdgeLength();
    const auto start = std::chrono::steady_clock::now();
    carve->Update();
    const auto surfaceDone = std::chrono::steady_clock::now();
    apply->Update();
    const auto end = std::chrono::steady_clock::now();
    vtkPolyData* coloured = vtkPolyData::SafeDownCast(apply->GetOutput());
    if (!coloured || coloured->GetNumberOfPoints() == 0)
    {
      return Fail("the carved surface is empty (is the density LOW inside the volume's range?)");
    }
    std::printf("surface: %lld points, %lld triangles; carving function evaluated at %lld of %lld "
                "voxels; surface %.3f s, texture at the points %.3f s (%lld evaluations instead of "
                "%lld voxels)\n",
      static_cast<long long>(coloured->GetNumberOfPoints()),
      static_cast<long long>(coloured->GetNumberOfCells()),
      static_cast<long long>(carve->GetNumberOfCarvingEvaluations()),
      static_cast<long long>(carve->GetNumberOfVoxels()),
      std::chrono::duration<double>(surfaceDone - start).count(),
      std::chrono::duration<double>(end - surfaceDone).count(),
      static_cast<long long>(coloured->GetNumberOfPoints()),
      static_cast<long long>(carve->GetNumberOfVoxels()));
    txkcarve::AddSurfaceRenderer(window, coloured, view);
  }
  else
  {
    vtkSmartPointer<vtkPiecewiseFunction> ramp = phantomOpacity
      ? txkcarve::MakePhantomOpacity()
      : txkcarve::MakeOpacityRamp(opacity[0], opacity[1], 1.0);
    vtkNew<vtkTxkCarveVolume> carve;
    carve->SetInputData(volume);
    carve->SetSolidTexture(texture);
    carve->SetOpacityFunction(ramp);
    carve->SetCarvingFunction(tool);
    carve->Update();
    if (carve->GetOutput()->GetNumberOfPoints() == 0)
    {
      return Fail("carving failed (see the error above)");
    }
    const double total = static_cast<double>(carve->GetNumberOfVoxels());
    std::printf("voxels: %lld total, %lld visible (%.1f%%), texture evaluated at %lld (%.1f%%)\n",
      static_cast<long long>(carve->GetNumberOfVoxels()),
      static_cast<long long>(carve->GetNumberOfVisibleVoxels()),
      100.0 * carve->GetNumberOfVisibleVoxels() / total,
      static_cast<long long>(carve->GetNumberOfEvaluatedVoxels()),
      100.0 * carve->GetNumberOfEvaluatedVoxels() / total);
    std::printf("sparse:    texture %.3f s, filter %.3f s\n", carve->GetTextureSeconds(),
      carve->GetTotalSeconds());
    if (reference)
    {
      vtkNew<vtkTxkCarveVolume> everywhere;
      everywhere->SetInputData(volume);
      everywhere->SetSolidTexture(texture);
      everywhere->SetOpacityFunction(ramp);
      everywhere->SetCarvingFunction(tool);
      everywhere->EvaluateEverywhereOn();
      everywhere->Update();
      std::printf("reference: texture %.3f s, filter %.3f s (every voxel evaluated)\n",
        everywhere->GetTextureSeconds(), everywhere->GetTotalSeconds());
      const double saved = everywhere->GetTotalSeconds() - carve->GetTotalSeconds();
      std::printf("saved:     %.3f s (%.1f%% of the reference's filter time)\n", saved,
        100.0 * saved / everywhere->GetTotalSeconds());
    }
    txkcarve::AddVolumeRenderer(window, carve->GetOutput(), view, phantomSize > 0 ? 1.35 : 1.0);
  }

  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(output.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    return Fail("could not write " + output);
  }
  std::printf("wrote %s\n", output.c_str());
  return EXIT_SUCCESS;
}
