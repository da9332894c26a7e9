// vtkTxkDisplacementMap and vtkTxkBumpMap: displaced points and perturbed normals against the
// analytic geometry of planes and spheres, rotated and mirrored uv layouts, minified bumps, the
// pyramid cache, and bad input (one error, empty output).
#include "TxkBadInput.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkBumpMap.h"
#include "vtkTxkDisplacementMap.h"
#include "vtkTxkTextureMapToSphere.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A float image w x h with c components; texel (x, y) channel k = value(u, v, k) at its centre.
vtkSmartPointer<vtkImageData> FloatImage(
  int w, int h, int c, const std::function<double(double u, double v, int k)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(c);
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int k = 0; k < c; ++k)
      {
        scalars->SetTypedComponent(
          y * w + x, k, static_cast<float>(value((x + 0.5) / w, (y + 0.5) / h, k)));
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// The plane P(u, v) = (2u, 3v, 0), resolution n x n, with vtkPlaneSource's normals and TCoords.
vtkSmartPointer<vtkPolyData> Plane(int n)
{
  vtkNew<vtkPlaneSource> source;
  source->SetOrigin(0, 0, 0);
  source->SetPoint1(2, 0, 0);
  source->SetPoint2(0, 3, 0);
  source->SetResolution(n, n);
  source->Update();
  auto plane = vtkSmartPointer<vtkPolyData>::New();
  plane->DeepCopy(source->GetOutput());
  return plane;
}

// A sphere of radius 0.5 with normals and split-seam spherical texture coordinates.
vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(theta);
  source->SetPhiResolution(phi);
  source->SetRadius(0.5);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputConnection(source->GetOutputPort());
  map->Update();
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(map->GetOutput());
  return sphere;
}

bool Interior(vtkDataArray* tcoords, vtkIdType id, double margin)
{
  const double u = tcoords->GetComponent(id, 0), v = tcoords->GetComponent(id, 1);
  return u > margin && u < 1 - margin && v > margin && v < 1 - margin;
}

void ExpectNormal(vtkDataArray* normals, vtkIdType id, double x, double y, double z, double tolerance)
{
  const double length = std::sqrt(x * x + y * y + z * z);
  EXPECT_NEAR(normals->GetComponent(id, 0), x / length, tolerance) << "point " << id;
  EXPECT_NEAR(normals->GetComponent(id, 1), y / length, tolerance) << "point " << id;
  EXPECT_NEAR(normals->GetComponent(id, 2), z / length, tolerance) << "point " << id;
}

TEST(TxkDisplacementMap, DisplacesThePlaneByTheRamp)
{
  vtkSmartPointer<vtkPolyData> plane = Plane(32);
  // h(u, v) = u: its mip levels are the same ramp, so any footprint reads h = u inside.
  auto ramp = FloatImage(64, 64, 1, [](double u, double, int) { return u; });
  vtkNew<vtkTxkDisplacementMap> displace;
  displace->SetInputData(plane);
  displace->SetTextureData(ramp);
  displace->SetWrapU(0);
  displace->SetWrapV(0);
  displace->SetScale(0.4);
  displace->SetMidLevel(0.25);
  TxkMessageCatcher catcher;
  displace->Update();
  ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkPolyData* out = displace->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), plane->GetNumberOfPoints());
  EXPECT_EQ(out->GetNumberOfCells(), plane->GetNumberOfCells());
  vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
  vtkDataArray* offsets = out->GetPointData()->GetArray("Displacement");
  ASSERT_TRUE(tcoords && offsets);
  int checked = 0;
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    double before[3], after[3];
    plane->GetPoint(id, before);
    out->GetPoint(id, after);
    EXPECT_EQ(after[0], before[0]);
    EXPECT_EQ(after[1], before[1]);
    if (Interior(tcoords, id, 0.05))
    {
      const double u = tcoords->GetComponent(id, 0);
      EXPECT_NEAR(after[2], 0.4 * (u - 0.25), 1e-6) << "u = " << u;
      EXPECT_NEAR(offsets->GetComponent(id, 0), after[2], 1e-7);
      ++checked;
    }
  }
  EXPECT_GT(checked, 700);
}

