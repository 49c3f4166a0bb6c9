#include "solvers/optimize/projected_newton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Core>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include "core/errors.hpp"
#include "metrics/symmetric_dirichlet.hpp"
#include "solvers/optimize/newton_system.hpp"
#include "solvers/optimize/parallel_newton.hpp"
#include "solvers/optimize/projected_hessian.hpp"
#include "solvers/unfold/scaffold_barrier.hpp"
#include "solvers/unfold/scaffold_contact.hpp"

namespace fa {

void ProjectedNewtonOptions::read(OptionReader& options) {
  sweeps.read(options);
  line_search.read(options);
  options.read("scaffold_weight", scaffold_weight);
  options.read("extrapolation_armijo", extrapolation_armijo);
  options.read_choice("eigenvalue_filter", eigenvalue_filter,
                      {{"clamp", FilterRule::Clamp}, {"absolute", FilterRule::Absolute}, {"adaptive", FilterRule::Adaptive}});
  options.read("adaptive_filter_ratio", adaptive_filter_ratio);
  if (!(adaptive_filter_ratio > 0.0 && adaptive_filter_ratio < 1.0))
    throw ConfigError(options.where() + ": adaptive_filter_ratio must be in (0, 1)");
  options.read("supernodal_min_unknowns", newton_solve.supernodal_min_unknowns);
  options.read_choice("supernodal_ordering", newton_solve.ordering,
                      {{"nested-dissection", FillOrdering::NestedDissection},
                       {"metis", FillOrdering::Metis},
                       {"amd", FillOrdering::Amd},
                       {"automatic", FillOrdering::Automatic}});
  options.read("supernodal_ordering_min_unknowns", newton_solve.ordering_min_unknowns);
  if (newton_solve.ordering_min_unknowns < 0)
    throw ConfigError(options.where() + ": supernodal_ordering_min_unknowns must be >= 0");
  options.read("supernode_relaxation", newton_solve.supernode_relaxation);
  options.read("reorder_fill_growth", newton_solve.reorder_fill_growth);
  if (!(newton_solve.supernode_relaxation >= 1.0 && newton_solve.supernode_relaxation <= 4.0))
    throw ConfigError(options.where() + ": supernode_relaxation must be in [1, 4]");
  if (!(newton_solve.reorder_fill_growth >= 1.0))
    throw ConfigError(options.where() + ": reorder_fill_growth must be >= 1");
  options.read("pattern_rebuild_fraction", pattern_rebuild_fraction);
  options.read("vertex_step_limits_below", vertex_step_limits_below);
  options.read("scaffold_slides", scaffold_slides);
  options.read("contact_thinness", contact.max_thinness);
  options.read("contact_closing", contact.max_closing);
  if (scaffold_slides < 0) throw ConfigError(options.where() + ": scaffold_slides must be >= 0");
  if (!(contact.max_thinness >= 0.0 && contact.max_thinness < 1.0))
    throw ConfigError(options.where() + ": contact_thinness must be in [0, 1)");
  if (!(contact.max_closing > 0.0 && contact.max_closing < 1.0))
    throw ConfigError(options.where() + ": contact_closing must be in (0, 1)");
  if (!(vertex_step_limits_below >= 0.0))
    throw ConfigError(options.where() + ": vertex_step_limits_below must be >= 0");
  options.read("coarse_to_fine_min_triangles", coarse_to_fine.min_triangles);
  options.read("coarsening", coarse_to_fine.coarsening);
  options.read("prolongation_local_sweeps", coarse_to_fine.local_sweeps);
  options.read("prolongation_repair_rings", coarse_to_fine.repair_rings);
  options.read("prolongation_arap_iterations", coarse_to_fine.arap_iterations);
  options.read("prolongation_outlier_factor", coarse_to_fine.outliers.factor);
  options.read("prolongation_outlier_rounds", coarse_to_fine.outliers.rounds);
  if (!(coarse_to_fine.outliers.factor > 1.0))
    throw ConfigError(options.where() + ": prolongation_outlier_factor must be > 1");
  if (coarse_to_fine.outliers.rounds < 0)
    throw ConfigError(options.where() + ": prolongation_outlier_rounds must be >= 0");
  options.read("large_chart_triangles", coarse_to_fine.large.min_triangles);
  options.read("large_chart_capped_triangles", coarse_to_fine.large.capped_triangles);
  options.read("large_chart_sweeps", coarse_to_fine.large.max_sweeps);
  options.read("large_chart_outlier_rounds", coarse_to_fine.large.outlier_rounds);
  options.read("large_chart_outlier_passes", coarse_to_fine.large.outlier_passes);
  options.read("large_chart_outlier_pass_gain", coarse_to_fine.large.outlier_pass_gain);
  options.read("large_chart_start_ratio", coarse_to_fine.large.max_start_ratio);
  options.read("large_chart_nested_levels", coarse_to_fine.large.nested_levels);
  options.read("large_chart_tolerance", coarse_to_fine.large.tolerance);
  options.read_choice("large_chart_local_hessian", coarse_to_fine.large.local_gauss_newton,
                      {{"exact", false}, {"gauss-newton", true}});
  if (!(coarse_to_fine.large.max_start_ratio >= 1.0))
    throw ConfigError(options.where() + ": large_chart_start_ratio must be >= 1");
  if (coarse_to_fine.large.min_triangles < 0) throw ConfigError(options.where() + ": large_chart_triangles must be >= 0");
  if (coarse_to_fine.large.max_sweeps < 0) throw ConfigError(options.where() + ": large_chart_sweeps must be >= 0");
  if (!(coarse_to_fine.large.tolerance >= 0.0))
    throw ConfigError(options.where() + ": large_chart_tolerance must be >= 0");
  if (coarse_to_fine.large.capped_triangles < 0)
    throw ConfigError(options.where() + ": large_chart_capped_triangles must be >= 0");
  if (coarse_to_fine.large.outlier_rounds < 0)
    throw ConfigError(options.where() + ": large_chart_outlier_rounds must be >= 0");
  if (coarse_to_fine.large.outlier_passes < 0)
    throw ConfigError(options.where() + ": large_chart_outlier_passes must be >= 0");
  if (!(coarse_to_fine.large.outlier_pass_gain > 0.0 && coarse_to_fine.large.outlier_pass_gain < 1.0))
    throw ConfigError(options.where() + ": large_chart_outlier_pass_gain must be in (0, 1)");
  options.read("cut_step_retries", cut_step_retries);
  if (cut_step_retries < 0) throw ConfigError(options.where() + ": cut_step_retries must be >= 0");
  options.read_choice("prolongation", coarse_to_fine.prolongation,
                      {{"affine", ProlongationKind::Affine}, {"mean-value", ProlongationKind::MeanValue}});
  options.read_choice("coarse_level", coarse_to_fine.level,
                      {{"edge-collapse", CoarseLevelKind::EdgeCollapse}, {"delaunay", CoarseLevelKind::Delaunay}});
  if (!(coarse_to_fine.coarsening > 1.0)) throw ConfigError(options.where() + ": coarsening must be > 1");
  if (coarse_to_fine.local_sweeps < 0) throw ConfigError(options.where() + ": prolongation_local_sweeps must be >= 0");
  if (coarse_to_fine.arap_iterations < 0)
    throw ConfigError(options.where() + ": prolongation_arap_iterations must be >= 0");
  if (coarse_to_fine.repair_rings < 0) throw ConfigError(options.where() + ": prolongation_repair_rings must be >= 0");
  if (!(pattern_rebuild_fraction >= 0.0)) throw ConfigError(options.where() + ": pattern_rebuild_fraction must be >= 0");
  if (!(scaffold_weight >= 0.0)) throw ConfigError(options.where() + ": scaffold_weight must be >= 0");
  if (!(extrapolation_armijo > 0.0 && extrapolation_armijo < 1.0))
    throw ConfigError(options.where() + ": extrapolation_armijo must be in (0, 1)");
}

namespace {

// The largest t ≥ 0 that keeps triangle f positively oriented when its corners move by
// t·direction (+inf if it never flips).
double triangle_flip_free_step(const UnfoldingDomain& domain, const Face& f, const std::vector<double>& direction) {
  const Vec2 a = domain.uv[f[0]], b = domain.uv[f[1]], c = domain.uv[f[2]];
  const Vec2 da(direction[2 * f[0]], direction[2 * f[0] + 1]), db(direction[2 * f[1]], direction[2 * f[1] + 1]),
      dc(direction[2 * f[2]], direction[2 * f[2] + 1]);
  const Vec2 e1 = b - a, e2 = c - a, d1 = db - da, d2 = dc - da;
  auto cross = [](const Vec2& x, const Vec2& y) { return x.x() * y.y() - x.y() * y.x(); };
  // Twice the area along the step: c0 + c1 t + c2 t²; the first positive root bounds t.
  const double c0 = cross(e1, e2), c1 = cross(e1, d2) + cross(d1, e2), c2 = cross(d1, d2);
  double root = std::numeric_limits<double>::infinity();
  if (std::abs(c2) <= 1e-14 * (std::abs(c1) + std::abs(c0))) {
    if (c1 < 0.0) root = -c0 / c1;
  } else {
    const double discriminant = c1 * c1 - 4.0 * c0 * c2;
    if (discriminant >= 0.0) {
      const double s = std::sqrt(discriminant);
      // Numerically stable roots.
      const double q = -0.5 * (c1 + (c1 >= 0.0 ? s : -s));
      for (double r : {q / c2, q != 0.0 ? c0 / q : std::numeric_limits<double>::infinity()})
        if (r > 0.0) root = std::min(root, r);
    }
  }
  return root;
}

}  // namespace

double flip_free_step(const UnfoldingDomain& domain, const std::vector<double>& direction, int* bounding) {
  double step = std::numeric_limits<double>::infinity();
  if (bounding) *bounding = -1;
  for (int t = 0; t < static_cast<int>(domain.triangles.size()); ++t) {
    const double bound = triangle_flip_free_step(domain, domain.triangles[t], direction);
    if (bound < step) {
      step = bound;
      if (bounding) *bounding = t;
    }
  }
  return step;
}

void limit_vertex_steps(const UnfoldingDomain& domain, double fraction, std::vector<double>& direction) {
  const int num_triangles = static_cast<int>(domain.triangles.size());
  std::vector<double> bound(num_triangles);
  for (int round = 0; round < 4; ++round) {
    tbb::parallel_for(0, num_triangles,
                      [&](int t) { bound[t] = triangle_flip_free_step(domain, domain.triangles[t], direction); });
    bool limited = false;
    for (int v = 0; v < static_cast<int>(domain.uv.size()); ++v) {
      double factor = 1.0;
      for (int t : domain.vertex_triangles.row(v)) factor = std::min(factor, fraction * bound[t]);
      if (factor < 1.0) {
        direction[2 * v] *= factor;
        direction[2 * v + 1] *= factor;
        limited = true;
      }
    }
    if (!limited) return;
  }
}

namespace {

// Each pass picks its outliers against the chart's mean energy, which a few nearly degenerate
// triangles dominate at first: a pass mends those, and the next one, against a lower mean, the
// strained ones around them.
void relax_outliers_in_passes(UnfoldingDomain& domain, const UnfoldingObjective& objective,
                              const OutlierRelaxationOptions& outliers, const LargeChartOptions& large) {
  double energy = objective.total();
  for (int pass = 0; pass < large.outlier_passes; ++pass) {
    if (relax_outlier_triangles(domain, objective, outliers) == 0) return;
    retriangulate_scaffold(domain);
    const double after = objective.total();
    if (!(after < (1.0 - large.outlier_pass_gain) * energy)) return;
    energy = after;
  }
}

}  // namespace

std::optional<ProjectedNewtonOptimizer::CoarseStart> ProjectedNewtonOptimizer::start_from_coarse_level(
    UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t seed, double& energy,
    Progress& progress) const {
  std::optional<CoarseLevel> coarse = make_coarse_level(domain, options_.coarse_to_fine);
  if (!coarse) return std::nullopt;
  // The caller hears of every coarse sweep (and may cancel there), at the fine stage's start.
  Progress coarse_progress([&](std::string_view, double) { progress.report("projected-newton", 0.0); });
  // A large chart's coarse level that is not large itself (and so would be carried over by the
  // mean-value prolongation) starts from its restriction of the initial map, unless nested levels
  // are asked for (LargeChartOptions::nested_levels).
  ProjectedNewtonOptions coarse_options = options_;
  if (is_large_chart(domain) && !is_large_chart(coarse->domain) && !options_.coarse_to_fine.large.nested_levels)
    coarse_options.coarse_to_fine.min_triangles = 0;
  // A coarse level that is a large chart itself (40k triangles under kitten x16's 408k chart) keeps
  // the optimizer's tolerance: its optimum is the fine level's start, and stopped at the large
  // charts' looser one it left that chart's start outside the cap's guard (25 full iterations,
  // 89 s, where it had taken 5).
  coarse_options.coarse_to_fine.large.tolerance = 0.0;
  const double coarse_optimum =
      ProjectedNewtonOptimizer(coarse_options).optimize(coarse->domain, metric, seed, coarse_progress).final_energy;
  const std::vector<Vec2> initial = domain.uv;
  CoarseToFineOptions prolongation = options_.coarse_to_fine;
  std::optional<UnfoldingDomain> before_affine;
  if (is_large_chart(domain)) {
    prolongation.prolongation = ProlongationKind::Affine;
    prolongation.outliers.rounds = prolongation.large.outlier_rounds;
    // Its fallback below must start from this very domain, scaffold included, to give the chart
    // the atlas it gets without the large charts' treatment: rebuilt at the same UVs, the scaffold
    // can come out otherwise and send the iterations down another path (kitten ×4's chart 2
    // ended 28 % higher).
    before_affine = domain;
  }
  progress.report("projected-newton", 0.0);
  bool better = prolong(*coarse, domain, metric, prolongation);
  if (!better && prolongation.prolongation == ProlongationKind::Affine) {
    prolongation.prolongation = ProlongationKind::MeanValue;  // where untangle() could not mend the flips
    prolongation.outliers = options_.coarse_to_fine.outliers;  // a large chart's too: as below its size
    if (before_affine) {
      domain = std::move(*before_affine);
    } else {
      domain.uv = initial;
      retriangulate_scaffold(domain);
    }
    better = prolong(*coarse, domain, metric, prolongation);
  }
  if (better) {
    try {
      retriangulate_scaffold(domain);  // throws if the carried-over boundary crosses itself
      const UnfoldingObjective objective(domain, metric);
      if (prolongation.prolongation == ProlongationKind::MeanValue)
        relax_inside_by_arap(domain, objective, prolongation.arap_iterations, prolongation.repair_rings);
      if (is_capped_size(domain) && prolongation.prolongation == ProlongationKind::Affine)
        relax_outliers_in_passes(domain, objective, prolongation.outliers, prolongation.large);
      ParallelNewtonOptions local;
      local.gauss_newton = is_large_chart(domain) && prolongation.large.local_gauss_newton;
      for (int s = 0; s < prolongation.local_sweeps; ++s) {
        progress.report("projected-newton", 0.0);
        parallel_newton_sweep(domain, objective, local);
        retriangulate_scaffold(domain);
      }
      if (relax_outlier_triangles(domain, objective, prolongation.outliers) > 0)
        retriangulate_scaffold(domain);
      const double coarse_energy = objective.total();  // +inf if any triangle is flipped
      better = coarse_energy < energy;
      if (better) energy = coarse_energy;
    } catch (const SolverError&) {
      better = false;
    }
  }
  if (!better) {
    domain.uv = initial;
    retriangulate_scaffold(domain);
    return std::nullopt;
  }
  return CoarseStart{prolongation.prolongation, coarse_optimum};
}

bool ProjectedNewtonOptimizer::is_large_chart(const UnfoldingDomain& domain) const {
  const LargeChartOptions& large = options_.coarse_to_fine.large;
  return large.min_triangles > 0 && domain.num_chart_triangles >= large.min_triangles;
}

bool ProjectedNewtonOptimizer::is_capped_size(const UnfoldingDomain& domain) const {
  return is_large_chart(domain) &&
         domain.num_chart_triangles >= options_.coarse_to_fine.large.capped_triangles;
}

// A chart whose start is made: its iterations, capped or not, are left.
class ProjectedNewtonOptimizer::Pending : public PendingOptimization {
 public:
  Pending(const ProjectedNewtonOptimizer& optimizer, UnfoldingDomain& domain, const StretchMetric& metric,
          SweepOptions sweeps, int expected_iterations, double initial_energy, double energy)
      : optimizer_(optimizer), domain_(domain), metric_(metric), sweeps_(sweeps),
        expected_iterations_(expected_iterations), initial_energy_(initial_energy), energy_(energy) {}
  double expected_cost() const override {
    return static_cast<double>(domain_.num_chart_triangles) * expected_iterations_;
  }
  OptimizationReport finish(Progress& progress) override {
    OptimizationReport report = optimizer_.iterate(domain_, metric_, sweeps_, energy_, progress);
    report.initial_energy = initial_energy_;
    return report;
  }

