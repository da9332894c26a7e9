// vtkTxkEnvironmentMap: reflections and normal lookups on a sphere against the analytic mirror
// directions, the seam behind the camera, constant and sRGB maps, the pyramid cache, and bad input
// (one error, empty output).
#include "TxkBadInput.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkEnvironmentMap.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.1415926535897932384626433832795;

// The direction of lat-long (u, v), written out here independently of the kernel: +Y up, u = 0.5
// looks along -Z, u = 0.75 along +X, v = 1 is the zenith.
void Direction(double u, double v, double d[3])
{
  const double longitude = (u - 0.5) * 2 * kPi, latitude = (v - 0.5) * kPi;
  d[0] = std::cos(latitude) * std::sin(longitude);
  d[1] = std::sin(latitude);
  d[2] = -std::cos(latitude) * std::cos(longitude);
}

// A float lat-long image w x h whose texel colour is 0.5 + 0.5·(its direction): a lookup tells
// which direction it read.
vtkSmartPointer<vtkImageData> DirectionColours(int w, int h)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(3);
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      double d[3];
      Direction((x + 0.5) / w, (y + 0.5) / h, d);
      for (int k = 0; k < 3; ++k)
      {
        scalars->SetTypedComponent(y * w + x, k, static_cast<float>(0.5 + 0.5 * d[k]));
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// A w x h RGB image of bytes, all (r, g, b).
vtkSmartPointer<vtkImageData> ConstantBytes(
  int w, int h, unsigned char r, unsigned char g, unsigned char b)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfComponents(3);
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (vtkIdType id = 0; id < scalars->GetNumberOfTuples(); ++id)
  {
    const unsigned char rgb[3] = { r, g, b };
    scalars->SetTypedTuple(id, rgb);
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// A sphere of radius 0.5 at the origin with point normals.
vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(theta);
  source->SetPhiResolution(phi);
  source->SetRadius(0.5);
  source->Update();
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(source->GetOutput());
  return sphere;
}

double SRGBToLinear(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

TEST(TxkEnvironmentMap, SphereSeenFromPlusZReflectsWhatIsBehindTheCamera)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(64, 32);
  vtkNew<vtkTxkEnvironmentMap> map;
  map->SetInputData(sphere);
  map->SetTextureData(DirectionColours(256, 128));
  map->SetCameraPosition(0, 0, 5);
  TxkMessageCatcher catcher;
  map->Update();
  ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkPolyData* out = map->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
  vtkDataArray* colors = out->GetPointData()->GetArray("EnvironmentColor");
  ASSERT_NE(colors, nullptr);
  ASSERT_EQ(colors->GetNumberOfComponents(), 3);
  EXPECT_TRUE(colors->IsA("vtkFloatArray"));
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  int checked = 0, centre = -1;
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    double p[3], n[3];
    out->GetPoint(id, p);
    normals->GetTuple(id, n);
    if (n[2] < 0.3)
    {
      continue; // near the silhouette the footprints grow large (and the back is unseen)
    }
    // The analytic mirror direction of the view ray from (0, 0, 5).
    double d[3] = { p[0], p[1], p[2] - 5.0 };
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double dn = (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / length;
    for (int k = 0; k < 3; ++k)
    {
      const double r = d[k] / length - 2 * dn * n[k];
      EXPECT_NEAR(colors->GetComponent(id, k), 0.5 + 0.5 * r, 0.03) << "point " << id << " k " << k;
    }
    if (n[2] > 0.999)
    {
      centre = static_cast<int>(id);
    }
    ++checked;
  }
  EXPECT_GT(checked, 500);
  // The point facing the camera reflects +Z, the environment behind the camera: on the map's seam
  // (u = 0 ≡ 1), which must not blur it into the average of its row.
  ASSERT_GE(centre, 0);
  EXPECT_NEAR(colors->GetComponent(centre, 0), 0.5, 0.01);
  EXPECT_NEAR(colors->GetComponent(centre, 1), 0.5, 0.01);
  EXPECT_GT(colors->GetComponent(centre, 2), 0.98);
}

TEST(TxkEnvironmentMap, NormalModeLooksUpTheNormal)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(64, 32);
  vtkNew<vtkTxkEnvironmentMap> map;
  map->SetInputData(sphere);
  map->SetTextureData(DirectionColours(256, 128));
  map->SetMode(vtkTxkEnvironmentMap::NORMAL);
  map->SetCameraPosition(kNaN, 0, 0); // not used by NORMAL
  map->SetOutputArrayName("Irradiance");
  TxkMessageCatcher catcher;
  map->Update();
  ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkPolyData* out = map->GetOutput();
  vtkDataArray* colors = out->GetPointData()->GetArray("Irradiance");
  ASSERT_NE(colors, nullptr);
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  for (vtkIdType id = 0; id < out->GetNumberOfPoints(); ++id)
  {
    double n[3];
    normals->GetTuple(id, n);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k)
    {
      // Poles included: vtkSphereSource has a point on each.
      EXPECT_NEAR(colors->GetComponent(id, k), 0.5 + 0.5 * n[k] / length, 0.02) << "point " << id;
    }
  }
}

