#include "solvers/unfold/unfolding_objective.hpp"

#include <atomic>
#include <cmath>

#include <Eigen/Eigenvalues>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"

namespace fa {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Domains from this many triangles are measured in parallel (in blocks of kParallelGrain): below,
// a chart's whole sum costs about what spreading it over threads does.
constexpr int kParallelTriangles = 2048;
constexpr int kParallelGrain = 512;
constexpr UnfoldingObjective::Sums kFlipped = {{kInfinity, kInfinity, kInfinity, kInfinity}, kInfinity};

// d(signed area)/d(corner k) of a UV triangle.
Vec2 area_gradient(const UVTriangle& uv, int k) {
  const Vec2 w = uv[(k + 1) % 3] - uv[(k + 2) % 3];
  return 0.5 * Vec2(w.y(), -w.x());
}

UVTriangle scaled(UVTriangle uv, double factor) {
  for (Vec2& p : uv) p *= factor;
  return uv;
}

}  // namespace

UnfoldingObjective::Sums UnfoldingObjective::Sums::moved(const Sums& before, const Sums& after) const {
  Sums s;
  for (int k = 0; k < 4; ++k) s.terms[k] = terms[k] - before.terms[k] + after.terms[k];
  s.uv_area = uv_area - before.uv_area + after.uv_area;
  return s;
}

UnfoldingObjective::UnfoldingObjective(const UnfoldingDomain& domain, const StretchMetric& metric)
    : domain_(domain),
      metric_(metric),
      scaled_(domain.scale == UnfoldingScale::SurfaceArea || metric.needs_global_scale()) {
  if (scaled_ && !metric.scale_terms(Matrix2::Identity()))
    throw ConfigError("chart '" + domain.chart_name + "': metric '" + metric.name() +
                      "' cannot be measured at the chart's 3D area (no closed form under scaling); use scale: absolute");
}

UVTriangle UnfoldingObjective::triangle_uv(int t, int v, const Vec2& p) const {
  const Face& f = domain_.triangles[t];
  UVTriangle uv = {domain_.uv[f[0]], domain_.uv[f[1]], domain_.uv[f[2]]};
  for (int k = 0; k < 3; ++k)
    if (f[k] == v) uv[k] = p;
  return uv;
}

void UnfoldingObjective::add_triangle(int t, const UVTriangle& uv, Sums& sums) const {
  sums.uv_area += signed_area(uv);
  const SurfaceTriangle& surface = domain_.surface[t];
  if (!(surface.area > 0.0)) return;
  if (!scaled_) {
    sums.terms[1] += surface.area * metric_.energy(surface, uv);
    return;
  }
  const ScaleTerms terms = *metric_.scale_terms(surface_jacobian(surface, uv));
  for (int k = 0; k < 4; ++k) sums.terms[k] += surface.area * terms[k];
}

UnfoldingObjective::Sums UnfoldingObjective::sums() const {
  const int num_triangles = static_cast<int>(domain_.triangles.size());
  auto uv_of = [&](int t) {
    const Face& f = domain_.triangles[t];
    return UVTriangle{domain_.uv[f[0]], domain_.uv[f[1]], domain_.uv[f[2]]};
  };
  Sums s;
  if (num_triangles < kParallelTriangles) {
    for (int t = 0; t < num_triangles; ++t) {
      const UVTriangle uv = uv_of(t);
      if (!is_well_oriented(uv)) return kFlipped;
      if (domain_.is_chart_triangle(t)) add_triangle(t, uv, s);
    }
    return s;
  }
  // Each chart triangle's own sums measured in parallel, then added up in triangle order: the
  // very additions of the loop above (a triangle's sums start from zero, so each is exactly its
  // addends), so the same bits for any number of threads.
  std::vector<Sums> own(domain_.num_chart_triangles);
  std::atomic<bool> flipped{false};
  tbb::parallel_for(tbb::blocked_range<int>(0, num_triangles, kParallelGrain), [&](const tbb::blocked_range<int>& r) {
    for (int t = r.begin(); t < r.end() && !flipped.load(std::memory_order_relaxed); ++t) {
      const UVTriangle uv = uv_of(t);
      if (!is_well_oriented(uv))
        flipped.store(true, std::memory_order_relaxed);
      else if (domain_.is_chart_triangle(t))
        add_triangle(t, uv, own[t]);
    }
  });
  if (flipped.load()) return kFlipped;
  for (const Sums& o : own) {
    // A term a triangle did not add is +0, and adding +0 changes no sum (none is ever −0).
    s.uv_area += o.uv_area;
    for (int k = 0; k < 4; ++k) s.terms[k] += o.terms[k];
  }
  return s;
}

