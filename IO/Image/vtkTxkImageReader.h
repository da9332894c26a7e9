/**
 * @class   vtkTxkImageReader
 * @brief   reads a texture image (PNG, JPEG, TIFF, OpenEXR, Radiance HDR, ...) through OpenImageIO
 *
 * The output is a vtkImageData whose point scalars hold the pixels: 1 to 4
 * components (grey, grey+alpha, RGB, RGBA), stored as unsigned char (8-bit
 * files), unsigned short (16-bit files) or float (half, float and every other
 * type). Row 0 of the output is the bottom row of the picture, so that texture
 * coordinate v = 0 is the bottom edge as in VTK. Files with more than 4
 * channels give their first 4 and a warning.
 *
 * The colour space the file declares is recorded: GetColorSpace() returns
 * OpenImageIO's name for it ("sRGB", "Linear", ...), GetIsSRGB() tells whether
 * the values are sRGB-encoded (to be linearised before filtering), and the
 * output's field data carries both as the arrays "ColorSpace" and "IsSRGB".
 *
 * Mip-mapped files (tiled TIFF .tx files and OpenEXR written by OpenImageIO's
 * maketx or oiiotool -otex) hold several resolutions of the image: MipLevel
 * chooses the one read (default 0, the full resolution) and
 * GetNumberOfMipLevels() tells how many there are (1 for a plain image).
 *
 * A missing, unreadable, truncated or corrupt file, or a MipLevel the file does
 * not have, gives one error message, an error code (vtkErrorCode) and an empty
 * output.
 *
 * Only the requested update extent is read (streaming, or one piece of several
 * under ParaView), also of the slices of a volume file: tiled files (.tx, tiled
 * TIFF and OpenEXR) read just the tiles that cover it, scanline files just its
 * rows, although sequential formats (PNG, JPEG) still decode the rows above it.
 * GetReadExtent() tells what the last update read.
 */
#ifndef vtkTxkImageReader_h
#define vtkTxkImageReader_h

#include "vtkImageAlgorithm.h"
#include "vtkTxkIOImageModule.h"

#include <string>

class VTKTXKIOIMAGE_EXPORT vtkTxkImageReader : public vtkImageAlgorithm
{
public:
  static vtkTxkImageReader* New();
  vtkTypeMacro(vtkTxkImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The mip level read from a mip-mapped file (default 0: the full resolution).
  vtkSetClampMacro(MipLevel, int, 0, VTK_INT_MAX);
  vtkGetMacro(MipLevel, int);
  ///@}

  /// After an update: the number of mip levels in the file's first subimage (1 for a plain image).
  vtkGetMacro(NumberOfMipLevels, int);

  /// 1 when OpenImageIO can open this file as an image, else 0 (used by ParaView's reader factory).
  int CanReadFile(const char* fileName);

  /// After an update: the colour space declared by the file ("sRGB", "Linear", ...; empty if unknown).
  const char* GetColorSpace() const { return this->ColorSpace.c_str(); }

  /// After an update: 1 when the pixel values are sRGB-encoded, 0 when linear.
  vtkGetMacro(IsSRGB, int);

  /// After an update: the number of channels in the file (the output keeps at most 4).
  vtkGetMacro(NumberOfFileChannels, int);

  /// After an update: the file's own format name as OpenImageIO calls it ("png", "openexr", ...).
  const char* GetFileFormat() const { return this->FileFormat.c_str(); }

  /// After an update: the extent the last RequestData read (empty when it read nothing).
  vtkGetVector6Macro(ReadExtent, int);

protected:
  vtkTxkImageReader();
  ~vtkTxkImageReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int MipLevel = 0;

private:
  vtkTxkImageReader(const vtkTxkImageReader&) = delete;
  void operator=(const vtkTxkImageReader&) = delete;

  // What RequestInformation learnt from the file header; Valid is false when it could not be read.
  bool HeaderValid = false;
  int Dimensions[3] = { 0, 0, 0 };
  int ScalarType = 0;
  int NumberOfComponents = 0;
  int NumberOfFileChannels = 0;
  int NumberOfMipLevels = 0;
  int IsSRGB = 0;
  int ReadExtent[6] = { 0, -1, 0, -1, 0, -1 };
  std::string ColorSpace;
  std::string FileFormat;
};

#endif
