#include "solvers/optimize/newton_system.hpp"

#include "solvers/optimize/serial_blas.hpp"
#include "solvers/optimize/serial_openmp.hpp"
#include "solvers/optimize/simplicial_ldlt.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <mutex>

namespace fa {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

std::mutex ordering_mutex;

// CHOLMOD's supernodal LLᵀ of a matrix stored as its upper triangle. The fill-reducing ordering
// of the last analysis that computed one is kept for later patterns, and carried over when the
// variables change (see the header).
class SupernodalCholesky {
 public:
  explicit SupernodalCholesky(const NewtonSolveOptions& options)
      : fill_growth_(options.reorder_fill_growth), ordering_min_unknowns_(options.ordering_min_unknowns) {
    make_blas_serial();
    cholmod_start(&common_);
    common_.print = 0;  // failures are reported to the caller, not printed
    common_.supernodal = CHOLMOD_SUPERNODAL;
    for (size_t& size : common_.nrelax)
      size = static_cast<size_t>(std::lround(static_cast<double>(size) * options.supernode_relaxation));
    large_methods_ = options.ordering == FillOrdering::Automatic ? common_.nmethods : 1;
    large_ordering_ = options.ordering == FillOrdering::Automatic ? common_.method[0].ordering
                      : options.ordering == FillOrdering::Amd     ? CHOLMOD_AMD
                      : options.ordering == FillOrdering::Metis   ? CHOLMOD_METIS
                                                                  : CHOLMOD_NESDIS;
  }
  ~SupernodalCholesky() {
    free_factor();
    cholmod_finish(&common_);
  }
  SupernodalCholesky(const SupernodalCholesky&) = delete;
  SupernodalCholesky& operator=(const SupernodalCholesky&) = delete;

  //! Carries the kept ordering over to new variables: `renumbered` maps each old unknown to its
  //! new one (−1 where its vertex is no longer a variable); unknowns new to the system go last.
  void renumber_ordering(const std::vector<int>& renumbered, int unknowns) {
    if (ordering_.size() != renumbered.size()) {
      ordering_.clear();
      return;
    }
    std::vector<int> ordering;
    ordering.reserve(unknowns);
    std::vector<char> placed(unknowns, 0);
    for (int old : ordering_)
      if (const int now = renumbered[old]; now >= 0) {
        ordering.push_back(now);
        placed[now] = 1;
      }
    for (int u = 0; u < unknowns; ++u)
      if (!placed[u]) ordering.push_back(u);
    ordering_.swap(ordering);
  }

  //! The symbolic analysis of the matrix's pattern; false if it fails. `ordered`: whether it
  //! computed a fresh ordering.
  bool analyze(SparseMatrix& matrix, bool& ordered) {
    cholmod_sparse a = view(matrix);
    free_factor();
    ordered = false;
    if (!ordering_.empty() && fill_growth_ > 1.0) {
      common_.nmethods = 1;
      common_.method[0].ordering = CHOLMOD_GIVEN;
      factor_ = cholmod_analyze_p(&a, ordering_.data(), nullptr, 0, &common_);
      if (factor_ && common_.lnz <= fill_growth_ * ordered_fill_) {
        prepare_permuted(matrix);
        return true;
      }
      free_factor();
    }
    const bool large = static_cast<int>(matrix.rows()) >= ordering_min_unknowns_;
    common_.nmethods = large ? large_methods_ : 1;
    common_.method[0].ordering = large ? large_ordering_ : CHOLMOD_AMD;
    if (common_.nmethods == 1 && common_.method[0].ordering == CHOLMOD_AMD) {
      factor_ = cholmod_analyze(&a, &common_);
    } else {
      // METIS (CHOLMOD's nested dissection and METIS orderings) seeds and draws from the C
      // library's one random sequence: two orderings on two threads at once interleave their
      // draws, and the ordering, so the factor's rounding, would depend on timing.
      const std::lock_guard<std::mutex> lock(ordering_mutex);
      factor_ = cholmod_analyze(&a, &common_);
    }
    if (!factor_) return false;
    ordered = true;
    ordered_fill_ = common_.lnz;
    const int* perm = static_cast<const int*>(factor_->Perm);
    ordering_.assign(perm, perm + factor_->n);
    prepare_permuted(matrix);
    return true;
  }

