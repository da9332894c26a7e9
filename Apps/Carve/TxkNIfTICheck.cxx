#include "TxkNIfTICheck.h"

#include "vtk_zlib.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <utility>

namespace txkcarve
{
namespace
{
// The header fields the check needs, whatever the version and byte order.
struct Header
{
  int Version = 0;           // 1 or 2
  bool SingleFile = true;    // magic "n+1" / "n+2": the voxels follow the header in the same file
  std::int64_t Dimensions[8] = {};
  int DataType = 0;
  int BitsPerVoxel = 0;
  double DataOffset = 0.0;   // bytes from the start of the data's file
};

// A file read through zlib: plain files and gzip streams alike.
class Input
{
public:
  explicit Input(const std::string& path)
    : Path(path)
    , File(gzopen(path.c_str(), "rb"))
  {
  }
  ~Input()
  {
    if (this->File)
    {
      gzclose(this->File);
    }
  }
  Input(const Input&) = delete;
  Input& operator=(const Input&) = delete;

  bool IsOpen() const { return this->File != nullptr; }

  // Bytes read into buffer (fewer at the end or on an error).
  std::size_t Read(void* buffer, std::size_t size)
  {
    const int got = gzread(this->File, buffer, static_cast<unsigned>(size));
    return got > 0 ? static_cast<std::size_t>(got) : 0;
  }