// With the name of the input's normals, the colours replace them, as an ordinary array: the
// output has no normals (rather than colours marked as normals).
TEST(TxkEnvironmentMap, AnOutputNamedAsTheNormalsReplacesThemWithoutTheirRole)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(16, 8);
  ASSERT_NE(sphere->GetPointData()->GetNormals(), nullptr);
  const std::string normalsName = sphere->GetPointData()->GetNormals()->GetName();
  vtkNew<vtkTxkEnvironmentMap> map;
  map->SetInputData(sphere);
  map->SetTextureData(DirectionColours(16, 8));
  map->SetMode(vtkTxkEnvironmentMap::NORMAL);
  map->SetOutputArrayName(normalsName.c_str());
  TxkMessageCatcher catcher;
  map->Update();
  ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkPointData* out = map->GetOutput()->GetPointData();
  EXPECT_EQ(out->GetNormals(), nullptr);
  ASSERT_NE(out->GetArray(normalsName.c_str()), nullptr);
  EXPECT_EQ(out->GetArray(normalsName.c_str())->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(out->GetNumberOfArrays(), sphere->GetPointData()->GetNumberOfArrays());
}

TEST(TxkEnvironmentMap, ConstantMapGivesConstantLinearColours)
{
  for (const int space : { 0, 3 }) // AUTOMATIC (8-bit is sRGB), DATA
  {
    vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 12);
    vtkNew<vtkTxkEnvironmentMap> map;
    map->SetInputData(sphere);
    map->SetTextureData(ConstantBytes(16, 8, 64, 128, 255));
    map->SetTextureColorSpace(space);
    map->SetCameraPosition(0.1, 0.2, 3);
    TxkMessageCatcher catcher;
    map->Update();
    ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    vtkDataArray* colors = map->GetOutput()->GetPointData()->GetArray("EnvironmentColor");
    ASSERT_NE(colors, nullptr);
    const double bytes[3] = { 64, 128, 255 };
    for (vtkIdType id = 0; id < colors->GetNumberOfTuples(); ++id)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double expected = space == 0 ? SRGBToLinear(bytes[k] / 255) : bytes[k] / 255;
        EXPECT_NEAR(colors->GetComponent(id, k), expected, 1e-5) << "space " << space;
      }
    }
  }
}

// A finite camera however far away has a view ray at every point: with it 1e308 away, 2(d·n)
// overflowed and half the points got 0.
TEST(TxkEnvironmentMap, DistantCameraStillSeesTheEnvironment)
{
  const double cameras[][3] = { { 1e308, 1e308, 1e308 }, { 0, 0, 1.7e308 }, { 0, -1e-300, 1e308 } };
  for (const auto& camera : cameras)
  {
    vtkNew<vtkTxkEnvironmentMap> map;
    map->SetInputData(Sphere(16, 8));
    map->SetTextureData(ConstantBytes(16, 8, 200, 200, 200));
    map->SetTextureColorSpace(3); // DATA: the colour is 200 / 255
    map->SetCameraPosition(camera[0], camera[1], camera[2]);
    TxkMessageCatcher catcher;
    map->Update();
    ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
    vtkDataArray* colors = map->GetOutput()->GetPointData()->GetArray("EnvironmentColor");
    ASSERT_NE(colors, nullptr);
    ASSERT_GT(colors->GetNumberOfTuples(), 0);
    int dark = 0;
    for (vtkIdType id = 0; id < colors->GetNumberOfTuples(); ++id)
    {
      dark += std::abs(colors->GetComponent(id, 0) - 200.0 / 255) > 1e-5;
    }
    EXPECT_EQ(dark, 0) << "camera " << camera[0] << ", " << camera[1] << ", " << camera[2];
  }
}

