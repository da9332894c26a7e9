// vtkTxkTextureAtlas: atlases of VTK surfaces, seam splitting with every array carried, the
// distortion arrays and totals, input repair and bad input.
#include "TxkBadInput.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkTextureAtlas.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRegularPolygonSource.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTypeInt64Array.h"
#include "vtkTypeUInt64Array.h"
#include "vtkVariant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace
{

double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere->GetOutput());
  return copy;
}

// Adds a cell array `name` holding each cell's index, to follow the cells into the atlas.
void NumberCells(vtkPolyData* mesh, const char* name)
{
  vtkNew<vtkIntArray> index;
  index->SetName(name);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    index->InsertNextValue(static_cast<int>(c));
  }
  mesh->GetCellData()->AddArray(index);
}

} // namespace

TEST(TxkTextureAtlas, SphereAtlasSplitsSeamsAndCarriesEveryArray)
{
  auto sphere = Sphere(48, 24);
  // A point array that must follow each point into all of its copies.
  vtkNew<vtkDoubleArray> height;
  height->SetName("Height");
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    height->InsertNextValue(sphere->GetPoint(p)[2] * 10.0 + p * 1e-3);
  }
  sphere->GetPointData()->AddArray(height);
  NumberCells(sphere, "Tag");

  TxkMessageCatcher messages;
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputData(sphere);
  atlas->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  vtkPolyData* out = atlas->GetOutput();
  ASSERT_EQ(out->GetNumberOfPolys(), sphere->GetNumberOfPolys());
  EXPECT_GT(out->GetNumberOfPoints(), sphere->GetNumberOfPoints()); // seams split
  vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
  ASSERT_NE(tcoords, nullptr);
  EXPECT_STREQ(tcoords->GetName(), "TCoords");
  vtkDataArray* outHeight = out->GetPointData()->GetArray("Height");
  ASSERT_NE(outHeight, nullptr);
  // Every copy: same position and same array values as some input point with that position.
  std::map<std::array<double, 3>, double> heightAt;
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    const double* x = sphere->GetPoint(p);
    heightAt[{ x[0], x[1], x[2] }] = height->GetValue(p);
  }
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    const double* x = out->GetPoint(p);
    const auto found = heightAt.find({ x[0], x[1], x[2] });
    ASSERT_NE(found, heightAt.end());
    EXPECT_EQ(outHeight->GetTuple1(p), found->second);
    for (int k = 0; k < 2; ++k)
    {
      EXPECT_GE(tcoords->GetComponent(p, k), 0.0);
      EXPECT_LE(tcoords->GetComponent(p, k), 1.0);
    }
  }
  // Cell data in input order, plus the chart and distortion arrays.
  vtkDataArray* tag = out->GetCellData()->GetArray("Tag");
  ASSERT_NE(tag, nullptr);
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(tag->GetTuple1(c), c);
  }
  vtkDataArray* chart = out->GetCellData()->GetArray("ChartId");
  ASSERT_NE(chart, nullptr);
  const int charts = static_cast<int>(Field(out, "AtlasChartCount"));
  EXPECT_EQ(charts, atlas->GetNumberOfCharts());
  EXPECT_GE(charts, 2);
  EXPECT_EQ(chart->GetRange()[0], 0);
  EXPECT_EQ(chart->GetRange()[1], charts - 1);
  // A point copy belongs to one chart only.
  std::map<vtkIdType, int> chartOfPoint;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    out->GetCellPoints(c, npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const auto inserted = chartOfPoint.emplace(pts[k], static_cast<int>(chart->GetTuple1(c)));
      EXPECT_EQ(inserted.first->second, chart->GetTuple1(c));
    }
  }
  for (const char* name : { "L2Stretch", "LinfStretch", "ConformalDistortion", "AreaDistortion" })
  {
    vtkDataArray* array = out->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_GE(array->GetRange()[0], 0.0) << name;
    EXPECT_TRUE(std::isfinite(array->GetRange()[1])) << name;
  }
  EXPECT_GE(out->GetCellData()->GetArray("ConformalDistortion")->GetRange()[0], 1.0 - 1e-6);
  EXPECT_EQ(Field(out, "AtlasFlippedTriangles"), 0);
  EXPECT_EQ(Field(out, "AtlasOverlappingTrianglePairs"), 0);
  EXPECT_LT(Field(out, "AtlasL2Stretch"), 1.1);
  EXPECT_GE(Field(out, "AtlasL2Stretch"), 1.0 - 1e-9);
  EXPECT_EQ(Field(out, "AtlasL2Stretch"), atlas->GetL2Stretch());
  EXPECT_GT(Field(out, "AtlasUtilization"), 0.3);
  EXPECT_EQ(Field(out, "AtlasGutterTexels"), 4.0);
  ASSERT_NE(out->GetFieldData()->GetArray("ChartL2Stretch"), nullptr);
  EXPECT_EQ(out->GetFieldData()->GetArray("ChartL2Stretch")->GetNumberOfTuples(), charts);
  double chartTriangles = 0.0;
  vtkDataArray* counts = out->GetFieldData()->GetArray("ChartTriangleCount");
  for (vtkIdType c = 0; c < counts->GetNumberOfTuples(); ++c)
  {
    chartTriangles += counts->GetTuple1(c);
  }
  EXPECT_EQ(chartTriangles, out->GetNumberOfCells());
}

