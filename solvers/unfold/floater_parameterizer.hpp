#pragma once
// The baseline Parameterizer `floater`: Floater's shape-preserving map with the boundary on a
// circle, without any optimization.

#include "solvers/unfold/parameterizer.hpp"

namespace fa {

class FloaterParameterizer : public Parameterizer {
 public:
  std::string name() const override { return "floater"; }
  ChartUV parameterize(const Chart& chart, const std::string& chart_name, std::uint64_t seed,
                       Progress& progress) const override;
};

}  // namespace fa
