#include "txk/Atlas.h"

#include "AtlasInternal.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace txk
{
namespace
{

using atlas::CleanMesh;
using atlas::ConformalSystem;
using atlas::CountSharedEdges;
using atlas::Element;
using atlas::FlatElementOf;
using atlas::StretchOfTriangle;
using atlas::TriangleStretch;
using atlas::Vec3;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// AtlasOptions::Progress as the steps call it: fractions never go back, reports closer than
// MinStep to the last one are dropped (a filter's progress events cost more than a chart)
// unless MaxQuietSeconds have passed since the last (so a stop is heard during a long step
// whose share is small), and a request to stop is remembered.
class ProgressReport
{
public:
  explicit ProgressReport(const std::function<bool(double)>& callback)
    : Callback(callback)
  {
  }

  // False once the caller has asked to stop.
  bool At(double fraction)
  {
    if (this->Stopped || !this->Callback)
    {
      return !this->Stopped;
    }
    fraction = std::clamp(fraction, std::max(this->Last, 0.0), 1.0);
    const auto now = Clock::now();
    if (fraction < this->Last + MinStep && !(fraction == 1.0 && this->Last < 1.0) &&
      std::chrono::duration<double>(now - this->LastCall).count() < MaxQuietSeconds)
    {
      return true;
    }
    this->Last = fraction;
    this->LastCall = now;
    this->Stopped = !this->Callback(fraction);
    return !this->Stopped;
  }

  // Reports that map a step's own fraction in [0, 1] onto [from, to] of the whole.
  std::function<bool(double)> Span(double from, double to)
  {
    if (!this->Callback)
    {
      return {};
    }
    return [this, from, to](double part) { return this->At(from + (to - from) * part); };
  }

  bool Stopped = false;

private:
  static constexpr double MinStep = 0.005;
  static constexpr double MaxQuietSeconds = 0.2;
  const std::function<bool(double)>& Callback;
  double Last = -1.0;
  Clock::time_point LastCall = Clock::now();
};

// Every point at exactly the position of a lower-numbered one goes to the lowest-numbered point
// there; non-finite points stay apart. Returns how many points were merged.
SeamIndex MergeCoincidentPoints(const AtlasMesh& mesh, std::vector<SeamIndex>& mergedInto)
{
  const double* x = mesh.Points;
  std::vector<SeamIndex> order;
  order.reserve(static_cast<std::size_t>(mesh.NumberOfPoints));
  for (SeamIndex p = 0; p < mesh.NumberOfPoints; ++p)
  {
    if (std::isfinite(x[3 * p]) && std::isfinite(x[3 * p + 1]) && std::isfinite(x[3 * p + 2]))
    {
      order.push_back(p);
    }
  }
  auto same = [x](SeamIndex a, SeamIndex b) {
    return x[3 * a] == x[3 * b] && x[3 * a + 1] == x[3 * b + 1] && x[3 * a + 2] == x[3 * b + 2];
  };
  std::sort(order.begin(), order.end(), [x](SeamIndex a, SeamIndex b) {
    for (int k = 0; k < 3; ++k)
    {
      if (x[3 * a + k] != x[3 * b + k])
      {
        return x[3 * a + k] < x[3 * b + k];
      }
    }
    return a < b;
  });
  mergedInto.resize(static_cast<std::size_t>(mesh.NumberOfPoints));
  std::iota(mergedInto.begin(), mergedInto.end(), SeamIndex{ 0 });
  SeamIndex merged = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
  {
    if (same(order[k], order[k - 1]))
    {
      mergedInto[order[k]] = mergedInto[order[k - 1]];
      ++merged;
    }
  }
  if (merged == 0)
  {
    mergedInto.clear();
  }
  return merged;
}

void Repair(const AtlasMesh& mesh, const AtlasOptions& options, CleanMesh& clean,
  AtlasResult& result)
{
  const SeamIndex numTriangles = mesh.NumberOfTriangles;
  result.Status.assign(static_cast<std::size_t>(numTriangles), TriangleStatus::Kept);
  clean.NumberOfPoints = mesh.NumberOfPoints;
  clean.Points = mesh.Points;
  if (options.MergeCoincidentPoints)
  {
    result.MergedPoints = MergeCoincidentPoints(mesh, clean.MergedInto);
  }
  for (SeamIndex t = 0; t < numTriangles; ++t)
  {
    const SeamIndex* input = mesh.Triangles + 3 * t;
    bool inRange = true;
    for (int k = 0; k < 3; ++k)
    {
      inRange = inRange && input[k] >= 0 && input[k] < mesh.NumberOfPoints;
    }
    if (!inRange || input[0] == input[1] || input[1] == input[2] || input[0] == input[2])
    {
      result.Status[t] = TriangleStatus::BadIndex;
      continue;
    }
    const SeamIndex ids[3] = { clean.Merged(input[0]), clean.Merged(input[1]),
      clean.Merged(input[2]) };
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
    {
      result.Status[t] = TriangleStatus::Degenerate; // two corners at the same position
      continue;
    }
    const Vec3 p0 = clean.Point(ids[0]), p1 = clean.Point(ids[1]), p2 = clean.Point(ids[2]);
    const Vec3 cross = glm::cross(p1 - p0, p2 - p0);
    const double twiceArea = glm::length(cross);
    const double longest =
      std::max({ glm::dot(p1 - p0, p1 - p0), glm::dot(p2 - p1, p2 - p1), glm::dot(p0 - p2, p0 - p2) });
    // Also false for NaN and infinite points.
    if (!(twiceArea > 1e-12 * longest) || !std::isfinite(twiceArea) || !std::isfinite(longest))
    {
      result.Status[t] = TriangleStatus::Degenerate;
      continue;
    }
    clean.Triangles.push_back({ ids[0], ids[1], ids[2] });
    clean.InputTriangle.push_back(t);
    clean.Normal.push_back(cross / twiceArea);
    clean.Centroid.push_back((p0 + p1 + p2) / 3.0);
    clean.Area.push_back(0.5 * twiceArea);
  }
  // Duplicates: sort by the sorted point triple, keep the first of every run.
  std::vector<SeamIndex> order(clean.Triangles.size());
  std::iota(order.begin(), order.end(), SeamIndex{ 0 });
  auto key = [&clean](SeamIndex t) {
    std::array<SeamIndex, 3> k = clean.Triangles[t];
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<std::array<SeamIndex, 3>> keys(clean.Triangles.size());
  for (std::size_t t = 0; t < keys.size(); ++t)
  {
    keys[t] = key(static_cast<SeamIndex>(t));
  }
  std::sort(order.begin(), order.end(),
    [&keys](SeamIndex a, SeamIndex b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
  std::vector<unsigned char> duplicate(clean.Triangles.size(), 0);
  bool anyDuplicate = false;
  for (std::size_t k = 1; k < order.size(); ++k)
  {
    if (keys[order[k]] == keys[order[k - 1]])
    {
      duplicate[order[k]] = 1;
      anyDuplicate = true;
    }
  }
  if (anyDuplicate)
  {
    std::size_t out = 0;
    for (std::size_t t = 0; t < clean.Triangles.size(); ++t)
    {
      if (duplicate[t])
      {
        result.Status[clean.InputTriangle[t]] = TriangleStatus::Duplicate;
        continue;
      }
      clean.Triangles[out] = clean.Triangles[t];
      clean.InputTriangle[out] = clean.InputTriangle[t];
      clean.Normal[out] = clean.Normal[t];
      clean.Centroid[out] = clean.Centroid[t];
      clean.Area[out] = clean.Area[t];
      ++out;
    }
    clean.Triangles.resize(out);
    clean.InputTriangle.resize(out);
    clean.Normal.resize(out);
    clean.Centroid.resize(out);
    clean.Area.resize(out);
  }
  for (const TriangleStatus status : result.Status)
  {
    result.DroppedBadIndex += status == TriangleStatus::BadIndex;
    result.DroppedDegenerate += status == TriangleStatus::Degenerate;
    result.DroppedDuplicate += status == TriangleStatus::Duplicate;
  }
}

void FindNeighbours(const AtlasMesh& mesh, const AtlasOptions& options, CleanMesh& clean,
  AtlasResult& result)
{
  struct HalfEdge
  {
    SeamIndex Low, High, Id; // Id = 3 t + k
    bool Forward;            // runs from Low to High
  };
  const SeamIndex n = clean.Size();
  std::vector<HalfEdge> edges(static_cast<std::size_t>(3 * n));
  for (SeamIndex t = 0; t < n; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const SeamIndex a = clean.Triangles[t][k], b = clean.Triangles[t][(k + 1) % 3];
      edges[3 * t + k] = { std::min(a, b), std::max(a, b), 3 * t + k, a < b };
    }
  }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.Low != y.Low ? x.Low < y.Low : (x.High != y.High ? x.High < y.High : x.Id < y.Id);
  });
  std::vector<std::pair<SeamIndex, SeamIndex>> features;
  for (SeamIndex e = 0; e < mesh.NumberOfFeatureEdges && mesh.FeatureEdges; ++e)
  {
    SeamIndex a = mesh.FeatureEdges[2 * e], b = mesh.FeatureEdges[2 * e + 1];
    if (a >= 0 && a < mesh.NumberOfPoints && b >= 0 && b < mesh.NumberOfPoints)
    {
      a = clean.Merged(a);
      b = clean.Merged(b);
    }
    features.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(features.begin(), features.end());
  // Normals of flat neighbours differ by rounding: their dot stays above 1 - 1e-12 (angles under
  // about 1e-4 degrees are not features).
  const double cosFeature = options.FeatureAngleDegrees >= 0.0
    ? std::min(std::cos(options.FeatureAngleDegrees * 3.14159265358979323846 / 180.0), 1.0 - 1e-12)
    : -2.0;
  clean.Neighbour.assign(static_cast<std::size_t>(3 * n), -1);
  for (std::size_t first = 0; first < edges.size();)
  {
    std::size_t last = first + 1;
    while (last < edges.size() && edges[last].Low == edges[first].Low &&
      edges[last].High == edges[first].High)
    {
      ++last;
    }
    const std::size_t count = last - first;
    if (count >= 3)
    {
      ++result.NonManifoldEdges;
    }
    else if (count == 2 && edges[first].Forward == edges[first + 1].Forward)
    {
      ++result.InconsistentEdges;
    }
    else if (count == 2)
    {
      const SeamIndex ta = edges[first].Id / 3, tb = edges[first + 1].Id / 3;
      const bool feature = std::binary_search(
        features.begin(), features.end(), std::make_pair(edges[first].Low, edges[first].High));
      const bool sharp = glm::dot(clean.Normal[ta], clean.Normal[tb]) < cosFeature;
      const bool groupChange = mesh.TriangleGroup &&
        mesh.TriangleGroup[clean.InputTriangle[ta]] != mesh.TriangleGroup[clean.InputTriangle[tb]];
      if (!feature && !sharp && !groupChange)
      {
        clean.Neighbour[edges[first].Id] = tb;
        clean.Neighbour[edges[first + 1].Id] = ta;
      }
    }
    first = last;
  }
}

// Region growing (txk/Atlas.h, step 3). Returns the charts as lists of kept triangles.
std::vector<std::vector<SeamIndex>> GrowCharts(
  const CleanMesh& clean, const AtlasOptions& options, double maxDeviationDegrees)
{
  const SeamIndex n = clean.Size();
  const double cosMax = std::cos(maxDeviationDegrees * 3.14159265358979323846 / 180.0);
  const double normalScale = 1.0 / std::max(1e-6, 1.0 - cosMax);
  const atlas::ChartLimits limits(options);
  std::vector<std::int32_t> chartOf(static_cast<std::size_t>(n), -1);
  std::vector<std::vector<SeamIndex>> charts;
  using Entry = std::pair<double, SeamIndex>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  for (SeamIndex seed = 0; seed < n; ++seed)
  {
    if (chartOf[seed] >= 0)
    {
      continue;
    }
    const auto chart = static_cast<std::int32_t>(charts.size());
    charts.emplace_back();
    std::vector<SeamIndex>& members = charts.back();
    Vec3 normalSum(0.0), centroidSum(0.0);
    double area = 0.0;
    auto add = [&](SeamIndex t) {
      chartOf[t] = chart;
      members.push_back(t);
      normalSum += clean.Normal[t] * clean.Area[t];
      centroidSum += clean.Centroid[t] * clean.Area[t];
      area += clean.Area[t];
    };
    auto cost = [&](SeamIndex t) {
      const Vec3 mean = glm::normalize(normalSum);
      const double deviation = (1.0 - glm::dot(mean, clean.Normal[t])) * normalScale;
      const Vec3 centre = centroidSum / area;
      const Vec3 d = clean.Centroid[t] - centre;
      const double compact = glm::dot(d, d) * 3.14159265358979323846 / (area + clean.Area[t]);
      int shared = 0;
      for (int k = 0; k < 3; ++k)
      {
        const SeamIndex nb = clean.Neighbour[3 * t + k];
        shared += nb >= 0 && chartOf[nb] == chart;
      }
      return deviation + options.CompactnessWeight * compact - options.BoundaryWeight * (shared - 1);
    };
    auto pushNeighbours = [&](SeamIndex t) {
      for (int k = 0; k < 3; ++k)
      {
        const SeamIndex nb = clean.Neighbour[3 * t + k];
        if (nb >= 0 && chartOf[nb] < 0)
        {
          heap.emplace(cost(nb), nb);
        }
      }
    };
    add(seed);
    pushNeighbours(seed);
    while (!heap.empty())
    {
      const auto [queued, t] = heap.top();
      heap.pop();
      if (chartOf[t] >= 0)
      {
        continue;
      }
      const Vec3 mean = glm::normalize(normalSum);
      if (glm::dot(mean, clean.Normal[t]) < cosMax ||
        !limits.Allow(members.size() + 1, area + clean.Area[t]))
      {
        continue; // may come back through another neighbour while the mean normal moves
      }
      const double now = cost(t);
      if (now > queued + 1e-9)
      {
        heap.emplace(now, t); // its cost went up since it was queued: wait its turn
        continue;
      }
      add(t);
      pushNeighbours(t);
    }
  }
  return charts;
}

// Merges every chart smaller than the mean chart area into the neighbour it shares the most
// edges with, as long as the normals of the merged chart stay within a cone of maxConeDegrees
// (tracked conservatively as an axis and half-angle per chart). Small charts waste their gutter.
void MergeSmallCharts(const CleanMesh& clean, const AtlasOptions& options,
  std::vector<std::vector<SeamIndex>>& charts, double maxConeDegrees)
{
  const atlas::ChartLimits limits(options);
  const std::size_t numCharts = charts.size();
  if (numCharts < 2)
  {
    return;
  }
  const double maxCone = maxConeDegrees * 3.14159265358979323846 / 180.0;
  std::vector<std::int32_t> chartOf(static_cast<std::size_t>(clean.Size()), -1);
  struct Info
  {
    Vec3 NormalSum{ 0.0 };
    double Area = 0.0;
    Vec3 Axis{ 0.0, 0.0, 1.0 };
    double HalfAngle = 3.14159265358979323846;
  };
  std::vector<Info> info(numCharts);
  double totalArea = 0.0;
  for (std::size_t c = 0; c < numCharts; ++c)
  {
    Info& i = info[c];
    for (SeamIndex t : charts[c])
    {
      chartOf[t] = static_cast<std::int32_t>(c);
      i.NormalSum += clean.Normal[t] * clean.Area[t];
      i.Area += clean.Area[t];
    }
    const double length = glm::length(i.NormalSum);
    if (length > 0.0)
    {
      i.Axis = i.NormalSum / length;
      i.HalfAngle = 0.0;
      for (SeamIndex t : charts[c])
      {
        i.HalfAngle = std::max(i.HalfAngle, std::acos(std::clamp(glm::dot(i.Axis, clean.Normal[t]), -1.0, 1.0)));
      }
    }
    totalArea += i.Area;
  }
  const double small = totalArea / static_cast<double>(numCharts);
  std::vector<std::size_t> order(numCharts);
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(), order.end(),
    [&info](std::size_t a, std::size_t b) { return info[a].Area < info[b].Area; });
  auto angle = [](const Vec3& a, const Vec3& b) {
    return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
  };
  std::vector<std::pair<std::int32_t, int>> shared;
  for (int pass = 0; pass < 4; ++pass)
  {
    bool merged = false;
    for (const std::size_t c : order)
    {
      if (charts[c].empty() || info[c].Area >= small)
      {
        continue;
      }
      CountSharedEdges(clean, charts[c], chartOf, static_cast<std::int32_t>(c), shared);
      std::sort(shared.begin(), shared.end(),
        [](const auto& a, const auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
      for (const auto& [d, count] : shared)
      {
        Info& target = info[d];
        const Vec3 sum = target.NormalSum + info[c].NormalSum;
        const double length = glm::length(sum);
        if (!(length > 0.0))
        {
          continue;
        }
        const Vec3 axis = sum / length;
        const double cone = std::max(angle(axis, info[c].Axis) + info[c].HalfAngle,
          angle(axis, target.Axis) + target.HalfAngle);
        if (cone > maxCone ||
          !limits.Allow(charts[d].size() + charts[c].size(), target.Area + info[c].Area))
        {
          continue;
        }
        for (SeamIndex t : charts[c])
        {
          chartOf[t] = d;
        }
        charts[d].insert(charts[d].end(), charts[c].begin(), charts[c].end());
        charts[c].clear();
        target.NormalSum = sum;
        target.Area += info[c].Area;
        target.Axis = axis;
        target.HalfAngle = cone;
        merged = true;
        break;
      }
    }
    if (!merged)
    {
      break;
    }
  }
  charts.erase(std::remove_if(charts.begin(), charts.end(),
                 [](const std::vector<SeamIndex>& c) { return c.empty(); }),
    charts.end());
}

// Per-chart work on the kept triangles, with scratch arrays sized for the whole mesh.
class ChartWorker
{
public:
  ChartWorker(const CleanMesh& clean)
    : Clean(clean)
    , Label(static_cast<std::size_t>(clean.Size()), -1)
    , Local(static_cast<std::size_t>(clean.NumberOfPoints), -1)
  {
  }

  // Marks the chart's triangles with a fresh label and gives its points local indices.
  void Begin(const std::vector<SeamIndex>& chart)
  {
    ++this->CurrentLabel;
    this->BoundaryIsLoop = false;
    for (SeamIndex t : chart)
    {
      this->Label[t] = this->CurrentLabel;
    }
    this->Points.clear();
    this->Triangles.clear();
    for (SeamIndex t : chart)
    {
      std::array<std::int32_t, 3> local{};
      for (int k = 0; k < 3; ++k)
      {
        const SeamIndex p = this->Clean.Triangles[t][k];
        if (this->Local[p] < 0)
        {
          this->Local[p] = static_cast<SeamIndex>(this->Points.size());
          this->Points.push_back(p);
        }
        local[k] = static_cast<std::int32_t>(this->Local[p]);
      }
      this->Triangles.push_back(local);
    }
  }

  void End()
  {
    for (SeamIndex p : this->Points)
    {
      this->Local[p] = -1;
    }
  }

  bool Inside(SeamIndex t) const { return t >= 0 && this->Label[t] == this->CurrentLabel; }

  // One boundary loop, no pinched boundary vertex, V - E + F = 1. Fills BoundaryPoints (local).
  bool IsDisk(const std::vector<SeamIndex>& chart)
  {
    const auto numLocal = this->Points.size();
    std::vector<std::int32_t> next(numLocal, -1);
    SeamIndex boundaryHalfEdges = 0;
    bool pinched = false;
    this->BoundaryPoints.clear();
    this->BoundaryEnds.clear();
    this->BoundaryIsLoop = false;
    for (std::size_t i = 0; i < chart.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (this->Inside(this->Clean.Neighbour[3 * chart[i] + k]))
        {
          continue;
        }
        ++boundaryHalfEdges;
        const std::int32_t a = this->Triangles[i][k], b = this->Triangles[i][(k + 1) % 3];
        if (next[a] >= 0)
        {
          pinched = true;
        }
        next[a] = b;
        this->BoundaryPoints.push_back(a);
        this->BoundaryEnds.push_back(b);
      }
    }
    if (pinched || boundaryHalfEdges == 0)
    {
      return false;
    }
    const auto faces = static_cast<SeamIndex>(chart.size());
    const SeamIndex edges = (3 * faces + boundaryHalfEdges) / 2;
    if (static_cast<SeamIndex>(numLocal) - edges + faces != 1)
    {
      return false;
    }
    // One loop: walking from a boundary point must visit every boundary half-edge.
    SeamIndex steps = 0;
    std::int32_t p = this->BoundaryPoints.front();
    do
    {
      p = next[p];
      ++steps;
    } while (p >= 0 && p != this->BoundaryPoints.front() && steps <= boundaryHalfEdges);
    this->BoundaryIsLoop = p == this->BoundaryPoints.front() && steps == boundaryHalfEdges;
    return this->BoundaryIsLoop;
  }

  // Splits the chart at the median of its centroids along their principal axis; appends the
  // connected pieces to out.
  void Split(const std::vector<SeamIndex>& chart, std::vector<std::vector<SeamIndex>>& out)
  {
    Vec3 mean(0.0);
    for (SeamIndex t : chart)
    {
      mean += this->Clean.Centroid[t];
    }
    mean /= static_cast<double>(chart.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (SeamIndex t : chart)
    {
      const Vec3 d = this->Clean.Centroid[t] - mean;
      const Eigen::Vector3d e(d.x, d.y, d.z);
      covariance += e * e.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d axis = solver.eigenvectors().col(2);
    std::vector<std::pair<double, SeamIndex>> keyed;
    keyed.reserve(chart.size());
    for (SeamIndex t : chart)
    {
      const Vec3 c = this->Clean.Centroid[t];
      keyed.emplace_back(axis.x() * c.x + axis.y() * c.y + axis.z() * c.z, t);
    }
    const std::size_t half = keyed.size() / 2;
    std::nth_element(keyed.begin(), keyed.begin() + half, keyed.end());
    // Two fresh labels for the halves, then flood fill inside each.
    const std::int32_t low = ++this->CurrentLabel;
    const std::int32_t high = ++this->CurrentLabel;
    for (std::size_t i = 0; i < keyed.size(); ++i)
    {
      this->Label[keyed[i].second] = i < half ? low : high;
    }
    for (const auto& entry : keyed)
    {
      const SeamIndex seed = entry.second;
      const std::int32_t side = this->Label[seed];
      if (side != low && side != high)
      {
        continue; // already in a piece
      }
      const std::int32_t piece = ++this->CurrentLabel;
      out.emplace_back();
      std::vector<SeamIndex>& members = out.back();
      this->Label[seed] = piece;
      members.push_back(seed);
      for (std::size_t k = 0; k < members.size(); ++k)
      {
        for (int e = 0; e < 3; ++e)
        {
          const SeamIndex nb = this->Clean.Neighbour[3 * members[k] + e];
          if (nb >= 0 && this->Label[nb] == side)
          {
            this->Label[nb] = piece;
            members.push_back(nb);
          }
        }
      }
    }
  }

  // Area-weighted mean normal (unit) and the smallest cosine between it and a triangle normal.
  std::pair<Vec3, double> MeanNormal(const std::vector<SeamIndex>& chart) const
  {
    Vec3 sum(0.0);
    for (SeamIndex t : chart)
    {
      sum += this->Clean.Normal[t] * this->Clean.Area[t];
    }
    const double length = glm::length(sum);
    if (!(length > 0.0))
    {
      return { Vec3(0.0), -1.0 };
    }
    const Vec3 mean = sum / length;
    double minCos = 1.0;
    for (SeamIndex t : chart)
    {
      minCos = std::min(minCos, glm::dot(mean, this->Clean.Normal[t]));
    }
    return { mean, minCos };
  }

  // Orthogonal projection onto the plane through the chart with this normal.
  void Project(const Vec3& normal, std::vector<double>& uv) const
  {
    const Vec3 helper = std::abs(normal.x) < 0.6 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    const Vec3 e1 = glm::normalize(glm::cross(helper, normal));
    const Vec3 e2 = glm::cross(normal, e1);
    const Vec3 origin = this->Clean.Point(this->Points.front());
    uv.resize(2 * this->Points.size());
    for (std::size_t i = 0; i < this->Points.size(); ++i)
    {
      const Vec3 d = this->Clean.Point(this->Points[i]) - origin;
      uv[2 * i] = glm::dot(d, e1);
      uv[2 * i + 1] = glm::dot(d, e2);
    }
  }

  Element FlatElement(const std::vector<SeamIndex>& chart, std::size_t i) const
  {
    return FlatElementOf(this->Clean, chart[i]);
  }

  // Least-squares conformal map with two far-apart boundary points pinned. False when the
  // factorization fails or gives a value that is not finite.
  bool Conformal(const std::vector<SeamIndex>& chart, std::vector<double>& uv)
  {
    const auto numLocal = static_cast<std::int32_t>(this->Points.size());
    // Two boundary points far apart: the farthest from any boundary point, then the farthest
    // from that one.
    auto farthest = [this](std::int32_t from) {
      const Vec3 origin = this->Clean.Point(this->Points[from]);
      std::int32_t best = from;
      double bestDistance = -1.0;
      for (std::int32_t p : this->BoundaryPoints)
      {
        const Vec3 d = this->Clean.Point(this->Points[p]) - origin;
        const double distance = glm::dot(d, d);
        if (distance > bestDistance)
        {
          bestDistance = distance;
          best = p;
        }
      }
      return best;
    };
    const std::int32_t pinA = farthest(this->BoundaryPoints.front());
    const std::int32_t pinB = farthest(pinA);
    if (pinA == pinB)
    {
      return false;
    }
    const double span =
      glm::length(this->Clean.Point(this->Points[pinB]) - this->Clean.Point(this->Points[pinA]));
    // One complex unknown u + i v per point but the pinned ones, which the system moves to
    // the right-hand side.
    std::vector<std::int32_t> unknownOf(static_cast<std::size_t>(numLocal));
    std::int32_t numFree = 0;
    for (std::int32_t i = 0; i < numLocal; ++i)
    {
      unknownOf[i] = i == pinA || i == pinB ? -1 : numFree++;
    }
    auto pinnedValue = [&](std::int32_t i) { return i == pinB ? span : 0.0; };
    this->Lscm.Reset(numFree);
    for (std::size_t i = 0; i < chart.size(); ++i)
    {
      std::int32_t unknown[3];
      std::complex<double> held[3];
      for (int j = 0; j < 3; ++j)
      {
        const std::int32_t point = this->Triangles[i][j];
        unknown[j] = unknownOf[point];
        held[j] = pinnedValue(point);
      }
      this->Lscm.Add(this->FlatElement(chart, i), unknown, held);
    }
    if (!this->Lscm.Solve(this->LscmSolution))
    {
      return false;
    }
    uv.resize(2 * static_cast<std::size_t>(numLocal));
    for (std::int32_t i = 0; i < numLocal; ++i)
    {
      const std::complex<double> f =
        unknownOf[i] >= 0 ? this->LscmSolution[unknownOf[i]] : pinnedValue(i);
      uv[2 * i] = f.real();
      uv[2 * i + 1] = f.imag();
    }
    return true;
  }

  // As-rigid-as-possible refinement (Liu et al. 2008, local/global) of a flattening `uv` of
  // the chart scaled to its 3D area: each iteration takes the rotation closest to every
  // triangle's Jacobian (local step), then the uv whose Jacobians best match those rotations in
  // the area-weighted least-squares sense (global step: one cotangent Laplacian, factored once,
  // solved for u and for v, with the first point held). Trades the conformal map's angle
  // fidelity for less area distortion and stretch. False when the factorization fails; the
  // result may flip, so the caller checks it.
  bool Rigid(const std::vector<SeamIndex>& chart, std::vector<double>& uv, int iterations)
  {
    const auto numLocal = static_cast<std::int32_t>(this->Points.size());
    if (numLocal < 4 || iterations <= 0)
    {
      return true; // a single triangle is already as rigid as its conformal map
    }
    std::vector<Element> elements(chart.size());
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(chart.size() * 9);
    for (std::size_t i = 0; i < chart.size(); ++i)
    {
      const Element& element = elements[i] = this->FlatElement(chart, i);
      for (int j = 0; j < 3; ++j)
      {
        const std::int32_t row = this->Triangles[i][j] - 1; // point 0 is held
        for (int k = 0; k < 3 && row >= 0; ++k)
        {
          const std::int32_t col = this->Triangles[i][k] - 1;
          if (col >= 0)
          {
            triplets.emplace_back(row, col,
              element.Area * (element.Gx[j] * element.Gx[k] + element.Gy[j] * element.Gy[k]));
          }
        }
      }
    }
    Eigen::SparseMatrix<double> laplacian(numLocal - 1, numLocal - 1);
    laplacian.setFromTriplets(triplets.begin(), triplets.end());
    triplets = {};
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    solver.compute(laplacian);
    if (solver.info() != Eigen::Success)
    {
      return false;
    }
    const double heldU = uv[0], heldV = uv[1];
    Eigen::VectorXd rhsU(numLocal - 1), rhsV(numLocal - 1);
    for (int iteration = 0; iteration < iterations; ++iteration)
    {
      rhsU.setZero();
      rhsV.setZero();
      for (std::size_t i = 0; i < chart.size(); ++i)
      {
        const Element& element = elements[i];
        const auto& tri = this->Triangles[i];
        // The Jacobian [a b; c d] of the current map and its closest rotation
        // [cos -sin; sin cos], which maximizes cos (a + d) + sin (c - b).
        double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
        for (int j = 0; j < 3; ++j)
        {
          a += uv[2 * tri[j]] * element.Gx[j];
          b += uv[2 * tri[j]] * element.Gy[j];
          c += uv[2 * tri[j] + 1] * element.Gx[j];
          d += uv[2 * tri[j] + 1] * element.Gy[j];
        }
        const double angle = std::atan2(c - b, a + d);
        const double cosA = std::cos(angle), sinA = std::sin(angle);
        // Target gradients: of u (cos, -sin), of v (sin, cos).
        for (int j = 0; j < 3; ++j)
        {
          const std::int32_t row = tri[j] - 1;
          if (row < 0)
          {
            continue;
          }
          rhsU[row] += element.Area * (element.Gx[j] * cosA - element.Gy[j] * sinA);
          rhsV[row] += element.Area * (element.Gx[j] * sinA + element.Gy[j] * cosA);
          // The held point's share moves to the right-hand side.
          for (int k = 0; k < 3; ++k)
          {
            if (tri[k] == 0)
            {
              const double q =
                element.Area * (element.Gx[j] * element.Gx[k] + element.Gy[j] * element.Gy[k]);
              rhsU[row] -= q * heldU;
              rhsV[row] -= q * heldV;
            }
          }
        }
      }
      const Eigen::VectorXd u = solver.solve(rhsU), v = solver.solve(rhsV);
      if (solver.info() != Eigen::Success)
      {
        return false;
      }
      for (std::int32_t p = 1; p < numLocal; ++p)
      {
        uv[2 * p] = u[p - 1];
        uv[2 * p + 1] = v[p - 1];
      }
    }
    return true;
  }

  // Sander et al.'s stretch of a flattening scaled to the chart's 3D area (ScaleAndCheck), as
  // EvaluateAtlas measures it up to the atlas's common scale: the area-weighted sum of the
  // triangles' L2^2 and the largest Linf^2.
  struct Stretch
  {
    double WeightedL2Squared = 0.0, LinfSquared = 0.0;
  };
  // The chart's L2 stretch (Sander et al.) for uv scaled to its 3D area (ScaleAndCheck).
  double L2StretchOf(const std::vector<SeamIndex>& chart, const std::vector<double>& uv) const
  {
    double area = 0.0;
    for (SeamIndex t : chart)
    {
      area += this->Clean.Area[t];
    }
    return area > 0.0 ? std::sqrt(this->StretchOf(chart, uv).WeightedL2Squared / area) : 1.0;
  }

  Stretch StretchOf(const std::vector<SeamIndex>& chart, const std::vector<double>& uv) const
  {
    Stretch stretch;
    for (std::size_t i = 0; i < chart.size(); ++i)
    {
      const Element element = this->FlatElement(chart, i);
      const auto& tri = this->Triangles[i];
      const double u[3] = { uv[2 * tri[0]], uv[2 * tri[1]], uv[2 * tri[2]] };
      const double v[3] = { uv[2 * tri[0] + 1], uv[2 * tri[1] + 1], uv[2 * tri[2] + 1] };
      const TriangleStretch t = StretchOfTriangle(element, u, v);
      stretch.WeightedL2Squared += element.Area * t.L2Squared;
      stretch.LinfSquared = std::max(stretch.LinfSquared, t.LinfSquared);
    }
    return stretch;
  }

  // The chart's LSCM, scaled to its 3D area and checked, then refined by `rigidIterations` of
  // Rigid when that stays free of flips and overlaps and neither stretch grows (the
  // refinement lowers most charts' L2 and Linf, but can stretch a few triangles further: on
  // the 1M-triangle bumpy sphere it raised the largest Linf). False when the LSCM fails the
  // check.
  bool Flatten(const std::vector<SeamIndex>& chart, std::vector<double>& uv, int rigidIterations)
  {
    if (!(this->Conformal(chart, uv) && this->ScaleAndCheck(chart, uv)))
    {
      return false;
    }
    if (rigidIterations > 0)
    {
      std::vector<double> refined = uv;
      if (this->Rigid(chart, refined, rigidIterations) && this->ScaleAndCheck(chart, refined))
      {
        const Stretch before = this->StretchOf(chart, uv), after = this->StretchOf(chart, refined);
        if (after.WeightedL2Squared <= before.WeightedL2Squared &&
          after.LinfSquared <= before.LinfSquared)
        {
          uv.swap(refined);
        }
      }
    }
    return true;
  }

  // Scales uv to the chart's 3D area; false when a uv triangle is flipped or (nearly) empty,
  // or two uv triangles overlap.
  bool ScaleAndCheck(const std::vector<SeamIndex>& chart, std::vector<double>& uv) const
  {
    double surface = 0.0, flat = 0.0;
    std::vector<double> signedArea(chart.size());
    for (std::size_t i = 0; i < chart.size(); ++i)
    {
      const auto& tri = this->Triangles[i];
      const double ax = uv[2 * tri[1]] - uv[2 * tri[0]], ay = uv[2 * tri[1] + 1] - uv[2 * tri[0] + 1];
      const double bx = uv[2 * tri[2]] - uv[2 * tri[0]], by = uv[2 * tri[2] + 1] - uv[2 * tri[0] + 1];
      signedArea[i] = 0.5 * (ax * by - ay * bx);
      surface += this->Clean.Area[chart[i]];
      flat += std::abs(signedArea[i]);
    }
    if (!(flat > 0.0) || !std::isfinite(flat))
    {
      return false;
    }
    const double scale = std::sqrt(surface / flat);
    for (std::size_t i = 0; i < chart.size(); ++i)
    {
      // Relative to the triangle's own area: a sliver squashed to nothing is as bad as a flip.
      if (!(signedArea[i] * scale * scale > 1e-9 * this->Clean.Area[chart[i]]))
      {
        return false;
      }
    }
    for (double& value : uv)
    {
      value *= scale;
    }
    if (chart.size() < 2)
    {
      return true;
    }
    // Most charts are proved free of overlaps from their boundary, at a fraction of the pair
    // search's cost (which answers the rest).
    if (this->BoundaryIsLoop &&
      atlas::ProvedInjective(uv.data(), this->Triangles.data(), this->Triangles.size(),
        this->BoundaryPoints, this->BoundaryEnds))
    {
      return true;
    }
    std::vector<SeamIndex> local(3 * chart.size());
    for (std::size_t i = 0; i < chart.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        local[3 * i + k] = this->Triangles[i][k];
      }
    }
    // FindOverlaps would try the same proof again (from the same boundary) before its search.
    const auto count = static_cast<SeamIndex>(chart.size());
    const SeamIndex overlaps = this->BoundaryIsLoop
      ? atlas::SearchOverlaps(uv.data(), count, local.data(), nullptr)
      : atlas::FindOverlaps(uv.data(), count, local.data(), nullptr);
    return overlaps == 0;
  }

  const CleanMesh& Clean;
  std::vector<std::int32_t> Label;
  std::int32_t CurrentLabel = 0;
  std::vector<SeamIndex> Local;
  std::vector<SeamIndex> Points;                       // local -> input point
  std::vector<std::array<std::int32_t, 3>> Triangles; // local triangles, chart order
  std::vector<std::int32_t> BoundaryPoints;            // local, one per boundary half-edge
  std::vector<std::int32_t> BoundaryEnds;              // local, where that half-edge ends
  bool BoundaryIsLoop = false;                         // IsDisk passed on the current chart
  ConformalSystem Lscm;                                // Conformal's system and solution,
  std::vector<std::complex<double>> LscmSolution;      // whose memory charts reuse
};

// The texel density (texels per surface unit) of an atlas of that resolution filled to 70%.
double ExpectedDensity(int resolution, double totalArea)
{
  return resolution * std::sqrt(0.7 / totalArea);
}

// A chart's packing cost: the area of its smallest rectangle, at `density`, grown by `grow`
// texels (the gutter and a texel of rounding); gutterShare is the cost over the bare rectangle.
double PackingCost(const atlas::FlatChart& chart, double density, double grow, double& gutterShare)
{
  const std::array<double, 2> sides = atlas::RectangleExtents(chart);
  const double cost = (sides[0] * density + grow) * (sides[1] * density + grow);
  const double bare = sides[0] * sides[1] * density * density;
  gutterShare = bare > 0.0 ? cost / bare : std::numeric_limits<double>::infinity();
  return cost;
}

// The packing costs of all charts over their bare rectangles.
double GutterShareOf(const std::vector<atlas::FlatChart>& charts, double density, double grow)
{
  double withGutter = 0.0, bare = 0.0;
  for (const atlas::FlatChart& chart : charts)
  {
    double share = 0.0;
    const double cost = PackingCost(chart, density, grow, share);
    withGutter += cost;
    bare += cost / share;
  }
  return bare > 0.0 ? withGutter / bare : std::numeric_limits<double>::infinity();
}

// Flattens unions of neighbouring charts as one chart, and measures them on their own.
class UnionFlattener
{
public:
  UnionFlattener(const CleanMesh& clean, ChartWorker& worker, int rigidIterations)
    : Clean(clean)
    , Worker(worker)
    , RigidIterations(rigidIterations)
  {
  }

  // True, with the union in `flat`, when the triangles in `joined` make a disk that LSCM (and
  // RigidIterations) flattens.
  bool Flatten(const std::vector<SeamIndex>& joined, atlas::FlatChart& flat)
  {
    this->Worker.Begin(joined);
    const bool ok = this->Worker.IsDisk(joined) &&
      this->Worker.Flatten(joined, this->UV, this->RigidIterations);
    if (ok)
    {
      flat.Points = this->Worker.Points;
      flat.Triangles = this->Worker.Triangles;
      flat.UV = this->UV;
      flat.InputTriangles.clear();
      flat.InputTriangles.reserve(joined.size());
      for (const SeamIndex t : joined)
      {
        flat.InputTriangles.push_back(this->Clean.InputTriangle[t]);
      }
    }
    this->Worker.End();
    return ok;
  }

  // True when the flattened union has no flip and no overlap, and its own stretch (normalized
  // over the union) is within maxL2 and maxLinf.
  bool WithinLimits(const atlas::FlatChart& flat, double maxL2, double maxLinf)
  {
    this->VertexPoints.resize(3 * flat.Points.size());
    for (std::size_t i = 0; i < flat.Points.size(); ++i)
    {
      const Vec3 p = this->Clean.Point(flat.Points[i]);
      this->VertexPoints[3 * i] = p.x;
      this->VertexPoints[3 * i + 1] = p.y;
      this->VertexPoints[3 * i + 2] = p.z;
    }
    this->LocalTriangles.resize(3 * flat.Triangles.size());
    for (std::size_t i = 0; i < flat.Triangles.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->LocalTriangles[3 * i + k] = flat.Triangles[i][k];
      }
    }
    const AtlasEvaluation evaluation = EvaluateAtlas(static_cast<SeamIndex>(flat.Points.size()),
      this->VertexPoints.data(), flat.UV.data(), static_cast<SeamIndex>(flat.Triangles.size()),
      this->LocalTriangles.data(), nullptr);
    return evaluation.Flipped == 0 && evaluation.OverlappingPairs == 0 &&
      evaluation.L2 <= maxL2 && evaluation.Linf <= maxLinf;
  }

private:
  const CleanMesh& Clean;
  ChartWorker& Worker;
  int RigidIterations = 0;
  std::vector<double> UV, VertexPoints;
  std::vector<SeamIndex> LocalTriangles;
};

// Removes the charts merged into others (no members left), keeping the order of the rest.
void DropMergedCharts(std::vector<atlas::FlatChart>& charts, std::vector<std::vector<SeamIndex>>& members)
{
  std::size_t kept = 0;
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    if (!members[c].empty())
    {
      if (kept != c)
      {
        charts[kept] = std::move(charts[c]);
        members[kept] = std::move(members[c]);
      }
      ++kept;
    }
  }
  charts.resize(kept);
  members.resize(kept);
}

// Merges neighbouring flattened charts (txk/Atlas.h, MergeFlattenedCharts). members[c] lists
// chart c's kept triangles in the order of charts[c].Triangles. A chart's packing cost is the
// area of its smallest rectangle grown by the gutter and a texel of rounding, at the density of
// an atlas 70% full. Nothing is merged when the costs exceed the bare rectangles by under 12%
// in all. Otherwise charts whose gutter makes up at least a tenth of the cost try, the
// thinnest first, up to three neighbours (most shared edges first); a union is kept when it is
// a disk, flattens without flips or overlaps with an L2 stretch of at most MergeMaxStretch and
// an Linf of at most MergeMaxLinf, and costs less than the two charts apart. A merged chart may
// merge again (up to 4 passes, while a pass saves 0.5% of the cost); merges saving under 5% in
// all are undone. The flattening of the unions tried is bounded by half the triangle count
// plus 20000 triangles, and each union by 500 triangles, so the step stays linear in the mesh.
// Then small charts are attached to a neighbour (AttachSmallCharts; *attached counts them,
// among the merges returned). When merging is tried, *before gets the charts as they were.
SeamIndex MergeFlattenedCharts(const CleanMesh& clean, const AtlasOptions& options,
  double gutterTexels, ChartWorker& worker, std::vector<atlas::FlatChart>& charts,
  std::vector<std::vector<SeamIndex>>& members, std::vector<atlas::FlatChart>* before,
  SeamIndex* attached)
{
  const std::size_t numCharts = charts.size();
  if (numCharts < 2)
  {
    return 0;
  }
  double totalArea = 0.0;
  for (const double area : clean.Area)
  {
    totalArea += area;
  }
  const double density = ExpectedDensity(options.Resolution, totalArea);
  const double grow = gutterTexels + 1.0;
  auto packingCost = [&](const atlas::FlatChart& chart, double& gutterShare) {
    return PackingCost(chart, density, grow, gutterShare);
  };
  const double minGutterShare = 1.1, minAtlasGutterShare = 1.12;
  // Unions of at most 500 triangles: re-flattening costs grow with the union, and on the
  // benchmark's meshes merges of larger charts (bumpy spheres of 100k and 1M triangles, with
  // charts of 130 and 730 triangles on average) cost time and never packed denser.
  const atlas::ChartLimits limits(options);
  const std::size_t maxTriangles = std::min<std::size_t>(500, limits.MaxTriangles);
  std::vector<double> cost(numCharts), gutterShare(numCharts);
  std::vector<std::int32_t> chartOf(static_cast<std::size_t>(clean.Size()), -1);
  for (std::size_t c = 0; c < numCharts; ++c)
  {
    cost[c] = packingCost(charts[c], gutterShare[c]);
    for (const SeamIndex t : members[c])
    {
      chartOf[t] = static_cast<std::int32_t>(c);
    }
  }
  // Only worth trying when gutters take a good share of the atlas: measured on the benchmark's
  // meshes, the merged charts packed denser where the gutters and rounding grew the rectangles
  // by 22% (spider) and 15% (3DSMaxExport), and not at 10% (Wuson, where merging and the
  // packing estimates only cost time).
  double withGutter = 0.0, bare = 0.0;
  for (std::size_t c = 0; c < numCharts; ++c)
  {
    withGutter += cost[c];
    bare += cost[c] / gutterShare[c];
  }
  if (!(withGutter >= minAtlasGutterShare * bare))
  {
    return 0;
  }
  *before = charts;
  // Kept with the charts as they were: the merges change both, and an undo restores both.
  std::vector<std::vector<SeamIndex>> membersBefore = members;
  double budget = 0.5 * static_cast<double>(clean.Size()) + 20000.0;
  SeamIndex merges = 0;
  std::vector<std::pair<std::int32_t, int>> shared;
  std::vector<SeamIndex> joined;
  UnionFlattener unions(clean, worker, options.RigidIterations);
  double total = withGutter;
  for (int pass = 0; pass < 4 && budget > 0.0; ++pass)
  {
    const double passStart = total;
    std::vector<std::size_t> order;
    for (std::size_t c = 0; c < numCharts; ++c)
    {
      if (!members[c].empty() && gutterShare[c] >= minGutterShare)
      {
        order.push_back(c);
      }
    }
    std::stable_sort(order.begin(), order.end(),
      [&gutterShare](std::size_t a, std::size_t b) { return gutterShare[a] > gutterShare[b]; });
    bool merged = false;
    for (const std::size_t a : order)
    {
      if (members[a].empty() || budget <= 0.0)
      {
        continue;
      }
      CountSharedEdges(clean, members[a], chartOf, static_cast<std::int32_t>(a), shared);
      std::sort(shared.begin(), shared.end(), [](const auto& x, const auto& y) {
        return x.second != y.second ? x.second > y.second : x.first < y.first;
      });
      shared.resize(std::min<std::size_t>(shared.size(), 3));
      for (const auto& entry : shared)
      {
        const auto b = static_cast<std::size_t>(entry.first);
        if (members[a].size() + members[b].size() > maxTriangles ||
          !limits.AllowUnion(clean, members[a], members[b]))
        {
          continue;
        }
        joined = members[b];
        joined.insert(joined.end(), members[a].begin(), members[a].end());
        budget -= static_cast<double>(joined.size());
        atlas::FlatChart flat;
        double joinedCost = 0.0, joinedShare = 0.0;
        bool ok = unions.Flatten(joined, flat);
        if (ok)
        {
          joinedCost = packingCost(flat, joinedShare);
          ok = joinedCost < cost[a] + cost[b];
        }
        if (!ok ||
          !unions.WithinLimits(flat, atlas::MergeStretchLimit(options), options.MergeMaxLinf))
        {
          continue;
        }
        for (const SeamIndex t : joined)
        {
          chartOf[t] = static_cast<std::int32_t>(b);
        }
        charts[b] = std::move(flat);
        members[b] = joined;
        members[a].clear();
        total += joinedCost - cost[a] - cost[b];
        cost[b] = joinedCost;
        gutterShare[b] = joinedShare;
        ++merges;
        merged = true;
        break;
      }
    }
    // Another pass only while they pay (0.5% of the rectangles' cost).
    if (!merged || passStart - total < 0.005 * withGutter)
    {
      break;
    }
  }
  // Then small charts are attached to a neighbour (AttachSmallCharts), unless that cannot make the
  // merges pay (below): an attachment saves at most the small chart's cost.
  double attachable = 0.0;
  for (std::size_t c = 0; c < numCharts; ++c)
  {
    attachable += !members[c].empty() && members[c].size() <= atlas::AttachMaxTriangles ? cost[c] : 0.0;
  }
  if (attachable > 0.0 && total - attachable <= 0.95 * withGutter)
  {
    *attached = atlas::AttachSmallCharts(
      clean, options, maxTriangles, charts, members, chartOf, cost, gutterShare, packingCost);
    merges += *attached;
    if (*attached > 0)
    {
      total = 0.0;
      for (std::size_t c = 0; c < numCharts; ++c)
      {
        double share = 0.0;
        total += members[c].empty() ? 0.0 : packingCost(charts[c], share);
      }
    }
  }
  // Merges that save under 5% of the rectangles' cost are undone: measured on the benchmark's
  // meshes, they saved 18% (spider) and 10% (3DSMaxExport), where the merged charts packed
  // denser, and 1.5-2% (bumpy spheres), where they did not.
  if (!(total <= 0.95 * withGutter))
  {
    charts = std::move(*before);
    members = std::move(membersBefore);
    before->clear();
    *attached = 0;
    return 0;
  }
  DropMergedCharts(charts, members);
  return merges;
}

// MergeDownToMaxCharts flattens unions of at most ForcedMergeBudget times the mesh's triangles
// plus ForcedMergeMinBudget in all, in up to ForcedMergeRounds rounds.
constexpr double ForcedMergeBudget = 8.0;
constexpr double ForcedMergeMinBudget = 200000.0;
constexpr int ForcedMergeRounds = 3;

// MaxCharts where wider normal limits did not get there (txk/Atlas.h, MaxCharts): the smallest
// chart (by area) merges into the first neighbour, most shared edges first, whose union with it
// is a disk that flattens without flips or overlaps and within MaxChartStretch (L2): stretch is
// traded for the count asked for, whatever the gutters cost. Until there are MaxCharts, no
// chart can merge, or the budget is spent (a chart growing over the whole mesh would otherwise
// cost its size squared). partDone hears the share of the merges or of the budget done, the
// larger, and stops them when it returns false. Returns the merges.
SeamIndex MergeDownToMaxCharts(const CleanMesh& clean, const AtlasOptions& options,
  ChartWorker& worker, std::vector<atlas::FlatChart>& charts,
  std::vector<std::vector<SeamIndex>>& members, const std::function<bool(double)>& partDone)
{
  const std::size_t numCharts = charts.size();
  const auto target = static_cast<std::size_t>(options.MaxCharts);
  if (options.MaxCharts <= 0 || numCharts <= target)
  {
    return 0;
  }
  const double maxL2 =
    options.MaxChartStretch > 0.0 ? options.MaxChartStretch : std::numeric_limits<double>::infinity();
  const atlas::ChartLimits limits(options);
  std::vector<std::int32_t> chartOf(static_cast<std::size_t>(clean.Size()), -1);
  std::vector<double> area(numCharts, 0.0);
  using Entry = std::pair<double, std::int32_t>; // area, chart
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> smallest;
  for (std::size_t c = 0; c < numCharts; ++c)
  {
    for (const SeamIndex t : members[c])
    {
      chartOf[t] = static_cast<std::int32_t>(c);
      area[c] += clean.Area[t];
    }
    smallest.emplace(area[c], static_cast<std::int32_t>(c));
  }
  const double fullBudget =
    ForcedMergeBudget * static_cast<double>(clean.Size()) + ForcedMergeMinBudget;
  double budget = fullBudget;
  UnionFlattener unions(clean, worker, options.RigidIterations);
  std::vector<std::pair<std::int32_t, int>> shared;
  std::vector<SeamIndex> joined;
  std::size_t alive = numCharts;
  SeamIndex merges = 0;
  // Charts that found no neighbour to merge with try again, in up to ForcedMergeRounds rounds,
  // after the merges of the round before changed their neighbours.
  std::vector<Entry> failed;
  SeamIndex mergesBefore = 0;
  int round = 1;
  while (alive > target && budget > 0.0)
  {
    if (smallest.empty())
    {
      if (round == ForcedMergeRounds || merges == mergesBefore || failed.empty())
      {
        break;
      }
      ++round;
      mergesBefore = merges;
      for (const Entry& entry : failed)
      {
        smallest.push(entry);
      }
      failed.clear();
    }
    const auto [queuedArea, a] = smallest.top();
    smallest.pop();
    if (members[a].empty() || queuedArea != area[a])
    {
      continue; // merged away, or queued again since with its new area
    }
    const double done = std::max(1.0 - budget / fullBudget,
      static_cast<double>(numCharts - alive) / static_cast<double>(numCharts - target));
    if (partDone && !partDone(done))
    {
      break;
    }
    CountSharedEdges(clean, members[a], chartOf, a, shared);
    std::sort(shared.begin(), shared.end(), [](const auto& x, const auto& y) {
      return x.second != y.second ? x.second > y.second : x.first < y.first;
    });
    bool merged = false;
    for (const auto& entry : shared)
    {
      const auto b = static_cast<std::size_t>(entry.first);
      if (!limits.Allow(members[a].size() + members[b].size(), area[a] + area[b]))
      {
        continue;
      }
      joined = members[b];
      joined.insert(joined.end(), members[a].begin(), members[a].end());
      budget -= static_cast<double>(joined.size());
      atlas::FlatChart flat;
      if (!unions.Flatten(joined, flat) ||
        !unions.WithinLimits(flat, maxL2, std::numeric_limits<double>::infinity()))
      {
        continue;
      }
      for (const SeamIndex t : members[a])
      {
        chartOf[t] = static_cast<std::int32_t>(b);
      }
      charts[b] = std::move(flat);
      members[b] = joined;
      members[a].clear();
      area[b] += area[a];
      smallest.emplace(area[b], static_cast<std::int32_t>(b));
      --alive;
      ++merges;
      merged = true;
      break;
    }
    if (!merged)
    {
      failed.emplace_back(queuedArea, a);
    }
  }
  DropMergedCharts(charts, members);
  return merges;
}

// What flattening makes of charts: the flat charts, their kept triangles and the counters.
struct Flattened
{
  std::vector<atlas::FlatChart> Charts;
  std::vector<std::vector<SeamIndex>> Members;
  SeamIndex DiskSplits = 0, FlipSplits = 0, PlanarFallbacks = 0, FillSplits = 0, StretchSplits = 0;

  // Moves other's charts after these and adds its counters.
  void Append(Flattened&& other)
  {
    std::move(other.Charts.begin(), other.Charts.end(), std::back_inserter(this->Charts));
    std::move(other.Members.begin(), other.Members.end(), std::back_inserter(this->Members));
    this->DiskSplits += other.DiskSplits;
    this->FlipSplits += other.FlipSplits;
    this->PlanarFallbacks += other.PlanarFallbacks;
    this->FillSplits += other.FillSplits;
    this->StretchSplits += other.StretchSplits;
  }

  // The counters as the result reports them.
  void CountInto(AtlasResult& result) const
  {
    result.DiskSplits = this->DiskSplits;
    result.FlipSplits = this->FlipSplits;
    result.PlanarFallbacks = this->PlanarFallbacks;
    result.FillSplits = this->FillSplits;
    result.StretchSplits = this->StretchSplits;
  }
};

// FlattenCharts' thresholds, the same for every chart of a mesh.
struct FlattenRules
{
  // A flattened chart filling under 42% of its smallest rectangle (a bent strip, a ring, a
  // ragged patch) wastes the rest of it in the packing: it is split in two like a chart that
  // is not a disk, up to twice as many times as there were charts (so a mesh of such shapes is
  // not shredded). Measured on the benchmark's meshes: 1/3 left sphereWithHole at 61% and the
  // bumpy spheres at 64-65% and 62%, 0.42 gives 67%, 67% and 64%.
  double MinRectangleFill = 0.42;
  std::size_t MinFillSplitTriangles = 8;
  // Charts of 2 to 7 triangles are split too when they would cover at least (4 gutters)^2
  // texels at the density of an atlas 70% full (a bent strip of a low-poly leg); smaller ones
  // are left whole: their gutter costs more than their rectangle wastes.
  double MinSmallSplitArea = 0.0;
  double CosPlanarFallback = 0.5; // 60 degrees
  int RigidIterations = 0;         // AtlasOptions::RigidIterations
  double MaxChartStretch = 0.0;    // AtlasOptions::MaxChartStretch
};

// Flattens one chart and, depth first, the pieces it is split into, appending to `out`; fill
// splits stop once out.FillSplits reaches maxFillSplits.
void FlattenTree(const CleanMesh& clean, ChartWorker& worker, std::vector<SeamIndex> root,
  const FlattenRules& rules, SeamIndex maxFillSplits, Flattened& out)
{
  std::vector<std::vector<SeamIndex>> pending;
  pending.push_back(std::move(root));
  std::vector<double> uv;
  while (!pending.empty())
  {
    std::vector<SeamIndex> chart = std::move(pending.back());
    pending.pop_back();
    worker.Begin(chart);
    if (!worker.IsDisk(chart))
    {
      worker.End();
      ++out.DiskSplits;
      worker.Split(chart, pending);
      continue;
    }
    const auto [normal, minCos] = worker.MeanNormal(chart);
    bool ok = false;
    if (minCos >= 1.0 - 1e-12)
    {
      worker.Project(normal, uv);
      ok = worker.ScaleAndCheck(chart, uv);
    }
    if (!ok)
    {
      ok = worker.Flatten(chart, uv, rules.RigidIterations);
      if (!ok && minCos >= rules.CosPlanarFallback)
      {
        worker.Project(normal, uv);
        ok = worker.ScaleAndCheck(chart, uv);
        out.PlanarFallbacks += ok;
      }
    }
    if (!ok)
    {
      worker.End();
      ++out.FlipSplits;
      worker.Split(chart, pending);
      continue;
    }
    if (rules.MaxChartStretch > 0.0 && chart.size() >= 2 &&
      worker.L2StretchOf(chart, uv) > rules.MaxChartStretch)
    {
      worker.End();
      ++out.StretchSplits;
      worker.Split(chart, pending);
      continue;
    }
    atlas::FlatChart flat;
    flat.Points = worker.Points;
    flat.Triangles = worker.Triangles;
    flat.UV = uv;
    auto largeEnough = [&]() {
      if (chart.size() >= rules.MinFillSplitTriangles)
      {
        return true;
      }
      double area = 0.0;
      for (SeamIndex t : chart)
      {
        area += clean.Area[t];
      }
      return chart.size() >= 2 && area >= rules.MinSmallSplitArea;
    };
    if (largeEnough() && out.FillSplits < maxFillSplits &&
      atlas::RectangleFill(flat) < rules.MinRectangleFill)
    {
      worker.End();
      ++out.FillSplits;
      worker.Split(chart, pending);
      continue;
    }
    flat.InputTriangles.reserve(chart.size());
    for (SeamIndex t : chart)
    {
      flat.InputTriangles.push_back(clean.InputTriangle[t]);
    }
    out.Charts.push_back(std::move(flat));
    out.Members.push_back(std::move(chart));
    worker.End();
  }
}

// Chart workers for the threads of a parallel loop: each range takes one and gives it back
// (a worker's scratch is sized for the whole mesh, so there is one per thread, not per chart).
class WorkerPool
{
public:
  WorkerPool(const CleanMesh& clean, ChartWorker& first)
    : Clean(clean)
    , Free{ &first }
  {
  }

  ChartWorker* Take()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    if (this->Free.empty())
    {
      this->Owned.push_back(std::make_unique<ChartWorker>(this->Clean));
      return this->Owned.back().get();
    }
    ChartWorker* worker = this->Free.back();
    this->Free.pop_back();
    return worker;
  }

  void Give(ChartWorker* worker)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Free.push_back(worker);
  }

private:
  const CleanMesh& Clean;
  std::mutex Mutex;
  std::vector<ChartWorker*> Free;
  std::vector<std::unique_ptr<ChartWorker>> Owned;
};

