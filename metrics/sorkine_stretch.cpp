#include "metrics/sorkine_stretch.hpp"

#include <limits>

#include <Eigen/SVD>

namespace fa {

double SorkineStretchMetric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  const Eigen::JacobiSVD<Matrix2> svd(jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector2d sigma = svd.singularValues();
  if (!(sigma[1] > 0.0)) {
    if (gradient) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  const double largest = sigma[0], inverse_smallest = 1.0 / sigma[1];
  // dσ_i/dJ = u_i v_iᵀ (distinct singular values; at a tie any subgradient serves).
  if (largest >= inverse_smallest) {
    if (gradient) *gradient = svd.matrixU().col(0) * svd.matrixV().col(0).transpose();
    return largest;
  }
  if (gradient)
    *gradient = -(inverse_smallest * inverse_smallest) * svd.matrixU().col(1) * svd.matrixV().col(1).transpose();
  return inverse_smallest;
}

}  // namespace fa
