#include "vtkTxkSolidTexture.h"

#include "vtkTxkArrayChecks.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkTxkSolidTexture::vtkTxkSolidTexture()
{
  vtkMatrix4x4::Identity(this->Transform);
}

vtkTxkSolidTexture::~vtkTxkSolidTexture() = default;

void vtkTxkSolidTexture::Modified()
{
  this->Superclass::Modified();
  this->ParametersChanged();
}

void vtkTxkSolidTexture::SetTextureTransform(const double elements[16])
{
  if (std::equal(elements, elements + 16, this->Transform))
  {
    return;
  }
  std::copy(elements, elements + 16, this->Transform);
  double identity[16];
  vtkMatrix4x4::Identity(identity);
  this->TransformIsIdentity = std::equal(identity, identity + 16, this->Transform);
  // The largest singular value of the linear part: sqrt of the largest eigenvalue of AᵀA.
  double ata[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      ata[r][c] = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        ata[r][c] += this->Transform[4 * k + r] * this->Transform[4 * k + c];
      }
    }
  }
  double eigenvalues[3], eigenvectors[3][3];
  vtkMath::Diagonalize3x3(ata, eigenvalues, eigenvectors);
  const double largest = std::max({ eigenvalues[0], eigenvalues[1], eigenvalues[2], 0.0 });
  this->FootprintScale = std::isfinite(largest) ? std::sqrt(largest) : 1.0;
  this->Modified();
}

void vtkTxkSolidTexture::SetTextureTransform(vtkMatrix4x4* matrix)
{
  double elements[16];
  if (matrix)
  {
    vtkMatrix4x4::DeepCopy(elements, matrix);
  }
  else
  {
    vtkMatrix4x4::Identity(elements);
  }
  this->SetTextureTransform(elements);
}

void vtkTxkSolidTexture::GetTextureTransform(double elements[16]) const
{
  std::copy(this->Transform, this->Transform + 16, elements);
}

void vtkTxkSolidTexture::SetTextureTransformToScale(
  double scale, double originX, double originY, double originZ)
{
  const double elements[16] = { scale, 0, 0, -scale * originX, 0, scale, 0, -scale * originY, 0, 0,
    scale, -scale * originZ, 0, 0, 0, 1 };
  this->SetTextureTransform(elements);
}

std::string vtkTxkSolidTexture::GetParameterError() const
{
  for (double value : this->Transform)
  {
    if (!std::isfinite(value))
    {
      return "The TextureTransform has a NaN or infinite element.";
    }
  }
  if (this->Transform[12] != 0.0 || this->Transform[13] != 0.0 || this->Transform[14] != 0.0 ||
    this->Transform[15] != 1.0)
  {
    return "The TextureTransform is not affine: its last row must be 0 0 0 1.";
  }
  const double a[3][3] = { { this->Transform[0], this->Transform[1], this->Transform[2] },
    { this->Transform[4], this->Transform[5], this->Transform[6] },
    { this->Transform[8], this->Transform[9], this->Transform[10] } };
  const double det = vtkMath::Determinant3x3(a);
  if (!(std::abs(det) > 1e-300) || !(this->FootprintScale > 0.0))
  {
    return "The TextureTransform is singular (its 3x3 part has determinant 0).";
  }
  return std::string();
}

bool vtkTxkSolidTexture::ToTextureSpace(const double point[3], double footprint,
  double texturePoint[3], double* textureFootprint) const
{
  if (!std::isfinite(point[0]) || !std::isfinite(point[1]) || !std::isfinite(point[2]))
  {
    return false;
  }
  if (this->TransformIsIdentity)
  {
    std::copy(point, point + 3, texturePoint);
  }
  else
  {
    const double* m = this->Transform;
    for (int r = 0; r < 3; ++r)
    {
      texturePoint[r] =
        m[4 * r] * point[0] + m[4 * r + 1] * point[1] + m[4 * r + 2] * point[2] + m[4 * r + 3];
    }
    if (!std::isfinite(texturePoint[0]) || !std::isfinite(texturePoint[1]) ||
      !std::isfinite(texturePoint[2]))
    {
      return false;
    }
  }
  const double scaled = footprint * this->FootprintScale;
  *textureFootprint = std::isfinite(scaled) && scaled > 0.0 ? scaled : 0.0;
  return true;
}