// Progress reports during flattening: about this many, from slices of at least this many
// triangles.
constexpr double ProgressSlices = 20.0;
constexpr double ProgressSliceMinTriangles = 2000.0;

// Steps 4 and 5 for the grown charts in `pending`: every chart that is a disk is flattened (or
// split, see txk/Atlas.h); returns the flat charts with their kept triangles, and the splits and
// fallbacks counted. The charts go from the last one to the first, each
// with its pieces depth first. With a Parallel loop the charts are flattened at once, each on its
// own, and joined in that same order; the fill-split budget is shared, so when the charts used
// more than it in all (some split would have been refused), they are flattened again one after
// another. The result is the same either way.
Flattened FlattenCharts(const CleanMesh& clean, ChartWorker& worker,
  const std::vector<std::vector<SeamIndex>>& pending, double gutterTexels, double totalArea,
  int resolution, int rigidIterations, double maxChartStretch, const ParallelFor& parallelFor,
  const std::function<bool(double)>& partDone)
{
  FlattenRules rules;
  rules.RigidIterations = rigidIterations;
  rules.MaxChartStretch = maxChartStretch;
  rules.MinSmallSplitArea = 16.0 * gutterTexels * gutterTexels /
    (0.7 * resolution * resolution) * totalArea;
  const auto maxFillSplits = 2 * static_cast<SeamIndex>(pending.size());
  Flattened all;
  // Progress goes by triangles (a chart's flattening costs about as much as its triangles).
  double numTriangles = 0.0;
  for (const std::vector<SeamIndex>& chart : pending)
  {
    numTriangles += static_cast<double>(chart.size());
  }
  if (parallelFor && pending.size() > 1)
  {
    std::vector<Flattened> trees(pending.size());
    WorkerPool pool(clean, worker);
    // With progress reports, the charts go to the threads a slice of about a twentieth of the
    // triangles at a time (but at least ProgressSliceMinTriangles: each slice waits for its
    // slowest chart), and the reports come between slices, on this thread.
    const double sliceTriangles = partDone
      ? std::max(numTriangles / ProgressSlices, ProgressSliceMinTriangles)
      : std::numeric_limits<double>::infinity();
    double done = 0.0;
    for (std::size_t first = 0; first < pending.size();)
    {
      std::size_t last = first;
      double slice = 0.0;
      while (last < pending.size() && (last == first || slice < sliceTriangles))
      {
        slice += static_cast<double>(pending[last++].size());
      }
      parallelFor(static_cast<SeamIndex>(last - first), [&](SeamIndex begin, SeamIndex end) {
        ChartWorker* own = pool.Take();
        for (auto i = first + static_cast<std::size_t>(begin); i < first + static_cast<std::size_t>(end); ++i)
        {
          FlattenTree(clean, *own, pending[i], rules, std::numeric_limits<SeamIndex>::max(), trees[i]);
        }
        pool.Give(own);
      });
      done += slice;
      first = last;
      if (partDone && !partDone(done / numTriangles))
      {
        return all;
      }
    }
    SeamIndex fillSplits = 0;
    for (const Flattened& tree : trees)
    {
      fillSplits += tree.FillSplits;
    }
    if (fillSplits <= maxFillSplits)
    {
      for (std::size_t i = trees.size(); i-- > 0;)
      {
        all.Append(std::move(trees[i]));
      }
      return all;
    }
  }
  double done = 0.0;
  for (std::size_t i = pending.size(); i-- > 0;)
  {
    FlattenTree(clean, worker, pending[i], rules, maxFillSplits, all);
    done += static_cast<double>(pending[i].size());
    if (partDone && !partDone(done / numTriangles))
    {
      return all;
    }
  }
  return all;
}

