#include "vtkTxkOpenVDBLayout.h"

#include <openvdb/version.h>

#include <algorithm>
#include <cstdint>
#include <fstream>

namespace txkvdb
{
namespace
{

// Reads the file front to back, each read first checked against the file's size.
class BoundedReader
{
public:
  BoundedReader(const std::string& path, long long size)
    : In(path, std::ios::binary)
    , Size(size)
    , Limit(size)
  {
  }

  // Reads `bytes` bytes into `data`; false, with what was being read, when they pass the limit.
  bool Read(void* data, long long bytes, const std::string& what)
  {
    if (bytes < 0 || bytes > this->Limit - this->At)
    {
      this->Failure = what;
      return false;
    }
    this->In.read(static_cast<char*>(data), static_cast<std::streamsize>(bytes));
    if (!this->In)
    {
      this->Failure = what;
      return false;
    }
    this->At += bytes;
    return true;
  }

  // Skips `bytes` bytes; false when they pass the limit.
  bool Skip(long long bytes, const std::string& what)
  {
    return this->SeekTo(this->At + bytes, what);
  }

  // Skips an OpenVDB string or metadata value: a 32-bit length, then that many bytes.
  bool SkipSized(const std::string& what)
  {
    std::uint32_t length = 0;
    return this->Read(&length, sizeof(length), what) && this->Skip(length, what);
  }

  bool ReadString(std::string* text, const std::string& what)
  {
    std::uint32_t length = 0;
    if (!this->Read(&length, sizeof(length), what))
    {
      return false;
    }
    if (length > this->Limit - this->At)
    {
      this->Failure = what;
      return false;
    }
    text->assign(length, '\0');
    return this->Read(&(*text)[0], length, what);
  }

  bool SeekTo(long long position, const std::string& what)
  {
    if (position < this->At || position > this->Limit)
    {
      this->Failure = what;
      return false;
    }
    this->In.seekg(static_cast<std::streamoff>(position));
    this->At = position;
    return static_cast<bool>(this->In);
  }

  long long Remaining() const { return this->Limit - this->At; }
  long long Position() const { return this->At; }

  // Reads stop at `limit` (at most the file's end) until it is changed again.
  void SetLimit(long long limit) { this->Limit = std::min(limit, this->Size); }

  std::string Failure;

private:
  std::ifstream In;
  long long Size = 0;
  long long Limit = 0;
  long long At = 0;
};

// Skips a metadata map (io's MetaMap::readMeta): a count, then per item a name, a type name and a
// sized value.
bool SkipMetadata(BoundedReader& in, const std::string& what)
{
  std::uint32_t items = 0;
  if (!in.Read(&items, sizeof(items), what))
  {
    return false;
  }
  if (items > in.Remaining() / 12) // 12: the three lengths of an item
  {
    in.Failure = what + " (" + std::to_string(items) + " items)";
    return false;
  }
  for (std::uint32_t i = 0; i < items; ++i)
  {
    if (!in.SkipSized(what) || !in.SkipSized(what) || !in.SkipSized(what))
    {
      return false;
    }
  }
  return true;
}

} // namespace

bool CheckFileLayout(const std::string& path, long long size, std::string* why)
{
  BoundedReader in(path, size);
  auto corrupt = [&]() {
    *why = "the file is truncated or corrupt: its " + in.Failure + " runs past the file's end (" +
      std::to_string(size) + " bytes) or into the part that follows";
    return false;
  };
  // The header (OpenVDB's io::Archive::readHeader): the magic number (8 bytes), the format and
  // library versions, whether grids have offsets, a compression flag in formats 220 and 221,
  // and the UUID.
  std::uint32_t format = 0;
  char hasOffsets = 0;
  if (!in.Skip(8, "header") || !in.Read(&format, sizeof(format), "header"))
  {
    return corrupt();
  }
  if (format < 212)
  {
    return true; // an old layout: OpenVDB refuses or reads it, unchecked here
  }
  if (!in.Skip(8, "header") || !in.Read(&hasOffsets, 1, "header"))
  {
    return corrupt();
  }
  if (!hasOffsets)
  {
    return true; // grids stored one after the other, with no positions to check
  }
  const bool compressionFlag = format >= openvdb::OPENVDB_FILE_VERSION_SELECTIVE_COMPRESSION &&
    format < openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION;
  const long long uuidBytes = format >= openvdb::OPENVDB_FILE_VERSION_BOOST_UUID ? 36 : 16;
  if (!in.Skip((compressionFlag ? 1 : 0) + uuidBytes, "header"))
  {
    return corrupt();
  }
  if (!SkipMetadata(in, "metadata"))
  {
    return corrupt();
  }
  // The grid descriptors (io::GridDescriptor::read): unique name, type, instance parent (format
  // 216 on), then the positions of the grid, of its data blocks and of its end, where the next
  // descriptor starts.
  std::int32_t grids = 0;
  if (!in.Read(&grids, sizeof(grids), "grid count"))
  {
    return corrupt();
  }
  if (grids < 0 || grids > in.Remaining() / 32) // 32: three lengths and three positions at least
  {
    in.Failure = "grid count (" + std::to_string(grids) + ")";
    return corrupt();
  }
  for (std::int32_t g = 0; g < grids; ++g)
  {
    std::string name, type, parent;
    std::int64_t positions[3] = { 0, 0, 0 }; // grid, blocks, end
    if (!in.ReadString(&name, "grid descriptor") || !in.ReadString(&type, "grid descriptor") ||
      (format >= openvdb::OPENVDB_FILE_VERSION_GRID_INSTANCING &&
        !in.ReadString(&parent, "grid descriptor")) ||
      !in.Read(positions, sizeof(positions), "grid descriptor"))
    {
      return corrupt();
    }
    const std::string shown = name.substr(0, name.find('\0')); // a unique name may have a suffix
    const long long descriptorEnd = in.Position();
    // An instance shares its parent's tree: it has no blocks of its own (position 0).
    const bool instance = !parent.empty();
    const bool ordered = positions[0] >= descriptorEnd &&
      (instance ? positions[2] >= positions[0]
                : positions[1] >= positions[0] && positions[2] >= positions[1]);
    if (!ordered)
    {
      *why = "the file is corrupt: grid '" + shown + "' has positions out of order (" +
        std::to_string(positions[0]) + ", " + std::to_string(positions[1]) + ", " +
        std::to_string(positions[2]) + ")";
      return false;
    }
    if (positions[2] > size)
    {
      *why = "the file is truncated: grid '" + shown + "' ends at byte " +
        std::to_string(positions[2]) + " of a file of " + std::to_string(size) + " bytes";
      return false;
    }
    // The grid's compression flags (format 222 on) and metadata, before its transform and
    // topology, all before its blocks.
    in.SeekTo(positions[0], "grid descriptor"); // not before the reader: checked above
    in.SetLimit(instance ? positions[2] : positions[1]);
    const std::string gridMetadata = "grid '" + shown + "' metadata";
    if ((format >= openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION &&
          !in.Skip(4, gridMetadata)) ||
      !SkipMetadata(in, gridMetadata))
    {
      return corrupt();
    }
    in.SetLimit(size);
    if (!in.SeekTo(positions[2], "grid descriptor"))
    {
      return corrupt();
    }
  }
  return true;
}

}
