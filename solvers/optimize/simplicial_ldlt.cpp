#include "solvers/optimize/simplicial_ldlt.hpp"

#include <Eigen/OrderingMethods>
#include <algorithm>

namespace fa {

namespace {

// The full symmetric pattern of a matrix stored as its upper triangle, every column sorted: the
// pattern Eigen's AMDOrdering forms as A + Aᵀ of the full matrix. Column c holds the rows i ≤ c of
// the upper triangle's column c, then the rows j > c whose column j holds c, in increasing j.
Eigen::SparseMatrix<char> full_pattern(const Eigen::SparseMatrix<double>& upper) {
  const int n = static_cast<int>(upper.cols());
  const int* outer = upper.outerIndexPtr();
  const int* inner = upper.innerIndexPtr();
  Eigen::SparseMatrix<char> full(n, n);
  full.resizeNonZeros(2 * upper.nonZeros() - n);
  int* full_outer = full.outerIndexPtr();
  int* full_inner = full.innerIndexPtr();
  std::vector<int> next(n + 1, 0);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      ++next[j + 1];
      if (inner[p] != j) ++next[inner[p] + 1];
    }
  for (int j = 0; j < n; ++j) next[j + 1] += next[j];
  std::copy(next.begin(), next.end(), full_outer);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p) full_inner[next[j]++] = inner[p];
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] != j) full_inner[next[inner[p]]++] = j;
  return full;
}

}  // namespace

void SimplicialLdlt::analyze(const SparseMatrix& upper) {
  // As Eigen's SimplicialCholeskyBase::ordering: AMD gives P⁻¹.
  Eigen::SparseMatrix<char> pattern = full_pattern(upper);
  Eigen::internal::minimum_degree_ordering(pattern, m_Pinv);
  m_P = m_Pinv.inverse();
  // The upper triangle of P A Pᵀ as Eigen's symmetric permutation (permute_symm_to_symm, upper to
  // upper) lays it out: entry (i, j) goes to column max(P i, P j), after the entries of the
  // columns before j that go there, and each entry remembers where it came from.
  const int n = static_cast<int>(upper.cols());
  const int* outer = upper.outerIndexPtr();
  const int* inner = upper.innerIndexPtr();
  const int* perm = m_P.indices().data();
  permuted_.resize(n, n);
  int* permuted_outer = permuted_.outerIndexPtr();
  std::fill(permuted_outer, permuted_outer + n + 1, 0);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] <= j) ++permuted_outer[std::max(perm[inner[p]], perm[j]) + 1];
  for (int j = 0; j < n; ++j) permuted_outer[j + 1] += permuted_outer[j];
  permuted_.resizeNonZeros(permuted_outer[n]);
  int* permuted_inner = permuted_.innerIndexPtr();
  source_.resize(permuted_outer[n]);
  std::vector<int> next(permuted_outer, permuted_outer + n);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] <= j) {
        const int ip = perm[inner[p]], jp = perm[j];
        const int k = next[std::max(ip, jp)]++;
        permuted_inner[k] = std::min(ip, jp);
        source_[k] = p;
      }
  analyzePattern_preordered(permuted_, true);
}

void SimplicialLdlt::factorize(const SparseMatrix& upper) {
  const double* values = upper.valuePtr();
  double* permuted = permuted_.valuePtr();
  for (size_t k = 0; k < source_.size(); ++k) permuted[k] = values[source_[k]];
  factorize_preordered<true>(permuted_);
}

}  // namespace fa