// PackCharts with the options' limits; *cutCharts: the long charts it cut.
double PackWithOptions(std::vector<atlas::FlatChart>& charts, const AtlasOptions& options,
  double gutterTexels, int quickGrid, std::string* error, std::size_t* cutCharts)
{
  const auto maxCharts = static_cast<std::size_t>(std::max<SeamIndex>(0, options.MaxCharts));
  return atlas::PackCharts(charts, options.Resolution, gutterTexels, options.RotateCharts, error,
    quickGrid, options.MaxPackingGrid, maxCharts, cutCharts);
}

// Packs two chart sets (quickGrid as PackCharts' maxGrid: 0 in full, else a quick estimate on
// that grid) and returns their scales, 0 for a set that does not pack, and in *cutCharts the
// long charts each cut. The two packings run at the same time when options.Parallel has
// threads: each depends only on its own charts, so the result is the same on any number of
// threads.
std::array<double, 2> PackTwo(std::vector<atlas::FlatChart>& first,
  std::vector<atlas::FlatChart>& second, const AtlasOptions& options, double gutterTexels,
  int quickGrid, std::array<std::size_t, 2>* cutCharts = nullptr)
{
  std::array<std::vector<atlas::FlatChart>*, 2> sets{ &first, &second };
  std::array<double, 2> scales{ 0.0, 0.0 };
  std::array<std::size_t, 2> cuts{ 0, 0 };
  const auto pack = [&](SeamIndex begin, SeamIndex end) {
    for (SeamIndex i = begin; i < end; ++i)
    {
      std::string ignored;
      scales[i] = PackWithOptions(*sets[i], options, gutterTexels, quickGrid, &ignored, &cuts[i]);
    }
  };
  if (options.Parallel)
  {
    options.Parallel(2, pack);
  }
  else
  {
    pack(0, 2);
  }
  if (cutCharts)
  {
    *cutCharts = cuts;
  }
  return scales;
}

