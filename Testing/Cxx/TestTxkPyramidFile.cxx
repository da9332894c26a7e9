// The pyramid stored in a mip-mapped tiled file (OpenImageIO's make_texture, as maketx writes it) used
// instead of a built one: vtkTxkImageReader's MipLevel, vtkTxkApplyTexture's and
// vtkTxkTextureRenderer's PyramidFileName, colour spaces, field data, caching and bad files.
#include "TxkMessageCatcher.h"

#include "vtkTxkApplyTexture.h"
#include "vtkTxkImageReader.h"
#include "vtkTxkTextureRenderer.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace
{

constexpr int Width = 64;
constexpr int Height = 32;
constexpr int Channels = 3;

std::string TempPath(const std::string& name)
{
  return std::string(TEXKIT_TEST_TEMP_DIR) + "/" + name;
}

// A random picture (rows top-down, as files store them): random so that any difference between
// two downsampling rules shows.
std::vector<float> RandomPixels(unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  std::vector<float> pixels(static_cast<std::size_t>(Width) * Height * Channels);
  for (float& p : pixels)
  {
    p = uni(rng);
  }
  return pixels;
}

// Writes the pixels as a tiled, mip-mapped texture with OpenImageIO's make_texture and the box
// filter; format is the file's pixel type, colorSpace its "oiio:ColorSpace".
void WriteTexture(const std::string& path, const std::vector<float>& pixels, OIIO::TypeDesc format,
  const std::string& colorSpace)
{
  OIIO::ImageSpec spec(Width, Height, Channels, OIIO::TypeDesc::FLOAT);
  spec.attribute("oiio:ColorSpace", colorSpace);
  OIIO::ImageBuf source(spec, const_cast<float*>(pixels.data()));
  OIIO::ImageSpec config;
  config.format = format;
  config.tile_width = 16;
  config.tile_height = 16;
  config.attribute("maketx:filtername", "box");
  config.attribute("maketx:incolorspace", colorSpace);
  config.attribute("maketx:outcolorspace", colorSpace);
  ASSERT_TRUE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, source, path, config))
    << OIIO::geterror();
}

// The texels of one mip level as OpenImageIO reads them, rows bottom-up as VTK stores them.
std::vector<float> OIIOLevel(const std::string& path, int level, int& w, int& h)
{
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in);
  if (!in || !in->seek_subimage(0, level))
  {
    return {};
  }
  w = in->spec().width;
  h = in->spec().height;
  std::vector<float> topDown(static_cast<std::size_t>(w) * h * Channels);
  EXPECT_TRUE(in->read_image(0, level, 0, Channels, OIIO::TypeDesc::FLOAT, topDown.data()));
  std::vector<float> bottomUp(topDown.size());
  const std::size_t row = static_cast<std::size_t>(w) * Channels;
  for (int y = 0; y < h; ++y)
  {
    std::copy_n(topDown.data() + (h - 1 - y) * row, row, bottomUp.data() + y * row);
  }
  return bottomUp;
}