  //! The numeric factorization of the analyzed matrix; false unless it is positive definite.
  //! What cholmod_factorize does for a stored upper triangle, but for the permutation: it
  //! transposes the matrix into the lower triangle of P A Pᵀ first, on every call (a scatter of
  //! every entry, 3 % of a 100k-face run), where the gather laid out at the analysis fills it
  //! (the analysis runs beside the Hessian blocks). super_numeric assigns each entry of that
  //! triangle to its place in the factor, so the factor is the same to the bit.
  bool factorize(const SparseMatrix& matrix) {
    const double* values = matrix.valuePtr();
    for (size_t k = 0; k < permuted_source_.size(); ++k) permuted_values_[k] = values[permuted_source_[k]];
    cholmod_sparse s{};
    s.nrow = s.ncol = static_cast<size_t>(matrix.rows());
    s.nzmax = permuted_values_.size();
    s.p = permuted_outer_.data();
    s.i = permuted_inner_.data();
    s.x = permuted_values_.data();
    s.stype = -1;
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 0;
    s.packed = 1;
    double beta[2] = {0.0, 0.0};
    return cholmod_super_numeric(&s, nullptr, beta, factor_, &common_) && common_.status == CHOLMOD_OK &&
           factor_->minor == factor_->n;
  }

  //! Every column of `rhs` at once: the factor is read once per triangular solve for all of them.
  bool solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) {
    Eigen::MatrixXd copy = rhs;
    cholmod_dense b{};
    b.nrow = b.d = static_cast<size_t>(copy.rows());
    b.ncol = static_cast<size_t>(copy.cols());
    b.nzmax = b.nrow * b.ncol;
    b.x = copy.data();
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* solution = cholmod_solve(CHOLMOD_A, factor_, &b, &common_);
    if (!solution) return false;
    x = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(solution->x), copy.rows(), copy.cols());
    cholmod_free_dense(&solution, &common_);
    return true;
  }

 private:
  static cholmod_sparse view(SparseMatrix& matrix) {
    cholmod_sparse a{};
    a.nrow = static_cast<size_t>(matrix.rows());
    a.ncol = static_cast<size_t>(matrix.cols());
    a.nzmax = static_cast<size_t>(matrix.nonZeros());
    a.p = matrix.outerIndexPtr();
    a.i = matrix.innerIndexPtr();
    a.x = matrix.valuePtr();
    // Symmetric, upper triangle stored (for the analysis; the factorization is given the
    // permuted lower triangle itself).
    a.stype = 1;
    a.itype = CHOLMOD_INT;
    a.xtype = CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    return a;
  }
  void free_factor() {
    if (factor_) cholmod_free_factor(&factor_, &common_);
  }
  // The pattern of the lower triangle of P A Pᵀ (P: the analysis's ordering) and where in
  // `matrix` each entry's value is. Its columns need not be sorted: super_numeric assigns each
  // entry to its own place in the factor.
  void prepare_permuted(const SparseMatrix& matrix) {
    const int n = static_cast<int>(matrix.rows());
    const int* perm = static_cast<const int*>(factor_->Perm);
    std::vector<int> position(n);
    for (int k = 0; k < n; ++k) position[perm[k]] = k;
    const int* outer = matrix.outerIndexPtr();
    const int* inner = matrix.innerIndexPtr();
    const int entries = outer[n];
    permuted_outer_.assign(n + 1, 0);
    for (int c = 0; c < n; ++c)
      for (int k = outer[c]; k < outer[c + 1]; ++k)
        ++permuted_outer_[std::min(position[inner[k]], position[c]) + 1];
    for (int c = 0; c < n; ++c) permuted_outer_[c + 1] += permuted_outer_[c];
    permuted_inner_.resize(entries);
    permuted_source_.resize(entries);
    permuted_values_.resize(entries);
    std::vector<int> next(permuted_outer_.begin(), permuted_outer_.end() - 1);
    for (int c = 0; c < n; ++c)
      for (int k = outer[c]; k < outer[c + 1]; ++k) {
        const int a = position[inner[k]], b = position[c];
        const int at = next[std::min(a, b)]++;
        permuted_inner_[at] = std::max(a, b);
        permuted_source_[at] = k;
      }
  }

  cholmod_common common_;
  cholmod_factor* factor_ = nullptr;
  std::vector<int> permuted_outer_, permuted_inner_;  // lower triangle of P A Pᵀ
  std::vector<int> permuted_source_;                  // per entry of it: its entry in the matrix
  std::vector<double> permuted_values_;
  std::vector<int> ordering_;  // of the last analysis that ordered; empty: none kept
  double ordered_fill_ = 0.0;  // nnz(L) with it then
  double fill_growth_;
  int ordering_min_unknowns_;
  int large_methods_, large_ordering_;  // CHOLMOD's methods for systems from ordering_min_unknowns_
};

}  // namespace

