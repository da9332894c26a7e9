// vtkTxkImageReader: every format, bit depth and channel count it promises, orientation, colour
// space, and bad files. Test images are written with OpenImageIO into the test's temporary folder.
#include "TxkMessageCatcher.h"

#include "vtkTxkImageReader.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{

std::string TempPath(const std::string& name)
{
  return std::string(TEXKIT_TEST_TEMP_DIR) + "/reader-" + name;
}

constexpr int W = 7; // odd, non-square, so a flipped or transposed image cannot pass
constexpr int H = 5;

// The 8-bit code of channel c at file pixel (x, y), y counted from the top as files store it.
int Code(int x, int y, int c)
{
  return (x * 37 + y * 71 + c * 53 + 11) % 256;
}

// Writes a W x H image whose channel values are Code/255, stored as fileType.
void WriteTestImage(const std::string& path, int channels, OIIO::TypeDesc fileType)
{
  std::vector<float> pixels(static_cast<size_t>(W) * H * channels);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < channels; ++c)
        pixels[(static_cast<size_t>(y) * W + x) * channels + c] = Code(x, y, c) / 255.0f;
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(W, H, channels, fileType);
  spec.attribute("oiio:UnassociatedAlpha", 1); // store the values as given, not un-premultiplied
  if (path.find(".jpg") != std::string::npos)
  {
    spec.attribute("CompressionQuality", 100);
    spec.attribute("jpeg:subsampling", "4:4:4"); // no chroma averaging of the test pattern
  }
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

struct FormatCase
{
  std::string File;
  int Channels;
  OIIO::TypeDesc FileType;
  int ExpectedVTKType;
  double Tolerance; // in units of the 8-bit code
  int ExpectedSRGB; // -1: not checked
};

std::string CaseName(const FormatCase& f)
{
  return f.File;
}

// Keeps ctest's names readable instead of a byte dump of the parameter.
void PrintTo(const FormatCase& f, std::ostream* os)
{
  *os << f.File;
}

class ReaderFormats : public ::testing::TestWithParam<FormatCase>
{
};

TEST_P(ReaderFormats, ReadsPixelsBottomUpWithTheRightTypeAndColourSpace)
{
  const FormatCase& f = GetParam();
  const std::string path = TempPath(f.File);
  WriteTestImage(path, f.Channels, f.FileType);

  TxkMessageCatcher catcher;
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(path.c_str());
  EXPECT_EQ(reader->CanReadFile(path.c_str()), 1);
  reader->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);

  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], W);
  ASSERT_EQ(dims[1], H);
  ASSERT_EQ(dims[2], 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  EXPECT_EQ(scalars->GetDataType(), f.ExpectedVTKType);
  ASSERT_EQ(scalars->GetNumberOfComponents(), f.Channels);
  EXPECT_EQ(reader->GetNumberOfFileChannels(), f.Channels);

  const double unit = f.ExpectedVTKType == VTK_UNSIGNED_CHAR ? 1.0
    : f.ExpectedVTKType == VTK_UNSIGNED_SHORT                 ? 257.0
                                                              : 1.0 / 255.0;
  double worst = 0.0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < f.Channels; ++c)
      {
        // VTK row 0 is the bottom of the picture, the file's last row.
        const vtkIdType id = static_cast<vtkIdType>(H - 1 - y) * W + x;
        const double got = scalars->GetComponent(id, c) / unit;
        worst = std::max(worst, std::abs(got - Code(x, y, c)));
      }
  EXPECT_LE(worst, f.Tolerance) << f.File;

  if (f.ExpectedSRGB >= 0)
  {
    EXPECT_EQ(reader->GetIsSRGB(), f.ExpectedSRGB) << "colour space '" << reader->GetColorSpace() << "'";
  }
  auto* srgb = vtkIntArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("IsSRGB"));
  auto* space = vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("ColorSpace"));
  ASSERT_NE(srgb, nullptr);
  ASSERT_NE(space, nullptr);
  EXPECT_EQ(srgb->GetValue(0), reader->GetIsSRGB());
  EXPECT_EQ(space->GetValue(0), reader->GetColorSpace());
}