TEST(TxkDisplacementMap, ConstantHeightGrowsTheSphere)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 12);
  // A 1x1 texture: the same height everywhere, whatever the method.
  auto one = FloatImage(1, 1, 1, [](double, double, int) { return 1.0; });
  for (const int method : { 0, 5, 6, 7, 8 })
  {
    vtkNew<vtkTxkDisplacementMap> displace;
    displace->SetInputData(sphere);
    displace->SetTextureData(one);
    displace->SetFilterMethod(method);
    displace->SetScale(0.1);
    displace->SetMidLevel(0.0);
    TxkMessageCatcher catcher;
    displace->Update();
    ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    vtkPolyData* out = displace->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
    for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
    {
      double p[3];
      out->GetPoint(id, p);
      EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 0.6, 1e-6);
    }
  }
}

// Offsets past the storage: float points beyond 3.4e38, a Displacement beyond float, an offset
// beyond the doubles. These were handed on as inf (or, the last, as points left in place with a
// Displacement of 0) without an error.
TEST(TxkDisplacementMap, ValuesBeyondTheirStorageGiveOneErrorAndAnEmptyOutput)
{
  struct Case
  {
    double Scale, Height;
    bool DoublePoints;
    const char* Expected; // "" for a good case
  };
  const Case cases[] = {
    { 1e38, 1.0, false, "" }, // 5e37 fits a float
    { 1e39, 1.0, false, "The displaced point 0 overflows its float storage" },
    { 1e300, 1.0, false, "The displaced point 0 overflows its float storage" },
    { 1e300, 1.0, true, "The Displacement of point 0" },
    { 1e308, 4.0, true, "The Displacement of point 0" }, // 3.5e308: beyond the doubles
  };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> sphere = Sphere(8, 6);
    ASSERT_EQ(sphere->GetPoints()->GetDataType(), VTK_FLOAT);
    if (c.DoublePoints)
    {
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      points->DeepCopy(sphere->GetPoints());
      sphere->SetPoints(points);
    }
    vtkNew<vtkTxkDisplacementMap> displace;
    displace->SetInputData(sphere);
    displace->SetTextureData(FloatImage(1, 1, 1, [&](double, double, int) { return c.Height; }));
    displace->SetScale(c.Scale);
    TxkMessageCatcher catcher;
    displace->Update();
    vtkPolyData* out = displace->GetOutput();
    if (!*c.Expected)
    {
      ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
      ASSERT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
      double p[3];
      out->GetPoint(0, p);
      EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 5e37, 1e31);
      continue;
    }
    ASSERT_EQ(catcher.Errors().size(), 1u) << c.Scale << ":\n" << catcher.AllErrors();
    EXPECT_NE(catcher.Errors()[0].find(c.Expected), std::string::npos) << catcher.Errors()[0];
    EXPECT_EQ(out->GetNumberOfPoints(), 0) << c.Scale;
    EXPECT_EQ(out->GetPointData()->GetArray("Displacement"), nullptr) << c.Scale;
  }
}

// Blinn on the plane P = (2u, 3v, 0) with h = scale·(0.3 + 0.4u + 0.2v): the normal of the
// displaced plane z = scale·(0.4x/2 + 0.2y/3) at every interior point.
TEST(TxkBumpMap, LinearRampGivesTheAnalyticTiltedNormal)
{
  vtkSmartPointer<vtkPolyData> plane = Plane(16);
  auto ramp = FloatImage(64, 64, 1, [](double u, double v, int) { return 0.3 + 0.4 * u + 0.2 * v; });
  vtkNew<vtkTxkBumpMap> bump;
  bump->SetInputData(plane);
  bump->SetTextureData(ramp);
  bump->SetWrapU(0);
  bump->SetWrapV(0);
  bump->SetScale(0.5);
  TxkMessageCatcher catcher;
  bump->Update();
  ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkDataArray* normals = bump->GetOutput()->GetPointData()->GetNormals();
  ASSERT_TRUE(normals);
  EXPECT_STREQ(normals->GetName(), "Normals");
  vtkDataArray* tcoords = bump->GetOutput()->GetPointData()->GetTCoords();
  int checked = 0;
  for (vtkIdType id = 0; id < normals->GetNumberOfTuples(); ++id)
  {
    if (Interior(tcoords, id, 0.1))
    {
      ExpectNormal(normals, id, -0.5 * 0.4 / 2, -0.5 * 0.2 / 3, 1.0, 1e-5);
      ++checked;
    }
  }
  EXPECT_GT(checked, 150);
}

