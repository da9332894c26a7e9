#include "vtkTxkVolumeConversion.h"

#include "vtkDataArray.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace vtkTxk
{

namespace
{
bool Fail(std::string* error, const std::string& why)
{
  if (error)
  {
    *error = why;
  }
  return false;
}

vtkDataArray* VolumeScalars(vtkImageData* image)
{
  vtkPointData* pd = image->GetPointData();
  if (vtkDataArray* scalars = pd->GetScalars())
  {
    return scalars;
  }
  vtkDataArray* only = nullptr;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array->GetNumberOfComponents() >= 1 && array->GetNumberOfComponents() <= 4)
    {
      if (only)
      {
        return nullptr; // ambiguous: which one is the texture?
      }
      only = array;
    }
  }
  return only;
}

std::string Describe(vtkDataArray* array)
{
  return std::string("'") + (array->GetName() ? array->GetName() : "(unnamed)") + "'";
}

// The image's placement with voxel (0,0,0) at the extent's first point.
txk::VolumeGeometry GeometryOf(vtkImageData* image)
{
  txk::VolumeGeometry g;
  const int* extent = image->GetExtent();
  double world[3];
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], world);
  g.Origin = glm::dvec3(world[0], world[1], world[2]);
  const double* spacing = image->GetSpacing();
  g.Spacing = glm::dvec3(spacing[0], spacing[1], spacing[2]);
  const vtkMatrix3x3* d = image->GetDirectionMatrix();
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      g.Direction[c][r] = d->GetElement(r, c);
    }
  }
  return g;
}

// Index of the first non-finite value, or -1.
vtkIdType FirstNonFinite(const float* values, vtkIdType count)
{
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (!std::isfinite(values[i]))
    {
      return i;
    }
  }
  return -1;
}

template <typename T>
void ConvertValues(const T* in, float* out, vtkIdType count)
{
  for (vtkIdType i = 0; i < count; ++i)
  {
    out[i] = static_cast<float>(in[i]);
  }
}

// The array's values as floats (a copy for any type but contiguous float).
bool FloatValues(vtkDataArray* array, std::vector<float>& copy, const float*& values)
{
  const vtkIdType count = array->GetNumberOfValues();
  if (auto* f = vtkFloatArray::SafeDownCast(array))
  {
    values = f->GetPointer(0);
    return true;
  }
  copy.resize(static_cast<std::size_t>(count));
  switch (array->GetDataType())
  {
    vtkTemplateMacro(ConvertValues(static_cast<const VTK_TT*>(array->GetVoidPointer(0)), copy.data(), count));
    default:
      return false;
  }
  values = copy.data();
  return true;
}

bool CheckArray(vtkDataArray* scalars, const std::string& where, std::string* error)
{
  if (!scalars)
  {
    return Fail(error, where + " has no point scalars (set the active scalars, or give it exactly one point array of 1 to 4 components)");
  }
  const int c = scalars->GetNumberOfComponents();
  if (c < 1 || c > 4)
  {
    return Fail(error, where + "'s scalars " + Describe(scalars) + " have " + std::to_string(c) +
        " components; a volume texture has 1 to 4");
  }
  return true;
}

// One tuple of the scalars per point of the image: the kernel volumes read as many.
bool CheckTuplesPerPoint(vtkImageData* image, vtkDataArray* scalars, const std::string& where, std::string* error)
{
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    return Fail(error, where + "'s scalars " + Describe(scalars) + " have " +
        std::to_string(scalars->GetNumberOfTuples()) + " tuples for " +
        std::to_string(image->GetNumberOfPoints()) + " points");
  }
  return true;
}

// Gives the inactive bricks under each tile of `tiles` (see the header) the tile's value; lo is
// the index of the volume's voxel (0,0,0).
bool ApplyTiles(vtkDataArray* tiles, const int lo[3], int c, txk::SparseVolume& sparse, std::string* error)
{
  if (tiles->GetNumberOfComponents() != 6 + c)
  {
    return Fail(error, std::string("the field array '") + TilesArrayName + "' has " +
        std::to_string(tiles->GetNumberOfComponents()) + " components; tiles of " + std::to_string(c) +
        "-component bricks need " + std::to_string(6 + c) + " (index box, value)");
  }
  const glm::ivec3 grid = sparse.BrickGridDims();
  const auto floorBrick = [](long long v) { return static_cast<int>(v >= 0 ? v / txk::BrickSide : -((-v + txk::BrickSide - 1) / txk::BrickSide)); };
  for (vtkIdType t = 0; t < tiles->GetNumberOfTuples(); ++t)
  {
    double tuple[10];
    tiles->GetTuple(t, tuple);
    float value[4] = { 0, 0, 0, 0 };
    glm::ivec3 first, last;
    for (int a = 0; a < 3; ++a)
    {
      const double low = tuple[a], high = tuple[3 + a];
      if (!(std::fabs(low) < 1e9 && std::fabs(high) < 1e9) || low != std::floor(low) || high != std::floor(high) ||
        high < low || std::fmod(low, txk::BrickSide) != 0.0 || std::fmod(high + 1.0, txk::BrickSide) != 0.0)
      {
        return Fail(error, "tile " + std::to_string(t) + " of '" + TilesArrayName +
            "' is not a box of whole 8x8x8 bricks (its index box must start at a multiple of 8 and end just before one)");
      }
      first[a] = std::max(0, floorBrick(static_cast<long long>(low) - lo[a]));
      last[a] = std::min(grid[a] - 1, floorBrick(static_cast<long long>(high) - lo[a]));
    }
    for (int ch = 0; ch < c; ++ch)
    {
      value[ch] = static_cast<float>(tuple[6 + ch]);
      if (!std::isfinite(value[ch]))
      {
        return Fail(error, "tile " + std::to_string(t) + " of '" + TilesArrayName + "' has a non-finite value");
      }
    }
    for (int z = first.z; z <= last.z; ++z)
      for (int y = first.y; y <= last.y; ++y)
        for (int x = first.x; x <= last.x; ++x)
          if (!sparse.IsBrickActive({ x, y, z }))
          {
            sparse.SetTile({ x, y, z }, value);
          }
  }
  return true;
}
} // namespace

