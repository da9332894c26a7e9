// Test helpers for the periodic (cylinder, sphere) mappings: an independent reference frame,
// rigid motions of meshes, and checks of seam-split output. Header-only; used by GoogleTests.
#ifndef TxkPeriodicChecks_h
#define TxkPeriodicChecks_h

#include "TxkMessageCatcher.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace txktest
{

constexpr double Pi = 3.1415926535897932384626433832795;

// Distance between u values on a circle of circumference period.
inline double PeriodicDistance(double a, double b, double period)
{
  const double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

// (x along E1, y along E2, z along W) relative to Origin, computed without the library under test.
struct ReferenceFrame
{
  double Origin[3], W[3], E1[3], E2[3];

  ReferenceFrame(const double origin[3], const double axis[3], const double reference[3])
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Origin[k] = origin[k];
      this->W[k] = axis[k];
    }
    vtkMath::Normalize(this->W);
    const double along = vtkMath::Dot(reference, this->W);
    for (int k = 0; k < 3; ++k)
    {
      this->E1[k] = reference[k] - along * this->W[k];
    }
    vtkMath::Normalize(this->E1);
    vtkMath::Cross(this->W, this->E1, this->E2);
  }

  void Local(const double p[3], double local[3]) const
  {
    const double d[3] = { p[0] - this->Origin[0], p[1] - this->Origin[1], p[2] - this->Origin[2] };
    local[0] = vtkMath::Dot(d, this->E1);
    local[1] = vtkMath::Dot(d, this->E2);
    local[2] = vtkMath::Dot(d, this->W);
  }

  // theta in [0, 2 pi) of p about W from E1.
  double Theta(const double p[3]) const
  {
    double l[3];
    this->Local(p, l);
    const double theta = std::atan2(l[1], l[0]);
    return theta < 0.0 ? theta + 2.0 * Pi : theta;
  }
};

// u = A (theta - theta0) / 2pi with the angle difference wrapped into [0, 2pi).
inline double WrappedU(double theta, double a, double theta0Radians)
{
  double t = std::fmod(theta - theta0Radians, 2.0 * Pi);
  if (t < 0.0)
  {
    t += 2.0 * Pi;
  }
  return a * t / (2.0 * Pi);
}

// Deep copy of mesh, rotated by angle (radians) about the unit axis through the world origin, then
// translated; points in double precision.
inline vtkSmartPointer<vtkPolyData> Moved(
  vtkPolyData* mesh, const double axis[3], double angle, const double translation[3])
{
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(mesh);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh->GetNumberOfPoints());
  double k[3] = { axis[0], axis[1], axis[2] };
  vtkMath::Normalize(k);
  const double c = std::cos(angle), s = std::sin(angle);
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    double p[3], kxp[3], r[3];
    mesh->GetPoint(id, p);
    vtkMath::Cross(k, p, kxp);
    const double kp = vtkMath::Dot(k, p);
    for (int j = 0; j < 3; ++j) // Rodrigues' rotation formula
    {
      r[j] = p[j] * c + kxp[j] * s + k[j] * kp * (1.0 - c) + translation[j];
    }
    points->SetPoint(id, r);
  }
  moved->SetPoints(points);
  return moved;
}

// The same rotation applied to a direction.
inline void Rotated(const double axis[3], double angle, const double v[3], double out[3])
{
  double k[3] = { axis[0], axis[1], axis[2] };
  vtkMath::Normalize(k);
  double kxv[3];
  vtkMath::Cross(k, v, kxv);
  const double c = std::cos(angle), s = std::sin(angle), kv = vtkMath::Dot(k, v);
  for (int j = 0; j < 3; ++j)
  {
    out[j] = v[j] * c + kxv[j] * s + k[j] * kv * (1.0 - c);
  }
}

// Tags every point with its own index, so copies made by a seam split can be traced to their source.
inline void AddSourceIds(vtkDataSet* mesh)
{
  vtkNew<vtkIntArray> ids;
  ids->SetName("SourceId");
  ids->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType id = 0; id < mesh->GetNumberOfPoints(); ++id)
  {
    ids->SetValue(id, static_cast<int>(id));
  }
  mesh->GetPointData()->AddArray(ids);
}

// The input point a (possibly copied) output point came from.
inline vtkIdType SourceOf(vtkDataSet* output, vtkIdType id)
{
  vtkDataArray* ids = output->GetPointData()->GetArray("SourceId");
  return ids ? static_cast<vtkIdType>(ids->GetComponent(id, 0)) : id;
}

// Every output point sits exactly where its source input point is.
inline void ExpectPositionsUnchanged(vtkDataSet* input, vtkDataSet* output)
{
  ASSERT_NE(output->GetPointData()->GetArray("SourceId"), nullptr);
  for (vtkIdType id = 0; id < output->GetNumberOfPoints(); ++id)
  {
    const vtkIdType source = SourceOf(output, id);
    ASSERT_GE(source, 0);
    ASSERT_LT(source, input->GetNumberOfPoints());
    double p[3], q[3];
    output->GetPoint(id, p);
    input->GetPoint(source, q);
    EXPECT_EQ(p[0], q[0]);
    EXPECT_EQ(p[1], q[1]);
    EXPECT_EQ(p[2], q[2]);
  }
}

// Largest u-range of any cell (over all its points).
inline double MaxCellURange(vtkDataSet* output)
{
  vtkDataArray* tc = output->GetPointData()->GetTCoords();
  vtkNew<vtkIdList> ids;
  double worst = 0.0;
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    output->GetCellPoints(c, ids);
    double lo = 1e300, hi = -1e300;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const double u = tc->GetComponent(ids->GetId(k), 0);
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    if (ids->GetNumberOfIds() > 0)
    {
      worst = std::max(worst, hi - lo);
    }
  }
  return worst;
}

// Every texture coordinate (and every component of every other float array) is finite.
inline void ExpectAllFinite(vtkDataArray* array)
{
  ASSERT_NE(array, nullptr);
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      ASSERT_TRUE(std::isfinite(array->GetComponent(t, c))) << "tuple " << t << " component " << c;
    }
  }
}

// Bad input: exactly one error naming the problem, and an empty output.
inline void ExpectOneErrorAndEmptyOutput(vtkAlgorithm* filter, const char* wordInMessage)
{
  TxkMessageCatcher catcher;
  filter->Update();
  ASSERT_EQ(catcher.Errors().size(), 1u) << catcher.AllErrors();
  EXPECT_NE(catcher.Errors()[0].find(wordInMessage), std::string::npos) << catcher.Errors()[0];
  vtkDataSet* out = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
  EXPECT_EQ(out->GetNumberOfCells(), 0);
  EXPECT_EQ(out->GetPointData()->GetTCoords(), nullptr);
}

} // namespace txktest

#endif