// The float image VTK would get from the same pixels (rows bottom-up).
vtkSmartPointer<vtkImageData> ImageOf(const std::vector<float>& pixels)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Width, Height, 1);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(Channels);
  scalars->SetNumberOfTuples(Width * Height);
  const std::size_t row = static_cast<std::size_t>(Width) * Channels;
  for (int y = 0; y < Height; ++y)
  {
    std::copy_n(pixels.data() + (Height - 1 - y) * row, row, scalars->GetPointer(0) + y * row);
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// Sample points with uv and a footprint (dUVdx, dUVdy point arrays).
struct Samples
{
  std::vector<double> U, V, DUDX, DVDX, DUDY, DVDY;
  void Add(double u, double v, double dudx, double dvdx, double dudy, double dvdy)
  {
    U.push_back(u);
    V.push_back(v);
    DUDX.push_back(dudx);
    DVDX.push_back(dvdx);
    DUDY.push_back(dudy);
    DVDY.push_back(dvdy);
  }
  vtkSmartPointer<vtkPolyData> Points() const
  {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    vtkNew<vtkFloatArray> uv, dx, dy;
    uv->SetNumberOfComponents(2);
    dx->SetNumberOfComponents(2);
    dy->SetNumberOfComponents(2);
    dx->SetName("dUVdx");
    dy->SetName("dUVdy");
    vtkNew<vtkCellArray> verts;
    for (std::size_t k = 0; k < U.size(); ++k)
    {
      const vtkIdType id = points->InsertNextPoint(U[k], V[k], 0.0);
      uv->InsertNextTuple2(U[k], V[k]);
      dx->InsertNextTuple2(DUDX[k], DVDX[k]);
      dy->InsertNextTuple2(DUDY[k], DVDY[k]);
      verts->InsertNextCell(1, &id);
    }
    poly->SetPoints(points);
    poly->SetVerts(verts);
    poly->GetPointData()->SetTCoords(uv);
    poly->GetPointData()->AddArray(dx);
    poly->GetPointData()->AddArray(dy);
    return poly;
  }
};

vtkSmartPointer<vtkDataSet> Apply(vtkPolyData* points, int method, vtkImageData* image,
  const std::string& pyramidFile, int colorSpace = vtkTxkApplyTexture::AUTOMATIC)
{
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(points);
  if (image)
  {
    apply->SetTextureData(image);
  }
  if (!pyramidFile.empty())
  {
    apply->SetPyramidFileName(pyramidFile.c_str());
  }
  apply->SetFilterMethod(method);
  apply->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_DERIVATIVE_ARRAYS);
  apply->SetTextureColorSpace(colorSpace);
  apply->Update();
  vtkSmartPointer<vtkDataSet> out = apply->GetOutput();
  return out;
}

std::string FieldString(vtkDataSet* out, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string("(none)");
}

double FieldNumber(vtkDataSet* out, const char* name)
{
  vtkDataArray* array = out->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0) : -1.0;
}

TEST(TxkPyramidFile, TheReaderReadsEveryMipLevelAsOpenImageIOStoresIt)
{
  const std::string path = TempPath("pyramid-reader.tx");
  WriteTexture(path, RandomPixels(1), OIIO::TypeDesc::FLOAT, "Linear");
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetNumberOfMipLevels(), 7); // 64x32 .. 1x1
  for (int k = 0; k < 7; ++k)
  {
    reader->SetMipLevel(k);
    reader->Update();
    int w = 0, h = 0;
    const std::vector<float> expected = OIIOLevel(path, k, w, h);
    EXPECT_EQ(w, std::max(1, Width >> k));
    EXPECT_EQ(h, std::max(1, Height >> k));
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    ASSERT_EQ(dims[0], w);
    ASSERT_EQ(dims[1], h);
    auto* scalars = vtkFloatArray::SafeDownCast(reader->GetOutput()->GetPointData()->GetScalars());
    ASSERT_TRUE(scalars);
    ASSERT_EQ(static_cast<std::size_t>(scalars->GetNumberOfValues()), expected.size());
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), scalars->GetPointer(0))) << "level " << k;
  }

  // A level the file does not have: one error, an empty image.
  TxkMessageCatcher messages;
  reader->SetMipLevel(7);
  reader->Update();
  EXPECT_EQ(messages.Errors().size(), 1u) << messages.AllErrors();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

// Point sampling at the texel centres of level k with a footprint of exactly 2^k texels selects
// level k itself (log2 of a power of two is exact): the filter's levels are the file's levels.
TEST(TxkPyramidFile, TheFiltersLevelsAreTheFilesLevels)
{
  const std::string path = TempPath("pyramid-levels.tx");
  WriteTexture(path, RandomPixels(2), OIIO::TypeDesc::FLOAT, "Linear");
  for (int k = 0; k < 7; ++k)
  {
    int w = 0, h = 0;
    const std::vector<float> expected = OIIOLevel(path, k, w, h);
    Samples samples;
    const double scale = std::ldexp(1.0, k);
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        samples.Add((x + 0.5) / w, (y + 0.5) / h, scale / Width, 0.0, 0.0, scale / Height);
      }
    }
    auto out = Apply(samples.Points(), vtkTxkApplyTexture::MIP_NEAREST_LEVEL_POINT, nullptr, path);
    vtkDataArray* colors = out->GetPointData()->GetArray("TextureColor");
    ASSERT_TRUE(colors) << "level " << k;
    for (vtkIdType p = 0; p < colors->GetNumberOfTuples(); ++p)
    {
      for (int c = 0; c < Channels; ++c)
      {
        ASSERT_EQ(colors->GetComponent(p, c), expected[p * Channels + c]) << "level " << k << " texel " << p;
      }
    }
  }
}

