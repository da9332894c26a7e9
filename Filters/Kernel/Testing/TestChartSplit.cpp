#include "txk/BoxMapping.h"
#include "txk/ChartSplit.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <thread>
#include <utility>
#include <vector>

namespace
{

// A small mesh owned by the test, viewed as a txk::ChartMesh.
struct TestMesh
{
  std::vector<std::uint8_t> Chart;
  std::vector<txk::SeamIndex> Offsets{ 0 };
  std::vector<txk::SeamIndex> Connectivity;
  std::vector<unsigned char> KeepCell;

  txk::SeamIndex AddPoint(int chart)
  {
    this->Chart.push_back(static_cast<std::uint8_t>(chart));
    return static_cast<txk::SeamIndex>(this->Chart.size()) - 1;
  }
  void AddCell(std::initializer_list<txk::SeamIndex> ids)
  {
    this->Connectivity.insert(this->Connectivity.end(), ids.begin(), ids.end());
    this->Offsets.push_back(static_cast<txk::SeamIndex>(this->Connectivity.size()));
  }
  txk::SeamIndex NumberOfPoints() const { return static_cast<txk::SeamIndex>(this->Chart.size()); }
  txk::SeamIndex NumberOfCells() const { return static_cast<txk::SeamIndex>(this->Offsets.size()) - 1; }

  txk::ChartMesh View() const
  {
    txk::ChartMesh mesh;
    mesh.NumberOfPoints = this->NumberOfPoints();
    mesh.ChartOfPoint = this->Chart.data();
    mesh.Offsets = this->Offsets.data();
    mesh.NumberOfCells = this->NumberOfCells();
    mesh.Connectivity = this->Connectivity.data();
    mesh.KeepCell = this->KeepCell.empty() ? nullptr : this->KeepCell.data();
    return mesh;
  }
};

txk::ChartSplitResult Split(const TestMesh& mesh, const txk::ChartSplitOptions& options = {})
{
  txk::ChartSplitFailure failure;
  auto result = txk::SplitCharts(mesh.View(), options, &failure);
  EXPECT_TRUE(result.has_value()) << txk::Describe(failure);
  return result ? *result : txk::ChartSplitResult{};
}

// The input point an output point stands for, and the chart it is in.
txk::SeamIndex Source(const TestMesh& mesh, const txk::ChartSplitResult& r, txk::SeamIndex id)
{
  return id < mesh.NumberOfPoints() ? id : r.SourcePoints[id - mesh.NumberOfPoints()];
}
int ChartOf(const TestMesh& mesh, const txk::ChartSplitResult& r, txk::SeamIndex id)
{
  return id < mesh.NumberOfPoints() ? mesh.Chart[id] : r.CopyChart[id - mesh.NumberOfPoints()];
}

// Every cell's points, after the split, are in the cell's chart and stand for its input points.
void ExpectOneChartPerCell(const TestMesh& mesh, const txk::ChartSplitResult& r)
{
  ASSERT_EQ(r.Connectivity.size(), mesh.Connectivity.size());
  ASSERT_EQ(r.ChartOfCell.size(), static_cast<std::size_t>(mesh.NumberOfCells()));
  for (txk::SeamIndex cell = 0; cell < mesh.NumberOfCells(); ++cell)
  {
    for (txk::SeamIndex k = mesh.Offsets[cell]; k < mesh.Offsets[cell + 1]; ++k)
    {
      const txk::SeamIndex id = r.Connectivity[k];
      EXPECT_EQ(Source(mesh, r, id), mesh.Connectivity[k]) << "cell " << cell;
      EXPECT_EQ(ChartOf(mesh, r, id), r.ChartOfCell[cell]) << "cell " << cell;
    }
  }
}

} // namespace

TEST(ChartSplit, SingleChartMeshIsUnchanged)
{
  TestMesh mesh;
  for (int i = 0; i < 4; ++i)
  {
    mesh.AddPoint(3);
  }
  mesh.AddCell({ 0, 1, 2 });
  mesh.AddCell({ 0, 2, 3 });
  const auto r = Split(mesh);
  EXPECT_TRUE(r.SourcePoints.empty());
  EXPECT_EQ(r.Connectivity, mesh.Connectivity);
  EXPECT_EQ(r.ChartOfCell, (std::vector<std::uint8_t>{ 3, 3 }));
}

TEST(ChartSplit, MajorityChartWinsAndMinorityPointsAreCopied)
{
  TestMesh mesh;
  const auto a = mesh.AddPoint(0);
  const auto b = mesh.AddPoint(0);
  const auto c = mesh.AddPoint(2);
  mesh.AddCell({ a, b, c });
  const auto r = Split(mesh);
  ASSERT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ c }));
  EXPECT_EQ(r.CopyChart, (std::vector<std::uint8_t>{ 0 }));
  EXPECT_EQ(r.ChartOfCell[0], 0);
  EXPECT_EQ(r.Connectivity, (std::vector<txk::SeamIndex>{ a, b, 3 }));
  ExpectOneChartPerCell(mesh, r);
}

