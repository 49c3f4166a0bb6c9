#include "metrics/sander_l2.hpp"

#include <cmath>

namespace fa {

double SanderL2Metric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  if (gradient) *gradient = jacobian;
  return 0.5 * jacobian.squaredNorm();
}

double SanderL2Metric::figure(double density) const { return std::sqrt(density); }

std::optional<ScaleTerms> SanderL2Metric::scale_terms(const Matrix2& j) const {
  return ScaleTerms{0.0, 0.0, 0.5 * j.squaredNorm(), 0.0};
}

}  // namespace fa
