// vtkTxkOpenVDBReader and vtkTxkOpenVDBWriter: dense and sparse round trips with awkward geometry
// (non-unit spacing, a rotated direction, an origin far from 0, negative extents, a 1-voxel grid,
// Vec3f), grid listing and choice, requested extents that read only what they need, and bad files.
// Test files are written into the test's temporary folder, by the writer or by OpenVDB directly.
#include "TxkFileBytes.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkOpenVDBReader.h"
#include "vtkTxkOpenVDBWriter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{

std::string TempPath(const std::string& name)
{
  return std::string(TEXKIT_TEST_TEMP_DIR) + "/openvdb-" + name;
}

long long FileSize(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  return in ? static_cast<long long>(in.tellg()) : -1;
}

// A value that differs at every voxel and is never 0 (the default background).
double Pattern(int i, int j, int k, int c = 0)
{
  return 1.0 + 0.25 * i - 0.125 * j + 0.0625 * k + 10.0 * c + 0.001 * ((i * 7 + j * 13 + k * 29) % 17);
}

// A rotation of 30 degrees about the axis (1, 2, 2)/3: no axis stays aligned with the world's.
void RotatedDirection(double direction[9])
{
  const double a[3] = { 1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0 };
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0), t = 1.0 - c;
  const double m[9] = { t * a[0] * a[0] + c, t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1],
    t * a[0] * a[1] + s * a[2], t * a[1] * a[1] + c, t * a[1] * a[2] - s * a[0],
    t * a[0] * a[2] - s * a[1], t * a[1] * a[2] + s * a[0], t * a[2] * a[2] + c };
  std::copy(m, m + 9, direction);
}

template <typename ArrayT = vtkFloatArray>
vtkSmartPointer<vtkImageData> MakeImage(const int extent[6], int components = 1)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  vtkNew<ArrayT> values;
  values->SetName("density");
  values->SetNumberOfComponents(components);
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkIdType id = 0;
  for (int k = extent[4]; k <= extent[5]; ++k)
    for (int j = extent[2]; j <= extent[3]; ++j)
      for (int i = extent[0]; i <= extent[1]; ++i, ++id)
        for (int c = 0; c < components; ++c)
          values->SetComponent(id, c, Pattern(i, j, k, c));
  image->GetPointData()->SetScalars(values);
  return image;
}

bool Write(vtkDataObject* data, const std::string& path, double tolerance = 0.0, double background = 0.0)
{
  vtkNew<vtkTxkOpenVDBWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetTolerance(tolerance);
  writer->SetBackground(background);
  return writer->Write() == 1 && writer->GetErrorCode() == vtkErrorCode::NoError;
}

vtkIdType Count(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? static_cast<vtkIdType>(array->GetComponent(0, 0)) : -1;
}

void ExpectSameGeometry(vtkImageData* a, vtkImageData* b, double tolerance)
{
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(a->GetOrigin()[c], b->GetOrigin()[c], tolerance * std::max(1.0, std::abs(a->GetOrigin()[c])));
    EXPECT_NEAR(a->GetSpacing()[c], b->GetSpacing()[c], tolerance * a->GetSpacing()[c]);
  }
  for (int c = 0; c < 9; ++c)
  {
    EXPECT_NEAR(a->GetDirectionMatrix()->GetData()[c], b->GetDirectionMatrix()->GetData()[c], tolerance);
  }
}

// Every point of `expected` has the same world position and the same values in `actual`.
void ExpectSameVoxels(vtkImageData* expected, vtkImageData* actual, double tolerance)
{
  ASSERT_EQ(expected->GetNumberOfPoints(), actual->GetNumberOfPoints());
  vtkDataArray* a = expected->GetPointData()->GetScalars();
  vtkDataArray* b = actual->GetPointData()->GetScalars();
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(a->GetNumberOfComponents(), b->GetNumberOfComponents());
  for (vtkIdType id = 0; id < a->GetNumberOfTuples(); ++id)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      ASSERT_NEAR(a->GetComponent(id, c), b->GetComponent(id, c), tolerance) << "point " << id;
    }
  }
}

using txktest::ReadFileBytes;
using txktest::WriteFileBytes;

// The largest difference between the image's first component over `extent` (its own, x fastest)
// and the Pattern written as floats.
double PatternMismatch(vtkImageData* image, const int extent[6])
{
  vtkDataArray* values = image->GetPointData()->GetScalars();
  vtkIdType id = 0;
  double mismatch = 0.0;
  for (int k = extent[4]; k <= extent[5]; ++k)
    for (int j = extent[2]; j <= extent[3]; ++j)
      for (int i = extent[0]; i <= extent[1]; ++i, ++id)
        mismatch = std::max(
          mismatch, std::abs(values->GetComponent(id, 0) - static_cast<float>(Pattern(i, j, k))));
  return mismatch;
}

// The reader, with the error it printed (exactly one expected) and its output.
struct FailedRead
{
  std::vector<std::string> Errors;
  vtkSmartPointer<vtkDataObject> Output;
  int ErrorCode = 0;
};

FailedRead ReadExpectingError(const std::string& path, const char* gridName = nullptr, int mode = 0)
{
  FailedRead result;
  TxkMessageCatcher catcher;
  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetGridName(gridName);
  reader->SetOutputMode(mode);
  reader->Update();
  result.Errors = catcher.Errors();
  result.Output = reader->GetOutputDataObject(0);
  result.ErrorCode = static_cast<int>(reader->GetErrorCode());
  return result;
}

void ExpectEmpty(vtkDataObject* output)
{
  ASSERT_NE(output, nullptr);
  if (auto image = vtkImageData::SafeDownCast(output))
  {
    EXPECT_EQ(image->GetNumberOfPoints(), 0);
    EXPECT_EQ(image->GetPointData()->GetNumberOfArrays(), 0);
  }
  else if (auto blocks = vtkMultiBlockDataSet::SafeDownCast(output))
  {
    EXPECT_EQ(blocks->GetNumberOfBlocks(), 0u);
  }
}

class OpenVDBTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite() { openvdb::initialize(); }
};

// A narrow-band level-set sphere (3 voxels of band) written to <name>.vdb and read back in the
// sparse form; the reader owns the blocks.
struct SparseLevelSet
{
  openvdb::FloatGrid::Ptr Grid;
  vtkNew<vtkTxkOpenVDBReader> Reader;
  vtkMultiBlockDataSet* Blocks = nullptr;
};

