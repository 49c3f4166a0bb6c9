#include "metrics/area_distortion.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace fa {

double AreaDistortionMetric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  const double det = jacobian.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) {
    if (gradient) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  // d det / dJ = det J⁻ᵀ, so d(det + 1/det) / dJ = (det − 1/det) J⁻ᵀ.
  if (gradient) *gradient = (det - 1.0 / det) * jacobian.inverse().transpose();
  return det + 1.0 / det;
}

std::optional<ScaleTerms> AreaDistortionMetric::scale_terms(const Matrix2& jacobian) const {
  const double det = jacobian.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) return ScaleTerms{std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0};
  return ScaleTerms{1.0 / det, 0.0, det, 0.0};
}

}  // namespace fa
