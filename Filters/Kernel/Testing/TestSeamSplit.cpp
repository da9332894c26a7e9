#include "txk/SeamSplit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <thread>
#include <vector>

namespace
{

// A small mesh owned by the test, viewed as a txk::SeamMesh.
struct TestMesh
{
  std::vector<double> UV;
  std::vector<txk::SeamIndex> Offsets{ 0 };
  std::vector<txk::SeamIndex> Connectivity;
  std::vector<unsigned char> IsPole;
  std::vector<unsigned char> KeepCell;

  txk::SeamIndex AddPoint(double u, double v, bool pole = false)
  {
    this->UV.push_back(u);
    this->UV.push_back(v);
    this->IsPole.push_back(pole ? 1 : 0);
    return static_cast<txk::SeamIndex>(this->IsPole.size()) - 1;
  }
  void AddCell(std::initializer_list<txk::SeamIndex> ids) { this->AddCell(std::vector<txk::SeamIndex>(ids)); }
  void AddCell(const std::vector<txk::SeamIndex>& ids)
  {
    this->Connectivity.insert(this->Connectivity.end(), ids.begin(), ids.end());
    this->Offsets.push_back(static_cast<txk::SeamIndex>(this->Connectivity.size()));
  }
  txk::SeamIndex NumberOfPoints() const { return static_cast<txk::SeamIndex>(this->IsPole.size()); }
  txk::SeamIndex NumberOfCells() const { return static_cast<txk::SeamIndex>(this->Offsets.size()) - 1; }

  txk::SeamMesh View(bool withPoles = true) const
  {
    txk::SeamMesh mesh;
    mesh.UV = this->UV.data();
    mesh.NumberOfPoints = this->NumberOfPoints();
    mesh.Offsets = this->Offsets.data();
    mesh.NumberOfCells = this->NumberOfCells();
    mesh.Connectivity = this->Connectivity.data();
    mesh.IsPole = withPoles ? this->IsPole.data() : nullptr;
    mesh.KeepCell = this->KeepCell.empty() ? nullptr : this->KeepCell.data();
    return mesh;
  }
};

txk::SeamSplitResult Split(const TestMesh& mesh, double period = 1.0, bool splitPoles = true)
{
  txk::SeamSplitOptions options;
  options.UPeriod = period;
  options.SplitPoles = splitPoles;
  txk::SeamSplitFailure failure;
  auto result = txk::SplitSeamsAndPoles(mesh.View(), options, &failure);
  EXPECT_TRUE(result.has_value()) << txk::Describe(failure);
  EXPECT_EQ(failure.Error, txk::SeamSplitError::None);
  return result ? *result : txk::SeamSplitResult{};
}

// u, v of point id in the split mesh (input points first, then the appended ones).
double U(const TestMesh& mesh, const txk::SeamSplitResult& r, txk::SeamIndex id)
{
  return id < mesh.NumberOfPoints() ? mesh.UV[2 * id] : r.UV[2 * (id - mesh.NumberOfPoints())];
}
double V(const TestMesh& mesh, const txk::SeamSplitResult& r, txk::SeamIndex id)
{
  return id < mesh.NumberOfPoints() ? mesh.UV[2 * id + 1]
                                    : r.UV[2 * (id - mesh.NumberOfPoints()) + 1];
}
// The input point an output point stands for.
txk::SeamIndex Source(const TestMesh& mesh, const txk::SeamSplitResult& r, txk::SeamIndex id)
{
  return id < mesh.NumberOfPoints() ? id : r.SourcePoints[id - mesh.NumberOfPoints()];
}

// u-range of a cell of the split mesh over its non-pole points.
double URange(const TestMesh& mesh, const txk::SeamSplitResult& r, txk::SeamIndex cell)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (txk::SeamIndex k = mesh.Offsets[cell]; k < mesh.Offsets[cell + 1]; ++k)
  {
    const txk::SeamIndex id = r.Connectivity[k];
    if (mesh.IsPole[Source(mesh, r, id)])
    {
      continue;
    }
    lo = std::min(lo, U(mesh, r, id));
    hi = std::max(hi, U(mesh, r, id));
  }
  return hi >= lo ? hi - lo : 0.0;
}