TEST(ChartSplit, TiesGoToTheLowestChartWhateverThePointOrder)
{
  TestMesh mesh;
  const auto p = mesh.AddPoint(4);
  const auto q = mesh.AddPoint(1);
  const auto s = mesh.AddPoint(5);
  mesh.AddCell({ p, q, s });
  mesh.AddCell({ s, p, q });
  const auto r = Split(mesh);
  EXPECT_EQ(r.ChartOfCell, (std::vector<std::uint8_t>{ 1, 1 }));
  // Both cells share the copies of p and s in chart 1.
  EXPECT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ p, s }));
  EXPECT_EQ(r.CopyChart, (std::vector<std::uint8_t>{ 1, 1 }));
  ExpectOneChartPerCell(mesh, r);
}

TEST(ChartSplit, NeighboursOnTheSameChartShareCopiesAndOthersGetTheirOwn)
{
  // A strip of quads across a chart border: points 0..3 in chart 0, 4..7 in chart 1.
  //   0 - 1 - 2 - 3      (chart 0)
  //   4 - 5 - 6 - 7      (chart 1)
  // plus two triangles leaning on the border: {1, 2, 5} (chart 0) and {5, 6, 2} (chart 1).
  TestMesh mesh;
  for (int i = 0; i < 8; ++i)
  {
    mesh.AddPoint(i < 4 ? 0 : 1);
  }
  mesh.AddCell({ 0, 1, 5 });
  mesh.AddCell({ 1, 2, 5 });
  mesh.AddCell({ 5, 6, 2 });
  mesh.AddCell({ 6, 7, 2 });
  const auto r = Split(mesh);
  EXPECT_EQ(r.ChartOfCell, (std::vector<std::uint8_t>{ 0, 0, 1, 1 }));
  // Point 5 needs one copy in chart 0 (shared by cells 0 and 1), point 2 one in chart 1.
  EXPECT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ 2, 5 }));
  EXPECT_EQ(r.CopyChart, (std::vector<std::uint8_t>{ 1, 0 }));
  EXPECT_EQ(r.Connectivity[2], r.Connectivity[5]); // the shared copy of 5
  EXPECT_EQ(r.Connectivity[8], r.Connectivity[11]); // the shared copy of 2
  ExpectOneChartPerCell(mesh, r);
}

TEST(ChartSplit, OnePointCanGetCopiesInSeveralCharts)
{
  // A box corner: point 0 in chart 0 meets three triangles that each take another chart.
  TestMesh mesh;
  const auto corner = mesh.AddPoint(0);
  for (int chart : { 2, 2, 4, 4, 5, 5 })
  {
    mesh.AddPoint(chart);
  }
  mesh.AddCell({ corner, 1, 2 });
  mesh.AddCell({ corner, 3, 4 });
  mesh.AddCell({ corner, 5, 6 });
  const auto r = Split(mesh);
  EXPECT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ 0, 0, 0 }));
  EXPECT_EQ(r.CopyChart, (std::vector<std::uint8_t>{ 2, 4, 5 }));
  ExpectOneChartPerCell(mesh, r);
}

TEST(ChartSplit, KeptAndEmptyCellsStayAsTheyAre)
{
  TestMesh mesh;
  mesh.AddPoint(0);
  mesh.AddPoint(1);
  mesh.AddCell({ 0, 1 }); // e.g. a line
  mesh.AddCell({});
  mesh.KeepCell = { 1, 0 };
  const auto r = Split(mesh);
  EXPECT_TRUE(r.SourcePoints.empty());
  EXPECT_EQ(r.Connectivity, mesh.Connectivity);
  EXPECT_EQ(r.ChartOfCell, (std::vector<std::uint8_t>{ 0, txk::NoChart }));
}