// Packs copies of `charts` and of `other` in full (copies: a failed packing leaves the charts as
// they were for the packing after to report) and keeps the denser packing in `charts`, with its
// scale in packedScale; the charts keep their own on a tie, and stay unpacked when neither
// packs; cutCharts: the long charts the kept packing cut. True when `other` packed denser.
bool KeepDenserPacking(std::vector<atlas::FlatChart>& charts,
  const std::vector<atlas::FlatChart>& other, const AtlasOptions& options, double gutterTexels,
  double& packedScale, std::size_t& cutCharts)
{
  std::vector<atlas::FlatChart> first = charts, second = other;
  std::array<std::size_t, 2> cuts{ 0, 0 };
  const auto [firstScale, secondScale] = PackTwo(first, second, options, gutterTexels, 0, &cuts);
  if (secondScale > firstScale)
  {
    charts = std::move(second);
    packedScale = secondScale;
    cutCharts = cuts[1];
    return true;
  }
  if (firstScale > 0.0)
  {
    charts = std::move(first);
    packedScale = firstScale;
    cutCharts = cuts[0];
  }
  return false;
}

} // namespace

// The working grid on which merged and unmerged charts, and looser and tighter ones, are
// compared (cells per side).
constexpr int CoarsePackingGrid = 128;
// TryTighterCharts: charts grown with MaxNormalDeviationDegrees / TighterChartsFactor are tried
// when there are fewer than TighterChartsMaxCharts charts whose packing costs exceed their bare
// rectangles by less than TighterChartsMaxGutterShare. Measured on TxkAtlasBenchmark's meshes:
// the smooth spheres (6-28 charts, 3-4% of gutter) packed 2-5 points denser with the tighter
// charts; the Wuson (167 charts, 8%) and the bumpy spheres (11-14%) did not, and the try cost
// the Wuson half of its time.
constexpr double TighterChartsFactor = 1.375;
constexpr double TighterChartsMaxGutterShare = 1.1;
constexpr std::size_t TighterChartsMaxCharts = 64;
// Merged and unmerged charts whose quick estimates are within this factor are both packed in
// full when the unmerged ones are at most CloseEstimateMaxCharts (a full packing of 1000 charts
// takes a few tenths of a second).
constexpr double CloseEstimate = 1.04;
constexpr std::size_t CloseEstimateMaxCharts = 1024;

