#include "solvers/unfolding_objective.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace fa {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// d(signed area)/d(corner k) of a UV triangle.
Vec2 area_gradient(const UVTriangle& uv, int k) {
  const Vec2 w = uv[(k + 1) % 3] - uv[(k + 2) % 3];
  return 0.5 * Vec2(w.y(), -w.x());
}

int corner_of(const Face& t, int v) { return t[0] == v ? 0 : (t[1] == v ? 1 : 2); }

}  // namespace

UnfoldingObjective::UnfoldingObjective(const UnfoldingDomain& domain, const StretchMetric& metric)
    : domain_(domain), metric_(metric), scaled_(metric.needs_global_scale()) {}

UVTriangle UnfoldingObjective::triangle_uv(int t, int v, const Vec2& p) const {
  const Face& f = domain_.triangles[t];
  UVTriangle uv = {domain_.uv[f[0]], domain_.uv[f[1]], domain_.uv[f[2]]};
  for (int k = 0; k < 3; ++k)
    if (f[k] == v) uv[k] = p;
  return uv;
}

UnfoldingObjective::Sums UnfoldingObjective::sums() const {
  Sums s;
  for (int t = 0; t < static_cast<int>(domain_.triangles.size()); ++t) {
    const Face& f = domain_.triangles[t];
    const UVTriangle uv = {domain_.uv[f[0]], domain_.uv[f[1]], domain_.uv[f[2]]};
    const double area = signed_area(uv);
    if (!is_well_oriented(uv)) return {kInfinity, kInfinity};
    if (!domain_.is_chart_triangle(t)) continue;
    s.uv_area += area;
    if (domain_.surface[t].area > 0.0) s.stretch += domain_.surface[t].area * metric_.energy(domain_.surface[t], uv);
  }
  return s;
}

double UnfoldingObjective::value(const Sums& s) const {
  if (!scaled_) return s.stretch;
  return s.stretch * s.uv_area / domain_.surface_area;
}

UnfoldingObjective::Sums UnfoldingObjective::local(int v, const Vec2& p) const {
  Sums s;
  for (int t : domain_.vertex_triangles.row(v)) {
    const UVTriangle uv = triangle_uv(t, v, p);
    const double area = signed_area(uv);
    if (!is_well_oriented(uv)) return {kInfinity, kInfinity};
    if (!domain_.is_chart_triangle(t)) continue;
    s.uv_area += area;
    if (domain_.surface[t].area > 0.0) s.stretch += domain_.surface[t].area * metric_.energy(domain_.surface[t], uv);
  }
  return s;
}

double UnfoldingObjective::moved_value(const Sums& global, const Sums& before, const Sums& after) const {
  if (!std::isfinite(after.stretch)) return kInfinity;
  return value({global.stretch - before.stretch + after.stretch, global.uv_area - before.uv_area + after.uv_area});
}

Vec2 UnfoldingObjective::local_gradient(int v, const Sums& global, const Vec2& p) const {
  Vec2 stretch_gradient = Vec2::Zero(), area_grad = Vec2::Zero();
  for (int t : domain_.vertex_triangles.row(v)) {
    if (!domain_.is_chart_triangle(t) || !(domain_.surface[t].area > 0.0)) continue;
    const UVTriangle uv = triangle_uv(t, v, p);
    const int k = corner_of(domain_.triangles[t], v);
    Vector6 g;
    metric_.energy(domain_.surface[t], uv, g);
    stretch_gradient += domain_.surface[t].area * g.segment<2>(2 * k);
    if (scaled_) area_grad += area_gradient(uv, k);
  }
  if (!scaled_) return stretch_gradient;
  return (global.uv_area * stretch_gradient + global.stretch * area_grad) / domain_.surface_area;
}