// The same plane with the uv layout turned a quarter (u along +y, v along −x): a ramp in u must
// now tilt the normal towards −y, not −x.
TEST(TxkBumpMap, RotatedLayoutRotatesTheTilt)
{
  vtkSmartPointer<vtkPolyData> plane = Plane(16);
  vtkDataArray* original = plane->GetPointData()->GetTCoords();
  vtkNew<vtkFloatArray> turned;
  turned->SetName("Turned");
  turned->SetNumberOfComponents(2);
  turned->SetNumberOfTuples(original->GetNumberOfTuples());
  for (vtkIdType id = 0; id < original->GetNumberOfTuples(); ++id)
  {
    const double u = original->GetComponent(id, 0), v = original->GetComponent(id, 1);
    turned->SetTypedComponent(id, 0, static_cast<float>(v));
    turned->SetTypedComponent(id, 1, static_cast<float>(1.0 - u));
  }
  plane->GetPointData()->SetTCoords(turned);
  auto ramp = FloatImage(64, 64, 1, [](double u, double, int) { return 0.4 * u; });
  vtkNew<vtkTxkBumpMap> bump;
  bump->SetInputData(plane);
  bump->SetTextureData(ramp);
  bump->SetWrapU(0);
  bump->SetWrapV(0);
  bump->SetScale(0.5);
  bump->Update();
  vtkDataArray* normals = bump->GetOutput()->GetPointData()->GetNormals();
  ASSERT_TRUE(normals);
  // P = (2(1 − v'), 3u', 0): H = 0.5·0.4·y/3.
  int checked = 0;
  for (vtkIdType id = 0; id < normals->GetNumberOfTuples(); ++id)
  {
    if (Interior(turned, id, 0.1))
    {
      ExpectNormal(normals, id, 0.0, -0.5 * 0.4 / 3, 1.0, 1e-5);
      ++checked;
    }
  }
  EXPECT_GT(checked, 150);
}

// A sphere of radius R with v = 1 − φ/π (φ from the +z pole) and the height s·v: heights grow
// towards the north pole, so Blinn's normal tilts towards the south, e_r + (s/(π R))·e_φ, by
// atan(s/(π R)) in the meridian plane, with no e_θ component. Returns, relative to s/(π R), the
// largest error of the tilt (n·e_φ / n·e_r) and the largest e_θ component, away from the poles.
struct MeridianErrors
{
  double Tilt = 0.0;
  double Sideways = 0.0;
  int Points = 0;
};

MeridianErrors RampOnASphere(int thetaResolution, int phiResolution)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(thetaResolution);
  source->SetPhiResolution(phiResolution);
  source->SetRadius(0.5);
  vtkNew<vtkTxkTextureMapToSphere> map;
  map->SetInputConnection(source->GetOutputPort());
  map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
  map->SetCenter(0, 0, 0);
  map->SetPolarAxis(0, 0, 1);
  map->SetReferenceDirection(1, 0, 0);
  map->SetB(-1.0);
  map->SetPhi0(180.0);
  auto ramp = FloatImage(256, 256, 1, [](double, double v, int) { return v; });
  const double s = 0.1, radius = 0.5;
  vtkNew<vtkTxkBumpMap> bump;
  bump->SetInputConnection(map->GetOutputPort());
  bump->SetTextureData(ramp);
  bump->SetWrapV(0);
  bump->SetScale(s);
  TxkMessageCatcher catcher;
  bump->Update();
  EXPECT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkPolyData* out = bump->GetOutput();
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  MeridianErrors errors;
  if (!normals)
  {
    ADD_FAILURE() << "no normals";
    return errors;
  }
  const double expected = s / (M_PI * radius);
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    double p[3], n[3];
    out->GetPoint(id, p);
    normals->GetTuple(id, n);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double rho = std::hypot(p[0], p[1]);
    if (std::abs(p[2]) > 0.85 * r) // leave the pole caps, where the ring's v range is clamped
    {
      continue;
    }
    const double er[3] = { p[0] / r, p[1] / r, p[2] / r };
    // e_φ points away from the +z pole along the meridian; e_θ along the parallel.
    const double ephi[3] = { p[0] * p[2] / (r * rho), p[1] * p[2] / (r * rho), -rho / r };
    const double etheta[3] = { -p[1] / rho, p[0] / rho, 0.0 };
    const double nr = n[0] * er[0] + n[1] * er[1] + n[2] * er[2];
    const double nphi = n[0] * ephi[0] + n[1] * ephi[1] + n[2] * ephi[2];
    const double ntheta = n[0] * etheta[0] + n[1] * etheta[1] + n[2] * etheta[2];
    errors.Tilt = std::max(errors.Tilt, std::abs(nphi / nr - expected) / expected);
    errors.Sideways = std::max(errors.Sideways, std::abs(ntheta) / expected);
    ++errors.Points;
  }
  return errors;
}