TEST(TxkEnvironmentMap, UndefinedDirectionsGiveZero)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(24, 12);
  sphere->GetPointData()->GetNormals()->SetTuple3(3, 0, 0, 0); // a zero normal
  double p[3];
  sphere->GetPoint(7, p);
  vtkNew<vtkTxkEnvironmentMap> map;
  map->SetInputData(sphere);
  map->SetTextureData(ConstantBytes(8, 4, 200, 200, 200));
  map->SetCameraPosition(p); // the eye sits on point 7: no view ray there
  TxkMessageCatcher catcher;
  map->Update();
  ASSERT_TRUE(catcher.Errors().empty()) << catcher.AllErrors();
  vtkDataArray* colors = map->GetOutput()->GetPointData()->GetArray("EnvironmentColor");
  ASSERT_NE(colors, nullptr);
  for (vtkIdType id = 0; id < colors->GetNumberOfTuples(); ++id)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double value = colors->GetComponent(id, k);
      ASSERT_TRUE(std::isfinite(value));
      if (id == 3 || id == 7)
      {
        EXPECT_EQ(value, 0.0) << "point " << id;
      }
      else
      {
        EXPECT_NEAR(value, SRGBToLinear(200.0 / 255), 1e-5) << "point " << id;
      }
    }
  }
}

TEST(TxkEnvironmentMap, KeepsThePyramidWhileTheImageIsUnchanged)
{
  vtkNew<vtkTxkEnvironmentMap> map;
  map->SetInputData(Sphere(16, 8));
  map->SetTextureData(DirectionColours(32, 16));
  map->Update();
  map->SetCameraPosition(1, 2, 3);
  map->Update();
  map->SetMode(vtkTxkEnvironmentMap::NORMAL);
  map->Update();
  EXPECT_EQ(map->GetNumberOfPyramidBuilds(), 1);
}

// Every bad input gives exactly one error and an empty output.
TEST(TxkEnvironmentMap, BadInputGivesOneErrorAndAnEmptyOutput)
{
  auto good = DirectionColours(8, 4);
  auto empty = vtkSmartPointer<vtkImageData>::New();
  auto nanTexel = DirectionColours(8, 4);
  nanTexel->GetPointData()->GetScalars()->SetComponent(5, 1, kNaN);
  struct Case
  {
    const char* Name;
    std::function<void(vtkPolyData*, vtkTxkEnvironmentMap*)> Break;
    vtkSmartPointer<vtkImageData> Image;
  };
  const double inf = std::numeric_limits<double>::infinity();
  using Map = vtkTxkEnvironmentMap;
  const auto nothing = [](vtkPolyData*, Map*) {};
  const Case cases[] = {
    { "no normals", [](vtkPolyData* p, Map*) { p->GetPointData()->SetNormals(nullptr); }, good },
    { "no image", nothing, nullptr },
    { "empty image", nothing, empty },
    { "NaN texel", nothing, nanTexel },
    { "NaN normal",
      [](vtkPolyData* p, Map*) { p->GetPointData()->GetNormals()->SetComponent(4, 0, kNaN); }, good },
    { "infinite point", [=](vtkPolyData* p, Map*) { p->GetPoints()->SetPoint(2, 0, inf, 0); }, good },
    { "no points", [](vtkPolyData* p, Map*) { p->Initialize(); }, good },
    { "cell of a missing point", [](vtkPolyData* p, Map*) { txktest::ReferToMissingPoint(p); },
      good },
    { "NaN camera", [](vtkPolyData*, Map* m) { m->SetCameraPosition(0, kNaN, 1); }, good },
    { "infinite camera", [=](vtkPolyData*, Map* m) { m->SetCameraPosition(inf, 0, 1); }, good },
    { "empty array name", [](vtkPolyData*, Map* m) { m->SetOutputArrayName(""); }, good },
  };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> sphere = Sphere(12, 6);
    vtkNew<vtkTxkEnvironmentMap> map;
    c.Break(sphere, map);
    map->SetInputData(sphere);
    if (c.Image)
    {
      map->SetTextureData(c.Image);
    }
    TxkMessageCatcher catcher;
    map->Update();
    EXPECT_EQ(catcher.Errors().size(), 1u) << c.Name << ":\n" << catcher.AllErrors();
    EXPECT_EQ(map->GetOutput()->GetNumberOfPoints(), 0) << c.Name;
    EXPECT_EQ(map->GetOutput()->GetPointData()->GetArray("EnvironmentColor"), nullptr) << c.Name;
  }
}

} // namespace