void UnfoldingObjective::local_derivatives(int v, const Sums& global, Vec2& gradient, Matrix2& hessian) const {
  const Vec2 p = domain_.uv[v];
  if (metric_.is_sum_of_squares() && !scaled_) {
    gradient.setZero();
    hessian.setZero();
    const int n = metric_.num_residuals();
    double residuals[8], jacobian[48];
    for (int t : domain_.vertex_triangles.row(v)) {
      if (!domain_.is_chart_triangle(t) || !(domain_.surface[t].area > 0.0)) continue;
      const UVTriangle uv = triangle_uv(t, v, p);
      const int k = corner_of(domain_.triangles[t], v);
      metric_.residuals(domain_.surface[t], uv, residuals, jacobian);
      const double area = domain_.surface[t].area;
      for (int i = 0; i < n; ++i) {
        const Vec2 dr(jacobian[6 * i + 2 * k], jacobian[6 * i + 2 * k + 1]);
        gradient += 2.0 * area * residuals[i] * dr;
        hessian += 2.0 * area * dr * dr.transpose();
      }
    }
    return;
  }
  gradient = local_gradient(v, global, p);
  // Finite differences of the analytic gradient, at a step relative to the one-ring's size.
  double scale = 0.0;
  int count = 0;
  for (int t : domain_.vertex_triangles.row(v))
    for (int w : domain_.triangles[t]) {
      scale += (domain_.uv[w] - p).norm();
      ++count;
    }
  const double h = 1e-5 * (count > 0 ? scale / count : 1.0);
  for (int axis = 0; axis < 2; ++axis) {
    Vec2 step = Vec2::Zero();
    step[axis] = h;
    hessian.col(axis) = (local_gradient(v, global, p + step) - local_gradient(v, global, p - step)) / (2.0 * h);
  }
  hessian = 0.5 * (hessian + hessian.transpose()).eval();
  // Keep the model convex: clamp negative curvature to a small positive one.
  Eigen::SelfAdjointEigenSolver<Matrix2> eigen(hessian);
  Eigen::Vector2d values = eigen.eigenvalues();
  const double floor = 1e-8 * std::max(1.0, values.cwiseAbs().maxCoeff());
  values = values.cwiseMax(floor);
  hessian = eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
}

double UnfoldingObjective::gradient(std::vector<double>& gradient) const {
  gradient.assign(2 * domain_.uv.size(), 0.0);
  std::vector<double> area_grad(scaled_ ? gradient.size() : 0, 0.0);
  Sums s;
  for (int t = 0; t < static_cast<int>(domain_.triangles.size()); ++t) {
    const Face& f = domain_.triangles[t];
    const UVTriangle uv = {domain_.uv[f[0]], domain_.uv[f[1]], domain_.uv[f[2]]};
    const double area = signed_area(uv);
    if (!is_well_oriented(uv)) return kInfinity;
    if (!domain_.is_chart_triangle(t)) continue;
    s.uv_area += area;
    if (!(domain_.surface[t].area > 0.0)) continue;
    Vector6 g;
    s.stretch += domain_.surface[t].area * metric_.energy(domain_.surface[t], uv, g);
    for (int k = 0; k < 3; ++k) {
      gradient[2 * f[k]] += domain_.surface[t].area * g[2 * k];
      gradient[2 * f[k] + 1] += domain_.surface[t].area * g[2 * k + 1];
      if (scaled_) {
        const Vec2 ag = area_gradient(uv, k);
        area_grad[2 * f[k]] += ag.x();
        area_grad[2 * f[k] + 1] += ag.y();
      }
    }
  }
  if (scaled_)
    for (size_t i = 0; i < gradient.size(); ++i)
      gradient[i] = (s.uv_area * gradient[i] + s.stretch * area_grad[i]) / domain_.surface_area;
  for (size_t v = 0; v < domain_.uv.size(); ++v)
    if (!domain_.movable[v]) gradient[2 * v] = gradient[2 * v + 1] = 0.0;
  return value(s);
}

}  // namespace fa
