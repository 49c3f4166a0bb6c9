#pragma once
// The Optimizer plug-in interface: moves the movable vertices of an UnfoldingDomain to lower the
// UnfoldingObjective of a StretchMetric, never accepting a state with a flipped or degenerate
// triangle (chart or scaffold), and rebuilding the scaffold between sweeps. Implementations
// register under a name in Registry<Optimizer> and read their options from YAML.

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/options.hpp"
#include "core/progress.hpp"
#include "core/registry.hpp"
#include "metrics/stretch_metric.hpp"
#include "solvers/unfold/unfolding_domain.hpp"
#include "solvers/unfold/unfolding_objective.hpp"

namespace fa {

//! When to stop sweeping. Options `max_sweeps`, `tolerance`.
struct SweepOptions {
  int max_sweeps = 300;  //!< default 300
  //! Stop when a sweep lowers the objective by less than tolerance × its value (default 1e-5),
  //! or by less than 1e-14 × the chart's area (it is at an isometry).
  double tolerance = 1e-5;
  void read(OptionReader& options);
};

//! How far a Newton step may go. Options `kernel_fraction`, `backtracking_steps`.
struct LineSearchOptions {
  //! A step goes at most this fraction of the way to the first flip (in (0, 1)).
  double kernel_fraction = 0.9;
  int backtracking_steps = 30;  //!< halvings of a step that does not lower the energy enough
  void read(OptionReader& options);
};

struct OptimizationReport {
  int sweeps = 0;
  double initial_energy = 0.0;
  double final_energy = 0.0;
  nlohmann::json to_json() const;
};

//! An optimization split in two (Optimizer::begin): its start is made, its iterations are left.
//! It refers to the domain, the metric and the optimizer it was begun with, which must outlive it.
class PendingOptimization {
 public:
  virtual ~PendingOptimization() = default;
  //! What the iterations left are expected to cost, in chart triangles × iterations. Only for
  //! choosing which chart to run first, never for a result.
  virtual double expected_cost() const = 0;
  //! Runs the iterations left; once. The report is the whole optimization's.
  virtual OptimizationReport finish(Progress& progress) = 0;
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  //! \pre domain_is_embedded(domain). \post domain_is_embedded(domain) and the objective did
  //! not increase.
  virtual OptimizationReport optimize(UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t seed,
                                      Progress& progress) const = 0;
  //! optimize() in two steps: begin() makes the start and learns what the iterations will cost,
  //! finish() runs them, with the same result. A caller with many charts starts them all, then
  //! runs the costliest first: which chart that is, its start tells (projected-newton caps the
  //! iterations of large charts whose start is good, kitten x4's 105k-triangle chart takes 32
  //! beside its larger neighbours' 5). Default: nothing is done before finish(), which calls
  //! optimize(), and the cost is the chart's triangles.
  virtual std::unique_ptr<PendingOptimization> begin(UnfoldingDomain& domain, const StretchMetric& metric,
                                                     std::uint64_t seed, Progress& progress) const;
  //! The random choices `seed` reaches, for the report; none by default (deterministic).
  virtual std::vector<std::string> seeded_choices() const { return {}; }
};

using OptimizerRegistry = Registry<Optimizer>;

//! What lets run_sweeps go on after a sweep that lowered the objective by less than the tolerance:
//! `model_decrease_left()`, the decrease the sweep's own model still promised beyond the step it
//! took (0 when its step was not cut short), above tolerance × the objective, at most `retries`
//! times in a row. Empty: the realized decrease alone decides.
struct CutStepRule {
  std::function<double()> model_decrease_left;
  int retries = 0;
};

//! The loop the optimizers share: `sweep(index, objective)` moves vertices once over the domain,
//! then the scaffold is rebuilt and the objective compared with the previous sweep's.
//! `initial_energy`, when the caller knows it, is the objective at the start (NaN: computed).
//! A sweep that does not lower the objective by more than 1e-14 × the chart's area always ends it.
OptimizationReport run_sweeps(UnfoldingDomain& domain, const StretchMetric& metric, const SweepOptions& options,
                              const std::function<void(int, const UnfoldingObjective&)>& sweep, const std::string& stage,
                              Progress& progress, double initial_energy = std::numeric_limits<double>::quiet_NaN(),
                              const CutStepRule& cut_steps = {});

//! The largest t ≥ 0 for which moving v from its UV by t·d keeps every triangle around v
//! positively oriented (+inf when none bounds it), and the same for negative t as a negative
//! number (-inf when unbounded).
std::pair<double, double> kernel_interval(const UnfoldingDomain& domain, int v, const Vec2& direction);

}  // namespace fa