double AtlasGutterTexels(const AtlasOptions& options)
{
  if (options.GutterTexels >= 0.0)
  {
    return options.GutterTexels;
  }
  return std::ldexp(1.0, std::clamp(options.MipLevels, 0, 10));
}

namespace
{

bool MeshArraysValid(const AtlasMesh& mesh)
{
  return mesh.NumberOfPoints >= 0 && mesh.NumberOfTriangles >= 0 &&
    (mesh.NumberOfPoints == 0 || mesh.Points) && (mesh.NumberOfTriangles == 0 || mesh.Triangles);
}

// Meshes far from unit size: a squared cross product of two edges grows with the fourth power
// of the size, so from about 1e+-77 on the areas and normals under- or overflow (the Wuson at
// 1e-100 or 1e100 had "no triangle with an area"). Such a mesh is scaled by the power of two
// that brings the extent of the points its triangles use into [1/2, 1): exact, so its atlas is
// that of the mesh at that size. Returns that exponent, or 0 for extents in [2^-32, 2^32]
// (every mesh of ordinary units keeps its points as they are).
int NormalizingExponent(const AtlasMesh& mesh)
{
  double low[3], high[3];
  std::fill(low, low + 3, std::numeric_limits<double>::infinity());
  std::fill(high, high + 3, -std::numeric_limits<double>::infinity());
  for (SeamIndex i = 0; i < 3 * mesh.NumberOfTriangles; ++i)
  {
    const SeamIndex p = mesh.Triangles[i];
    if (p < 0 || p >= mesh.NumberOfPoints)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const double x = mesh.Points[3 * p + k];
      if (std::isfinite(x))
      {
        low[k] = std::min(low[k], x);
        high[k] = std::max(high[k], x);
      }
    }
  }
  // In halves: the extent of finite coordinates may pass the double range.
  double halfExtent = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    if (low[k] <= high[k])
    {
      halfExtent = std::max(halfExtent, 0.5 * high[k] - 0.5 * low[k]);
    }
  }
  if (!(halfExtent > 0.0) || (halfExtent >= 0x1p-33 && halfExtent <= 0x1p31))
  {
    return 0;
  }
  int exponent = 0;
  std::frexp(halfExtent, &exponent); // halfExtent in [2^(exponent-1), 2^exponent)
  return -(exponent + 1);
}

