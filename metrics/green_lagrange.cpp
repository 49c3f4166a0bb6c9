#include "metrics/green_lagrange.hpp"

#include <cmath>
#include <numbers>

namespace fa {

double GreenLagrangeMetric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  const Matrix2 strain = jacobian.transpose() * jacobian - Matrix2::Identity();
  if (gradient) *gradient = 8.0 * jacobian * strain;  // d(2 tr(S²))/dJ with S = JᵀJ − I
  return 2.0 * strain.squaredNorm();
}

double GreenLagrangeMetric::figure(double density) const { return std::sqrt(density); }

void GreenLagrangeMetric::jacobian_residuals(const Matrix2& j, double* r, Matrix2* gradients) const {
  const Vec2 ps = j.col(0), pt = j.col(1);
  const double a = ps.squaredNorm(), b = ps.dot(pt), c = pt.squaredNorm();
  r[0] = std::numbers::sqrt2 * (a - 1.0);
  r[1] = 2.0 * b;
  r[2] = std::numbers::sqrt2 * (c - 1.0);
  if (!gradients) return;
  gradients[0] << 2.0 * std::numbers::sqrt2 * ps, Vec2::Zero();
  gradients[1] << 2.0 * pt, 2.0 * ps;
  gradients[2] << Vec2::Zero(), 2.0 * std::numbers::sqrt2 * pt;
}

double GreenLagrangeMetric::conformal_part(const Matrix2& j) {
  const double a = j.col(0).squaredNorm(), b = j.col(0).dot(j.col(1)), c = j.col(1).squaredNorm();
  return (a - c) * (a - c) + 4.0 * b * b;
}

double GreenLagrangeMetric::area_part(const Matrix2& j) {
  const double s = j.squaredNorm() - 2.0;
  return s * s;
}

// 2‖rG − I‖² = 2r²‖G‖² − 4r·tr G + 4.
std::optional<ScaleTerms> GreenLagrangeMetric::scale_terms(const Matrix2& j) const {
  const Matrix2 g = j.transpose() * j;
  return ScaleTerms{0.0, 4.0, -4.0 * g.trace(), 2.0 * g.squaredNorm()};
}

}  // namespace fa
