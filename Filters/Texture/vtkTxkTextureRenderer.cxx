#include "vtkTxkTextureRenderer.h"

#include "vtkTxkArrayChecks.h"

#include "vtkTxkApplyTexture.h"
#include "vtkTxkTextureImageConversion.h"
#include "vtkTxkTextureSampling.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "txk/TextureApplication.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkTxkTextureRenderer);

struct vtkTxkTextureRenderer::Cache
{
  vtkTxk::TexturePyramidCache Pyramids;
};

namespace
{

// A pinhole camera: the ray through continuous pixel position (x, y) (pixel centres at i + 0.5,
// row 0 at the bottom) is Origin + t·Direction(x, y), Direction affine in x and y.
struct PinholeCamera
{
  glm::dvec3 Origin, Forward, Right, Up;
  double PixelStepX = 0, PixelStepY = 0; // view-plane units per pixel (view plane at distance 1)
  int Width = 0, Height = 0;

  glm::dvec3 Direction(double x, double y) const
  {
    return this->Forward + (x - 0.5 * this->Width) * this->PixelStepX * this->Right +
      (y - 0.5 * this->Height) * this->PixelStepY * this->Up;
  }
  glm::dvec3 DirectionPerPixelX() const { return this->PixelStepX * this->Right; }
  glm::dvec3 DirectionPerPixelY() const { return this->PixelStepY * this->Up; }
};

// v brought by a power of two to a largest component in [1, 2) (exact; a zero v stays zero), as
// the kernel's PowerOfTwo.h does: the squares of its length neither overflow nor vanish.
glm::dvec3 UnitScaled(const glm::dvec3& v)
{
  const double largest = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  const int exponent = largest > 0.0 ? -std::ilogb(largest) : 0;
  return { std::ldexp(v.x, exponent), std::ldexp(v.y, exponent), std::ldexp(v.z, exponent) };
}

// A 4-component array of `tuples` pixels, or nullptr when its memory cannot be allocated. The
// memory is allocated here rather than by SetNumberOfTuples, which reports a failure itself and
// then throws std::bad_alloc.
template <typename ArrayT>
vtkSmartPointer<ArrayT> NewPixels(vtkIdType tuples)
{
  using Value = typename ArrayT::ValueType;
  if (static_cast<std::size_t>(tuples) > std::numeric_limits<std::size_t>::max() / (4 * sizeof(Value)))
  {
    return nullptr; // more bytes than size_t counts
  }
  auto* memory = static_cast<Value*>(std::malloc(static_cast<std::size_t>(tuples) * 4 * sizeof(Value)));
  if (!memory)
  {
    return nullptr;
  }
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetNumberOfComponents(4);
  array->SetArray(memory, 4 * tuples, 0, ArrayT::VTK_DATA_ARRAY_FREE);
  return array;
}

// One triangle in screen space with what perspective-correct interpolation needs: the barycentric
// coordinates are affine in the pixel position, lambda_k = A[k] x + B[k] y + C[k].
struct ScreenTriangle
{
  vtkIdType Points[3];
  double A[3], B[3], C[3];
  double InverseDepth[3]; // 1 / view depth of each vertex
  int RowBegin, RowEnd;   // pixel rows whose centres the triangle may cover
  int ColumnBegin, ColumnEnd;
  glm::dvec3 FaceNormal;
};

// The triangles of the polygons and strips of a mesh, as point-id triples.
std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh)
{
  std::vector<std::array<vtkIdType, 3>> triangles;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  auto polys = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(n, ids);
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      triangles.push_back({ ids[0], ids[k], ids[k + 1] });
    }
  }
  auto strips = vtk::TakeSmartPointer(mesh->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    strips->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      triangles.push_back({ ids[k], ids[k + 1], ids[k + 2] });
    }
  }
  return triangles;
}

