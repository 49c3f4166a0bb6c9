#include "metrics/conformal_mips.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace fa {

double ConformalMipsMetric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  const double det = jacobian.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) {
    if (gradient) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  const double value = jacobian.squaredNorm() / det;
  // d det / dJ = det J⁻ᵀ, so d(‖J‖² / det) / dJ = 2 J / det − (‖J‖² / det) J⁻ᵀ.
  if (gradient) *gradient = 2.0 * jacobian / det - value * jacobian.inverse().transpose();
  return value;
}

std::optional<ScaleTerms> ConformalMipsMetric::scale_terms(const Matrix2& jacobian) const {
  return ScaleTerms{0.0, density(jacobian, nullptr), 0.0, 0.0};
}

}  // namespace fa
