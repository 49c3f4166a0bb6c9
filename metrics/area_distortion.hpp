#pragma once
// An area-distortion energy: det J + 1 / det J, the ratio of 3D to UV area plus its inverse
// (the area term of Degener et al. 2003's MIPS extension, without its exponent); 2 for an
// area-preserving map whatever its angles, infinite for a degenerate or flipped one.

#include "metrics/stretch_metric.hpp"

namespace fa {

class AreaDistortionMetric : public StretchMetric {
 public:
  std::string name() const override { return "area-distortion"; }
  double density(const Matrix2& jacobian, Matrix2* gradient) const override;
  //! det J scales with r: {1 / det J, 0, det J, 0}.
  std::optional<ScaleTerms> scale_terms(const Matrix2& jacobian) const override;
};

}  // namespace fa
