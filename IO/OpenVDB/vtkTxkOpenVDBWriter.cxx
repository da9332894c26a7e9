#include "vtkTxkOpenVDBWriter.h"

#include "vtkTxkOpenVDBCommon.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <openvdb/io/File.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTxkOpenVDBWriter);

namespace
{
struct Brick
{
  vtkImageData* Image;
  vtkDataArray* Values;
  vtkDataArray* Active; // the reader's "TxkActive" voxel states, or nullptr
};

txkvdb::ImageGeometry GeometryOf(vtkImageData* image)
{
  txkvdb::ImageGeometry geometry;
  image->GetOrigin(geometry.Origin);
  image->GetSpacing(geometry.Spacing);
  const double* direction = image->GetDirectionMatrix()->GetData();
  std::copy(direction, direction + 9, geometry.Direction);
  return geometry;
}

bool SameGeometry(const txkvdb::ImageGeometry& a, const txkvdb::ImageGeometry& b)
{
  const auto close = [](double x, double y) {
    return std::abs(x - y) <= 1e-12 * std::max({ 1.0, std::abs(x), std::abs(y) });
  };
  for (int c = 0; c < 3; ++c)
  {
    if (!close(a.Origin[c], b.Origin[c]) || !close(a.Spacing[c], b.Spacing[c]))
    {
      return false;
    }
  }
  for (int c = 0; c < 9; ++c)
  {
    if (!close(a.Direction[c], b.Direction[c]))
    {
      return false;
    }
  }
  return true;
}

// Component c of a grid value (float or Vec3s).
inline float& ComponentOf(float& value, int) { return value; }
inline float& ComponentOf(openvdb::Vec3s& value, int c) { return value[c]; }
inline float ComponentOf(const float& value, int) { return value; }
inline float ComponentOf(const openvdb::Vec3s& value, int c) { return value[c]; }

// Inactive tiles of their own value (the reader's "TxkTiles": index box, then the value), set
// before the bricks' voxels so that a level set's inside is written back as OpenVDB had it.
template <typename GridT>
void FillTiles(GridT& grid, vtkDataArray* tiles)
{
  using ValueT = typename GridT::ValueType;
  constexpr int N = openvdb::VecTraits<ValueT>::Size;
  for (vtkIdType t = 0; tiles && t < tiles->GetNumberOfTuples(); ++t)
  {
    double tuple[9];
    tiles->GetTuple(t, tuple);
    ValueT value;
    for (int c = 0; c < N; ++c)
    {
      ComponentOf(value, c) = static_cast<float>(tuple[6 + c]);
    }
    const openvdb::CoordBBox box(openvdb::Coord(static_cast<int>(tuple[0]), static_cast<int>(tuple[1]),
                                   static_cast<int>(tuple[2])),
      openvdb::Coord(static_cast<int>(tuple[3]), static_cast<int>(tuple[4]), static_cast<int>(tuple[5])));
    grid.tree().fill(box, value, false);
  }
}

// Sets the voxels that differ from the background by more than the tolerance; returns false with
// the first non-finite voxel in *bad.
template <typename GridT>
bool Fill(GridT& grid, const std::vector<Brick>& bricks, double tolerance, std::string* bad)
{
  using ValueT = typename GridT::ValueType;
  constexpr int N = openvdb::VecTraits<ValueT>::Size;
  const ValueT background = grid.background();
  auto accessor = grid.getAccessor();
  for (const Brick& brick : bricks)
  {
    const int* extent = brick.Image->GetExtent();
    vtkDataArray* values = brick.Values;
    vtkIdType id = 0;
    for (int k = extent[4]; k <= extent[5]; ++k)
    {
      for (int j = extent[2]; j <= extent[3]; ++j)
      {
        for (int i = extent[0]; i <= extent[1]; ++i, ++id)
        {
          ValueT value;
          bool differs = false;
          for (int c = 0; c < N; ++c)
          {
            const double v = values->GetComponent(id, c);
            if (!std::isfinite(v))
            {
              std::ostringstream where;
              where << "voxel (" << i << ", " << j << ", " << k << ") of array '"
                    << (values->GetName() ? values->GetName() : "") << "' is " << v;
              *bad = where.str();
              return false;
            }
            ComponentOf(value, c) = static_cast<float>(v);
            differs = differs ||
              std::abs(v - static_cast<double>(ComponentOf(background, c))) >
                tolerance;
          }
          const bool active = brick.Active ? brick.Active->GetComponent(id, 0) != 0.0 : differs;
          if (active)
          {
            accessor.setValueOn(openvdb::Coord(i, j, k), value);
          }
          else if (brick.Active && differs)
          {
            accessor.setValueOff(openvdb::Coord(i, j, k), value); // e.g. a level set's inside
          }
        }
      }
    }
  }
  grid.tree().prune();
  return true;
}
} // namespace

