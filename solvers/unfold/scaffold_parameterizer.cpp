#include "solvers/unfold/scaffold_parameterizer.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "metrics/register.hpp"
#include "solvers/unfold/arap.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/unfold/lscm.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/unfolding_domain.hpp"

namespace fa {

ScaffoldParameterizer::ScaffoldParameterizer(ScaffoldParameterizerOptions options,
                                             std::unique_ptr<StretchMetric> metric,
                                             std::unique_ptr<Optimizer> optimizer)
    : options_(std::move(options)), metric_(std::move(metric)), optimizer_(std::move(optimizer)) {}

std::unique_ptr<Parameterizer> ScaffoldParameterizer::from_options(OptionReader& options) {
  register_metrics();
  register_solvers();
  ScaffoldParameterizerOptions parsed;
  options.read("metric", parsed.metric);
  options.read("initializer", parsed.initializer);
  options.read("arap_iterations", parsed.arap.iterations);
  if (parsed.arap.iterations < 0) throw ConfigError(options.where() + ": arap_iterations must be >= 0");
  options.read("scaffold", parsed.scaffold.enabled);
  options.read("trapped_filler_thinness", parsed.scaffold.trapped_filler_thinness);
  if (!(parsed.scaffold.trapped_filler_thinness >= 0.0 && parsed.scaffold.trapped_filler_thinness < 0.5))
    throw ConfigError(options.where() + ": trapped_filler_thinness must be in [0, 0.5)");
  options.read_choice("scale", parsed.scale,
                      {{"surface-area", UnfoldingScale::SurfaceArea}, {"absolute", UnfoldingScale::Absolute}});
  if (parsed.initializer != "floater" && parsed.initializer != "lscm" && parsed.initializer != "arap")
    throw ConfigError(options.where() + ": initializer must be 'floater', 'lscm' or 'arap', not '" +
                      parsed.initializer + "'");
  auto metric = StretchMetricRegistry::instance().create(YAML::Node(parsed.metric), "stretch metric");
  if (parsed.scale == UnfoldingScale::Absolute && metric->needs_global_scale())
    throw ConfigError(options.where() + ": metric '" + parsed.metric + "' has no minimum at the absolute scale; use scale: surface-area");
  if (parsed.scale == UnfoldingScale::SurfaceArea && !metric->scale_terms(Matrix2::Identity()))
    throw ConfigError(options.where() + ": metric '" + parsed.metric + "' cannot be measured at a chart's 3D area; use scale: absolute");
  YAML::Node optimizer_node = options.child("optimizer");
  if (!optimizer_node) optimizer_node = YAML::Node("parallel-newton");
  auto optimizer = OptimizerRegistry::instance().create(optimizer_node, "optimizer");
  return std::make_unique<ScaffoldParameterizer>(parsed, std::move(metric), std::move(optimizer));
}

std::vector<Vec2> ScaffoldParameterizer::initial_map(const Chart& chart, const std::string& chart_name,
                                                    std::string& used) const {
  used = "floater";
  if (options_.initializer == "floater") return floater_parameterization(chart.mesh, chart_name);
  // The free-boundary maps need not be embeddings: LSCM can fold a strongly curved chart or lay
  // two parts of its boundary over each other, and ARAP's steps, though flip-free, can still
  // make the boundary cross itself. Floater's map always is one (a convex boundary).
  auto embeds = [&](const std::vector<Vec2>& uv) {
    if (!check_embedding(chart, uv).ok()) return false;
    // Filler faces too: without the virtual square they are the scaffold, and ARAP's flip-free
    // steps start from them.
    for (const Face& f : chart.mesh.faces)
      if (!is_well_oriented({uv[f[0]], uv[f[1]], uv[f[2]]})) return false;
    return true;
  };
  try {
    std::vector<Vec2> lscm = lscm_parameterization(chart.mesh, chart_name);
    if (embeds(lscm)) {
      if (options_.initializer == "lscm") {
        used = "lscm";
        return lscm;
      }
      std::vector<Vec2> arap = arap_parameterization(chart.mesh, std::move(lscm), options_.arap, chart_name);
      if (embeds(arap)) {
        used = "arap";
        return arap;
      }
    }
  } catch (const SolverError&) {
    // LSCM's solve failed or folded the whole map over (negative area): Floater's map below.
  }
  return floater_parameterization(chart.mesh, chart_name);
}

// A chart whose initial map, scaffold and optimizer's start are made.
class ScaffoldPendingChart : public PendingChart {
 public:
  ScaffoldPendingChart(const ScaffoldParameterizer& parameterizer, const Chart& chart, std::string chart_name,
                       std::uint64_t seed, Progress& progress)
      : parameterizer_(parameterizer), chart_(chart), chart_name_(std::move(chart_name)) {
    initial_ = parameterizer.initial_map(chart, chart_name_, used_);
    progress.report("initial map", 1.0);  // the caller hears between the long steps (and may cancel)
    try {
      domain_ = std::make_unique<UnfoldingDomain>(
          make_unfolding_domain(chart, initial_, parameterizer.options_.scaffold, chart_name_));
      progress.report("scaffold", 1.0);
      domain_->scale = parameterizer.options_.scale;
      optimization_ = parameterizer.optimizer_->begin(*domain_, *parameterizer.metric_, seed, progress);
    } catch (const SolverError& e) {
      failure_ = e.what();
    }
  }