// The tilt is right to second order in the mesh spacing. The vertex frames (means of the chord
// triangles' frames over a ring triangulated along one diagonal) lean a little along the parallel,
// to first order: 4.03 % of the tilt at 64 x 32 and 2.03 % at 128 x 64 (measured; the header
// quotes these).
TEST(TxkBumpMap, RampOnASphereTiltsAlongTheMeridian)
{
  const MeridianErrors coarse = RampOnASphere(64, 32);
  const MeridianErrors fine = RampOnASphere(128, 64);
  EXPECT_GT(coarse.Points, 1000);
  EXPECT_LT(coarse.Tilt, 5e-3);
  EXPECT_LT(fine.Tilt, 0.3 * coarse.Tilt);
  EXPECT_LT(coarse.Sideways, 0.05);
  EXPECT_LT(fine.Sideways, 0.6 * coarse.Sideways);
}

TEST(TxkBumpMap, FlatNormalMapKeepsTheSphereNormals)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(32, 16);
  auto flat = FloatImage(8, 8, 3, [](double, double, int k) { return k == 2 ? 1.0 : 0.5; });
  vtkNew<vtkTxkBumpMap> bump;
  bump->SetInputData(sphere);
  bump->SetTextureData(flat);
  bump->SetMode(vtkTxkBumpMap::NORMAL_MAP);
  TxkMessageCatcher catcher;
  bump->Update();
  ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkDataArray* before = sphere->GetPointData()->GetNormals();
  vtkDataArray* after = bump->GetOutput()->GetPointData()->GetNormals();
  ASSERT_TRUE(after);
  ASSERT_EQ(after->GetNumberOfTuples(), before->GetNumberOfTuples());
  for (vtkIdType id = 0; id < after->GetNumberOfTuples(); ++id)
  {
    ExpectNormal(after, id, before->GetComponent(id, 0), before->GetComponent(id, 1),
      before->GetComponent(id, 2), 1e-6);
  }
}

// A constant normal map tilted by 30° towards +u; and towards +v on a mirrored layout (v running
// down the plane), where +v is world −y.
TEST(TxkBumpMap, NormalMapTiltsAlongTheTangentFrame)
{
  const double s = 0.5, c = std::sqrt(0.75);
  for (const bool mirrored : { false, true })
  {
    vtkSmartPointer<vtkPolyData> plane = Plane(8);
    if (mirrored)
    {
      vtkDataArray* tcoords = plane->GetPointData()->GetTCoords();
      for (vtkIdType id = 0; id < tcoords->GetNumberOfTuples(); ++id)
      {
        tcoords->SetComponent(id, 1, 1.0 - tcoords->GetComponent(id, 1));
      }
    }
    auto tilted = FloatImage(4, 4, 3, [&](double, double, int k) {
      const double t[3] = { mirrored ? 0.0 : s, mirrored ? s : 0.0, c };
      return 0.5 * (t[k] + 1.0);
    });
    vtkNew<vtkTxkBumpMap> bump;
    bump->SetInputData(plane);
    bump->SetTextureData(tilted);
    bump->SetMode(vtkTxkBumpMap::NORMAL_MAP);
    bump->Update();
    vtkDataArray* normals = bump->GetOutput()->GetPointData()->GetNormals();
    ASSERT_TRUE(normals);
    for (vtkIdType id = 0; id < normals->GetNumberOfTuples(); ++id)
    {
      if (mirrored)
      {
        ExpectNormal(normals, id, 0.0, -s, c, 1e-6);
      }
      else
      {
        ExpectNormal(normals, id, s, 0.0, c, 1e-6);
      }
    }
  }
}

