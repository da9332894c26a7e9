#include "vtkTxkImageReader.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>
#include <vector>
#include <cctype>
#include <cstdlib>
#include <string>
#include <sys/stat.h>

vtkStandardNewMacro(vtkTxkImageReader);

namespace
{
OIIO::TypeDesc FileTypeFor(int vtkType)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      return OIIO::TypeDesc::UINT8;
    case VTK_UNSIGNED_SHORT:
      return OIIO::TypeDesc::UINT16;
    default:
      return OIIO::TypeDesc::FLOAT;
  }
}

int VTKTypeFor(const OIIO::TypeDesc& format)
{
  if (format == OIIO::TypeDesc::UINT8)
  {
    return VTK_UNSIGNED_CHAR;
  }
  if (format == OIIO::TypeDesc::UINT16)
  {
    return VTK_UNSIGNED_SHORT;
  }
  return VTK_FLOAT; // half, float, double and signed/32-bit integers all become float
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Whether values in this colour space are sRGB-encoded. Files that declare nothing follow the
// convention of their type: integer pixels are display-referred (sRGB), float pixels are linear.
bool IsSRGBSpace(const std::string& colorSpace, int vtkType)
{
  const std::string name = Lower(colorSpace);
  if (name.empty())
  {
    return vtkType != VTK_FLOAT;
  }
  if (name.rfind("lin", 0) == 0 || name == "scene_linear" || name == "raw")
  {
    return false;
  }
  if (name.rfind("gamma", 0) == 0)
  {
    const double gamma = std::atof(name.c_str() + 5);
    return gamma > 2.0 && gamma < 2.4; // close enough to the sRGB curve to be decoded as sRGB
  }
  return name.find("srgb") != std::string::npos;
}

// OpenImageIO's message, cut to its first lines: a damaged file may give one line per row (70,000
// "failed reading line" lines for a truncated 70000 x 70000 TIFF), which no one can read.
std::string ShortMessage(const std::string& message)
{
  constexpr int keptLines = 3;
  std::size_t rest = 0; // where the lines after the kept ones start
  for (int line = 0; line < keptLines; ++line)
  {
    const std::size_t end = message.find('\n', rest);
    if (end == std::string::npos)
    {
      return message;
    }
    rest = end + 1;
  }
  if (rest >= message.size())
  {
    return message;
  }
  const auto more = std::count(message.begin() + static_cast<std::ptrdiff_t>(rest), message.end(), '\n') +
    (message.back() == '\n' ? 0 : 1);
  return message.substr(0, rest) + "(and " + std::to_string(more) + " more lines)";
}

// Opens the file keeping the stored pixel values: OpenImageIO would otherwise premultiply the colour
// of files with unassociated alpha (PNG, TIFF) by their alpha.
std::unique_ptr<OIIO::ImageInput> OpenImage(const char* path)
{
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return OIIO::ImageInput::open(path, &config);
}

// Reads the pixels of VTK extent `extent` (rows counted from the bottom) of the open level into
// `out`, whose rows are the extent's, bottom first. Only the file rows (scanline files) or tiles
// (tiled files) that cover the extent are read; for scanline files every row above the extent is
// still decoded by sequential formats such as PNG, which cannot seek.
bool ReadPixels(OIIO::ImageInput& in, int mipLevel, const int extent[6], int channels,
  OIIO::TypeDesc type, int valueBytes, char* out)
{
  const OIIO::ImageSpec& spec = in.spec();
  const OIIO::stride_t pixelBytes = static_cast<OIIO::stride_t>(valueBytes) * channels;
  const int width = extent[1] - extent[0] + 1, height = extent[3] - extent[2] + 1;
  const OIIO::stride_t outRow = pixelBytes * width, outSlice = outRow * height;
  // File row y (from the top of the data window) holds VTK row spec.height - 1 - y.
  const int fileRowBegin = spec.height - 1 - extent[3], fileRowEnd = spec.height - extent[2];
  if (spec.tile_width <= 0)
  {
    const bool wholeRows = extent[0] == 0 && extent[1] == spec.width - 1;
    std::vector<char> rows(wholeRows ? 0 : static_cast<std::size_t>(pixelBytes) * spec.width * height);
    for (int z = extent[4]; z <= extent[5]; ++z)
    {
      char* slice = out + outSlice * (z - extent[4]);
      // Whole rows go straight to the output, top file row to the top output row.
      char* target = wholeRows ? slice + outRow * (height - 1) : rows.data();
      const OIIO::stride_t rowStride = wholeRows ? -outRow : pixelBytes * spec.width;
      if (!in.read_scanlines(0, mipLevel, spec.y + fileRowBegin, spec.y + fileRowEnd, spec.z + z, 0,
            channels, type, target, pixelBytes, rowStride))
      {
        return false;
      }
      for (int r = 0; !wholeRows && r < height; ++r)
      {
        std::memcpy(slice + outRow * (height - 1 - r), rows.data() + rowStride * r + pixelBytes * extent[0],
          static_cast<std::size_t>(outRow));
      }
    }
    return true;
  }
  // Tiled: the tile-aligned box around the extent, then its part that was asked for.
  const int tw = spec.tile_width, th = spec.tile_height, td = std::max(1, spec.tile_depth);
  const int x0 = extent[0] / tw * tw, x1 = std::min(spec.width, (extent[1] / tw + 1) * tw);
  const int y0 = fileRowBegin / th * th, y1 = std::min(spec.height, ((fileRowEnd - 1) / th + 1) * th);
  const int z0 = extent[4] / td * td, z1 = std::min(spec.depth, (extent[5] / td + 1) * td);
  const OIIO::stride_t tileRow = pixelBytes * (x1 - x0), tileSlice = tileRow * (y1 - y0);
  std::vector<char> tiles(static_cast<std::size_t>(tileSlice) * (z1 - z0));
  if (!in.read_tiles(0, mipLevel, spec.x + x0, spec.x + x1, spec.y + y0, spec.y + y1, spec.z + z0,
        spec.z + z1, 0, channels, type, tiles.data(), pixelBytes, tileRow, tileSlice))
  {
    return false;
  }
  for (int z = extent[4]; z <= extent[5]; ++z)
  {
    for (int r = 0; r < height; ++r)
    {
      const int fileRow = fileRowBegin + r;
      std::memcpy(out + outSlice * (z - extent[4]) + outRow * (height - 1 - r),
        tiles.data() + tileSlice * (z - z0) + tileRow * (fileRow - y0) + pixelBytes * (extent[0] - x0),
        static_cast<std::size_t>(outRow));
    }
  }
  return true;
}

bool IsRegularFile(const char* path)
{
  struct stat info;
  return stat(path, &info) == 0 && S_ISREG(info.st_mode);
}
} // namespace