void vtkTxkSolidTexture::EvaluateRGBA(const double point[3], double footprint, float rgba[4]) const
{
  double p[3], f;
  if (!this->ToTextureSpace(point, footprint, p, &f))
  {
    std::fill(rgba, rgba + 4, 0.0f);
    return;
  }
  this->EvaluateTextureRGBA(p, f, rgba);
}

double vtkTxkSolidTexture::EvaluateScalar(const double point[3], double footprint) const
{
  double p[3], f;
  if (!this->ToTextureSpace(point, footprint, p, &f))
  {
    return 0.0;
  }
  return this->EvaluateTextureScalar(p, f);
}

bool vtkTxkSolidTexture::EvaluateRGBA(
  vtkDataArray* points, vtkDataArray* footprints, vtkFloatArray* rgba)
{
  return this->EvaluateArray(points, footprints, rgba, true);
}

bool vtkTxkSolidTexture::EvaluateScalar(
  vtkDataArray* points, vtkDataArray* footprints, vtkFloatArray* scalars)
{
  return this->EvaluateArray(points, footprints, scalars, false);
}

bool vtkTxkSolidTexture::EvaluateArray(
  vtkDataArray* points, vtkDataArray* footprints, vtkFloatArray* out, bool rgba)
{
  if (!out)
  {
    vtkErrorMacro("No output array given.");
    return false;
  }
  out->SetNumberOfComponents(rgba ? 4 : 1);
  out->SetNumberOfTuples(0);
  std::ostringstream error;
  const std::string parameterError = this->GetParameterError();
  vtkIdType bad = -1;
  if (!parameterError.empty())
  {
    error << parameterError;
  }
  else if (!points || points->GetNumberOfComponents() != 3)
  {
    error << "The points must be an array of 3 components"
          << (points ? " (it has " + std::to_string(points->GetNumberOfComponents()) + ")" : "")
          << '.';
  }
  else if ((bad = vtkTxk::FindFirstNonFiniteTuple(points)) >= 0)
  {
    error << "Point " << bad << " is NaN or infinite.";
  }
  else if (footprints &&
    (footprints->GetNumberOfComponents() != 1 ||
      (footprints->GetNumberOfTuples() != 1 &&
        footprints->GetNumberOfTuples() != points->GetNumberOfTuples())))
  {
    error << "The footprints must have 1 component and 1 or " << points->GetNumberOfTuples()
          << " tuples (they have " << footprints->GetNumberOfComponents() << " and "
          << footprints->GetNumberOfTuples() << ").";
  }
  else if (footprints)
  {
    const vtkIdType n = footprints->GetNumberOfTuples();
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double f = footprints->GetComponent(i, 0);
      if (!std::isfinite(f) || f < 0.0)
      {
        error << "Footprint " << i << " is " << f << "; footprints must be finite and >= 0.";
        break;
      }
    }
  }
  if (!error.str().empty())
  {
    vtkErrorMacro(<< error.str());
    return false;
  }
  const vtkIdType n = points->GetNumberOfTuples();
  out->SetNumberOfTuples(n);
  const bool perPoint = footprints && footprints->GetNumberOfTuples() == n && n != 1;
  const double common = footprints && !perPoint ? footprints->GetComponent(0, 0) : 0.0;
  float* result = out->GetPointer(0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double p[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      points->GetTuple(i, p);
      const double f = perPoint ? footprints->GetComponent(i, 0) : common;
      if (rgba)
      {
        this->EvaluateRGBA(p, f, result + 4 * i);
      }
      else
      {
        result[i] = static_cast<float>(this->EvaluateScalar(p, f));
      }
    }
  });
  return true;
}

void vtkTxkSolidTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TextureTransform:";
  for (double value : this->Transform)
  {
    os << ' ' << value;
  }
  os << '\n' << indent << "FootprintScale: " << this->FootprintScale << '\n';
}
