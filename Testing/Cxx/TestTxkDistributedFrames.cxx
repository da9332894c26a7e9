// What keeps the automatic frames of the texture maps the same on every piece of a distributed run
// that can be checked in one process: ghost cells (copies of another piece's cells) add no area,
// repeated global ids weigh once, an empty piece of a single-piece request is still an error, the
// rank reduction is the identity serially, and the 1-ring footprint of a piece asks for and then
// removes one ghost level. The MPI run itself is Testing/Python/TestTxkDistributed.py.
#include "TxkMessageCatcher.h"

#include "vtkTxkApplyTexture.h"
#include "vtkTxkPieceRequests.h"
#include "vtkTxkRankReduction.h"
#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToPlane.h"
#include "vtkTxkTextureMapToSphere.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkContourFilter.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRTAnalyticSource.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace
{

vtkSmartPointer<vtkPolyData> Ellipsoid()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkTransform> stretch;
  stretch->Translate(0.3, -0.2, 0.1);
  stretch->RotateZ(25.0);
  stretch->Scale(1.0, 0.6, 2.5); // a tall shape, so the cylinder axis is well defined
  vtkNew<vtkTransformPolyDataFilter> transform;
  transform->SetInputConnection(sphere->GetOutputPort());
  transform->SetTransform(stretch);
  transform->Update();
  return transform->GetOutput();
}

// The ellipsoid plus a small blob of cells inside it, off its axes, flagged as ghosts (another piece's cells) or
// not. Inside, so that its points change no extent: only its area could move the frame.
vtkSmartPointer<vtkPolyData> WithBlob(vtkPolyData* mesh, bool flagged)
{
  vtkNew<vtkSphereSource> blob;
  // 0.6 up the long axis and 0.25 out along the widest axis (of semi-axis 0.44 at that height)
  blob->SetCenter(0.5266, -0.0943, 0.7);
  blob->SetRadius(0.15);
  blob->Update();
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(mesh);
  append->AddInputData(blob->GetOutput());
  append->Update();
  vtkSmartPointer<vtkPolyData> result = append->GetOutput();
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(result->GetNumberOfCells());
  for (vtkIdType c = 0; c < result->GetNumberOfCells(); ++c)
  {
    const bool isBlob = c >= mesh->GetNumberOfCells();
    ghosts->SetValue(c, flagged && isBlob ? vtkDataSetAttributes::DUPLICATECELL : 0);
  }
  result->GetCellData()->AddArray(ghosts);
  return result;
}

// Largest |difference| of the texture coordinates of the first count points (seams off, so the
// points keep their ids).
double MaxDifference(vtkDataSet* a, vtkDataSet* b, vtkIdType count)
{
  vtkDataArray* ta = a->GetPointData()->GetTCoords();
  vtkDataArray* tb = b->GetPointData()->GetTCoords();
  double worst = 0.0;
  for (vtkIdType id = 0; id < count; ++id)
  {
    for (int c = 0; c < 2; ++c)
    {
      worst = std::max(worst, std::abs(ta->GetComponent(id, c) - tb->GetComponent(id, c)));
    }
  }
  return worst;
}

template <typename Filter, typename Setup>
double GhostEffect(bool flagged, const Setup& setup)
{
  const auto mesh = Ellipsoid();
  vtkNew<Filter> alone, together;
  for (Filter* f : { alone.Get(), together.Get() })
  {
    setup(f);
    f->SetOutputPrecision(Filter::DOUBLE_PRECISION);
  }
  alone->SetInputData(mesh);
  together->SetInputData(WithBlob(mesh, flagged));
  alone->Update();
  together->Update();
  return MaxDifference(alone->GetOutput(), together->GetOutput(), mesh->GetNumberOfPoints());
}

} // namespace

TEST(DistributedFrames, GhostCellsAddNoAreaToTheSphereCentre)
{
  auto setup = [](vtkTxkTextureMapToSphere* f) {
    f->SetAutomaticCenter(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID);
    f->SetSeamMode(vtkTxkTextureMapToSphere::NO_SPLIT);
  };
  EXPECT_LT(GhostEffect<vtkTxkTextureMapToSphere>(true, setup), 1e-12);
  // The same blob without the ghost flag moves the centre: the check above can see a bias.
  EXPECT_GT(GhostEffect<vtkTxkTextureMapToSphere>(false, setup), 1e-3);
}

