#include "metrics/symmetric_dirichlet.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace fa {

double SymmetricDirichletMetric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  const double det = jacobian.determinant();
  if (det == 0.0 || !std::isfinite(det)) {
    if (gradient) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  const Matrix2 inverse = jacobian.inverse();
  // d‖J⁻¹‖² / dJ = −2 J⁻ᵀ J⁻¹ J⁻ᵀ.
  if (gradient) *gradient = 2.0 * jacobian - 2.0 * inverse.transpose() * inverse * inverse.transpose();
  return jacobian.squaredNorm() + inverse.squaredNorm();
}

// ‖J‖² scales with r, ‖J⁻¹‖² with 1/r.
std::optional<ScaleTerms> SymmetricDirichletMetric::scale_terms(const Matrix2& j) const {
  const double det = j.determinant();
  if (det == 0.0 || !std::isfinite(det)) return ScaleTerms{std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0};
  return ScaleTerms{j.inverse().squaredNorm(), 0.0, j.squaredNorm(), 0.0};
}

}  // namespace fa
