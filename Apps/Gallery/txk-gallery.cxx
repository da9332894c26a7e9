// txk-gallery: renders Texkit's demo scenes to PNG files.
//   txk-gallery [--data DIR] [--output DIR] [--list] [--help] [SCENE ...]
#include "TxkGalleryScenes.h"

#include "vtkErrorCode.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <cstring>
#include <iostream>
#include <sys/stat.h>

namespace
{
void PrintUsage(std::ostream& out)
{
  out << "Usage: txk-gallery [--data DIR] [--output DIR] [--list] [--help] [SCENE ...]\n"
         "\n"
         "Renders Texkit's demo scenes offscreen, one PNG per scene (SCENE.png), every scene\n"
         "when none is named.\n"
         "\n"
         "  --data DIR    Texkit's Data folder (default: that of the source tree built from)\n"
         "  --output DIR  where the pictures go (default: gallery; made when missing)\n"
         "  --list        print the scenes' names and descriptions, and exit\n"
         "  --help        print this, and exit\n"
         "\n"
         "Exit status: 0 when every picture was written, 1 when a scene failed or a picture\n"
         "could not be written, 2 for a bad command line.\n";
}
} // namespace

int main(int argc, char* argv[])
{
  std::string dataDirectory = TEXKIT_DATA_DIR;
  std::string outputDirectory = "gallery";
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc)
    {
      dataDirectory = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--output") && i + 1 < argc)
    {
      outputDirectory = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--list"))
    {
      for (const auto& scene : txkgallery::AllScenes())
      {
        std::cout << scene.Name << "\t" << scene.Description << "\n";
      }
      return 0;
    }
    else if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h"))
    {
      PrintUsage(std::cout);
      return 0;
    }
    else if (argv[i][0] == '-')
    {
      std::cerr << "txk-gallery: unknown option or missing value: '" << argv[i] << "'\n\n";
      PrintUsage(std::cerr);
      return 2;
    }
    else
    {
      names.emplace_back(argv[i]);
    }
  }
  if (names.empty())
  {
    for (const auto& scene : txkgallery::AllScenes())
    {
      names.push_back(scene.Name);
    }
  }
  mkdir(outputDirectory.c_str(), 0755);

  int failures = 0;
  for (const auto& name : names)
  {
    const txkgallery::Scene* scene = txkgallery::FindScene(name);
    if (!scene)
    {
      std::cerr << "txk-gallery: no scene named '" << name << "' (see --list)\n";
      ++failures;
      continue;
    }
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    std::string error;
    if (!scene->Build(window, dataDirectory, &error))
    {
      std::cerr << "txk-gallery: " << name << ": " << error << "\n";
      ++failures;
      continue;
    }
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    const std::string path = outputDirectory + "/" + name + ".png";
    writer->SetFileName(path.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    // The writer reports a file it cannot open (a missing or read-only folder) only through its
    // error code and a message of its own.
    if (writer->GetErrorCode() != vtkErrorCode::NoError)
    {
      std::cerr << "txk-gallery: " << name << ": cannot write '" << path << "'\n";
      ++failures;
      continue;
    }
    std::cout << "wrote " << path << "  (" << scene->Description << ")\n";
  }
  return failures == 0 ? 0 : 1;
}
