#pragma once
// The fast path: vertex-local Newton moves (Gauss-Newton for sums of squares such as
// Green-Lagrange, a convexified finite-difference Hessian otherwise) with a backtracking line
// search inside each vertex's kernel, run in parallel with oneTBB over the classes of a graph
// colouring of the domain. Vertices of one class share no triangle, so each move sees fixed
// neighbours: the result is the same for any thread count.

#include "solvers/optimize/optimizer.hpp"

namespace fa {

struct ParallelNewtonOptions {
  SweepOptions sweeps;
  int steps_per_sweep = 2;  //!< Newton steps per vertex and sweep (default 2)
  //! A step goes at most 0.8 of the way to the kernel's edge, then halves up to 12 times.
  LineSearchOptions line_search = {0.8, 12};
  int grain_size = 256;  //!< vertices per parallel task (default 256; does not change results)
  //! Option `local_hessian`: exact (default: finite differences of the gradient where the layout
  //! is measured at its 3D area, Gauss-Newton for sums of squares at the absolute scale) |
  //! gauss-newton (for sums of squares at any scale: one residual evaluation per triangle instead
  //! of the gradient's five and four sums; UnfoldingObjective::local_derivatives).
  bool gauss_newton = false;
  void read(OptionReader& options);
};

class ParallelNewtonOptimizer : public Optimizer {
 public:
  explicit ParallelNewtonOptimizer(ParallelNewtonOptions options) : options_(options) {}
  std::string name() const override { return "parallel-newton"; }
  OptimizationReport optimize(UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t seed,
                              Progress& progress) const override;

 private:
  ParallelNewtonOptions options_;
};

//! One sweep of the vertex-local moves over all colour classes (steps_per_sweep times).
void parallel_newton_sweep(UnfoldingDomain& domain, const UnfoldingObjective& objective,
                           const ParallelNewtonOptions& options);

//! Vertex-local moves of `vertices` only, one after another in the given order, `rounds` times
//! (the global sums taken afresh each round).
void relax_vertices(UnfoldingDomain& domain, const UnfoldingObjective& objective, const std::vector<int>& vertices,
                    const ParallelNewtonOptions& options, int rounds);

}  // namespace fa
