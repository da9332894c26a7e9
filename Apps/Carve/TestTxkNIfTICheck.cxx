// txk-carve's NIfTI check: the files VTK writes pass, damaged ones are refused with the reason,
// and no damaged copy the check lets through crashes VTK's reader.
#include "TxkNIfTICheck.h"

#include "TxkFileBytes.h"

#include "vtkTxkSheppLoganSource.h"

#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "vtk_zlib.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
std::string TempPath(const std::string& name)
{
  return std::string(TEXKIT_TEST_TEMP_DIR) + "/" + name;
}

// A 12^3 float phantom written by VTK's NIfTI writer (the format follows the name's extension).
void WritePhantom(const std::string& path, int version = 1)
{
  vtkNew<vtkTxkSheppLoganSource> phantom;
  phantom->SetDimensions(12, 12, 12);
  phantom->Update();
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(phantom->GetOutput());
  writer->SetNIFTIVersion(version);
  writer->SetFileName(path.c_str());
  writer->Write();
}

template <typename T>
void Put(std::vector<char>& bytes, std::size_t offset, T value)
{
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

bool Mentions(const std::string& text, const std::string& words)
{
  return text.find(words) != std::string::npos;
}
} // namespace

TEST(TxkNIfTICheck, FilesVTKWritesPass)
{
  for (const char* name : { "check.nii", "check.nii.gz", "check-pair.hdr" })
  {
    WritePhantom(TempPath(name));
    EXPECT_EQ(txkcarve::CheckNIfTIFile(TempPath(name)), "") << name;
  }
  // The pair also by its voxels' file.
  EXPECT_EQ(txkcarve::CheckNIfTIFile(TempPath("check-pair.img")), "");
  WritePhantom(TempPath("check-2.nii"), 2);
  EXPECT_EQ(txkcarve::CheckNIfTIFile(TempPath("check-2.nii")), "");
  const std::string head = "/usr/share/mricron/templates/ch2.nii.gz";
  if (std::ifstream(head).good())
  {
    EXPECT_EQ(txkcarve::CheckNIfTIFile(head), "");
  }
}

TEST(TxkNIfTICheck, DamagedFilesAreRefusedWithTheReason)
{
  const std::string good = TempPath("damage-me.nii");
  WritePhantom(good);
  const std::vector<char> bytes = txktest::ReadFileBytes(good);
  ASSERT_EQ(bytes.size(), 352u + 12u * 12u * 12u * 4u);
  struct Case
  {
    std::string Name;
    std::vector<char> Bytes;
    std::string Words;
  };
  std::vector<Case> cases;
  cases.push_back({ "cut-in-header.nii", { bytes.begin(), bytes.begin() + 200 }, "ends inside its 348-byte header" });
  cases.push_back({ "cut-in-voxels.nii", { bytes.begin(), bytes.end() - 1 }, "the file is cut short" });
  cases.push_back({ "not-nifti.nii", std::vector<char>(1000, 'x'), "neither NIfTI-1's 348" });
  auto changed = [&bytes](auto change) {
    std::vector<char> copy = bytes;
    change(copy);
    return copy;
  };
  // VTK 9.2's reader segfaulted on this one (found by damaged copies of the ch2 head).
  cases.push_back({ "unknown-type.nii", changed([](std::vector<char>& b) { Put<std::int16_t>(b, 70, 4423); }),
    "data type 4423 is unknown" });
  // Types NIfTI has and VTK's reader does not read: it aborted on float128 (asking for 320 billion
  // doubles for 12^3 voxels) and segfaulted on complex256.
  cases.push_back({ "float128.nii", changed([](std::vector<char>& b) {
    Put<std::int16_t>(b, 70, 1536);
    Put<std::int16_t>(b, 72, 128);
  }),
    "data type 1536 is unknown or not one VTK reads" });
  cases.push_back({ "complex256.nii", changed([](std::vector<char>& b) {
    Put<std::int16_t>(b, 70, 2048);
    Put<std::int16_t>(b, 72, 256);
  }),
    "data type 2048 is unknown or not one VTK reads" });
  cases.push_back({ "wrong-bits.nii", changed([](std::vector<char>& b) { Put<std::int16_t>(b, 72, 8); }),
    "32 bits per voxel, the header says 8" });
  cases.push_back({ "no-dimensions.nii", changed([](std::vector<char>& b) { Put<std::int16_t>(b, 40, 0); }),
    "gives 0 dimensions" });
  cases.push_back({ "nine-dimensions.nii", changed([](std::vector<char>& b) { Put<std::int16_t>(b, 40, 9); }),
    "gives 9 dimensions" });
  cases.push_back({ "negative-dimension.nii", changed([](std::vector<char>& b) { Put<std::int16_t>(b, 44, -3); }),
    "dimension 2 has -3 voxels" });
  cases.push_back({ "larger-dimension.nii", changed([](std::vector<char>& b) { Put<std::int16_t>(b, 46, 13); }),
    "the file is cut short" });
  cases.push_back({ "offset-in-header.nii", changed([](std::vector<char>& b) { Put<float>(b, 108, 100.0f); }),
    "is not past its header" });
  cases.push_back({ "offset-not-a-number.nii",
    changed([](std::vector<char>& b) { Put<float>(b, 108, std::numeric_limits<float>::quiet_NaN()); }),
    "is not past its header" });
  cases.push_back({ "pair-magic-alone.nii", changed([](std::vector<char>& b) { std::memcpy(b.data() + 344, "ni1", 4); }),
    "the .img file beside it is missing" });
  for (const Case& c : cases)
  {
    txktest::WriteFileBytes(TempPath(c.Name), c.Bytes);
    const std::string refused = txkcarve::CheckNIfTIFile(TempPath(c.Name));
    EXPECT_TRUE(Mentions(refused, c.Words)) << c.Name << ": " << refused;
    EXPECT_TRUE(Mentions(refused, c.Name)) << refused;
  }
  // A gzip stream cut short.
  WritePhantom(TempPath("cut.nii.gz"));
  std::vector<char> gz = txktest::ReadFileBytes(TempPath("cut.nii.gz"));
  gz.resize(gz.size() / 2);
  txktest::WriteFileBytes(TempPath("cut.nii.gz"), gz);
  EXPECT_TRUE(Mentions(txkcarve::CheckNIfTIFile(TempPath("cut.nii.gz")), "cut short"));
  // A pair without its .img, named by either file.
  WritePhantom(TempPath("lonely.hdr"));
  std::remove(TempPath("lonely.img").c_str());
  EXPECT_TRUE(Mentions(txkcarve::CheckNIfTIFile(TempPath("lonely.hdr")), ".img file beside it is missing"));
  EXPECT_TRUE(Mentions(txkcarve::CheckNIfTIFile(TempPath("missing.img")), ".hdr beside it is missing"));
}

