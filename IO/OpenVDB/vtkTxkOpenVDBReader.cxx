#include "vtkTxkOpenVDBReader.h"

#include "vtkTxkOpenVDBCommon.h"
#include "vtkTxkOpenVDBLayout.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <openvdb/io/File.h>
#include <openvdb/tools/Dense.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>
#include <sys/stat.h>

vtkStandardNewMacro(vtkTxkOpenVDBReader);

namespace
{
bool IsRegularFile(const char* path, long long* size)
{
  struct stat info;
  if (stat(path, &info) != 0 || !S_ISREG(info.st_mode))
  {
    return false;
  }
  *size = static_cast<long long>(info.st_size);
  return true;
}

// OpenVDB's message, made printable and short: a corrupt file can put kilobytes of garbage into it.
std::string Describe(const std::exception& e)
{
  std::string text;
  bool space = false;
  for (const char* c = e.what(); *c && text.size() < 200; ++c)
  {
    const unsigned char u = static_cast<unsigned char>(*c);
    if (u == ' ' || u == '\t' || u == '\n' || u == '\r')
    {
      space = true;
      continue;
    }
    if (space && !text.empty())
    {
      text += ' ';
    }
    space = false;
    text += (u >= 32 && u < 127) ? *c : '?';
  }
  return text;
}

bool IsReadableType(const std::string& type)
{
  return type == "float" || type == "double" || type == "vec3s";
}

int VTKTypeOf(const std::string& type)
{
  return type == "double" ? VTK_DOUBLE : VTK_FLOAT;
}

int ComponentsOf(const std::string& type)
{
  return type == "vec3s" ? 3 : 1;
}

std::string ArrayNameFor(const std::string& gridName)
{
  return gridName.empty() ? std::string("Scalars") : gridName;
}

// The components of a grid value, as doubles.
void Components(float v, double* out) { out[0] = v; }
void Components(double v, double* out) { out[0] = v; }
void Components(const openvdb::Vec3s& v, double* out)
{
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}

template <typename GridT>
using ScalarOf = typename openvdb::VecTraits<typename GridT::ValueType>::ElementType;

// A point array of `tuples` grid values; nullptr when its memory cannot be allocated. The memory
// is allocated here rather than by SetNumberOfTuples, which reports a failure itself and then
// throws std::bad_alloc (aborts in debug builds).
template <typename GridT>
vtkSmartPointer<vtkDataArray> NewArray(vtkIdType tuples, const std::string& name)
{
  using Element = ScalarOf<GridT>;
  using ArrayT = typename std::conditional<std::is_same<Element, double>::value, vtkDoubleArray,
    vtkFloatArray>::type;
  constexpr int components = openvdb::VecTraits<typename GridT::ValueType>::Size;
  if (static_cast<std::size_t>(tuples) > std::numeric_limits<std::size_t>::max() / (components * sizeof(Element)))
  {
    return nullptr; // more bytes than size_t counts
  }
  const std::size_t values = static_cast<std::size_t>(tuples) * components;
  auto* memory = static_cast<Element*>(std::malloc(std::max<std::size_t>(values, 1) * sizeof(Element)));
  if (!memory)
  {
    return nullptr;
  }
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetNumberOfComponents(components);
  array->SetArray(memory, static_cast<vtkIdType>(values), 0, ArrayT::VTK_DATA_ARRAY_FREE);
  array->SetName(name.c_str());
  return array;
}

template <typename GridT>
typename GridT::ValueType* ValuesOf(vtkDataArray* array)
{
  // float, double and Vec3s are laid out as 1 or 3 contiguous scalars, as the VTK array holds them.
  return reinterpret_cast<typename GridT::ValueType*>(array->GetVoidPointer(0));
}

template <typename GridT>
vtkSmartPointer<vtkDoubleArray> BackgroundArray(const GridT& grid)
{
  const int n = openvdb::VecTraits<typename GridT::ValueType>::Size;
  double value[3] = { 0.0, 0.0, 0.0 };
  Components(grid.background(), value);
  vtkNew<vtkDoubleArray> background;
  background->SetName("TxkBackground");
  background->SetNumberOfComponents(n);
  background->SetNumberOfTuples(1);
  background->SetTypedTuple(0, value);
  return background.GetPointer();
}

// Loads every leaf node's values that delayed loading left in the file, each in its own try; when
// one cannot be read (a corrupt file), throws the lowest failed leaf's error once the grid is safe
// to destroy. OpenVDB 10's LeafBuffer::doLoad has then already put the new value array where the
// file record was, while the buffer still says out of core: destroying that leaf would delete the
// array as the record (heap corruption, found by corrupted files). Such a buffer is swapped for a
// fresh one and deliberately never destroyed (a leak of one leaf per failure), so the grid can go.
template <typename GridT>
void LoadLeafValues(GridT& grid)
{
  using LeafT = typename GridT::TreeType::LeafNodeType;
  using BufferT = typename LeafT::Buffer;
  std::vector<LeafT*> leaves;
  grid.tree().getNodes(leaves);
  // The failures, by leaf index (a successful read, the common case, stores nothing per leaf).
  std::map<std::size_t, std::string> failures;
  std::mutex failuresMutex;
  std::atomic<bool> failed(false); // the first failure stops the loading: the rest stay in the file
  vtkSMPTools::For(0, static_cast<vtkIdType>(leaves.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end && !failed; ++i)
    {
      std::string failure;
      try
      {
        leaves[i]->buffer().data(); // loads the values
        continue;
      }
      catch (const std::exception& e)
      {
        failure = Describe(e);
      }
      catch (...)
      {
        failure = "an unknown error";
      }
      failed = true;
      const std::lock_guard<std::mutex> lock(failuresMutex);
      failures.emplace(static_cast<std::size_t>(i), failure);
    }
  });
  for (const auto& entry : failures)
  {
    auto* broken = new BufferT;
    broken->swap(leaves[entry.first]->buffer()); // `broken` now holds the bad state: never deleted
  }
  if (!failures.empty())
  {
    throw std::runtime_error(failures.begin()->second);
  }
}