TEST(TxkTextureAtlas, SplitPointsAreOnePointForChartingAndKeepTheirArrays)
{
  // The sphere as a triangle soup (every corner a point of its own, numbered by "InputId"),
  // as readers split points where normals or texture coordinates change.
  auto shared = Sphere(24, 12);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> inputId;
  inputId->SetName("InputId");
  for (vtkIdType c = 0; c < shared->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    shared->GetCellPoints(c, n, ids);
    polys->InsertNextCell(static_cast<int>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType p = points->InsertNextPoint(shared->GetPoint(ids[k]));
      polys->InsertCellPoint(p);
      inputId->InsertNextValue(static_cast<int>(p));
    }
  }
  vtkNew<vtkPolyData> soup;
  soup->SetPoints(points);
  soup->SetPolys(polys);
  soup->GetPointData()->AddArray(inputId);

  TxkMessageCatcher messages;
  vtkNew<vtkTxkTextureAtlas> expected, atlas, apart;
  expected->SetInputData(shared);
  expected->Update();
  atlas->SetInputData(soup);
  atlas->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  vtkPolyData* out = atlas->GetOutput();
  ASSERT_EQ(out->GetNumberOfPolys(), soup->GetNumberOfPolys());
  EXPECT_EQ(atlas->GetNumberOfCharts(), expected->GetNumberOfCharts());
  EXPECT_NEAR(atlas->GetUtilization(), expected->GetUtilization(), 1e-9);
  EXPECT_NEAR(atlas->GetL2Stretch(), expected->GetL2Stretch(), 1e-9);
  EXPECT_EQ(atlas->GetNumberOfFlippedTriangles(), 0);
  EXPECT_EQ(atlas->GetNumberOfOverlaps(), 0);
  EXPECT_EQ(Field(out, "AtlasMergedPoints"),
    static_cast<double>(soup->GetNumberOfPoints() - shared->GetNumberOfPoints()));
  // Every corner keeps its own point (its InputId), and the points of a chart at one position
  // share the texture coordinates.
  EXPECT_EQ(out->GetNumberOfPoints(), soup->GetNumberOfPoints());
  vtkDataArray* ids = out->GetPointData()->GetArray("InputId");
  vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
  vtkDataArray* chartId = out->GetCellData()->GetArray("ChartId");
  ASSERT_TRUE(ids && tcoords && chartId);
  std::map<std::tuple<int, double, double, double>, std::pair<double, double>> uvAt;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* corners = nullptr;
    out->GetCellPoints(c, n, corners);
    ASSERT_EQ(n, 3);
    for (vtkIdType k = 0; k < n; ++k)
    {
      EXPECT_EQ(ids->GetTuple1(corners[k]), static_cast<double>(3 * c + k));
      const double* x = out->GetPoint(corners[k]);
      const std::pair<double, double> uv{ tcoords->GetComponent(corners[k], 0),
        tcoords->GetComponent(corners[k], 1) };
      const auto found = uvAt.emplace(
        std::make_tuple(static_cast<int>(chartId->GetTuple1(c)), x[0], x[1], x[2]), uv);
      EXPECT_EQ(found.first->second, uv) << "cell " << c << " corner " << k;
    }
  }

  // Off: the soup is charted as its connectivity says, triangle by triangle.
  apart->SetInputData(soup);
  apart->SetMergeCoincidentPoints(false);
  apart->Update();
  EXPECT_EQ(apart->GetNumberOfCharts(), soup->GetNumberOfCells());
  EXPECT_EQ(Field(apart->GetOutput(), "AtlasMergedPoints"), 0.0);
}

TEST(TxkTextureAtlas, ManyChartsWarnThatGuttersCapTheUtilization)
{
  // 2,000 separate triangles at 256 x 256 with 4-texel gutters: the gutters alone take about
  // 2000 x 16 / 256^2 = 48% of the texture.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  for (int k = 0; k < 2000; ++k)
  {
    const double x = 3.0 * (k % 50), y = 3.0 * (k / 50);
    const vtkIdType ids[3] = { points->InsertNextPoint(x, y, 0), points->InsertNextPoint(x + 1, y, 0),
      points->InsertNextPoint(x, y + 1, 0) };
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> pieces;
  pieces->SetPoints(points);
  pieces->SetPolys(polys);
  TxkMessageCatcher messages;
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputData(pieces);
  atlas->SetResolution(256);
  atlas->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  EXPECT_EQ(atlas->GetNumberOfCharts(), 2000);
  ASSERT_EQ(messages.Warnings().size(), 1U);
  EXPECT_NE(messages.Warnings()[0].find("2000 charts"), std::string::npos) << messages.Warnings()[0];
  EXPECT_NE(messages.Warnings()[0].find("about 48%"), std::string::npos) << messages.Warnings()[0];

  // At 1024 x 1024 they take about 3%: no warning.
  {
    TxkMessageCatcher quiet;
    atlas->SetResolution(1024);
    atlas->Update();
    EXPECT_TRUE(quiet.Warnings().empty());
  }

  // At 96 x 96 with 1-texel gutters (no mip levels) they take about 22%, but the charts, each
  // at least a cell wide with its gutter, cover about 5%: a warning too.
  TxkMessageCatcher low;
  atlas->SetResolution(96);
  atlas->SetMipLevels(0);
  atlas->Update();
  EXPECT_TRUE(low.Errors().empty()) << low.AllErrors();
  EXPECT_EQ(atlas->GetNumberOfCharts(), 2000);
  EXPECT_LT(atlas->GetUtilization(), 0.1);
  ASSERT_EQ(low.Warnings().size(), 1U);
  EXPECT_NE(low.Warnings()[0].find("about 21%"), std::string::npos) << low.Warnings()[0];
  EXPECT_NE(low.Warnings()[0].find("(1 texel)"), std::string::npos) << low.Warnings()[0];
  EXPECT_NE(low.Warnings()[0].find("the charts cover"), std::string::npos) << low.Warnings()[0];
}

// A float sphere a metre across 4e6 from the origin along each axis, where float values are
// 0.25 to 0.5 apart: most of its triangles collapse, and the atlas says why instead of handing
// on a fraction of the surface with a count in the field data. The same sphere in double
// precision keeps every triangle, and no warning.
TEST(TxkTextureAtlas, CollapsedFloatTrianglesFarFromTheOriginAreWarned)
{
  for (const bool floats : { true, false })
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(4000000.0, 4000000.0, 4000000.0);
    sphere->SetRadius(0.5);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(12);
    sphere->SetOutputPointsPrecision(
      floats ? vtkAlgorithm::SINGLE_PRECISION : vtkAlgorithm::DOUBLE_PRECISION);
    vtkNew<vtkTxkTextureAtlas> atlas;
    atlas->SetInputConnection(sphere->GetOutputPort());
    TxkMessageCatcher messages;
    atlas->Update();
    EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
    vtkPolyData* out = atlas->GetOutput();
    const double dropped = Field(out, "AtlasDroppedDegenerateTriangles");
    if (floats)
    {
      EXPECT_GT(dropped, 0.5 * 24 * 2 * (12 - 2));
      ASSERT_EQ(messages.Warnings().size(), 1U);
      const std::string& warning = messages.Warnings()[0];
      EXPECT_NE(warning.find("triangles have (nearly) no area"), std::string::npos) << warning;
      EXPECT_NE(warning.find("stored as float"), std::string::npos) << warning;
    }
    else
    {
      EXPECT_EQ(dropped, 0.0);
      EXPECT_TRUE(messages.Warnings().empty());
    }
  }
}

