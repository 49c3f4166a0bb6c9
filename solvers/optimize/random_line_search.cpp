#include "solvers/optimize/random_line_search.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "core/errors.hpp"

namespace fa {

void RandomLineSearchOptions::read(OptionReader& options) {
  sweeps.read(options);
  options.read("line_iterations", line_iterations);
  options.read("kernel_fraction", kernel_fraction);
  if (line_iterations < 1) throw ConfigError(options.where() + ": line_iterations must be >= 1");
  if (!(kernel_fraction > 0.0 && kernel_fraction < 1.0))
    throw ConfigError(options.where() + ": kernel_fraction must be in (0, 1)");
}

OptimizationReport RandomLineSearchOptimizer::optimize(UnfoldingDomain& domain, const StretchMetric& metric,
                                                       std::uint64_t seed, Progress& progress) const {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  auto sweep = [&](int, const UnfoldingObjective& objective) {
    UnfoldingObjective::Sums global = objective.sums();
    for (int v = 0; v < static_cast<int>(domain.uv.size()); ++v) {
      if (!domain.movable[v] || domain.vertex_triangles.row_size(v) == 0) continue;
      const double theta = angle(rng);
      const Vec2 d(std::cos(theta), std::sin(theta));
      auto [hi, lo] = kernel_interval(domain, v, d);
      // An unbounded side (never with the scaffold) is capped at the one-ring's size.
      double reach = 0.0;
      for (int t : domain.vertex_triangles.row(v))
        for (int w : domain.triangles[t]) reach = std::max(reach, (domain.uv[w] - domain.uv[v]).norm());
      hi = std::min(hi, 2.0 * reach) * options_.kernel_fraction;
      lo = std::max(lo, -2.0 * reach) * options_.kernel_fraction;
      const Vec2 start = domain.uv[v];
      const UnfoldingObjective::Sums before = objective.local(v, start);
      auto energy_at = [&](double t) { return objective.moved_value(global, before, objective.trial(v, start + t * d)); };
      const double current = objective.value(global);
      double a = lo, b = hi;
      double x1 = b - golden * (b - a), x2 = a + golden * (b - a);
      double f1 = energy_at(x1), f2 = energy_at(x2);
      for (int i = 0; i < options_.line_iterations; ++i) {
        if (f1 <= f2) {
          b = x2;
          x2 = x1;
          f2 = f1;
          x1 = b - golden * (b - a);
          f1 = energy_at(x1);
        } else {
          a = x1;
          x1 = x2;
          f1 = f2;
          x2 = a + golden * (b - a);
          f2 = energy_at(x2);
        }
      }
      const double best_t = f1 <= f2 ? x1 : x2;
      const double best = std::min(f1, f2);
      if (!(best < current)) continue;
      const UnfoldingObjective::Sums after = objective.local(v, start + best_t * d);
      domain.uv[v] = start + best_t * d;
      global = global.moved(before, after);
    }
  };
  return run_sweeps(domain, metric, options_.sweeps, sweep, "random-line-search", progress);
}

}  // namespace fa