// Projects a triangle; false when it reaches behind the camera, is degenerate, or is off screen.
bool SetUpTriangle(const PinholeCamera& camera, const glm::dvec3 p[3], ScreenTriangle& tri)
{
  double sx[3], sy[3];
  for (int k = 0; k < 3; ++k)
  {
    const glm::dvec3 d = p[k] - camera.Origin;
    const double depth = glm::dot(d, camera.Forward);
    if (!(depth > 1e-9))
    {
      return false;
    }
    sx[k] = 0.5 * camera.Width + glm::dot(d, camera.Right) / (depth * camera.PixelStepX);
    sy[k] = 0.5 * camera.Height + glm::dot(d, camera.Up) / (depth * camera.PixelStepY);
    tri.InverseDepth[k] = 1.0 / depth;
  }
  const double area2 = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sy[1] - sy[0]) * (sx[2] - sx[0]);
  if (!(std::abs(area2) > 1e-12) || !std::isfinite(area2))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    // lambda_k = edge function of the edge (i, j) at the pixel, over its value at vertex k.
    tri.A[k] = -(sy[j] - sy[i]) / area2;
    tri.B[k] = (sx[j] - sx[i]) / area2;
    tri.C[k] = ((sy[j] - sy[i]) * sx[i] - (sx[j] - sx[i]) * sy[i]) / area2;
  }
  const double xmin = std::min({ sx[0], sx[1], sx[2] }), xmax = std::max({ sx[0], sx[1], sx[2] });
  const double ymin = std::min({ sy[0], sy[1], sy[2] }), ymax = std::max({ sy[0], sy[1], sy[2] });
  // Pixel i is covered when its centre i + 0.5 lies in [min, max].
  tri.ColumnBegin = static_cast<int>(std::max(0.0, std::ceil(xmin - 0.5)));
  tri.ColumnEnd = static_cast<int>(std::min<double>(camera.Width, std::floor(xmax - 0.5) + 1.0));
  tri.RowBegin = static_cast<int>(std::max(0.0, std::ceil(ymin - 0.5)));
  tri.RowEnd = static_cast<int>(std::min<double>(camera.Height, std::floor(ymax - 0.5) + 1.0));
  if (tri.ColumnBegin >= tri.ColumnEnd || tri.RowBegin >= tri.RowEnd)
  {
    return false;
  }
  // Only the direction counts: edges scaled to about 1 keep the cross product of a triangle 1e160
  // across from overflowing (and of one 1e-160 across from vanishing).
  const glm::dvec3 n = glm::cross(UnitScaled(p[1] - p[0]), UnitScaled(p[2] - p[0]));
  tri.FaceNormal = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 0, 1);
  return true;
}

// A value given at the 3 vertices, interpolated perspective-correctly at pixel (x, y), and its
// exact derivatives in x and y: f = N / Q with N = sum lambda_k w_k f_k, Q = sum lambda_k w_k.
struct Interpolation
{
  double Lambda[3];
  double Q, Qx, Qy;
};

Interpolation Interpolate(const ScreenTriangle& tri, double x, double y)
{
  Interpolation in{};
  for (int k = 0; k < 3; ++k)
  {
    in.Lambda[k] = tri.A[k] * x + tri.B[k] * y + tri.C[k];
    in.Q += in.Lambda[k] * tri.InverseDepth[k];
    in.Qx += tri.A[k] * tri.InverseDepth[k];
    in.Qy += tri.B[k] * tri.InverseDepth[k];
  }
  return in;
}

void InterpolateWithDerivatives(const ScreenTriangle& tri, const Interpolation& in,
  const double f[3], double& value, double& dx, double& dy)
{
  double n = 0, nx = 0, ny = 0;
  for (int k = 0; k < 3; ++k)
  {
    n += in.Lambda[k] * tri.InverseDepth[k] * f[k];
    nx += tri.A[k] * tri.InverseDepth[k] * f[k];
    ny += tri.B[k] * tri.InverseDepth[k] * f[k];
  }
  value = n / in.Q;
  // (nx Q - n Qx) / Q², without Q², which vanishes when Q = 1 / depth is 1e-160.
  dx = (nx - value * in.Qx) / in.Q;
  dy = (ny - value * in.Qy) / in.Q;
}

} // namespace

