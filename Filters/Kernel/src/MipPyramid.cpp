#include "txk/MipPyramid.h"

#include "txk/MipTaps.h"

#include <algorithm>
#include <string>

namespace txk
{

int MipLevelCount(int width, int height)
{
  int side = std::max(width, height);
  int levels = 1;
  while (side > 1)
  {
    side /= 2;
    ++levels;
  }
  return levels;
}

namespace
{
TextureImage Downsample(const TextureImage& child)
{
  const int c = child.Channels();
  TextureImage parent(MipHalve(child.Width()), MipHalve(child.Height()), c);
  const std::vector<MipTaps> tx = MipAxisTaps(child.Width());
  const std::vector<MipTaps> ty = MipAxisTaps(child.Height());
  for (int j = 0; j < parent.Height(); ++j)
  {
    const MipTaps& yt = ty[j];
    for (int i = 0; i < parent.Width(); ++i)
    {
      const MipTaps& xt = tx[i];
      double sum[4] = { 0, 0, 0, 0 };
      for (int b = 0; b < yt.Count; ++b)
      {
        for (int a = 0; a < xt.Count; ++a)
        {
          const double w = yt.Weight[b] * xt.Weight[a];
          const float* texel = child.Texel(xt.First + a, yt.First + b);
          for (int ch = 0; ch < c; ++ch)
          {
            sum[ch] += w * texel[ch];
          }
        }
      }
      float* out = parent.Texel(i, j);
      for (int ch = 0; ch < c; ++ch)
      {
        out[ch] = static_cast<float>(sum[ch]);
      }
    }
  }
  return parent;
}
} // namespace

MipPyramid::MipPyramid(TextureImage level0)
{
  this->LevelCount = MipLevelCount(level0.Width(), level0.Height());
  this->ChannelCount = level0.Channels();
  this->Levels.resize(this->LevelCount);
  this->Views.reset(new MipLevelView[this->LevelCount]);
  const auto mask = [](std::int64_t n) -> std::int64_t { return (n & (n - 1)) == 0 ? n - 1 : -1; };
  for (int k = 0, w = level0.Width(), h = level0.Height(); k < this->LevelCount;
       ++k, w = MipHalve(w), h = MipHalve(h))
  {
    MipLevelView& view = this->Views[k];
    view.Width = w;
    view.Height = h;
    view.DWidth = w;
    view.DHeight = h;
    view.MaskX = mask(w);
    view.MaskY = mask(h);
  }
  this->Once.reset(new std::once_flag[this->LevelCount]);
  this->Built.reset(new std::atomic<bool>[this->LevelCount]);
  for (int k = 0; k < this->LevelCount; ++k)
  {
    this->Built[k].store(false, std::memory_order_relaxed);
  }
  this->Levels[0] = std::make_unique<TextureImage>(std::move(level0));
  this->SetView(0);
  this->Built[0].store(true, std::memory_order_release);
}

void MipPyramid::SetView(int k) const
{
  this->Views[k].Data = this->Levels[k]->Data();
}

std::optional<MipPyramid> MipPyramid::FromLevels(std::vector<TextureImage> levels, std::string* error)
{
  auto fail = [error](const std::string& why) -> std::optional<MipPyramid> {
    if (error)
    {
      *error = why;
    }
    return std::nullopt;
  };
  if (levels.empty())
  {
    return fail("no mip levels were given");
  }
  const auto size = [](const TextureImage& image) {
    return std::to_string(image.Width()) + " x " + std::to_string(image.Height());
  };
  const TextureImage& first = levels[0];
  if (first.Width() < 1 || first.Height() < 1)
  {
    return fail("mip level 0 has no texels (" + size(first) + ")");
  }
  const int count = MipLevelCount(first.Width(), first.Height());
  if (static_cast<int>(levels.size()) > count)
  {
    return fail(std::to_string(levels.size()) + " mip levels were given; a " + size(first) +
      " image has " + std::to_string(count));
  }
  for (std::size_t k = 1; k < levels.size(); ++k)
  {
    const TextureImage& child = levels[k - 1];
    const TextureImage& parent = levels[k];
    if (parent.Width() != MipHalve(child.Width()) || parent.Height() != MipHalve(child.Height()))
    {
      return fail("mip level " + std::to_string(k) + " is " + size(parent) + "; after the " +
        size(child) + " level " + std::to_string(k - 1) + " it must be " +
        std::to_string(MipHalve(child.Width())) + " x " + std::to_string(MipHalve(child.Height())));
    }
    if (parent.Channels() != first.Channels())
    {
      return fail("mip level " + std::to_string(k) + " has " + std::to_string(parent.Channels()) +
        " channels; level 0 has " + std::to_string(first.Channels()));
    }
  }
  const std::size_t given = levels.size();
  MipPyramid pyramid(std::move(levels[0]));
  for (std::size_t k = 1; k < given; ++k)
  {
    // Mark the given level done so that Level() never builds it.
    std::call_once(pyramid.Once[k], [] {});
    pyramid.Levels[k] = std::make_unique<TextureImage>(std::move(levels[k]));
    pyramid.SetView(static_cast<int>(k));
    pyramid.Built[k].store(true, std::memory_order_release);
  }
  return pyramid;
}

int MipPyramid::LevelWidth(int k) const
{
  k = std::clamp(k, 0, this->LevelCount - 1);
  int side = this->Levels[0]->Width();
  for (int i = 0; i < k; ++i)
  {
    side = MipHalve(side);
  }
  return side;
}

int MipPyramid::LevelHeight(int k) const
{
  k = std::clamp(k, 0, this->LevelCount - 1);
  int side = this->Levels[0]->Height();
  for (int i = 0; i < k; ++i)
  {
    side = MipHalve(side);
  }
  return side;
}

void MipPyramid::BuildLevel(int k) const
{
  std::call_once(this->Once[k], [this, k] {
    const TextureImage& child = this->Level(k - 1); // builds the finer levels first
    this->Levels[k] = std::make_unique<TextureImage>(Downsample(child));
    this->SetView(k);
    this->Built[k].store(true, std::memory_order_release);
  });
}

int MipPyramid::NumberOfLevelsBuilt() const
{
  int built = 0;
  for (int k = 0; k < this->LevelCount; ++k)
  {
    built += this->Built[k].load(std::memory_order_acquire) ? 1 : 0;
  }
  return built;
}

std::size_t MipPyramid::MemoryBytes() const
{
  std::size_t bytes = 0;
  for (int k = 0; k < this->LevelCount; ++k)
  {
    if (this->Built[k].load(std::memory_order_acquire))
    {
      bytes += this->Levels[k]->MemoryBytes();
    }
  }
  return bytes;
}

} // namespace txk
