#pragma once
// The conformal MIPS energy (Hormann & Greiner 2000, "MIPS: An efficient global parametrization
// method"): ‖J‖²_F / det J = σ1/σ2 + σ2/σ1, 2 for a conformal (angle-preserving) map whatever its
// size, infinite for a degenerate or flipped triangle. It does not see area distortion at all, so
// it is a metric to compare against, not one to texture with.
//
// A StretchMetric gives the density and its gradient in J; the projected Newton optimizer builds
// its PSD Hessians from them (solvers/optimize/projected_hessian.hpp), so nothing else is needed.

#include "metrics/stretch_metric.hpp"

class MipsMetric : public fa::StretchMetric {
 public:
  std::string name() const override { return "mips"; }
  double density(const fa::Matrix2& jacobian, fa::Matrix2* gradient) const override;
  //! Invariant under a uniform scale: the density is the constant term.
  std::optional<fa::ScaleTerms> scale_terms(const fa::Matrix2& jacobian) const override;
  //! Half the density: 1 for a conformal map, as the other figures are 0 or 1 at their optimum.
  double figure(double density) const override { return 0.5 * density; }
};

//! Adds "mips" to featureatlas's stretch metric registry.
void register_mips_metric();