std::unique_ptr<SparseLevelSet> ReadSparseLevelSet(
  float radius, const openvdb::Vec3f& centre, float voxelSize, const std::string& name)
{
  auto read = std::make_unique<SparseLevelSet>();
  read->Grid = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(radius, centre, voxelSize, 3.0f);
  read->Grid->setName(name);
  const std::string path = TempPath(name + ".vdb");
  openvdb::io::File(path).write({ read->Grid });
  read->Reader->SetFileName(path.c_str());
  read->Reader->SetOutputModeToSparse();
  read->Reader->Update();
  read->Blocks = vtkMultiBlockDataSet::SafeDownCast(read->Reader->GetOutputDataObject(0));
  return read;
}

TEST_F(OpenVDBTest, DenseRoundTripKeepsGeometryAndValuesExactly)
{
  const int extent[6] = { -3, 8, 5, 14, 100, 108 }; // 12 x 10 x 9, starting away from 0
  auto image = MakeImage(extent);
  image->SetOrigin(1.0e6, -3.0e5, 42.0);
  image->SetSpacing(0.5, 2.0, 0.25);
  double direction[9];
  RotatedDirection(direction);
  image->SetDirectionMatrix(direction);
  const std::string path = TempPath("dense.vdb");
  ASSERT_TRUE(Write(image, path));

  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetNumberOfGrids(), 1);
  EXPECT_STREQ(reader->GetGridName(0), "density");
  EXPECT_STREQ(reader->GetGridType(0), "float");
  EXPECT_EQ(reader->GetGridActiveVoxelCount(0), image->GetNumberOfPoints());
  vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(output, nullptr);
  int outExtent[6];
  output->GetExtent(outExtent);
  for (int c = 0; c < 6; ++c)
  {
    EXPECT_EQ(outExtent[c], extent[c]);
  }
  ExpectSameGeometry(image, output, 1e-12);
  ExpectSameVoxels(image, output, 0.0);
  EXPECT_STREQ(output->GetPointData()->GetScalars()->GetName(), "density");
  EXPECT_EQ(output->GetPointData()->GetScalars()->GetDataType(), VTK_FLOAT);
  // The same voxel is at the same world position: a far origin loses no precision.
  double a[3], b[3];
  image->TransformIndexToPhysicalPoint(8, 14, 108, a);
  output->TransformIndexToPhysicalPoint(8, 14, 108, b);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(a[c], b[c], 1e-9);
  }
  EXPECT_EQ(Count(output, "TxkVoxelsCopied"), image->GetNumberOfPoints());
  ASSERT_NE(output->GetFieldData()->GetArray("TxkBackground"), nullptr);
  EXPECT_EQ(output->GetFieldData()->GetArray("TxkBackground")->GetComponent(0, 0), 0.0);
}

TEST_F(OpenVDBTest, TransformIsStoredAsOpenVDBSeesIt)
{
  const int extent[6] = { 0, 3, 0, 2, 0, 1 };
  auto image = MakeImage(extent);
  image->SetOrigin(10.0, 20.0, 30.0);
  image->SetSpacing(0.5, 2.0, 4.0);
  const std::string path = TempPath("transform.vdb");
  ASSERT_TRUE(Write(image, path));
  openvdb::io::File file(path);
  file.open();
  auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("density"));
  ASSERT_TRUE(grid);
  const openvdb::Vec3d world = grid->transform().indexToWorld(openvdb::Coord(3, 2, 1));
  EXPECT_DOUBLE_EQ(world.x(), 11.5);
  EXPECT_DOUBLE_EQ(world.y(), 24.0);
  EXPECT_DOUBLE_EQ(world.z(), 34.0);
  EXPECT_FLOAT_EQ(grid->tree().getValue(openvdb::Coord(3, 2, 1)), static_cast<float>(Pattern(3, 2, 1)));
  EXPECT_EQ(grid->activeVoxelCount(), 24u);
}

// Spacings and origins whose index-to-world rounding put an extent's last corner a hair inside the
// last voxel: a clip by the world box of the corners lost that layer (16 of these 56 cases).
TEST_F(OpenVDBTest, DenseAndRegionReadsKeepEveryLayerOfTheExtent)
{
  const int extent[6] = { 0, 11, 0, 10, 0, 9 };
  double rotation[9];
  RotatedDirection(rotation);
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const double origins[4][3] = { { 0, 0, 0 }, { 0.3, 0.7, -1.1 }, { 5, -2, 1 }, { 123.4, -55.5, 0.001 } };
  for (const double* direction : { identity, static_cast<const double*>(rotation) })
  {
    for (double spacing : { 0.1, 0.3, 0.7, 1.1, 0.01, 2.5, 0.17 })
    {
      for (const auto& origin : origins)
      {
        auto image = MakeImage(extent);
        image->SetSpacing(spacing, spacing, spacing);
        image->SetOrigin(origin[0], origin[1], origin[2]);
        image->SetDirectionMatrix(direction);
        const std::string path = TempPath("layers.vdb");
        ASSERT_TRUE(Write(image, path));
        std::ostringstream where;
        where << "spacing " << spacing << ", origin (" << origin[0] << ", " << origin[1] << ", "
              << origin[2] << ")" << (direction == identity ? "" : ", rotated");

        vtkNew<vtkTxkOpenVDBReader> dense;
        dense->SetFileName(path.c_str());
        dense->Update();
        vtkImageData* output = vtkImageData::SafeDownCast(dense->GetOutputDataObject(0));
        ASSERT_NE(output, nullptr);
        for (int c = 0; c < 6; ++c)
        {
          ASSERT_EQ(output->GetExtent()[c], extent[c]) << where.str();
        }
        ASSERT_EQ(PatternMismatch(output, extent), 0.0) << where.str();

        // A requested sub-extent that ends at the grid's last layer, and the Region of the whole box.
        const int lastLayers[6] = { 9, 11, 0, 10, 7, 9 };
        vtkNew<vtkTxkOpenVDBReader> part;
        part->SetFileName(path.c_str());
        part->UpdateExtent(lastLayers);
        ASSERT_EQ(PatternMismatch(vtkImageData::SafeDownCast(part->GetOutputDataObject(0)), lastLayers), 0.0)
          << where.str();

        vtkNew<vtkTxkOpenVDBReader> sparse;
        sparse->SetFileName(path.c_str());
        sparse->SetOutputModeToSparse();
        sparse->SetRegion(const_cast<int*>(extent));
        sparse->UseRegionOn();
        sparse->Update();
        auto blocks = vtkMultiBlockDataSet::SafeDownCast(sparse->GetOutputDataObject(0));
        ASSERT_NE(blocks, nullptr);
        double active = 0.0;
        for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
        {
          vtkDataArray* states =
            vtkImageData::SafeDownCast(blocks->GetBlock(b))->GetPointData()->GetArray("TxkActive");
          for (vtkIdType id = 0; id < states->GetNumberOfTuples(); ++id)
          {
            active += states->GetComponent(id, 0);
          }
        }
        ASSERT_EQ(active, image->GetNumberOfPoints()) << where.str();
      }
    }
  }
}