TEST(TxkTextureAtlas, LongStripsAreCutUnlessMaxChartsForbids)
{
  // A flat strip 100 times longer than wide: whole, it would cover 1% of the texture; cut across
  // its length into pieces side by side, most of it. With MaxCharts 1 it stays whole, and the
  // warning says why.
  vtkNew<vtkPlaneSource> strip;
  strip->SetOrigin(0, 0, 0);
  strip->SetPoint1(100, 0, 0);
  strip->SetPoint2(0, 1, 0);
  strip->SetResolution(200, 2);
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputConnection(strip->GetOutputPort());
  {
    TxkMessageCatcher messages;
    atlas->Update();
    EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
    EXPECT_TRUE(messages.Warnings().empty());
    EXPECT_GT(atlas->GetNumberOfCharts(), 1);
    EXPECT_GT(atlas->GetUtilization(), 0.65);
    EXPECT_EQ(atlas->GetNumberOfOverlaps(), 0);
    EXPECT_EQ(atlas->GetNumberOfFlippedTriangles(), 0);
  }
  TxkMessageCatcher messages;
  atlas->SetMaxCharts(1);
  atlas->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  EXPECT_EQ(atlas->GetNumberOfCharts(), 1);
  EXPECT_LT(atlas->GetUtilization(), 0.02);
  ASSERT_EQ(messages.Warnings().size(), 1U);
  EXPECT_NE(messages.Warnings()[0].find("much longer than wide"), std::string::npos)
    << messages.Warnings()[0];
  EXPECT_NE(messages.Warnings()[0].find("MaxCharts"), std::string::npos) << messages.Warnings()[0];
}

TEST(TxkTextureAtlas, MergeChartsJoinsFoldedPairs)
{
  // 300 hinges (two right triangles folded at 90 degrees along a leg), far apart, at 256 x 256:
  // each triangle is a chart, and where gutters cost this much each hinge's two merge into one
  // flat chart; MergeCharts off keeps them apart.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  for (int k = 0; k < 300; ++k)
  {
    const double x = 3.0 * (k % 20), y = 3.0 * (k / 20);
    const vtkIdType a = points->InsertNextPoint(x, y, 0), b = points->InsertNextPoint(x + 1, y, 0),
                    c = points->InsertNextPoint(x, y + 1, 0), d = points->InsertNextPoint(x, y, 1);
    const vtkIdType first[3] = { a, b, c }, second[3] = { a, c, d };
    polys->InsertNextCell(3, first);
    polys->InsertNextCell(3, second);
  }
  vtkNew<vtkPolyData> hinges;
  hinges->SetPoints(points);
  hinges->SetPolys(polys);
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputData(hinges);
  atlas->SetResolution(256);
  atlas->Update();
  EXPECT_TRUE(atlas->GetMergeCharts());
  EXPECT_EQ(atlas->GetNumberOfCharts(), 300);
  EXPECT_EQ(atlas->GetNumberOfFlippedTriangles(), 0);
  EXPECT_EQ(atlas->GetNumberOfOverlaps(), 0);
  EXPECT_NEAR(atlas->GetL2Stretch(), 1.0, 1e-9); // unfolded flat
  const double merged = atlas->GetUtilization();
  atlas->MergeChartsOff();
  atlas->Update();
  EXPECT_EQ(atlas->GetNumberOfCharts(), 600);
  EXPECT_EQ(atlas->GetNumberOfOverlaps(), 0);
  EXPECT_GT(merged, atlas->GetUtilization());
  // The limits are clamped to at least 1 (no merge can stretch less).
  atlas->SetMergeMaxStretch(0.5);
  atlas->SetMergeMaxLinf(0.5);
  EXPECT_EQ(atlas->GetMergeMaxStretch(), 1.0);
  EXPECT_EQ(atlas->GetMergeMaxLinf(), 1.0);
}

TEST(TxkTextureAtlas, QuadsAreTriangulatedIntoOneUndistortedChart)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(5, 3);
  plane->SetOrigin(0, 0, 0);
  plane->SetPoint1(5, 0, 0);
  plane->SetPoint2(0, 3, 0);
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputConnection(plane->GetOutputPort());
  atlas->SetMipLevels(3);
  atlas->Update();
  vtkPolyData* out = atlas->GetOutput();
  EXPECT_EQ(out->GetNumberOfPolys(), 30);
  EXPECT_EQ(out->GetNumberOfPoints(), 24); // one chart: no seam, no copy
  EXPECT_EQ(atlas->GetNumberOfCharts(), 1);
  EXPECT_NEAR(atlas->GetL2Stretch(), 1.0, 1e-6);
  EXPECT_NEAR(atlas->GetLinfStretch(), 1.0, 1e-6);
  EXPECT_EQ(Field(out, "AtlasGutterTexels"), 8.0);
  // The 5 x 3 rectangle keeps its aspect ratio in uv.
  double bounds[4] = { 1, 1, 0, 0 };
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  for (vtkIdType p = 0; p < tc->GetNumberOfTuples(); ++p)
  {
    bounds[0] = std::min(bounds[0], tc->GetComponent(p, 0));
    bounds[1] = std::min(bounds[1], tc->GetComponent(p, 1));
    bounds[2] = std::max(bounds[2], tc->GetComponent(p, 0));
    bounds[3] = std::max(bounds[3], tc->GetComponent(p, 1));
  }
  const double du = bounds[2] - bounds[0], dv = bounds[3] - bounds[1];
  EXPECT_NEAR(std::max(du, dv) / std::min(du, dv), 5.0 / 3.0, 1e-3);
}

