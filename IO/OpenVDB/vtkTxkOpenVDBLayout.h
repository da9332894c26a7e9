// A check of an OpenVDB file's layout before OpenVDB reads it: every length and position its
// header, grid descriptors and metadata give must fit in the file. OpenVDB 10 does not check
// them, and reading past the end of a truncated or corrupt file gives it values it never read
// (minutes of work and gigabytes for one string, found by damaged files); the check makes those
// files a prompt error.
#ifndef vtkTxkOpenVDBLayout_h
#define vtkTxkOpenVDBLayout_h

#include <string>

namespace txkvdb
{

// True when the header, the file's metadata and every grid descriptor of the `size`-byte file
// lie within it, every grid's data (from its descriptor's positions) ends within it, and every
// grid's metadata ends before its data blocks; false with what does not in *why ("the file is
// truncated: ...", "the file is corrupt: ..." or "the file is truncated or corrupt: ...").
// Layouts this check does not know (files older than format 212, or without grid offsets) pass.
bool CheckFileLayout(const std::string& path, long long size, std::string* why);

}

#endif
