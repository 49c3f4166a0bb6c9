#include "mips_metric.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/LU>

double MipsMetric::density(const fa::Matrix2& jacobian, fa::Matrix2* gradient) const {
  const double det = jacobian.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) {
    if (gradient) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  const double norm = jacobian.squaredNorm();
  // d‖J‖² / dJ = 2J and d det J / dJ = det J · J⁻ᵀ, so d(‖J‖² / det J) / dJ = (2J − density·det·J⁻ᵀ) / det.
  if (gradient) *gradient = (2.0 * jacobian - norm * jacobian.inverse().transpose()) / det;
  return norm / det;
}

std::optional<fa::ScaleTerms> MipsMetric::scale_terms(const fa::Matrix2& jacobian) const {
  return fa::ScaleTerms{0.0, density(jacobian, nullptr), 0.0, 0.0};
}

void register_mips_metric() {
  fa::StretchMetricRegistry::instance().add("mips", "conformal MIPS |J|^2 / det J (Hormann & Greiner 2000), 2 when conformal",
                                            [](fa::OptionReader&) { return std::make_unique<MipsMetric>(); });
}
