#pragma once
// The fast path: a global (projected) Newton method over all movable vertices, after Smith &
// Schaefer 2015 and Jiang et al. 2017's scaffold framework. Per chart triangle a positive
// semi-definite 6×6 Hessian block — Gauss-Newton for sums of squares such as Green-Lagrange,
// otherwise the finite-difference Hessian of the analytic gradient with negative eigenvalues
// clamped — is computed in parallel with oneTBB and assembled in a fixed order; a small graph
// Laplacian over the scaffold edges lets vertices without energy (filler, boundary side of the
// scaffold) follow their neighbours. The step is bounded by the largest step at which no
// triangle (chart or scaffold) flips, then backtracked on the true objective. The scaffold is
// rebuilt after every iteration. Deterministic for any thread count.

#include "solvers/optimizer.hpp"

namespace fa {

struct ProjectedNewtonOptions {
  SweepOptions sweeps = {100, 1e-6};  //!< iterations (default 100) and relative tolerance 1e-6
  //! Weight of the scaffold Laplacian relative to the mean diagonal of the Hessian (default 1e-6).
  double scaffold_stiffness = 1e-6;
  //! Fraction of the flip-free step taken at most (default 0.9).
  double kernel_fraction = 0.9;
  int backtracking_steps = 30;  //!< halvings before giving up on an iteration (default 30)
  void read(OptionReader& options);
};

class ProjectedNewtonOptimizer : public Optimizer {
 public:
  explicit ProjectedNewtonOptimizer(ProjectedNewtonOptions options) : options_(options) {}
  std::string name() const override { return "projected-newton"; }
  OptimizationReport optimize(UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t seed,
                              Progress& progress) const override;

 private:
  ProjectedNewtonOptions options_;
};

//! The largest t ≥ 0 such that moving every vertex by t·direction keeps all triangles of the
//! domain positively oriented (+inf if none ever flips). `direction` has 2·#uv entries.
double flip_free_step(const UnfoldingDomain& domain, const std::vector<double>& direction);

}  // namespace fa