// The index box of an extent (inclusive, in the grid's index space).
openvdb::CoordBBox IndexBoxOf(const int extent[6])
{
  return openvdb::CoordBBox(openvdb::Coord(extent[0], extent[2], extent[4]),
    openvdb::Coord(extent[1], extent[3], extent[5]));
}

// The number of points of a non-empty extent, or -1 when vtkIdType cannot count them (OpenVDB's
// CoordBBox::volume() wraps around instead: 2^22 x 2^21 x 2^21 voxels gives 0).
vtkIdType PointCountOf(const int extent[6])
{
  long long count = 1;
  for (int a = 0; a < 3; ++a)
  {
    const long long size = static_cast<long long>(extent[2 * a + 1]) - extent[2 * a] + 1; // <= 2^32
    if (size > std::numeric_limits<vtkIdType>::max() / count)
    {
      return -1;
    }
    count *= size;
  }
  return static_cast<vtkIdType>(count);
}

// The voxels of `extent` (inclusive, in the grid's index space), `count` of them, into a new point
// array, background where the grid holds nothing; nullptr when the array cannot be allocated.
// VTK's x-fastest order is OpenVDB's LayoutXYZ.
template <typename GridT>
vtkSmartPointer<vtkDataArray> CopyExtent(
  const GridT& grid, const int extent[6], vtkIdType count, const std::string& name)
{
  auto array = NewArray<GridT>(count, name);
  if (!array)
  {
    return nullptr;
  }
  openvdb::tools::Dense<typename GridT::ValueType, openvdb::tools::LayoutXYZ> dense(
    IndexBoxOf(extent), ValuesOf<GridT>(array));
  openvdb::tools::copyToDense(grid, dense);
  return array;
}

void AddCount(vtkFieldData* fieldData, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> count;
  count->SetName(name);
  count->InsertNextValue(value);
  fieldData->AddArray(count);
}

void AddName(vtkFieldData* fieldData, const std::string& gridName)
{
  vtkNew<vtkStringArray> name;
  name->SetName("TxkGridName");
  name->InsertNextValue(gridName);
  fieldData->AddArray(name);
}

vtkSmartPointer<vtkImageData> NewBrick(const txkvdb::ImageGeometry& geometry, const int extent[6])
{
  auto brick = vtkSmartPointer<vtkImageData>::New();
  brick->SetOrigin(geometry.Origin);
  brick->SetSpacing(geometry.Spacing);
  brick->SetDirectionMatrix(geometry.Direction);
  brick->SetExtent(const_cast<int*>(extent));
  return brick;
}