// Checks that hold for every split: same layout, copies stand for the right point with the same
// v and u shifted by 0 or one period (seam) or anything (pole), and each appended point is used.
void ExpectConsistent(const TestMesh& mesh, const txk::SeamSplitResult& r, double period)
{
  ASSERT_EQ(r.Connectivity.size(), mesh.Connectivity.size());
  ASSERT_EQ(r.SourcePoints.size(),
    static_cast<std::size_t>(r.NumberOfSeamCopies + r.NumberOfPoleCopies));
  ASSERT_EQ(r.UV.size(), 2 * r.SourcePoints.size());
  std::vector<int> uses(r.SourcePoints.size(), 0);
  for (std::size_t k = 0; k < r.Connectivity.size(); ++k)
  {
    const txk::SeamIndex id = r.Connectivity[k];
    ASSERT_GE(id, 0);
    ASSERT_LT(id, mesh.NumberOfPoints() + static_cast<txk::SeamIndex>(r.SourcePoints.size()));
    EXPECT_EQ(Source(mesh, r, id), mesh.Connectivity[k]) << "entry " << k;
    if (id >= mesh.NumberOfPoints())
    {
      ++uses[id - mesh.NumberOfPoints()];
    }
  }
  for (txk::SeamIndex a = 0; a < static_cast<txk::SeamIndex>(r.SourcePoints.size()); ++a)
  {
    const txk::SeamIndex src = r.SourcePoints[a];
    EXPECT_GT(uses[a], 0) << "appended point " << a << " is unused";
    EXPECT_EQ(r.UV[2 * a + 1], mesh.UV[2 * src + 1]);
    if (a < r.NumberOfSeamCopies)
    {
      EXPECT_FALSE(mesh.IsPole[src]);
      EXPECT_EQ(r.UV[2 * a], mesh.UV[2 * src] + period);
      if (a > 0)
      {
        EXPECT_LT(r.SourcePoints[a - 1], src) << "seam copies are sorted by source and unique";
      }
    }
    else
    {
      EXPECT_TRUE(mesh.IsPole[src]);
      EXPECT_EQ(uses[a], 1) << "a pole copy belongs to one cell";
    }
  }
}

// Two rows of points across the seam (u = 0.8, 0.9, 0.0, 0.1), two triangles per column.
TEST(SeamSplit, StripAcrossTheSeamSharesOneCopyPerPoint)
{
  TestMesh mesh;
  const double us[4] = { 0.8, 0.9, 0.0, 0.1 };
  for (double v : { 0.0, 1.0 })
  {
    for (double u : us)
    {
      mesh.AddPoint(u, v);
    }
  }
  for (txk::SeamIndex j = 0; j < 3; ++j)
  {
    mesh.AddCell({ j, j + 1, j + 5 });
    mesh.AddCell({ j, j + 5, j + 4 });
  }
  const auto r = Split(mesh);
  ExpectConsistent(mesh, r, 1.0);
  ASSERT_EQ(r.NumberOfSeamCopies, 2);
  EXPECT_EQ(r.NumberOfPoleCopies, 0);
  EXPECT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ 2, 6 }));
  EXPECT_EQ(r.UV, (std::vector<double>{ 1.0, 0.0, 1.0, 1.0 }));
  // Only the column from u = 0.9 to u = 0.0 changes, and its two triangles share the copies 8, 9.
  EXPECT_EQ(r.Connectivity,
    (std::vector<txk::SeamIndex>{ 0, 1, 5, 0, 5, 4, 1, 8, 9, 1, 9, 5, 2, 3, 7, 2, 7, 6 }));
  for (txk::SeamIndex c = 0; c < mesh.NumberOfCells(); ++c)
  {
    EXPECT_LE(URange(mesh, r, c), 0.5);
  }
}

// A pole with six triangles around it; the last one also crosses the seam.
TestMesh PoleFan()
{
  TestMesh mesh;
  mesh.AddPoint(0.0, 0.0, true);
  for (int k = 0; k < 6; ++k)
  {
    mesh.AddPoint(k / 6.0, 0.2);
  }
  for (txk::SeamIndex k = 1; k <= 6; ++k)
  {
    mesh.AddCell({ 0, k, k % 6 + 1 });
  }
  return mesh;
}