struct NewtonSystem::Factorizations {
  explicit Factorizations(const NewtonSolveOptions& options) : supernodal(options) {}
  SimplicialLdlt simplicial;
  SupernodalCholesky supernodal;
};

NewtonSystem::NewtonSystem(NewtonSolveOptions options)
    : options_(options), factorizations_(std::make_unique<Factorizations>(options)) {}

NewtonSystem::~NewtonSystem() = default;

void NewtonSystem::prepare(const UnfoldingDomain& domain, const std::vector<int>& variable, int unknowns,
                           double rebuild_fraction) {
  if (variable != variable_) {
    // Filler vertices leave the scaffold a few at a time: the others keep their place in the
    // kept ordering.
    std::vector<int> renumbered(matrix_.rows(), -1);
    for (size_t v = 0; v < std::min(variable.size(), variable_.size()); ++v)
      if (variable_[v] >= 0 && variable[v] >= 0)
        for (int i = 0; i < 2; ++i) renumbered[2 * variable_[v] + i] = 2 * variable[v] + i;
    factorizations_->supernodal.renumber_ordering(renumbered, unknowns);
    variable_ = variable;
    chart_pairs_ = coupled_pairs(domain, 0, domain.num_chart_triangles);
    pairs_.clear();
    rebuild(domain, unknowns);
  }
  slots_.resize(36 * domain.triangles.size());
  std::vector<int> missing;
  for (int t = domain.num_chart_triangles; t < static_cast<int>(domain.triangles.size()); ++t)
    if (!locate(domain.triangles[t], &slots_[36 * static_cast<size_t>(t)], false)) missing.push_back(t);
  const double scaffold = static_cast<double>(domain.triangles.size() - domain.num_chart_triangles);
  if (missing.size() > rebuild_fraction * scaffold) {
    rebuild(domain, unknowns);
    missing.clear();
    for (int t = domain.num_chart_triangles; t < static_cast<int>(domain.triangles.size()); ++t)
      locate(domain.triangles[t], &slots_[36 * static_cast<size_t>(t)], false);
  }
  for (int t : missing) locate(domain.triangles[t], &slots_[36 * static_cast<size_t>(t)], true);
}

void NewtonSystem::assemble(const std::vector<Matrix6>& blocks) {
  double* values = matrix_.valuePtr();
  std::fill(values, values + matrix_.nonZeros(), 0.0);
  for (size_t t = 0; t < blocks.size(); ++t) {
    const int* slot = &slots_[36 * t];
    for (int k = 0; k < 36; ++k)
      if (slot[k] >= 0) values[slot[k]] += blocks[t](k / 6, k % 6);
  }
}

bool NewtonSystem::analyze() {
  if (analyzed_) return true;
  const SerialOpenMpScope serial;
  ++analyses_;
  if (matrix_.rows() >= options_.supernodal_min_unknowns) {
    bool ordered = false;
    if (!factorizations_->supernodal.analyze(matrix_, ordered)) return false;
    orderings_ += ordered;
  } else {
    factorizations_->simplicial.analyze(matrix_);
  }
  analyzed_ = true;
  return true;
}

bool NewtonSystem::solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) {
  const bool supernodal = matrix_.rows() >= options_.supernodal_min_unknowns;
  supernodal_factored_ = supernodal;
  if (!analyze()) return false;
  const SerialOpenMpScope serial;
  if (supernodal) return factorizations_->supernodal.factorize(matrix_) && solve_again(rhs, x);
  factorizations_->simplicial.factorize(matrix_);
  return factorizations_->simplicial.info() == Eigen::Success && solve_again(rhs, x);
}

bool NewtonSystem::solve_again(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) {
  if (supernodal_factored_) return factorizations_->supernodal.solve(rhs, x);
  x = factorizations_->simplicial.solve(rhs);
  return factorizations_->simplicial.info() == Eigen::Success;
}

bool NewtonSystem::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) {
  Eigen::MatrixXd solution;
  if (!solve(Eigen::MatrixXd(rhs), solution)) return false;
  x = solution.col(0);
  return true;
}

// The pattern is kept per variable a as the sorted list of the variables b ≤ a it couples with
// (a itself last); column 2a of the matrix holds rows 2b, 2b+1 for each of them but row 2a+1,
// column 2a + 1 all of them, so the slots of b's 2×2 block in a's columns follow from b's place
// in a's list (−1 if it is not there).
int NewtonSystem::place_in_list(int b, int a) const {
  const int* begin = coupled_.data() + coupled_offsets_[a];
  const int* end = coupled_.data() + coupled_offsets_[a + 1];
  const int* found = std::lower_bound(begin, end, b);
  return found == end || *found != b ? -1 : static_cast<int>(found - begin);
}

