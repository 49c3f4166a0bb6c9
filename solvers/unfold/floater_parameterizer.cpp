#include "solvers/unfold/floater_parameterizer.hpp"

#include "solvers/unfold/floater.hpp"

namespace fa {

ChartUV FloaterParameterizer::parameterize(const Chart& chart, const std::string& chart_name, std::uint64_t,
                                           Progress&) const {
  ChartUV result;
  result.uv = floater_parameterization(chart.mesh, chart_name);
  result.chart = chart;
  return result;
}

}  // namespace fa