// Damaged copies (header bytes changed, the file cut or bytes dropped, fixed seed): every copy the
// check passes is read by VTK's reader in this process (a crash fails the test) with the
// header's dimensions. Without the check, VTK's reader segfaulted on one of these copies.
TEST(TxkNIfTICheck, CopiesThatPassAreReadByVTK)
{
  const std::string good = TempPath("fuzz-source.nii");
  WritePhantom(good);
  const std::vector<char> bytes = txktest::ReadFileBytes(good);
  std::mt19937 random(20261225);
  auto below = [&random](std::size_t n) { return static_cast<std::size_t>(random() % n); };
  int passed = 0, refused = 0;
  for (int copy = 0; copy < 200; ++copy)
  {
    std::vector<char> damaged = bytes;
    switch (copy % 4)
    {
      case 0:
        damaged.resize(1 + below(damaged.size() - 1));
        break;
      case 1:
        for (std::size_t n = 1 + below(6); n-- > 0;)
        {
          damaged[below(348)] = static_cast<char>(below(256));
        }
        break;
      case 2:
      {
        // The fields the reader sizes its work by: dimensions, data type, bits, offset.
        const std::size_t fields[] = { 40, 42, 44, 46, 48, 70, 72, 108, 110 };
        const std::size_t at = fields[below(9)];
        damaged[at] = static_cast<char>(below(256));
        damaged[at + 1] = static_cast<char>(below(256));
        break;
      }
      default:
      {
        const std::size_t from = below(damaged.size());
        damaged.erase(damaged.begin() + static_cast<std::ptrdiff_t>(from),
          damaged.begin() + static_cast<std::ptrdiff_t>(std::min(damaged.size(), from + 1 + below(500))));
        break;
      }
    }
    const std::string path = TempPath("fuzz-copy.nii");
    txktest::WriteFileBytes(path, damaged);
    if (!txkcarve::CheckNIfTIFile(path).empty())
    {
      ++refused;
      continue;
    }
    ++passed;
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* volume = reader->GetOutput();
    std::int16_t dims[8];
    std::memcpy(dims, damaged.data() + 40, sizeof dims);
    ASSERT_NE(volume->GetPointData()->GetScalars(), nullptr) << "copy " << copy;
    EXPECT_EQ(volume->GetDimensions()[0], dims[1]) << "copy " << copy;
  }
  std::printf("damaged copies: %d passed the check and were read, %d refused\n", passed, refused);
  EXPECT_GT(passed, 0);
  EXPECT_GT(refused, 0);
}
