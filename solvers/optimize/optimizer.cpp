#include "solvers/optimize/optimizer.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace fa {

void SweepOptions::read(OptionReader& options) {
  options.read("max_sweeps", max_sweeps);
  options.read("tolerance", tolerance);
  if (max_sweeps < 0) throw ConfigError(options.where() + ": max_sweeps must be >= 0");
  if (!(tolerance >= 0.0)) throw ConfigError(options.where() + ": tolerance must be >= 0");
}

void LineSearchOptions::read(OptionReader& options) {
  options.read("kernel_fraction", kernel_fraction);
  options.read("backtracking_steps", backtracking_steps);
  if (!(kernel_fraction > 0.0 && kernel_fraction < 1.0))
    throw ConfigError(options.where() + ": kernel_fraction must be in (0, 1)");
  if (backtracking_steps < 0) throw ConfigError(options.where() + ": backtracking_steps must be >= 0");
}

namespace {

// Optimizer::begin's default: the whole optimization in finish().
class DeferredOptimization : public PendingOptimization {
 public:
  DeferredOptimization(const Optimizer& optimizer, UnfoldingDomain& domain, const StretchMetric& metric,
                       std::uint64_t seed)
      : optimizer_(optimizer), domain_(domain), metric_(metric), seed_(seed) {}
  double expected_cost() const override { return domain_.num_chart_triangles; }
  OptimizationReport finish(Progress& progress) override { return optimizer_.optimize(domain_, metric_, seed_, progress); }

 private:
  const Optimizer& optimizer_;
  UnfoldingDomain& domain_;
  const StretchMetric& metric_;
  std::uint64_t seed_;
};

}  // namespace

std::unique_ptr<PendingOptimization> Optimizer::begin(UnfoldingDomain& domain, const StretchMetric& metric,
                                                      std::uint64_t seed, Progress&) const {
  return std::make_unique<DeferredOptimization>(*this, domain, metric, seed);
}

nlohmann::json OptimizationReport::to_json() const {
  return {{"sweeps", sweeps}, {"initial_energy", initial_energy}, {"final_energy", final_energy}};
}

OptimizationReport run_sweeps(UnfoldingDomain& domain, const StretchMetric& metric, const SweepOptions& options,
                              const std::function<void(int, const UnfoldingObjective&)>& sweep, const std::string& stage,
                              Progress& progress, double initial_energy, const CutStepRule& cut_steps) {
  const UnfoldingObjective objective(domain, metric);
  OptimizationReport report;
  report.initial_energy = report.final_energy = std::isnan(initial_energy) ? objective.total() : initial_energy;
  if (!std::isfinite(report.initial_energy))
    throw SolverError("chart '" + domain.chart_name + "': the map to optimize has a flipped triangle");
  const double floor = 1e-14 * domain.surface_area;
  int retried = 0;  // sweeps in a row that went on only because their step was cut short
  for (int s = 0; s < options.max_sweeps; ++s) {
    sweep(s, objective);
    retriangulate_scaffold(domain);
    const double energy = objective.total();
    if (!std::isfinite(energy))
      throw SolverError("chart '" + domain.chart_name + "': optimizer '" + stage + "' produced a flipped triangle");
    const double decrease = report.final_energy - energy;
    report.final_energy = energy;
    report.sweeps = s + 1;
    progress.report(stage, static_cast<double>(s + 1) / options.max_sweeps);
    if (decrease <= floor) break;
    if (decrease > options.tolerance * (energy + decrease)) {
      retried = 0;
      continue;
    }
    if (!cut_steps.model_decrease_left || retried >= cut_steps.retries ||
        !(cut_steps.model_decrease_left() > options.tolerance * energy))
      break;
    ++retried;
  }
  return report;
}

std::pair<double, double> kernel_interval(const UnfoldingDomain& domain, int v, const Vec2& d) {
  double hi = std::numeric_limits<double>::infinity(), lo = -hi;
  const Vec2 p = domain.uv[v];
  for (int t : domain.vertex_triangles.row(v)) {
    const Face& f = domain.triangles[t];
    const int k = corner_of(f, v);
    const Vec2 b = domain.uv[f[(k + 1) % 3]] - p, c = domain.uv[f[(k + 2) % 3]] - p;
    // Twice the signed area with v at p + t·d is f0 + slope·t.
    const double f0 = b.x() * c.y() - b.y() * c.x();
    const Vec2 w = c - b;
    const double slope = -(d.x() * w.y() - d.y() * w.x());
    if (slope < 0.0) hi = std::min(hi, f0 / -slope);
    if (slope > 0.0) lo = std::max(lo, -f0 / slope);
  }
  return {std::max(0.0, hi), std::min(0.0, lo)};
}

}  // namespace fa