TEST(SeamSplit, PoleFanGivesEachCellItsOwnPole)
{
  const TestMesh mesh = PoleFan();
  const auto r = Split(mesh);
  ExpectConsistent(mesh, r, 1.0);
  ASSERT_EQ(r.NumberOfSeamCopies, 1); // point 1 (u = 0) for the last triangle
  ASSERT_EQ(r.NumberOfPoleCopies, 6);
  EXPECT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ 1, 0, 0, 0, 0, 0, 0 }));
  // Seam copy 7, pole copies 8..13 in cell order.
  EXPECT_EQ(r.Connectivity, (std::vector<txk::SeamIndex>{ 8, 1, 2, 9, 2, 3, 10, 3, 4, 11, 4, 5, 12,
                              5, 6, 13, 6, 7 }));
  EXPECT_EQ(r.UV[0], 1.0);
  EXPECT_EQ(r.UV[1], 0.2);
  for (int k = 0; k < 5; ++k)
  {
    EXPECT_EQ(r.UV[2 * (1 + k)], (k / 6.0 + (k + 1) / 6.0) / 2.0) << "pole copy of cell " << k;
    EXPECT_EQ(r.UV[2 * (1 + k) + 1], 0.0);
  }
  // The seam cell's pole sits between u = 5/6 and the shifted u = 1, not between 5/6 and 0.
  EXPECT_EQ(r.UV[2 * 6], (5.0 / 6.0 + 1.0) / 2.0);
  for (txk::SeamIndex c = 0; c < mesh.NumberOfCells(); ++c)
  {
    EXPECT_LE(URange(mesh, r, c), 0.5);
    // Including the pole copy, no cell spans more than its edge of the ring.
    double lo = 10, hi = -10;
    for (txk::SeamIndex k = mesh.Offsets[c]; k < mesh.Offsets[c + 1]; ++k)
    {
      lo = std::min(lo, U(mesh, r, r.Connectivity[k]));
      hi = std::max(hi, U(mesh, r, r.Connectivity[k]));
    }
    EXPECT_NEAR(hi - lo, 1.0 / 6.0, 1e-15);
  }
}

TEST(SeamSplit, PolesStayWithoutSplitPolesButNeverMakeACellStraddle)
{
  TestMesh mesh = PoleFan();
  mesh.UV[0] = 0.7; // a pole u far from every cell except one must not cause a shift
  const auto r = Split(mesh, 1.0, false);
  ExpectConsistent(mesh, r, 1.0);
  EXPECT_EQ(r.NumberOfSeamCopies, 1);
  EXPECT_EQ(r.NumberOfPoleCopies, 0);
  EXPECT_EQ(r.Connectivity,
    (std::vector<txk::SeamIndex>{ 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 7 }));
}

TEST(SeamSplit, WithoutPoleFlagsThePoleIsAnOrdinaryPoint)
{
  const TestMesh mesh = PoleFan();
  txk::SeamSplitOptions options;
  auto r = txk::SplitSeamsAndPoles(mesh.View(false), options);
  ASSERT_TRUE(r.has_value());
  // The pole's u = 0 now counts: the cells reaching u >= 4/6 straddle and shift the pole too.
  EXPECT_EQ(r->NumberOfPoleCopies, 0);
  EXPECT_EQ(r->SourcePoints, (std::vector<txk::SeamIndex>{ 0, 1 }));
  EXPECT_EQ(r->Connectivity,
    (std::vector<txk::SeamIndex>{ 0, 1, 2, 0, 2, 3, 0, 3, 4, 7, 4, 5, 7, 5, 6, 7, 6, 8 }));
}

TEST(SeamSplit, QuadWithPoleAndSeam)
{
  TestMesh mesh;
  mesh.AddPoint(0.95, 0.9);
  mesh.AddPoint(0.05, 0.9);
  mesh.AddPoint(0.3, 1.0, true);
  mesh.AddPoint(0.9, 0.95);
  mesh.AddCell({ 0, 1, 2, 3 });
  const auto r = Split(mesh);
  ExpectConsistent(mesh, r, 1.0);
  ASSERT_EQ(r.NumberOfSeamCopies, 1);
  ASSERT_EQ(r.NumberOfPoleCopies, 1);
  EXPECT_EQ(r.Connectivity, (std::vector<txk::SeamIndex>{ 0, 4, 5, 3 }));
  EXPECT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ 1, 2 }));
  EXPECT_EQ(r.UV[0], 0.05 + 1.0);
  EXPECT_EQ(r.UV[2], (0.95 + (0.05 + 1.0) + 0.9) / 3.0);
  EXPECT_EQ(r.UV[3], 1.0);
  EXPECT_LE(URange(mesh, r, 0), 0.5);
}

