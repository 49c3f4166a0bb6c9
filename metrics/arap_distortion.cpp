#include "metrics/arap_distortion.hpp"

#include <cmath>

namespace fa {

double ArapDistortionMetric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  // With J = [[a, b], [c, d]], the nearest rotation has cos θ = (a + d)/q and sin θ = (c − b)/q,
  // q = |(a + d, c − b)|, and tr(RᵀJ) = q, so ‖J − R‖² = ‖J‖² − 2q + 2. Its gradient is 2(J − R):
  // R's own change is orthogonal to J − R at the nearest rotation.
  const double sum = jacobian(0, 0) + jacobian(1, 1), skew = jacobian(1, 0) - jacobian(0, 1);
  const double q = std::hypot(sum, skew);
  if (gradient) {
    Matrix2 rotation = Matrix2::Identity();  // any rotation is nearest when q = 0
    if (q > 0.0) rotation << sum / q, -skew / q, skew / q, sum / q;
    *gradient = 2.0 * (jacobian - rotation);
  }
  return jacobian.squaredNorm() - 2.0 * q + 2.0;
}

}  // namespace fa