// An axis-aligned image's origin and spacing come back bit for bit, whatever the origin's size.
TEST_F(OpenVDBTest, AxisAlignedSpacingAndOriginComeBackExactly)
{
  const int extent[6] = { 0, 3, 0, 3, 0, 3 };
  const double cases[][6] = { { 0.3, 0.3, 0.3, 0.1, 0.2, 0.3 }, { 0.3, 0.3, 0.3, 5, -2, 1 },
    { 0.001, 0.001, 0.001, 1e6, 1e6, 1e6 }, { 0.001, 0.002, 0.003, -7.7, 1e5, 0.1 },
    { 1.0 / 3, 1.0 / 7, 1.0 / 9, 123.4, -55.5, 0.001 } };
  for (const auto& c : cases)
  {
    auto image = MakeImage(extent);
    image->SetSpacing(c[0], c[1], c[2]);
    image->SetOrigin(c[3], c[4], c[5]);
    const std::string path = TempPath("exact.vdb");
    ASSERT_TRUE(Write(image, path));
    vtkNew<vtkTxkOpenVDBReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    ASSERT_NE(output, nullptr);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(output->GetSpacing()[a], c[a]) << "spacing " << c[a] << " at origin " << c[3 + a];
      EXPECT_EQ(output->GetOrigin()[a], c[3 + a]);
    }
  }
}

TEST_F(OpenVDBTest, ToleranceMakesTheFileSparseAndErrorsStayWithinIt)
{
  const int extent[6] = { 0, 39, 0, 39, 0, 39 };
  vtkNew<vtkImageData> image;
  image->SetExtent(const_cast<int*>(extent));
  vtkNew<vtkShortArray> values; // any scalar type is accepted
  values->SetName("blob");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkIdType id = 0, big = 0;
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i, ++id)
      {
        const bool inside = (i - 20) * (i - 20) + (j - 20) * (j - 20) + (k - 20) * (k - 20) < 64;
        const short v = inside ? static_cast<short>(100 + i) : static_cast<short>((i + j + k) % 3 - 1);
        values->SetValue(id, v);
        big += inside ? 1 : 0;
      }
  image->GetPointData()->SetScalars(values);

  vtkNew<vtkTxkOpenVDBWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(TempPath("tolerance-0.vdb").c_str());
  ASSERT_EQ(writer->Write(), 1);
  const vtkIdType activeExact = writer->GetActiveVoxelCount();
  writer->SetFileName(TempPath("tolerance-1.vdb").c_str());
  writer->SetTolerance(1.0);
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(writer->GetActiveVoxelCount(), big); // only the blob differs from 0 by more than 1
  EXPECT_GT(activeExact, 2 * big);               // the +-1 noise was active without a tolerance
  EXPECT_LT(FileSize(TempPath("tolerance-1.vdb")) * 3, FileSize(TempPath("tolerance-0.vdb")));

  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(TempPath("tolerance-1.vdb").c_str());
  reader->SetUseRegion(true);
  reader->SetRegion(const_cast<int*>(extent));
  reader->Update();
  vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(output, nullptr);
  ASSERT_EQ(output->GetNumberOfPoints(), image->GetNumberOfPoints());
  double worst = 0.0;
  for (id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    worst = std::max(worst,
      std::abs(values->GetValue(id) - output->GetPointData()->GetScalars()->GetComponent(id, 0)));
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_EQ(worst, 1.0); // the noise really was dropped to the background

  // Without a region the dense output is the blob's active bounding box.
  reader->SetUseRegion(false);
  reader->Update();
  output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  int box[6];
  output->GetExtent(box);
  EXPECT_EQ(box[0], 13);
  EXPECT_EQ(box[1], 27);
}

TEST_F(OpenVDBTest, OneVoxelGrid)
{
  const int extent[6] = { 7, 7, -2, -2, 1000000, 1000000 };
  auto image = MakeImage(extent);
  image->SetSpacing(1e-3, 1e-3, 1e-3);
  const std::string path = TempPath("one-voxel.vdb");
  ASSERT_TRUE(Write(image, path));
  for (int mode : { 0, 1 })
  {
    vtkNew<vtkTxkOpenVDBReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetOutputMode(mode);
    reader->Update();
    if (mode == 0)
    {
      vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
      ASSERT_NE(output, nullptr);
      ASSERT_EQ(output->GetNumberOfPoints(), 1);
      EXPECT_EQ(output->GetExtent()[4], 1000000);
      EXPECT_FLOAT_EQ(output->GetPointData()->GetScalars()->GetComponent(0, 0),
        static_cast<float>(Pattern(7, -2, 1000000)));
    }
    else
    {
      auto blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
      ASSERT_NE(blocks, nullptr);
      ASSERT_EQ(blocks->GetNumberOfBlocks(), 1u);
      auto brick = vtkImageData::SafeDownCast(blocks->GetBlock(0));
      ASSERT_NE(brick, nullptr);
      const int* e = brick->GetExtent();
      EXPECT_EQ(e[0], 0);
      EXPECT_EQ(e[1], 7);
      EXPECT_EQ(e[2], -8);
      EXPECT_EQ(e[4], 1000000);
      double value = 0.0;
      int ijk[3] = { 7, -2, 1000000 };
      value = brick->GetPointData()->GetScalars()->GetComponent(brick->ComputePointId(ijk), 0);
      EXPECT_FLOAT_EQ(value, static_cast<float>(Pattern(7, -2, 1000000)));
      EXPECT_EQ(Count(blocks, "TxkVoxelsCopied"), 512);
    }
  }
}

