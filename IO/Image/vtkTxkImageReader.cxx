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
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <memory>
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

// Opens the file keeping the stored pixel values: OpenImageIO would otherwise premultiply the colour
// of files with unassociated alpha (PNG, TIFF) by their alpha.
std::unique_ptr<OIIO::ImageInput> OpenImage(const char* path)
{
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return OIIO::ImageInput::open(path, &config);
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
  auto in = OpenImage(fileName);
  const bool ok = in != nullptr;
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
  auto in = OpenImage(this->FileName);
  if (!in)
  {
    vtkErrorMacro("Cannot read '" << this->FileName
                                  << "' as an image: " << OIIO::geterror());
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return 1;
  }
  while (in->seek_subimage(0, this->NumberOfMipLevels))
  {
    ++this->NumberOfMipLevels;
  }
  in->geterror(); // seeking past the last level leaves a message behind
  if (this->MipLevel >= this->NumberOfMipLevels || !in->seek_subimage(0, this->MipLevel))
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
  if (!this->HeaderValid)
  {
    return 1; // RequestInformation reported the problem already
  }
  // The whole image is read: texture files are small next to the pyramids built from them.
  output->SetExtent(0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0, this->Dimensions[2] - 1);
  output->AllocateScalars(this->ScalarType, this->NumberOfComponents);
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  scalars->SetName("ImageScalars");

  auto in = OpenImage(this->FileName);
  bool ok = in != nullptr;
  std::string why = ok ? std::string() : OIIO::geterror();
  if (ok)
  {
    // Write the rows bottom-up: the file's first row is the top of the picture, VTK's row 0 the bottom.
    const OIIO::stride_t pixelBytes =
      static_cast<OIIO::stride_t>(scalars->GetDataTypeSize()) * this->NumberOfComponents;
    const OIIO::stride_t rowBytes = pixelBytes * this->Dimensions[0];
    const OIIO::stride_t sliceBytes = rowBytes * this->Dimensions[1];
    char* lastRow = static_cast<char*>(scalars->GetVoidPointer(0)) + rowBytes * (this->Dimensions[1] - 1);
    ok = in->read_image(0, this->MipLevel, 0, this->NumberOfComponents, FileTypeFor(this->ScalarType), lastRow,
      pixelBytes, -rowBytes, sliceBytes);
    if (!ok || in->has_error())
    {
      ok = false;
      why = in->geterror();
    }
  }
  if (!ok)
  {
    vtkErrorMacro("Reading the pixels of '" << this->FileName << "' failed (the file may be truncated or "
                                            << "corrupt): " << why);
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
