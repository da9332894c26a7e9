#include "vtkTxkTextureSampling.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"

#include <algorithm>

namespace vtkTxk
{

txk::SampleOptions MakeSampleOptions(int filterMethod, int wrapU, int wrapV, const double border[4],
  int lodRule, double lodBias, int maxAnisotropy)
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

void TexturePyramidCache::Clear()
{
  this->Pyramid.reset();
  this->Image = nullptr;
  this->ImageTime = 0;
}

void ReportPyramid(vtkFieldData* fd, const txk::MipPyramid& pyramid)
{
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
