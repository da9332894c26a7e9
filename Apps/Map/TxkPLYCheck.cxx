#include "TxkPLYCheck.h"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace txkmap
{
namespace
{

// A value type of the header: its size in bytes (0: a name VTK's reader does not know).
struct ValueType
{
  int Size = 0;
  bool Integer = false, Signed = false;
};

ValueType TypeNamed(const std::string& name)
{
  struct Named
  {
    const char* Name;
    ValueType Type;
  };
  // The names VTK 9.2's PLY reader knows (vtkPLY.cxx's type_names).
  static const Named types[] = { { "char", { 1, true, true } }, { "int8", { 1, true, true } },
    { "uchar", { 1, true, false } }, { "uint8", { 1, true, false } },
    { "short", { 2, true, true } }, { "int16", { 2, true, true } },
    { "ushort", { 2, true, false } }, { "uint16", { 2, true, false } },
    { "int", { 4, true, true } }, { "int32", { 4, true, true } },
    { "uint", { 4, true, false } }, { "uint32", { 4, true, false } },
    { "float", { 4, false, true } }, { "float32", { 4, false, true } },
    { "double", { 8, false, true } }, { "float64", { 8, false, true } } };
  for (const Named& t : types)
  {
    if (name == t.Name)
    {
      return t.Type;
    }
  }
  return {};
}

struct Property
{
  std::string Name;
  bool List = false;
  ValueType Count; // lists only
  ValueType Item;
};

struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Properties;
};

// Words of a line as VTK's reader splits them: on spaces, tabs and carriage returns, up to a
// NUL byte (it reads lines as C strings).
std::vector<std::string> WordsOf(const std::string& data, std::size_t begin, std::size_t end)
{
  std::vector<std::string> words;
  end = std::min(end, data.find('\0', begin));
  std::size_t i = begin;
  while (i < end)
  {
    while (i < end && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r'))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < end && data[i] != ' ' && data[i] != '\t' && data[i] != '\r')
    {
      ++i;
    }
    if (i > start)
    {
      words.emplace_back(data, start, i - start);
    }
  }
  return words;
}

// A count written as a plain decimal integer in [0, INT_MAX] (VTK's reader keeps counts in an
// int), or -1.
long long CountFrom(const std::string& word)
{
  if (word.empty() || word.size() > 10)
  {
    return -1;
  }
  long long value = 0;
  for (const char c : word)
  {
    if (c < '0' || c > '9')
    {
      return -1;
    }
    value = 10 * value + (c - '0');
  }
  return value <= INT_MAX ? value : -1;
}

std::string CutShort(const Element& element, long long index, const std::string& where)
{
  std::ostringstream message;
  message << "the file ends " << where << " in element '" << element.Name << "' " << index
          << " of " << element.Count << " (cut short?)";
  return message.str();
}

// VTK reads an ASCII element from one line of at most this many characters, newline included.
constexpr std::size_t LongestASCIILine = 4095;
// VTK's PLY reader keeps a face's point count in an unsigned char.
constexpr std::uint64_t MostFacePoints = 255;

// The face's point list (VTK's reader renames "vertex_index" to it).
bool IsFaceIndices(const Element& element, const Property& property)
{
  return element.Name == "face" && property.Name == "vertex_indices";
}

std::string TooManyFacePoints(long long index, std::uint64_t points)
{
  return "face " + std::to_string(index) + " has " + std::to_string(points) +
    " points; VTK's PLY reader keeps " + std::to_string(MostFacePoints) + " at most";
}

// What VTK 9.2's reader assumes of the header without checking it (each broken assumption
// crashed it or misread the faces): a vertex element with x, y and z, before any face element;
// faces with a point list; the properties it reads by name of their kind (lists or not); no
// element it does not read before the ones it does (it does not skip their data).
std::string CheckLayout(const std::vector<Element>& elements)
{
  static const std::vector<std::string> vertexScalars = { "x", "y", "z", "nx", "ny", "nz", "u",
    "v", "texture_u", "texture_v", "red", "green", "blue", "alpha", "diffuse_red",
    "diffuse_green", "diffuse_blue" };
  static const std::vector<std::string> faceScalars = { "intensity", "red", "green", "blue",
    "alpha" };
  std::size_t lastRead = 0;
  bool vertex = false;
  for (std::size_t e = 0; e < elements.size(); ++e)
  {
    lastRead = elements[e].Name == "vertex" || elements[e].Name == "face" ? e : lastRead;
  }
  for (std::size_t e = 0; e < elements.size(); ++e)
  {
    const Element& element = elements[e];
    const bool isVertex = element.Name == "vertex", isFace = element.Name == "face";
    if (!isVertex && !isFace)
    {
      if (e < lastRead)
      {
        return "element '" + element.Name + "' comes before a vertex or face element: VTK's PLY "
          "reader does not skip its data";
      }
      continue;
    }
    if (isFace && !vertex)
    {
      return "the face element comes before the vertex element";
    }
    auto find = [&element](const char* name) -> const Property* {
      for (const Property& property : element.Properties)
      {
        if (property.Name == name)
        {
          return &property;
        }
      }
      return nullptr;
    };
    for (const char* name : { "x", "y", "z" })
    {
      if (isVertex && !find(name))
      {
        return std::string("the vertex element has no property '") + name + "'";
      }
    }
    for (const std::string& name : isVertex ? vertexScalars : faceScalars)
    {
      const Property* property = find(name.c_str());
      if (property && property->List)
      {
        return "property '" + name + "' of element '" + element.Name +
          "' is a list; VTK's PLY reader reads one value";
      }
    }
    if (isFace)
    {
      const Property* indices = find("vertex_indices");
      if (!indices || !indices->List)
      {
        return "the face element has no list property 'vertex_indices'";
      }
      const Property* texcoord = find("texcoord");
      if (texcoord && !texcoord->List)
      {
        return "property 'texcoord' of element 'face' is not a list";
      }
    }
    vertex = vertex || isVertex;
  }
  return vertex ? std::string() : "the file has no vertex element";
}

// "" for a face's point index (as VTK's reader converts it, to int) in [0, points), else the
// message: VTK reads the points of faces by these indices without checking them.
std::string PointIndexError(long long value, long long points, long long face)
{
  if (value >= 0 && value < points)
  {
    return {};
  }
  return "face " + std::to_string(face) + " names point " + std::to_string(value) + ", but there are " +
    std::to_string(points);
}

// An ASCII word as VTK's reader converts it to int for a list count or a face index (atoi,
// strtoul or atof, by the value's type); -1 beyond int.
long long ASCIIIntValue(const std::string& word, const ValueType& type)
{
  if (!type.Integer)
  {
    const double value = std::atof(word.c_str());
    return std::isfinite(value) && std::abs(value) < 2147483648.0 ? static_cast<long long>(value) : -1;
  }
  if (type.Size == 4 && !type.Signed)
  {
    return static_cast<int>(static_cast<unsigned int>(std::strtoul(word.c_str(), nullptr, 10)));
  }
  // atoi itself is undefined beyond int: strtoll, and out of int counts as out of range.
  const long long value = std::strtoll(word.c_str(), nullptr, 10);
  return value >= INT_MIN && value <= INT_MAX ? value : -1;
}

std::string CheckASCII(const std::string& data, std::size_t pos, long long line,
  const std::vector<Element>& elements)
{
  long long points = 0;
  for (const Element& element : elements)
  {
    points = element.Name == "vertex" ? element.Count : points;
    for (long long index = 0; index < element.Count; ++index, ++line)
    {
      if (pos >= data.size())
      {
        return CutShort(element, index, "at line " + std::to_string(line));
      }
      const std::size_t end = data.find('\n', pos);
      if (end == std::string::npos)
      {
        // VTK's reader then takes the line for the end of the file.
        return "line " + std::to_string(line) + " (element '" + element.Name + "' " +
          std::to_string(index) + ") does not end with a newline (cut short?)";
      }
      if (end - pos + 1 > LongestASCIILine)
      {
        return "line " + std::to_string(line) + " is longer than VTK's PLY reader reads (" +
          std::to_string(LongestASCIILine) + " characters)";
      }
      const std::vector<std::string> words = WordsOf(data, pos, end);
      std::size_t word = 0;
      for (const Property& property : element.Properties)
      {
        long long values = 1;
        if (property.List)
        {
          const long long count = word < words.size() ? ASCIIIntValue(words[word], property.Count) : 0;
          if (word < words.size() && count < 0)
          {
            return "line " + std::to_string(line) + ": the list count '" + words[word] +
              "' of element '" + element.Name + "' " + std::to_string(index) +
              " is not a count";
          }
          if (IsFaceIndices(element, property) && static_cast<std::uint64_t>(count) > MostFacePoints)
          {
            return "line " + std::to_string(line) + ": " + TooManyFacePoints(index, count);
          }
          values = 1 + count;
        }
        if (words.size() - word < static_cast<std::size_t>(values))
        {
          std::ostringstream message;
          message << "line " << line << " (element '" << element.Name << "' " << index
                  << ") has " << words.size() << " values, fewer than its properties need";
          return message.str();
        }
        if (IsFaceIndices(element, property))
        {
          for (long long k = 1; k < values; ++k)
          {
            const std::string error =
              PointIndexError(ASCIIIntValue(words[word + k], property.Item), points, index);
            if (!error.empty())
            {
              return "line " + std::to_string(line) + ": " + error;
            }
          }
        }
        word += static_cast<std::size_t>(values);
      }
      pos = end + 1;
    }
  }
  return {};
}

std::uint64_t ReadUnsigned(const unsigned char* bytes, int size, bool bigEndian)
{
  std::uint64_t value = 0;
  for (int i = 0; i < size; ++i)
  {
    value = (value << 8) | bytes[bigEndian ? i : size - 1 - i];
  }
  return value;
}

// A binary value as VTK's reader converts it to int for a list count or a face index (-1 for
// a float beyond int).
long long BinaryIntValue(const unsigned char* bytes, const ValueType& type, bool bigEndian)
{
  const std::uint64_t raw = ReadUnsigned(bytes, type.Size, bigEndian);
  if (!type.Integer)
  {
    double value = 0.0;
    if (type.Size == 4)
    {
      const auto bits = static_cast<std::uint32_t>(raw);
      float f = 0.0f;
      std::memcpy(&f, &bits, sizeof f);
      value = f;
    }
    else
    {
      std::memcpy(&value, &raw, sizeof value);
    }
    return std::isfinite(value) && std::abs(value) < 2147483648.0 ? static_cast<long long>(value) : -1;
  }
  if (type.Signed)
  {
    const int shift = 64 - 8 * type.Size; // sign-extend
    return static_cast<long long>(static_cast<std::int64_t>(raw << shift) >> shift);
  }
  return type.Size == 4 ? static_cast<int>(static_cast<std::uint32_t>(raw)) : static_cast<long long>(raw);
}

std::string CheckBinary(const std::string& data, std::size_t pos, bool bigEndian,
  const std::vector<Element>& elements)
{
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::size_t size = data.size();
  long long points = 0;
  for (const Element& element : elements)
  {
    points = element.Name == "vertex" ? element.Count : points;
    bool fixed = true;
    std::size_t rowBytes = 0;
    for (const Property& property : element.Properties)
    {
      fixed = fixed && !property.List;
      rowBytes += static_cast<std::size_t>(property.Item.Size);
    }
    if (fixed && rowBytes == 0)
    {
      continue; // an element without properties takes no bytes
    }
    if (fixed)
    {
      // Counts are below 2^31 and rows below 2^20 bytes: no overflow.
      const std::size_t need = static_cast<std::size_t>(element.Count) * rowBytes;
      if (need > size - pos)
      {
        const long long whole = static_cast<long long>((size - pos) / rowBytes);
        return CutShort(element, whole, "at byte " + std::to_string(pos + whole * rowBytes));
      }
      pos += need;
      continue;
    }
    for (long long index = 0; index < element.Count; ++index)
    {
      for (const Property& property : element.Properties)
      {
        if (!property.List)
        {
          if (static_cast<std::size_t>(property.Item.Size) > size - pos)
          {
            return CutShort(element, index, "at byte " + std::to_string(pos));
          }
          pos += static_cast<std::size_t>(property.Item.Size);
          continue;
        }
        const int countSize = property.Count.Size;
        if (static_cast<std::size_t>(countSize) > size - pos)
        {
          return CutShort(element, index, "at byte " + std::to_string(pos));
        }
        // As VTK's reader converts it, to int (a float count too).
        const long long count = BinaryIntValue(bytes + pos, property.Count, bigEndian);
        if (count < 0)
        {
          return "element '" + element.Name + "' " + std::to_string(index) + " (byte " +
            std::to_string(pos) + ") has a list count that is negative or beyond 2^31 - 1";
        }
        const auto raw = static_cast<std::uint64_t>(count);
        if (IsFaceIndices(element, property) && raw > MostFacePoints)
        {
          return TooManyFacePoints(index, raw) + " (byte " + std::to_string(pos) + ")";
        }
        pos += static_cast<std::size_t>(countSize);
        const std::uint64_t items = raw * static_cast<std::uint64_t>(property.Item.Size);
        if (items > size - pos)
        {
          return CutShort(element, index, "inside a list of " + std::to_string(raw) + " values");
        }
        for (std::uint64_t k = 0; IsFaceIndices(element, property) && k < raw; ++k)
        {
          const std::string error = PointIndexError(
            BinaryIntValue(bytes + pos + k * property.Item.Size, property.Item, bigEndian), points, index);
          if (!error.empty())
          {
            return error + " (byte " + std::to_string(pos + k * property.Item.Size) + ")";
          }
        }
        pos += static_cast<std::size_t>(items);
      }
    }
  }
  return {};
}

} // namespace

std::string CheckPLYFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot open the file";
  }
  const std::string data{ std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>() };
  std::vector<Element> elements;
  std::string format;
  std::size_t pos = 0;
  long long line = 1;
  for (;; ++line)
  {
    if (pos >= data.size())
    {
      return "the header has no end_header line";
    }
    std::size_t end = data.find('\n', pos);
    end = end == std::string::npos ? data.size() : end;
    const std::vector<std::string> words = WordsOf(data, pos, end);
    const std::string where = "header line " + std::to_string(line) + ": ";
    if (end - pos + 1 > LongestASCIILine)
    {
      return where + "longer than VTK's PLY reader reads (" + std::to_string(LongestASCIILine) +
        " characters)";
    }
    pos = std::min(end + 1, data.size());
    if (words.empty())
    {
      return where + "empty";
    }
    const std::string& keyword = words[0];
    if (keyword == "end_header")
    {
      break;
    }
    if (keyword == "format")
    {
      if (words.size() < 3 ||
        (words[1] != "ascii" && words[1] != "binary_little_endian" &&
          words[1] != "binary_big_endian"))
      {
        return where + "the format is not ascii, binary_little_endian or binary_big_endian";
      }
      format = words[1];
    }
    else if (keyword == "element")
    {
      const long long count = words.size() >= 3 ? CountFrom(words[2]) : -1;
      if (count < 0)
      {
        return where + "an element needs a name and a count from 0 to 2^31 - 1";
      }
      elements.push_back({ words[1], count, {} });
    }
    else if (keyword == "property")
    {
      if (elements.empty())
      {
        return where + "a property before any element";
      }
      Property property;
      property.List = words.size() >= 2 && words[1] == "list";
      const std::size_t needed = property.List ? 5 : 3;
      if (words.size() < needed)
      {
        return where + (property.List ? "a list property needs a count type, a value type and a name"
                                      : "a property needs a type and a name");
      }
      property.Item = TypeNamed(words[property.List ? 3 : 1]);
      property.Name = words[property.List ? 4 : 2];
      if (property.Name.find("vertex_index") != std::string::npos &&
        property.Name.find("vertex_indices") == std::string::npos)
      {
        // VTK's reader renames it, as it reads every line.
        property.Name.replace(property.Name.find("vertex_index"), 12, "vertex_indices");
      }
      if (property.List)
      {
        property.Count = TypeNamed(words[2]);
        if (property.Count.Size == 0)
        {
          return where + "unknown count type '" + words[2] + "'";
        }
      }
      if (property.Item.Size == 0)
      {
        return where + "unknown value type '" + words[property.List ? 3 : 1] + "'";
      }
      elements.back().Properties.push_back(property);
    }
    // "comment", "obj_info" and other lines: VTK's reader skips them.
  }
  if (format.empty())
  {
    return "the header has no format line";
  }
  const std::string layout = CheckLayout(elements);
  if (!layout.empty())
  {
    return layout;
  }
  return format == "ascii" ? CheckASCII(data, pos, line + 1, elements)
                           : CheckBinary(data, pos, format == "binary_big_endian", elements);
}

} // namespace txkmap
