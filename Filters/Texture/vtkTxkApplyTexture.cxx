#include "vtkTxkApplyTexture.h"
#include "vtkTxkPieceRequests.h"

#include "vtkTxkArrayChecks.h"
#include "vtkTxkOutputArrays.h"
#include "vtkTxkRankReduction.h"
#include "vtkTxkTextureImageConversion.h"
#include "vtkTxkTextureSampling.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "txk/Footprint.h"
#include "txk/TextureApplication.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTxkApplyTexture);

struct vtkTxkApplyTexture::Cache
{
  vtkTxk::TexturePyramidCache Pyramids;
};

namespace
{

// The points of every cell, read once so that the threads never touch the dataset's cell storage.
struct CellPoints
{
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Ids;

  explicit CellPoints(vtkDataSet* input)
  {
    vtkNew<vtkIdList> ids;
    const vtkIdType numCells = input->GetNumberOfCells();
    this->Offsets.reserve(static_cast<std::size_t>(numCells) + 1);
    for (vtkIdType cell = 0; cell < numCells; ++cell)
    {
      input->GetCellPoints(cell, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        this->Ids.push_back(ids->GetId(k));
      }
      this->Offsets.push_back(static_cast<vtkIdType>(this->Ids.size()));
    }
  }
  vtkIdType NumberOfCells() const { return static_cast<vtkIdType>(this->Offsets.size()) - 1; }
};

glm::dvec2 ReadUV(vtkDataArray* tcoords, vtkIdType id)
{
  return { tcoords->GetComponent(id, 0), tcoords->GetComponent(id, 1) };
}

bool IsFinite(const glm::dvec2& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y);
}

// Footprints from two given derivative arrays.
void FootprintsFromArrays(vtkDataArray* dx, vtkDataArray* dy, std::vector<txk::Footprint>& out)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(out.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      out[id].dUVdx = { dx->GetComponent(id, 0), dx->GetComponent(id, 1) };
      out[id].dUVdy = { dy->GetComponent(id, 0), dy->GetComponent(id, 1) };
    }
  });
}

// A unit vector perpendicular to n (|n| = 1), chosen away from n's largest axis.
glm::dvec3 AnyPerpendicular(const glm::dvec3& n)
{
  const glm::dvec3 axis = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0)
    : std::abs(n.y) < 0.6                     ? glm::dvec3(0, 1, 0)
                                              : glm::dvec3(0, 0, 1);
  return glm::normalize(glm::cross(n, axis));
}

// The vector scaled by a power of two (exact) that brings its largest component into [1, 2) (a
// zero vector stays one): its length neither overflows nor vanishes.
glm::dvec3 ScaledToAboutOne(const glm::dvec3& v)
{
  const double largest = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  const int exponent = largest > 0.0 ? std::ilogb(largest) : 0;
  return { std::ldexp(v.x, -exponent), std::ldexp(v.y, -exponent), std::ldexp(v.z, -exponent) };
}

