#pragma once
// The conformal MIPS energy (Hormann & Greiner 2000, "MIPS: an efficient global parametrization
// method"): ‖J‖²_F / det J = σ_max/σ_min + σ_min/σ_max; 2 for a similarity (any conformal map),
// infinite for a degenerate or flipped one. Blind to scale, so it measures angle distortion alone.

#include "metrics/stretch_metric.hpp"

namespace fa {

class ConformalMipsMetric : public StretchMetric {
 public:
  std::string name() const override { return "conformal-mips"; }
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;
  //! The same for every scale: {0, density, 0, 0}.
  std::optional<ScaleTerms> scale_terms(const Matrix2& jacobian) const override;
};

}  // namespace fa
