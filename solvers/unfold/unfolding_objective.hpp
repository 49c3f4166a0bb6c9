#pragma once
// The energy every optimizer minimizes on an UnfoldingDomain: Σ_t A_t · density(J_t) over the
// chart's input triangles (see metrics/stretch_metric.hpp), and infinite as soon as any triangle —
// chart or scaffold — is flipped or degenerate (paper §4.2: scaffold triangles cost 0 unless
// flipped). With UnfoldingScale::SurfaceArea (and always for metrics that need ρ) the densities are
// those of the layout scaled by λ = √(A_3D / A_UV) (eq. 16-17 with the chart's own ρ): a triangle
// can no longer grow for free, since growing it shrinks all the others. Through the metric's
// ScaleTerms the objective stays a function of a few sums over triangles, so that vertex-local
// optimizers evaluate a move exactly from the triangles around one vertex.

#include <limits>

#include "metrics/stretch_metric.hpp"
#include "solvers/unfold/unfolding_domain.hpp"

namespace fa {

class UnfoldingObjective {
 public:
  //! Σ A·ScaleTerms (at the absolute scale: Σ A·density in terms[1]) and the UV area Σ A_UV of
  //! some chart triangles.
  struct Sums {
    ScaleTerms terms = {0.0, 0.0, 0.0, 0.0};
    double uv_area = 0.0;
    //! These sums after the triangles of `before` were replaced by those of `after`.
    Sums moved(const Sums& before, const Sums& after) const;
  };

  //! \throw ConfigError when the domain asks for UnfoldingScale::SurfaceArea and the metric has no
  //! ScaleTerms.
  UnfoldingObjective(const UnfoldingDomain& domain, const StretchMetric& metric);

  const StretchMetric& metric() const { return metric_; }
  //! True when the chart is measured at its 3D area (UnfoldingScale::SurfaceArea).
  bool uses_global_scale() const { return scaled_; }

  //! Over all chart triangles at the current UVs, in a fixed order; the terms are +inf if any
  //! triangle is not positively oriented.
  Sums sums() const;
  //! The objective from sums.
  double value(const Sums& sums) const;
  double total() const { return value(sums()); }
  //! λ, the factor the layout is scaled by before it is measured (1 at the absolute scale).
  double uv_scale(const Sums& sums) const;
  //! Σ signed UV area of the chart triangles (sums().uv_area without measuring anything).
  double uv_area() const;
  //! Multiplies `points` (the domain's UVs, or a copy of some of them) by λ of the current layout,
  //! √(A_3D / A_UV): measured at its 3D area the objective does not change, and afterwards the
  //! layout has the size it is measured at. Returns λ; nothing is scaled, and 0 returned, when the
  //! UV area is not positive.
  double scale_to_surface_area(std::vector<Vec2>& points) const;

  //! The sums of the chart triangles around v with v placed at p; terms +inf if any triangle
  //! around v (chart or scaffold) would not be positively oriented.
  Sums local(int v, const Vec2& p) const;
  //! The same for a move the vertex-local optimizers consider: +inf also if a scaffold triangle
  //! around v would not be is_robustly_oriented. Taking 90 % of the way to a flip sweep after
  //! sweep, they would otherwise bring the chart's boundary within rounding of itself, and the
  //! scale to the 3D area or the packer would make it cross.
  Sums trial(int v, const Vec2& p) const;
  //! The objective after v moves, given the global sums now and v's local sums before and after.
  double moved_value(const Sums& global, const Sums& before, const Sums& after) const;

  //! Gradient of the objective with respect to v's UV, and a positive semi-definite 2×2 model of
  //! its Hessian (Gauss-Newton for sums of squares at the absolute scale, finite differences of
  //! the gradient otherwise; with `gauss_newton`, Gauss-Newton for sums of squares at any scale).
  //! `here` is local(v, uv[v]), which the caller's line search needs too.
  void local_derivatives(int v, const Sums& global, const Sums& here, Vec2& gradient, Matrix2& hessian,
                         bool gauss_newton = false) const;
  //! Only the gradient (cheaper), with v placed at p; `here` as for local_derivatives.
  Vec2 local_gradient(int v, const Sums& global, const Sums& here, const Vec2& p) const;

  //! d(objective)/d(uv) for all vertices (2·#uv), for the global solvers; returns the objective.
  double gradient(std::vector<double>& gradient) const;
  //! d(objective)/d(A_UV) at sums with the triangles' own shapes held (0 at the absolute scale).
  //! At a layout of UV area = 3D area, its negative is the Lagrange multiplier of "minimize at
  //! that area" where the objective is stationary.
  double area_derivative(const Sums& sums) const;
  //! d(chart UV area)/d(uv) for all vertices (2·#uv, zero for fixed ones: only the chart's
  //! boundary vertices move the area); returns the area.
  double uv_area_gradient(std::vector<double>& gradient) const;

 private:
  UVTriangle triangle_uv(int t, int v, const Vec2& p) const;
  Sums around(int v, const Vec2& p, bool robust_scaffold) const;
  //! Adds chart triangle t's area-weighted terms and UV area.
  void add_triangle(int t, const UVTriangle& uv, Sums& sums) const;

  const UnfoldingDomain& domain_;
  const StretchMetric& metric_;
  bool scaled_ = false;
};

}  // namespace fa
