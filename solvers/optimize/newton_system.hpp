#pragma once
// The sparse Newton system of projected Newton (solvers/optimize/projected_newton.hpp) over a chart and its
// scaffold: its sparsity pattern, where each triangle's 6×6 block lands in the value array, and
// the symbolic factorization (fill-reducing ordering, elimination tree).
//
// The chart's triangles never change; the scaffold is rebuilt after every iteration. The pattern
// keeps every vertex pair a scaffold triangle has joined when it was last rebuilt (explicit zeros
// where none does now). It is rebuilt, with the current scaffold's pairs added, only when more
// than a few scaffold triangles join vertices it does not couple; such a triangle otherwise
// contributes the 2×2 diagonal blocks of its Hessian alone — still positive semi-definite, and
// still stiffening each of its vertices against squeezing it. So the symbolic analysis is redone
// a few times while the boundary travels and then kept.
//
// Large systems are factored by CHOLMOD's supernodal Cholesky. Its fill-reducing ordering
// (nested dissection by default, the costliest part of the symbolic analysis) is kept when the
// pattern is rebuilt for the same variables: the new pattern differs from the old one only by the
// few pairs the scaffold has newly joined, so the old ordering fills it nearly as little, and the
// symbolic analysis with a given ordering costs a tenth of one that orders. When the variables
// change (a filler vertex leaves the scaffold), the kept ordering is carried over to them. The
// matrix is ordered afresh when the kept ordering's factor grows beyond `reorder_fill_growth`
// times the fill of the last fresh ordering.
//
// Every analysis also lays out the permuted triangle the factorization reads, with the source of
// each entry, so that a factorization starts from a gather of the values instead of a permuted
// copy or transpose of the whole matrix (solvers/optimize/simplicial_ldlt.hpp for the small
// systems; CHOLMOD's super_numeric on the permuted lower triangle for the large ones). The
// factors are those of Eigen's SimplicialLDLT and of cholmod_factorize to the bit.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <utility>
#include <vector>

#include "solvers/optimize/projected_hessian.hpp"
#include "solvers/unfold/unfolding_domain.hpp"

namespace fa {

//! Fill-reducing orderings of CHOLMOD's analysis; `automatic` is CHOLMOD's own choice (AMD, and
//! METIS as well when AMD's factor needs many flops per entry).
enum class FillOrdering { Automatic, Amd, Metis, NestedDissection };

struct NewtonSolveOptions {
  //! Systems with at least this many unknowns go to CHOLMOD's supernodal Cholesky (dense kernels),
  //! smaller ones to Eigen's simplicial LDLᵀ (less overhead). From 3000 with AMD below 20000
  //! (next), whole unwraps of bunny, dragon, Buddha and the 100k meshes took 0.90–0.98 times the
  //! wall time of 20000, the smallest paper models the same (bench/RESULTS.md, "Mid-sized Newton
  //! systems by supernodal Cholesky").
  int supernodal_min_unknowns = 3000;
  //! The ordering of supernodal systems with at least `ordering_min_unknowns` unknowns; smaller
  //! ones are ordered by AMD (with nested dissection there as well, bunny and dragon ran 4–6 %
  //! slower than at the old crossover of 20000: bench/README.md, "Session 23").
  FillOrdering ordering = FillOrdering::NestedDissection;
  int ordering_min_unknowns = 20000;
  //! Multiplies CHOLMOD's supernode amalgamation sizes (`nrelax`; its defaults 4, 16, 48 at 1):
  //! larger supernodes add explicit zeros to the factor but make fewer, larger dense kernels, each
  //! of which costs CHOLMOD an OpenMP region (and a futex call) even on one thread. In [1, 4]: on
  //! kitten_106k's largest chart 2 factors fastest, 3 already slower than 1.
  double supernode_relaxation = 2.0;
  //! A kept ordering serves a rebuilt pattern while its factor has at most this many times the
  //! entries of the last fresh ordering's (1: order every new pattern afresh).
  double reorder_fill_growth = 1.2;
};

class NewtonSystem {
 public:
  explicit NewtonSystem(NewtonSolveOptions options = {});
  ~NewtonSystem();
  NewtonSystem(const NewtonSystem&) = delete;
  NewtonSystem& operator=(const NewtonSystem&) = delete;

  //! Points the scaffold triangles at their slots, rebuilding the pattern when the variables
  //! (`variable`: uv vertex → variable, −1 where fixed; 2 unknowns per variable) changed or more
  //! than `rebuild_fraction` of the scaffold triangles are not in it.
  void prepare(const UnfoldingDomain& domain, const std::vector<int>& variable, int unknowns,
               double rebuild_fraction);

  //! Sums the blocks (one per triangle of the domain: chart triangles, then scaffold, in order)
  //! into the matrix.
  void assemble(const std::vector<Matrix6>& blocks);

  //! The matrix's diagonal entry of an unknown.
  double& diagonal(int unknown) { return matrix_.valuePtr()[diagonal_[unknown]]; }

  //! The symbolic analysis of the prepared pattern, unless it has one; false if it fails. It
  //! needs only the pattern, so it may run while the blocks are computed (else solve() does it).
  bool analyze();

  //! Solves H x = rhs; false if the analysis or the factorization fails.
  bool solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x);
  //! The same for every column of `rhs` (one factorization, the columns solved together).
  bool solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x);

  //! Symbolic analyses so far, and how many of them computed a fresh ordering (the others were
  //! given the kept one).
  int analyses() const { return analyses_; }
  int orderings() const { return orderings_; }

 private:
  //! Solves with the factorization just made.
  bool solve_again(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x);
  using SparseMatrix = Eigen::SparseMatrix<double>;
  struct Factorizations;

  int place_in_list(int b, int a) const;
  bool locate(const Face& f, int* slot, bool diagonal_only) const;
  std::vector<std::pair<int, int>> coupled_pairs(const UnfoldingDomain& domain, size_t first,
                                                 size_t last) const;
  void rebuild(const UnfoldingDomain& domain, int unknowns);

  NewtonSolveOptions options_;

  std::vector<int> variable_;                     // uv vertex → variable (−1: fixed)
  std::vector<std::pair<int, int>> chart_pairs_;  // variable pairs (a, b), a > b, the chart's triangles join
  std::vector<std::pair<int, int>> pairs_;        // those the scaffold has joined since the variables changed
  std::vector<int> coupled_offsets_, coupled_;    // per variable a, the variables b ≤ a the pattern couples
  SparseMatrix matrix_;                           // upper triangle
  std::vector<int> slots_;                        // 36 per triangle of the domain
  std::vector<int> diagonal_;                     // per unknown: its diagonal entry's slot
  bool analyzed_ = false;
  bool supernodal_factored_ = false;
  int analyses_ = 0, orderings_ = 0;
  std::unique_ptr<Factorizations> factorizations_;
};

}  // namespace fa