  // The bytes left: of a plain file from its size (VTK's reader reads it next, once is enough),
  // of a gzip stream by reading it; -1 when the stream is damaged (cut short or corrupt).
  std::int64_t CountRest()
  {
    if (gzdirect(this->File))
    {
      std::ifstream plain(this->Path, std::ios::binary | std::ios::ate);
      const std::int64_t size = plain ? static_cast<std::int64_t>(plain.tellg()) : -1;
      return size < 0 ? -1 : std::max<std::int64_t>(0, size - gztell(this->File));
    }
    std::unique_ptr<char[]> chunk(new char[1 << 16]);
    std::int64_t total = 0;
    for (;;)
    {
      const int got = gzread(this->File, chunk.get(), 1 << 16);
      if (got < 0)
      {
        return -1;
      }
      if (got == 0)
      {
        int code = Z_OK;
        gzerror(this->File, &code);
        return code == Z_OK || code == Z_STREAM_END ? total : -1;
      }
      total += got;
    }
  }

private:
  std::string Path;
  gzFile File;
};

template <typename T>
T Field(const unsigned char* bytes, std::size_t offset, bool swap)
{
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, bytes + offset, sizeof(T));
  if (swap)
  {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
    {
      std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    }
  }
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

// The NIfTI data types vtkNIFTIImageReader reads, with their bytes per voxel.
const std::map<int, int>& ReadableTypes()
{
  static const std::map<int, int> types = { { 2, 1 }, { 4, 2 }, { 8, 4 }, { 16, 4 }, { 32, 8 },
    { 64, 8 }, { 128, 3 }, { 256, 1 }, { 512, 2 }, { 768, 4 }, { 1024, 8 }, { 1280, 8 },
    { 1792, 16 }, { 2304, 4 } };
  return types;
}

// Parses the header's first bytes; "" or what is wrong.
std::string ParseHeader(const unsigned char* bytes, std::size_t size, Header* header)
{
  if (size < 4)
  {
    return "it is too short for a NIfTI header";
  }
  const auto sizeOfHeader = Field<std::int32_t>(bytes, 0, false);
  const auto swappedSize = Field<std::int32_t>(bytes, 0, true);
  bool swap = false;
  if (sizeOfHeader == 348 || sizeOfHeader == 540)
  {
    header->Version = sizeOfHeader == 348 ? 1 : 2;
  }
  else if (swappedSize == 348 || swappedSize == 540)
  {
    header->Version = swappedSize == 348 ? 1 : 2;
    swap = true;
  }
  else
  {
    return "its header size is " + std::to_string(sizeOfHeader) +
      ", neither NIfTI-1's 348 nor NIfTI-2's 540 (in either byte order)";
  }
  const std::size_t needed = header->Version == 1 ? 348 : 540;
  if (size < needed)
  {
    return "it ends inside its " + std::to_string(needed) + "-byte header";
  }
  if (header->Version == 1)
  {
    for (int d = 0; d < 8; ++d)
    {
      header->Dimensions[d] = Field<std::int16_t>(bytes, 40 + 2 * d, swap);
    }
    header->DataType = Field<std::int16_t>(bytes, 70, swap);
    header->BitsPerVoxel = Field<std::int16_t>(bytes, 72, swap);
    header->DataOffset = Field<float>(bytes, 108, swap);
    header->SingleFile = std::memcmp(bytes + 344, "n+1", 4) == 0;
  }
  else
  {
    header->DataType = Field<std::int16_t>(bytes, 12, swap);
    header->BitsPerVoxel = Field<std::int16_t>(bytes, 14, swap);
    for (int d = 0; d < 8; ++d)
    {
      header->Dimensions[d] = Field<std::int64_t>(bytes, 16 + 8 * d, swap);
    }
    header->DataOffset = static_cast<double>(Field<std::int64_t>(bytes, 168, swap));
    header->SingleFile = std::memcmp(bytes + 4, "n+2", 4) == 0;
  }
  return std::string();
}

bool EndsWith(const std::string& text, const std::string& end)
{
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// A pair's other file beside path: path's name with `suffix` (".img" or ".hdr"), plain or
// gzipped, the first that exists; or "".
std::string PairFile(const std::string& path, const char* suffix)
{
  std::string base = path;
  for (const char* end : { ".gz", ".hdr", ".img" })
  {
    if (EndsWith(base, end))
    {
      base.resize(base.size() - std::strlen(end));
    }
  }
  for (const std::string& name : { base + suffix, base + suffix + ".gz" })
  {
    if (std::ifstream(name).good())
    {
      return name;
    }
  }
  return std::string();
}
} // namespace

std::string CheckNIfTIFile(const std::string& path)
{
  const std::string refused = "volume " + path + " is not a NIfTI file VTK can read: ";
  // An .img names a pair's voxels: its header is the .hdr beside it.
  const bool image = EndsWith(path, ".img") || EndsWith(path, ".img.gz");
  const std::string headerPath = image ? PairFile(path, ".hdr") : path;
  if (headerPath.empty())
  {
    return refused + "it is the .img of a pair, and the .hdr beside it is missing";
  }
  Input input(headerPath);
  if (!input.IsOpen())
  {
    return "volume " + headerPath + " cannot be opened";
  }
  unsigned char bytes[540] = {};
  const std::size_t got = input.Read(bytes, sizeof bytes);
  Header header;
  const std::string headerError = ParseHeader(bytes, got, &header);
  if (!headerError.empty())
  {
    return refused + headerError;
  }
  const std::int64_t rank = header.Dimensions[0];
  if (rank < 1 || rank > 7)
  {
    return refused + "its header gives " + std::to_string(rank) + " dimensions (1 to 7 are allowed)";
  }
  std::uint64_t voxels = 1;
  for (int d = 1; d <= rank; ++d)
  {
    if (header.Dimensions[d] < 1)
    {
      return refused + "dimension " + std::to_string(d) + " has " +
        std::to_string(header.Dimensions[d]) + " voxels";
    }
    if (__builtin_mul_overflow(voxels, static_cast<std::uint64_t>(header.Dimensions[d]), &voxels))
    {
      return refused + "its dimensions hold more voxels than can be counted";
    }
  }
  const auto type = ReadableTypes().find(header.DataType);
  if (type == ReadableTypes().end())
  {
    return refused + "its data type " + std::to_string(header.DataType) +
      " is unknown or not one VTK reads";
  }
  if (header.BitsPerVoxel != 8 * type->second)
  {
    return refused + "its data type " + std::to_string(header.DataType) + " has " +
      std::to_string(8 * type->second) + " bits per voxel, the header says " +
      std::to_string(header.BitsPerVoxel);
  }
  std::uint64_t dataBytes = 0;
  if (__builtin_mul_overflow(voxels, static_cast<std::uint64_t>(type->second), &dataBytes))
  {
    return refused + "its voxels hold more bytes than can be counted";
  }
  const double headerEnd = header.Version == 1 ? 352.0 : 544.0;
  const double offset = header.DataOffset;
  if (!std::isfinite(offset) || offset < (header.SingleFile ? headerEnd : 0.0) || offset > 0x1p62)
  {
    return refused + "its data offset " + std::to_string(offset) + " is not past its header";
  }
  // The bytes after the data offset in the file that holds the voxels (-1: that file's gzip
  // stream is damaged, so the count is not known).
  std::int64_t fileBytes = -1;
  std::string dataFile = path;
  if (header.SingleFile)
  {
    const std::int64_t rest = input.CountRest();
    fileBytes = rest < 0 ? -1 : static_cast<std::int64_t>(got) + rest;
  }
  else
  {
    dataFile = image ? path : PairFile(path, ".img");
    if (dataFile.empty())
    {
      return refused + "its header is one of a pair, and the .img file beside it is missing";
    }
    Input data(dataFile);
    fileBytes = data.IsOpen() ? data.CountRest() : -1;
  }
  if (fileBytes < 0)
  {
    return refused + dataFile + " is cut short or damaged (its gzip stream does not end well)";
  }
  const double available = static_cast<double>(fileBytes) - offset;
  if (available < static_cast<double>(dataBytes))
  {
    return refused + "its header announces " + std::to_string(dataBytes) + " bytes of voxels, " +
      dataFile + " holds " + std::to_string(static_cast<long long>(std::max(available, 0.0))) +
      " after the data offset (the file is cut short)";
  }
  return std::string();
}
}