KernelVolume VolumeFromImage(vtkImageData* image, std::string* error)
{
  KernelVolume result;
  if (!image || image->GetNumberOfPoints() == 0)
  {
    Fail(error, "the volume is empty (no points)");
    return result;
  }
  vtkDataArray* scalars = VolumeScalars(image);
  if (!CheckArray(scalars, "the volume", error))
  {
    return result;
  }
  if (!CheckTuplesPerPoint(image, scalars, "the volume", error))
  {
    return result;
  }
  const int c = scalars->GetNumberOfComponents();
  int dims[3];
  image->GetDimensions(dims);
  const glm::ivec3 size(dims[0], dims[1], dims[2]);
  const txk::VolumeGeometry geometry = GeometryOf(image);
  std::vector<float> copy;
  const float* values = nullptr;
  if (!FloatValues(scalars, copy, values))
  {
    Fail(error, "the volume's scalars " + Describe(scalars) + " are of an unsupported type");
    return result;
  }
  const vtkIdType bad = FirstNonFinite(values, scalars->GetNumberOfValues());
  if (bad >= 0)
  {
    Fail(error, "the volume's scalars " + Describe(scalars) + " are not finite at point " +
        std::to_string(bad / c));
    return result;
  }
  if (copy.empty())
  {
    // Keep the float array alive for as long as the kernel volume views it.
    vtkSmartPointer<vtkDataArray> keep = scalars;
    auto holder = std::make_shared<vtkSmartPointer<vtkDataArray>>(keep);
    result.Dense = std::make_shared<txk::DenseVolume>(
      txk::DenseVolume::View(values, size, c, geometry, holder));
  }
  else
  {
    result.Dense = std::make_shared<txk::DenseVolume>(
      txk::DenseVolume::FromTyped(copy.data(), size, c, geometry));
  }
  return result;
}