vtkTxkOpenVDBWriter::vtkTxkOpenVDBWriter() = default;

vtkTxkOpenVDBWriter::~vtkTxkOpenVDBWriter()
{
  this->SetFileName(nullptr);
  this->SetGridName(nullptr);
  this->SetArrayName(nullptr);
}

void vtkTxkOpenVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(array name)") << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(point scalars)") << "\n";
  os << indent << "Background: " << this->Background << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
}

int vtkTxkOpenVDBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

void vtkTxkOpenVDBWriter::WriteData()
{
  this->ActiveVoxelCount = 0;
  // Every early return below has reported why; only a written file clears the error code.
  this->SetErrorCode(vtkErrorCode::UserError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtkDataObject* input = this->GetInput();
  std::vector<vtkImageData*> images;
  vtkCompositeDataSet* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (auto image = vtkImageData::SafeDownCast(input))
  {
    images.push_back(image);
  }
  else if (composite)
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto brick = vtkImageData::SafeDownCast(it->GetCurrentDataObject());
      if (!brick)
      {
        vtkErrorMacro("Block " << it->GetCurrentFlatIndex() << " of the input is a "
                               << it->GetCurrentDataObject()->GetClassName()
                               << "; only image data bricks can be written.");
        return;
      }
      images.push_back(brick);
    }
  }
  if (images.empty())
  {
    vtkErrorMacro("The input has no image data to write.");
    return;
  }

  std::vector<Brick> bricks;
  const txkvdb::ImageGeometry geometry = GeometryOf(images[0]);
  int components = -1;
  std::string arrayName;
  for (vtkImageData* image : images)
  {
    vtkPointData* pointData = image->GetPointData();
    vtkDataArray* values = this->ArrayName && *this->ArrayName
      ? pointData->GetArray(this->ArrayName)
      : (pointData->GetScalars() ? pointData->GetScalars() : pointData->GetArray(0));
    if (image->GetNumberOfPoints() == 0)
    {
      continue; // an empty brick adds nothing
    }
    if (!values)
    {
      if (this->ArrayName && *this->ArrayName)
      {
        vtkErrorMacro("The input has no point array named '" << this->ArrayName << "'.");
      }
      else
      {
        vtkErrorMacro("The input has no point data array to write.");
      }
      return;
    }
    if (values->GetNumberOfComponents() != 1 && values->GetNumberOfComponents() != 3)
    {
      vtkErrorMacro("Array '" << (values->GetName() ? values->GetName() : "")
                              << "' has " << values->GetNumberOfComponents()
                              << " components; OpenVDB grids are written from 1 (float) or 3 (Vec3f).");
      return;
    }
    if (components >= 0 && values->GetNumberOfComponents() != components)
    {
      vtkErrorMacro("The bricks' arrays have different numbers of components ("
                    << components << " and " << values->GetNumberOfComponents() << ").");
      return;
    }
    if (!SameGeometry(geometry, GeometryOf(image)))
    {
      vtkErrorMacro("The bricks are not of one grid: their origins, spacings or directions differ.");
      return;
    }
    if (values->GetNumberOfTuples() != image->GetNumberOfPoints())
    {
      vtkErrorMacro("Array '" << (values->GetName() ? values->GetName() : "") << "' has "
                              << values->GetNumberOfTuples() << " tuples for "
                              << image->GetNumberOfPoints() << " points.");
      return;
    }
    components = values->GetNumberOfComponents();
    arrayName = values->GetName() ? values->GetName() : "";
    vtkDataArray* active = pointData->GetArray("TxkActive");
    bricks.push_back(
      { image, values, active && active->GetNumberOfTuples() == values->GetNumberOfTuples() ? active : nullptr });
  }
  if (bricks.empty())
  {
    vtkErrorMacro("The input has no points to write.");
    return;
  }

  double background[3] = { this->Background, this->Background, this->Background };
  if (composite && composite->GetFieldData())
  {
    if (vtkDataArray* stored = composite->GetFieldData()->GetArray("TxkBackground"))
    {
      if (stored->GetNumberOfTuples() < 1 ||
        (stored->GetNumberOfComponents() != components && stored->GetNumberOfComponents() != 1))
      {
        vtkErrorMacro("The input's TxkBackground has " << stored->GetNumberOfComponents()
                                                       << " components for " << components << ".");
        return;
      }
      for (int c = 0; c < components; ++c)
      {
        background[c] = stored->GetComponent(0, stored->GetNumberOfComponents() == 1 ? 0 : c);
      }
    }
  }

  // The reader's inactive tiles, checked before anything is written.
  vtkDataArray* tiles = composite && composite->GetFieldData()
    ? composite->GetFieldData()->GetArray("TxkTiles")
    : nullptr;
  for (vtkIdType t = 0; tiles && t < tiles->GetNumberOfTuples(); ++t)
  {
    if (tiles->GetNumberOfComponents() != 6 + components)
    {
      vtkErrorMacro("The input's TxkTiles has " << tiles->GetNumberOfComponents() << " components; tiles of "
                                                << components << "-component values need " << 6 + components
                                                << " (index box, value).");
      return;
    }
    double tuple[9];
    tiles->GetTuple(t, tuple);
    bool valid = true;
    for (int a = 0; a < 3; ++a)
    {
      valid = valid && std::fabs(tuple[a]) < 1e9 && std::fabs(tuple[3 + a]) < 1e9 &&
        tuple[a] == std::floor(tuple[a]) && tuple[3 + a] == std::floor(tuple[3 + a]) && tuple[a] <= tuple[3 + a];
    }
    for (int c = 0; c < components; ++c)
    {
      valid = valid && std::isfinite(tuple[6 + c]);
    }
    if (!valid)
    {
      vtkErrorMacro("Tile " << t << " of the input's TxkTiles is not an integer index box with a finite value.");
      return;
    }
  }

  std::string why;
  openvdb::math::Transform::Ptr transform;
  if (!txkvdb::TransformFromGeometry(geometry, &transform, &why))
  {
    vtkErrorMacro("The input cannot be written as an OpenVDB grid: " << why << ".");
    return;
  }
  const std::string gridName = this->GridName && *this->GridName
    ? std::string(this->GridName)
    : (arrayName.empty() ? std::string("density") : arrayName);

  txkvdb::EnsureInitialized();
  try
  {
    openvdb::GridBase::Ptr grid;
    std::string bad;
    bool ok = false;
    if (components == 1)
    {
      auto typed = openvdb::FloatGrid::create(static_cast<float>(background[0]));
      FillTiles(*typed, tiles);
      ok = Fill(*typed, bricks, this->Tolerance, &bad);
      grid = typed;
    }
    else
    {
      auto typed = openvdb::Vec3SGrid::create(openvdb::Vec3s(static_cast<float>(background[0]),
        static_cast<float>(background[1]), static_cast<float>(background[2])));
      FillTiles(*typed, tiles);
      ok = Fill(*typed, bricks, this->Tolerance, &bad);
      grid = typed;
    }
    if (!ok)
    {
      vtkErrorMacro("Cannot write '" << this->FileName << "': " << bad << ".");
      return;
    }
    grid->setTransform(transform);
    grid->setName(gridName);
    grid->addStatsMetadata();
    this->ActiveVoxelCount = static_cast<vtkIdType>(grid->activeVoxelCount());
    openvdb::io::File file(this->FileName);
    file.write({ grid });
    file.close();
    this->SetErrorCode(vtkErrorCode::NoError);
  }
  catch (const std::exception& e)
  {
    std::remove(this->FileName);
    this->ActiveVoxelCount = 0;
    vtkErrorMacro("Cannot write '" << this->FileName << "': " << e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}