// The Jacobian J (rows: grad u, grad v) applied to two orthogonal tangent vectors of length spacing.
// The first tangent follows grad u projected into the tangent plane, so the result does not depend
// on an arbitrary choice of axes. Bad entries follow the kernel's rules for derivatives
// (txk/Footprint.h): a NaN counts as 0, an infinite one makes the footprint infinite (the coarsest
// level). J is scaled to about 1 first, and the footprint back: the length of a gradient of 1e200
// would overflow, and read as no footprint (the finest level).
txk::Footprint FootprintFromJacobian(const double jacobian[6], const double* normal, double spacing)
{
  txk::Footprint footprint;
  double j[6];
  for (int i = 0; i < 6; ++i)
  {
    if (std::isinf(jacobian[i]))
    {
      const double inf = std::numeric_limits<double>::infinity();
      footprint.dUVdx = { inf, 0.0 };
      footprint.dUVdy = { 0.0, inf };
      return footprint;
    }
    j[i] = std::isnan(jacobian[i]) ? 0.0 : jacobian[i];
  }
  const double largest = std::max({ std::abs(j[0]), std::abs(j[1]), std::abs(j[2]), std::abs(j[3]),
    std::abs(j[4]), std::abs(j[5]) });
  if (!(largest > 0.0))
  {
    return footprint; // no variation: level 0
  }
  const int exponent = std::ilogb(largest);
  auto row = [&j, exponent](int first) {
    return glm::dvec3(std::ldexp(j[first], -exponent), std::ldexp(j[first + 1], -exponent),
      std::ldexp(j[first + 2], -exponent));
  };
  const glm::dvec3 gu = row(0), gv = row(3);
  const double scale = std::max(glm::length(gu), glm::length(gv));
  glm::dvec3 n(0.0);
  if (normal && std::isfinite(normal[0]) && std::isfinite(normal[1]) && std::isfinite(normal[2]))
  {
    n = ScaledToAboutOne(glm::dvec3(normal[0], normal[1], normal[2]));
  }
  if (!(glm::length(n) > 0.0))
  {
    n = glm::cross(gu / scale, gv / scale);
  }
  glm::dvec3 t1, t2;
  if (glm::length(n) > 1e-12)
  {
    n = glm::normalize(n);
    glm::dvec3 inPlane = gu - glm::dot(gu, n) * n;
    if (glm::length(inPlane) <= 1e-12 * scale)
    {
      inPlane = gv - glm::dot(gv, n) * n;
    }
    t1 = glm::length(inPlane) > 1e-12 * scale ? glm::normalize(inPlane) : AnyPerpendicular(n);
  }
  else
  {
    // grad u and grad v are parallel: the texture varies along one direction only.
    t1 = glm::normalize(glm::length(gu) >= glm::length(gv) ? gu : gv);
    n = AnyPerpendicular(t1);
  }
  t2 = glm::cross(n, t1);
  // Back to J's scale: beyond the largest double, the footprint is infinite (the coarsest level).
  auto scaled = [spacing, exponent](double value) { return std::ldexp(spacing * value, exponent); };
  footprint.dUVdx = { scaled(glm::dot(gu, t1)), scaled(glm::dot(gv, t1)) };
  footprint.dUVdy = { scaled(glm::dot(gu, t2)), scaled(glm::dot(gv, t2)) };
  return footprint;
}

void FootprintsFromJacobian(vtkDataArray* jacobian, vtkDataArray* normals, double spacing,
  std::vector<txk::Footprint>& out)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(out.size()), [&](vtkIdType begin, vtkIdType end) {
    double j[6], n[3];
    for (vtkIdType id = begin; id < end; ++id)
    {
      jacobian->GetTuple(id, j);
      if (normals)
      {
        normals->GetTuple(id, n);
      }
      out[id] = FootprintFromJacobian(j, normals ? n : nullptr, spacing);
    }
  });
}

// The uv extent of every point's 1-ring (itself and the other points of its cells), scaled from
// the ring's world size (twice the mean neighbour distance) to the sample spacing.
void FootprintsFromMesh(vtkDataSet* input, vtkDataArray* tcoords, const CellPoints& cells,
  double spacing, std::vector<txk::Footprint>& out)
{
  const vtkIdType numPoints = static_cast<vtkIdType>(out.size());
  struct Ring
  {
    glm::dvec2 Min{ std::numeric_limits<double>::infinity() };
    glm::dvec2 Max{ -std::numeric_limits<double>::infinity() };
    double DistanceSum = 0.0;
    int Neighbours = 0;
  };
  std::vector<Ring> rings(static_cast<std::size_t>(numPoints));
  std::vector<glm::dvec3> points(static_cast<std::size_t>(numPoints));
  std::vector<glm::dvec2> uvs(static_cast<std::size_t>(numPoints));
  for (vtkIdType id = 0; id < numPoints; ++id)
  {
    double p[3];
    input->GetPoint(id, p);
    points[id] = { p[0], p[1], p[2] };
    uvs[id] = ReadUV(tcoords, id);
    if (IsFinite(uvs[id]))
    {
      rings[id].Min = rings[id].Max = uvs[id];
    }
  }
  for (vtkIdType cell = 0; cell < cells.NumberOfCells(); ++cell)
  {
    for (vtkIdType a = cells.Offsets[cell]; a < cells.Offsets[cell + 1]; ++a)
    {
      Ring& ring = rings[cells.Ids[a]];
      for (vtkIdType b = cells.Offsets[cell]; b < cells.Offsets[cell + 1]; ++b)
      {
        const vtkIdType pa = cells.Ids[a], pb = cells.Ids[b];
        if (pa == pb)
        {
          continue;
        }
        ring.DistanceSum += glm::length(points[pb] - points[pa]);
        ++ring.Neighbours;
        if (IsFinite(uvs[pb]))
        {
          ring.Min = glm::min(ring.Min, uvs[pb]);
          ring.Max = glm::max(ring.Max, uvs[pb]);
        }
      }
    }
  }
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      const Ring& ring = rings[id];
      out[id] = txk::Footprint{};
      const double meanDistance = ring.Neighbours ? ring.DistanceSum / ring.Neighbours : 0.0;
      if (!(meanDistance > 0.0) || !(ring.Max.x >= ring.Min.x) || !(ring.Max.y >= ring.Min.y))
      {
        continue; // an isolated point or one without a finite uv around it
      }
      const double scale = (spacing > 0.0 ? spacing : meanDistance) / (2.0 * meanDistance);
      out[id].dUVdx = { (ring.Max.x - ring.Min.x) * scale, 0.0 };
      out[id].dUVdy = { 0.0, (ring.Max.y - ring.Min.y) * scale };
    }
  });
}