// Quads are split by txk::QuadDiagonal: a jittered grid of convex quads, slanted ones (split
// along their shorter diagonal), arrowheads (split at their reflex point, the only diagonal
// inside). Each quad's two triangles turn like it and add up to its area, so they tile it.
// Polygons with repeated points lose them first: a quad with one is a triangle (which
// vtkTriangleFilter gives a triangle without area), a pentagon with one a quad.
TEST(TxkTextureAtlas, QuadsAreSplitInsideAlongTheirFatterDiagonal)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  std::vector<std::array<double, 2>> corners; // per quad, its 4 corners in order (z = 0)
  auto addQuad = [&](const std::array<std::array<double, 2>, 4>& q) {
    vtkIdType ids[4];
    for (int i = 0; i < 4; ++i)
    {
      ids[i] = points->InsertNextPoint(q[i][0], q[i][1], 0.0);
      corners.push_back(q[i]);
    }
    polys->InsertNextCell(4, ids);
  };
  // Jittered grid cells, each its own points (separate charts do not matter here).
  for (int i = 0; i < 6; ++i)
  {
    for (int j = 0; j < 6; ++j)
    {
      auto jitter = [](int a, int b) { return 0.2 * std::sin(7.0 * a + 3.0 * b); };
      std::array<std::array<double, 2>, 4> q;
      const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
      for (int k = 0; k < 4; ++k)
      {
        const int a = i + di[k], b = j + dj[k];
        q[k] = { a + jitter(a, b), b + jitter(b, a) };
      }
      addQuad(q);
    }
  }
  // Slanted: 1-3 is the shorter diagonal; arrowheads with the reflex point at 3 and at 0.
  addQuad({ { { 10, 0 }, { 13, 0 }, { 14, 1 }, { 11, 1 } } });
  addQuad({ { { 10, 3 }, { 13, 4 }, { 10, 5 }, { 11, 4 } } });
  addQuad({ { { 11, 7 }, { 10, 6 }, { 13, 7 }, { 10, 8 } } });
  const vtkIdType numQuads = polys->GetNumberOfCells();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    const double* x = points->GetPoint(p); // as stored (float)
    corners[p] = { x[0], x[1] };
  }
  // A triangle with its point 1 twice, a quad with its point 2 twice.
  const vtkIdType t0 = points->InsertNextPoint(20, 0, 0), t1 = points->InsertNextPoint(21, 0, 0),
                  t2 = points->InsertNextPoint(20, 1, 0);
  const vtkIdType repeated[4] = { t0, t1, t1, t2 };
  polys->InsertNextCell(4, repeated);
  const vtkIdType q0 = points->InsertNextPoint(22, 0, 0), q1 = points->InsertNextPoint(24, 0, 0),
                  q2 = points->InsertNextPoint(24, 1, 0), q3 = points->InsertNextPoint(22, 1, 0);
  const vtkIdType pentagon[5] = { q0, q1, q2, q2, q3 };
  polys->InsertNextCell(5, pentagon);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  NumberCells(mesh, "InputCell");

  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputData(mesh);
  TxkMessageCatcher messages;
  atlas->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  vtkPolyData* out = atlas->GetOutput();
  auto* outId = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("InputCell"));
  ASSERT_NE(outId, nullptr);
  // Every quad gets two triangles, the repeated-point quad one, the pentagon two.
  ASSERT_EQ(out->GetNumberOfPolys(), 2 * numQuads + 3);
  EXPECT_EQ(Field(out, "AtlasDroppedDegenerateTriangles"), 0);
  EXPECT_EQ(Field(out, "AtlasFlippedTriangles"), 0.0);
  EXPECT_EQ(Field(out, "AtlasOverlappingCharts"), 0.0);
  std::vector<double> area(static_cast<std::size_t>(numQuads + 2), 0.0);
  std::vector<int> count(static_cast<std::size_t>(numQuads + 2), 0);
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (vtkIdType c = 0; c < out->GetNumberOfPolys(); ++c)
  {
    out->GetPolys()->GetCellAtId(c, npts, pts);
    ASSERT_EQ(npts, 3);
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      out->GetPoint(pts[k], x[k]);
    }
    const double twice =
      (x[1][0] - x[0][0]) * (x[2][1] - x[0][1]) - (x[1][1] - x[0][1]) * (x[2][0] - x[0][0]);
    EXPECT_GT(twice, 1e-9) << "triangle " << c << " does not turn like its quad";
    const int quad = outId->GetValue(c);
    ASSERT_GE(quad, 0);
    ASSERT_LT(quad, numQuads + 2);
    area[quad] += 0.5 * twice;
    ++count[quad];
  }
  for (vtkIdType q = 0; q < numQuads; ++q)
  {
    double twice = 0.0; // the shoelace formula
    for (int k = 0; k < 4; ++k)
    {
      const auto& a = corners[4 * q + k];
      const auto& b = corners[4 * q + (k + 1) % 4];
      twice += a[0] * b[1] - a[1] * b[0];
    }
    EXPECT_EQ(count[q], 2) << q;
    EXPECT_NEAR(area[q], 0.5 * twice, 1e-12) << q;
  }
  // The triangle (area 1/2) and the 2 x 1 quad.
  EXPECT_EQ(count[numQuads], 1);
  EXPECT_EQ(area[numQuads], 0.5);
  EXPECT_EQ(count[numQuads + 1], 2);
  EXPECT_EQ(area[numQuads + 1], 2.0);
  // The slanted quad's split is its shorter diagonal: points 1 and 3 are in both triangles.
  std::map<std::array<double, 2>, int> uses;
  for (vtkIdType c = 0; c < out->GetNumberOfPolys(); ++c)
  {
    if (outId->GetValue(c) == 36)
    {
      out->GetPolys()->GetCellAtId(c, npts, pts);
      for (int k = 0; k < 3; ++k)
      {
        double x[3];
        out->GetPoint(pts[k], x);
        ++uses[{ x[0], x[1] }];
      }
    }
  }
  EXPECT_EQ(uses[(std::array<double, 2>{ 13, 0 })], 2);
  EXPECT_EQ(uses[(std::array<double, 2>{ 11, 1 })], 2);
}

// Polygons of more than vtkTxk::LargePolygonPoints points are triangulated by the kernel: VTK's
// ear cut takes quadratic time, and in VTK 9.2 gives a float 40,000-gon no triangle at all (the
// atlas then said "the mesh has no triangle with an area"). Cell data follow every triangle.
TEST(TxkTextureAtlas, PolygonsOfAnySizeAreTriangulatedInFull)
{
  for (const int sides : { 65, 40000 })
  {
    vtkNew<vtkRegularPolygonSource> disc; // float points
    disc->SetNumberOfSides(sides);
    disc->SetGeneratePolyline(false);
    disc->Update();
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(disc->GetOutput());
    // A quad and a strip of 5 points beside the disc, and an id per input cell.
    vtkPoints* points = mesh->GetPoints();
    const vtkIdType first = points->GetNumberOfPoints();
    for (const double y : { 0.0, 0.5 })
    {
      points->InsertNextPoint(2.0, y, 0.0);
      points->InsertNextPoint(2.5, y, 0.0);
    }
    for (int i = 0; i < 5; ++i)
    {
      points->InsertNextPoint(3.0 + 0.5 * (i / 2), 0.5 * (i % 2), 0.0);
    }
    const vtkIdType quad[4] = { first, first + 1, first + 3, first + 2 };
    mesh->GetPolys()->InsertNextCell(4, quad);
    vtkNew<vtkCellArray> strips;
    const vtkIdType strip[5] = { first + 4, first + 5, first + 6, first + 7, first + 8 };
    strips->InsertNextCell(5, strip);
    mesh->SetStrips(strips);
    NumberCells(mesh, "InputCell");

    vtkNew<vtkTxkTextureAtlas> atlas;
    atlas->SetInputData(mesh);
    TxkMessageCatcher messages;
    atlas->Update();
    EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
    EXPECT_TRUE(messages.Warnings().empty()) << messages.Warnings().front();
    vtkPolyData* out = atlas->GetOutput();
    ASSERT_EQ(out->GetNumberOfPolys(), (sides - 2) + 2 + 3) << sides;
    std::map<int, int> triangles;
    auto* outId = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("InputCell"));
    ASSERT_NE(outId, nullptr);
    for (vtkIdType c = 0; c < outId->GetNumberOfValues(); ++c)
    {
      ++triangles[outId->GetValue(c)];
    }
    EXPECT_EQ(triangles[0], sides - 2);
    EXPECT_EQ(triangles[1], 2);
    EXPECT_EQ(triangles[2], 3);
    EXPECT_EQ(Field(out, "AtlasOverlappingCharts"), 0.0);
    EXPECT_EQ(Field(out, "AtlasFlippedTriangles"), 0.0);
    EXPECT_NEAR(atlas->GetL2Stretch(), 1.0, 1e-6); // flat cells: no distortion
  }
}

