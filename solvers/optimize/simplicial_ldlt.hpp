#pragma once
// Eigen's simplicial LDLᵀ (AMD ordering, upper triangle stored) for a pattern that is factored
// many times: the Newton system of a small chart (solvers/optimize/newton_system.hpp) keeps its
// pattern for several iterations, and is rebuilt about every second one while the scaffold moves.
//
// Eigen::SimplicialLDLT redoes two pieces of pattern work it could keep. Its analysis expands the
// upper triangle to the full matrix and then forms A + Aᵀ of that (two copies with values) before
// AMD sees the pattern; here the full pattern is built once, from the upper triangle, without
// values. Its factorize() permutes the matrix into the ordering with a fresh symmetric
// permutation (counting, allocation, scatter) every time; here the permuted matrix is kept and
// refilled by a gather whose source of each entry is found once per analysis.
//
// Nothing of the arithmetic changes: AMD is given the very pattern Eigen gives it (every column
// sorted, the diagonal included), the permuted matrix holds its entries in the order Eigen's
// permutation puts them, and Eigen's own factorization and solve run on it. The factors, so the
// steps, are bit-identical to Eigen::SimplicialLDLT's (tests/simplicial_ldlt_test.cpp checks).
// Cost per analysis O(nnz) beyond AMD itself; per factorization one gather of nnz values.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

namespace fa {

class SimplicialLdlt : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper> {
 public:
  using SparseMatrix = Eigen::SparseMatrix<double>;

  //! The ordering and symbolic factorization of `upper`'s pattern (a symmetric matrix stored as
  //! its upper triangle, compressed, every column sorted with its diagonal entry present).
  //! Hides Eigen's analyzePattern, which would not set up the gather.
  void analyze(const SparseMatrix& upper);

  //! The numeric factorization of `upper`, whose pattern is the analyzed one; info() tells
  //! whether it succeeded. solve() then works as Eigen's.
  void factorize(const SparseMatrix& upper);

 private:
  SparseMatrix permuted_;    // upper triangle of P A Pᵀ, entries in Eigen's order
  std::vector<int> source_;  // per entry of permuted_: its entry in `upper`'s value array
};

}  // namespace fa
