// The least-squares conformal map's Hermitian system (AtlasInternal.h), shared by the flattening
// of charts and the attaching of small charts to their neighbours.
#include "AtlasInternal.h"

#include <Eigen/Cholesky>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace txk
{
namespace atlas
{

void ConformalSystem::Reset(std::int32_t numFree)
{
  this->NumFree = numFree;
  this->Entries.clear();
  this->RightHandSide.assign(static_cast<std::size_t>(numFree), 0.0);
}

void ConformalSystem::Add(
  const Element& element, const std::int32_t unknown[3], const std::complex<double> held[3])
{
  const double weight = std::sqrt(element.Area);
  std::complex<double> w[3];
  for (int j = 0; j < 3; ++j)
  {
    w[j] = weight * std::complex<double>(element.Gx[j], element.Gy[j]);
  }
  for (int j = 0; j < 3; ++j)
  {
    const std::int32_t row = unknown[j];
    if (row < 0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::complex<double> m = std::conj(w[j]) * w[k];
      if (unknown[k] >= 0)
      {
        this->Entries.push_back({ row, unknown[k], m });
      }
      else
      {
        this->RightHandSide[row] -= m * held[k];
      }
    }
  }
}

bool ConformalSystem::Solve(std::vector<std::complex<double>>& solution)
{
  const Eigen::Index n = this->NumFree;
  solution.assign(static_cast<std::size_t>(n), 0.0);
  if (n == 0)
  {
    return true;
  }
  const Eigen::Map<const Eigen::VectorXcd> rhs(this->RightHandSide.data(), n);
  Eigen::Map<Eigen::VectorXcd> result(solution.data(), n);
  // A handful of unknowns (most small charts): a dense factorization is cheaper there than the
  // sparse one's ordering and analysis.
  if (n <= 16)
  {
    Eigen::MatrixXcd matrix = Eigen::MatrixXcd::Zero(n, n);
    for (const Entry& entry : this->Entries)
    {
      matrix(entry.Row, entry.Column) += entry.Value;
    }
    const Eigen::LLT<Eigen::MatrixXcd> solver(matrix);
    if (solver.info() != Eigen::Success)
    {
      return false;
    }
    result = solver.solve(rhs);
  }
  else
  {
    Eigen::SparseMatrix<std::complex<double>> matrix(n, n);
    matrix.setFromTriplets(this->Entries.begin(), this->Entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<std::complex<double>>> solver(matrix);
    if (solver.info() != Eigen::Success)
    {
      return false;
    }
    result = solver.solve(rhs);
    if (solver.info() != Eigen::Success)
    {
      return false;
    }
  }
  return std::all_of(solution.begin(), solution.end(),
    [](const std::complex<double>& f) { return std::isfinite(f.real()) && std::isfinite(f.imag()); });
}

} // namespace atlas
} // namespace txk