AtlasResult ComputeAtlasAtUnitScale(const AtlasMesh& mesh, const AtlasOptions& options);

} // namespace

AtlasResult ComputeAtlas(const AtlasMesh& mesh, const AtlasOptions& options)
{
  const int exponent = MeshArraysValid(mesh) ? NormalizingExponent(mesh) : 0;
  if (exponent == 0)
  {
    return ComputeAtlasAtUnitScale(mesh, options);
  }
  std::vector<double> points(mesh.Points, mesh.Points + 3 * mesh.NumberOfPoints);
  for (double& x : points)
  {
    x = std::ldexp(x, exponent);
  }
  AtlasMesh scaled = mesh;
  scaled.Points = points.data();
  AtlasOptions scaledOptions = options;
  scaledOptions.MaxChartArea = std::ldexp(options.MaxChartArea, 2 * exponent);
  AtlasResult result = ComputeAtlasAtUnitScale(scaled, scaledOptions);
  // Back to the mesh's units: lengths scale by 2^exponent, areas by its square.
  result.TexelsPerUnit = std::ldexp(result.TexelsPerUnit, exponent);
  result.Evaluation.SurfaceArea = std::ldexp(result.Evaluation.SurfaceArea, -2 * exponent);
  for (AtlasEvaluation::Chart& chart : result.Evaluation.Charts)
  {
    chart.SurfaceArea = std::ldexp(chart.SurfaceArea, -2 * exponent);
  }
  return result;
}

