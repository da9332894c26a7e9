#include "txk/FrameFit.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace txk
{

namespace
{
bool IsFinite(const glm::dmat3& m)
{
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      if (!std::isfinite(m[c][r]))
      {
        return false;
      }
    }
  }
  return true;
}

// Flips v so that its largest-magnitude component is positive: the same data always give the
// same axes, whatever sign the eigen-solver happened to produce.
glm::dvec3 CanonicalSign(const glm::dvec3& v)
{
  int largest = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(v[k]) > std::abs(v[largest]))
    {
      largest = k;
    }
  }
  return v[largest] < 0.0 ? -v : v;
}

// The world axis most nearly perpendicular to unit vector v, made perpendicular and unit.
glm::dvec3 PerpendicularWorldAxis(const glm::dvec3& v)
{
  int best = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(v[k]) < std::abs(v[best]))
    {
      best = k;
    }
  }
  glm::dvec3 w{ 0.0 };
  w[best] = 1.0;
  return glm::normalize(w - glm::dot(w, v) * v);
}

// Second moment of a uniform triangle (0, e1, e2) about its centroid, per unit area:
// (1/12)·Σ dᵢdᵢᵀ over the vertices' offsets dᵢ from the centroid.
glm::dmat3 TriangleScatterPerArea(const glm::dvec3& e1, const glm::dvec3& e2, glm::dvec3* centroid)
{
  const glm::dvec3 c = (e1 + e2) / 3.0;
  const glm::dvec3 d0 = -c, d1 = e1 - c, d2 = e2 - c;
  *centroid = c;
  return (glm::outerProduct(d0, d0) + glm::outerProduct(d1, d1) + glm::outerProduct(d2, d2)) / 12.0;
}
} // namespace