KernelVolume VolumeFromBricks(vtkMultiBlockDataSet* bricks, std::string* error)
{
  KernelVolume result;
  if (!bricks)
  {
    Fail(error, "no sparse volume");
    return result;
  }
  std::vector<vtkImageData*> images;
  auto iter = vtkSmartPointer<vtkDataObjectTreeIterator>::New();
  iter->SetDataSet(bricks);
  iter->VisitOnlyLeavesOn();
  iter->SkipEmptyNodesOn();
  for (iter->InitTraversal(); !iter->IsDoneWithTraversal(); iter->GoToNextItem())
  {
    vtkImageData* image = vtkImageData::SafeDownCast(iter->GetCurrentDataObject());
    if (!image)
    {
      Fail(error, std::string("a block of the sparse volume is a ") +
          iter->GetCurrentDataObject()->GetClassName() + ", not a vtkImageData brick");
      return result;
    }
    if (image->GetNumberOfPoints() > 0)
    {
      images.push_back(image);
    }
  }
  if (images.empty())
  {
    Fail(error, "the sparse volume is empty (no bricks with points)");
    return result;
  }
  vtkImageData* first = images[0];
  vtkDataArray* firstScalars = VolumeScalars(first);
  if (!CheckArray(firstScalars, "the first brick", error))
  {
    return result;
  }
  const int c = firstScalars->GetNumberOfComponents();
  int lo[3] = { VTK_INT_MAX, VTK_INT_MAX, VTK_INT_MAX };
  int hi[3] = { VTK_INT_MIN, VTK_INT_MIN, VTK_INT_MIN };
  for (std::size_t b = 0; b < images.size(); ++b)
  {
    vtkImageData* image = images[b];
    const std::string which = "brick " + std::to_string(b);
    for (int a = 0; a < 3; ++a)
    {
      const double tolerance = 1e-9 * std::max(1.0, std::fabs(first->GetOrigin()[a]));
      if (std::fabs(image->GetOrigin()[a] - first->GetOrigin()[a]) > tolerance ||
        image->GetSpacing()[a] != first->GetSpacing()[a])
      {
        Fail(error, which + " has another origin or spacing than brick 0: the bricks must share one grid");
        return result;
      }
    }
    for (int e = 0; e < 9; ++e)
    {
      if (image->GetDirectionMatrix()->GetData()[e] != first->GetDirectionMatrix()->GetData()[e])
      {
        Fail(error, which + " has another direction matrix than brick 0");
        return result;
      }
    }
    vtkDataArray* s = VolumeScalars(image);
    if (!s || s->GetNumberOfComponents() != c || s->GetDataType() != firstScalars->GetDataType() ||
      std::string(s->GetName() ? s->GetName() : "") !=
        std::string(firstScalars->GetName() ? firstScalars->GetName() : ""))
    {
      Fail(error, which + "'s point scalars differ from brick 0's " + Describe(firstScalars) +
          " (name, type or " + std::to_string(c) + " components)");
      return result;
    }
    if (!CheckTuplesPerPoint(image, s, which, error))
    {
      return result;
    }
    const int* extent = image->GetExtent();
    for (int a = 0; a < 3; ++a)
    {
      if (((extent[2 * a] % txk::BrickSide) + txk::BrickSide) % txk::BrickSide != 0)
      {
        Fail(error, which + "'s extent starts at " + std::to_string(extent[2 * a]) +
            ", not a multiple of 8, on axis " + std::to_string(a));
        return result;
      }
      lo[a] = std::min(lo[a], extent[2 * a]);
      hi[a] = std::max(hi[a], extent[2 * a + 1]);
    }
  }
  float background[4] = { 0, 0, 0, 0 };
  if (vtkDataArray* bg = bricks->GetFieldData()->GetArray(BackgroundArrayName))
  {
    if (bg->GetNumberOfTuples() < 1 || bg->GetNumberOfComponents() != c)
    {
      Fail(error, std::string("the field array '") + BackgroundArrayName + "' has " +
          std::to_string(bg->GetNumberOfComponents()) + " components; the bricks have " +
          std::to_string(c));
      return result;
    }
    for (int ch = 0; ch < c; ++ch)
    {
      background[ch] = static_cast<float>(bg->GetComponent(0, ch));
      if (!std::isfinite(background[ch]))
      {
        Fail(error, "the sparse volume's background is not finite");
        return result;
      }
    }
  }
  // The union's first point is voxel (0,0,0).
  auto firstPointImage = vtkSmartPointer<vtkImageData>::New();
  firstPointImage->CopyStructure(first);
  firstPointImage->SetExtent(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
  const glm::ivec3 size(hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1);
  auto sparse =
    std::make_shared<txk::SparseVolume>(size, c, background, GeometryOf(firstPointImage));

  std::vector<float> copy;
  for (std::size_t b = 0; b < images.size(); ++b)
  {
    vtkImageData* image = images[b];
    vtkDataArray* s = VolumeScalars(image);
    const float* values = nullptr;
    if (!FloatValues(s, copy, values))
    {
      Fail(error, "the bricks' scalars are of an unsupported type");
      return result;
    }
    const vtkIdType bad = FirstNonFinite(values, s->GetNumberOfValues());
    if (bad >= 0)
    {
      Fail(error, "brick " + std::to_string(b) + "'s scalars are not finite at point " +
          std::to_string(bad / c));
      return result;
    }
    const int* e = image->GetExtent();
    const int nx = e[1] - e[0] + 1;
    const int ny = e[3] - e[2] + 1;
    for (int k = e[4]; k <= e[5]; ++k)
    {
      for (int j = e[2]; j <= e[3]; ++j)
      {
        for (int i = e[0]; i <= e[1]; ++i)
        {
          const glm::ivec3 v(i - lo[0], j - lo[1], k - lo[2]);
          float* brick = sparse->ActivateBrick(v / txk::BrickSide);
          const std::size_t in =
            ((static_cast<std::size_t>(k - e[4]) * ny + (j - e[2])) * nx + (i - e[0])) * c;
          float* out = brick + txk::SparseVolume::VoxelInBrick(v.x, v.y, v.z) * c;
          for (int ch = 0; ch < c; ++ch)
          {
            out[ch] = values[in + ch];
          }
        }
      }
    }
  }
  if (vtkDataArray* tiles = bricks->GetFieldData()->GetArray(TilesArrayName))
  {
    if (!ApplyTiles(tiles, lo, c, *sparse, error))
    {
      return result;
    }
  }
  result.Sparse = sparse;
  return result;
}

KernelVolume VolumeFromDataObject(vtkDataObject* object, std::string* error)
{
  if (auto* image = vtkImageData::SafeDownCast(object))
  {
    return VolumeFromImage(image, error);
  }
  if (auto* bricks = vtkMultiBlockDataSet::SafeDownCast(object))
  {
    return VolumeFromBricks(bricks, error);
  }
  Fail(error, object ? std::string("the volume is a ") + object->GetClassName() +
        ", not a vtkImageData or a vtkMultiBlockDataSet of image bricks"
                     : std::string("no volume: connect a vtkImageData (or a bricked vtkMultiBlockDataSet) to input port 1"));
  return KernelVolume{};
}

}