TEST_F(OpenVDBTest, Vec3RoundTripFromDoubles)
{
  const int extent[6] = { 0, 4, 0, 3, 0, 2 };
  auto image = MakeImage<vtkDoubleArray>(extent, 3);
  image->SetSpacing(0.1, 0.2, 0.3);
  const std::string path = TempPath("vec3.vdb");
  ASSERT_TRUE(Write(image, path));
  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_STREQ(reader->GetGridType(0), "vec3s");
  vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(output, nullptr);
  EXPECT_EQ(output->GetPointData()->GetScalars()->GetNumberOfComponents(), 3);
  EXPECT_EQ(output->GetPointData()->GetScalars()->GetDataType(), VTK_FLOAT);
  ExpectSameVoxels(image, output, 1e-5); // doubles stored as floats
  EXPECT_EQ(output->GetFieldData()->GetArray("TxkBackground")->GetNumberOfComponents(), 3);
}

// A narrow-band level set (what OpenVDB files usually hold): sparse bricks, back and forth.
TEST_F(OpenVDBTest, SparseRoundTripOfALevelSet)
{
  const auto read = ReadSparseLevelSet(10.0f, openvdb::Vec3f(1.5f, -2.0f, 3.0f), 0.5f, "sphere");
  const openvdb::FloatGrid::Ptr& sphere = read->Grid;
  vtkMultiBlockDataSet* blocks = read->Blocks;
  ASSERT_NE(blocks, nullptr);
  EXPECT_EQ(blocks->GetNumberOfBlocks(), sphere->tree().leafCount());
  vtkDataArray* background = blocks->GetFieldData()->GetArray("TxkBackground");
  ASSERT_NE(background, nullptr);
  EXPECT_FLOAT_EQ(background->GetComponent(0, 0), sphere->background());
  std::set<std::vector<int>> starts;
  double mismatch = 0.0;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto brick = vtkImageData::SafeDownCast(blocks->GetBlock(b));
    ASSERT_NE(brick, nullptr);
    const int* e = brick->GetExtent();
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(((e[2 * a] % 8) + 8) % 8, 0);
      EXPECT_EQ(e[2 * a + 1] - e[2 * a], 7);
      EXPECT_DOUBLE_EQ(brick->GetSpacing()[a], 0.5);
      EXPECT_DOUBLE_EQ(brick->GetOrigin()[a], 0.0);
    }
    starts.insert({ e[0], e[2], e[4] });
    EXPECT_STREQ(brick->GetPointData()->GetScalars()->GetName(), "sphere");
    auto accessor = sphere->getConstAccessor();
    for (int k = e[4]; k <= e[5]; ++k)
      for (int j = e[2]; j <= e[3]; ++j)
        for (int i = e[0]; i <= e[1]; ++i)
        {
          int ijk[3] = { i, j, k };
          const double v = brick->GetPointData()->GetScalars()->GetComponent(brick->ComputePointId(ijk), 0);
          mismatch = std::max(mismatch, std::abs(v - accessor.getValue(openvdb::Coord(i, j, k))));
        }
  }
  EXPECT_EQ(starts.size(), blocks->GetNumberOfBlocks()); // disjoint bricks
  EXPECT_EQ(mismatch, 0.0);

  // The sparse form written back gives the same active voxels and values.
  const std::string back = TempPath("sphere-back.vdb");
  ASSERT_TRUE(Write(blocks, back, 0.0, 123.0)); // TxkBackground overrides the Background property
  openvdb::io::File file(back);
  file.open();
  auto again = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("sphere"));
  ASSERT_TRUE(again);
  EXPECT_FLOAT_EQ(again->background(), sphere->background());
  EXPECT_EQ(again->activeVoxelCount(), sphere->activeVoxelCount());
  EXPECT_EQ(again->tree().leafCount(), sphere->tree().leafCount());
  for (auto it = sphere->cbeginValueOn(); it; ++it)
  {
    ASSERT_EQ(again->tree().getValue(it.getCoord()), *it);
  }
  EXPECT_DOUBLE_EQ(again->voxelSize().x(), 0.5);
  // Inactive values too, inside (the TxkTiles, at -background) and out: every voxel reads the same.
  openvdb::CoordBBox box = sphere->evalActiveVoxelBoundingBox();
  box.expand(4);
  std::size_t inside = 0, differ = 0;
  for (auto ijk = box.begin(); ijk; ++ijk)
  {
    const float v = sphere->tree().getValue(*ijk);
    differ += again->tree().getValue(*ijk) != v;
    inside += v == -sphere->background();
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(inside, 1000u);
}

// The inside of a level set is made of inactive tiles at -background, not leaves: the sparse form
// lists them in "TxkTiles", so bricks + tiles + background give every voxel the value OpenVDB reads.
TEST_F(OpenVDBTest, SparseFormListsTheInactiveTilesInsideALevelSet)
{
  const auto read = ReadSparseLevelSet(24.0f, openvdb::Vec3f(0.3f, -1.0f, 2.0f), 1.0f, "ball");
  const openvdb::FloatGrid::Ptr& sphere = read->Grid;
  vtkMultiBlockDataSet* blocks = read->Blocks;
  ASSERT_NE(blocks, nullptr);
  vtkDataArray* tiles = blocks->GetFieldData()->GetArray("TxkTiles");
  ASSERT_NE(tiles, nullptr);
  ASSERT_EQ(tiles->GetNumberOfComponents(), 7);
  ASSERT_GT(tiles->GetNumberOfTuples(), 0);
  const float background = sphere->background();
  // What the sparse form says each voxel holds.
  std::map<std::vector<int>, vtkImageData*> brickAt;
  int lo[3] = { 1 << 30, 1 << 30, 1 << 30 }, hi[3] = { -(1 << 30), -(1 << 30), -(1 << 30) };
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto brick = vtkImageData::SafeDownCast(blocks->GetBlock(b));
    const int* e = brick->GetExtent();
    brickAt[{ e[0], e[2], e[4] }] = brick;
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], e[2 * a]);
      hi[a] = std::max(hi[a], e[2 * a + 1]);
    }
  }
  for (vtkIdType t = 0; t < tiles->GetNumberOfTuples(); ++t)
  {
    EXPECT_EQ(tiles->GetComponent(t, 6), -background) << t;
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(std::fmod(tiles->GetComponent(t, a), 8.0), 0.0);
      EXPECT_EQ(std::fmod(tiles->GetComponent(t, 3 + a) + 1.0, 8.0), 0.0);
    }
  }
  const auto fromSparseForm = [&](int i, int j, int k) -> double {
    const auto floor8 = [](int v) { return v >= 0 ? v / 8 * 8 : -((-v + 7) / 8 * 8); };
    const auto found = brickAt.find({ floor8(i), floor8(j), floor8(k) });
    if (found != brickAt.end())
    {
      int ijk[3] = { i, j, k };
      return found->second->GetPointData()->GetScalars()->GetComponent(found->second->ComputePointId(ijk), 0);
    }
    for (vtkIdType t = 0; t < tiles->GetNumberOfTuples(); ++t)
    {
      const double* box = tiles->GetTuple(t);
      if (i >= box[0] && i <= box[3] && j >= box[1] && j <= box[4] && k >= box[2] && k <= box[5])
      {
        return box[6];
      }
    }
    return background;
  };
  auto accessor = sphere->getConstAccessor();
  std::size_t mismatches = 0, inside = 0;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        const float expected = accessor.getValue(openvdb::Coord(i, j, k));
        mismatches += fromSparseForm(i, j, k) != expected;
        inside += expected == -background;
      }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(inside, 20000u); // the ball's inside, about 4/3 pi 21^3 voxels
}