// A surface colour tuple as linear RGBA.
void ReadSurfaceColor(vtkDataArray* colors, vtkIdType id, float rgba[4])
{
  const int n = colors->GetNumberOfComponents();
  const bool bytes = colors->GetDataType() == VTK_UNSIGNED_CHAR;
  float v[4] = { 0, 0, 0, 1 };
  for (int c = 0; c < n; ++c)
  {
    v[c] = static_cast<float>(colors->GetComponent(id, c));
    if (bytes)
    {
      v[c] /= 255.0f;
      if (vtkTxk::IsColorChannel(c, n))
      {
        v[c] = txk::SRGBToLinear(v[c]);
      }
    }
  }
  if (n <= 2)
  {
    rgba[0] = rgba[1] = rgba[2] = v[0];
    rgba[3] = n == 2 ? v[1] : 1.0f;
  }
  else
  {
    std::copy(v, v + 4, rgba);
  }
}

std::string ArrayName(const char* name)
{
  return name ? name : "";
}

} // namespace

vtkTxkApplyTexture::vtkTxkApplyTexture()
  : TextureCache(new Cache)
{
  this->SetNumberOfInputPorts(2);
  this->SetDUVDXArrayName("dUVdx");
  this->SetDUVDYArrayName("dUVdy");
  this->SetJacobianArrayName("TCoordsJacobian");
  this->SetOutputArrayName("TextureColor");
}

vtkTxkApplyTexture::~vtkTxkApplyTexture()
{
  delete this->TextureCache;
  this->SetSurfaceColorArrayName(nullptr);
  this->SetPyramidFileName(nullptr);
  this->SetDUVDXArrayName(nullptr);
  this->SetDUVDYArrayName(nullptr);
  this->SetJacobianArrayName(nullptr);
  this->SetTCoordsArrayName(nullptr);
  this->SetOutputArrayName(nullptr);
}

int vtkTxkApplyTexture::GetNumberOfPyramidBuilds() const
{
  return this->TextureCache->Pyramids.GetNumberOfBuilds();
}

int vtkTxkApplyTexture::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // so that a missing texture is our one clear error
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkTxkApplyTexture::RequestDataObject(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (vtkTxk::GiveWrongInputAnEmptyOutput(inputVector, outputVector))
  {
    return 1;
  }
  return this->Superclass::RequestDataObject(request, inputVector, outputVector);
}

int vtkTxkApplyTexture::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTxk::RequestPieceAndWholeTexture(inputVector, outputVector);
  if (this->FootprintSource == FOOTPRINT_MESH)
  {
    // A point's 1-ring on a piece boundary reaches into the next piece: ask for its cells.
    vtkTxk::RequestNeighbourGhostLevel(
      inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  }
  return 1;
}