// maketx's box filter on power-of-two sizes is the 2x2 mean Texkit builds, so sampling the stored
// pyramid and the built one agree up to float rounding. Tolerance: each built level is the
// float-rounded mean of 4 floats of the level above (at most 1/2 ulp of rounding, Texkit sums in
// double, OpenImageIO in float: about 2 ulp apart), and the errors add up over the 6 levels below
// level 0; for values in [0, 1] (ulp at 1 = 1.2e-7) that is under 1.5e-6, while a different rule
// (another filter, a shifted level) moves the values of a random texture by about 1e-2.
TEST(TxkPyramidFile, SamplingTheStoredPyramidMatchesTheBuiltOne)
{
  const std::vector<float> pixels = RandomPixels(3);
  const std::string path = TempPath("pyramid-sampling.tx");
  WriteTexture(path, pixels, OIIO::TypeDesc::FLOAT, "Linear");
  auto image = ImageOf(pixels);

  Samples samples;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> uv(-0.5, 1.5), logSize(-7.0, 0.5), angle(0.0, 6.283185307);
  std::uniform_real_distribution<double> stretch(1.0, 12.0);
  for (int i = 0; i < 400; ++i)
  {
    // An elliptical footprint of random size, orientation and anisotropy.
    const double size = std::exp2(logSize(rng)), a = angle(rng), r = stretch(rng);
    samples.Add(uv(rng), uv(rng), size * r * std::cos(a), size * r * std::sin(a), -size * std::sin(a),
      size * std::cos(a));
  }
  auto points = samples.Points();
  for (int method : { vtkTxkApplyTexture::TRILINEAR, vtkTxkApplyTexture::MIP_BOTH_LEVELS_POINT,
         vtkTxkApplyTexture::ANISOTROPIC, vtkTxkApplyTexture::EWA })
  {
    auto fromFile = Apply(points, method, nullptr, path);
    auto built = Apply(points, method, image, std::string());
    vtkDataArray* a = fromFile->GetPointData()->GetArray("TextureColor");
    vtkDataArray* b = built->GetPointData()->GetArray("TextureColor");
    ASSERT_TRUE(a && b) << "method " << method;
    double largest = 0.0;
    for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
    {
      for (int c = 0; c < Channels; ++c)
      {
        largest = std::max(largest, std::abs(a->GetComponent(p, c) - b->GetComponent(p, c)));
      }
    }
    EXPECT_LT(largest, 1.5e-6) << "method " << method;

    // The field data says where the pyramid came from and what it holds.
    EXPECT_EQ(FieldString(fromFile, "TexturePyramidSource"), "file");
    EXPECT_EQ(FieldString(fromFile, "TexturePyramidFile"), path);
    EXPECT_EQ(FieldString(built, "TexturePyramidSource"), "built");
    EXPECT_EQ(FieldNumber(fromFile, "TextureLevels"), 7);
    EXPECT_EQ(FieldNumber(fromFile, "TextureLevelsBuilt"), 7); // every level was read
    // 64x32 + 32x16 + 16x8 + 8x4 + 4x2 + 2x1 + 1x1 texels of 3 floats.
    EXPECT_EQ(FieldNumber(fromFile, "TextureMemoryBytes"),
      (2048 + 512 + 128 + 32 + 8 + 2 + 1) * Channels * sizeof(float));
  }
}

