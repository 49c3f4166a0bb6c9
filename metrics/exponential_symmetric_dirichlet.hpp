#pragma once
// The exponential symmetric Dirichlet energy (Rabinovich et al. 2017, "Scalable Locally Injective
// Mappings"): exp(s (‖J‖²_F + ‖J⁻¹‖²_F − 4)); 1 for an isometry, infinite for a degenerate map.
// The exponent punishes the worst triangles far more than the symmetric Dirichlet sum does. It
// has no closed form under a uniform scale, so it is minimized with `parameterizer.scale:
// absolute`; a large s overflows on strongly compressed initial maps (s · SD above ~700).

#include "metrics/stretch_metric.hpp"

namespace fa {

class ExponentialSymmetricDirichletMetric : public StretchMetric {
 public:
  //! \throw ConfigError unless s > 0.
  explicit ExponentialSymmetricDirichletMetric(double s = 0.1);
  std::string name() const override { return "exp-symmetric-dirichlet"; }
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;

 private:
  double s_;  //!< the exponent's factor; default 0.1 (a symmetric Dirichlet of 4 + 10 gives e)
};

}  // namespace fa
