// vtkTxkImageReader reads only the requested extent: one quadrant of a tiled float TIFF reads about
// a quarter of the file (bytes measured with Linux's /proc/self/io) and gives the same pixels as
// the whole read. (OpenImageIO 2.4 writes no volume files, TIFF and OpenEXR included, so the
// reader's slice loop is exercised with depth 1 only.) Other formats and pieces are tested in
// Testing/Python/TestTxkStreaming.py.
#include "vtkTxkImageReader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace
{
constexpr int N = 512;   // pixels per side
constexpr int Tile = 16; // tile edge

long long BytesRead()
{
  std::ifstream io("/proc/self/io");
  std::string key;
  long long value = -1;
  while (io >> key >> value)
  {
    if (key == "rchar:")
    {
      return value;
    }
  }
  return -1;
}

// Pixel value at file coordinates (x, y from the top): exact in float.
float Value(int x, int y)
{
  return static_cast<float>(x + 1000 * y);
}

// One file per test: ctest runs the tests of this file at the same time, and one writing the
// file while another reads it made the reader fail (a truncated tile).
std::string WriteTiledImage(const std::string& name)
{
  const std::string path = std::string(TEXKIT_TEST_TEMP_DIR) + "/reader-extent-" + name + ".tif";
  OIIO::ImageSpec spec(N, N, 1, OIIO::TypeDesc::FLOAT);
  spec.tile_width = spec.tile_height = Tile;
  spec.attribute("compression", "none");
  std::vector<float> pixels(static_cast<std::size_t>(N) * N);
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x)
      pixels[static_cast<std::size_t>(y) * N + x] = Value(x, y);
  auto out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) ||
    !out->close())
  {
    return std::string();
  }
  return path;
}

struct Read
{
  vtkSmartPointer<vtkImageData> Image;
  long long Bytes = 0;
};

Read ReadExtent(const std::string& path, const int* extent)
{
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  const long long before = BytesRead();
  if (extent)
  {
    reader->UpdateExtent(extent);
  }
  else
  {
    reader->Update();
  }
  Read result;
  result.Bytes = BytesRead() - before;
  result.Image = reader->GetOutput();
  return result;
}
} // namespace

TEST(ReaderExtent, OneQuadrantOfATiledImageReadsAboutAQuarter)
{
  const std::string path = WriteTiledImage("quadrant");
  ASSERT_FALSE(path.empty()) << "OpenImageIO could not write a tiled TIFF";
  const Read whole = ReadExtent(path, nullptr);
  int dims[3];
  whole.Image->GetDimensions(dims);
  ASSERT_EQ(dims[0], N);
  ASSERT_EQ(dims[1], N);
  ASSERT_EQ(dims[2], 1);

  // The lower right quadrant, not aligned to the tiles at its inner edges (tiles are 16 wide).
  const int octant[6] = { N / 2 + 5, N - 1, 0, N / 2 - 9, 0, 0 };
  const Read part = ReadExtent(path, octant);
  int extent[6];
  part.Image->GetExtent(extent);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_EQ(extent[k], octant[k]) << "extent index " << k;
  }
  // VTK row j is file row N - 1 - j (row 0 is the bottom of the picture).
  vtkDataArray* values = part.Image->GetPointData()->GetScalars();
  ASSERT_NE(values, nullptr);
  int wrong = 0;
  for (int k = octant[4]; k <= octant[5]; ++k)
    for (int j = octant[2]; j <= octant[3]; ++j)
      for (int i = octant[0]; i <= octant[1]; ++i)
      {
        const int ijk[3] = { i, j, k };
        const vtkIdType id = part.Image->ComputePointId(const_cast<int*>(ijk));
        wrong += values->GetComponent(id, 0) != Value(i, N - 1 - j);
      }
  EXPECT_EQ(wrong, 0);
  const double ratio = static_cast<double>(part.Bytes) / static_cast<double>(whole.Bytes);
  std::cout << "quadrant read " << part.Bytes << " of " << whole.Bytes << " bytes (" << ratio << ")\n";
  EXPECT_GT(whole.Bytes, static_cast<long long>(N) * N * 4); // the whole file was read ...
  EXPECT_LT(ratio, 0.3);                                      // ... and about 1/4 of it here
}

TEST(ReaderExtent, AnEmptyRequestReadsNothing)
{
  const std::string path = WriteTiledImage("empty-request");
  ASSERT_FALSE(path.empty());
  const int none[6] = { 0, -1, 0, -1, 0, -1 };
  const Read part = ReadExtent(path, none);
  EXPECT_EQ(part.Image->GetNumberOfPoints(), 0);
}