TEST(ChartSplit, ParallelScheduleGivesTheSameResult)
{
  // A long band of triangles whose charts change every few points.
  TestMesh mesh;
  const int n = 5000;
  for (int i = 0; i < 2 * n; ++i)
  {
    mesh.AddPoint((i / 2 / 7) % 6);
  }
  for (int i = 0; i + 1 < n; ++i)
  {
    const txk::SeamIndex a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    mesh.AddCell({ a, b, c });
    mesh.AddCell({ c, b, d });
  }
  const auto serial = Split(mesh);
  txk::ChartSplitOptions options;
  options.Parallel = [](txk::SeamIndex count,
                       const std::function<void(txk::SeamIndex, txk::SeamIndex)>& body) {
    std::vector<std::thread> threads;
    const txk::SeamIndex chunk = 97;
    for (txk::SeamIndex begin = 0; begin < count; begin += chunk)
    {
      threads.emplace_back(body, begin, std::min(count, begin + chunk));
    }
    for (auto& t : threads)
    {
      t.join();
    }
  };
  const auto parallel = Split(mesh, options);
  EXPECT_FALSE(serial.SourcePoints.empty());
  EXPECT_EQ(serial.Connectivity, parallel.Connectivity);
  EXPECT_EQ(serial.SourcePoints, parallel.SourcePoints);
  EXPECT_EQ(serial.CopyChart, parallel.CopyChart);
  ExpectOneChartPerCell(mesh, parallel);
  // Copies are unique per (source, chart).
  std::set<std::pair<txk::SeamIndex, int>> keys;
  for (std::size_t k = 0; k < parallel.SourcePoints.size(); ++k)
  {
    EXPECT_TRUE(keys.insert({ parallel.SourcePoints[k], parallel.CopyChart[k] }).second);
    EXPECT_NE(parallel.CopyChart[k], mesh.Chart[parallel.SourcePoints[k]]);
  }
}

TEST(ChartSplit, BadInputIsReportedWithTheLowestOffendingCell)
{
  TestMesh mesh;
  mesh.AddPoint(0);
  mesh.AddPoint(7);
  mesh.AddCell({ 0 });
  mesh.AddCell({ 0, 1 });
  mesh.AddCell({ 0, 9 });
  txk::ChartSplitFailure failure;
  EXPECT_FALSE(txk::SplitCharts(mesh.View(), {}, &failure));
  EXPECT_EQ(failure.Error, txk::ChartSplitError::BadChart);
  EXPECT_EQ(failure.Cell, 1);
  EXPECT_EQ(failure.Point, 1);
  EXPECT_NE(txk::Describe(failure).find("cell 1"), std::string::npos);

  txk::ChartSplitOptions eight;
  eight.NumberOfCharts = 8;
  EXPECT_FALSE(txk::SplitCharts(mesh.View(), eight, &failure));
  EXPECT_EQ(failure.Error, txk::ChartSplitError::PointOutOfRange);
  EXPECT_EQ(failure.Cell, 2);
  EXPECT_EQ(failure.Point, 9);

  txk::ChartSplitOptions none;
  none.NumberOfCharts = 0;
  EXPECT_FALSE(txk::SplitCharts(mesh.View(), none, &failure));
  EXPECT_EQ(failure.Error, txk::ChartSplitError::BadChartCount);

  TestMesh decreasing = mesh;
  decreasing.Offsets = { 0, 2, 1, 5 };
  EXPECT_FALSE(txk::SplitCharts(decreasing.View(), eight, &failure));
  EXPECT_EQ(failure.Error, txk::ChartSplitError::BadOffsets);
  EXPECT_EQ(failure.Cell, 1);
}

namespace
{
txk::BoxMapping UnitBox()
{
  txk::BoxFrame frame;
  frame.Center = { 1, 2, 3 };
  frame.Size = { 2, 4, 6 }; // spans [0,2] x [0,4] x [0,6]
  auto box = txk::BoxMapping::Create(frame);
  EXPECT_TRUE(box.has_value());
  return *box;
}
} // namespace

TEST(BoxMapUnfolded, OnItsOwnFaceItIsTheFaceMap)
{
  const auto box = UnitBox();
  for (const glm::dvec3 p : { glm::dvec3(2, 1, 5), glm::dvec3(2, 3.5, 0.5) })
  {
    const glm::dvec2 own = box.Map(p, txk::BoxFace::PlusX);
    const glm::dvec2 unfolded = box.MapUnfolded(p, txk::BoxFace::PlusX, txk::BoxFace::PlusX);
    EXPECT_NEAR(glm::length(own - unfolded), 0.0, 1e-15);
  }
}

TEST(BoxMapUnfolded, AdjacentFaceUnfoldsBeyondTheSharedEdgeByItsDistance)
{
  const auto box = UnitBox();
  // On +Y (y = 4), 0.5 from the edge x = 2 it shares with +X, at z = 3.
  const glm::dvec3 p(1.5, 4, 3);
  const glm::dvec2 uv = box.MapUnfolded(p, txk::BoxFace::PlusY, txk::BoxFace::PlusX);
  // +X's a runs along +Y over 4 units: a = 1 + 0.5/4; its b runs along +Z: b = 0.5.
  EXPECT_NEAR(uv.x, (0 + 1.0 + 0.5 / 4.0) / 3.0, 1e-15);
  EXPECT_NEAR(uv.y, 0.25, 1e-15);
  // On the shared edge itself it agrees with both faces' maps.
  const glm::dvec3 edge(2, 4, 1.5);
  EXPECT_NEAR(glm::length(box.MapUnfolded(edge, txk::BoxFace::PlusY, txk::BoxFace::PlusX) -
                box.Map(edge, txk::BoxFace::PlusX)),
    0.0, 1e-15);
  // Onto -Z (z = 0, a along +X, b along -Y) from -Y (y = 0): the edge is y = 0, z = 0; a point 1.2
  // up the side (z = 1.2) lands 1.2/4 beyond b = 1.
  const glm::dvec2 down = box.MapUnfolded({ 0.5, 0, 1.2 }, txk::BoxFace::MinusY, txk::BoxFace::MinusZ);
  EXPECT_NEAR(down.x, (2 + 0.25) / 3.0, 1e-15);
  EXPECT_NEAR(down.y, (1 + 1.0 + 1.2 / 4.0) / 2.0, 1e-15);
}