TEST(SeamSplit, CellOfOnlyPolesIsLeftAlone)
{
  TestMesh mesh;
  mesh.AddPoint(0.0, 0.0, true);
  mesh.AddPoint(0.9, 0.0, true);
  mesh.AddPoint(0.4, 1.0, true);
  mesh.AddCell({ 0, 1, 2 });
  for (bool splitPoles : { true, false })
  {
    const auto r = Split(mesh, 1.0, splitPoles);
    EXPECT_EQ(r.Connectivity, mesh.Connectivity);
    EXPECT_TRUE(r.SourcePoints.empty());
  }
}

TEST(SeamSplit, PartialCoverIsUnchanged)
{
  TestMesh mesh;
  for (int i = 0; i < 4; ++i)
  {
    mesh.AddPoint(0.1 + 0.1 * i, 0.0);
    mesh.AddPoint(0.1 + 0.1 * i, 1.0);
  }
  for (txk::SeamIndex i = 0; i < 3; ++i)
  {
    mesh.AddCell({ 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1 });
  }
  mesh.AddCell({ 0, 6, 7, 1 }); // u from 0.1 to 0.4: under half the period
  const auto r = Split(mesh);
  EXPECT_EQ(r.Connectivity, mesh.Connectivity);
  EXPECT_TRUE(r.SourcePoints.empty());
  EXPECT_TRUE(r.UV.empty());
}

TEST(SeamSplit, CellsFlaggedToKeepAreLeftAlone)
{
  TestMesh mesh = PoleFan();
  mesh.KeepCell.assign(6, 0);
  mesh.KeepCell[5] = 1; // the seam cell
  mesh.KeepCell[0] = 1;
  const auto r = Split(mesh);
  ExpectConsistent(mesh, r, 1.0);
  EXPECT_EQ(r.NumberOfSeamCopies, 0);
  EXPECT_EQ(r.NumberOfPoleCopies, 4);
  EXPECT_EQ(r.Connectivity,
    (std::vector<txk::SeamIndex>{ 0, 1, 2, 7, 2, 3, 8, 3, 4, 9, 4, 5, 10, 5, 6, 0, 6, 1 }));
}

TEST(SeamSplit, TriangleCoveringMostOfThePeriodIsLeftAlone)
{
  TestMesh mesh;
  mesh.AddPoint(0.0, 0.0);
  mesh.AddPoint(0.3, 0.0);
  mesh.AddPoint(0.6, 1.0); // gaps 0.3, 0.3 and 0.4 across the seam: no cut does better
  mesh.AddCell({ 0, 1, 2 });
  const auto r = Split(mesh);
  EXPECT_EQ(r.Connectivity, mesh.Connectivity);
  EXPECT_TRUE(r.SourcePoints.empty());
}

TEST(SeamSplit, LargePolygonCutsAtItsWidestGap)
{
  // An octagon from u = 0.7 across the seam to u = 0.25: the gap 0.25..0.7 is the widest.
  TestMesh mesh;
  const double us[8] = { 0.7, 0.8, 0.9, 0.95, 0.0, 0.1, 0.2, 0.25 };
  for (double u : us)
  {
    mesh.AddPoint(u, u);
  }
  mesh.AddCell({ 0, 1, 2, 3, 4, 5, 6, 7 });
  const auto r = Split(mesh);
  ExpectConsistent(mesh, r, 1.0);
  EXPECT_EQ(r.SourcePoints, (std::vector<txk::SeamIndex>{ 4, 5, 6, 7 }));
  EXPECT_EQ(r.Connectivity, (std::vector<txk::SeamIndex>{ 0, 1, 2, 3, 8, 9, 10, 11 }));
  EXPECT_NEAR(URange(mesh, r, 0), 0.55, 1e-15);
}

// A regular polygon around the axis (a cylinder's cap) has equal gaps between its u values but
// for rounding: it is left as it is at every rotation, not cut wherever the last bits of its u
// values put the widest gap (which rotated vtkCylinderSource's caps of 20 points by whole gaps).
TEST(SeamSplit, RegularPolygonAroundTheAxisIsLeftAtEveryRotation)
{
  for (const int sides : { 3, 4, 7, 20, 64 })
  {
    for (int step = 0; step < 1000; ++step)
    {
      const double offset = step / (1000.0 * sides);
      TestMesh mesh;
      std::vector<txk::SeamIndex> cell;
      for (int k = 0; k < sides; ++k)
      {
        const double angle = 2.0 * M_PI * (offset + static_cast<double>(k) / sides);
        // u as a mapping computes it: an angle from atan2, over 2 pi, wrapped into [0, 1).
        double u = std::atan2(std::sin(angle), std::cos(angle)) / (2.0 * M_PI);
        u = u < 0.0 ? u + 1.0 : u;
        cell.push_back(mesh.AddPoint(u >= 1.0 ? 0.0 : u, 0.0));
      }
      mesh.AddCell(cell);
      const auto r = Split(mesh);
      ASSERT_TRUE(r.SourcePoints.empty()) << sides << " sides, rotated by " << offset;
    }
  }
}

