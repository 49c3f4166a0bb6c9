#pragma once
// The Parameterizer plug-in interface: one chart in, texture coordinates out, with no flipped
// chart triangle. It composes an initial map, optionally scaffold triangles, and an Optimizer
// minimizing a StretchMetric. Implementations register under a name in Registry<Parameterizer>.

#include <cstdint>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "core/progress.hpp"
#include "core/registry.hpp"

namespace fa {

class Parameterizer {
 public:
  virtual ~Parameterizer() = default;
  virtual std::string name() const = 0;
  //! \pre chart.mesh is a topological disk. \throw TopologyError if not, SolverError if the
  //! solve fails; the message names the chart by `chart_name`.
  virtual ChartUV parameterize(const Chart& chart, const std::string& chart_name, std::uint64_t seed,
                               Progress& progress) const = 0;
  //! The random choices `seed` reaches with these options, for the report; none by default.
  virtual std::vector<std::string> seeded_choices() const { return {}; }
};

using ParameterizerRegistry = Registry<Parameterizer>;

}  // namespace fa
