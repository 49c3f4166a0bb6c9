#include "metrics/stretch_metric.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "core/errors.hpp"

namespace fa {

SurfaceTriangle flatten_triangle(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  SurfaceTriangle t;
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const double length = e1.norm();
  const Vec3 normal = e1.cross(e2);
  t.area = 0.5 * normal.norm();
  if (length > 0.0) {
    // The height from the cross product, as the area: √(|e2|² − along²) cancels to 0 on a sliver.
    t.q1 = Vec2(length, 0.0);
    t.q2 = Vec2(e1.dot(e2) / length, normal.norm() / length);
  } else {
    t.q2 = Vec2(0.0, e2.norm());
  }
  return t;
}

double signed_area(const UVTriangle& uv) {
  const Vec2 a = uv[1] - uv[0], b = uv[2] - uv[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

int longest_edge(const UVTriangle& uv) {
  int longest = 0;
  double length = (uv[1] - uv[0]).squaredNorm();
  for (int k = 1; k < 3; ++k) {
    const double l = (uv[(k + 1) % 3] - uv[k]).squaredNorm();
    if (l > length) length = l, longest = k;
  }
  return longest;
}

double thinness(const UVTriangle& uv) {
  const int k = longest_edge(uv);
  return 2.0 * signed_area(uv) / (uv[(k + 1) % 3] - uv[k]).squaredNorm();
}

Matrix2 surface_edges(const SurfaceTriangle& surface) {
  Matrix2 x;
  x.col(0) = surface.q1;
  x.col(1) = surface.q2;
  return x;
}

Matrix2 uv_edges(const UVTriangle& uv) {
  Matrix2 u;
  u.col(0) = uv[1] - uv[0];
  u.col(1) = uv[2] - uv[0];
  return u;
}

Matrix2 surface_jacobian(const SurfaceTriangle& surface, const UVTriangle& uv) {
  const Matrix2 u = uv_edges(uv);
  const double det = u.determinant();
  if (det == 0.0) return Matrix2::Constant(std::numeric_limits<double>::infinity());
  return surface_edges(surface) * u.inverse();
}

Vector6 uv_gradient(const SurfaceTriangle&, const UVTriangle& uv, const Matrix2& jacobian, const Matrix2& df_dj) {
  // J = X U⁻¹, so dJ = -J dU U⁻¹ and df/dU = -Jᵀ (df/dJ) U⁻ᵀ; u1, u2 enter U with +, u0 with -.
  const Matrix2 u = uv_edges(uv);
  const Matrix2 df_du = -jacobian.transpose() * df_dj * u.inverse().transpose();
  Vector6 g;
  g.segment<2>(2) = df_du.col(0);
  g.segment<2>(4) = df_du.col(1);
  g.segment<2>(0) = -(df_du.col(0) + df_du.col(1));
  return g;
}

Eigen::Vector2d stretch_singular_values(const Matrix2& jacobian) {
  const Matrix2 g = jacobian.transpose() * jacobian;
  const double a = g(0, 0), b = g(0, 1), c = g(1, 1);
  const double root = std::sqrt((a - c) * (a - c) + 4.0 * b * b);
  return {std::sqrt(0.5 * (a + c + root)), std::sqrt(std::max(0.0, 0.5 * (a + c - root)))};
}

void StretchMetric::jacobian_residuals(const Matrix2&, double*, Matrix2*) const {
  throw SolverError("stretch metric '" + name() + "' is not a sum of squares");
}

std::optional<ScaleTerms> StretchMetric::scale_terms(const Matrix2&) const { return std::nullopt; }

double scaled_density(const ScaleTerms& c, double r, double* derivative) {
  if (derivative) *derivative = -c[0] / (r * r) + c[2] + 2.0 * c[3] * r;
  return c[0] / r + c[1] + (c[2] + c[3] * r) * r;
}

double StretchMetric::energy(const SurfaceTriangle& surface, const UVTriangle& uv) const {
  return density(surface_jacobian(surface, uv), nullptr);
}

double StretchMetric::energy(const SurfaceTriangle& surface, const UVTriangle& uv, Vector6& gradient) const {
  const Matrix2 j = surface_jacobian(surface, uv);
  Matrix2 df_dj;
  const double value = density(j, &df_dj);
  gradient = uv_gradient(surface, uv, j, df_dj);
  return value;
}

void StretchMetric::residuals(const SurfaceTriangle& surface, const UVTriangle& uv, double* values,
                              double* jacobian) const {
  const Matrix2 j = surface_jacobian(surface, uv);
  const int n = num_residuals();
  if (!jacobian) {
    jacobian_residuals(j, values, nullptr);
    return;
  }
  std::array<Matrix2, 8> dr_dj;
  if (n > static_cast<int>(dr_dj.size())) throw SolverError("stretch metric '" + name() + "': too many residuals");
  jacobian_residuals(j, values, dr_dj.data());
  for (int i = 0; i < n; ++i) {
    const Vector6 g = uv_gradient(surface, uv, j, dr_dj[i]);
    for (int k = 0; k < 6; ++k) jacobian[6 * i + k] = g[k];
  }
}

}  // namespace fa
