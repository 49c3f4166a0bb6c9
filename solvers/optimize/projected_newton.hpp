#pragma once
// The fast path: a global projected Newton method over all movable vertices, after Teran et al.
// 2005 / Smith & Schaefer 2015 and Jiang et al. 2017's scaffold framework (SCAF).
//
// Each iteration: per chart triangle the PSD projection of the exact Hessian of its energy
// (solvers/optimize/projected_hessian.hpp), computed in parallel with oneTBB and assembled in a fixed
// order; the sparse system is factored (Eigen's simplicial LDLᵀ, or CHOLMOD's supernodal Cholesky
// for large charts) with a symbolic analysis that is kept while the sparsity pattern stays. The scaffold triangles, which
// cost nothing in the objective (paper §4.2), get a small symmetric Dirichlet barrier measured
// against their own shape at the start of the iteration: its gradient is zero there, so it
// leaves the Newton step's target alone, but its Hessian makes the step avoid squeezing scaffold
// triangles — without it, a boundary that presses against the scaffold stops every other vertex,
// because the whole step is bounded by the first triangle that would flip. As the barrier is at
// its minimum at the start, any step that lowers chart energy + barrier lowers the chart energy.
// The step is bounded by a fraction of the largest flip-free step, then backtracked (Armijo);
// when that bound is a small fraction of the Newton step, the vertices of the triangles about to
// flip are held back instead of the whole chart (limit_vertex_steps). Parts of the boundary in
// contact may close only a fraction of their gap per step (limit_contact_closing), and when a
// scaffold sliver that the rebuilt scaffold no longer has stopped the step, the step goes on from
// there along the same direction.
// The scaffold is rebuilt after every iteration. Large charts first solve a coarse level of
// themselves and start from its result (solvers/optimize/coarse_to_fine.hpp). Deterministic for any
// thread count.

#include <optional>

#include "solvers/optimize/coarse_to_fine.hpp"
#include "solvers/optimize/newton_system.hpp"
#include "solvers/optimize/optimizer.hpp"
#include "solvers/unfold/scaffold_contact.hpp"

namespace fa {

//! Which eigenvalue filter each iteration's triangle Hessians get (projected_hessian.hpp).
enum class FilterRule {
  Clamp,     //!< always clamp negative eigenvalues to 0
  Absolute,  //!< always take their absolute values
  //! Clamp while the steps do what the quadratic model predicts, absolute values after a step
  //! that did much less (ProjectedNewtonOptions::adaptive_filter_ratio). In the spirit of Chen,
  //! Liu, Jacobson, Levin & Zheng 2024 ("Trust-region eigenvalue filtering for projected Newton"),
  //! which switches on the trust-region ratio; this rule is the plain ratio of the line search's
  //! decrease to the model's.
  Adaptive,
};

struct ProjectedNewtonOptions {
  //! Iterations (default 200) and relative tolerance (default 1e-3: on the shared meshes' charts
  //! the iterations after that lower Σ A·E² by little and the reported mean E not at all).
  SweepOptions sweeps = {200, 1e-3};
  //! Weight of the scaffold barrier per unit of scaffold area, relative to the chart's energy per
  //! unit of 3D area (default 0.03); 0 leaves the scaffold out of the step (flip checks only),
  //! which stalls as soon as the boundary presses against the scaffold.
  double scaffold_weight = 0.03;
  //! The first trial step goes this fraction of the way to the first flip (default 0.9), then
  //! halves up to `backtracking_steps` times (default 30).
  LineSearchOptions line_search = {0.9, 30};
  //! A full step that lowers the energy by more than this fraction of the linear prediction is
  //! tried at twice the length, again and again while the energy keeps falling (default 0.5).
  double extrapolation_armijo = 0.5;
  //! Option `eigenvalue_filter`: clamp (default) | absolute | adaptive. Measured on the shared
  //! meshes (bench/README.md, "Session 16"): no rule is faster or lower everywhere, so the
  //! default stays the usual clamping.
  FilterRule eigenvalue_filter = FilterRule::Clamp;
  //! With `adaptive`: the next iteration takes absolute values when this one's step lowered the
  //! energy by less than this fraction of what the quadratic model along it predicts, and clamps
  //! otherwise (option `adaptive_filter_ratio`, default 0.5, in (0, 1)).
  double adaptive_filter_ratio = 0.5;
  //! How the Newton systems are factored (solvers/optimize/newton_system.hpp): systems with at least
  //! `supernodal_min_unknowns` unknowns (2 per movable vertex; default 3000) by CHOLMOD's
  //! supernodal Cholesky, smaller ones by Eigen's simplicial LDLᵀ. Options of the supernodal one:
  //! `supernodal_ordering` (nested-dissection (default) | metis | amd | automatic) for systems
  //! from `supernodal_ordering_min_unknowns` (default 20000; AMD below),
  //! `supernode_relaxation` (default 2) and `reorder_fill_growth` (default 1.2; 1 orders every
  //! new pattern afresh).
  NewtonSolveOptions newton_solve;
  //! The sparsity pattern (and its symbolic factorization) is rebuilt when more than this fraction
  //! of the scaffold triangles join vertices it does not couple (default 0.02); the others then
  //! add only the diagonal blocks of their Hessians.
  double pattern_rebuild_fraction = 0.02;
  //! When the first flip bounds the step below this fraction of the Newton step, each vertex's
  //! move is cut to the flip-free step of its own triangles instead (limit_vertex_steps), if that
  //! goes farther and still descends (default 0.1; 0 never): a scaffold triangle closing up, as
  //! where the optimum wants a chart's hole shut, otherwise holds back the whole chart.
  double vertex_step_limits_below = 0.1;
  //! Parts of the chart's boundary in contact (solvers/unfold/scaffold_contact.hpp) may close at most a
  //! fraction of their gap per step: options `contact_thinness` (default 0.01; 0 never) and
  //! `contact_closing` (default 0.5).
  ContactOptions contact;
  //! When a scaffold triangle, not a chart triangle, stops the step and the scaffold rebuilt there
  //! no longer has it, the step goes on along the same direction, up to this many times per
  //! iteration (default 8; 0 never).
  int scaffold_slides = 8;
  //! When an iteration lowers the energy by less than the tolerance because its step was cut short
  //! (by a triangle about to flip or by backtracking) while the Newton model still promised more
  //! than the tolerance beyond it, the iterations go on, up to this many times in a row (default
  //! 3; 0: stop on the realized decrease alone). Without it a single step cut to 1 % ended
  //! kitten_106k's largest chart at 9 times its optimum energy.
  int cut_step_retries = 3;
  //! Large charts start from the optimum of a coarse level (solvers/optimize/coarse_to_fine.hpp), which
  //! is optimized the same way. Options `coarse_to_fine_min_triangles` (default 4000; 0 never),
  //! `coarse_level` (edge-collapse (default) | delaunay), `coarsening` (default 10),
  //! `prolongation` (mean-value (default) | affine), `prolongation_repair_rings` (default 2),
  //! `prolongation_arap_iterations` (default 10; after the mean-value prolongation only),
  //! `prolongation_local_sweeps` (default 4), `prolongation_outlier_factor` (default 20) and
  //! `prolongation_outlier_rounds` (default 0: off); for charts of at least
  //! `large_chart_triangles` (default 15000; 0 never) the affine prolongation and
  //! `large_chart_outlier_rounds` (default 20), and from `large_chart_capped_triangles` (default
  //! 50000) at most `large_chart_sweeps` (default 5) iterations on the full chart when it starts
  //! within `large_chart_start_ratio` (default 2) times the coarse optimum's energy, and
  //! `large_chart_tolerance` (default 3e-3) for the iterations of every large chart and
  //! `large_chart_local_hessian` (exact (default) | gauss-newton) for its local sweeps
  //! (LargeChartOptions).
  CoarseToFineOptions coarse_to_fine;
  void read(OptionReader& options);
};

class ProjectedNewtonOptimizer : public Optimizer {
 public:
  explicit ProjectedNewtonOptimizer(ProjectedNewtonOptions options) : options_(options) {}
  std::string name() const override { return "projected-newton"; }
  OptimizationReport optimize(UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t seed,
                              Progress& progress) const override;
  //! The start (the coarse level and its prolongation, where the chart has one) and whether the
  //! iterations are capped; the iterations in finish().
  std::unique_ptr<PendingOptimization> begin(UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t seed,
                                             Progress& progress) const override;

