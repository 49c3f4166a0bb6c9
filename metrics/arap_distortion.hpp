#pragma once
// The as-rigid-as-possible energy (Liu et al. 2008, "A local/global approach to mesh
// parameterization"): ‖J − R‖²_F with R the rotation nearest J, = (σ_max − 1)² + (σ_min − 1)² for a
// well-oriented map; 0 for an isometry. Finite for degenerate and flipped maps, unlike the
// symmetric Dirichlet. Not a polynomial in the squared scale, so it has no ScaleTerms: it is
// minimized and measured with `parameterizer.scale: absolute`.

#include "metrics/stretch_metric.hpp"

namespace fa {

class ArapDistortionMetric : public StretchMetric {
 public:
  std::string name() const override { return "arap"; }
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;
};

}  // namespace fa