vtkTxkImageReader::vtkTxkImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkTxkImageReader::~vtkTxkImageReader()
{
  this->SetFileName(nullptr);
}

int vtkTxkImageReader::CanReadFile(const char* fileName)
{
  if (!fileName || !IsRegularFile(fileName))
  {
    return 0;
  }
  bool ok = false;
  try
  {
    ok = OpenImage(fileName) != nullptr;
  }
  catch (const std::exception&)
  {
    ok = false;
  }
  OIIO::geterror(); // a failed open leaves a message behind; CanReadFile must stay silent
  return ok ? 1 : 0;
}

int vtkTxkImageReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->HeaderValid = false;
  this->SetErrorCode(vtkErrorCode::NoError);
  this->ColorSpace.clear();
  this->FileFormat.clear();
  this->NumberOfFileChannels = 0;
  this->NumberOfMipLevels = 0;
  this->IsSRGB = 0;

  // An empty extent makes RequestData produce an empty image when the header cannot be read.
  int emptyExtent[6] = { 0, -1, 0, -1, 0, -1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), emptyExtent, 6);

  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 1;
  }
  if (!IsRegularFile(this->FileName))
  {
    vtkErrorMacro("Cannot read '" << this->FileName << "': no such file.");
    this->SetErrorCode(vtkErrorCode::FileNotFoundError);
    return 1;
  }
  std::unique_ptr<OIIO::ImageInput> in;
  bool levelFound = false;
  try
  {
    in = OpenImage(this->FileName);
    if (!in)
    {
      vtkErrorMacro("Cannot read '" << this->FileName << "' as an image: " << ShortMessage(OIIO::geterror()));
      this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
      return 1;
    }
    while (in->seek_subimage(0, this->NumberOfMipLevels))
    {
      ++this->NumberOfMipLevels;
    }
    in->geterror(); // seeking past the last level leaves a message behind
    levelFound = this->MipLevel < this->NumberOfMipLevels && in->seek_subimage(0, this->MipLevel);
  }
  catch (const std::exception& e) // OpenImageIO's allocations, sized by a corrupt header
  {
    vtkErrorMacro("Cannot read '" << this->FileName << "' as an image: " << e.what());
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  if (!levelFound)
  {
    vtkErrorMacro("'" << this->FileName << "' has " << this->NumberOfMipLevels << " mip level"
                      << (this->NumberOfMipLevels == 1 ? "" : "s") << "; level " << this->MipLevel
                      << " was asked for.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.depth <= 0 || spec.nchannels <= 0)
  {
    vtkErrorMacro("'" << this->FileName << "' holds an empty image (" << spec.width << " x " << spec.height
                      << " x " << spec.depth << " pixels, " << spec.nchannels << " channels).");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  this->Dimensions[0] = spec.width;
  this->Dimensions[1] = spec.height;
  this->Dimensions[2] = spec.depth;
  this->NumberOfFileChannels = spec.nchannels;
  this->NumberOfComponents = std::min(spec.nchannels, 4);
  this->ScalarType = VTKTypeFor(spec.format);
  this->ColorSpace = spec.get_string_attribute("oiio:ColorSpace");
  this->IsSRGB = IsSRGBSpace(this->ColorSpace, this->ScalarType) ? 1 : 0;
  this->FileFormat = in->format_name();
  this->HeaderValid = true;
  if (spec.nchannels > 4)
  {
    vtkWarningMacro("'" << this->FileName << "' has " << spec.nchannels
                        << " channels; only the first 4 are read.");
  }

  int extent[6] = { 0, spec.width - 1, 0, spec.height - 1, 0, spec.depth - 1 };
  double spacing[3] = { 1.0, 1.0, 1.0 };
  double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  // Any sub-extent can be read on its own (streaming, and pieces under ParaView).
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->ScalarType, this->NumberOfComponents);
  return 1;
}

int vtkTxkImageReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->ReadExtent[0] = this->ReadExtent[2] = this->ReadExtent[4] = 0;
  this->ReadExtent[1] = this->ReadExtent[3] = this->ReadExtent[5] = -1;
  if (!this->HeaderValid)
  {
    return 1; // RequestInformation reported the problem already
  }
  // Only the requested extent (the whole image unless a consumer streams or asks for a piece).
  int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0, this->Dimensions[2] - 1 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int requested[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
    for (int k = 0; k < 3; ++k)
    {
      extent[2 * k] = std::max(extent[2 * k], requested[2 * k]);
      extent[2 * k + 1] = std::min(extent[2 * k + 1], requested[2 * k + 1]);
    }
  }
  if (extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5])
  {
    return 1; // an empty request (e.g. a piece of a streamed image that has no pixels)
  }
  // The pixels' memory is asked for here, not by AllocateScalars: VTK aborts the process when an
  // allocation fails, and a corrupt header can claim any size.
  vtkSmartPointer<vtkDataArray> scalars =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(this->ScalarType));
  scalars->SetNumberOfComponents(this->NumberOfComponents);
  const vtkIdType tuples = static_cast<vtkIdType>(extent[1] - extent[0] + 1) *
    (extent[3] - extent[2] + 1) * (extent[5] - extent[4] + 1);
  const double bytes =
    static_cast<double>(tuples) * this->NumberOfComponents * scalars->GetDataTypeSize();
  void* memory = bytes < 0x1p62 ? std::malloc(static_cast<std::size_t>(bytes)) : nullptr;
  if (!memory)
  {
    const int width = extent[1] - extent[0] + 1, height = extent[3] - extent[2] + 1;
    vtkErrorMacro("The pixels of '" << this->FileName << "' (" << width << " x " << height << " x "
                                    << extent[5] - extent[4] + 1 << ", " << bytes / 1e9
                                    << " GB) cannot be allocated (the header may be corrupt; a "
                                    << "part of the image can be read as an update extent).");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  scalars->SetVoidArray(memory, tuples * this->NumberOfComponents, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  scalars->SetName("ImageScalars");
  output->SetExtent(extent);
  output->GetPointData()->SetScalars(scalars);

  bool ok = false;
  std::string why;
  try
  {
    auto in = OpenImage(this->FileName);
    ok = in != nullptr;
    why = ok ? std::string() : OIIO::geterror();
    if (ok)
    {
      // Rows bottom-up: the file's first row is the top of the picture, VTK's row 0 the bottom.
      ok = in->seek_subimage(0, this->MipLevel) &&
        ReadPixels(*in, this->MipLevel, extent, this->NumberOfComponents,
          FileTypeFor(this->ScalarType), scalars->GetDataTypeSize(),
          static_cast<char*>(scalars->GetVoidPointer(0)));
      if (!ok || in->has_error())
      {
        ok = false;
        why = in->geterror();
      }
    }
  }
  catch (const std::exception& e) // OpenImageIO's allocations, sized by a corrupt header
  {
    ok = false;
    why = e.what();
  }
  if (!ok)
  {
    vtkErrorMacro("Reading the pixels of '" << this->FileName << "' failed (the file may be truncated or "
                                            << "corrupt): " << ShortMessage(why));
    this->SetErrorCode(vtkErrorCode::PrematureEndOfFileError);
    output->Initialize();
    return 1;
  }

  vtkNew<vtkStringArray> colorSpace;
  colorSpace->SetName("ColorSpace");
  colorSpace->InsertNextValue(this->ColorSpace);
  vtkNew<vtkIntArray> isSRGB;
  isSRGB->SetName("IsSRGB");
  isSRGB->InsertNextValue(this->IsSRGB);
  output->GetFieldData()->AddArray(colorSpace);
  output->GetFieldData()->AddArray(isSRGB);
  std::copy(extent, extent + 6, this->ReadExtent);
  return 1;
}

void vtkTxkImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << '\n';
  os << indent << "FileFormat: " << this->FileFormat << '\n';
  os << indent << "ColorSpace: " << this->ColorSpace << '\n';
  os << indent << "IsSRGB: " << this->IsSRGB << '\n';
  os << indent << "NumberOfFileChannels: " << this->NumberOfFileChannels << '\n';
  os << indent << "MipLevel: " << this->MipLevel << '\n';
  os << indent << "NumberOfMipLevels: " << this->NumberOfMipLevels << '\n';
}