// A polygon that crosses itself has no tiling: the kernel refuses it, VTK's ear cut gives it only
// part of its triangles, and the atlas says so (and maps what is left).
TEST(TxkTextureAtlas, PolygonsLeftIncompleteAreWarned)
{
  const int lobe = 50; // VTK leaves out part of a figure eight of any size
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 2 * lobe; ++i)
  {
    // A figure eight: the left lobe counter-clockwise, the right one clockwise.
    const double t = 2.0 * M_PI * (i % lobe) / lobe;
    const double side = i < lobe ? -1.0 : 1.0;
    points->InsertNextPoint(side * (1.0 - std::cos(t)), (i < lobe ? 1.0 : -1.0) * std::sin(t), 0.0);
  }
  points->InsertNextPoint(5.0, 0.0, 0.0);
  points->InsertNextPoint(6.0, 0.0, 0.0);
  points->InsertNextPoint(5.0, 1.0, 0.0);
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(2 * lobe);
  for (int i = 0; i < 2 * lobe; ++i)
  {
    polys->InsertCellPoint(i);
  }
  const vtkIdType triangle[3] = { 2 * lobe, 2 * lobe + 1, 2 * lobe + 2 };
  polys->InsertNextCell(3, triangle);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputData(mesh);
  TxkMessageCatcher messages;
  atlas->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  ASSERT_EQ(messages.Warnings().size(), 1U);
  const std::string& warning = messages.Warnings()[0];
  EXPECT_NE(warning.find("1 polygon could not be triangulated in full"), std::string::npos)
    << warning;
  EXPECT_NE(warning.find("polygon 0 of the input's polygons, has 100 points"), std::string::npos)
    << warning;
  EXPECT_GE(atlas->GetOutput()->GetNumberOfPolys(), 1);
}

// A polygon naming a point that is not there crashed the filter (VTK's ear cut read the point):
// now it is dropped and counted like a triangle with such an index, or, alone, an error.
TEST(TxkTextureAtlas, PolygonsWithPointsOutOfRangeAreDropped)
{
  for (const int sides : { 4, 100 })
  {
    for (const bool alone : { false, true })
    {
      vtkNew<vtkRegularPolygonSource> disc;
      disc->SetNumberOfSides(sides);
      disc->SetGeneratePolyline(false);
      disc->Update();
      vtkNew<vtkPolyData> mesh;
      mesh->DeepCopy(disc->GetOutput());
      vtkNew<vtkCellArray> polys;
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      mesh->GetPolys()->GetCellAtId(0, npts, pts);
      std::vector<vtkIdType> ids(pts, pts + npts);
      ids[1] = sides + 1000;
      polys->InsertNextCell(npts, ids.data());
      if (!alone)
      {
        const vtkIdType triangle[3] = { 0, 2, 3 };
        polys->InsertNextCell(3, triangle);
      }
      mesh->SetPolys(polys);
      vtkNew<vtkTxkTextureAtlas> atlas;
      atlas->SetInputData(mesh);
      TxkMessageCatcher messages;
      atlas->Update();
      vtkPolyData* out = atlas->GetOutput();
      if (alone)
      {
        ASSERT_EQ(messages.Errors().size(), 1U) << sides;
        const std::string& error = messages.Errors()[0];
        EXPECT_NE(error.find("all 1 of its triangles name a point index out of range"),
          std::string::npos)
          << error;
        EXPECT_EQ(out->GetNumberOfCells(), 0);
      }
      else
      {
        EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
        EXPECT_EQ(out->GetNumberOfPolys(), 1) << sides;
        EXPECT_EQ(Field(out, "AtlasDroppedDegenerateTriangles"), 1.0);
      }
    }
  }
}

TEST(TxkTextureAtlas, RepairsAndReportsBadTopology)
{
  // A unit square of two triangles, plus: a degenerate triangle, a repeated triangle, a third
  // triangle on the diagonal (non-manifold edge), a quad, a vertex and a line, an unused point.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0.5, 0.5, 1);
  points->InsertNextPoint(9, 9, 9); // unused
  points->InsertNextPoint(3, 0, 0);
  points->InsertNextPoint(4, 0, 0);
  points->InsertNextPoint(4, 1, 0);
  points->InsertNextPoint(3, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType tris[][3] = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 1, 1 }, { 2, 0, 1 }, { 0, 2, 4 } };
  for (const auto& t : tris)
  {
    polys->InsertNextCell(3, t);
  }
  const vtkIdType quad[4] = { 6, 7, 8, 9 };
  polys->InsertNextCell(4, quad);
  vtkNew<vtkCellArray> verts, lines;
  const vtkIdType vert[1] = { 5 };
  verts->InsertNextCell(1, vert);
  const vtkIdType line[2] = { 0, 5 };
  lines->InsertNextCell(2, line);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->SetVerts(verts);
  mesh->SetLines(lines);
  vtkNew<vtkIntArray> tag; // verts, lines, then polys
  tag->SetName("Tag");
  for (int v : { -1, -2, 10, 11, 12, 13, 14, 15 })
  {
    tag->InsertNextValue(v);
  }
  mesh->GetCellData()->AddArray(tag);

  TxkMessageCatcher messages;
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputData(mesh);
  atlas->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  vtkPolyData* out = atlas->GetOutput();
  EXPECT_EQ(out->GetNumberOfVerts(), 0);
  EXPECT_EQ(out->GetNumberOfLines(), 0);
  // Kept: 0-1-2, 0-2-3, 0-2-4 and the quad's two triangles.
  ASSERT_EQ(out->GetNumberOfPolys(), 5);
  EXPECT_EQ(Field(out, "AtlasDroppedDegenerateTriangles"), 1);
  EXPECT_EQ(Field(out, "AtlasDroppedDuplicateTriangles"), 1);
  EXPECT_EQ(Field(out, "AtlasNonManifoldEdges"), 1);
  EXPECT_EQ(Field(out, "AtlasUnreferencedPoints"), 1);
  EXPECT_EQ(Field(out, "AtlasFlippedTriangles"), 0);
  EXPECT_EQ(Field(out, "AtlasOverlappingTrianglePairs"), 0);
  // The three triangles on the non-manifold diagonal are three charts, the quad one more.
  EXPECT_EQ(atlas->GetNumberOfCharts(), 4);
  // Cell data follow the polygons (the quad's value to both of its triangles).
  vtkDataArray* outTag = out->GetCellData()->GetArray("Tag");
  ASSERT_NE(outTag, nullptr);
  std::multiset<double> values;
  for (vtkIdType c = 0; c < 5; ++c)
  {
    values.insert(outTag->GetTuple1(c));
  }
  EXPECT_EQ(values, (std::multiset<double>{ 10, 11, 14, 15, 15 }));
}

