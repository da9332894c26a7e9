// What vtkTxkApplyTexture and vtkTxkTextureRenderer share: the sampler options from their integer
// properties, and the texture's mip pyramid kept across updates (private to Texkit::FiltersTexture).
#ifndef vtkTxkTextureSampling_h
#define vtkTxkTextureSampling_h

#include "vtkTxkTextureImageConversion.h"

#include "vtkType.h"

#include "txk/MipPyramid.h"
#include "txk/TextureSampler.h"

#include <memory>
#include <string>

class vtkFieldData;
class vtkImageData;

namespace vtkTxk
{
/// The kernel's options from the filters' properties (enumerations numbered as in the kernel).
txk::SampleOptions MakeSampleOptions(int filterMethod, int wrapU, int wrapV, const double border[4],
  int lodRule, double lodBias, int maxAnisotropy);

/// Names of the enumerations, for PrintSelf and messages.
const char* FilterMethodName(int filterMethod);
const char* WrapModeName(int wrapMode);

/// The mip pyramid of one texture image. It is built again only when the image (its pointer or its
/// modification time) or the colour space changes; its levels are built lazily by the kernel.
class TexturePyramidCache
{
public:
  /// The pyramid, or nullptr with a sentence in *error when the image cannot be a texture.
  std::shared_ptr<const txk::MipPyramid> Get(
    vtkImageData* image, TextureColorSpace space, std::string* error);
  /// How many times a pyramid has been made from an image (for tests of the caching).
  int GetNumberOfBuilds() const { return this->Builds; }
  void Clear();

private:
  std::shared_ptr<const txk::MipPyramid> Pyramid;
  const vtkImageData* Image = nullptr;
  vtkMTimeType ImageTime = 0;
  TextureColorSpace Space = TextureColorSpace::Automatic;
  int Builds = 0;
};

/// Adds "TextureLevels", "TextureLevelsBuilt" and "TextureMemoryBytes" (what is built so far) to fd.
void ReportPyramid(vtkFieldData* fd, const txk::MipPyramid& pyramid);
}

#endif