TEST(DistributedFrames, GhostCellsAddNoAreaToTheCylinderFrame)
{
  auto setup = [](vtkTxkTextureMapToCylinder* f) {
    f->SetAutomaticFrame(1);
    f->SetSeamMode(vtkTxkTextureMapToCylinder::NO_SPLIT);
  };
  EXPECT_LT(GhostEffect<vtkTxkTextureMapToCylinder>(true, setup), 1e-12);
  EXPECT_GT(GhostEffect<vtkTxkTextureMapToCylinder>(false, setup), 1e-3);
}

TEST(DistributedFrames, GhostCellsAddNoAreaToThePlaneFit)
{
  auto setup = [](vtkTxkTextureMapToPlane* f) { f->SetPlaneMode(vtkTxkTextureMapToPlane::LEAST_SQUARES); };
  EXPECT_LT(GhostEffect<vtkTxkTextureMapToPlane>(true, setup), 1e-12);
  EXPECT_GT(GhostEffect<vtkTxkTextureMapToPlane>(false, setup), 1e-3);
}

TEST(DistributedFrames, SerialRankReductionIsTheIdentity)
{
  const vtkTxk::RankReduction serial = vtkTxk::RankReduction::ForRequest(nullptr);
  EXPECT_FALSE(serial.IsDistributed());
  EXPECT_EQ(serial.NumberOfRanks(), 1);
  EXPECT_EQ(serial.LocalRank(), 0);
  double values[3] = { 1.5, -2.0, 1e300 };
  serial.Sum(values, 3);
  serial.Min(values, 3);
  serial.Max(values, 3);
  EXPECT_EQ(values[0], 1.5);
  EXPECT_EQ(values[1], -2.0);
  EXPECT_EQ(values[2], 1e300);
  double bounds[6] = { 0, 1, 2, 3, 4, 5 };
  serial.MergeBounds(bounds);
  EXPECT_EQ(bounds[3], 3.0);
  EXPECT_TRUE(serial.Any(true));
  EXPECT_FALSE(serial.Any(false));
  const std::vector<double> all = serial.GatherAll(values, 3);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[1], -2.0);
  EXPECT_FALSE(vtkTxk::RankReduction::ForController(nullptr).IsDistributed());
}