bool Overlaps(const openvdb::CoordBBox& box, const int region[6])
{
  return box.max().x() >= region[0] && box.min().x() <= region[1] && box.max().y() >= region[2] &&
    box.min().y() <= region[3] && box.max().z() >= region[4] && box.min().z() <= region[5];
}

// One 8^3 brick per leaf node holding an active voxel and per 8^3 block of an active tile.
template <typename GridT>
void CopyBricks(const GridT& grid, const txkvdb::ImageGeometry& geometry, const std::string& name,
  const int* region, int piece, int numberOfPieces, vtkMultiBlockDataSet* output, vtkIdType* voxelsCopied)
{
  using TreeT = typename GridT::TreeType;
  using LeafT = typename TreeT::LeafNodeType;
  constexpr int Dim = LeafT::DIM;
  std::vector<vtkSmartPointer<vtkImageData>> bricks;
  const auto addBrick = [&](const openvdb::Coord& origin, const LeafT* leaf,
                          const typename GridT::ValueType& tileValue) {
    const int extent[6] = { origin.x(), origin.x() + Dim - 1, origin.y(), origin.y() + Dim - 1,
      origin.z(), origin.z() + Dim - 1 };
    auto brick = NewBrick(geometry, extent);
    auto array = NewArray<GridT>(Dim * Dim * Dim, name);
    auto* values = ValuesOf<GridT>(array);
    vtkNew<vtkUnsignedCharArray> active;
    active->SetName("TxkActive");
    active->SetNumberOfTuples(Dim * Dim * Dim);
    for (int k = 0; k < Dim; ++k)
    {
      for (int j = 0; j < Dim; ++j)
      {
        for (int i = 0; i < Dim; ++i)
        {
          // A leaf stores z fastest; VTK stores x fastest.
          const auto offset = LeafT::coordToOffset(origin.offsetBy(i, j, k));
          values[i + Dim * (j + Dim * k)] = leaf ? leaf->getValue(offset) : tileValue;
          active->SetValue(i + Dim * (j + Dim * k), leaf ? leaf->isValueOn(offset) : 1);
        }
      }
    }
    brick->GetPointData()->SetScalars(array);
    brick->GetPointData()->AddArray(active);
    bricks.push_back(brick);
  };
  for (auto leaf = grid.tree().cbeginLeaf(); leaf; ++leaf)
  {
    if (leaf->onVoxelCount() > 0 && (!region || Overlaps(leaf->getNodeBoundingBox(), region)))
    {
      addBrick(leaf->origin(), leaf.getLeaf(), grid.background());
    }
  }
  typename TreeT::ValueOnCIter tile = grid.tree().cbeginValueOn();
  tile.setMaxDepth(TreeT::ValueOnCIter::LEAF_DEPTH - 1); // tiles only, not the voxels of leaves
  for (; tile; ++tile)
  {
    openvdb::CoordBBox box;
    tile.getBoundingBox(box);
    for (int z = box.min().z(); z <= box.max().z(); z += Dim)
    {
      for (int y = box.min().y(); y <= box.max().y(); y += Dim)
      {
        for (int x = box.min().x(); x <= box.max().x(); x += Dim)
        {
          const openvdb::Coord origin(x, y, z);
          if (!region || Overlaps(openvdb::CoordBBox::createCube(origin, Dim), region))
          {
            addBrick(origin, nullptr, tile.getValue());
          }
        }
      }
    }
  }
  // Every piece has every block slot; piece p fills a contiguous share of them, the rest stay empty.
  const size_t count = bricks.size();
  output->SetNumberOfBlocks(static_cast<unsigned int>(count));
  size_t local = 0;
  for (size_t b = 0; b < count; ++b)
  {
    if (static_cast<int>(b * numberOfPieces / count) == piece)
    {
      output->SetBlock(static_cast<unsigned int>(b), bricks[b]);
      ++local;
    }
  }
  *voxelsCopied = static_cast<vtkIdType>(local) * Dim * Dim * Dim;
}