// An 8-bit sRGB texture: the stored bytes are linearised as vtkTxkImageReader says ("oiio:ColorSpace"),
// or taken as they are when the colour space is DATA, exactly as for the image on port 1.
TEST(TxkPyramidFile, ColourSpacesFollowTheReader)
{
  const std::vector<float> pixels = RandomPixels(5);
  const std::string path = TempPath("pyramid-srgb.tx");
  WriteTexture(path, pixels, OIIO::TypeDesc::UINT8, "sRGB");

  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetIsSRGB(), 1) << reader->GetColorSpace();
  vtkSmartPointer<vtkImageData> level0 = reader->GetOutput();

  Samples samples;
  for (int y = 0; y < Height; y += 3)
  {
    for (int x = 0; x < Width; x += 5)
    {
      samples.Add((x + 0.5) / Width, (y + 0.5) / Height, 0.0, 0.0, 0.0, 0.0);
    }
  }
  auto points = samples.Points();
  for (int space : { vtkTxkApplyTexture::AUTOMATIC, vtkTxkApplyTexture::DATA })
  {
    auto fromFile = Apply(points, vtkTxkApplyTexture::POINT, nullptr, path, space);
    auto fromImage = Apply(points, vtkTxkApplyTexture::POINT, level0, std::string(), space);
    vtkDataArray* a = fromFile->GetPointData()->GetArray("TextureColor");
    vtkDataArray* b = fromImage->GetPointData()->GetArray("TextureColor");
    ASSERT_TRUE(a && b);
    auto* bytes = vtkUnsignedCharArray::SafeDownCast(level0->GetPointData()->GetScalars());
    ASSERT_TRUE(bytes);
    for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
    {
      for (int c = 0; c < Channels; ++c)
      {
        ASSERT_EQ(a->GetComponent(p, c), b->GetComponent(p, c));
      }
    }
    // The first sample is texel (0, 0): decoded for AUTOMATIC (below the byte value for mid-greys),
    // the byte over 255 for DATA.
    const double raw = bytes->GetValue(0) / 255.0;
    if (space == vtkTxkApplyTexture::DATA)
    {
      EXPECT_NEAR(a->GetComponent(0, 0), raw, 1e-6);
    }
    else if (raw > 0.1 && raw < 0.9)
    {
      EXPECT_LT(a->GetComponent(0, 0), raw - 0.01);
    }
  }
}

TEST(TxkPyramidFile, TheFileIsReadOnceWhileItIsUnchanged)
{
  const std::string path = TempPath("pyramid-cache.tx");
  WriteTexture(path, RandomPixels(6), OIIO::TypeDesc::FLOAT, "Linear");
  Samples samples;
  samples.Add(0.3, 0.6, 0.01, 0.0, 0.0, 0.01);
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(samples.Points());
  apply->SetPyramidFileName(path.c_str());
  apply->Update();
  apply->SetFilterMethod(vtkTxkApplyTexture::EWA);
  apply->Update();
  EXPECT_EQ(apply->GetNumberOfPyramidBuilds(), 1);
  // Back to building from the image: the file's pyramid must not be used for it.
  auto image = ImageOf(RandomPixels(7));
  apply->SetTextureData(image);
  apply->SetPyramidFileName(nullptr);
  apply->Update();
  EXPECT_EQ(apply->GetNumberOfPyramidBuilds(), 2);
  EXPECT_EQ(FieldString(apply->GetOutput(), "TexturePyramidSource"), "built");
}

