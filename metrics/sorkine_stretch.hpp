#pragma once
// Sorkine et al. 2002's stretch: max(γ_max, 1/γ_min); 1 exactly for an isometry, and it grows
// with both stretching and shrinking. Not smooth where the two terms are equal.

#include "metrics/stretch_metric.hpp"

namespace fa {

class SorkineStretchMetric : public StretchMetric {
 public:
  std::string name() const override { return "sorkine"; }
  //! density = figure = max(γ_max, 1/γ_min) (infinite for a degenerate map).
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;
};

}  // namespace fa