// In parallel, each piece fills its own share of the brick slots; together they are the whole grid.
TEST_F(OpenVDBTest, PiecesShareOutTheBricks)
{
  auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
    8.0f, openvdb::Vec3f(0.0f), 1.0f, 3.0f);
  sphere->setName("sphere");
  const std::string path = TempPath("pieces.vdb");
  openvdb::io::File(path).write({ sphere });
  const unsigned int total = static_cast<unsigned int>(sphere->tree().leafCount());
  std::vector<int> owner(total, -1);
  vtkIdType voxels = 0;
  for (int piece = 0; piece < 3; ++piece)
  {
    vtkNew<vtkTxkOpenVDBReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetOutputModeToSparse();
    reader->UpdatePiece(piece, 3, 0);
    auto blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
    ASSERT_NE(blocks, nullptr);
    ASSERT_EQ(blocks->GetNumberOfBlocks(), total);
    unsigned int local = 0;
    for (unsigned int b = 0; b < total; ++b)
    {
      if (blocks->GetBlock(b))
      {
        EXPECT_EQ(owner[b], -1) << "brick " << b << " is in two pieces";
        owner[b] = piece;
        ++local;
      }
    }
    EXPECT_GT(local, total / 4);
    voxels += Count(blocks, "TxkVoxelsCopied");
  }
  EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0);
  EXPECT_EQ(voxels, static_cast<vtkIdType>(total) * 512);
}

TEST_F(OpenVDBTest, ActiveTilesBecomeBricks)
{
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("fog");
  // Filling a whole aligned 128^3 box makes one active tile of the upper internal node, no leaf.
  grid->tree().fill(openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(127)), 2.0f, true);
  grid->tree().prune();
  ASSERT_EQ(grid->tree().leafCount(), 0u); // a tile, no leaf
  const std::string path = TempPath("tile.vdb");
  openvdb::io::File(path).write({ grid });
  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetOutputModeToSparse();
  reader->SetUseRegion(true);
  reader->SetRegion(0, 15, 0, 7, 0, 7); // the region keeps 2 of the tile's 4096 bricks
  reader->Update();
  auto blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(blocks, nullptr);
  ASSERT_EQ(blocks->GetNumberOfBlocks(), 2u);
  auto brick = vtkImageData::SafeDownCast(blocks->GetBlock(1));
  EXPECT_EQ(brick->GetPointData()->GetScalars()->GetRange()[0], 2.0);
  EXPECT_EQ(brick->GetPointData()->GetScalars()->GetRange()[1], 2.0);
  // Dense, the tile is read as its value.
  reader->SetOutputModeToDense();
  reader->SetRegion(120, 130, 0, 0, 0, 0);
  reader->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(0, 0), 2.0);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetComponent(10, 0), 0.0); // outside: background
}