TEST(DistributedFrames, AnEmptyInputOfASerialRunIsStillAnError)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputData(empty);
  TxkMessageCatcher catcher;
  map->Update();
  EXPECT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_EQ(map->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(DistributedFrames, RepeatedGlobalIdsAreMarkedAfterTheirFirstOccurrence)
{
  const vtkTxk::RankReduction serial;
  const std::vector<unsigned char> marks = serial.MarkRepeatedIds({ 5, 3, 5, 7, 3, 5 });
  EXPECT_EQ(marks, (std::vector<unsigned char>{ 0, 0, 1, 0, 1, 1 }));
  EXPECT_TRUE(serial.MarkRepeatedIds({}).empty());
  const std::vector<unsigned char> extremes = serial.MarkRepeatedIds(
    { std::numeric_limits<long long>::max(), -1, std::numeric_limits<long long>::max() });
  EXPECT_EQ(extremes, (std::vector<unsigned char>{ 0, 0, 1 }));
}

namespace
{
// A cloud of vertices (no 2D cells: point-weighted moments), with copies of its first points
// appended (as a neighbouring piece's shared points would be) and, optionally, global ids that
// give every copy its original's id.
vtkSmartPointer<vtkPolyData> CloudWithCopies(vtkIdType copies, bool globalIds)
{
  const auto mesh = Ellipsoid();
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalIds");
  vtkNew<vtkCellArray> verts;
  for (vtkIdType k = 0; k < n + copies; ++k)
  {
    const vtkIdType source = k < n ? k : k - n;
    points->InsertNextPoint(mesh->GetPoint(source));
    ids->InsertNextValue(100 + source);
    verts->InsertNextCell(1, &k);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  if (globalIds)
  {
    cloud->GetPointData()->SetGlobalIds(ids);
  }
  return cloud;
}

double CopiesEffectOnTheCentroid(bool globalIds)
{
  vtkNew<vtkTxkTextureMapToSphere> alone, withCopies;
  for (vtkTxkTextureMapToSphere* f : { alone.Get(), withCopies.Get() })
  {
    f->SetAutomaticCenter(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID);
    f->SetSeamMode(vtkTxkTextureMapToSphere::NO_SPLIT);
    f->SetOutputPrecision(vtkTxkTextureMapToSphere::DOUBLE_PRECISION);
  }
  const auto original = CloudWithCopies(0, globalIds);
  alone->SetInputData(original);
  withCopies->SetInputData(CloudWithCopies(200, globalIds));
  alone->Update();
  withCopies->Update();
  return MaxDifference(alone->GetOutput(), withCopies->GetOutput(), original->GetNumberOfPoints());
}
} // namespace

TEST(DistributedFrames, PointsSharingAGlobalIdWeighOnce)
{
  EXPECT_LT(CopiesEffectOnTheCentroid(true), 1e-12);
  // Without global ids the 200 copies pull the centroid: the check above can see a bias.
  EXPECT_GT(CopiesEffectOnTheCentroid(false), 1e-3);
}

TEST(DistributedFrames, NeighbourGhostLevelIsAskedForOnlyForOnePieceOfSeveral)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkNew<vtkInformation> in, out;
  out->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  out->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  EXPECT_FALSE(vtkTxk::RequestNeighbourGhostLevel(in, out));
  EXPECT_FALSE(in->Has(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()));
  EXPECT_FALSE(vtkTxk::IsPieceOfSeveral(nullptr));
  out->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), 3);
  EXPECT_TRUE(vtkTxk::RequestNeighbourGhostLevel(in, out));
  EXPECT_EQ(in->Get(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()), 1);
  out->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 2);
  EXPECT_TRUE(vtkTxk::RequestNeighbourGhostLevel(in, out));
  EXPECT_EQ(in->Get(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()), 3);
  EXPECT_FALSE(vtkTxk::RequestNeighbourGhostLevel(nullptr, out));
}

namespace
{
// Two triangles sharing an edge; the second (and its one point of its own) belongs to another
// piece, flagged as a ghost cell and ghost point. Field data to check that it stays.
vtkSmartPointer<vtkPolyData> TriangleWithGhostNeighbour()
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(1, 1, 0);
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 1, 3, 2 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  mesh->SetPolys(polys);
  vtkNew<vtkUnsignedCharArray> cellGhosts, pointGhosts;
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  cellGhosts->InsertNextValue(0);
  cellGhosts->InsertNextValue(vtkDataSetAttributes::DUPLICATECELL);
  pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (unsigned char v : { 0, 0, 0, static_cast<int>(vtkDataSetAttributes::DUPLICATEPOINT) })
  {
    pointGhosts->InsertNextValue(v);
  }
  mesh->GetCellData()->AddArray(cellGhosts);
  mesh->GetPointData()->AddArray(pointGhosts);
  vtkNew<vtkFloatArray> note;
  note->SetName("Note");
  note->InsertNextValue(42.0f);
  mesh->GetFieldData()->AddArray(note);
  return mesh;
}

vtkSmartPointer<vtkInformation> Request(int pieces, int ghostLevels)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  auto info = vtkSmartPointer<vtkInformation>::New();
  info->Set(Pipeline::UPDATE_PIECE_NUMBER(), 0);
  info->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), pieces);
  info->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghostLevels);
  return info;
}
} // namespace

TEST(DistributedFrames, NeighbourGhostLevelIsRemovedWhenNoneWasAskedFor)
{
  auto stripped = TriangleWithGhostNeighbour();
  vtkTxk::RemoveNeighbourGhostLevel(stripped, Request(2, 0));
  EXPECT_EQ(stripped->GetNumberOfCells(), 1);
  EXPECT_EQ(stripped->GetNumberOfPoints(), 3);
  EXPECT_EQ(stripped->GetCellGhostArray(), nullptr);
  EXPECT_EQ(stripped->GetPointGhostArray(), nullptr);
  EXPECT_NE(stripped->GetFieldData()->GetArray("Note"), nullptr);

  // Asked for ghost levels: every ghost cell stays, marked. One piece: nothing was added.
  for (const auto& request : { Request(2, 1), Request(1, 0) })
  {
    auto kept = TriangleWithGhostNeighbour();
    vtkTxk::RemoveNeighbourGhostLevel(kept, request);
    EXPECT_EQ(kept->GetNumberOfCells(), 2);
    EXPECT_NE(kept->GetCellGhostArray(), nullptr);
  }
  // Structured data keeps its extent.
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 1);
  vtkTxk::RemoveNeighbourGhostLevel(image, Request(2, 0));
  EXPECT_EQ(image->GetNumberOfPoints(), 9);
}