TEST(BoxMapUnfolded, DistancesAlongTheSurfaceArePreservedAcrossTheEdge)
{
  // Two points on either side of the +X/+Z edge, 0.1 from it: in the +X chart they are 0.2 apart
  // along b (in units of the 6-long Z edge): the unfolding is an isometry.
  const auto box = UnitBox();
  const glm::dvec3 onX(2, 1, 5.9);
  const glm::dvec3 onZ(1.9, 1, 6);
  const glm::dvec2 a = box.MapUnfolded(onX, txk::BoxFace::PlusX, txk::BoxFace::PlusX);
  const glm::dvec2 b = box.MapUnfolded(onZ, txk::BoxFace::PlusZ, txk::BoxFace::PlusX);
  EXPECT_NEAR(a.x, b.x, 1e-15);
  EXPECT_NEAR((b.y - a.y) * 2.0 * 6.0, 0.2, 1e-12);
}

TEST(BoxMapUnfolded, OppositeFaceProjectsInsideTheCell)
{
  const auto box = UnitBox();
  const glm::dvec3 p(0, 1, 2); // on -X
  const glm::dvec2 uv = box.MapUnfolded(p, txk::BoxFace::MinusX, txk::BoxFace::PlusX);
  EXPECT_NEAR(glm::length(uv - box.Map(p, txk::BoxFace::PlusX)), 0.0, 1e-15);
}

TEST(ChartSplit, ChooseChartDecidesMixedCellsOnly)
{
  // A cube face whose four corners lie on edges and count for the side faces 0 and 1: the caller
  // knows its centre is on face 2, and all four corners get copies there.
  TestMesh mesh;
  for (int chart : { 0, 0, 1, 1, 3, 3, 3 })
  {
    mesh.AddPoint(chart);
  }
  mesh.AddCell({ 0, 1, 2, 3 });
  mesh.AddCell({ 4, 5, 6 }); // one chart: ChooseChart is not asked
  txk::ChartSplitOptions options;
  std::vector<txk::SeamIndex> asked;
  options.ChooseChart = [&asked](txk::SeamIndex cell) {
    asked.push_back(cell);
    return std::uint8_t{ 2 };
  };
  const auto r = Split(mesh, options);
  EXPECT_EQ(asked, (std::vector<txk::SeamIndex>{ 0 }));
  EXPECT_EQ(r.ChartOfCell, (std::vector<std::uint8_t>{ 2, 3 }));
  EXPECT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ 0, 1, 2, 3 }));
  EXPECT_EQ(r.CopyChart, (std::vector<std::uint8_t>{ 2, 2, 2, 2 }));
  ExpectOneChartPerCell(mesh, r);

  options.ChooseChart = [](txk::SeamIndex) { return std::uint8_t{ 6 }; };
  txk::ChartSplitFailure failure;
  EXPECT_FALSE(txk::SplitCharts(mesh.View(), options, &failure));
  EXPECT_EQ(failure.Error, txk::ChartSplitError::BadChart);
  EXPECT_EQ(failure.Cell, 0);
}

TEST(BoxMapUnclamped, ExtendsTheFacePlaneBeyondItsEdges)
{
  const auto box = UnitBox(); // [0,2] x [0,4] x [0,6]
  // Inside the face's extent it is Map; beyond its edge (y = 5 > 4) a runs past 1 by 1/4.
  const glm::dvec3 inside(1.3, 1, 2);
  EXPECT_NEAR(glm::length(box.MapUnclamped(inside, txk::BoxFace::PlusX) -
                box.Map(inside, txk::BoxFace::PlusX)),
    0.0, 1e-15);
  const glm::dvec2 beyond = box.MapUnclamped({ 1.3, 5, 3 }, txk::BoxFace::PlusX);
  EXPECT_NEAR(beyond.x, 1.25 / 3.0, 1e-15);
  EXPECT_NEAR(beyond.y, 0.25, 1e-15);
  EXPECT_NEAR(box.Map({ 1.3, 5, 3 }, txk::BoxFace::PlusX).x, 1.0 / 3.0, 1e-15); // clamped
}
