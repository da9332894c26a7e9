// The sphere and cylinder maps on small float meshes at UTM-like coordinates (a tank 10 m across at
// x = 5e5, y = 4e6). Float spacing there is 0.25 to 0.5, and the on-axis tolerance for float points
// (16 float roundings of the coordinates, about 15) put every point on the axis: u was 0
// everywhere, without a word. Such meshes are mapped with the axis test relative to each point's
// offset from the centre (the two-stage map's intermediate cylinder and sphere test their hits so),
// and a warning says why.
#include "TxkMessageCatcher.h"
#include "TxkPeriodicChecks.h"

#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToSphere.h"
#include "vtkTxkTwoStageTextureMap.h"

#include "vtkCylinderSource.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
using namespace txktest;

const double Site[3] = { 500000.0, 4000000.0, 100.0 };

// Every point's u against theta of the point as stored (float, read as double) about the frame,
// except the points on the axis up to double rounding; returns how many were compared.
int ExpectUFollowsTheta(vtkDataSet* out, const ReferenceFrame& frame)
{
  vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
  EXPECT_NE(tcoords, nullptr);
  if (!tcoords)
  {
    return 0;
  }
  int compared = 0;
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    double p[3], local[3];
    out->GetPoint(id, p);
    frame.Local(p, local);
    if (std::hypot(local[0], local[1]) <= 1e-9 * std::abs(local[2]))
    {
      continue; // a pole or a cap centre
    }
    EXPECT_LE(PeriodicDistance(tcoords->GetComponent(id, 0), frame.Theta(p) / (2.0 * Pi), 1.0), 1e-6)
      << "point " << id;
    ++compared;
  }
  return compared;
}

void ExpectOneWarningAboutPrecision(const TxkMessageCatcher& catcher)
{
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  ASSERT_EQ(catcher.Warnings().size(), 1u);
  EXPECT_NE(catcher.Warnings()[0].find("too small for the precision of its float points"),
    std::string::npos)
    << catcher.Warnings()[0];
}

// A float sphere of radius 10 about the site, 24 x 13 points (24 x 11 off the poles).
vtkSmartPointer<vtkSphereSource> FloatSphereAtSite()
{
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetCenter(Site[0], Site[1], Site[2]);
  sphere->SetRadius(10.0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(13);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
  return sphere;
}

TEST(TxkAxisMapsFarFromTheOrigin, SmallFloatSphereAtUtmCoordinates)
{
  const vtkSmartPointer<vtkSphereSource> sphere = FloatSphereAtSite();
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputConnection(sphere->GetOutputPort());
  map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  map->SetCenter(Site[0], Site[1], Site[2]);
  map->SetPolarAxis(0, 0, 1);
  map->SetReferenceDirection(1, 0, 0);
  map->SetSeamMode(vtkTxkTextureMapToSphere::NO_SPLIT);
  TxkMessageCatcher catcher;
  map->Update();
  ExpectOneWarningAboutPrecision(catcher);
  const double axis[3] = { 0, 0, 1 }, reference[3] = { 1, 0, 0 };
  const int compared = ExpectUFollowsTheta(map->GetOutput(), ReferenceFrame(Site, axis, reference));
  EXPECT_EQ(compared, 24 * 11); // every point but the two poles
}

TEST(TxkAxisMapsFarFromTheOrigin, SmallFloatCylinderAtUtmCoordinatesWithItsAutomaticFrame)
{
  vtkNew<vtkCylinderSource> cylinder; // axis y
  cylinder->SetCenter(Site[0], Site[1], Site[2]);
  cylinder->SetRadius(5.0);
  cylinder->SetHeight(20.0);
  cylinder->SetResolution(32);
  cylinder->SetCapping(false);
  cylinder->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
  vtkNew<vtkTxkTextureMapToCylinder> map;
  map->SetInputConnection(cylinder->GetOutputPort());
  map->SetSeamMode(vtkTxkTextureMapToCylinder::NO_SPLIT);
  TxkMessageCatcher catcher;
  map->Update();
  ExpectOneWarningAboutPrecision(catcher);
  // The fitted frame's axis may point either way along y and its reference is some direction
  // across it: u - sign * theta / 2pi is then one constant for all points.
  vtkDataSet* out = map->GetOutput();
  vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
  ASSERT_NE(tcoords, nullptr);
  const double axis[3] = { 0, 1, 0 }, reference[3] = { 1, 0, 0 };
  const ReferenceFrame frame(Site, axis, reference);
  double p0[3];
  out->GetPoint(0, p0);
  double best = 1.0;
  for (const double sign : { 1.0, -1.0 })
  {
    const double offset = tcoords->GetComponent(0, 0) - sign * frame.Theta(p0) / (2.0 * Pi);
    double worst = 0.0;
    for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
    {
      double p[3];
      out->GetPoint(id, p);
      const double shifted = tcoords->GetComponent(id, 0) - sign * frame.Theta(p) / (2.0 * Pi);
      worst = std::max(worst, PeriodicDistance(shifted, offset, 1.0));
    }
    best = std::min(best, worst);
  }
  EXPECT_LE(best, 1e-5);
}

// The two-stage map's intermediate cylinder tests its hits the same way: placed by hand about
// the site's vertical, the closest points (INTERMEDIATE_NORMAL) have the points' theta.
TEST(TxkAxisMapsFarFromTheOrigin, TwoStageIntermediateCylinderAtUtmCoordinates)
{
  const vtkSmartPointer<vtkSphereSource> sphere = FloatSphereAtSite();
  vtkNew<vtkTxkTwoStageTextureMap> map;
  map->SetInputConnection(sphere->GetOutputPort());
  map->SetIntermediateSurface(vtkTxkTwoStageTextureMap::CYLINDER);
  map->SetProjection(vtkTxkTwoStageTextureMap::INTERMEDIATE_NORMAL);
  map->AutomaticPlacementOff();
  map->SetCenter(Site[0], Site[1], Site[2]);
  map->SetAxis(0, 0, 1);
  map->SetReferenceDirection(1, 0, 0);
  map->SetRadius(20.0);
  map->SetHeight(40.0);
  map->SetSeamMode(vtkTxkTwoStageTextureMap::NO_SPLIT);
  TxkMessageCatcher catcher;
  map->Update();
  ExpectOneWarningAboutPrecision(catcher);
  const double axis[3] = { 0, 0, 1 }, reference[3] = { 1, 0, 0 };
  const int compared = ExpectUFollowsTheta(map->GetOutput(), ReferenceFrame(Site, axis, reference));
  EXPECT_EQ(compared, 24 * 11);
}

// Meshes whose size suits their precision keep the float tolerance, and no warning: a float
// sphere of radius 100 at the same site, and one of radius 1 at the origin.
TEST(TxkAxisMapsFarFromTheOrigin, MeshesLargeEnoughForTheirPrecisionAreNotWarned)
{
  for (const double radius : { 100.0, 1.0 })
  {
    vtkNew<vtkSphereSource> sphere;
    if (radius > 10.0)
    {
      sphere->SetCenter(Site[0], Site[1], Site[2]);
    }
    sphere->SetRadius(radius);
    sphere->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
    vtkNew<vtkTxkTextureMapToSphere> map;
    map->SetInputConnection(sphere->GetOutputPort());
    TxkMessageCatcher catcher;
    map->Update();
    EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    EXPECT_TRUE(catcher.Warnings().empty()) << radius << ": " << catcher.Warnings()[0];
  }
}

} // namespace
