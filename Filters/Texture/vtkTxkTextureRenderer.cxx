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

#include <array>
#include <cmath>
#include <limits>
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
  const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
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
  dx = (nx * in.Q - n * in.Qx) / (in.Q * in.Q);
  dy = (ny * in.Q - n * in.Qy) / (in.Q * in.Q);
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
  camera.Width = std::max(1, this->OutputSize[0]);
  camera.Height = std::max(1, this->OutputSize[1]);
  camera.Origin = glm::dvec3(this->CameraPosition[0], this->CameraPosition[1], this->CameraPosition[2]);
  const glm::dvec3 focal(this->CameraFocalPoint[0], this->CameraFocalPoint[1], this->CameraFocalPoint[2]);
  const glm::dvec3 up(this->CameraViewUp[0], this->CameraViewUp[1], this->CameraViewUp[2]);
  const glm::dvec3 forward = focal - camera.Origin;
  const glm::dvec3 right = glm::cross(forward, up);
  if (!(glm::length(forward) > 0.0) || !(glm::length(right) > 1e-12 * glm::length(forward) * glm::length(up)))
  {
    vtkErrorMacro("Degenerate camera: the focal point equals the position or the view-up is "
                  "parallel to the view direction.");
    return 1;
  }
  camera.Forward = glm::normalize(forward);
  camera.Right = glm::normalize(right);
  camera.Up = glm::cross(camera.Right, camera.Forward);
  const double halfHeight = std::tan(vtkMath::RadiansFromDegrees(0.5 * this->ViewAngle));
  camera.PixelStepY = 2.0 * halfHeight / camera.Height;
  camera.PixelStepX = camera.PixelStepY; // square pixels

  const int width = camera.Width, height = camera.Height;
  const vtkIdType numPixels = static_cast<vtkIdType>(width) * height;

  // MESH: rasterise into a buffer of the nearest triangle per pixel, in parallel over rows (each row
  // visits the triangles in the same order, so the picture does not depend on the threads).
  std::vector<ScreenTriangle> triangles;
  std::vector<int> nearest;
  vtkDataArray* normals = nullptr;
  if (!plane)
  {
    normals = this->Shading == LAMBERT ? mesh->GetPointData()->GetNormals() : nullptr;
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
    nearest.assign(static_cast<std::size_t>(numPixels), -1);
    vtkSMPTools::For(0, height, [&](vtkIdType rowBegin, vtkIdType rowEnd) {
      std::vector<double> depth(static_cast<std::size_t>(width));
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
  }

  const txk::SampleOptions options = vtkTxk::MakeSampleOptions(this->FilterMethod, this->WrapU,
    this->WrapV, this->BorderColor, this->LodRule, this->LodBias, this->MaxAnisotropy,
    this->ProbeWeights);
  const int channels = pyramid->Level(0).Channels();
  const bool bytes = this->OutputEncoding == 1;
  const bool srgb = bytes && space != vtkTxk::TextureColorSpace::Data;
  vtkSmartPointer<vtkDataArray> pixels;
  vtkUnsignedCharArray* bytePixels = nullptr;
  vtkFloatArray* floatPixels = nullptr;
  if (bytes)
  {
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    bytePixels = array;
    pixels = array;
  }
  else
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    floatPixels = array;
    pixels = array;
  }
  pixels->SetNumberOfComponents(4);
  pixels->SetNumberOfTuples(numPixels);
  pixels->SetName("Picture");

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