INSTANTIATE_TEST_SUITE_P(AllFormats, ReaderFormats,
  ::testing::Values(FormatCase{ "grey8.png", 1, OIIO::TypeDesc::UINT8, VTK_UNSIGNED_CHAR, 0, 1 },
    FormatCase{ "greyalpha8.png", 2, OIIO::TypeDesc::UINT8, VTK_UNSIGNED_CHAR, 0, 1 },
    FormatCase{ "rgb8.png", 3, OIIO::TypeDesc::UINT8, VTK_UNSIGNED_CHAR, 0, 1 },
    FormatCase{ "rgba8.png", 4, OIIO::TypeDesc::UINT8, VTK_UNSIGNED_CHAR, 0, 1 },
    FormatCase{ "rgb16.png", 3, OIIO::TypeDesc::UINT16, VTK_UNSIGNED_SHORT, 0, 1 },
    FormatCase{ "rgb8.jpg", 3, OIIO::TypeDesc::UINT8, VTK_UNSIGNED_CHAR, 4, 1 },
    FormatCase{ "grey8.jpg", 1, OIIO::TypeDesc::UINT8, VTK_UNSIGNED_CHAR, 2, 1 },
    FormatCase{ "rgb8.tif", 3, OIIO::TypeDesc::UINT8, VTK_UNSIGNED_CHAR, 0, -1 },
    FormatCase{ "rgba16.tif", 4, OIIO::TypeDesc::UINT16, VTK_UNSIGNED_SHORT, 0, -1 },
    FormatCase{ "greyfloat.tif", 1, OIIO::TypeDesc::FLOAT, VTK_FLOAT, 1e-4, 0 },
    FormatCase{ "rgbhalf.exr", 3, OIIO::TypeDesc::HALF, VTK_FLOAT, 0.07, 0 },
    FormatCase{ "rgbafloat.exr", 4, OIIO::TypeDesc::FLOAT, VTK_FLOAT, 1e-4, 0 },
    FormatCase{ "rgb.hdr", 3, OIIO::TypeDesc::FLOAT, VTK_FLOAT, 1.0, 0 }),
  [](const ::testing::TestParamInfo<FormatCase>& info) {
    std::string name = CaseName(info.param);
    for (char& ch : name)
      if (!std::isalnum(static_cast<unsigned char>(ch)))
        ch = '_';
    return name;
  });

// ---- bad files: one clear error, an error code, an empty output ----

void ExpectOneErrorAndEmptyImage(const std::string& path, const char* wordInMessage)
{
  TxkMessageCatcher catcher;
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find(wordInMessage), std::string::npos) << catcher.Errors()[0];
  EXPECT_NE(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetOutput()->GetPointData()->GetScalars(), nullptr);
  EXPECT_EQ(reader->CanReadFile(path.c_str()), 0);
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(ReaderBadInput, MissingFile)
{
  ExpectOneErrorAndEmptyImage(TempPath("does-not-exist.png"), "no such file");
}

TEST(ReaderBadInput, EmptyFile)
{
  WriteBytes(TempPath("empty.png"), "");
  ExpectOneErrorAndEmptyImage(TempPath("empty.png"), "as an image");
}

TEST(ReaderBadInput, GarbageFile)
{
  WriteBytes(TempPath("garbage.png"), std::string(4096, '\x5a'));
  ExpectOneErrorAndEmptyImage(TempPath("garbage.png"), "as an image");
}

TEST(ReaderBadInput, Directory)
{
  ExpectOneErrorAndEmptyImage(TEXKIT_TEST_TEMP_DIR, "no such file");
}

TEST(ReaderBadInput, NoFileName)
{
  TxkMessageCatcher catcher;
  vtkNew<vtkTxkImageReader> reader;
  reader->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoFileNameError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

// A PNG cut after its header: VTK's own PNG reader returns a full image and no error here.
TEST(ReaderBadInput, TruncatedPNG)
{
  // Noise does not compress, so the pixel data is far larger than the header.
  const int size = 256;
  std::vector<unsigned char> noise(size * size * 3);
  unsigned state = 12345;
  for (auto& v : noise)
  {
    state = state * 1103515245u + 12345u;
    v = static_cast<unsigned char>(state >> 24);
  }
  const std::string full = TempPath("full.png");
  auto out = OIIO::ImageOutput::create(full);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(full, OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, noise.data()));
  out->close();
  const std::string bytes = ReadBytes(full);
  ASSERT_GT(bytes.size(), 100000u);
  WriteBytes(TempPath("truncated.png"), bytes.substr(0, bytes.size() / 10));
  TxkMessageCatcher catcher;
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(TempPath("truncated.png").c_str());
  reader->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find("truncated"), std::string::npos) << catcher.Errors()[0];
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::PrematureEndOfFileError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

// A grey 8-bit TIFF header claiming width x height pixels in one strip, followed by only 16
// bytes of pixels.
std::string TruncatedTIFF(std::uint32_t width, std::uint32_t height)
{
  std::string bytes = std::string("II*\0", 4);
  auto put = [&bytes](std::uint32_t value, int size) {
    for (int k = 0; k < size; ++k)
    {
      bytes.push_back(static_cast<char>((value >> (8 * k)) & 0xFF));
    }
  };
  // tag, type (3 short, 4 long), value; sorted by tag.
  const std::uint32_t entries[][3] = { { 256, 4, width }, { 257, 4, height }, { 258, 3, 8 },
    { 259, 3, 1 }, { 262, 3, 1 }, { 273, 4, 0 }, { 277, 3, 1 }, { 278, 4, height },
    { 279, 4, 16 }, { 284, 3, 1 } };
  const auto count = static_cast<std::uint32_t>(std::size(entries));
  put(8, 4); // the directory's offset
  put(count, 2);
  for (const auto& entry : entries)
  {
    put(entry[0], 2);
    put(entry[1], 2);
    put(1, 4);
    // The strip's offset: right after the directory (its 2-byte count, 12 bytes per entry and
    // the 4-byte next-directory offset).
    const std::uint32_t value = entry[0] == 273 ? 8 + 2 + 12 * count + 4 : entry[2];
    put(value, entry[1] == 3 ? 2 : 4);
    if (entry[1] == 3)
    {
      put(0, 2);
    }
  }
  put(0, 4);
  bytes.append(16, '\x40');
  return bytes;
}