TEST(TxkTextureAtlas, MaterialBoundariesAndFeatureEdgesSplitCharts)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  plane->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(plane->GetOutput());
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    material->InsertNextValue(c < 8 ? 0 : 1);
  }
  mesh->GetCellData()->AddArray(material);
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputData(mesh);
  atlas->Update();
  EXPECT_EQ(atlas->GetNumberOfCharts(), 1);
  atlas->SetMaterialArrayName("Material");
  atlas->Update();
  EXPECT_EQ(atlas->GetNumberOfCharts(), 2);

  // A cube: sharp edges at 90 degrees; with a 100 degree normal limit charts would cross them
  // unless feature edges are respected.
  auto cubeLike = Sphere(4, 3); // an octahedron-like solid with sharp edges
  vtkNew<vtkTxkTextureAtlas> sharp;
  sharp->SetInputData(cubeLike);
  sharp->SetMaxNormalDeviation(100.0);
  sharp->Update();
  const int loose = sharp->GetNumberOfCharts();
  sharp->RespectFeatureEdgesOn();
  sharp->SetFeatureAngle(30.0);
  sharp->Update();
  EXPECT_GT(sharp->GetNumberOfCharts(), loose);
  EXPECT_EQ(sharp->GetNumberOfFlippedTriangles(), 0);
}

// Material values of every type are compared exactly: cast to int, 0.2 and 0.7 were one
// material, and so were 2^32 and 2^33 (and 1e10 and 2e10, out of int's range).
TEST(TxkTextureAtlas, MaterialValuesOfAnyTypeAreComparedExactly)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  plane->Update();
  const std::array<double, 2> floats{ 0.2, 0.7 }, doubles{ 1e10, 2e10 }, signs{ -0.0, 0.0 };
  const std::array<long long, 2> wide{ 1LL << 32, 1LL << 33 }, negative{ -1, 1 };
  const std::array<unsigned long long, 2> huge{ ~0ULL, ~0ULL - 1 };
  auto charts = [&](vtkDataArray* material, auto values) {
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(plane->GetOutput());
    material->SetName("Material");
    material->SetNumberOfTuples(mesh->GetNumberOfCells());
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      material->SetVariantValue(c, vtkVariant(values[c < 8 ? 0 : 1]));
    }
    mesh->GetCellData()->AddArray(material);
    vtkNew<vtkTxkTextureAtlas> atlas;
    atlas->SetInputData(mesh);
    atlas->SetMaterialArrayName("Material");
    atlas->Update();
    // No chart holds two materials.
    vtkPolyData* out = atlas->GetOutput();
    vtkDataArray* chart = out->GetCellData()->GetArray("ChartId");
    vtkDataArray* kept = out->GetCellData()->GetArray("Material");
    EXPECT_TRUE(chart && kept);
    const bool floating = material->GetDataType() == VTK_FLOAT || material->GetDataType() == VTK_DOUBLE;
    std::map<int, std::set<std::string>> materials;
    for (vtkIdType c = 0; chart && kept && c < out->GetNumberOfCells(); ++c)
    {
      // Floating values as numbers (-0 is 0), integers as their digits (exact to 64 bits).
      materials[static_cast<int>(chart->GetTuple1(c))].insert(floating
          ? std::to_string(kept->GetTuple1(c) + 0.0)
          : kept->GetVariantValue(c).ToString());
    }
    for (const auto& entry : materials)
    {
      EXPECT_EQ(entry.second.size(), 1u) << material->GetClassName() << ", chart " << entry.first;
    }
    return atlas->GetNumberOfCharts();
  };
  EXPECT_EQ(charts(vtkSmartPointer<vtkFloatArray>::New(), floats), 2);
  EXPECT_EQ(charts(vtkSmartPointer<vtkDoubleArray>::New(), doubles), 2);
  EXPECT_EQ(charts(vtkSmartPointer<vtkTypeInt64Array>::New(), wide), 2);
  EXPECT_EQ(charts(vtkSmartPointer<vtkTypeInt64Array>::New(), negative), 2);
  EXPECT_EQ(charts(vtkSmartPointer<vtkTypeUInt64Array>::New(), huge), 2);
  // -0 and 0 are one value.
  EXPECT_EQ(charts(vtkSmartPointer<vtkDoubleArray>::New(), signs), 1);
}

// FeatureAngle 0 makes every edge that is not flat a feature (0 read as "no feature edges" in the
// kernel: the sphere got the charts it gets with feature edges off); flat edges stay inside.
TEST(TxkTextureAtlas, FeatureAngleZeroCutsEveryCreaseButNotFlatEdges)
{
  auto sphere = Sphere(12, 8);
  auto charts = [](vtkPolyData* mesh, bool respect, double angle) {
    vtkNew<vtkTxkTextureAtlas> atlas;
    atlas->SetInputData(mesh);
    atlas->SetRespectFeatureEdges(respect);
    atlas->SetFeatureAngle(angle);
    atlas->Update();
    EXPECT_EQ(atlas->GetNumberOfFlippedTriangles(), 0);
    return atlas->GetNumberOfCharts();
  };
  const int off = charts(sphere, false, 0.0);
  const int tiny = charts(sphere, true, 0.001);
  EXPECT_GT(tiny, off);
  EXPECT_EQ(charts(sphere, true, 0.0), tiny);
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(6, 6);
  plane->SetNormal(0.3, -0.5, 0.8); // normals that differ by rounding
  plane->Update();
  EXPECT_EQ(charts(plane->GetOutput(), true, 0.0), 1);
}

