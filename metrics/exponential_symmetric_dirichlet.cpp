#include "metrics/exponential_symmetric_dirichlet.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "metrics/symmetric_dirichlet.hpp"

namespace fa {

ExponentialSymmetricDirichletMetric::ExponentialSymmetricDirichletMetric(double s) : s_(s) {
  if (!(s > 0.0) || !std::isfinite(s)) throw ConfigError("exp-symmetric-dirichlet: s must be positive");
}

double ExponentialSymmetricDirichletMetric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  Matrix2 inner_gradient;
  const double inner = SymmetricDirichletMetric().density(jacobian, gradient ? &inner_gradient : nullptr);
  const double value = std::exp(s_ * (inner - 4.0));
  if (!std::isfinite(value)) {
    if (gradient) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  if (gradient) *gradient = s_ * value * inner_gradient;
  return value;
}

}  // namespace fa