// A checker of 2-texel squares: on a mesh of one vertex per texel the bumps tilt the normals
// steeply; on a mesh 32 times coarser they are finer than a vertex's footprint and fade to the
// flat normal instead of aliasing.
TEST(TxkBumpMap, BumpsFinerThanTheMeshFade)
{
  auto checker = FloatImage(256, 256, 1, [](double u, double v, int) {
    const int i = static_cast<int>(std::floor(u * 128)), j = static_cast<int>(std::floor(v * 128));
    return (i + j) % 2 ? 1.0 : 0.0;
  });
  double maxTilt[2] = { 0, 0 };
  const int resolutions[2] = { 256, 8 };
  for (int r = 0; r < 2; ++r)
  {
    vtkNew<vtkTxkBumpMap> bump;
    bump->SetInputData(Plane(resolutions[r]));
    bump->SetTextureData(checker);
    bump->SetScale(0.01);
    bump->Update();
    vtkDataArray* normals = bump->GetOutput()->GetPointData()->GetNormals();
    ASSERT_TRUE(normals);
    for (vtkIdType id = 0; id < normals->GetNumberOfTuples(); ++id)
    {
      maxTilt[r] = std::max(maxTilt[r], std::acos(std::min(1.0, normals->GetComponent(id, 2))));
    }
  }
  EXPECT_GT(maxTilt[0], 0.3);  // radians: the fine mesh sees the bumps
  EXPECT_LT(maxTilt[1], 1e-3); // the coarse one sees their mean
}

TEST(TxkBumpMap, KeepsThePyramidWhileTheImageIsUnchanged)
{
  auto ramp = FloatImage(16, 16, 1, [](double u, double, int) { return u; });
  vtkNew<vtkTxkBumpMap> bump;
  bump->SetInputData(Plane(4));
  bump->SetTextureData(ramp);
  bump->Update();
  bump->SetScale(2.0);
  bump->Update();
  EXPECT_EQ(bump->GetNumberOfPyramidBuilds(), 1);
  ramp->Modified();
  bump->Update();
  EXPECT_EQ(bump->GetNumberOfPyramidBuilds(), 2);
}

// Points are independent: the threaded run gives the same bits as the sequential one.
TEST(TxkSurfaceDetail, ThreadsGiveTheSequentialResult)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(96, 48);
  auto bumps = FloatImage(128, 64, 1, [](double u, double v, int) {
    return 0.5 + 0.5 * std::sin(40 * u) * std::cos(25 * v);
  });
  const std::string previous = vtkSMPTools::GetBackend();
  std::vector<float> results[2][2];
  const char* backends[2] = { "Sequential", "STDThread" };
  for (int b = 0; b < 2; ++b)
  {
    ASSERT_TRUE(vtkSMPTools::SetBackend(backends[b])) << backends[b];
    vtkNew<vtkTxkBumpMap> bump;
    bump->SetInputData(sphere);
    bump->SetTextureData(bumps);
    bump->SetScale(0.02);
    bump->Update();
    vtkNew<vtkTxkDisplacementMap> displace;
    displace->SetInputData(sphere);
    displace->SetTextureData(bumps);
    displace->SetScale(0.05);
    displace->Update();
    vtkDataArray* normals = bump->GetOutput()->GetPointData()->GetNormals();
    vtkDataArray* points = displace->GetOutput()->GetPoints()->GetData();
    ASSERT_TRUE(normals && points);
    for (vtkIdType k = 0; k < normals->GetNumberOfValues(); ++k)
    {
      results[b][0].push_back(static_cast<float>(normals->GetComponent(k / 3, k % 3)));
    }
    for (vtkIdType k = 0; k < points->GetNumberOfValues(); ++k)
    {
      results[b][1].push_back(static_cast<float>(points->GetComponent(k / 3, k % 3)));
    }
  }
  vtkSMPTools::SetBackend(previous.c_str());
  EXPECT_EQ(results[0][0], results[1][0]);
  EXPECT_EQ(results[0][1], results[1][1]);
  EXPECT_FALSE(results[0][0].empty());
}

