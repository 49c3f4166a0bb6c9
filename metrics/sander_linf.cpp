#include "metrics/sander_linf.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace fa {

double SanderLinfMetric::density(const Matrix2& jacobian, Matrix2* gradient) const {
  const Eigen::SelfAdjointEigenSolver<Matrix2> eigen(jacobian.transpose() * jacobian);
  if (gradient) {
    // d λ_max / dG = v vᵀ, and dG = dJᵀJ + JᵀdJ gives d λ_max / dJ = 2 J v vᵀ.
    const Vec2 v = eigen.eigenvectors().col(1);
    *gradient = 2.0 * jacobian * v * v.transpose();
  }
  return eigen.eigenvalues()[1];
}

double SanderLinfMetric::figure(double density) const { return std::sqrt(density); }

std::optional<ScaleTerms> SanderLinfMetric::scale_terms(const Matrix2& j) const {
  return ScaleTerms{0.0, 0.0, density(j, nullptr), 0.0};
}

}  // namespace fa
