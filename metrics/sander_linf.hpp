#pragma once
// Sander et al. 2001's L∞ stretch: the largest singular value γ_max of the map (eq. 14).

#include "metrics/stretch_metric.hpp"

namespace fa {

class SanderLinfMetric : public StretchMetric {
 public:
  std::string name() const override { return "sander-linf"; }
  bool needs_global_scale() const override { return true; }
  //! density = γ²_max (the largest eigenvalue of G); the reported figure is γ_max.
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;
  double figure(double density) const override;
  std::optional<ScaleTerms> scale_terms(const Matrix2& jacobian) const override;
};

}  // namespace fa
