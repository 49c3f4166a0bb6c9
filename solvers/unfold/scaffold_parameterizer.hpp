#pragma once
// The paper's Parameterizer `scaffold` (§4): an initial map (Floater's, LSCM or ARAP), the virtual
// square and scaffold triangles around it, and an Optimizer minimizing a StretchMetric over all
// vertices, boundary included. The result never has a flipped chart triangle, a non-finite UV or
// a self-crossing boundary; if it would, the chart fails with a SolverError naming it.
//
// YAML: parameterizer: {name: scaffold, metric: green-lagrange, optimizer: {name: parallel-newton,
// ...}, scaffold: true, initializer: floater, arap_iterations: 10, scale: surface-area}

#include <memory>

#include "metrics/stretch_metric.hpp"
#include "solvers/unfold/arap.hpp"
#include "solvers/optimize/optimizer.hpp"
#include "solvers/unfold/parameterizer.hpp"

namespace fa {

struct ScaffoldParameterizerOptions {
  std::string metric = "green-lagrange";     //!< a registered StretchMetric (default green-lagrange)
  //! The starting map (default floater): `floater` (Floater 1997, boundary on a circle), `lscm`
  //! (free boundary; Floater's where LSCM flips a triangle or its boundary crosses itself) or
  //! `arap` (ARAP from LSCM, solvers/unfold/arap.hpp; Floater's where LSCM or ARAP's result is not an
  //! embedding of the chart).
  std::string initializer = "floater";
  ArapOptions arap;                          //!< `arap_iterations` (default 10)
  ScaffoldOptions scaffold;                  //!< `scaffold: true|false` (default true)
  //! `scale: surface-area | absolute` (default surface-area): the size at which each chart is
  //! measured and optimized (see UnfoldingScale). Metrics that need ρ allow only surface-area; with
  //! it every chart leaves with UV area = 3D area.
  UnfoldingScale scale = UnfoldingScale::SurfaceArea;
};

class ScaffoldParameterizer : public Parameterizer {
 public:
  ScaffoldParameterizer(ScaffoldParameterizerOptions options, std::unique_ptr<StretchMetric> metric,
                        std::unique_ptr<Optimizer> optimizer);
  //! Reads the options above; `optimizer` is a nested Optimizer section (default parallel-newton).
  static std::unique_ptr<Parameterizer> from_options(OptionReader& options);

  std::string name() const override { return "scaffold"; }
  std::vector<std::string> seeded_choices() const override { return optimizer_->seeded_choices(); }
  ChartUV parameterize(const Chart& chart, const std::string& chart_name, std::uint64_t seed,
                       Progress& progress) const override;
  //! The same, also returning what the optimizer did.
  ChartUV parameterize(const Chart& chart, const std::string& chart_name, std::uint64_t seed, Progress& progress,
                       OptimizationReport& report) const;
  //! The initial map, the scaffold and the optimizer's start (Optimizer::begin).
  std::unique_ptr<PendingChart> begin(const Chart& chart, const std::string& chart_name, std::uint64_t seed,
                                      Progress& progress) const override;
  //! The configured starting map of `chart`, and in `used` the initializer that produced it
  //! (differs from the configured one where that one fell back on Floater's map).
  std::vector<Vec2> initial_map(const Chart& chart, const std::string& chart_name, std::string& used) const;

 private:
  friend class ScaffoldPendingChart;
  ScaffoldParameterizerOptions options_;
  std::unique_ptr<StretchMetric> metric_;
  std::unique_ptr<Optimizer> optimizer_;
};

}  // namespace fa
