#include "vtkTxkTextureSampling.h"

#include "vtkTxkImageReader.h"

#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <vector>

namespace vtkTxk
{

txk::SampleOptions MakeSampleOptions(int filterMethod, int wrapU, int wrapV, const double border[4],
  int lodRule, double lodBias, int maxAnisotropy, int probeWeights)
{
  txk::SampleOptions options;
  options.Method = static_cast<txk::FilterMethod>(filterMethod);
  options.WrapU = static_cast<txk::WrapMode>(wrapU);
  options.WrapV = static_cast<txk::WrapMode>(wrapV);
  for (int c = 0; c < 4; ++c)
  {
    options.Border[c] = static_cast<float>(border[c]);
  }
  options.Rule = static_cast<txk::LodRule>(lodRule);
  options.LodBias = lodBias;
  options.MaxAnisotropy = std::max(1, maxAnisotropy);
  options.ProbeWeights = probeWeights == 1 ? txk::ProbeWeighting::Gaussian : txk::ProbeWeighting::Box;
  return options;
}

const char* FilterMethodName(int filterMethod)
{
  static const char* const names[] = { "Point", "Bilinear", "MipNearestLevelPoint",
    "MipBothLevelsPoint", "MipNearestLevelBilinear", "Trilinear", "Anisotropic", "EWA", "Area" };
  return filterMethod >= 0 && filterMethod < 9 ? names[filterMethod] : "(unknown)";
}

const char* WrapModeName(int wrapMode)
{
  static const char* const names[] = { "Clamp", "Repeat", "Mirror", "Border" };
  return wrapMode >= 0 && wrapMode < 4 ? names[wrapMode] : "(unknown)";
}

std::shared_ptr<const txk::MipPyramid> TexturePyramidCache::Get(
  vtkImageData* image, TextureColorSpace space, std::string* error)
{
  if (this->Pyramid && image == this->Image && image->GetMTime() == this->ImageTime &&
    space == this->Space)
  {
    return this->Pyramid;
  }
  this->Clear();
  auto level0 = ToTextureImage(image, space, error);
  if (!level0)
  {
    return nullptr;
  }
  this->Pyramid = std::make_shared<const txk::MipPyramid>(std::move(*level0));
  this->Image = image;
  this->ImageTime = image->GetMTime();
  this->Space = space;
  ++this->Builds;
  return this->Pyramid;
}

namespace
{
// Keeps the error messages of an internal reader, so that the filter reports one error of its own.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    // The text is "ERROR: In <file>, line <n>\n<object>: <message>\n\n"; keep the message.
    std::string text = callData ? static_cast<const char*>(callData) : "";
    const std::size_t newline = text.find('\n');
    const std::size_t colon = text.find("): ", newline == std::string::npos ? 0 : newline);
    if (colon != std::string::npos)
    {
      text = text.substr(colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    if (this->Message.empty())
    {
      this->Message = text;
    }
  }
  std::string Message;
};

// The file's modification time (0 when it cannot be known), to notice a rewritten file.
long long FileModificationTime(const std::string& fileName)
{
  std::error_code failed;
  const auto time = std::filesystem::last_write_time(fileName, failed);
  return failed ? 0 : static_cast<long long>(time.time_since_epoch().count());
}
} // namespace

std::shared_ptr<const txk::MipPyramid> TexturePyramidCache::GetFromFile(
  const std::string& fileName, TextureColorSpace space, std::string* error)
{
  const long long fileTime = FileModificationTime(fileName);
  if (this->Pyramid && fileName == this->FileName && fileTime == this->FileTime && space == this->Space)
  {
    return this->Pyramid;
  }
  this->Clear();

  vtkNew<vtkTxkImageReader> reader;
  vtkNew<ErrorCollector> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(fileName.c_str());
  std::vector<txk::TextureImage> levels;
  for (int k = 0; k == 0 || k < reader->GetNumberOfMipLevels(); ++k)
  {
    reader->SetMipLevel(k);
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    if (!errors->Message.empty() || image->GetNumberOfPoints() == 0)
    {
      std::string why = errors->Message.empty() ? "it holds no image" : errors->Message;
      while (!why.empty() && why.back() == '.')
      {
        why.pop_back();
      }
      *error = "the pyramid file '" + fileName + "' could not be read (" + why + ")";
      return nullptr;
    }
    if (k == 0 && reader->GetNumberOfMipLevels() < 2 && image->GetNumberOfPoints() > 1)
    {
      int dims[3];
      image->GetDimensions(dims);
      *error = "'" + fileName + "' is not mip-mapped (it holds one " + std::to_string(dims[0]) +
        " x " + std::to_string(dims[1]) +
        " image); write its levels with maketx or oiiotool -otex, or connect the image to port 1";
      return nullptr;
    }
    std::string why;
    auto level = ToTextureImage(image, space, &why);
    if (!level)
    {
      *error = "mip level " + std::to_string(k) + " of '" + fileName + "': " + why;
      return nullptr;
    }
    levels.push_back(std::move(*level));
  }
  std::string why;
  auto pyramid = txk::MipPyramid::FromLevels(std::move(levels), &why);
  if (!pyramid)
  {
    *error = "'" + fileName + "' is not a consistent mip pyramid: " + why;
    return nullptr;
  }
  this->Pyramid = std::make_shared<const txk::MipPyramid>(std::move(*pyramid));
  this->FileName = fileName;
  this->FileTime = fileTime;
  this->Space = space;
  ++this->Builds;
  return this->Pyramid;
}

std::shared_ptr<const txk::MipPyramid> TexturePyramidCache::Get(
  vtkImageData* image, const char* fileName, TextureColorSpace space, std::string* error)
{
  if (fileName && *fileName)
  {
    return this->GetFromFile(fileName, space, error);
  }
  if (!this->FileName.empty())
  {
    this->Clear(); // the file's pyramid must not stand in for the image's
  }
  return this->Get(image, space, error);
}

void TexturePyramidCache::Clear()
{
  this->Pyramid.reset();
  this->Image = nullptr;
  this->ImageTime = 0;
  this->FileName.clear();
  this->FileTime = 0;
}

void ReportPyramid(vtkFieldData* fd, const txk::MipPyramid& pyramid, const std::string& sourceFile)
{
  vtkNew<vtkStringArray> source;
  source->SetName("TexturePyramidSource");
  source->InsertNextValue(sourceFile.empty() ? "built" : "file");
  fd->AddArray(source);
  if (!sourceFile.empty())
  {
    vtkNew<vtkStringArray> file;
    file->SetName("TexturePyramidFile");
    file->InsertNextValue(sourceFile);
    fd->AddArray(file);
  }
  vtkNew<vtkIntArray> levels;
  levels->SetName("TextureLevels");
  levels->InsertNextValue(pyramid.NumberOfLevels());
  vtkNew<vtkIntArray> built;
  built->SetName("TextureLevelsBuilt");
  built->InsertNextValue(pyramid.NumberOfLevelsBuilt());
  vtkNew<vtkIdTypeArray> bytes;
  bytes->SetName("TextureMemoryBytes");
  bytes->InsertNextValue(static_cast<vtkIdType>(pyramid.MemoryBytes()));
  fd->AddArray(levels);
  fd->AddArray(built);
  fd->AddArray(bytes);
}

}