namespace
{
// Colours of vtkTxkApplyTexture's 1-ring footprint over a contour of vtkRTAnalyticSource, for
// piece `piece` of `pieces`, keyed by point position. The texture coordinates come from an
// explicit plane (no automatic parameter, which one process could not reduce across pieces).
std::map<std::array<double, 3>, std::array<float, 3>> RingColours(
  int piece, int pieces, vtkIdType* cells, bool* ghostArrays)
{
  vtkNew<vtkRTAnalyticSource> source;
  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(source->GetOutputPort());
  contour->SetValue(0, 157.0);
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputConnection(contour->GetOutputPort());
  map->SetOrigin(-10, -10, 0);
  map->SetAxisI(20, 0, 0);
  map->SetAxisJ(0, 20, 0);
  vtkNew<vtkImageData> checker;
  checker->SetDimensions(64, 64, 1);
  checker->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* texels = static_cast<unsigned char*>(checker->GetScalarPointer());
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      const unsigned char v = ((x / 4 + y / 4) % 2) ? 230 : 20;
      texels[3 * (64 * y + x)] = v;
      texels[3 * (64 * y + x) + 1] = static_cast<unsigned char>(255 - v);
      texels[3 * (64 * y + x) + 2] = static_cast<unsigned char>(4 * x);
    }
  }
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputConnection(map->GetOutputPort());
  apply->SetTextureData(checker);
  apply->SetFilterMethod(vtkTxkApplyTexture::TRILINEAR);
  apply->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_MESH);
  apply->SetSampleSpacing(2.0);
  apply->UpdatePiece(piece, pieces, 0);
  vtkDataSet* out = apply->GetOutput();
  *cells = out->GetNumberOfCells();
  *ghostArrays = out->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()) ||
    out->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  vtkDataArray* colours = out->GetPointData()->GetArray("TextureColor");
  std::map<std::array<double, 3>, std::array<float, 3>> table;
  for (vtkIdType p = 0; colours && p < out->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    out->GetPoint(p, x.data());
    table[x] = { static_cast<float>(colours->GetComponent(p, 0)),
      static_cast<float>(colours->GetComponent(p, 1)), static_cast<float>(colours->GetComponent(p, 2)) };
  }
  return table;
}
} // namespace

TEST(DistributedFrames, RingFootprintsOfPiecesMatchTheWholeSurface)
{
  vtkIdType wholeCells = 0;
  bool ghostArrays = false;
  const auto whole = RingColours(0, 1, &wholeCells, &ghostArrays);
  ASSERT_GT(whole.size(), 1000u);
  vtkIdType pieceCells = 0;
  for (int piece = 0; piece < 2; ++piece)
  {
    vtkIdType cells = 0;
    const auto part = RingColours(piece, 2, &cells, &ghostArrays);
    pieceCells += cells;
    EXPECT_FALSE(ghostArrays) << "piece " << piece << " still has ghost arrays";
    double worst = 0.0;
    std::size_t matched = 0;
    for (const auto& entry : part)
    {
      const auto found = whole.find(entry.first);
      if (found == whole.end())
      {
        continue;
      }
      ++matched;
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, static_cast<double>(std::abs(entry.second[c] - found->second[c])));
      }
    }
    EXPECT_EQ(matched, part.size()) << "piece " << piece << " has points the whole surface has not";
    EXPECT_EQ(worst, 0.0) << "piece " << piece;
  }
  // The ghost cells the pieces asked for are gone again: together they are the whole surface.
  EXPECT_EQ(pieceCells, wholeCells);
}