double UnfoldingObjective::value(const Sums& s) const {
  for (double term : s.terms)
    if (!std::isfinite(term)) return kInfinity;
  if (!scaled_) return s.terms[1];
  if (!(s.uv_area > 0.0)) return kInfinity;
  return scaled_density(s.terms, s.uv_area / domain_.surface_area);
}

double UnfoldingObjective::uv_scale(const Sums& s) const {
  return scaled_ && s.uv_area > 0.0 ? std::sqrt(domain_.surface_area / s.uv_area) : 1.0;
}

double UnfoldingObjective::uv_area() const {
  double area = 0.0;
  for (int t = 0; t < domain_.num_chart_triangles; ++t) {
    const Face& f = domain_.triangles[t];
    area += signed_area(UVTriangle{domain_.uv[f[0]], domain_.uv[f[1]], domain_.uv[f[2]]});
  }
  return area;
}

double UnfoldingObjective::scale_to_surface_area(std::vector<Vec2>& points) const {
  const double area = uv_area();
  if (!(area > 0.0)) return 0.0;
  const double factor = std::sqrt(domain_.surface_area / area);
  for (Vec2& p : points) p *= factor;
  return factor;
}

double UnfoldingObjective::area_derivative(const Sums& s) const {
  if (!scaled_ || !(s.uv_area > 0.0)) return 0.0;
  double d_dr = 0.0;
  scaled_density(s.terms, s.uv_area / domain_.surface_area, &d_dr);
  return d_dr / domain_.surface_area;
}

UnfoldingObjective::Sums UnfoldingObjective::around(int v, const Vec2& p, bool robust_scaffold) const {
  Sums s;
  for (int t : domain_.vertex_triangles.row(v)) {
    const UVTriangle uv = triangle_uv(t, v, p);
    const bool chart = domain_.is_chart_triangle(t);
    if (!(robust_scaffold && !chart ? is_robustly_oriented(uv) : is_well_oriented(uv))) return kFlipped;
    if (chart) add_triangle(t, uv, s);
  }
  return s;
}

UnfoldingObjective::Sums UnfoldingObjective::local(int v, const Vec2& p) const { return around(v, p, false); }

UnfoldingObjective::Sums UnfoldingObjective::trial(int v, const Vec2& p) const { return around(v, p, true); }

double UnfoldingObjective::moved_value(const Sums& global, const Sums& before, const Sums& after) const {
  return value(global.moved(before, after));
}

// The objective is F(u) = Σ A·D(J(λu)) with λ depending on u through A_UV; with λ held fixed its
// gradient is λ·(∇D)(λu), and λ's own dependence adds dF/dA_UV · ∇A_UV (only boundary vertices
// change A_UV).
Vec2 UnfoldingObjective::local_gradient(int v, const Sums& global, const Sums& here, const Vec2& p) const {
  const Sums at_p = scaled_ && p != domain_.uv[v] ? global.moved(here, local(v, p)) : global;
  const double factor = uv_scale(at_p), d_area = area_derivative(at_p);
  Vec2 gradient = Vec2::Zero();
  for (int t : domain_.vertex_triangles.row(v)) {
    if (!domain_.is_chart_triangle(t)) continue;
    const UVTriangle uv = triangle_uv(t, v, p);
    const int k = corner_of(domain_.triangles[t], v);
    if (domain_.surface[t].area > 0.0) {
      Vector6 g;
      metric_.energy(domain_.surface[t], scaled(uv, factor), g);
      gradient += domain_.surface[t].area * factor * g.segment<2>(2 * k);
    }
    if (scaled_) gradient += d_area * area_gradient(uv, k);
  }
  return gradient;
}