// The input's texture coordinates under another name stay (as an ordinary array: SetTCoords
// replaced the array in that role, so vtkPlaneSource's "TextureCoordinates" were lost), and the
// new TCoords are doubles whose triangles all have area: rounded to float, needles of a torus's
// seam lost theirs.
TEST(TxkTextureAtlas, InputTextureCoordinatesStayAndTheNewOnesHaveArea)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(3, 3);
  plane->Update();
  ASSERT_NE(plane->GetOutput()->GetPointData()->GetTCoords(), nullptr);
  const std::string inputName = plane->GetOutput()->GetPointData()->GetTCoords()->GetName();
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputConnection(plane->GetOutputPort());
  atlas->Update();
  vtkPointData* points = atlas->GetOutput()->GetPointData();
  ASSERT_NE(points->GetTCoords(), nullptr);
  EXPECT_STREQ(points->GetTCoords()->GetName(), "TCoords");
  EXPECT_EQ(points->GetTCoords()->GetDataType(), VTK_DOUBLE);
  vtkDataArray* kept = points->GetArray(inputName.c_str());
  ASSERT_NE(kept, nullptr) << inputName;
  EXPECT_EQ(kept->GetNumberOfTuples(), atlas->GetOutput()->GetNumberOfPoints());

  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkParametricFunctionSource> surface;
  surface->SetParametricFunction(torus);
  surface->Update();
  vtkNew<vtkTxkTextureAtlas> torusAtlas;
  torusAtlas->SetInputConnection(surface->GetOutputPort());
  torusAtlas->Update();
  vtkPolyData* out = torusAtlas->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 0);
  EXPECT_EQ(torusAtlas->GetNumberOfFlippedTriangles(), 0);
  vtkDataArray* uv = out->GetPointData()->GetTCoords();
  ASSERT_NE(uv, nullptr);
  vtkIdType withoutArea = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    out->GetPolys()->GetCellAtId(c, n, ids);
    ASSERT_EQ(n, 3);
    double a[3], b[3], p[3];
    uv->GetTuple(ids[0], a);
    uv->GetTuple(ids[1], b);
    uv->GetTuple(ids[2], p);
    const double area = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    withoutArea += area > 0.0 ? 0 : 1;
  }
  EXPECT_EQ(withoutArea, 0);
}

TEST(TxkTextureAtlas, MaxChartTrianglesAndAreaBoundEveryChart)
{
  // A flat square: one chart without a limit, several of at most 50 triangles with one, or of
  // at most 0.2 of area.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(10, 10);
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputConnection(plane->GetOutputPort());
  EXPECT_EQ(atlas->GetMaxChartTriangles(), 20000);
  atlas->Update();
  EXPECT_EQ(atlas->GetNumberOfCharts(), 1);
  atlas->SetMaxChartTriangles(50);
  atlas->Update();
  EXPECT_GE(atlas->GetNumberOfCharts(), 4); // 200 triangles
  vtkDataArray* counts = atlas->GetOutput()->GetFieldData()->GetArray("ChartTriangleCount");
  ASSERT_NE(counts, nullptr);
  EXPECT_EQ(counts->GetNumberOfTuples(), atlas->GetNumberOfCharts());
  for (vtkIdType c = 0; c < counts->GetNumberOfTuples(); ++c)
  {
    EXPECT_LE(counts->GetTuple1(c), 50.0);
    EXPECT_GE(counts->GetTuple1(c), 1.0);
  }
  EXPECT_EQ(atlas->GetNumberOfFlippedTriangles(), 0);
  EXPECT_EQ(atlas->GetOutput()->GetNumberOfPolys(), 200);

  // MaxChartArea likewise: the unit square in charts of at most 0.2.
  atlas->SetMaxChartTriangles(0);
  atlas->SetMaxChartArea(0.2);
  atlas->Update();
  EXPECT_GE(atlas->GetNumberOfCharts(), 5);
  vtkDataArray* areas = atlas->GetOutput()->GetFieldData()->GetArray("ChartSurfaceArea");
  ASSERT_NE(areas, nullptr);
  EXPECT_EQ(areas->GetNumberOfTuples(), atlas->GetNumberOfCharts());
  for (vtkIdType c = 0; c < areas->GetNumberOfTuples(); ++c)
  {
    EXPECT_LE(areas->GetTuple1(c), 0.2 * (1.0 + 1e-12));
  }
  EXPECT_EQ(atlas->GetOutput()->GetNumberOfPolys(), 200);
}

TEST(TxkTextureAtlas, BadInputGivesOneErrorAndAnEmptyOutput)
{
  vtkNew<vtkTxkTextureAtlas> atlas;
  {
    TxkMessageCatcher messages;
    vtkNew<vtkPolyData> empty;
    atlas->SetInputData(empty);
    atlas->Update();
    EXPECT_EQ(messages.Errors().size(), 1U) << messages.AllErrors();
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfPoints(), 0);
  }
  {
    TxkMessageCatcher messages;
    auto sphere = Sphere(8, 6);
    sphere->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
    atlas->SetInputData(sphere);
    atlas->Update();
    EXPECT_EQ(messages.Errors().size(), 1U) << messages.AllErrors();
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfCells(), 0);
  }
  {
    TxkMessageCatcher messages;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(2, 0, 0);
    vtkNew<vtkCellArray> polys;
    const vtkIdType tri[3] = { 0, 1, 2 }; // collinear: no area
    polys->InsertNextCell(3, tri);
    vtkNew<vtkPolyData> flat;
    flat->SetPoints(points);
    flat->SetPolys(polys);
    atlas->SetInputData(flat);
    atlas->Update();
    EXPECT_EQ(messages.Errors().size(), 1U) << messages.AllErrors();
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfCells(), 0);
  }
  {
    // A point array one short: the output's point copies would read past its end.
    TxkMessageCatcher messages;
    auto sphere = Sphere(8, 6);
    txktest::AddArrayOfLength(sphere->GetPointData(), "Short", sphere->GetNumberOfPoints() - 1);
    atlas->SetInputData(sphere);
    atlas->Update();
    ASSERT_EQ(messages.Errors().size(), 1U) << messages.AllErrors();
    EXPECT_NE(messages.Errors()[0].find("Point array 'Short' has"), std::string::npos)
      << messages.Errors()[0];
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfCells(), 0);
  }
  {
    TxkMessageCatcher messages;
    atlas->SetInputData(Sphere(8, 6));
    atlas->SetMaterialArrayName("NoSuchArray");
    atlas->Update();
    EXPECT_EQ(messages.Errors().size(), 1U) << messages.AllErrors();
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfCells(), 0);
    atlas->SetMaterialArrayName(nullptr);
  }
  {
    // No chart has an L2 stretch under 1.
    TxkMessageCatcher messages;
    atlas->SetInputData(Sphere(8, 6));
    atlas->SetMaxChartStretch(0.5);
    atlas->Update();
    EXPECT_EQ(messages.Errors().size(), 1U) << messages.AllErrors();
    EXPECT_NE(messages.AllErrors().find("stretch"), std::string::npos) << messages.AllErrors();
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfCells(), 0);
  }
}

