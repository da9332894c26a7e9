// Automatic frames: weighted moments of points or surfaces, and the principal axes they give.
//
// A MomentAccumulator holds the total weight, the weighted mean relative to a reference point (the
// first vertex it saw) and the second moments about that mean (not about the world origin), so a
// mesh 1e8 away from the origin keeps its precision.
// Two accumulators merge exactly with operator+= (the pairwise update of Chan, Golub and LeVeque),
// so threads or MPI ranks can each accumulate a part and reduce the results in any order.
#ifndef txk_FrameFit_h
#define txk_FrameFit_h

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <limits>

namespace txk
{

// Eigen-decomposition of a symmetric 3x3 matrix: Values[k] belongs to the unit column Vectors[k].
// Values are sorted largest first; the columns form a right-handed orthonormal basis.
struct SymmetricEigen
{
  glm::dvec3 Values{ 0.0 };
  glm::dmat3 Vectors{ 1.0 };
};

// Cyclic Jacobi rotations until the off-diagonal part vanishes (to double precision).
// Only the lower triangle of the matrix need be valid; a non-finite matrix gives zero values and
// the identity basis.
SymmetricEigen DecomposeSymmetric(const glm::dmat3& matrix);

// The principal frame of a set of samples.
struct PrincipalFrame
{
  glm::dvec3 Center{ 0.0 };      // weighted centroid
  glm::dvec3 Axes[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }; // unit, right-handed
  glm::dvec3 Variances{ 0.0 };   // weighted variance along each axis, largest first
  // How many axes the data determine: 0 (one position, or nothing), 1 (colinear), 2 (coplanar),
  // 3. Axes the data leave free are completed from the world axes, so the frame is always usable.
  int Rank = 0;
  // True when the data span a plane or more (Rank >= 2): only then Axes[2] is a fitted normal.
  bool Valid = false;
};

// The least-squares plane through a set of samples: it passes through Point and minimises the
// weighted sum of squared distances along Normal (the smallest-variance principal axis).
struct PlaneFit
{
  glm::dvec3 Point{ 0.0 };
  glm::dvec3 Normal{ 0.0, 0.0, 1.0 };
  bool Valid = false; // false when the samples are colinear, coincide or are missing
};

class MomentAccumulator
{
public:
  // Variances below this fraction of the largest one count as zero when the rank is found.
  static constexpr double RankTolerance = 1e-10;

  // One point of weight 1 (or the given weight; weights must be >= 0).
  void AddPoint(const glm::dvec3& p, double weight = 1.0);

  // A uniform triangle: weight = its area, exact first and second moments of its surface.
  // A zero-area triangle adds nothing but its vertices to the bounds.
  void AddTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

  // A planar polygon (vertices in order, convex or not): split into a fan whose triangles are
  // weighted by their area signed against the polygon's normal, which sums to the exact moments
  // of a simple planar polygon. Non-planar polygons get the moments of that fan.
  void AddPolygon(const glm::dvec3* vertices, std::size_t count);

  // Merges the samples of another accumulator: the result equals accumulating both sets at once.
  MomentAccumulator& operator+=(const MomentAccumulator& other);

  double Weight() const { return this->TotalWeight; }
  std::size_t SampleCount() const { return this->Samples; } // points, triangles and polygons added
  bool Empty() const { return this->Samples == 0; }

  // The weighted mean; without weight (nothing added, or only zero-area triangles) the bounds'
  // centre, or the world origin when there are no bounds either.
  glm::dvec3 Centroid() const;
  // The weighted covariance (second central moment divided by the weight); zero without weight.
  glm::dmat3 Covariance() const;
  // The unnormalised second moments about the centroid: sum of w·(x - c)(x - c)ᵀ (or ∫ over area).
  const glm::dmat3& CentralSecondMoment() const { return this->Scatter; }

  // Bounding box of every vertex added (also of zero-weight ones). Empty: min > max.
  const glm::dvec3& BoundsMin() const { return this->Min; }
  const glm::dvec3& BoundsMax() const { return this->Max; }
  bool HasBounds() const { return this->Min.x <= this->Max.x; }
  glm::dvec3 BoundsCenter() const;

  PrincipalFrame Principal() const;
  PlaneFit Plane() const;

  // The whole state as StateSize doubles and back, so that MPI ranks can exchange accumulators
  // and merge them with += in the same order everywhere (every rank then gets the same bits).
  static constexpr std::size_t StateSize = 23;
  void SaveState(double state[StateSize]) const;
  static MomentAccumulator FromState(const double state[StateSize]);

private:
  // Merges a block of weight w, mean localMean (relative to Reference) and central second moment s.
  void Merge(double w, const glm::dvec3& localMean, const glm::dmat3& s);
  void Include(const glm::dvec3& p);

  double TotalWeight = 0.0;
  std::size_t Samples = 0;
  glm::dvec3 Reference{ 0.0 }; // the first vertex included
  glm::dvec3 Mean{ 0.0 };      // relative to Reference
  glm::dmat3 Scatter{ 0.0 };
  glm::dvec3 Min{ std::numeric_limits<double>::infinity() };
  glm::dvec3 Max{ -std::numeric_limits<double>::infinity() };
};

// The range of positions along three axes, relative to an origin: reducible with += like the
// moments, for the second pass that measures a mesh in its principal frame.
class AxisRangeAccumulator
{
public:
  AxisRangeAccumulator() = default;
  AxisRangeAccumulator(const glm::dvec3& origin, const glm::dvec3& axis0, const glm::dvec3& axis1,
    const glm::dvec3& axis2);

  void Add(const glm::dvec3& p);
  AxisRangeAccumulator& operator+=(const AxisRangeAccumulator& other);

  bool Empty() const { return this->Low.x > this->High.x; }
  // Smallest and largest dot(p - origin, axis k) seen.
  const glm::dvec3& Lowest() const { return this->Low; }
  const glm::dvec3& Highest() const { return this->High; }

private:
  glm::dvec3 Origin{ 0.0 };
  glm::dvec3 Axes[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  glm::dvec3 Low{ std::numeric_limits<double>::infinity() };
  glm::dvec3 High{ -std::numeric_limits<double>::infinity() };
};

} // namespace txk

#endif
