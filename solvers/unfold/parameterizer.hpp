#pragma once
// The Parameterizer plug-in interface: one chart in, texture coordinates out, with no flipped
// chart triangle. It composes an initial map, optionally scaffold triangles, and an Optimizer
// minimizing a StretchMetric. Implementations register under a name in Registry<Parameterizer>.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "core/progress.hpp"
#include "core/registry.hpp"

namespace fa {

//! A chart's parameterization split in two (Parameterizer::begin): its start is made, the rest
//! is left. It refers to the chart and the parameterizer it was begun with, which must outlive it.
class PendingChart {
 public:
  virtual ~PendingChart() = default;
  //! What finish() is expected to cost, in chart triangles × iterations (PendingOptimization's).
  virtual double expected_cost() const = 0;
  //! The chart's texture coordinates, as parameterize() gives them; once. \throw as parameterize().
  virtual ChartUV finish(Progress& progress) = 0;
};

class Parameterizer {
 public:
  virtual ~Parameterizer() = default;
  virtual std::string name() const = 0;
  //! \pre chart.mesh is a topological disk. \throw TopologyError if not, SolverError if the
  //! solve fails; the message names the chart by `chart_name`.
  virtual ChartUV parameterize(const Chart& chart, const std::string& chart_name, std::uint64_t seed,
                               Progress& progress) const = 0;
  //! parameterize() in two steps with the same result, so that a caller can make every chart's
  //! start and then run the costliest first (Optimizer::begin says why). Default: nothing is done
  //! before finish(), and the cost is the chart's faces. \throw as parameterize(), from either step.
  virtual std::unique_ptr<PendingChart> begin(const Chart& chart, const std::string& chart_name, std::uint64_t seed,
                                              Progress& progress) const;
  //! The random choices `seed` reaches with these options, for the report; none by default.
  virtual std::vector<std::string> seeded_choices() const { return {}; }
};

using ParameterizerRegistry = Registry<Parameterizer>;

}  // namespace fa