// The renderer with the stored pyramid draws what it draws with the built one.
TEST(TxkPyramidFile, TheRendererUsesTheStoredPyramid)
{
  const std::vector<float> pixels = RandomPixels(8);
  const std::string path = TempPath("pyramid-renderer.tx");
  WriteTexture(path, pixels, OIIO::TypeDesc::FLOAT, "Linear");
  auto render = [&](bool fromFile) {
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetGeometryMode(vtkTxkTextureRenderer::INFINITE_PLANE);
    if (fromFile)
    {
      renderer->SetPyramidFileName(path.c_str());
    }
    else
    {
      renderer->SetTextureData(ImageOf(pixels));
    }
    renderer->SetOutputSize(64, 48);
    renderer->SetCameraPosition(0.0, 1.0, 0.0);
    renderer->SetCameraFocalPoint(0.0, 0.8, -1.0);
    renderer->SetShading(vtkTxkTextureRenderer::NO_SHADING);
    renderer->SetFilterMethod(vtkTxkApplyTexture::TRILINEAR);
    renderer->SetOutputEncoding(0);
    renderer->Update();
    vtkSmartPointer<vtkImageData> picture = renderer->GetOutput();
    return picture;
  };
  auto a = render(true), b = render(false);
  ASSERT_EQ(a->GetNumberOfPoints(), 64 * 48);
  EXPECT_EQ(FieldString(a, "TexturePyramidSource"), "file");
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < pa->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      ASSERT_NEAR(pa->GetComponent(p, c), pb->GetComponent(p, c), 1.5e-6) << "pixel " << p;
    }
  }
}

// Writes a mip-mapped texture whose level 0 is w x h and whose level 1 is the given image of another
// size: maketx takes alternative images for levels ("maketx:mipimages") without checking their sizes.
void WriteWithLevel1(const std::string& path, int w, int h, int w1, int h1)
{
  const std::string level1 = path + ".level1.exr";
  OIIO::ImageBuf alternative(OIIO::ImageSpec(w1, h1, 1, OIIO::TypeDesc::FLOAT));
  const float grey = 0.25f;
  OIIO::ImageBufAlgo::fill(alternative, { grey });
  ASSERT_TRUE(alternative.write(level1)) << alternative.geterror();
  OIIO::ImageBuf source(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(source, { 0.5f });
  OIIO::ImageSpec config;
  config.attribute("maketx:mipimages", level1);
  ASSERT_TRUE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, source, path, config))
    << OIIO::geterror();
}

TEST(TxkPyramidFile, BadFilesGiveOneErrorAndAnEmptyOutput)
{
  const std::string plain = TempPath("pyramid-plain.png");
  {
    OIIO::ImageBuf buf(OIIO::ImageSpec(16, 8, 3, OIIO::TypeDesc::UINT8));
    ASSERT_TRUE(buf.write(plain));
  }
  const std::string uneven = TempPath("pyramid-uneven.tx");
  WriteWithLevel1(uneven, 32, 16, 15, 8);
  const std::string skipped = TempPath("pyramid-skipped.tx");
  WriteWithLevel1(skipped, 32, 32, 8, 8);

  const std::pair<std::string, std::string> cases[] = {
    { TempPath("pyramid-missing.tx"), "no such file" },
    { plain, "not mip-mapped" },
    { uneven, "must be 16 x 8" },
    { skipped, "must be 16 x 16" },
  };
  Samples samples;
  samples.Add(0.5, 0.5, 0.01, 0.0, 0.0, 0.01);
  for (const auto& bad : cases)
  {
    {
      TxkMessageCatcher messages;
      auto out = Apply(samples.Points(), vtkTxkApplyTexture::TRILINEAR, nullptr, bad.first);
      ASSERT_EQ(messages.Errors().size(), 1u) << bad.first << ": " << messages.AllErrors();
      EXPECT_NE(messages.Errors()[0].find(bad.second), std::string::npos) << messages.Errors()[0];
      EXPECT_EQ(out->GetNumberOfPoints(), 0);
    }
    {
      TxkMessageCatcher messages;
      vtkNew<vtkTxkTextureRenderer> renderer;
      renderer->SetGeometryMode(vtkTxkTextureRenderer::INFINITE_PLANE);
      renderer->SetPyramidFileName(bad.first.c_str());
      renderer->Update();
      EXPECT_EQ(messages.Errors().size(), 1u) << bad.first << ": " << messages.AllErrors();
      EXPECT_EQ(renderer->GetOutput()->GetNumberOfPoints(), 0);
    }
  }
}

} // namespace