void UnfoldingObjective::local_derivatives(int v, const Sums& global, const Sums& here, Vec2& gradient,
                                           Matrix2& hessian, bool gauss_newton) const {
  const Vec2 p = domain_.uv[v];
  if (metric_.is_sum_of_squares() && (!scaled_ || gauss_newton)) {
    // At the layout's scale λ, held fixed (it moves with the boundary's vertices only), a residual
    // r(λu) has the derivative λ·r'(λu); the gradient is then the exact one, which has λ's own
    // term as well.
    gradient.setZero();
    hessian.setZero();
    const double factor = scaled_ ? uv_scale(global) : 1.0;
    const int n = metric_.num_residuals();
    double residuals[8], jacobian[48];
    for (int t : domain_.vertex_triangles.row(v)) {
      if (!domain_.is_chart_triangle(t) || !(domain_.surface[t].area > 0.0)) continue;
      const UVTriangle uv = triangle_uv(t, v, p);
      const int k = corner_of(domain_.triangles[t], v);
      metric_.residuals(domain_.surface[t], scaled_ ? scaled(uv, factor) : uv, residuals, jacobian);
      const double area = domain_.surface[t].area;
      for (int i = 0; i < n; ++i) {
        const Vec2 dr = factor * Vec2(jacobian[6 * i + 2 * k], jacobian[6 * i + 2 * k + 1]);
        if (!scaled_) gradient += 2.0 * area * residuals[i] * dr;
        hessian += 2.0 * area * dr * dr.transpose();
      }
    }
    if (scaled_) gradient = local_gradient(v, global, here, p);
    return;
  }
  gradient = local_gradient(v, global, here, p);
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
    hessian.col(axis) =
        (local_gradient(v, global, here, p + step) - local_gradient(v, global, here, p - step)) / (2.0 * h);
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
  const Sums s = sums();
  const double energy = value(s);
  if (!std::isfinite(energy)) return kInfinity;
  const double factor = uv_scale(s), d_area = area_derivative(s);
  // A chart triangle's gradient with respect to its corners.
  auto corner_gradients = [&](int t) {
    const Face& f = domain_.triangles[t];
    const UVTriangle uv = {domain_.uv[f[0]], domain_.uv[f[1]], domain_.uv[f[2]]};
    const double area = domain_.surface[t].area;
    Vector6 g = Vector6::Zero();
    if (area > 0.0) {
      metric_.energy(domain_.surface[t], scaled(uv, factor), g);
      g *= area * factor;
    }
    for (int k = 0; k < 3; ++k)
      g.segment<2>(2 * k) += scaled_ ? Vec2(d_area * area_gradient(uv, k)) : Vec2::Zero();
    return g;
  };
  auto add_corners = [&](int t, const Vector6& g) {
    const Face& f = domain_.triangles[t];
    for (int k = 0; k < 3; ++k) {
      gradient[2 * f[k]] += g[2 * k];
      gradient[2 * f[k] + 1] += g[2 * k + 1];
    }
  };
  const int num_triangles = domain_.num_chart_triangles;
  if (num_triangles < kParallelTriangles) {
    for (int t = 0; t < num_triangles; ++t) add_corners(t, corner_gradients(t));
  } else {
    // Measured in parallel, added to the vertices in triangle order as above: the same bits.
    std::vector<Vector6> corners(num_triangles);
    tbb::parallel_for(tbb::blocked_range<int>(0, num_triangles, kParallelGrain), [&](const tbb::blocked_range<int>& r) {
      for (int t = r.begin(); t < r.end(); ++t) corners[t] = corner_gradients(t);
    });
    for (int t = 0; t < num_triangles; ++t) add_corners(t, corners[t]);
  }
  for (size_t v = 0; v < domain_.uv.size(); ++v)
    if (!domain_.movable[v]) gradient[2 * v] = gradient[2 * v + 1] = 0.0;
  return energy;
}

double UnfoldingObjective::uv_area_gradient(std::vector<double>& gradient) const {
  gradient.assign(2 * domain_.uv.size(), 0.0);
  double area = 0.0;
  for (int t = 0; t < domain_.num_chart_triangles; ++t) {
    const Face& f = domain_.triangles[t];
    const UVTriangle uv = {domain_.uv[f[0]], domain_.uv[f[1]], domain_.uv[f[2]]};
    area += signed_area(uv);
    for (int k = 0; k < 3; ++k) {
      const Vec2 g = area_gradient(uv, k);
      gradient[2 * f[k]] += g.x();
      gradient[2 * f[k] + 1] += g.y();
    }
  }
  for (size_t v = 0; v < domain_.uv.size(); ++v)
    if (!domain_.movable[v]) gradient[2 * v] = gradient[2 * v + 1] = 0.0;
  return area;
}

}  // namespace fa
