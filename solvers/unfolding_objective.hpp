#pragma once
// The energy every optimizer minimizes on an UnfoldingDomain: Σ_t A_t · density(J_t) over the
// chart's input triangles (see metrics/stretch_metric.hpp), multiplied by Σ|A_UV| / Σ A_3D for
// metrics that need the global scale ρ (Sander's), and infinite as soon as any triangle — chart
// or scaffold — is flipped or degenerate (paper §4.2: scaffold triangles cost 0 unless flipped).
// Vertex-local queries let the vertex-by-vertex optimizers evaluate a move from the triangles
// around one vertex only.

#include <limits>

#include "metrics/stretch_metric.hpp"
#include "solvers/unfolding_domain.hpp"

namespace fa {

class UnfoldingObjective {
 public:
  //! The stretch sum Σ A·density and the UV area Σ A_UV of some chart triangles.
  struct Sums {
    double stretch = 0.0;
    double uv_area = 0.0;
  };

  UnfoldingObjective(const UnfoldingDomain& domain, const StretchMetric& metric);

  const StretchMetric& metric() const { return metric_; }
  bool uses_global_scale() const { return scaled_; }

  //! Over all chart triangles at the current UVs, in a fixed order; stretch = +inf if any
  //! triangle is not positively oriented.
  Sums sums() const;
  //! The objective from sums.
  double value(const Sums& sums) const;
  double total() const { return value(sums()); }

  //! The sums of the chart triangles around v with v placed at p; stretch = +inf if any triangle
  //! around v (chart or scaffold) would not be positively oriented.
  Sums local(int v, const Vec2& p) const;
  //! The objective after v moves, given the global sums now and v's local sums before and after.
  double moved_value(const Sums& global, const Sums& before, const Sums& after) const;

  //! Gradient of the objective with respect to v's UV, and a positive semi-definite 2×2 model of
  //! its Hessian (Gauss-Newton for sums of squares, finite differences of the gradient otherwise).
  void local_derivatives(int v, const Sums& global, Vec2& gradient, Matrix2& hessian) const;
  //! Only the gradient (cheaper).
  Vec2 local_gradient(int v, const Sums& global, const Vec2& p) const;

  //! d(objective)/d(uv) for all vertices (2·#uv), for the global solvers; returns the objective.
  double gradient(std::vector<double>& gradient) const;

 private:
  UVTriangle triangle_uv(int t, int v, const Vec2& p) const;

  const UnfoldingDomain& domain_;
  const StretchMetric& metric_;
  bool scaled_ = false;
};

}  // namespace fa