TEST_F(OpenVDBTest, ListsGridsAndReadsTheChosenOne)
{
  auto density = openvdb::FloatGrid::create(0.0f);
  density->setName("density");
  density->tree().setValue(openvdb::Coord(1, 2, 3), 5.0f);
  auto temperature = openvdb::DoubleGrid::create(-1.0);
  temperature->setName("temperature");
  temperature->tree().setValue(openvdb::Coord(0, 0, 0), 300.25);
  temperature->tree().setValue(openvdb::Coord(3, 0, 0), 301.5);
  auto labels = openvdb::Int32Grid::create(0);
  labels->setName("labels");
  labels->tree().setValue(openvdb::Coord(0, 0, 0), 7);
  auto mask = openvdb::BoolGrid::create(false);
  mask->setName("mask");
  mask->tree().setValue(openvdb::Coord(0, 0, 0), true);
  const std::string path = TempPath("grids.vdb");
  openvdb::io::File(path).write({ density, temperature, labels, mask });

  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  // OpenVDB lists a file's grids by name.
  ASSERT_EQ(reader->GetNumberOfGrids(), 4);
  const char* names[4] = { "density", "labels", "mask", "temperature" };
  const char* types[4] = { "float", "int32", "bool", "double" };
  const vtkIdType counts[4] = { 1, 1, 1, 2 };
  ASSERT_EQ(reader->GetGridNames()->GetNumberOfValues(), 4);
  for (int g = 0; g < 4; ++g)
  {
    EXPECT_STREQ(reader->GetGridName(g), names[g]);
    EXPECT_STREQ(reader->GetGridType(g), types[g]);
    EXPECT_EQ(reader->GetGridActiveVoxelCount(g), counts[g]);
    EXPECT_EQ(reader->GetGridNames()->GetValue(g), names[g]);
  }
  EXPECT_STREQ(reader->GetGridName(4), "");
  EXPECT_EQ(reader->GetGridActiveVoxelCount(-1), -1);

  reader->Update(); // the first grid by default
  vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_EQ(output->GetNumberOfPoints(), 1);
  EXPECT_EQ(output->GetPointData()->GetScalars()->GetComponent(0, 0), 5.0);

  reader->SetGridName("temperature");
  reader->Update();
  output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_EQ(output->GetNumberOfPoints(), 4);
  EXPECT_EQ(output->GetPointData()->GetScalars()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(output->GetPointData()->GetScalars()->GetComponent(0, 0), 300.25);
  EXPECT_EQ(output->GetPointData()->GetScalars()->GetComponent(1, 0), -1.0); // background
  EXPECT_EQ(output->GetPointData()->GetScalars()->GetComponent(3, 0), 301.5);

  for (const char* wrong : { "labels", "mask", "pressure" })
  {
    for (int mode : { 0, 1 })
    {
      FailedRead failed = ReadExpectingError(path, wrong, mode);
      ASSERT_EQ(failed.Errors.size(), 1u) << wrong;
      EXPECT_NE(failed.Errors[0].find(wrong), std::string::npos) << failed.Errors[0];
      ExpectEmpty(failed.Output);
    }
  }
}

// A request for one octant reads only that octant's leaf nodes and copies only its voxels.
TEST_F(OpenVDBTest, RequestedExtentReadsOnlyThatExtent)
{
  const int extent[6] = { 0, 63, 0, 63, 0, 63 };
  auto image = MakeImage(extent);
  const std::string path = TempPath("octants.vdb");
  ASSERT_TRUE(Write(image, path));

  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* whole = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  EXPECT_EQ(Count(whole, "TxkLeafNodesRead"), 512);
  EXPECT_EQ(Count(whole, "TxkVoxelsCopied"), 64 * 64 * 64);

  // A new reader: the first one's output already covers the octant, so it would not read again.
  const int octant[6] = { 32, 63, 0, 31, 32, 63 };
  vtkNew<vtkTxkOpenVDBReader> partReader;
  partReader->SetFileName(path.c_str());
  partReader->UpdateInformation();
  int advertised[6];
  partReader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), advertised);
  EXPECT_EQ(advertised[1], 63);
  EXPECT_EQ(advertised[5], 63);
  partReader->UpdateExtent(octant);
  vtkImageData* part = vtkImageData::SafeDownCast(partReader->GetOutputDataObject(0));
  ASSERT_NE(part, nullptr);
  for (int c = 0; c < 6; ++c)
  {
    EXPECT_EQ(part->GetExtent()[c], octant[c]);
  }
  EXPECT_EQ(Count(part, "TxkVoxelsCopied"), 32 * 32 * 32);
  EXPECT_EQ(Count(part, "TxkLeafNodesRead"), 64); // 4^3 of the 8^3 leaf nodes
  EXPECT_EQ(PatternMismatch(part, octant), 0.0);
}

// A file whose delayed-load table (each leaf's flags and compressed size, kept in the grid's
// metadata) is shorter than its tree, as in corrupt files: OpenVDB 10 aborted the process reading
// it (an assert). The table is rewritten for the first leaf only, in its own first bytes; the rest
// is then skipped as unknown trailing bytes, so the grid itself is intact. The reader must not
// trust the table: it reads the grid, whole and in part, as written.
TEST_F(OpenVDBTest, ADelayedLoadTableShorterThanTheTreeIsNotTrusted)
{
  const int extent[6] = { 0, 15, 0, 15, 0, 7 }; // 4 leaf nodes: a table small enough to stay raw
  auto image = MakeImage(extent);
  const std::string good = TempPath("full-table.vdb");
  ASSERT_TRUE(Write(image, good));
  std::vector<char> bytes = ReadFileBytes(good);
  // After "__delayedload" and the value's byte count: the leaf count, the mask's compressed
  // bytes (0: raw), a mask byte per leaf, the sizes' compressed bytes (0: raw), a size per leaf.
  const std::string type = "__delayedload";
  const auto at = std::search(bytes.begin(), bytes.end(), type.begin(), type.end());
  ASSERT_NE(at, bytes.end());
  const std::size_t table = static_cast<std::size_t>(at - bytes.begin()) + type.size() + 4;
  std::uint32_t count = 0, maskBytes = 0, sizeBytes = 0;
  ASSERT_LT(table + 8, bytes.size());
  std::memcpy(&count, &bytes[table], 4);
  std::memcpy(&maskBytes, &bytes[table + 4], 4);
  ASSERT_EQ(count, 4u) << "one entry per leaf node";
  ASSERT_EQ(maskBytes, 0u) << "a compressed table would need compressing again";
  const std::size_t sizes = table + 8 + count;
  ASSERT_LT(sizes + 4 + 8 * count, bytes.size());
  std::memcpy(&sizeBytes, &bytes[sizes], 4);
  ASSERT_EQ(sizeBytes, 0u);
  std::vector<char> first(bytes.begin() + static_cast<std::ptrdiff_t>(sizes + 4),
    bytes.begin() + static_cast<std::ptrdiff_t>(sizes + 12));
  const std::uint32_t one = 1, zero = 0;
  std::memcpy(&bytes[table], &one, 4);                // one leaf
  std::memcpy(&bytes[table + 9], &zero, 4);           // after its mask byte: raw sizes
  std::memcpy(&bytes[table + 13], first.data(), 8);   // its size
  const std::string cut = TempPath("short-table.vdb");
  WriteFileBytes(cut, bytes);

  TxkMessageCatcher catcher;
  vtkNew<vtkTxkOpenVDBReader> reader;
  reader->SetFileName(cut.c_str());
  reader->Update();
  vtkImageData* whole = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(whole, nullptr);
  EXPECT_EQ(Count(whole, "TxkLeafNodesRead"), 4);
  ExpectSameVoxels(image, whole, 0.0);

  // Part of it: the leaves outside are skipped in the stream, where the table would have been used.
  const int octant[6] = { 8, 15, 0, 7, 0, 7 };
  vtkNew<vtkTxkOpenVDBReader> partReader;
  partReader->SetFileName(cut.c_str());
  partReader->UpdateInformation();
  partReader->UpdateExtent(octant);
  vtkImageData* part = vtkImageData::SafeDownCast(partReader->GetOutputDataObject(0));
  ASSERT_NE(part, nullptr);
  EXPECT_EQ(Count(part, "TxkLeafNodesRead"), 1);
  EXPECT_EQ(PatternMismatch(part, octant), 0.0);
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
}