// A latitude-longitude grid in u = theta in [0, 2*pi): period 2*pi, poles at both ends.
TestMesh LatLongGrid(int columns, int rows, double period)
{
  TestMesh mesh;
  const txk::SeamIndex north = mesh.AddPoint(0.0, 0.0, true);
  for (int r = 1; r < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      mesh.AddPoint(period * c / columns, static_cast<double>(r) / rows);
    }
  }
  const txk::SeamIndex south = mesh.AddPoint(0.0, 1.0, true);
  auto ring = [columns](int r, int c) -> txk::SeamIndex { return 1 + (r - 1) * columns + c % columns; };
  for (int c = 0; c < columns; ++c)
  {
    mesh.AddCell({ north, ring(1, c), ring(1, c + 1) });
  }
  for (int r = 1; r + 1 < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      mesh.AddCell({ ring(r, c), ring(r + 1, c), ring(r + 1, c + 1), ring(r, c + 1) });
    }
  }
  for (int c = 0; c < columns; ++c)
  {
    mesh.AddCell({ south, ring(rows - 1, c + 1), ring(rows - 1, c) });
  }
  return mesh;
}

TEST(SeamSplit, LatLongGridWithPeriodTwoPi)
{
  const double period = 2.0 * std::acos(-1.0);
  const int columns = 12, rows = 7;
  const TestMesh mesh = LatLongGrid(columns, rows, period);
  const auto r = Split(mesh, period);
  ExpectConsistent(mesh, r, period);
  // Growth, counted from the grid's shape: one seam copy per ring (its u = 0 point) and one pole
  // copy per pole triangle.
  EXPECT_EQ(r.NumberOfSeamCopies, rows - 1);
  EXPECT_EQ(r.NumberOfPoleCopies, 2 * columns);
  for (txk::SeamIndex c = 0; c < mesh.NumberOfCells(); ++c)
  {
    EXPECT_LE(URange(mesh, r, c), period / 2) << "cell " << c;
    EXPECT_NEAR(URange(mesh, r, c), period / columns, 1e-12) << "cell " << c;
  }
  // The seam copies are the u = 0 points of the rings, shared by the two cells on each side.
  for (txk::SeamIndex a = 0; a < r.NumberOfSeamCopies; ++a)
  {
    EXPECT_EQ(mesh.UV[2 * r.SourcePoints[a]], 0.0);
    EXPECT_EQ(std::count(r.Connectivity.begin(), r.Connectivity.end(), mesh.NumberOfPoints() + a),
      2);
  }
}

TEST(SeamSplit, SameResultForAnyThreadSchedule)
{
  const TestMesh mesh = LatLongGrid(97, 41, 1.0);
  txk::SeamSplitOptions serial;
  const auto expected = txk::SplitSeamsAndPoles(mesh.View(), serial);
  ASSERT_TRUE(expected.has_value());
  for (txk::SeamIndex pieces : { 2, 3, 7, 64 })
  {
    txk::SeamSplitOptions threaded;
    // Runs the pieces on their own threads, last piece first, to shuffle the merge order.
    threaded.Parallel = [pieces](txk::SeamIndex count,
                          const std::function<void(txk::SeamIndex, txk::SeamIndex)>& body) {
      std::vector<std::thread> threads;
      for (txk::SeamIndex p = pieces - 1; p >= 0; --p)
      {
        const txk::SeamIndex b = count * p / pieces, e = count * (p + 1) / pieces;
        threads.emplace_back([&body, b, e] { body(b, e); });
      }
      for (auto& t : threads)
      {
        t.join();
      }
    };
    const auto got = txk::SplitSeamsAndPoles(mesh.View(), threaded);
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(got->Connectivity, expected->Connectivity) << pieces;
    EXPECT_EQ(got->SourcePoints, expected->SourcePoints) << pieces;
    EXPECT_EQ(got->UV, expected->UV) << pieces;
  }
}

