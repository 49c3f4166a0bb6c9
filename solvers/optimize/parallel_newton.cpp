#include "solvers/optimize/parallel_newton.hpp"

#include <cmath>

#include <Eigen/LU>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"

namespace fa {

void ParallelNewtonOptions::read(OptionReader& options) {
  sweeps.read(options);
  line_search.read(options);
  options.read("steps_per_sweep", steps_per_sweep);
  options.read("grain_size", grain_size);
  options.read_choice("local_hessian", gauss_newton, {{"exact", false}, {"gauss-newton", true}});
  if (steps_per_sweep < 1) throw ConfigError(options.where() + ": steps_per_sweep must be >= 1");
  if (grain_size < 1) throw ConfigError(options.where() + ": grain_size must be >= 1");
}

namespace {

// One damped Newton step of vertex v; returns whether v moved.
bool newton_step(UnfoldingDomain& domain, const UnfoldingObjective& objective, const UnfoldingObjective::Sums& global,
                 int v, const ParallelNewtonOptions& options) {
  const Vec2 start = domain.uv[v];
  const UnfoldingObjective::Sums before = objective.local(v, start);
  Vec2 gradient;
  Matrix2 hessian;
  objective.local_derivatives(v, global, before, gradient, hessian, options.gauss_newton);
  if (!gradient.allFinite() || gradient.squaredNorm() == 0.0) return false;
  Vec2 step = Vec2::Zero();
  const double det = hessian.determinant();
  if (hessian.allFinite() && det > 0.0 && hessian.trace() > 0.0) step = -hessian.inverse() * gradient;
  if (!step.allFinite() || step.dot(gradient) >= 0.0) {
    // No usable curvature: a gradient step as long as a tenth of the smallest incident edge.
    double shortest = std::numeric_limits<double>::infinity();
    for (int t : domain.vertex_triangles.row(v))
      for (int w : domain.triangles[t])
        if (w != v) shortest = std::min(shortest, (domain.uv[w] - domain.uv[v]).norm());
    step = -0.1 * shortest * gradient.normalized();
  }
  const double kernel = kernel_interval(domain, v, step).first;
  double t = std::min(1.0, options.line_search.kernel_fraction * kernel);
  if (!(t > 0.0)) return false;
  const double current = objective.moved_value(global, before, before);
  const double slope = gradient.dot(step);
  for (int k = 0; k <= options.line_search.backtracking_steps; ++k, t *= 0.5) {
    const double energy = objective.moved_value(global, before, objective.trial(v, start + t * step));
    if (energy <= current + 1e-4 * t * slope && energy < current) {
      domain.uv[v] = start + t * step;
      return true;
    }
  }
  return false;
}

}  // namespace

void parallel_newton_sweep(UnfoldingDomain& domain, const UnfoldingObjective& objective,
                           const ParallelNewtonOptions& options) {
  for (int step = 0; step < options.steps_per_sweep; ++step)
    for (const std::vector<int>& vertices : domain.colour_classes) {
      // The global sums matter only to ρ-scaled metrics; a fixed snapshot per class keeps the
      // moves independent of each other and of the schedule.
      const UnfoldingObjective::Sums global =
          objective.uses_global_scale() ? objective.sums() : UnfoldingObjective::Sums{};
      tbb::parallel_for(tbb::blocked_range<size_t>(0, vertices.size(), options.grain_size),
                        [&](const tbb::blocked_range<size_t>& range) {
                          for (size_t i = range.begin(); i != range.end(); ++i)
                            newton_step(domain, objective, global, vertices[i], options);
                        });
    }
}

void relax_vertices(UnfoldingDomain& domain, const UnfoldingObjective& objective, const std::vector<int>& vertices,
                    const ParallelNewtonOptions& options, int rounds) {
  for (int round = 0; round < rounds; ++round) {
    const UnfoldingObjective::Sums global =
        objective.uses_global_scale() ? objective.sums() : UnfoldingObjective::Sums{};
    for (int v : vertices) newton_step(domain, objective, global, v, options);
  }
}

OptimizationReport ParallelNewtonOptimizer::optimize(UnfoldingDomain& domain, const StretchMetric& metric,
                                                     std::uint64_t, Progress& progress) const {
  auto sweep = [&](int, const UnfoldingObjective& objective) { parallel_newton_sweep(domain, objective, options_); };
  return run_sweeps(domain, metric, options_.sweeps, sweep, "parallel-newton", progress);
}

}  // namespace fa
