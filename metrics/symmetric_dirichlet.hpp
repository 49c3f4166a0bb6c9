#pragma once
// The symmetric Dirichlet energy (Smith & Schaefer 2015, SLIM's): ‖J‖²_F + ‖J⁻¹‖²_F
// = γ²_max + γ²_min + γ⁻²_max + γ⁻²_min; 4 for an isometry, infinite for a degenerate map.

#include "metrics/stretch_metric.hpp"

namespace fa {

class SymmetricDirichletMetric : public StretchMetric {
 public:
  std::string name() const override { return "symmetric-dirichlet"; }
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;
  std::optional<ScaleTerms> scale_terms(const Matrix2& jacobian) const override;
};

}  // namespace fa