TEST_F(OpenVDBTest, NonAffineTransformIsRefused)
{
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("frustum");
  grid->tree().setValue(openvdb::Coord(1, 1, 1), 1.0f);
  grid->setTransform(openvdb::math::Transform::createFrustumTransform(
    openvdb::BBoxd(openvdb::Vec3d(0), openvdb::Vec3d(10)), 0.5, 5.0, 1.0));
  const std::string path = TempPath("frustum.vdb");
  openvdb::io::File(path).write({ grid });
  FailedRead failed = ReadExpectingError(path);
  ASSERT_EQ(failed.Errors.size(), 1u);
  EXPECT_NE(failed.Errors[0].find("not affine"), std::string::npos) << failed.Errors[0];
  ExpectEmpty(failed.Output);
}

// Two active voxels at opposite corners of a huge box (a small file): the dense read of the box is
// refused with one error when vtkIdType cannot count its voxels (2^64 of them wrapped OpenVDB's
// count to 0 and crashed in copyToDense) or when their memory cannot be allocated (2^62 bytes,
// beyond any address space, or 2^61 Vec3f voxels, more bytes than size_t counts); the sparse read
// still gives the two voxels' bricks.
TEST_F(OpenVDBTest, DenseReadsOfBoxesTooLargeToHoldGiveOneError)
{
  struct HugeBox
  {
    const char* Name;
    openvdb::Coord Low, High;
    const char* Why;
    bool Vector = false;
  };
  const HugeBox boxes[] = {
    { "wrap64.vdb", { 0, 0, 0 }, { (1 << 22) - 1, (1 << 21) - 1, (1 << 21) - 1 }, "vtkIdType" },
    { "cube2e9.vdb", openvdb::Coord(-1000000000), openvdb::Coord(1000000000), "vtkIdType" },
    { "unallocatable.vdb", { -(1 << 19), -(1 << 19), -(1 << 19) },
      { (1 << 19) - 1, (1 << 19) - 1, (1 << 19) - 1 }, "cannot be allocated" },
    { "uncountable-bytes.vdb", { 0, 0, 0 }, { (1 << 21) - 1, (1 << 20) - 1, (1 << 20) - 1 },
      "cannot be allocated", true },
  };
  for (const HugeBox& box : boxes)
  {
    openvdb::GridBase::Ptr grid;
    if (box.Vector)
    {
      auto vectors = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
      vectors->tree().setValueOn(box.Low, openvdb::Vec3s(1.0f));
      vectors->tree().setValueOn(box.High, openvdb::Vec3s(2.0f));
      grid = vectors;
    }
    else
    {
      auto scalars = openvdb::FloatGrid::create(0.0f);
      scalars->tree().setValueOn(box.Low, 1.0f);
      scalars->tree().setValueOn(box.High, 2.0f);
      grid = scalars;
    }
    grid->setName("corners");
    const std::string path = TempPath(box.Name);
    openvdb::io::File(path).write({ grid });

    FailedRead failed = ReadExpectingError(path);
    ASSERT_EQ(failed.Errors.size(), 1u) << box.Name;
    EXPECT_NE(failed.Errors[0].find(box.Why), std::string::npos) << failed.Errors[0];
    EXPECT_EQ(failed.ErrorCode, vtkErrorCode::UserError) << box.Name;
    ExpectEmpty(failed.Output);

    vtkNew<vtkTxkOpenVDBReader> sparse;
    sparse->SetFileName(path.c_str());
    sparse->SetOutputModeToSparse();
    sparse->Update();
    auto blocks = vtkMultiBlockDataSet::SafeDownCast(sparse->GetOutputDataObject(0));
    ASSERT_NE(blocks, nullptr);
    EXPECT_EQ(blocks->GetNumberOfBlocks(), 2u) << box.Name;
  }
}

