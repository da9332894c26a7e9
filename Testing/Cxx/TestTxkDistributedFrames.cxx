// What keeps the automatic frames of the texture maps the same on every piece of a distributed run
// that can be checked in one process: ghost cells (copies of another piece's cells) add no area,
// an empty piece of a single-piece request is still an error, and the rank reduction is the
// identity serially. The MPI run itself is Testing/Python/TestTxkDistributed.py.
#include "TxkMessageCatcher.h"

#include "vtkTxkRankReduction.h"
#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToPlane.h"
#include "vtkTxkTextureMapToSphere.h"

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