// The grid's inactive tiles whose value is not the background (the inside of a level set, at minus
// the background), as the double array "TxkTiles": per tile its index box (inclusive, 8-aligned)
// then its value. OpenVDB reads these values wherever no leaf is; the sparse form's bricks do not
// cover them, so the consumer gives the bricks under each tile its value.
template <typename GridT>
vtkSmartPointer<vtkDoubleArray> InactiveTiles(const GridT& grid, const int* region)
{
  using TreeT = typename GridT::TreeType;
  const int n = openvdb::VecTraits<typename GridT::ValueType>::Size;
  auto tiles = vtkSmartPointer<vtkDoubleArray>::New();
  tiles->SetName("TxkTiles");
  tiles->SetNumberOfComponents(6 + n);
  typename TreeT::ValueOffCIter tile = grid.tree().cbeginValueOff();
  tile.setMaxDepth(TreeT::ValueOffCIter::LEAF_DEPTH - 1); // tiles only, not the voxels of leaves
  for (; tile; ++tile)
  {
    if (tile.getValue() == grid.background())
    {
      continue;
    }
    openvdb::CoordBBox box;
    tile.getBoundingBox(box);
    if (region && !Overlaps(box, region))
    {
      continue;
    }
    double tuple[9] = { static_cast<double>(box.min().x()), static_cast<double>(box.min().y()),
      static_cast<double>(box.min().z()), static_cast<double>(box.max().x()),
      static_cast<double>(box.max().y()), static_cast<double>(box.max().z()), 0.0, 0.0, 0.0 };
    Components(tile.getValue(), tuple + 6);
    tiles->InsertNextTuple(tuple);
  }
  return tiles;
}

// The smallest box of whole leaf nodes (8^3, at multiples of 8) that holds the index box.
openvdb::CoordBBox LeafAlignedBoxOf(const int extent[6])
{
  const int mask = ~(openvdb::FloatTree::LeafNodeType::DIM - 1);
  const int lastInLeaf = openvdb::FloatTree::LeafNodeType::DIM - 1;
  return openvdb::CoordBBox(openvdb::Coord(extent[0] & mask, extent[2] & mask, extent[4] & mask),
    openvdb::Coord(extent[1] | lastInLeaf, extent[3] | lastInLeaf, extent[5] | lastInLeaf));
}
} // namespace

vtkTxkOpenVDBReader::vtkTxkOpenVDBReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
  this->GridNamesArray = vtkStringArray::New();
  this->GridNamesArray->SetName("GridNames");
}

vtkTxkOpenVDBReader::~vtkTxkOpenVDBReader()
{
  this->SetFileName(nullptr);
  this->SetGridName(nullptr);
  this->GridNamesArray->Delete();
}

void vtkTxkOpenVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(first grid)") << "\n";
  os << indent << "OutputMode: " << (this->OutputMode == Sparse ? "Sparse" : "Dense") << "\n";
  os << indent << "UseRegion: " << this->UseRegion << "\n";
  os << indent << "Region: " << this->Region[0] << " " << this->Region[1] << " " << this->Region[2]
     << " " << this->Region[3] << " " << this->Region[4] << " " << this->Region[5] << "\n";
  os << indent << "Grids: " << this->Grids.size() << "\n";
}

const char* vtkTxkOpenVDBReader::GetGridName(int index) const
{
  return index >= 0 && index < this->GetNumberOfGrids() ? this->Grids[index].Name.c_str() : "";
}

const char* vtkTxkOpenVDBReader::GetGridType(int index) const
{
  return index >= 0 && index < this->GetNumberOfGrids() ? this->Grids[index].Type.c_str() : "";
}

vtkIdType vtkTxkOpenVDBReader::GetGridActiveVoxelCount(int index) const
{
  return index >= 0 && index < this->GetNumberOfGrids()
    ? static_cast<vtkIdType>(this->Grids[index].ActiveVoxels)
    : -1;
}

vtkStringArray* vtkTxkOpenVDBReader::GetGridNames()
{
  return this->GridNamesArray;
}

int vtkTxkOpenVDBReader::CanReadFile(const char* fileName)
{
  long long size = 0;
  if (!fileName || !IsRegularFile(fileName, &size) || size < 8)
  {
    return 0;
  }
  std::ifstream in(fileName, std::ios::binary);
  std::int32_t magic = 0;
  in.read(reinterpret_cast<char*>(&magic), sizeof(magic));
  return in && magic == openvdb::OPENVDB_MAGIC ? 1 : 0;
}

int vtkTxkOpenVDBReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