 private:
  const ProjectedNewtonOptimizer& optimizer_;
  UnfoldingDomain& domain_;
  const StretchMetric& metric_;
  SweepOptions sweeps_;
  int expected_iterations_;
  double initial_energy_, energy_;
};

std::unique_ptr<PendingOptimization> ProjectedNewtonOptimizer::begin(UnfoldingDomain& domain,
                                                                     const StretchMetric& metric,
                                                                     std::uint64_t seed, Progress& progress) const {
  const UnfoldingObjective objective(domain, metric);
  const double initial_energy = objective.total();
  double energy = initial_energy;
  std::optional<CoarseStart> prolonged;
  if (std::isfinite(energy)) prolonged = start_from_coarse_level(domain, metric, seed, energy, progress);
  SweepOptions sweeps = options_.sweeps;
  // Only where the start kept the coarse optimum's quality: the mean-value prolongation, the
  // affine one's fallback, starts too far away for a few iterations, and so does an affine map
  // strained away from its folds.
  const LargeChartOptions& large = options_.coarse_to_fine.large;
  const bool capped = prolonged && prolonged->kind == ProlongationKind::Affine && is_capped_size(domain) &&
                      energy <= large.max_start_ratio * prolonged->coarse_optimum;
  if (capped) sweeps.max_sweeps = std::min(sweeps.max_sweeps, large.max_sweeps);
  if (is_large_chart(domain)) sweeps.tolerance = std::max(sweeps.tolerance, large.tolerance);
  // Uncapped, the iterations took 12-46 on dragon x4's charts, 32 on kitten x4's 105k-triangle
  // chart and 74 on kitten x16's 408k one: counted as 30.
  const int expected_iterations = capped ? sweeps.max_sweeps : std::min(sweeps.max_sweeps, 30);
  return std::make_unique<Pending>(*this, domain, metric, sweeps, expected_iterations, initial_energy, energy);
}

OptimizationReport ProjectedNewtonOptimizer::optimize(UnfoldingDomain& domain, const StretchMetric& metric,
                                                      std::uint64_t seed, Progress& progress) const {
  return begin(domain, metric, seed, progress)->finish(progress);
}

OptimizationReport ProjectedNewtonOptimizer::iterate(UnfoldingDomain& domain, const StretchMetric& metric,
                                                     const SweepOptions& sweeps, double energy,
                                                     Progress& progress) const {
  const SymmetricDirichletMetric barrier;
  NewtonSystem system(options_.newton_solve);
  std::vector<Matrix6> blocks;
  std::vector<double> gradient, direction, area_gradient;
  std::vector<Vec2> start;
  double model_decrease_left = 0.0;  // of the last iteration's step (see cut_step_retries)
  EigenvalueFilter filter =
      options_.eigenvalue_filter == FilterRule::Absolute ? EigenvalueFilter::Absolute : EigenvalueFilter::Clamp;
  auto iteration = [&](int, const UnfoldingObjective& objective) {
    model_decrease_left = 0.0;
    const int num_uv = static_cast<int>(domain.uv.size());
    std::vector<int> variable(num_uv, -1);
    int count = 0;
    for (int v = 0; v < num_uv; ++v)
      if (domain.movable[v] && domain.vertex_triangles.row_size(v) > 0) variable[v] = count++;
    if (count == 0) return;
    // Measured at the chart's 3D area, the objective does not change when the whole layout is
    // scaled: put the layout at that size (λ = 1), where the objective's Hessian is the sum of the
    // triangles' Hessians but for λ's dependence on the boundary, which the step accounts for by
    // keeping the UV area fixed to first order (below).
    if (objective.uses_global_scale()) {
      start = domain.uv;
      if (!(objective.scale_to_surface_area(domain.uv) > 0.0)) return;
    }
    double chart_energy = objective.gradient(gradient);
    if (!std::isfinite(chart_energy) && objective.uses_global_scale()) {
      // Rounding the scaled coordinates flipped a nearly degenerate triangle: this step starts
      // from the layout at its own size. Its triangles' Hessians are then those of another scale,
      // still positive semi-definite, so the step still descends. Ending the iterations here
      // instead stopped bunny_nonmanifold's largest chart after 23 iterations, 7 % above where
      // it now ends after 32 (and one chart each of dragon, moebius and rabbit_quads_open).
      domain.uv = start;
      chart_energy = objective.gradient(gradient);
    }
    if (!std::isfinite(chart_energy)) return;
    std::vector<SurfaceTriangle> rest = scaffold_rest_shapes(domain);
    const double weight = scaffold_barrier_weight(options_.scaffold_weight, chart_energy, domain);

    const int num_triangles = static_cast<int>(domain.triangles.size());
    blocks.resize(num_triangles);
    // The pattern and its symbolic analysis need the scaffold's connectivity only: on a thread of
    // their own beside the blocks (on a chart that runs alone they are otherwise the serial part
    // of the assembly). Each computes what it would in sequence, so the step is the same.
    tbb::task_group pattern;
    pattern.run([&] {
      system.prepare(domain, variable, 2 * count, options_.pattern_rebuild_fraction);
      system.analyze();  // a failure is met again, and reported, by solve()
    });
    tbb::parallel_for(0, num_triangles, [&](int t) {
      const Face& f = domain.triangles[t];
      const UVTriangle uv = {domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]};
      if (domain.is_chart_triangle(t))
        blocks[t] = projected_triangle_hessian(metric, domain.surface[t], uv, filter);
      else
        blocks[t] = weight * projected_triangle_hessian(barrier, rest[t - domain.num_chart_triangles], uv, filter);
    });
    pattern.wait();
    system.assemble(blocks);
    double mean_diagonal = 0.0;
    for (int i = 0; i < 2 * count; ++i) mean_diagonal += system.diagonal(i);
    mean_diagonal = mean_diagonal > 0.0 ? mean_diagonal / (2 * count) : 1.0;
    // A tiny ridge keeps the system definite where the energy is flat.
    for (int i = 0; i < 2 * count; ++i) system.diagonal(i) += 1e-9 * mean_diagonal;
    // With the layout measured at its 3D area the step keeps the UV area fixed to first order (the
    // Newton step of "minimize at the fixed UV area": the step minus the multiple of H⁻¹∇A that
    // makes ∇A·step = 0), so H⁻¹∇A is solved for in the same pass over the factor as the step.
    // The plain step would grow the compressed regions as if the others did not shrink.
    const bool keep_area = objective.uses_global_scale();
    if (keep_area) objective.uv_area_gradient(area_gradient);
    Eigen::MatrixXd rhs_columns(2 * count, keep_area ? 2 : 1), solution;
    for (int v = 0; v < num_uv; ++v)
      if (variable[v] >= 0)
        for (int i = 0; i < 2; ++i) {
          rhs_columns(2 * variable[v] + i, 0) = -gradient[2 * v + i];
          if (keep_area) rhs_columns(2 * variable[v] + i, 1) = area_gradient[2 * v + i];
        }
    const Eigen::VectorXd rhs = rhs_columns.col(0);
    const bool solved = system.solve(rhs_columns, solution);
    Eigen::VectorXd step = solved ? Eigen::VectorXd(solution.col(0)) : Eigen::VectorXd();
    if (solved && keep_area && solution.col(1).allFinite()) {
      const double curvature = rhs_columns.col(1).dot(solution.col(1));
      if (curvature > 0.0) step -= (rhs_columns.col(1).dot(step) / curvature) * solution.col(1);
    }
    if (!solved || !step.allFinite() || step.dot(rhs) <= 0.0) step = rhs / mean_diagonal;
    direction.assign(2 * num_uv, 0.0);
    for (int v = 0; v < num_uv; ++v)
      if (variable[v] >= 0) {
        direction[2 * v] = step[2 * variable[v]];
        direction[2 * v + 1] = step[2 * variable[v] + 1];
      }
    // Chart energy + barrier where the scaffold's rest shapes were taken.
    auto with_barrier_at_rest = [&](double chart) { return chart + scaffold_barrier_at_rest(rest, weight); };
    auto slope_along = [&](const std::vector<double>& d) {
      double sum = 0.0;
      for (int v = 0; v < num_uv; ++v) sum += gradient[2 * v] * d[2 * v] + gradient[2 * v + 1] * d[2 * v + 1];
      return sum;
    };
    const double energy = with_barrier_at_rest(chart_energy);
    double slope = -step.dot(rhs);
    if (options_.contact.max_thinness > 0.0) {
      // Parts of the boundary in contact may slide along each other but close only a fraction of
      // their gap: the Newton step knows nothing of the scaffold between them.
      std::vector<double> sliding = direction;
      if (limit_contact_closing(domain, options_.contact, sliding) > 0) {
        const double sliding_slope = slope_along(sliding);
        if (sliding_slope < 0.0) {
          direction.swap(sliding);
          slope = sliding_slope;
        }
      }
    }
    double flip_limit = options_.line_search.kernel_fraction * flip_free_step(domain, direction);
    if (flip_limit < options_.vertex_step_limits_below) {
      // A few triangles about to flip bound the whole step to a small fraction: let them stop
      // their own corners only, when that is still a descent direction that goes farther.
      std::vector<double> limited = direction;
      limit_vertex_steps(domain, options_.line_search.kernel_fraction, limited);
      const double limited_slope = slope_along(limited);
      const double limited_flip = options_.line_search.kernel_fraction * flip_free_step(domain, limited);
      if (limited_slope < 0.0 && limited_flip > flip_limit) {
        direction.swap(limited);
        slope = limited_slope;
        flip_limit = limited_flip;
      }
    }
    start = domain.uv;
    auto place = [&](double t) {
      for (int v = 0; v < num_uv; ++v)
        if (variable[v] >= 0) domain.uv[v] = start[v] + t * Vec2(direction[2 * v], direction[2 * v + 1]);
    };
    // The combined energy at start + t·direction, +inf where the chart energy does not fall.
    double reference = chart_energy;  // the chart energy where the piece of the step starts
    auto trial = [&](double t) {
      place(t);
      const double chart_trial = objective.total();
      if (!(chart_trial < reference)) return std::numeric_limits<double>::infinity();
      return chart_trial + scaffold_barrier(domain, rest, weight);
    };
    // Backtracking from t until Armijo holds against `from` and `along`; the step taken, or 0 with
    // the map back at start.
    auto backtrack = [&](double t, double from, double along, double& value) {
      value = trial(t);
      for (int k = 0; k < options_.line_search.backtracking_steps && !(value <= from + 1e-4 * t * along); ++k)
        value = trial(t *= 0.5);
      if (value <= from + 1e-4 * t * along) return t;
      domain.uv = start;
      return 0.0;
    };
    double value = 0.0;
    double t = backtrack(std::min(1.0, flip_limit), energy, slope, value);
    if (t == 0.0) return;
    // A full Newton step that still lowers the energy steeply (Armijo with a large fraction) is
    // often far too short: power-law energies such as Green-Lagrange on a strongly compressed
    // triangle (E ~ σ⁻⁴) gain only 1.2× in scale per Newton step. Keep doubling while that pays.
    if (t == 1.0 && value <= energy + options_.extrapolation_armijo * slope) {
      while (2.0 * t <= flip_limit) {
        const double longer = trial(2.0 * t);
        if (!(longer < value)) {
          place(t);  // back to the best step
          break;
        }
        t *= 2.0;
        value = longer;
      }
    }
    // The quadratic model along the Newton direction, E + slope·(t − t²/2), still promises
    // −slope·(1 − t)²/2 beyond a step cut short at t (by a flip bound or backtracking).
    if (t < 1.0) model_decrease_left = -slope * (1.0 - t) * (1.0 - t) / 2.0;
    if (options_.eigenvalue_filter == FilterRule::Adaptive) {
      // The same model promises no decrease at t ≥ 2 (an extrapolated step): trusted there.
      const double predicted = -slope * (t - t * t / 2.0);
      const bool trusted = !(predicted > 0.0) || energy - value >= options_.adaptive_filter_ratio * predicted;
      filter = trusted ? EigenvalueFilter::Clamp : EigenvalueFilter::Absolute;
    }
    slide_through_scaffold(domain, direction, t, flip_limit, options_.scaffold_slides,
                           options_.line_search.kernel_fraction, [&](double limit) {
      // The line search above from the current map, its scaffold rebuilt: the barrier at the
      // new scaffold's shapes, Armijo with the slope there.
      start = domain.uv;
      rest = scaffold_rest_shapes(domain);
      reference = objective.gradient(gradient);
      const double piece_slope = slope_along(direction);
      if (!(piece_slope < 0.0)) return 0.0;
      double piece_value = 0.0;
      return backtrack(limit, with_barrier_at_rest(reference), piece_slope, piece_value);
    });
  };
  return run_sweeps(domain, metric, sweeps, iteration, "projected-newton", progress, energy,
                    {[&] { return model_decrease_left; }, options_.cut_step_retries});
}

}  // namespace fa