int vtkTxkApplyTexture::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkDataSets.");
    return 0;
  }
  output->Initialize(); // every early return below leaves an empty output

  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints == 0)
  {
    if (vtkTxk::RankReduction::ForRequest(outputVector->GetInformationObject(0)).IsDistributed())
    {
      output->ShallowCopy(input); // an empty piece of a distributed dataset is no error
      return 1;
    }
    vtkErrorMacro("The input has no points: there is nothing to texture.");
    return 1;
  }
  const std::string mismatch = vtkTxk::DescribeArrayLengthMismatch(input);
  if (!mismatch.empty())
  {
    vtkErrorMacro(<< mismatch << ".");
    return 1;
  }
  const std::string tcoordsName = ArrayName(this->TCoordsArrayName);
  vtkDataArray* tcoords = tcoordsName.empty() ? input->GetPointData()->GetTCoords()
                                              : input->GetPointData()->GetArray(tcoordsName.c_str());
  if (!tcoords)
  {
    vtkErrorMacro("The input has no texture coordinates ("
      << (tcoordsName.empty() ? std::string("no active TCoords")
                              : "no point array named '" + tcoordsName + "'")
      << "): map them first, e.g. with vtkTxkTextureMapToPlane.");
    return 1;
  }
  if (tcoords->GetNumberOfComponents() < 2 || tcoords->GetNumberOfComponents() > 3)
  {
    vtkErrorMacro("The texture coordinates '" << (tcoords->GetName() ? tcoords->GetName() : "(unnamed)") << "' have "
                                              << tcoords->GetNumberOfComponents()
                                              << " components; 2 or 3 are needed.");
    return 1;
  }
  const bool fromFile = this->PyramidFileName && *this->PyramidFileName;
  if (!image && !fromFile)
  {
    vtkErrorMacro("No texture: connect a vtkImageData to input port 1 (SetTextureConnection) or "
                  "set PyramidFileName.");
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

  // The arrays the footprint and the surface colour come from, checked before any work.
  auto requirePointArray = [&](const std::string& name, int components, const char* what,
                             vtkDataArray** array) {
    *array = input->GetPointData()->GetArray(name.c_str());
    if (!*array)
    {
      vtkErrorMacro("The input has no point array '" << name << "' (" << what << ").");
      return false;
    }
    if (components > 0 && (*array)->GetNumberOfComponents() != components)
    {
      vtkErrorMacro("The point array '" << name << "' (" << what << ") has "
                                        << (*array)->GetNumberOfComponents() << " components; "
                                        << components << " are needed.");
      return false;
    }
    return true;
  };
  vtkDataArray* dUVdx = nullptr;
  vtkDataArray* dUVdy = nullptr;
  vtkDataArray* jacobian = nullptr;
  if (this->FootprintSource == FOOTPRINT_DERIVATIVE_ARRAYS &&
    (!requirePointArray(ArrayName(this->DUVDXArrayName), 2, "dUV/dx", &dUVdx) ||
      !requirePointArray(ArrayName(this->DUVDYArrayName), 2, "dUV/dy", &dUVdy)))
  {
    return 1;
  }
  if (this->FootprintSource == FOOTPRINT_JACOBIAN)
  {
    if (!requirePointArray(ArrayName(this->JacobianArrayName), 6, "the mapping's Jacobian", &jacobian))
    {
      return 1;
    }
    if (!(this->SampleSpacing > 0.0) || !std::isfinite(this->SampleSpacing))
    {
      vtkErrorMacro("SampleSpacing is " << this->SampleSpacing
                                        << ": the Jacobian footprint needs a positive spacing.");
      return 1;
    }
  }
  // Refused whatever the mode: wherever a non-finite colour or bias is used, the output is NaN.
  const struct
  {
    const char* Name;
    const double* Values;
    int Count;
  } parameters[] = { { "BorderColor", this->BorderColor, 4 }, { "BlendColor", this->BlendColor, 3 },
    { "SurfaceColor", this->SurfaceColor, 4 }, { "LodBias", &this->LodBias, 1 } };
  for (const auto& parameter : parameters)
  {
    if (!std::all_of(parameter.Values, parameter.Values + parameter.Count,
          [](double v) { return std::isfinite(v); }))
    {
      vtkErrorMacro(<< parameter.Name << " is not finite: every component must be.");
      return 1;
    }
  }
  vtkDataArray* surfaceColors = nullptr;
  const std::string surfaceName = ArrayName(this->SurfaceColorArrayName);
  if (this->ApplicationMode != APPLY_NONE && !surfaceName.empty())
  {
    if (!requirePointArray(surfaceName, 0, "the surface colour", &surfaceColors))
    {
      return 1;
    }
    if (surfaceColors->GetNumberOfComponents() > 4)
    {
      vtkErrorMacro("The surface colour array '" << surfaceName << "' has "
                                                 << surfaceColors->GetNumberOfComponents()
                                                 << " components; 1 to 4 are needed.");
      return 1;
    }
  }
  const bool atCells = this->OutputAssociation == CELLS;
  if (atCells && input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("Sampling at cells was asked for, but the input has no cells.");
    return 1;
  }

  if (this->FootprintSource == FOOTPRINT_MESH &&
    vtkTxk::MissesNeighbourGhostLevel(input, outputVector->GetInformationObject(0)))
  {
    vtkWarningMacro("The input brought no ghost cells: 1-ring footprints on this piece's boundary "
                    "see only this piece (add a Ghost Cells Generator upstream).");
  }
  std::unique_ptr<CellPoints> cells;
  if (atCells || this->FootprintSource == FOOTPRINT_MESH)
  {
    input->GetPoint(0); // implicit-point datasets build lazily; do it before threads start
    cells = std::make_unique<CellPoints>(input);
  }
  std::vector<txk::Footprint> footprints;
  if (this->FootprintSource != FOOTPRINT_NONE)
  {
    footprints.resize(static_cast<std::size_t>(numPoints));
    switch (this->FootprintSource)
    {
      case FOOTPRINT_DERIVATIVE_ARRAYS:
        FootprintsFromArrays(dUVdx, dUVdy, footprints);
        break;
      case FOOTPRINT_JACOBIAN:
        FootprintsFromJacobian(
          jacobian, input->GetPointData()->GetNormals(), this->SampleSpacing, footprints);
        break;
      default:
        FootprintsFromMesh(input, tcoords, *cells, this->SampleSpacing, footprints);
        break;
    }
  }

  const txk::SampleOptions options = vtkTxk::MakeSampleOptions(this->FilterMethod, this->WrapU,
    this->WrapV, this->BorderColor, this->LodRule, this->LodBias, this->MaxAnisotropy,
    this->ProbeWeights);
  const int channels = pyramid->Level(0).Channels();
  const bool apply = this->ApplicationMode != APPLY_NONE;
  const int outComponents = apply ? 4 : channels;
  const bool bytes = this->OutputEncoding == SRGB_8BIT;
  const bool srgbOut = bytes && space != vtkTxk::TextureColorSpace::Data;
  const vtkIdType numSamples = atCells ? cells->NumberOfCells() : numPoints;

  vtkSmartPointer<vtkDataArray> result;
  vtkUnsignedCharArray* byteResult = nullptr;
  vtkFloatArray* floatResult = nullptr;
  if (bytes)
  {
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    byteResult = array;
    result = array;
  }
  else
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    floatResult = array;
    result = array;
  }
  result->SetNumberOfComponents(outComponents);
  result->SetNumberOfTuples(numSamples);
  result->SetName(this->OutputArrayName ? this->OutputArrayName : "TextureColor");

  const float blend[3] = { static_cast<float>(this->BlendColor[0]),
    static_cast<float>(this->BlendColor[1]), static_cast<float>(this->BlendColor[2]) };
  const float constantSurface[4] = { static_cast<float>(this->SurfaceColor[0]),
    static_cast<float>(this->SurfaceColor[1]), static_cast<float>(this->SurfaceColor[2]),
    static_cast<float>(this->SurfaceColor[3]) };
  const auto mode = static_cast<txk::ApplicationMode>(this->ApplicationMode - DECAL);

  vtkSMPTools::For(0, numSamples, [&](vtkIdType begin, vtkIdType end) {
    float texel[4], surface[4], applied[4];
    for (vtkIdType id = begin; id < end; ++id)
    {
      glm::dvec2 uv(0.0);
      txk::Footprint footprint;
      float surfaceSum[4] = { 0, 0, 0, 0 };
      if (atCells)
      {
        // The mean uv and footprint of the cell's points (a NaN uv makes the mean NaN: border).
        const vtkIdType first = cells->Offsets[id], last = cells->Offsets[id + 1];
        const double count = static_cast<double>(std::max<vtkIdType>(1, last - first));
        if (last == first)
        {
          uv = glm::dvec2(std::numeric_limits<double>::quiet_NaN());
        }
        for (vtkIdType k = first; k < last; ++k)
        {
          const vtkIdType pointId = cells->Ids[k];
          uv += ReadUV(tcoords, pointId) / count;
          if (!footprints.empty())
          {
            footprint.dUVdx += footprints[pointId].dUVdx / count;
            footprint.dUVdy += footprints[pointId].dUVdy / count;
          }
          if (surfaceColors)
          {
            ReadSurfaceColor(surfaceColors, pointId, surface);
            for (int c = 0; c < 4; ++c)
            {
              surfaceSum[c] += surface[c] / static_cast<float>(count);
            }
          }
        }
      }
      else
      {
        uv = ReadUV(tcoords, id);
        if (!footprints.empty())
        {
          footprint = footprints[id];
        }
        if (surfaceColors)
        {
          ReadSurfaceColor(surfaceColors, id, surfaceSum);
        }
      }
      txk::Sample(*pyramid, options, uv, footprint, texel);
      const float* value = texel;
      if (apply)
      {
        txk::ApplyTexture(
          mode, surfaceColors ? surfaceSum : constantSurface, texel, channels, blend, applied);
        value = applied;
      }
      for (int c = 0; c < outComponents; ++c)
      {
        if (byteResult)
        {
          byteResult->SetTypedComponent(
            id, c, vtkTxk::EncodeByte(value[c], srgbOut && vtkTxk::IsColorChannel(c, outComponents)));
        }
        else
        {
          floatResult->SetTypedComponent(id, c, value[c]);
        }
      }
    }
  });

  output->ShallowCopy(input);
  vtkTxk::ReplaceArray(atCells ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
                               : static_cast<vtkDataSetAttributes*>(output->GetPointData()),
    result);
  if (this->FootprintSource == FOOTPRINT_MESH)
  {
    vtkTxk::RemoveNeighbourGhostLevel(output, outputVector->GetInformationObject(0));
  }
  vtkTxk::ReportPyramid(
    output->GetFieldData(), *pyramid, this->TextureCache->Pyramids.GetFileName());
  return 1;
}

void vtkTxkApplyTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FilterMethod: " << vtkTxk::FilterMethodName(this->FilterMethod) << '\n';
  os << indent << "WrapU: " << vtkTxk::WrapModeName(this->WrapU) << '\n';
  os << indent << "WrapV: " << vtkTxk::WrapModeName(this->WrapV) << '\n';
  os << indent << "BorderColor: " << this->BorderColor[0] << ' ' << this->BorderColor[1] << ' '
     << this->BorderColor[2] << ' ' << this->BorderColor[3] << '\n';
  os << indent << "LodBias: " << this->LodBias << '\n';
  os << indent << "MaxAnisotropy: " << this->MaxAnisotropy << '\n';
  os << indent << "LodRule: " << this->LodRule << '\n';
  os << indent << "ProbeWeights: " << (this->ProbeWeights == 1 ? "Gaussian" : "Box") << '\n';
  os << indent << "ApplicationMode: " << this->ApplicationMode << '\n';
  os << indent << "BlendColor: " << this->BlendColor[0] << ' ' << this->BlendColor[1] << ' '
     << this->BlendColor[2] << '\n';
  os << indent << "SurfaceColor: " << this->SurfaceColor[0] << ' ' << this->SurfaceColor[1] << ' '
     << this->SurfaceColor[2] << ' ' << this->SurfaceColor[3] << '\n';
  os << indent << "SurfaceColorArrayName: " << ArrayName(this->SurfaceColorArrayName) << '\n';
  os << indent << "TextureColorSpace: " << this->TextureColorSpace << '\n';
  os << indent << "PyramidFileName: " << ArrayName(this->PyramidFileName) << '\n';
  os << indent << "OutputEncoding: " << (this->OutputEncoding == SRGB_8BIT ? "sRGB 8-bit" : "linear float")
     << '\n';
  os << indent << "FootprintSource: " << this->FootprintSource << '\n';
  os << indent << "DUVDXArrayName: " << ArrayName(this->DUVDXArrayName) << '\n';
  os << indent << "DUVDYArrayName: " << ArrayName(this->DUVDYArrayName) << '\n';
  os << indent << "JacobianArrayName: " << ArrayName(this->JacobianArrayName) << '\n';
  os << indent << "SampleSpacing: " << this->SampleSpacing << '\n';
  os << indent << "TCoordsArrayName: " << ArrayName(this->TCoordsArrayName) << '\n';
  os << indent << "OutputArrayName: " << ArrayName(this->OutputArrayName) << '\n';
  os << indent << "OutputAssociation: " << (this->OutputAssociation == CELLS ? "cells" : "points")
     << '\n';
}
