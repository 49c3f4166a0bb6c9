#pragma once
// A global solver with Ceres over all movable vertices at once. Sums of squares (Green-Lagrange)
// go to Levenberg-Marquardt with one residual block per chart triangle (√A_t · residuals) — for a
// chart measured at its 3D area (UnfoldingScale::SurfaceArea) with the layout scaled to that area
// and held there by an augmented-Lagrangian residual on the UV area; other metrics go to Ceres's
// L-BFGS gradient solver on the whole objective. A flipped or degenerate triangle (chart or
// scaffold) makes the cost evaluation fail, so Ceres rejects the step. The scaffold triangles
// also carry projected Newton's small barrier (symmetric Dirichlet against their shape where the
// round starts), so the boundary does not pin itself against them; Levenberg-Marquardt's
// first round runs at the layout's own scale (Floater's compressed map blown up to the 3D area
// costs too much for a step to register). Between rounds of iterations the scaffold is rebuilt.

#include "solvers/optimize/optimizer.hpp"

namespace fa {

struct CeresOptimizerOptions {
  //! Rounds: one Ceres solve each, then the scaffold is rebuilt (max_sweeps default 30).
  SweepOptions sweeps = {30, 1e-6};
  int iterations_per_round = 50;  //!< Ceres iterations per solve (default 50)
  //! Weight of the scaffold barrier (solvers/unfold/scaffold_barrier.hpp), as projected Newton's
  //! (default 0.03); 0 leaves the scaffold triangles without cost, and the boundary then presses
  //! against them until every step flips one.
  double scaffold_weight = 0.03;
  void read(OptionReader& options);
};

class CeresOptimizer : public Optimizer {
 public:
  explicit CeresOptimizer(CeresOptimizerOptions options) : options_(options) {}
  std::string name() const override { return "ceres"; }
  OptimizationReport optimize(UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t seed,
                              Progress& progress) const override;

 private:
  CeresOptimizerOptions options_;
};

}  // namespace fa
