// A mip-map pyramid over a TextureImage, built lazily and safely from several threads.
//
// Level 0 is the image itself; level k+1 halves level k (floor) on each side that is larger
// than 1, down to 1x1, so there are 1 + floor(log2(max(width, height))) levels.
//
// Downsampling rule (txk/MipTaps.h, shared with the 3D VolumePyramid), applied separately along x
// and along y (the 2D weights are the products):
//  - even side w = 2m: parent i is the mean of children 2i and 2i+1 (so for even sizes a parent
//    is the average of its 4 children);
//  - odd side w = 2m+1 (m >= 1): parent i (0 <= i < m) averages children 2i, 2i+1, 2i+2 with the
//    weights (m-i)/(2m+1), m/(2m+1), (i+1)/(2m+1). This 3-tap polyphase box gives every child the
//    same total weight m/(2m+1), so the level's mean is exactly the child level's mean (up to
//    float rounding; the sums are done in double);
//  - a side of 1 stays 1 (copied).
//
// Level(k) builds level k (and the coarser-than-0 levels below it that it needs) the first time
// it is asked for, once, under std::call_once; later calls are one atomic load. Levels are never
// rebuilt or freed, so references stay valid for the pyramid's lifetime. View(k) gives the same
// level as a precomputed record (texel pointer, sizes as integers and doubles, power-of-two masks)
// so that a lookup does not recompute them.
//
// FromLevels makes a pyramid whose first levels are given instead of built, e.g. the levels stored
// in a mip-mapped tiled file (OpenImageIO's maketx, oiiotool -otex). The sizes must follow the rule
// above (each side halved with floor, a side of 1 stays 1); levels past the given ones are built
// lazily from the last given one with the rule above.
#ifndef txk_MipPyramid_h
#define txk_MipPyramid_h

#include "txk/TextureImage.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace txk
{

// 1 + floor(log2(max(width, height))) for sides >= 1.
int MipLevelCount(int width, int height);

// What a lookup needs of one level, computed once when the pyramid is made (the texel pointer
// when the level is built).
struct MipLevelView
{
  const float* Data = nullptr; // Width·Height·Channels floats, row-major; null until built
  std::int64_t Width = 1;
  std::int64_t Height = 1;
  double DWidth = 1.0;         // the sizes as doubles, for uv -> texel coordinates
  double DHeight = 1.0;
  std::int64_t MaskX = -1;     // Width - 1 if Width is a power of two (wrapping is a bit mask), else -1
  std::int64_t MaskY = -1;
};

class MipPyramid
{
public:
  explicit MipPyramid(TextureImage level0);
  MipPyramid(const MipPyramid&) = delete;
  MipPyramid& operator=(const MipPyramid&) = delete;
  MipPyramid(MipPyramid&&) = default; // not while other threads use the source
  MipPyramid& operator=(MipPyramid&&) = default;

  // A pyramid whose levels 0 .. levels.size()-1 are the given images. Nothing, with a sentence in
  // *error, for no levels, a level without texels, more levels than the 1x1 level allows, a level
  // whose size is not the halved size of the one before, or levels of different channel counts.
  static std::optional<MipPyramid> FromLevels(
    std::vector<TextureImage> levels, std::string* error = nullptr);

  int NumberOfLevels() const { return this->LevelCount; }
  int Channels() const { return this->ChannelCount; }
  // Size of level k (k is clamped to [0, NumberOfLevels()-1]); builds nothing.
  int LevelWidth(int k) const;
  int LevelHeight(int k) const;

  // Level k, clamped to [0, NumberOfLevels()-1]; built on first use.
  const TextureImage& Level(int k) const
  {
    k = k < 0 ? 0 : (k >= this->LevelCount ? this->LevelCount - 1 : k);
    if (!this->Built[k].load(std::memory_order_acquire))
    {
      this->BuildLevel(k);
    }
    return *this->Levels[k];
  }

  // Level k (which must be in [0, NumberOfLevels()-1]) as a lookup sees it; built on first use.
  const MipLevelView& View(int k) const
  {
    if (!this->Built[k].load(std::memory_order_acquire))
    {
      this->BuildLevel(k);
    }
    return this->Views[k];
  }

  // All level views, indexed by level, once every level is built (building the coarsest builds
  // all); null before. Lets a lookup skip the per-level check.
  const MipLevelView* ViewsIfComplete() const
  {
    return this->Built[this->LevelCount - 1].load(std::memory_order_acquire) ? this->Views.get()
                                                                             : nullptr;
  }

  // Levels built so far (level 0 always counts) and their memory in bytes.
  int NumberOfLevelsBuilt() const;
  std::size_t MemoryBytes() const;

private:
  void BuildLevel(int k) const;

  void SetView(int k) const;

  int LevelCount = 0;
  int ChannelCount = 1;
  mutable std::vector<std::unique_ptr<TextureImage>> Levels;
  mutable std::unique_ptr<MipLevelView[]> Views; // sizes set at construction, Data when built
  std::unique_ptr<std::once_flag[]> Once;
  std::unique_ptr<std::atomic<bool>[]> Built;
};

} // namespace txk

#endif
