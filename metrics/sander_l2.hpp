#pragma once
// Sander et al. 2001's L² stretch (eq. 15): L²(T) = sqrt((γ²_max + γ²_min)/2) = sqrt((a+c)/2);
// 1 for an isometry, and for some anisotropic maps too (eq. 18).

#include "metrics/stretch_metric.hpp"

namespace fa {

class SanderL2Metric : public StretchMetric {
 public:
  std::string name() const override { return "sander-l2"; }
  bool needs_global_scale() const override { return true; }
  //! density = L²(T)² = (a+c)/2 (Sander's mesh norm is sqrt of its area-weighted mean).
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;
  double figure(double density) const override;
  std::optional<ScaleTerms> scale_terms(const Matrix2& jacobian) const override;
};

}  // namespace fa