// Every bad input gives exactly one error and an empty output, for both filters.
TEST(TxkSurfaceDetail, BadInputGivesOneErrorAndAnEmptyOutput)
{
  auto good = FloatImage(8, 8, 3, [](double u, double v, int k) { return k == 0 ? u : v; });
  struct Case
  {
    const char* Name;
    std::function<void(vtkPolyData*)> Break;
    vtkSmartPointer<vtkImageData> Image;
    bool NormalMapOnly = false;
    double Scale = 1.0;
  };
  auto empty = vtkSmartPointer<vtkImageData>::New();
  auto nanTexel = FloatImage(4, 4, 3, [](double u, double, int) { return u > 0.5 ? kNaN : 0.5; });
  auto gray = FloatImage(4, 4, 1, [](double, double, int) { return 0.5; });
  auto nothing = [](vtkPolyData*) {};
  const Case cases[] = {
    { "no texture coordinates", [](vtkPolyData* p) { p->GetPointData()->SetTCoords(nullptr); }, good },
    { "no normals", [](vtkPolyData* p) { p->GetPointData()->SetNormals(nullptr); }, good },
    { "no image", nothing, nullptr },
    { "empty image", nothing, empty },
    { "NaN texel", nothing, nanTexel },
    { "NaN texture coordinate",
      [](vtkPolyData* p) { p->GetPointData()->GetTCoords()->SetComponent(3, 0, kNaN); }, good },
    { "infinite normal",
      [](vtkPolyData* p) {
        p->GetPointData()->GetNormals()->SetComponent(5, 2, std::numeric_limits<double>::infinity());
      },
      good },
    { "NaN point", [](vtkPolyData* p) { p->GetPoints()->SetPoint(2, kNaN, 0, 0); }, good },
    { "no points", [](vtkPolyData* p) { p->Initialize(); }, good },
    { "short point array",
      [](vtkPolyData* p) {
        txktest::AddArrayOfLength(p->GetPointData(), "Short", p->GetNumberOfPoints() - 1);
      },
      good },
    { "cell of a missing point", [](vtkPolyData* p) { txktest::ReferToMissingPoint(p); }, good },
    { "1-channel normal map", nothing, gray, true },
    { "NaN scale", nothing, good, false, kNaN },
  };
  for (const Case& c : cases)
  {
    for (int filter = 0; filter < 3; ++filter)
    {
      if (c.NormalMapOnly && filter != 2)
      {
        continue;
      }
      vtkSmartPointer<vtkPolyData> plane = Plane(4);
      c.Break(plane);
      vtkSmartPointer<vtkTxkSurfaceDetailFilter> algorithm;
      if (filter == 0)
      {
        algorithm = vtkSmartPointer<vtkTxkDisplacementMap>::New();
      }
      else
      {
        auto bump = vtkSmartPointer<vtkTxkBumpMap>::New();
        bump->SetMode(filter == 2 ? vtkTxkBumpMap::NORMAL_MAP : vtkTxkBumpMap::HEIGHT);
        algorithm = bump;
      }
      if (c.Scale != 1.0 && filter == 2)
      {
        continue; // the normal map does not use Scale
      }
      algorithm->SetScale(c.Scale);
      algorithm->SetInputData(plane);
      if (c.Image)
      {
        algorithm->SetTextureData(c.Image);
      }
      TxkMessageCatcher catcher;
      algorithm->Update();
      EXPECT_EQ(catcher.Errors().size(), 1u) << c.Name << ", filter " << filter << ":\n"
                                             << catcher.AllErrors();
      EXPECT_EQ(algorithm->GetOutput()->GetNumberOfPoints(), 0) << c.Name << ", filter " << filter;
    }
  }
}

} // namespace