int vtkTxkOpenVDBReader::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (this->OutputMode == Sparse)
  {
    if (!vtkMultiBlockDataSet::SafeDownCast(output))
    {
      vtkNew<vtkMultiBlockDataSet> blocks;
      outInfo->Set(vtkDataObject::DATA_OBJECT(), blocks);
    }
  }
  else if (!vtkImageData::SafeDownCast(output))
  {
    vtkNew<vtkImageData> image;
    outInfo->Set(vtkDataObject::DATA_OBJECT(), image);
  }
  return 1;
}

int vtkTxkOpenVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->HeaderValid = false;
  this->Grids.clear();
  this->GridNamesArray->Reset();
  this->ChosenGrid.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  const int emptyExtent[6] = { 0, -1, 0, -1, 0, -1 };
  std::copy(emptyExtent, emptyExtent + 6, this->WholeExtent);
  // An empty extent makes RequestData produce an empty output when the file cannot be used.
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), emptyExtent, 6);

  long long size = 0;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 1;
  }
  if (!IsRegularFile(this->FileName, &size))
  {
    vtkErrorMacro("Cannot read '" << this->FileName << "': no such file.");
    this->SetErrorCode(vtkErrorCode::FileNotFoundError);
    return 1;
  }
  if (size == 0)
  {
    vtkErrorMacro("Cannot read '" << this->FileName << "': the file is empty.");
    this->SetErrorCode(vtkErrorCode::PrematureEndOfFileError);
    return 1;
  }
  if (!this->CanReadFile(this->FileName))
  {
    vtkErrorMacro("Cannot read '" << this->FileName << "': it is not an OpenVDB file.");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return 1;
  }

  std::string layoutError;
  if (!txkvdb::CheckFileLayout(this->FileName, size, &layoutError))
  {
    vtkErrorMacro("Cannot read '" << this->FileName << "': " << layoutError << ".");
    this->SetErrorCode(vtkErrorCode::PrematureEndOfFileError);
    return 1;
  }

  txkvdb::EnsureInitialized();
  openvdb::GridPtrVecPtr grids;
  try
  {
    openvdb::io::File file(this->FileName);
    file.open(false);
    grids = file.readAllGridMetadata();
    file.close();
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot read '" << this->FileName << "' (the file may be truncated or corrupt): "
                                  << Describe(e));
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  if (!grids || grids->empty())
  {
    vtkErrorMacro("'" << this->FileName << "' holds no grid.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  openvdb::GridBase::ConstPtr chosen;
  std::string available;
  for (const openvdb::GridBase::Ptr& grid : *grids)
  {
    GridEntry entry;
    entry.Name = grid->getName();
    entry.Type = grid->valueType();
    if (auto count = grid->getMetadata<openvdb::Int64Metadata>(openvdb::GridBase::META_FILE_VOXEL_COUNT))
    {
      entry.ActiveVoxels = count->value();
    }
    this->Grids.push_back(entry);
    this->GridNamesArray->InsertNextValue(entry.Name);
    available += (available.empty() ? "'" : ", '") + entry.Name + "'";
    const bool wanted = this->GridName && *this->GridName ? entry.Name == this->GridName : !chosen;
    if (wanted && !chosen)
    {
      chosen = grid;
    }
  }
  if (!chosen)
  {
    vtkErrorMacro("'" << this->FileName << "' has no grid named '" << this->GridName
                      << "'; its grids are " << available << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  const std::string type = chosen->valueType();
  if (!IsReadableType(type))
  {
    vtkErrorMacro("Grid '" << chosen->getName() << "' of '" << this->FileName << "' holds " << type
                           << " values; the reader reads float, double and vec3s (Vec3f) grids.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  txkvdb::ImageGeometry geometry;
  std::string why;
  if (!txkvdb::GeometryFromTransform(chosen->constTransform(), &geometry, &why))
  {
    vtkErrorMacro("Grid '" << chosen->getName() << "' of '" << this->FileName << "' cannot be read: "
                           << why << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }

  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  if (this->UseRegion)
  {
    if (this->Region[0] > this->Region[1] || this->Region[2] > this->Region[3] ||
      this->Region[4] > this->Region[5])
    {
      vtkErrorMacro("The Region (" << this->Region[0] << ".." << this->Region[1] << ", "
                                   << this->Region[2] << ".." << this->Region[3] << ", "
                                   << this->Region[4] << ".." << this->Region[5] << ") is empty.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 1;
    }
    std::copy(this->Region, this->Region + 6, extent);
  }
  else
  {
    auto low = chosen->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MIN);
    auto high = chosen->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MAX);
    openvdb::CoordBBox box;
    if (low && high)
    {
      box = openvdb::CoordBBox(openvdb::Coord(low->value()), openvdb::Coord(high->value()));
    }
    else
    {
      // Files written without grid statistics: the topology tells.
      try
      {
        openvdb::io::File file(this->FileName);
        file.open(false);
        box = file.readGrid(chosen->getName())->evalActiveVoxelBoundingBox();
      }
      catch (const std::exception& e)
      {
        vtkErrorMacro("Cannot read grid '" << chosen->getName() << "' of '" << this->FileName
                                          << "' (the file may be truncated or corrupt): " << Describe(e));
        this->SetErrorCode(vtkErrorCode::PrematureEndOfFileError);
        return 1;
      }
    }
    if (!box.empty())
    {
      const int boxExtent[6] = { box.min().x(), box.max().x(), box.min().y(), box.max().y(),
        box.min().z(), box.max().z() };
      std::copy(boxExtent, boxExtent + 6, extent);
    }
  }

  this->ChosenGrid = chosen->getName();
  std::copy(extent, extent + 6, this->WholeExtent);
  this->HeaderValid = true;
  if (this->OutputMode == Dense)
  {
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    outInfo->Set(vtkDataObject::ORIGIN(), geometry.Origin, 3);
    outInfo->Set(vtkDataObject::SPACING(), geometry.Spacing, 3);
    outInfo->Set(vtkDataObject::DIRECTION(), geometry.Direction, 9);
    outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
    outInfo->Remove(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST());
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTKTypeOf(type), ComponentsOf(type));
  }
  else
  {
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    outInfo->Remove(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT());
    outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1); // pieces share out the bricks
  }
  return 1;
}

int vtkTxkOpenVDBReader::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1; // no inputs
}

int vtkTxkOpenVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  vtkImageData* image = vtkImageData::SafeDownCast(output);
  vtkMultiBlockDataSet* blocks = vtkMultiBlockDataSet::SafeDownCast(output);
  if (image)
  {
    image->Initialize();
  }
  if (blocks)
  {
    blocks->Initialize();
  }
  if (!this->HeaderValid || (!image && !blocks))
  {
    return 1; // RequestInformation reported the problem already
  }

  int extent[6];
  std::copy(this->WholeExtent, this->WholeExtent + 6, extent);
  if (image && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  }
  const bool emptyExtent = extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5];
  if (image && emptyExtent)
  {
    if (this->WholeExtent[0] > this->WholeExtent[1])
    {
      vtkWarningMacro("Grid '" << this->ChosenGrid << "' of '" << this->FileName
                               << "' has no active voxel; set a Region to read it densely.");
    }
    return 1;
  }

  // Checked before anything is read: OpenVDB's own count of a box wraps around past 2^64.
  const vtkIdType densePoints = image ? PointCountOf(extent) : 0;
  if (densePoints < 0)
  {
    vtkErrorMacro("Cannot read grid '" << this->ChosenGrid << "' of '" << this->FileName
                                       << "' densely: the extent (" << extent[0] << ".." << extent[1]
                                       << ", " << extent[2] << ".." << extent[3] << ", " << extent[4]
                                       << ".." << extent[5] << ") has more voxels than vtkIdType can "
                                       << "count; read it sparsely or set a Region.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return 1;
  }

  // The index box read: the requested extent (dense), the Region (sparse with UseRegion), or all.
  const int* box = image ? extent : (this->UseRegion ? this->Region : nullptr);
  openvdb::GridBase::Ptr grid;
  try
  {
    openvdb::io::File file(this->FileName);
    file.open(true); // delayed loading: a leaf node's values are read when first used
    grid = file.readGrid(this->ChosenGrid);
    file.close();
    if (box)
    {
      // Clipped in index space (OpenVDB's clip by a world box rounds the box's corners back and
      // can drop the last layer), to whole leaf nodes: the leaves outside go unread, and no leaf
      // needs its values yet. The exact clip follows once the values are loaded.
      grid->clip(LeafAlignedBoxOf(box));
    }
  }
  catch (const std::exception& e)
  {
    // The clip prunes, which loads the leaves inside the box without LoadLeafValues' care: a leaf
    // that failed there is left as LoadLeafValues describes, so the grid is never destroyed (its
    // memory is given up, once per failed read).
    if (grid)
    {
      static_cast<void>(new openvdb::GridBase::Ptr(std::move(grid))); // leaked on purpose
    }
    vtkErrorMacro("Cannot read grid '" << this->ChosenGrid << "' of '" << this->FileName
                                      << "' (the file may be truncated or corrupt): " << Describe(e));
    this->SetErrorCode(vtkErrorCode::PrematureEndOfFileError);
    return 1;
  }

  txkvdb::ImageGeometry geometry;
  std::string why;
  if (!grid || !txkvdb::GeometryFromTransform(grid->constTransform(), &geometry, &why))
  {
    vtkErrorMacro("Grid '" << this->ChosenGrid << "' of '" << this->FileName << "' changed since its "
                           << "information was read.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  const std::string name = ArrayNameFor(this->ChosenGrid);
  vtkIdType leafNodes = 0;
  vtkIdType voxelsCopied = 0;
  vtkSmartPointer<vtkDoubleArray> background;
  vtkSmartPointer<vtkDoubleArray> tiles;
  try
  {
    const auto read = [&](auto& typed) {
      leafNodes = static_cast<vtkIdType>(typed.tree().leafCount());
      LoadLeafValues(typed);
      if (box)
      {
        typed.clip(IndexBoxOf(box));
      }
      background = BackgroundArray(typed);
      if (image)
      {
        auto values = CopyExtent(typed, extent, densePoints, name);
        if (!values)
        {
          return false;
        }
        image->SetOrigin(geometry.Origin);
        image->SetSpacing(geometry.Spacing);
        image->SetDirectionMatrix(geometry.Direction);
        image->SetExtent(extent);
        voxelsCopied = values->GetNumberOfTuples();
        image->GetPointData()->SetScalars(values);
      }
      else
      {
        const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
          ? std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
          : 1;
        const int piece = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
          ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
          : 0;
        CopyBricks(typed, geometry, name, this->UseRegion ? this->Region : nullptr, piece, pieces,
          blocks, &voxelsCopied);
        tiles = InactiveTiles(typed, this->UseRegion ? this->Region : nullptr);
      }
      return true;
    };
    bool allocated = true;
    if (auto f = openvdb::GridBase::grid<openvdb::FloatGrid>(grid))
    {
      allocated = read(*f);
    }
    else if (auto d = openvdb::GridBase::grid<openvdb::DoubleGrid>(grid))
    {
      allocated = read(*d);
    }
    else if (auto v = openvdb::GridBase::grid<openvdb::Vec3SGrid>(grid))
    {
      allocated = read(*v);
    }
    else
    {
      vtkErrorMacro("Grid '" << this->ChosenGrid << "' of '" << this->FileName << "' holds "
                             << grid->valueType() << " values; the reader reads float, double and "
                             << "vec3s (Vec3f) grids.");
      this->SetErrorCode(vtkErrorCode::FileFormatError);
      return 1;
    }
    if (!allocated)
    {
      vtkErrorMacro("Cannot read grid '" << this->ChosenGrid << "' of '" << this->FileName
                                         << "' densely: the memory for its " << densePoints
                                         << " voxels cannot be allocated; read it sparsely or set "
                                         << "a smaller Region.");
      this->SetErrorCode(vtkErrorCode::UserError);
      return 1;
    }
  }
  catch (const std::exception& e)
  {
    // Delayed loading reads leaf data only now, so a truncated file can fail here.
    if (image)
    {
      image->Initialize();
    }
    if (blocks)
    {
      blocks->Initialize();
    }
    vtkErrorMacro("Cannot read the voxels of grid '" << this->ChosenGrid << "' of '" << this->FileName
                                                     << "' (the file may be truncated or corrupt): "
                                                     << Describe(e));
    this->SetErrorCode(vtkErrorCode::PrematureEndOfFileError);
    return 1;
  }

  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->AddArray(background);
  if (tiles)
  {
    fieldData->AddArray(tiles);
  }
  AddCount(fieldData, "TxkLeafNodesRead", leafNodes);
  AddCount(fieldData, "TxkVoxelsCopied", voxelsCopied);
  AddName(fieldData, this->ChosenGrid);
  return 1;
}