vtkTxkTextureRenderer::vtkTxkTextureRenderer()
  : TextureCache(new Cache)
{
  this->SetNumberOfInputPorts(2);
}

vtkTxkTextureRenderer::~vtkTxkTextureRenderer()
{
  delete this->TextureCache;
  this->SetPyramidFileName(nullptr);
  this->SetTCoordsArrayName(nullptr);
}

int vtkTxkTextureRenderer::GetNumberOfPyramidBuilds() const
{
  return this->TextureCache->Pyramids.GetNumberOfBuilds();
}

int vtkTxkTextureRenderer::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // so that a missing texture is our one clear error
  }
  return 1;
}

int vtkTxkTextureRenderer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, std::max(1, this->OutputSize[0]) - 1, 0,
    std::max(1, this->OutputSize[1]) - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, this->OutputEncoding == 1 ? VTK_UNSIGNED_CHAR : VTK_FLOAT, 4);
  return 1;
}

int vtkTxkTextureRenderer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole texture and the whole mesh are needed for any part of the picture.
  vtkInformation* textureInfo = inputVector[1]->GetInformationObject(0);
  if (textureInfo && textureInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    textureInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      textureInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  vtkInformation* meshInfo = inputVector[0]->GetInformationObject(0);
  if (meshInfo)
  {
    meshInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    meshInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  return 1;
}

int vtkTxkTextureRenderer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  if (!output)
  {
    vtkErrorMacro("The output must be a vtkImageData.");
    return 0;
  }
  output->Initialize(); // every early return below leaves an empty output

  // RequestInformation announces at least 1 x 1, so that this refusal is reached.
  const int width = this->OutputSize[0], height = this->OutputSize[1];
  if (width < 1 || height < 1)
  {
    vtkErrorMacro("OutputSize is " << width << " x " << height << "; both must be at least 1.");
    return 1;
  }
  // 4 values per pixel, each indexed by a vtkIdType.
  if (static_cast<vtkIdType>(height) > std::numeric_limits<vtkIdType>::max() / 4 / width)
  {
    vtkErrorMacro("OutputSize " << width << " x " << height
                                << " has more pixel values than a vtkIdType counts.");
    return 1;
  }
  const vtkIdType numPixels = static_cast<vtkIdType>(width) * height;
  // The vtkSet*Macros let NaN through (the clamps too) and infinity where they do not clamp; a
  // non-finite camera, angle or colour gives a picture of NaN or of background alone.
  const struct
  {
    const char* Name;
    const double* Values;
    int Count;
  } parameters[] = { { "CameraPosition", this->CameraPosition, 3 },
    { "CameraFocalPoint", this->CameraFocalPoint, 3 }, { "CameraViewUp", this->CameraViewUp, 3 },
    { "ViewAngle", &this->ViewAngle, 1 }, { "Ambient", &this->Ambient, 1 },
    { "Background", this->Background, 4 }, { "BorderColor", this->BorderColor, 4 },
    { "LodBias", &this->LodBias, 1 }, { "SurfaceColor", this->SurfaceColor, 4 },
    { "BlendColor", this->BlendColor, 3 } };
  for (const auto& parameter : parameters)
  {
    if (!std::all_of(parameter.Values, parameter.Values + parameter.Count,
          [](double v) { return std::isfinite(v); }))
    {
      std::ostringstream values;
      for (int k = 0; k < parameter.Count; ++k)
      {
        values << (k ? ", " : "") << parameter.Values[k];
      }
      vtkErrorMacro(<< parameter.Name << " (" << values.str() << ") must be finite.");
      return 1;
    }
  }

  if (!image && !(this->PyramidFileName && *this->PyramidFileName))
  {
    vtkErrorMacro("No texture: connect a vtkImageData to input port 1 (SetTextureConnection) or "
                  "set PyramidFileName.");
    return 1;
  }
  const bool plane = this->GeometryMode == INFINITE_PLANE;
  vtkDataArray* tcoords = nullptr;
  if (!plane)
  {
    if (!mesh || mesh->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro("MESH mode needs a vtkPolyData with points on input port 0.");
      return 1;
    }
    tcoords = this->TCoordsArrayName && *this->TCoordsArrayName
      ? mesh->GetPointData()->GetArray(this->TCoordsArrayName)
      : mesh->GetPointData()->GetTCoords();
    if (!tcoords || tcoords->GetNumberOfComponents() < 2 || tcoords->GetNumberOfComponents() > 3)
    {
      vtkErrorMacro("The mesh has no usable texture coordinates (a point array of 2 or 3 "
                    "components, the active TCoords or TCoordsArrayName).");
      return 1;
    }
    // The rasterizer reads each cell's points and their arrays by index.
    const std::string meshError = vtkTxk::DescribeIndexMismatch(mesh);
    if (!meshError.empty())
    {
      vtkErrorMacro("Bad mesh: " << meshError << ".");
      return 1;
    }
  }
  else if (!(this->PlaneTileSize > 0.0) || !std::isfinite(this->PlaneTileSize))
  {
    vtkErrorMacro("PlaneTileSize is " << this->PlaneTileSize << "; it must be positive.");
    return 1;
  }

  const auto space = static_cast<vtkTxk::TextureColorSpace>(this->TextureColorSpace);
  std::string textureError;
  const auto pyramid =
    this->TextureCache->Pyramids.Get(image, this->PyramidFileName, space, &textureError);
  if (!pyramid)
  {
    vtkErrorMacro("Bad texture: " << textureError << ".");
    return 1;
  }

  PinholeCamera camera;
  camera.Width = width;
  camera.Height = height;
  camera.Origin = glm::dvec3(this->CameraPosition[0], this->CameraPosition[1], this->CameraPosition[2]);
  const glm::dvec3 focal(this->CameraFocalPoint[0], this->CameraFocalPoint[1], this->CameraFocalPoint[2]);
  const glm::dvec3 difference = focal - camera.Origin;
  if (!(std::isfinite(difference.x) && std::isfinite(difference.y) && std::isfinite(difference.z)))
  {
    vtkErrorMacro("CameraPosition and CameraFocalPoint are too far apart: their difference "
                  "overflows the doubles.");
    return 1;
  }
  // Only directions count: scaled to about 1, the squared lengths of a camera 1e160 away no longer
  // overflow, which refused it as degenerate.
  const glm::dvec3 forward = UnitScaled(difference);
  const glm::dvec3 up = UnitScaled(glm::dvec3(this->CameraViewUp[0], this->CameraViewUp[1], this->CameraViewUp[2]));
  const glm::dvec3 right = glm::cross(forward, up);
  if (!(glm::length(forward) > 0.0) || !(glm::length(right) > 1e-12 * glm::length(forward) * glm::length(up)))
  {
    vtkErrorMacro("Degenerate camera: the focal point equals the position or the view-up is "
                  "zero or parallel to the view direction.");
    return 1;
  }
  camera.Forward = glm::normalize(forward);
  camera.Right = glm::normalize(right);
  camera.Up = glm::cross(camera.Right, camera.Forward);
  const double halfHeight = std::tan(vtkMath::RadiansFromDegrees(0.5 * this->ViewAngle));
  camera.PixelStepY = 2.0 * halfHeight / camera.Height;
  camera.PixelStepX = camera.PixelStepY; // square pixels

  const bool bytes = this->OutputEncoding == 1;
  vtkSmartPointer<vtkDataArray> pixels;
  vtkUnsignedCharArray* bytePixels = nullptr;
  vtkFloatArray* floatPixels = nullptr;
  if (bytes)
  {
    auto array = NewPixels<vtkUnsignedCharArray>(numPixels);
    bytePixels = array;
    pixels = array;
  }
  else
  {
    auto array = NewPixels<vtkFloatArray>(numPixels);
    floatPixels = array;
    pixels = array;
  }
  const auto tooLarge = [&]() {
    vtkErrorMacro("OutputSize " << width << " x " << height
                                << " is too large: its buffers cannot be allocated.");
  };
  if (!pixels)
  {
    tooLarge();
    return 1;
  }
  pixels->SetName("Picture");

  // MESH: rasterise into a buffer of the nearest triangle per pixel, in parallel over rows (each row
  // visits the triangles in the same order, so the picture does not depend on the threads).
  std::vector<ScreenTriangle> triangles;
  std::vector<int> nearest;
  vtkDataArray* normals = nullptr;
  if (!plane)
  {
    normals = this->Shading == LAMBERT ? mesh->GetPointData()->GetNormals() : nullptr;
    // Allocation failures must not leave the filter, here nor in the rows' threads below, where
    // no caller could catch them.
    try
    {
      for (const auto& ids : Triangles(mesh))
      {
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k)
        {
          double x[3];
          mesh->GetPoint(ids[k], x);
          p[k] = glm::dvec3(x[0], x[1], x[2]);
        }
        ScreenTriangle tri;
        if (SetUpTriangle(camera, p, tri))
        {
          std::copy(ids.begin(), ids.end(), tri.Points);
          triangles.push_back(tri);
        }
      }
    }
    catch (const std::bad_alloc&)
    {
      vtkErrorMacro("The mesh has too many triangles: their screen-space setup cannot be allocated.");
      return 1;
    }
    try
    {
      nearest.assign(static_cast<std::size_t>(numPixels), -1);
    }
    catch (const std::exception&) // bad_alloc, or length_error beyond max_size()
    {
      tooLarge();
      return 1;
    }
    std::atomic<bool> depthFailed(false);
    vtkSMPTools::For(0, height, [&](vtkIdType rowBegin, vtkIdType rowEnd) {
      std::vector<double> depth;
      try
      {
        depth.resize(static_cast<std::size_t>(width));
      }
      catch (const std::bad_alloc&)
      {
        depthFailed = true;
        return;
      }
      for (vtkIdType row = rowBegin; row < rowEnd; ++row)
      {
        std::fill(depth.begin(), depth.end(), 0.0); // inverse depth: larger is nearer
        int* rowNearest = nearest.data() + row * width;
        const double y = row + 0.5;
        for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
        {
          const ScreenTriangle& tri = triangles[t];
          if (row < tri.RowBegin || row >= tri.RowEnd)
          {
            continue;
          }
          for (int column = tri.ColumnBegin; column < tri.ColumnEnd; ++column)
          {
            const Interpolation in = Interpolate(tri, column + 0.5, y);
            // A little tolerance so shared edges leave no cracks; the z-buffer settles overlaps.
            if (in.Lambda[0] < -1e-9 || in.Lambda[1] < -1e-9 || in.Lambda[2] < -1e-9)
            {
              continue;
            }
            if (in.Q > depth[column])
            {
              depth[column] = in.Q;
              rowNearest[column] = t;
            }
          }
        }
      }
    });
    if (depthFailed)
    {
      tooLarge();
      return 1;
    }
  }

  const txk::SampleOptions options = vtkTxk::MakeSampleOptions(this->FilterMethod, this->WrapU,
    this->WrapV, this->BorderColor, this->LodRule, this->LodBias, this->MaxAnisotropy,
    this->ProbeWeights);
  const int channels = pyramid->Level(0).Channels();
  const bool srgb = bytes && space != vtkTxk::TextureColorSpace::Data;

  const float background[4] = { static_cast<float>(this->Background[0]),
    static_cast<float>(this->Background[1]), static_cast<float>(this->Background[2]),
    static_cast<float>(this->Background[3]) };
  const double tile = this->PlaneTileSize;
  const int shading = this->Shading;
  const double ambient = this->Ambient;
  const bool apply = this->ApplicationMode != vtkTxkApplyTexture::APPLY_NONE;
  const auto mode =
    static_cast<txk::ApplicationMode>(std::max(0, this->ApplicationMode - vtkTxkApplyTexture::DECAL));
  const float surfaceColor[4] = { static_cast<float>(this->SurfaceColor[0]),
    static_cast<float>(this->SurfaceColor[1]), static_cast<float>(this->SurfaceColor[2]),
    static_cast<float>(this->SurfaceColor[3]) };
  const float blendColor[3] = { static_cast<float>(this->BlendColor[0]),
    static_cast<float>(this->BlendColor[1]), static_cast<float>(this->BlendColor[2]) };

  vtkSMPTools::For(0, numPixels, [&](vtkIdType begin, vtkIdType end) {
    float texel[4], rgba[4];
    for (vtkIdType pixel = begin; pixel < end; ++pixel)
    {
      const double x = static_cast<double>(pixel % width) + 0.5;
      const double y = static_cast<double>(pixel / width) + 0.5;
      const glm::dvec3 ray = camera.Direction(x, y);
      bool hit = false;
      glm::dvec2 uv(0.0);
      txk::Footprint footprint;
      glm::dvec3 normal(0.0, 1.0, 0.0);
      if (plane)
      {
        // P = O + t D with t = -O.y / D.y; differentiating, dP = t (dD - (dD.y / D.y) D).
        const double t = -camera.Origin.y / ray.y;
        if (ray.y != 0.0 && t > 0.0 && std::isfinite(t))
        {
          hit = true;
          const glm::dvec3 p = camera.Origin + t * ray;
          const glm::dvec3 dx = camera.DirectionPerPixelX(), dy = camera.DirectionPerPixelY();
          const glm::dvec3 dPdx = t * (dx - (dx.y / ray.y) * ray);
          const glm::dvec3 dPdy = t * (dy - (dy.y / ray.y) * ray);
          uv = glm::dvec2(p.x, p.z) / tile;
          footprint.dUVdx = glm::dvec2(dPdx.x, dPdx.z) / tile;
          footprint.dUVdy = glm::dvec2(dPdy.x, dPdy.z) / tile;
        }
      }
      else if (nearest[pixel] >= 0)
      {
        hit = true;
        const ScreenTriangle& tri = triangles[nearest[pixel]];
        const Interpolation in = Interpolate(tri, x, y);
        for (int c = 0; c < 2; ++c)
        {
          const double f[3] = { tcoords->GetComponent(tri.Points[0], c),
            tcoords->GetComponent(tri.Points[1], c), tcoords->GetComponent(tri.Points[2], c) };
          double value, dx, dy;
          InterpolateWithDerivatives(tri, in, f, value, dx, dy);
          uv[c] = value;
          footprint.dUVdx[c] = dx;
          footprint.dUVdy[c] = dy;
        }
        normal = tri.FaceNormal;
        if (normals)
        {
          for (int c = 0; c < 3; ++c)
          {
            const double f[3] = { normals->GetComponent(tri.Points[0], c),
              normals->GetComponent(tri.Points[1], c), normals->GetComponent(tri.Points[2], c) };
            double value, dx, dy;
            InterpolateWithDerivatives(tri, in, f, value, dx, dy);
            normal[c] = value;
          }
          normal = glm::length(normal) > 0 ? glm::normalize(normal) : tri.FaceNormal;
        }
      }
      if (hit)
      {
        txk::Sample(*pyramid, options, uv, footprint, texel);
        float shade = 1.0f;
        if (shading != NO_SHADING)
        {
          const double lambert = std::abs(glm::dot(normal, glm::normalize(ray)));
          shade = static_cast<float>(ambient + (1.0 - ambient) * lambert);
        }
        if (apply)
        {
          // The lit surface is the fragment colour the texture environment starts from.
          const float surface[4] = { shade * surfaceColor[0], shade * surfaceColor[1],
            shade * surfaceColor[2], surfaceColor[3] };
          txk::ApplyTexture(mode, surface, texel, channels, blendColor, rgba);
        }
        else
        {
          // The filtered texel itself, as an RGBA colour.
          const bool grey = channels <= 2;
          for (int c = 0; c < 3; ++c)
          {
            rgba[c] = texel[grey ? 0 : c];
          }
          rgba[3] = channels == 2 || channels == 4 ? texel[channels - 1] : 1.0f;
        }
      }
      else
      {
        std::copy(background, background + 4, rgba);
      }
      for (int c = 0; c < 4; ++c)
      {
        if (bytePixels)
        {
          bytePixels->SetTypedComponent(pixel, c, vtkTxk::EncodeByte(rgba[c], srgb && c < 3));
        }
        else
        {
          floatPixels->SetTypedComponent(pixel, c, rgba[c]);
        }
      }
    }
  });

  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetOrigin(0, 0, 0);
  output->SetSpacing(1, 1, 1);
  output->GetPointData()->SetScalars(pixels);
  vtkTxk::ReportPyramid(
    output->GetFieldData(), *pyramid, this->TextureCache->Pyramids.GetFileName());
  return 1;
}

void vtkTxkTextureRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GeometryMode: " << (this->GeometryMode == INFINITE_PLANE ? "infinite plane" : "mesh")
     << '\n';
  os << indent << "OutputSize: " << this->OutputSize[0] << ' ' << this->OutputSize[1] << '\n';
  os << indent << "CameraPosition: " << this->CameraPosition[0] << ' ' << this->CameraPosition[1] << ' '
     << this->CameraPosition[2] << '\n';
  os << indent << "CameraFocalPoint: " << this->CameraFocalPoint[0] << ' ' << this->CameraFocalPoint[1]
     << ' ' << this->CameraFocalPoint[2] << '\n';
  os << indent << "CameraViewUp: " << this->CameraViewUp[0] << ' ' << this->CameraViewUp[1] << ' '
     << this->CameraViewUp[2] << '\n';
  os << indent << "ViewAngle: " << this->ViewAngle << '\n';
  os << indent << "PlaneTileSize: " << this->PlaneTileSize << '\n';
  os << indent << "Shading: " << this->Shading << '\n';
  os << indent << "Ambient: " << this->Ambient << '\n';
  os << indent << "Background: " << this->Background[0] << ' ' << this->Background[1] << ' '
     << this->Background[2] << ' ' << this->Background[3] << '\n';
  os << indent << "FilterMethod: " << vtkTxk::FilterMethodName(this->FilterMethod) << '\n';
  os << indent << "WrapU: " << vtkTxk::WrapModeName(this->WrapU) << '\n';
  os << indent << "WrapV: " << vtkTxk::WrapModeName(this->WrapV) << '\n';
  os << indent << "LodBias: " << this->LodBias << '\n';
  os << indent << "MaxAnisotropy: " << this->MaxAnisotropy << '\n';
  os << indent << "LodRule: " << this->LodRule << '\n';
  os << indent << "ProbeWeights: " << (this->ProbeWeights == 1 ? "Gaussian" : "Box") << '\n';
  os << indent << "TextureColorSpace: " << this->TextureColorSpace << '\n';
  os << indent << "ApplicationMode: " << this->ApplicationMode << '\n';
  os << indent << "SurfaceColor: " << this->SurfaceColor[0] << ' ' << this->SurfaceColor[1] << ' '
     << this->SurfaceColor[2] << ' ' << this->SurfaceColor[3] << '\n';
  os << indent << "BlendColor: " << this->BlendColor[0] << ' ' << this->BlendColor[1] << ' '
     << this->BlendColor[2] << '\n';
  os << indent << "PyramidFileName: " << (this->PyramidFileName ? this->PyramidFileName : "") << '\n';
  os << indent << "TCoordsArrayName: " << (this->TCoordsArrayName ? this->TCoordsArrayName : "") << '\n';
  os << indent << "OutputEncoding: " << (this->OutputEncoding == 1 ? "sRGB 8-bit" : "linear float")
     << '\n';
}