// A sphere without its southern cap, charted with a normal limit of 179 degrees: one chart far
// from flat, whose conformal map shrinks its southern part. MaxChartStretch (1.5) splits it
// until every chart is within the limit; 0 keeps the one stretched chart.
TEST(TxkTextureAtlas, MaxChartStretchSplitsChartsFarFromFlat)
{
  vtkNew<vtkSphereSource> cap;
  cap->SetThetaResolution(48);
  cap->SetPhiResolution(24);
  cap->SetEndPhi(160.0);
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputConnection(cap->GetOutputPort());
  atlas->SetMaxNormalDeviation(179.0);
  EXPECT_EQ(atlas->GetMaxChartStretch(), 1.5);
  auto largestChartStretch = [&atlas]() {
    vtkDataArray* l2 = atlas->GetOutput()->GetFieldData()->GetArray("ChartL2Stretch");
    EXPECT_NE(l2, nullptr);
    return l2 ? l2->GetRange(0)[1] : 0.0;
  };
  TxkMessageCatcher messages;
  atlas->SetMaxChartStretch(0.0);
  atlas->Update();
  const int looseCharts = atlas->GetNumberOfCharts();
  const double looseL2 = atlas->GetL2Stretch(), looseLargest = largestChartStretch();
  EXPECT_GT(looseLargest, 1.5);
  atlas->SetMaxChartStretch(1.5);
  atlas->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  EXPECT_GT(atlas->GetNumberOfCharts(), looseCharts);
  EXPECT_LE(largestChartStretch(), 1.5);
  EXPECT_LT(atlas->GetL2Stretch(), looseL2);
  EXPECT_EQ(atlas->GetNumberOfFlippedTriangles(), 0);
  EXPECT_EQ(atlas->GetNumberOfOverlaps(), 0);
  std::printf("capless sphere at 179 degrees: %d charts, L2 %.3f (largest %.3f) without the "
              "limit; %d charts, L2 %.3f (largest %.3f) with 1.5\n",
    looseCharts, looseL2, looseLargest, atlas->GetNumberOfCharts(), atlas->GetL2Stretch(),
    largestChartStretch());
}

// Charts are flattened on vtkSMPTools' threads: three STDThread threads give the sequential
// backend's atlas, bit for bit, on a bumpy sphere whose charts split and fall back.
TEST(TxkTextureAtlas, ThreadsGiveTheSequentialAtlas)
{
  auto sphere = Sphere(120, 60);
  vtkPoints* points = sphere->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    const double bump = 1.0 + 0.12 * std::sin(23.0 * x[0]) * std::cos(19.0 * x[1] + 17.0 * x[2]);
    points->SetPoint(p, bump * x[0], bump * x[1], bump * x[2]);
  }
  std::vector<double> results[2];
  vtkIdType charts[2] = { 0, 0 };
  const vtkSMPTools::Config configs[2] = { { 1, "Sequential", false }, { 3, "STDThread", false } };
  for (int b = 0; b < 2; ++b)
  {
    vtkSMPTools::LocalScope(configs[b], [&]() {
      EXPECT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads() > 1, b == 1);
      TxkMessageCatcher messages;
      vtkNew<vtkTxkTextureAtlas> atlas;
      atlas->SetInputData(sphere);
      atlas->Update();
      EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
      vtkPolyData* out = atlas->GetOutput();
      vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
      vtkDataArray* chart = out->GetCellData()->GetArray("ChartId");
      ASSERT_TRUE(tcoords && chart);
      charts[b] = static_cast<vtkIdType>(Field(out, "AtlasChartCount"));
      for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
      {
        results[b].insert(results[b].end(), { tcoords->GetComponent(p, 0),
                                              tcoords->GetComponent(p, 1), out->GetPoint(p)[0] });
      }
      for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
      {
        results[b].push_back(chart->GetTuple1(c));
      }
    });
  }
  EXPECT_GT(charts[0], 20);
  EXPECT_EQ(charts[0], charts[1]);
  EXPECT_EQ(results[0], results[1]);
  EXPECT_FALSE(results[0].empty());
}

TEST(TxkTextureAtlas, ReportsProgressAndStopsWhenAborted)
{
  // A sphere of 24,000 triangles on three threads: progress events rising from 0 to 1, several
  // during flattening (the executive sends 0 and 1 around any filter); an observer that sets AbortExecute halfway gets an empty output
  // and no error; the next update makes the whole atlas again (the filter clears the flag).
  auto sphere = Sphere(200, 62);
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 3, "STDThread", false }, [&]() {
    vtkNew<vtkTxkTextureAtlas> atlas;
    atlas->SetInputData(sphere);
    std::vector<double> fractions;
    double abortAt = 2.0; // never
    vtkNew<vtkCallbackCommand> observer;
    struct Watch
    {
      std::vector<double>* Fractions;
      double* AbortAt;
    } watch{ &fractions, &abortAt };
    observer->SetClientData(&watch);
    observer->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void* callData) {
      auto* w = static_cast<Watch*>(clientData);
      const double fraction = *static_cast<double*>(callData);
      w->Fractions->push_back(fraction);
      if (fraction >= *w->AbortAt)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
    atlas->AddObserver(vtkCommand::ProgressEvent, observer);
    {
      TxkMessageCatcher messages;
      atlas->Update();
      EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
    }
    const vtkIdType cells = atlas->GetOutput()->GetNumberOfCells();
    EXPECT_EQ(cells, sphere->GetNumberOfCells());
    ASSERT_FALSE(fractions.empty());
    EXPECT_EQ(fractions.front(), 0.0);
    EXPECT_EQ(fractions.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_GE(std::count_if(fractions.begin(), fractions.end(), [](double f) { return f > 0.12 && f < 0.65; }), 5);

    fractions.clear();
    abortAt = 0.3;
    atlas->Modified();
    {
      TxkMessageCatcher messages;
      atlas->Update();
      EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
      EXPECT_TRUE(messages.Warnings().empty());
    }
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(atlas->GetNumberOfCharts(), 0);
    // The atlas stopped at its first report from 0.3 on (the executive adds a last 1.0).
    EXPECT_EQ(std::count_if(fractions.begin(), fractions.end(),
                [](double f) { return f >= 0.3 && f < 1.0; }),
      1);

    abortAt = 2.0;
    atlas->Modified();
    atlas->Update();
    EXPECT_EQ(atlas->GetOutput()->GetNumberOfCells(), cells);
  });
}

TEST(TxkTextureAtlas, MaxChartsNotReachedWarns)
{
  // A closed sphere is no disk: 2 charts at least. MaxCharts 1 gives 2 and says why; MaxCharts 2
  // is met without a word.
  auto sphere = Sphere(48, 24);
  vtkNew<vtkTxkTextureAtlas> atlas;
  atlas->SetInputData(sphere);
  atlas->SetMaxCharts(1);
  {
    TxkMessageCatcher messages;
    atlas->Update();
    EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
    EXPECT_EQ(atlas->GetNumberOfCharts(), 2);
    ASSERT_EQ(messages.Warnings().size(), 1U);
    EXPECT_NE(messages.Warnings()[0].find("MaxCharts is 1 but the atlas has 2 charts"), std::string::npos)
      << messages.Warnings()[0];
  }
  atlas->SetMaxCharts(2);
  TxkMessageCatcher messages;
  atlas->Update();
  EXPECT_EQ(atlas->GetNumberOfCharts(), 2);
  EXPECT_TRUE(messages.Warnings().empty());
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
}
