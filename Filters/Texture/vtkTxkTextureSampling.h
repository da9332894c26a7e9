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
  int lodRule, double lodBias, int maxAnisotropy, int probeWeights = 0);

/// Names of the enumerations, for PrintSelf and messages.
const char* FilterMethodName(int filterMethod);
const char* WrapModeName(int wrapMode);

/// The mip pyramid of one texture image. It is built again only when the image (its pointer or its
/// modification time) or the colour space changes; its levels are built lazily by the kernel.
/// Or the pyramid stored in a mip-mapped file (maketx, oiiotool -otex), read again only when the
/// file name, the file's modification time or the colour space changes.
class TexturePyramidCache
{
public:
  /// The pyramid, or nullptr with a sentence in *error when the image cannot be a texture.
  std::shared_ptr<const txk::MipPyramid> Get(
    vtkImageData* image, TextureColorSpace space, std::string* error);
  /// The pyramid whose levels are those of the file's first subimage, read with vtkTxkImageReader
  /// (so its colour space is the reader's: "oiio:ColorSpace", or the convention of the pixel type,
  /// unless space says otherwise); levels the file lacks below its last one are built. nullptr with
  /// a sentence in *error for a missing or unreadable file, one that is not mip-mapped, or levels
  /// that are not the halved sizes of the levels before them.
  std::shared_ptr<const txk::MipPyramid> GetFromFile(
    const std::string& fileName, TextureColorSpace space, std::string* error);
  /// The pyramid of the file when fileName is set (not empty), else that of the image.
  std::shared_ptr<const txk::MipPyramid> Get(
    vtkImageData* image, const char* fileName, TextureColorSpace space, std::string* error);
  /// How many times a pyramid has been made from an image or read from a file (for tests of the caching).
  int GetNumberOfBuilds() const { return this->Builds; }
  /// The file the current pyramid was read from (empty when it was built from an image).
  const std::string& GetFileName() const { return this->FileName; }
  void Clear();

private:
  std::shared_ptr<const txk::MipPyramid> Pyramid;
  const vtkImageData* Image = nullptr;
  vtkMTimeType ImageTime = 0;
  std::string FileName;
  long long FileTime = 0;
  TextureColorSpace Space = TextureColorSpace::Automatic;
  int Builds = 0;
};

/// Adds "TextureLevels", "TextureLevelsBuilt" and "TextureMemoryBytes" (what is held so far) to fd,
/// and "TexturePyramidSource": "built" (from the image) or "file", with the file in
/// "TexturePyramidFile" when it was read from one (sourceFile not empty).
void ReportPyramid(
  vtkFieldData* fd, const txk::MipPyramid& pyramid, const std::string& sourceFile = std::string());
}

#endif
