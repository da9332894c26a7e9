// How the texture benchmarks score an image against a reference: PSNR (peak 1) and the largest
// absolute error over the scored pixels, every channel counted. Shared by TxkTextureBenchmark and
// TxkRendererBenchmark so that their decibels mean the same thing.
#ifndef TxkBenchmarkScore_h
#define TxkBenchmarkScore_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace txkbench
{

struct ImageScore
{
  double Psnr = 99.0;   // 99 when the image equals the reference (or nothing is scored)
  double MaxError = 0.0;
};

// image and reference hold valid.size() pixels of `channels` floats; pixels with valid[i] == 0
// are skipped.
inline ImageScore ScoreImage(const std::vector<float>& image, const std::vector<float>& reference,
  const std::vector<char>& valid, int channels)
{
  ImageScore score;
  double squaredErrors = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < valid.size(); ++i)
  {
    if (!valid[i])
    {
      continue;
    }
    for (int ch = 0; ch < channels; ++ch)
    {
      const std::size_t k = i * channels + ch;
      const double e = static_cast<double>(image[k]) - reference[k];
      squaredErrors += e * e;
      score.MaxError = std::max(score.MaxError, std::abs(e));
      ++count;
    }
  }
  if (count > 0 && squaredErrors > 0.0)
  {
    score.Psnr = 10.0 * std::log10(static_cast<double>(count) / squaredErrors);
  }
  return score;
}

} // namespace txkbench

#endif
