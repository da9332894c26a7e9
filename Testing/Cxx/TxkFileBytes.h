// Test helper: a file's bytes, and a file written with them (damaged copies of good files).
#ifndef TxkFileBytes_h
#define TxkFileBytes_h

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace txktest
{
inline std::vector<char> ReadFileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void WriteFileBytes(const std::string& path, const std::vector<char>& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}
}

#endif