// The 36 slots of a triangle's block (−1 where a vertex is fixed and, as the matrix stores the
// upper triangle, for the entries of the block's part below the global diagonal, whose mirror
// images are taken instead — the same numbers the lower triangle would sum; with
// `diagonal_only`, off the vertices' own 2×2 blocks); false if an entry is not in the pattern.
// One search per pair of corners.
bool NewtonSystem::locate(const Face& f, int* slot, bool diagonal_only) const {
  const int* outer = matrix_.outerIndexPtr();
  bool found = true;
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) {
      // Entry (2a + i, 2b + j) of the global lower triangle is stored at (2b + j, 2a + i).
      const int a = variable_[f[p]], b = variable_[f[q]];
      const bool wanted = a >= 0 && b >= 0 && a >= b && (!diagonal_only || p == q);
      const int k = wanted ? place_in_list(b, a) : -1;
      if (wanted && k < 0) found = false;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          slot[6 * (2 * p + i) + 2 * q + j] =
              k >= 0 && 2 * a + i >= 2 * b + j ? outer[2 * a + i] + 2 * k + j : -1;
    }
  return found;
}

// The variable pairs (a, b), a > b, that triangles [first, last) of the domain join, sorted.
std::vector<std::pair<int, int>> NewtonSystem::coupled_pairs(const UnfoldingDomain& domain, size_t first,
                                                             size_t last) const {
  std::vector<std::pair<int, int>> pairs;
  for (size_t t = first; t < last; ++t)
    for (int a : domain.triangles[t])
      for (int b : domain.triangles[t])
        if (variable_[a] >= 0 && variable_[b] >= 0 && variable_[a] > variable_[b])
          pairs.emplace_back(variable_[a], variable_[b]);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

void NewtonSystem::rebuild(const UnfoldingDomain& domain, int unknowns) {
  std::vector<std::pair<int, int>> scaffold =
      coupled_pairs(domain, domain.num_chart_triangles, domain.triangles.size());
  std::vector<std::pair<int, int>> merged;
  merged.reserve(pairs_.size() + scaffold.size());
  std::set_union(pairs_.begin(), pairs_.end(), scaffold.begin(), scaffold.end(), std::back_inserter(merged));
  pairs_.swap(merged);
  std::vector<std::pair<int, int>> all;
  all.reserve(chart_pairs_.size() + pairs_.size());
  std::set_union(chart_pairs_.begin(), chart_pairs_.end(), pairs_.begin(), pairs_.end(),
                 std::back_inserter(all));

  const int variables = unknowns / 2;
  coupled_offsets_.assign(variables + 1, 0);
  coupled_.clear();
  coupled_.reserve(variables + all.size());
  size_t next = 0;
  for (int a = 0; a < variables; ++a) {
    for (; next < all.size() && all[next].first == a; ++next) coupled_.push_back(all[next].second);
    coupled_.push_back(a);
    coupled_offsets_[a + 1] = static_cast<int>(coupled_.size());
  }
  matrix_ = SparseMatrix(unknowns, unknowns);
  matrix_.resizeNonZeros(4 * static_cast<Eigen::Index>(coupled_.size()) - variables);
  int* outer = matrix_.outerIndexPtr();
  int* inner = matrix_.innerIndexPtr();
  int filled = 0;
  for (int a = 0; a < variables; ++a)
    for (int i = 0; i < 2; ++i) {
      outer[2 * a + i] = filled;
      for (int k = coupled_offsets_[a]; k < coupled_offsets_[a + 1]; ++k)
        for (int j = 0; j < 2; ++j)
          if (2 * coupled_[k] + j <= 2 * a + i) inner[filled++] = 2 * coupled_[k] + j;
    }
  outer[unknowns] = filled;
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + filled, 0.0);
  // locate() writes all 36 slots of a triangle: the chart's here, the scaffold's in prepare().
  slots_.resize(36 * domain.triangles.size());
  for (int t = 0; t < domain.num_chart_triangles; ++t) locate(domain.triangles[t], &slots_[36 * t], false);
  diagonal_.resize(unknowns);
  for (int i = 0; i < unknowns; ++i) diagonal_[i] = outer[i + 1] - 1;
  analyzed_ = false;
}

}  // namespace fa
