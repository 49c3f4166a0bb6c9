#pragma once
// The Green-Lagrange stretch of the paper (eq. 19): E_t² = 2‖G − I‖²_F
// = [(a−c)² + 4b²] + [(a+c−2)²] = E²_conformal + E²_area. Zero exactly for an isometry; a sum of
// three squares, r = (√2(a−1), 2b, √2(c−1)).

#include "metrics/stretch_metric.hpp"

namespace fa {

class GreenLagrangeMetric : public StretchMetric {
 public:
  std::string name() const override { return "green-lagrange"; }
  bool is_sum_of_squares() const override { return true; }
  //! density = E_t²; the reported figure is E_t.
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;
  double figure(double density) const override;
  std::optional<ScaleTerms> scale_terms(const Matrix2& jacobian) const override;
  int num_residuals() const override { return 3; }
  void jacobian_residuals(const Matrix2& jacobian, double* residuals, Matrix2* gradients) const override;

  //! E²_conformal = (a−c)² + 4b² (zero for a conformal map).
  static double conformal_part(const Matrix2& jacobian);
  //! E²_area = (a+c−2)².
  static double area_part(const Matrix2& jacobian);
};

}  // namespace fa