SymmetricEigen DecomposeSymmetric(const glm::dmat3& matrix)
{
  SymmetricEigen result;
  if (!IsFinite(matrix))
  {
    return result;
  }
  // Work on a copy scaled to unit size so that squares neither overflow nor underflow.
  double a[3][3];
  double scale = 0.0;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c <= r; ++c)
    {
      a[r][c] = a[c][r] = matrix[c][r]; // glm is column-major: matrix[column][row]
      scale = std::max(scale, std::abs(a[r][c]));
    }
  }
  if (scale == 0.0)
  {
    return result;
  }
  for (auto& row : a)
  {
    for (double& x : row)
    {
      x /= scale;
    }
  }
  double v[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int sweep = 0; sweep < 64; ++sweep)
  {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off == 0.0 || off <= 1e-36 * diag)
    {
      break;
    }
    for (int p = 0; p < 2; ++p)
    {
      for (int q = p + 1; q < 3; ++q)
      {
        if (a[p][q] == 0.0)
        {
          continue;
        }
        // The rotation angle that zeroes a[p][q]; t = tan(angle), the smaller root for stability.
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = std::abs(theta) > 1e150
          ? 0.5 / theta
          : std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (int k = 0; k < 3; ++k) // A·J
        {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) // Jᵀ·(A·J)
        {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        a[p][q] = a[q][p] = 0.0;
        for (int k = 0; k < 3; ++k) // V·J
        {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int order[3] = { 0, 1, 2 };
  std::sort(order, order + 3, [&a](int x, int y) { return a[x][x] > a[y][y]; });
  glm::dvec3 columns[3];
  for (int k = 0; k < 3; ++k)
  {
    result.Values[k] = a[order[k]][order[k]] * scale;
    columns[k] = glm::normalize(glm::dvec3{ v[0][order[k]], v[1][order[k]], v[2][order[k]] });
  }
  // Make the basis exactly right-handed (Jacobi keeps it orthogonal; a swap may flip it).
  columns[2] = glm::normalize(glm::cross(columns[0], columns[1]));
  for (int k = 0; k < 3; ++k)
  {
    result.Vectors[k] = columns[k];
  }
  return result;
}

void MomentAccumulator::Include(const glm::dvec3& p)
{
  if (!this->HasBounds())
  {
    this->Reference = p;
  }
  this->Min = glm::min(this->Min, p);
  this->Max = glm::max(this->Max, p);
}

void MomentAccumulator::Merge(double w, const glm::dvec3& localMean, const glm::dmat3& s)
{
  if (!(w > 0.0))
  {
    return;
  }
  if (this->TotalWeight == 0.0)
  {
    this->TotalWeight = w;
    this->Mean = localMean;
    this->Scatter = s;
    return;
  }
  const double total = this->TotalWeight + w;
  const glm::dvec3 d = localMean - this->Mean;
  this->Mean += d * (w / total);
  this->Scatter += s + glm::outerProduct(d, d) * (this->TotalWeight * w / total);
  this->TotalWeight = total;
}

void MomentAccumulator::AddPoint(const glm::dvec3& p, double weight)
{
  this->Include(p);
  ++this->Samples;
  this->Merge(weight, p - this->Reference, glm::dmat3(0.0));
}

void MomentAccumulator::AddTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  this->Include(a);
  this->Include(b);
  this->Include(c);
  ++this->Samples;
  // Everything relative to vertex a, so far-away triangles lose no digits.
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const double area = 0.5 * glm::length(glm::cross(e1, e2));
  if (!(area > 0.0))
  {
    return;
  }
  glm::dvec3 centroid;
  const glm::dmat3 perArea = TriangleScatterPerArea(e1, e2, &centroid);
  this->Merge(area, (a - this->Reference) + centroid, perArea * area);
}

void MomentAccumulator::AddPolygon(const glm::dvec3* vertices, std::size_t count)
{
  if (count == 3)
  {
    this->AddTriangle(vertices[0], vertices[1], vertices[2]);
    return;
  }
  for (std::size_t k = 0; k < count; ++k)
  {
    this->Include(vertices[k]);
  }
  ++this->Samples;
  if (count < 3)
  {
    return;
  }
  const glm::dvec3& origin = vertices[0];
  glm::dvec3 normal{ 0.0 }; // twice the vector area of the fan
  for (std::size_t k = 1; k + 1 < count; ++k)
  {
    normal += glm::cross(vertices[k] - origin, vertices[k + 1] - origin);
  }
  const double length = glm::length(normal);
  if (!(length > 0.0))
  {
    return;
  }
  const glm::dvec3 unitNormal = normal / length;
  // Raw moments about the first vertex; fan triangles that fold back count negatively.
  double weight = 0.0;
  glm::dvec3 first{ 0.0 };
  glm::dmat3 second{ 0.0 };
  for (std::size_t k = 1; k + 1 < count; ++k)
  {
    const glm::dvec3 e1 = vertices[k] - origin, e2 = vertices[k + 1] - origin;
    const double area = 0.5 * glm::dot(glm::cross(e1, e2), unitNormal);
    glm::dvec3 centroid;
    const glm::dmat3 perArea = TriangleScatterPerArea(e1, e2, &centroid);
    weight += area;
    first += area * centroid;
    second += area * (perArea + glm::outerProduct(centroid, centroid));
  }
  if (!(weight > 0.0))
  {
    return;
  }
  const glm::dvec3 mean = first / weight;
  this->Merge(
    weight, (origin - this->Reference) + mean, second - weight * glm::outerProduct(mean, mean));
}

MomentAccumulator& MomentAccumulator::operator+=(const MomentAccumulator& other)
{
  if (!other.HasBounds())
  {
    return *this; // nothing was added to it
  }
  if (!this->HasBounds())
  {
    *this = other;
    return *this;
  }
  // Nearby references subtract exactly, so the other's mean moves to this frame without loss.
  const glm::dvec3 otherMean = other.Mean + (other.Reference - this->Reference);
  this->Min = glm::min(this->Min, other.Min);
  this->Max = glm::max(this->Max, other.Max);
  this->Samples += other.Samples;
  this->Merge(other.TotalWeight, otherMean, other.Scatter);
  return *this;
}

void MomentAccumulator::SaveState(double state[StateSize]) const
{
  state[0] = this->TotalWeight;
  state[1] = static_cast<double>(this->Samples);
  for (int k = 0; k < 3; ++k)
  {
    state[2 + k] = this->Reference[k];
    state[5 + k] = this->Mean[k];
    state[17 + k] = this->Min[k];
    state[20 + k] = this->Max[k];
    for (int r = 0; r < 3; ++r)
    {
      state[8 + 3 * k + r] = this->Scatter[k][r];
    }
  }
}

MomentAccumulator MomentAccumulator::FromState(const double state[StateSize])
{
  MomentAccumulator acc;
  acc.TotalWeight = state[0];
  acc.Samples = static_cast<std::size_t>(state[1]);
  for (int k = 0; k < 3; ++k)
  {
    acc.Reference[k] = state[2 + k];
    acc.Mean[k] = state[5 + k];
    acc.Min[k] = state[17 + k];
    acc.Max[k] = state[20 + k];
    for (int r = 0; r < 3; ++r)
    {
      acc.Scatter[k][r] = state[8 + 3 * k + r];
    }
  }
  return acc;
}

glm::dvec3 MomentAccumulator::BoundsCenter() const
{
  return this->HasBounds() ? 0.5 * (this->Min + this->Max) : glm::dvec3(0.0);
}

glm::dvec3 MomentAccumulator::Centroid() const
{
  return this->TotalWeight > 0.0 ? this->Reference + this->Mean : this->BoundsCenter();
}

glm::dmat3 MomentAccumulator::Covariance() const
{
  return this->TotalWeight > 0.0 ? this->Scatter / this->TotalWeight : glm::dmat3(0.0);
}

PrincipalFrame MomentAccumulator::Principal() const
{
  PrincipalFrame frame;
  frame.Center = this->Centroid();
  const glm::dmat3 covariance = this->Covariance();
  if (!(this->TotalWeight > 0.0) || !IsFinite(covariance) || !std::isfinite(frame.Center.x) ||
    !std::isfinite(frame.Center.y) || !std::isfinite(frame.Center.z))
  {
    return frame; // world axes, rank 0
  }
  const SymmetricEigen eigen = DecomposeSymmetric(covariance);
  const double largest = eigen.Values[0];
  // Coincident points give an exactly zero covariance; rounding noise stays far below the
  // squared size of the bounds.
  const glm::dvec3 size = this->HasBounds() ? this->Max - this->Min : glm::dvec3(0.0);
  const double extent = std::max({ size.x, size.y, size.z });
  if (!(largest > 0.0) || !(largest > 1e-24 * extent * extent))
  {
    return frame;
  }
  frame.Rank = 1;
  for (int k = 1; k < 3; ++k)
  {
    if (eigen.Values[k] > RankTolerance * largest)
    {
      ++frame.Rank;
    }
  }
  frame.Axes[0] = CanonicalSign(eigen.Vectors[0]);
  if (frame.Rank == 1)
  {
    frame.Axes[1] = PerpendicularWorldAxis(frame.Axes[0]);
  }
  else
  {
    const glm::dvec3 second = CanonicalSign(eigen.Vectors[1]);
    frame.Axes[1] = glm::normalize(second - glm::dot(second, frame.Axes[0]) * frame.Axes[0]);
  }
  frame.Axes[2] = glm::normalize(glm::cross(frame.Axes[0], frame.Axes[1]));
  for (int k = 0; k < 3; ++k)
  {
    frame.Variances[k] = k < frame.Rank ? std::max(0.0, eigen.Values[k]) : 0.0;
  }
  frame.Valid = frame.Rank >= 2;
  return frame;
}

PlaneFit MomentAccumulator::Plane() const
{
  const PrincipalFrame frame = this->Principal();
  PlaneFit plane;
  plane.Point = frame.Center;
  plane.Normal = frame.Axes[2];
  plane.Valid = frame.Valid;
  return plane;
}

AxisRangeAccumulator::AxisRangeAccumulator(const glm::dvec3& origin, const glm::dvec3& axis0,
  const glm::dvec3& axis1, const glm::dvec3& axis2)
  : Origin(origin)
  , Axes{ axis0, axis1, axis2 }
{
}

void AxisRangeAccumulator::Add(const glm::dvec3& p)
{
  const glm::dvec3 d = p - this->Origin;
  const glm::dvec3 along{ glm::dot(d, this->Axes[0]), glm::dot(d, this->Axes[1]),
    glm::dot(d, this->Axes[2]) };
  this->Low = glm::min(this->Low, along);
  this->High = glm::max(this->High, along);
}

AxisRangeAccumulator& AxisRangeAccumulator::operator+=(const AxisRangeAccumulator& other)
{
  this->Low = glm::min(this->Low, other.Low);
  this->High = glm::max(this->High, other.High);
  return *this;
}

} // namespace txk