 private:
  class Pending;
  //! The global iterations from the domain's map, whose objective is `energy`.
  OptimizationReport iterate(UnfoldingDomain& domain, const StretchMetric& metric, const SweepOptions& sweeps,
                             double energy, Progress& progress) const;
  //! How a chart's start was carried over from its coarse level.
  struct CoarseStart {
    ProlongationKind kind;  //!< the prolongation that made it
    double coarse_optimum;  //!< the coarse level's objective at its optimum
  };
  //! Replaces the domain's map by the coarse level's optimum carried over to it, when there is a
  //! coarse level and the result is flip-free, its boundary simple and its energy below `energy`
  //! (the objective now; then set to the objective of the new map), and says how; otherwise
  //! leaves the domain as it was and returns nothing. The coarse sweeps report to `progress` as
  //! fraction 0 of the stage.
  std::optional<CoarseStart> start_from_coarse_level(UnfoldingDomain& domain, const StretchMetric& metric,
                                                          std::uint64_t seed, double& energy,
                                                          Progress& progress) const;
  //! Whether the chart is one of CoarseToFineOptions::large.
  bool is_large_chart(const UnfoldingDomain& domain) const;
  //! A large chart big enough for its iterations to be capped (LargeChartOptions::capped_triangles).
  bool is_capped_size(const UnfoldingDomain& domain) const;

  ProjectedNewtonOptions options_;
};

//! The largest t ≥ 0 such that moving every vertex by t·direction keeps all triangles of the
//! domain positively oriented (+inf if none ever flips). `direction` has 2·#uv entries. With
//! `bounding`, also the index of the triangle that flips first (−1 if none does).
double flip_free_step(const UnfoldingDomain& domain, const std::vector<double>& direction, int* bounding = nullptr);

//! Shortens the direction of every vertex to `fraction` of the flip-free step of its own
//! triangles, repeatedly (up to 4 rounds), so that a triangle about to flip stops its own corners
//! instead of the whole step.
void limit_vertex_steps(const UnfoldingDomain& domain, double fraction, std::vector<double>& direction);

}  // namespace fa