TEST(SeamSplit, RejectsBadInput)
{
  TestMesh mesh = PoleFan();
  txk::SeamSplitFailure failure;
  for (double period : { 0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity() })
  {
    txk::SeamSplitOptions options;
    options.UPeriod = period;
    EXPECT_FALSE(txk::SplitSeamsAndPoles(mesh.View(), options, &failure).has_value());
    EXPECT_EQ(failure.Error, txk::SeamSplitError::BadPeriod);
  }
  {
    TestMesh bad = mesh;
    bad.Connectivity[7] = 99;
    EXPECT_FALSE(txk::SplitSeamsAndPoles(bad.View(), {}, &failure).has_value());
    EXPECT_EQ(failure.Error, txk::SeamSplitError::PointOutOfRange);
    EXPECT_EQ(failure.Cell, 2);
    EXPECT_EQ(failure.Point, 99);
    EXPECT_NE(txk::Describe(failure).find("cell 2, point 99"), std::string::npos);
  }
  {
    TestMesh bad = mesh;
    bad.UV[2 * 3 + 1] = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(txk::SplitSeamsAndPoles(bad.View(), {}, &failure).has_value());
    EXPECT_EQ(failure.Error, txk::SeamSplitError::NotFinite);
    EXPECT_EQ(failure.Cell, 1);
    EXPECT_EQ(failure.Point, 3);
  }
  {
    TestMesh bad = mesh;
    bad.Offsets[3] = 20; // beyond the connectivity
    EXPECT_FALSE(txk::SplitSeamsAndPoles(bad.View(), {}, &failure).has_value());
    EXPECT_EQ(failure.Error, txk::SeamSplitError::BadOffsets);
    bad = mesh;
    bad.Offsets[2] = 2; // decreasing
    EXPECT_FALSE(txk::SplitSeamsAndPoles(bad.View(), {}, &failure).has_value());
    EXPECT_EQ(failure.Error, txk::SeamSplitError::BadOffsets);
    bad = mesh;
    bad.Offsets[0] = 1;
    EXPECT_FALSE(txk::SplitSeamsAndPoles(bad.View(), {}, &failure).has_value());
    EXPECT_EQ(failure.Error, txk::SeamSplitError::BadOffsets);
  }
  // An empty mesh is fine and gives nothing.
  const auto empty = txk::SplitSeamsAndPoles(TestMesh{}.View(), {}, &failure);
  ASSERT_TRUE(empty.has_value());
  EXPECT_TRUE(empty->Connectivity.empty());
  EXPECT_EQ(failure.Error, txk::SeamSplitError::None);
}

TEST(SeamSplit, ThirtyTwoBitCellsGiveTheSameSplit)
{
  // VTK's 32-bit cell arrays are read in place: the result must not depend on the index width,
  // and bad 32-bit cells are refused like 64-bit ones.
  const TestMesh mesh = LatLongGrid(31, 17, 1.0);
  const std::vector<std::int32_t> offsets32(mesh.Offsets.begin(), mesh.Offsets.end());
  std::vector<std::int32_t> connectivity32(mesh.Connectivity.begin(), mesh.Connectivity.end());
  txk::SeamMesh view32 = mesh.View();
  view32.Offsets = nullptr;
  view32.Connectivity = nullptr;
  view32.Offsets32 = offsets32.data();
  view32.Connectivity32 = connectivity32.data();
  const auto expected = txk::SplitSeamsAndPoles(mesh.View(), {});
  const auto got = txk::SplitSeamsAndPoles(view32, {});
  ASSERT_TRUE(expected.has_value());
  ASSERT_TRUE(got.has_value());
  EXPECT_GT(expected->NumberOfSeamCopies, 0);
  EXPECT_EQ(got->Connectivity, expected->Connectivity);
  EXPECT_EQ(got->SourcePoints, expected->SourcePoints);
  EXPECT_EQ(got->UV, expected->UV);
  // 32-bit in, 32-bit out.
  std::vector<std::int32_t> out32(mesh.Connectivity.size());
  const auto narrow = txk::SplitSeamsAndPoles(view32, {}, out32.data());
  ASSERT_TRUE(narrow.has_value());
  EXPECT_TRUE(std::equal(out32.begin(), out32.end(), expected->Connectivity.begin()));

  connectivity32[5] = static_cast<std::int32_t>(mesh.NumberOfPoints());
  txk::SeamSplitFailure failure;
  EXPECT_FALSE(txk::SplitSeamsAndPoles(view32, {}, &failure).has_value());
  EXPECT_EQ(failure.Error, txk::SeamSplitError::PointOutOfRange);
  EXPECT_EQ(failure.Point, mesh.NumberOfPoints());
}

} // namespace