// OpenImageIO reports a truncated TIFF row by row: the error keeps the first lines and counts the
// others (a truncated 70000 x 70000 file made a message of 70,000 lines).
TEST(ReaderBadInput, TruncatedTIFFGivesAShortMessage)
{
  WriteBytes(TempPath("truncated.tif"), TruncatedTIFF(64, 3000));
  TxkMessageCatcher catcher;
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(TempPath("truncated.tif").c_str());
  reader->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  const std::string& message = catcher.Errors()[0];
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  EXPECT_LT(std::count(message.begin(), message.end(), '\n'), 8) << message;
  EXPECT_NE(message.find("more lines)"), std::string::npos) << message;
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::PrematureEndOfFileError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

// A PNG whose header claims a 0 x 0 image.
TEST(ReaderBadInput, ZeroSizePNG)
{
  const std::string full = TempPath("one.png");
  WriteTestImage(full, 3, OIIO::TypeDesc::UINT8);
  std::string bytes = ReadBytes(full);
  // IHDR data starts at byte 16: width (4 bytes) then height (4 bytes), big-endian.
  for (int k = 16; k < 24; ++k)
  {
    bytes[k] = 0;
  }
  WriteBytes(TempPath("zero-size.png"), bytes);
  ExpectOneErrorAndEmptyImage(TempPath("zero-size.png"), "image");
}

// PNG's CRC-32 of `bytes` (the chunk's type and data).
std::uint32_t Crc32(const std::string& bytes)
{
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char c : bytes)
  {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k)
    {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

// A PNG header claiming 1,000,000 x 1,000,000 pixels (libpng's limit), its checksum right: 3 TB
// of pixels. VTK aborts the process when it cannot allocate an array, and damaged files found
// that; a smaller claim (an OpenEXR 15 million pixels wide) made OpenImageIO's own allocation
// throw out of the reader. The header opens; the pixels are one clear error and an empty image.
// (This relies on Linux's default overcommit, which refuses a 3 TB allocation outright; with
// overcommit forced on, the allocation would succeed and the message checked here would differ.)
TEST(ReaderBadInput, HeaderClaimingAHugeImage)
{
  const std::string good = TempPath("small.png");
  WriteTestImage(good, 3, OIIO::TypeDesc::UINT8);
  std::string bytes = ReadBytes(good);
  // The IHDR chunk: its length at byte 8, "IHDR" at 12, width and height (big-endian) at 16 and
  // 20, 5 more bytes of data, then the CRC of type and data at 29.
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  const char million[4] = { 0x00, 0x0F, 0x42, 0x40 };
  bytes.replace(16, 4, million, 4);
  bytes.replace(20, 4, million, 4);
  const std::uint32_t crc = Crc32(bytes.substr(12, 17));
  for (int k = 0; k < 4; ++k)
  {
    bytes[29 + k] = static_cast<char>((crc >> (24 - 8 * k)) & 0xFF);
  }
  const std::string huge = TempPath("huge.png");
  WriteBytes(huge, bytes);

  TxkMessageCatcher catcher;
  vtkNew<vtkTxkImageReader> reader;
  reader->SetFileName(huge.c_str());
  reader->UpdateInformation();
  int whole[6];
  reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  EXPECT_EQ(whole[1], 999999) << "the header opens and claims the width";
  EXPECT_EQ(whole[3], 999999);
  reader->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find("cannot be allocated"), std::string::npos)
    << catcher.Errors()[0];
  EXPECT_NE(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetOutput()->GetPointData()->GetScalars(), nullptr);
}

TEST(ReaderBadInput, RecoversOnTheNextGoodFile)
{
  const std::string good = TempPath("good.png");
  WriteTestImage(good, 3, OIIO::TypeDesc::UINT8);
  vtkNew<vtkTxkImageReader> reader;
  {
    TxkMessageCatcher catcher;
    reader->SetFileName(TempPath("nothing-here.png").c_str());
    reader->Update();
    EXPECT_EQ(catcher.Errors().size(), 1u);
  }
  TxkMessageCatcher catcher;
  reader->SetFileName(good.c_str());
  reader->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), W * H);
}

} // namespace
