#pragma once
// The StretchMetric plug-in interface (paper §4.1): how far the map of one triangle is from an
// isometry. A metric sees the affine map P from the UV triangle onto the 3D triangle (eq. 12)
// through its Jacobian J = [P_s P_t], expressed in an orthonormal frame of the 3D triangle's
// plane, so that the metric tensor of eq. 13 is G = JᵀJ = [[a, b], [b, c]].
//
// Conventions shared by all metrics and all optimizers:
// - `density(J)` is the quantity an optimizer minimizes per unit of 3D area; the objective of a
//   chart is Σ_t A_3D(t) · density(J_t) (area-weighted so that the minimizer does not depend on
//   how finely a region is tessellated; the paper's eq. 20 is the unweighted sum).
// - `figure(density)` is the per-triangle number that is reported (e.g. E_t = sqrt(E_t²) for
//   Green-Lagrange, L²(T) = sqrt((a+c)/2) for Sander).
// - Metrics that decrease without bound when the UV layout is scaled up (Sander's) say so with
//   `needs_global_scale()`: they are only meaningful with the global factor ρ of eq. 16-17.
// - `scale_terms(J)` gives the density as a function of a uniform scale of the UV layout, so that
//   an optimizer can measure a chart after scaling it to its 3D area (ρ of eq. 16 per chart; see
//   solvers/unfold/unfolding_objective.hpp) and still evaluate a one-vertex move from its one-ring.

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/mesh.hpp"
#include "core/registry.hpp"

namespace fa {

using Matrix2 = Eigen::Matrix2d;
using Vector6 = Eigen::Matrix<double, 6, 1>;  //!< (u0, v0, u1, v1, u2, v2)

//! A 3D triangle in an orthonormal frame of its plane: corners (0,0), q1 = (|p1 - p0|, 0), q2 with
//! q2.y ≥ 0, so that it is counter-clockwise.
struct SurfaceTriangle {
  Vec2 q1 = Vec2::Zero();
  Vec2 q2 = Vec2::Zero();
  double area = 0.0;  //!< 3D area
};
SurfaceTriangle flatten_triangle(const Vec3& p0, const Vec3& p1, const Vec3& p2);

using UVTriangle = std::array<Vec2, 3>;

//! Coefficients of a density under a uniform scale of the UV layout: with the UVs multiplied by
//! 1/√r (so that G becomes r·G), density = c[0]/r + c[1] + c[2]·r + c[3]·r².
using ScaleTerms = std::array<double, 4>;

//! X = [q1 q2], the edges from corner 0 of the 3D triangle in its frame, as columns.
Matrix2 surface_edges(const SurfaceTriangle& surface);
//! U = [u1 − u0, u2 − u0], the edges from corner 0 of the UV triangle, as columns.
Matrix2 uv_edges(const UVTriangle& uv);

//! J of the map UV → surface frame: J = [q1 q2] · [u1-u0 u2-u0]⁻¹ (infinite for a degenerate UV
//! triangle; det J < 0 for a flipped one).
Matrix2 surface_jacobian(const SurfaceTriangle& surface, const UVTriangle& uv);

//! Signed area of a UV triangle (positive counter-clockwise).
double signed_area(const UVTriangle& uv);

//! The corner k at which the longest edge of a UV triangle starts (it ends at corner k + 1 mod
//! 3); the first of equally long ones.
int longest_edge(const UVTriangle& uv);

//! How thin a UV triangle is: its height over its longest edge divided by that edge's length
//! (2 · signed area / longest²). √3/2 for an equilateral triangle, 0 for a degenerate one,
//! negative for a flipped one, NaN when all corners coincide.
double thinness(const UVTriangle& uv);

class StretchMetric {
 public:
  virtual ~StretchMetric() = default;
  virtual std::string name() const = 0;
  //! True when density = Σ residual², so Gauss-Newton / Levenberg-Marquardt apply.
  virtual bool is_sum_of_squares() const { return false; }
  //! See the header comment: true for metrics that need ρ to have a minimum.
  virtual bool needs_global_scale() const { return false; }
  //! The density of a Jacobian and, when `gradient` is not null, d density / dJ.
  virtual double density(const Matrix2& jacobian, Matrix2* gradient) const = 0;
  //! The density's ScaleTerms at `jacobian`, or nothing when it has no such form (Sorkine's max).
  virtual std::optional<ScaleTerms> scale_terms(const Matrix2& jacobian) const;
  //! The reported per-triangle figure for a density.
  virtual double figure(double density) const { return density; }
  //! For sums of squares: how many residuals (density = Σ r_i²).
  virtual int num_residuals() const { return 0; }
  //! Residuals of a Jacobian and, when `gradients` is not null, d r_i / dJ for each i.
  virtual void jacobian_residuals(const Matrix2& jacobian, double* residuals, Matrix2* gradients) const;

  //! density of the triangle's map.
  double energy(const SurfaceTriangle& surface, const UVTriangle& uv) const;
  //! density and its gradient with respect to the six UV coordinates.
  double energy(const SurfaceTriangle& surface, const UVTriangle& uv, Vector6& gradient) const;
  //! Residuals (num_residuals()) and, when `jacobian` is not null, their derivatives with respect
  //! to the six UV coordinates (num_residuals() rows of 6, row-major).
  void residuals(const SurfaceTriangle& surface, const UVTriangle& uv, double* residuals, double* jacobian) const;
};

using StretchMetricRegistry = Registry<StretchMetric>;

//! d f / d(u0, v0, u1, v1, u2, v2) of a function f(J) of the triangle's Jacobian, from df/dJ.
Vector6 uv_gradient(const SurfaceTriangle& surface, const UVTriangle& uv, const Matrix2& jacobian,
                    const Matrix2& df_dj);

//! The density at r from ScaleTerms (see ScaleTerms), and d density / dr when `derivative` is not null.
double scaled_density(const ScaleTerms& terms, double r, double* derivative = nullptr);

//! The singular values of J (γ_max ≥ γ_min of eq. 14, the square roots of G's eigenvalues).
Eigen::Vector2d stretch_singular_values(const Matrix2& jacobian);

}  // namespace fa