  double expected_cost() const override { return optimization_ ? optimization_->expected_cost() : 0.0; }

  ChartUV finish(Progress& progress) override {
    OptimizationReport report;
    return finish(progress, report);
  }

  ChartUV finish(Progress& progress, OptimizationReport& report) {
    const Optimizer& optimizer = *parameterizer_.optimizer_;
    ChartUV result;
    result.chart = chart_;
    std::string failure = failure_;
    if (failure.empty()) {
      try {
        report = optimization_->finish(progress);
        result.unfolding = report.to_json();
        result.unfolding["initializer"] = used_;  // the configured one, or floater where it fell back
        result.unfolding["optimizer"] = optimizer.name();
        result.uv.assign(domain_->uv.begin(), domain_->uv.begin() + domain_->num_chart_vertices);
        const UnfoldingObjective objective(*domain_, *parameterizer_.metric_);
        if (objective.uses_global_scale()) {
          // Measured at its 3D area, the chart was optimized up to a uniform scale, which the steps
          // left wherever they took it; the packer keeps the charts' relative sizes, so give it the
          // size that was measured. Rounding the scaled coordinates can make two parts of the
          // boundary left within rounding of each other cross; then the map as optimized is kept.
          std::vector<Vec2> scaled = result.uv;
          if (objective.scale_to_surface_area(scaled) > 0.0 && check_embedding(chart_, scaled).ok()) {
            result.uv = std::move(scaled);
            return result;
          }
        }
        const EmbeddingCheck check = check_embedding(chart_, result.uv);
        if (check.ok()) return result;
        failure = "optimizer '" + optimizer.name() + "' left an invalid map: " + check.describe();
      } catch (const SolverError& e) {
        failure = e.what();
      }
    }
    // The initial map is an embedding whenever the solve succeeded: keep it rather than lose the
    // whole atlas, and say so. Only when it is invalid too is the chart an error.
    result.uv = initial_;
    result.unfolding["kept_initial_map"] = true;
    const EmbeddingCheck initial_check = check_embedding(chart_, result.uv);
    if (!initial_check.ok())
      throw SolverError("chart '" + chart_name_ + "': " + failure + "; the initial map is invalid too: " +
                        initial_check.describe());
    result.warnings.push_back("chart '" + chart_name_ + "': " + failure + "; kept the initial " + used_ + " map");
    return result;
  }

 private:
  const ScaffoldParameterizer& parameterizer_;
  const Chart& chart_;
  std::string chart_name_;
  std::string used_;  // the initial map's method
  std::vector<Vec2> initial_;
  std::unique_ptr<UnfoldingDomain> domain_;  // where optimization_ refers to it
  std::unique_ptr<PendingOptimization> optimization_;
  std::string failure_;  // of the start, if it failed
};

ChartUV ScaffoldParameterizer::parameterize(const Chart& chart, const std::string& chart_name, std::uint64_t seed,
                                            Progress& progress) const {
  return begin(chart, chart_name, seed, progress)->finish(progress);
}

ChartUV ScaffoldParameterizer::parameterize(const Chart& chart, const std::string& chart_name, std::uint64_t seed,
                                            Progress& progress, OptimizationReport& report) const {
  ScaffoldPendingChart pending(*this, chart, chart_name, seed, progress);
  return pending.finish(progress, report);
}

std::unique_ptr<PendingChart> ScaffoldParameterizer::begin(const Chart& chart, const std::string& chart_name,
                                                           std::uint64_t seed, Progress& progress) const {
  return std::make_unique<ScaffoldPendingChart>(*this, chart, chart_name, seed, progress);
}

}  // namespace fa