TEST_F(OpenVDBTest, BadFilesGiveOneErrorAndAnEmptyOutput)
{
  // A good file to damage.
  auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
    20.0f, openvdb::Vec3f(0.0f), 0.5f, 3.0f);
  sphere->setName("sphere");
  const std::string good = TempPath("good.vdb");
  openvdb::io::File(good).write({ sphere });
  const std::vector<char> bytes = ReadFileBytes(good);
  ASSERT_GT(bytes.size(), 10000u);
  std::vector<std::pair<std::string, std::vector<char>>> cases;
  cases.push_back({ "empty.vdb", {} });
  cases.push_back({ "garbage.vdb", std::vector<char>(4096, 'x') });
  cases.push_back({ "truncated-header.vdb", std::vector<char>(bytes.begin(), bytes.begin() + 20) });
  cases.push_back(
    { "truncated-half.vdb", std::vector<char>(bytes.begin(), bytes.begin() + bytes.size() / 2) });
  cases.push_back({ "truncated-end.vdb", std::vector<char>(bytes.begin(), bytes.end() - 100) });
  std::vector<char> corrupt = bytes;
  for (size_t b = 300; b < corrupt.size(); b += 7)
  {
    corrupt[b] = static_cast<char>(corrupt[b] ^ 0x5a);
  }
  cases.push_back({ "corrupt.vdb", corrupt });
  // Bytes changed in a leaf node's compressed values, its size intact: the grid reads, and the
  // leaf's values fail only when loaded (delayed loading): in the sparse read's loading, and in the
  // dense read's clip to the extent, which prunes and so loads the leaves inside. OpenVDB 10 then
  // left that leaf to corrupt the heap when the grid went (found by corrupted files, in both
  // reads); reads of it below repeat, in both modes, to make that show.
  std::vector<char> corruptLeaf = bytes;
  for (auto b = corruptLeaf.end() - 2000; b != corruptLeaf.end() - 1992; ++b)
  {
    *b = static_cast<char>(*b ^ 0x5a);
  }
  cases.push_back({ "corrupt-leaf.vdb", corruptLeaf });
  // A dense grid (every leaf stored) whose last leaf's compressed chunk claims 2^40 bytes: the grid
  // reads (delayed loading only seeks past the chunk), and loading that leaf throws bad_alloc, in
  // the dense read's clip to its extent (the clip prunes, which loads the leaves inside). OpenVDB
  // 10 had then left the leaf to crash the process when the grid went (found by damaged files).
  const int denseExtent[6] = { 0, 23, 0, 23, 0, 23 };
  const std::string denseGood = TempPath("dense-good.vdb");
  ASSERT_TRUE(Write(MakeImage(denseExtent), denseGood));
  std::vector<char> hugeLeaf = ReadFileBytes(denseGood);
  {
    // A blosc chunk: its size (int64), then blosc's header: format version 2, three bytes, the
    // uncompressed size (int32, 512 floats for a whole leaf) and the compressed size (int32, the
    // chunk's size again).
    auto at = [&hugeLeaf](std::size_t p, auto value) {
      std::memcpy(&value, hugeLeaf.data() + p, sizeof value);
      return value;
    };
    std::size_t lastChunk = 0;
    for (std::size_t p = 0; p + 24 <= hugeLeaf.size(); ++p)
    {
      const auto size = at(p, std::int64_t{ 0 });
      if (size > 16 && size < 4096 && hugeLeaf[p + 8] == 2 && at(p + 12, std::int32_t{ 0 }) == 2048 &&
        at(p + 20, std::int32_t{ 0 }) == size)
      {
        lastChunk = p;
      }
    }
    ASSERT_GT(lastChunk, 0u) << "no blosc chunk of a whole leaf found";
    const std::int64_t huge = std::int64_t{ 1 } << 40;
    std::memcpy(hugeLeaf.data() + lastChunk, &huge, sizeof huge);
  }
  cases.push_back({ "huge-leaf-chunk.vdb", hugeLeaf });
  // The sphere's voxel size (the map's scale, right after its type name) zeroed: OpenVDB reads
  // the map, then throws when asked for its affine form (found by damaged files: it escaped the
  // reader and ended the process).
  std::vector<char> singular = bytes;
  const std::string map = "UniformScaleMap";
  const auto mapAt = std::search(singular.begin(), singular.end(), map.begin(), map.end());
  ASSERT_NE(mapAt, singular.end());
  std::fill(mapAt + static_cast<std::ptrdiff_t>(map.size()),
    mapAt + static_cast<std::ptrdiff_t>(map.size() + 3 * sizeof(double)), '\0');
  cases.push_back({ "singular-transform.vdb", singular });
  for (const auto& c : cases)
  {
    WriteFileBytes(TempPath(c.first), c.second);
  }
  cases.push_back({ "missing.vdb", {} });
  std::remove(TempPath("missing.vdb").c_str());

  for (const auto& c : cases)
  {
    const bool leaf = c.first == "corrupt-leaf.vdb" || c.first == "huge-leaf-chunk.vdb";
    for (int mode : leaf ? std::vector<int>{ 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1 }
                         : std::vector<int>{ 0, 1 })
    {
      FailedRead failed = ReadExpectingError(TempPath(c.first), nullptr, mode);
      ASSERT_EQ(failed.Errors.size(), 1u) << c.first << " mode " << mode << ":\n"
                                          << [&]() {
                                               std::string all;
                                               for (const auto& e : failed.Errors)
                                                 all += e + "\n";
                                               return all;
                                             }();
      EXPECT_NE(failed.Errors[0].find(c.first), std::string::npos) << failed.Errors[0];
      if (c.first.rfind("truncated", 0) == 0)
      {
        // Found from the file's layout, before OpenVDB reads past the end.
        EXPECT_NE(failed.Errors[0].find("the file is truncated"), std::string::npos)
          << failed.Errors[0];
      }
      if (leaf && mode == 1)
      {
        EXPECT_NE(failed.Errors[0].find("Cannot read the voxels"), std::string::npos) << failed.Errors[0];
      }
      if (c.first == "huge-leaf-chunk.vdb" && mode == 0)
      {
        // In the clip, before the leaves are loaded one by one.
        EXPECT_NE(failed.Errors[0].find("Cannot read grid 'density' of"), std::string::npos)
          << failed.Errors[0];
      }
      EXPECT_NE(failed.ErrorCode, 0) << c.first;
      ExpectEmpty(failed.Output);
    }
  }
}

TEST_F(OpenVDBTest, WriterRefusesWhatAGridCannotHold)
{
  const int extent[6] = { 0, 2, 0, 2, 0, 2 };
  const std::string path = TempPath("refused.vdb");
  const auto expectOneError = [&](vtkDataObject* input, const char* words) {
    std::remove(path.c_str());
    TxkMessageCatcher catcher;
    vtkNew<vtkTxkOpenVDBWriter> writer;
    writer->SetInputData(input);
    writer->SetFileName(path.c_str());
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_NE(writer->GetErrorCode(), 0ul);
    ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
    EXPECT_NE(catcher.Errors()[0].find(words), std::string::npos) << catcher.Errors()[0];
    EXPECT_EQ(FileSize(path), -1) << "nothing may be written";
  };
  auto withNaN = MakeImage(extent);
  withNaN->GetPointData()->GetScalars()->SetComponent(13, 0, std::nan(""));
  expectOneError(withNaN, "(1, 1, 1)");
  auto twoComponents = MakeImage(extent, 2);
  expectOneError(twoComponents, "2 components");
  vtkNew<vtkImageData> noArray;
  noArray->SetExtent(const_cast<int*>(extent));
  expectOneError(noArray, "no point data array");
  vtkNew<vtkMultiBlockDataSet> mixed;
  auto first = MakeImage(extent);
  auto second = MakeImage(extent);
  second->SetSpacing(2.0, 1.0, 1.0);
  mixed->SetBlock(0, first);
  mixed->SetBlock(1, second);
  expectOneError(mixed, "not of one grid");
  // Voxels too small for an OpenVDB transform (it refuses a voxel volume under about 3e-15),
  // 10 microns in metres, axis-aligned and rotated: OpenVDB's exception ended the process.
  auto tiny = MakeImage(extent);
  tiny->SetSpacing(1e-5, 1e-5, 1e-5);
  expectOneError(tiny, "larger units");
  auto tinyRotated = MakeImage(extent);
  tinyRotated->SetSpacing(1e-5, 1e-5, 1e-5);
  double direction[9];
  RotatedDirection(direction);
  tinyRotated->SetDirectionMatrix(direction);
  expectOneError(tinyRotated, "larger units");

  // A folder that does not exist: one error, from the writer.
  TxkMessageCatcher catcher;
  vtkNew<vtkTxkOpenVDBWriter> writer;
  writer->SetInputData(first);
  writer->SetFileName((TempPath("no-such-folder") + "/x.vdb").c_str());
  EXPECT_EQ(writer->Write(), 0);
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find("no-such-folder"), std::string::npos) << catcher.Errors()[0];
  EXPECT_NE(writer->GetErrorCode(), 0ul);
}

} // namespace