namespace
{

AtlasResult ComputeAtlasAtUnitScale(const AtlasMesh& mesh, const AtlasOptions& options)
{
  AtlasResult result;
  if (!MeshArraysValid(mesh))
  {
    result.Error = "the mesh has negative sizes or missing arrays";
    return result;
  }
  if (!(options.MaxNormalDeviationDegrees > 0.0 && options.MaxNormalDeviationDegrees < 180.0))
  {
    result.Error = "the maximum normal deviation must be in (0, 180) degrees";
    return result;
  }
  if (options.Resolution < 8 || options.Resolution > (1 << 16))
  {
    result.Error = "the resolution must be in [8, 65536] texels";
    return result;
  }
  if (options.MaxPackingGrid < 128 || options.MaxPackingGrid > (1 << 14))
  {
    result.Error = "the largest packing grid must be in [128, 16384] cells";
    return result;
  }
  if (!std::isfinite(options.GutterTexels) || options.MipLevels < 0 || options.MipLevels > 10)
  {
    result.Error = "the gutter must be finite and the mip levels in [0, 10]";
    return result;
  }
  if (!(options.MaxChartStretch == 0.0 || options.MaxChartStretch >= 1.0))
  {
    result.Error = "the largest chart stretch must be 0 (no limit) or at least 1";
    return result;
  }
  // Where the steps' progress reports go (the fractions: their share of ch2's 12 s).
  ProgressReport progress(options.Progress);
  auto stopped = []() {
    AtlasResult empty;
    empty.Error = "stopped by the caller";
    return empty;
  };
  if (!progress.At(0.0))
  {
    return stopped();
  }
  const auto chartStart = Clock::now();
  CleanMesh clean;
  Repair(mesh, options, clean, result);
  if (clean.Size() == 0)
  {
    // Which repair dropped them, when any did: an index out of range reads as a bug upstream.
    result.Error = "the mesh has no triangle with an area";
    if (result.DroppedBadIndex > 0)
    {
      const std::string count = result.DroppedBadIndex == mesh.NumberOfTriangles
        ? "all " + std::to_string(mesh.NumberOfTriangles) + " of its triangles"
        : std::to_string(result.DroppedBadIndex) + " of its " +
          std::to_string(mesh.NumberOfTriangles) + " triangles";
      result.Error += " (" + count + " name a point index out of range, or one point twice)";
    }
    return result;
  }
  FindNeighbours(mesh, options, clean, result);
  {
    std::vector<unsigned char> used(static_cast<std::size_t>(mesh.NumberOfPoints), 0);
    for (const SeamIndex t : clean.InputTriangle)
    {
      for (int k = 0; k < 3; ++k)
      {
        used[mesh.Triangles[3 * t + k]] = 1; // the input's corner, merged or not
      }
    }
    result.UnreferencedPoints =
      mesh.NumberOfPoints - std::count(used.begin(), used.end(), static_cast<unsigned char>(1));
  }

  double deviation = options.MaxNormalDeviationDegrees;
  auto makeCharts = [&](double maxDeviation) {
    std::vector<std::vector<SeamIndex>> grown = GrowCharts(clean, options, maxDeviation);
    if (options.MergeSmallCharts)
    {
      MergeSmallCharts(clean, options, grown, std::min(1.5 * maxDeviation, 89.0));
    }
    return grown;
  };
  if (!progress.At(0.05))
  {
    return stopped();
  }
  std::vector<std::vector<SeamIndex>> pending = makeCharts(deviation);
  result.ChartSeconds = SecondsSince(chartStart);
  if (!progress.At(0.12))
  {
    return stopped();
  }

  const auto parameterizeStart = Clock::now();
  ChartWorker worker(clean);
  double totalArea = 0.0;
  for (const double a : clean.Area)
  {
    totalArea += a;
  }
  const double gutterTexels = AtlasGutterTexels(options);
  // Each flattening reports over its own span of the whole.
  auto flatten = [&](const std::vector<std::vector<SeamIndex>>& grown, double from, double to) {
    return FlattenCharts(clean, worker, grown, gutterTexels, totalArea, options.Resolution,
      options.RigidIterations, options.MaxChartStretch, options.Parallel,
      progress.Span(from, to));
  };
  // Flattened charts, merged where that saves gutters (keeping the charts before merging, to
  // compare with the merged ones in the packing below).
  struct ChartSet
  {
    Flattened Flat;
    std::vector<atlas::FlatChart> Unmerged;
    SeamIndex Merges = 0, Attached = 0;
  };
  auto chartSet = [&](const std::vector<std::vector<SeamIndex>>& grown, double from, double to) {
    ChartSet set{ flatten(grown, from, from + 0.85 * (to - from)), {}, 0, 0 };
    if (options.MergeFlattenedCharts && !progress.Stopped)
    {
      set.Merges = MergeFlattenedCharts(clean, options, gutterTexels, worker, set.Flat.Charts,
        set.Flat.Members, &set.Unmerged, &set.Attached);
      if (set.Merges == 0)
      {
        set.Unmerged.clear();
      }
    }
    return set;
  };
  ChartSet kept = chartSet(pending, 0.12, 0.65);
  std::vector<std::vector<SeamIndex>>().swap(pending); // the charts hold the triangles now
  if (!progress.At(0.65))
  {
    return stopped();
  }
  // MaxCharts: charts grown with wider normal limits (x1.5 each time, up to 179 degrees) until
  // there are few enough. The widest limit does not always give the fewest (charts far from
  // flat are split again: not disks, flips, stretch), so the fewest are kept. The wider tries'
  // charting counts as flattening time.
  // Their progress: each try takes half the span left before 0.72 (the merges below have the
  // rest up to 0.75).
  auto count = [](const ChartSet& set) { return static_cast<SeamIndex>(set.Flat.Charts.size()); };
  double triedUpTo = 0.65;
  for (double wider = deviation;
       options.MaxCharts > 0 && count(kept) > options.MaxCharts && wider < 179.0;)
  {
    wider = std::min(179.0, wider * 1.5);
    const double tryEnd = 0.5 * (triedUpTo + 0.72);
    ChartSet candidate = chartSet(makeCharts(wider), triedUpTo, tryEnd);
    triedUpTo = tryEnd;
    if (!progress.At(tryEnd))
    {
      return stopped();
    }
    if (count(candidate) < count(kept))
    {
      kept = std::move(candidate);
      deviation = wider;
    }
  }
  // Still too many: merges regardless of the gutters, within MaxChartStretch (their progress
  // fills the rest of the span before 0.75).
  if (options.MaxCharts > 0 && count(kept) > options.MaxCharts)
  {
    kept.Merges += MergeDownToMaxCharts(clean, options, worker, kept.Flat.Charts,
      kept.Flat.Members, progress.Span(triedUpTo, 0.75));
    if (!progress.At(0.75))
    {
      return stopped();
    }
  }
  // The unmerged charts may pack denser, unless they are more than MaxCharts.
  if (options.MaxCharts > 0 && static_cast<SeamIndex>(kept.Unmerged.size()) > options.MaxCharts)
  {
    kept.Unmerged.clear();
  }
  kept.Flat.CountInto(result);
  result.FlatMerges = kept.Merges;
  result.Attached = kept.Attached;
  std::vector<atlas::FlatChart> charts = std::move(kept.Flat.Charts);
  std::vector<atlas::FlatChart> unmerged = std::move(kept.Unmerged);
  // Tighter charts (TryTighterCharts): where a few large charts cost little in gutters, they
  // leave holes the greedy packing cannot fill with small ones. Charts grown with a normal
  // deviation TighterChartsFactor times smaller are flattened as well (their charting time
  // counts here, their packing under packing), and the set that packs at the larger texel
  // density is kept, packed (the same triangles: the higher utilization).
  result.NormalDeviationDegrees = deviation;
  double packedScale = 0.0; // > 0: `charts` are packed already, at this scale
  std::size_t cutCharts = 0; // long charts the packing of `charts` cut (PackCharts)
  double tryPackSeconds = 0.0;
  if (options.TryTighterCharts && unmerged.empty() &&
    charts.size() < TighterChartsMaxCharts &&
    GutterShareOf(charts, ExpectedDensity(options.Resolution, totalArea), gutterTexels + 1.0) <
      TighterChartsMaxGutterShare)
  {
    const double tighter = deviation / TighterChartsFactor;
    const Flattened tight = flatten(makeCharts(tighter), 0.75, 0.78);
    if (!progress.At(0.78))
    {
      return stopped();
    }
    // Both sets are packed in full (the coarse grid's rounding misjudges a few large charts,
    // and a few charts pack quickly), unless the tighter charts are many (CloseEstimateMaxCharts:
    // a disc of slivers side by side, one chart, gave 6,048 tighter ones, whose packing took
    // most of the atlas's time). With MaxCharts, only when the tighter charts are no more (so a
    // MaxCharts the charts already meet changes nothing).
    const bool tightAllowed = tight.Charts.size() <= CloseEstimateMaxCharts &&
      (options.MaxCharts == 0 || static_cast<SeamIndex>(tight.Charts.size()) <= options.MaxCharts);
    const auto tryPackStart = Clock::now();
    const bool tighterWins = tightAllowed &&
      KeepDenserPacking(charts, tight.Charts, options, gutterTexels, packedScale, cutCharts);
    tryPackSeconds = SecondsSince(tryPackStart);
    if (tighterWins)
    {
      tight.CountInto(result);
      result.NormalDeviationDegrees = tighter;
    }
  }
  result.ParameterizeSeconds = SecondsSince(parameterizeStart) - tryPackSeconds;
  if (!progress.At(0.8))
  {
    return stopped();
  }

  const auto packStart = Clock::now();
  result.GutterTexels = gutterTexels;
  if (!unmerged.empty())
  {
    // Fewer, larger charts save gutters but leave fewer small pieces to fill holes, and greedy
    // packing reacts chaotically to the chart set: both sets get a quick estimate on the
    // coarsest working grid (one order, four scales: a fraction of a full packing's cost), and
    // the one reaching the larger texel density there (the same triangles, so the higher
    // utilization) is packed in full. The coarse grid's rounding tends to favour fewer charts,
    // so the merged ones must win by 2%. But the estimate errs by a few percent either way
    // (merged over unmerged scales, estimated and in full: spider 1.055 and 1.036,
    // 3DSMaxExport 1.011 and 1.020), so where it is within 4% and the unmerged charts are few
    // enough to pack quickly (CloseEstimateMaxCharts), both sets are packed in full and the
    // denser kept (3DSMaxExport: 99 charts and 69.4% instead of 181 and 66.4%).
    // Where neither set packs on that grid (so many charts that their gutters alone fill it),
    // the estimates move to finer grids until one set packs.
    double mergedScale = 0.0, unmergedScale = 0.0;
    const int finestEstimate = std::min(options.Resolution, options.MaxPackingGrid);
    for (int grid = std::min(CoarsePackingGrid, finestEstimate);; grid *= 2)
    {
      // Not even the fewer, merged charts' smallest masks fit: no copies, no estimates.
      const bool hopeless = atlas::SmallestCover(charts.size(), options.Resolution,
                              result.GutterTexels, grid) > static_cast<double>(grid) * grid;
      if (hopeless)
      {
        if (2 * grid > finestEstimate)
        {
          break; // neither set packs anywhere: the full packing below reports it
        }
        continue;
      }
      std::vector<atlas::FlatChart> mergedTrial = charts, unmergedTrial = unmerged;
      const std::array<double, 2> scales =
        PackTwo(mergedTrial, unmergedTrial, options, result.GutterTexels, grid);
      mergedScale = scales[0];
      unmergedScale = scales[1];
      if (mergedScale > 0.0 || unmergedScale > 0.0 || 2 * grid > finestEstimate)
      {
        break;
      }
    }
    const bool close = mergedScale > 0.0 && unmergedScale > 0.0 &&
      mergedScale < CloseEstimate * unmergedScale && unmergedScale < CloseEstimate * mergedScale;
    if (close && unmerged.size() <= CloseEstimateMaxCharts)
    {
      if (KeepDenserPacking(charts, unmerged, options, result.GutterTexels, packedScale, cutCharts))
      {
        result.FlatMerges = 0;
        result.Attached = 0;
      }
    }
    else if (!(mergedScale > 1.02 * unmergedScale))
    {
      charts = std::move(unmerged);
      result.FlatMerges = 0;
      result.Attached = 0;
    }
  }
  if (!progress.At(0.82))
  {
    return stopped();
  }
  result.TexelsPerUnit = packedScale > 0.0
    ? packedScale
    : PackWithOptions(charts, options, result.GutterTexels, 0, &result.Error, &cutCharts);
  result.LongChartCuts = static_cast<SeamIndex>(cutCharts);
  result.PackSeconds = tryPackSeconds + SecondsSince(packStart);
  if (!(result.TexelsPerUnit > 0.0))
  {
    return result;
  }

  // Output vertices chart by chart; triangles in input order.
  result.NumberOfCharts = static_cast<std::int32_t>(charts.size());
  result.ChartOfTriangle.assign(static_cast<std::size_t>(mesh.NumberOfTriangles), -1);
  result.Triangles.assign(3 * static_cast<std::size_t>(mesh.NumberOfTriangles), -1);
  std::size_t numVertices = 0;
  for (const auto& chart : charts)
  {
    numVertices += chart.Points.size();
  }
  result.VertexSource.reserve(numVertices);
  result.UV.reserve(2 * numVertices);
  // With merged points, a chart's vertex copies the first input point that uses it (in the
  // chart's triangle order), and every other input point there gets a vertex of its own with
  // the same uv (the last chart and vertex made for each input point).
  const bool merged = !clean.MergedInto.empty();
  std::vector<std::int32_t> copyChart;
  std::vector<SeamIndex> copyVertex;
  std::vector<unsigned char> sourced; // per vertex of the chart: its input point is set
  if (merged)
  {
    copyChart.assign(static_cast<std::size_t>(mesh.NumberOfPoints), -1);
    copyVertex.assign(static_cast<std::size_t>(mesh.NumberOfPoints), -1);
  }
  for (std::size_t c = 0; c < charts.size(); ++c)
  {
    const auto& chart = charts[c];
    const auto base = static_cast<SeamIndex>(result.VertexSource.size());
    result.VertexSource.insert(result.VertexSource.end(), chart.Points.begin(), chart.Points.end());
    result.UV.insert(result.UV.end(), chart.UV.begin(), chart.UV.end());
    sourced.assign(merged ? chart.Points.size() : 0, 0);
    for (std::size_t i = 0; i < chart.Triangles.size(); ++i)
    {
      const SeamIndex t = chart.InputTriangles[i];
      result.ChartOfTriangle[t] = static_cast<std::int32_t>(c);
      for (int k = 0; k < 3; ++k)
      {
        const std::int32_t local = chart.Triangles[i][k];
        SeamIndex vertex = base + local;
        const SeamIndex input = mesh.Triangles[3 * t + k];
        if (merged && !sourced[local])
        {
          sourced[local] = 1;
          result.VertexSource[vertex] = input;
        }
        else if (merged && result.VertexSource[vertex] != input)
        {
          if (copyChart[input] != static_cast<std::int32_t>(c))
          {
            copyChart[input] = static_cast<std::int32_t>(c);
            copyVertex[input] = static_cast<SeamIndex>(result.VertexSource.size());
            result.VertexSource.push_back(input);
            result.UV.push_back(chart.UV[2 * local]);
            result.UV.push_back(chart.UV[2 * local + 1]);
          }
          vertex = copyVertex[input];
        }
        result.Triangles[3 * t + k] = vertex;
      }
    }
  }
  numVertices = result.VertexSource.size();
  if (!progress.At(0.92))
  {
    return stopped();
  }

  const auto evaluateStart = Clock::now();
  std::vector<double> vertexPoints(3 * numVertices);
  for (std::size_t v = 0; v < numVertices; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      vertexPoints[3 * v + k] = mesh.Points[3 * result.VertexSource[v] + k];
    }
  }
  std::vector<SeamIndex> keptTriangles;
  std::vector<std::int32_t> keptCharts;
  keptTriangles.reserve(3 * clean.Triangles.size());
  keptCharts.reserve(clean.Triangles.size());
  for (SeamIndex t = 0; t < mesh.NumberOfTriangles; ++t)
  {
    if (result.ChartOfTriangle[t] >= 0)
    {
      keptTriangles.insert(keptTriangles.end(), result.Triangles.begin() + 3 * t,
        result.Triangles.begin() + 3 * t + 3);
      keptCharts.push_back(result.ChartOfTriangle[t]);
    }
  }
  result.Evaluation = EvaluateAtlas(static_cast<SeamIndex>(numVertices), vertexPoints.data(),
    result.UV.data(), static_cast<SeamIndex>(keptCharts.size()), keptTriangles.data(),
    keptCharts.data());
  result.EvaluateSeconds = SecondsSince(evaluateStart);
  progress.At(1.0); // done: a request to stop now changes nothing
  result.Success = true;
  return result;
}

} // namespace

} // namespace txk
