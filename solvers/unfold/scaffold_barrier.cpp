#include "solvers/unfold/scaffold_barrier.hpp"

#include <cmath>
#include <limits>

#include "metrics/symmetric_dirichlet.hpp"

namespace fa {

std::vector<SurfaceTriangle> scaffold_rest_shapes(const UnfoldingDomain& domain) {
  std::vector<SurfaceTriangle> rest(domain.triangles.size() - domain.num_chart_triangles);
  for (size_t s = 0; s < rest.size(); ++s) {
    const Face& f = domain.triangles[domain.num_chart_triangles + s];
    // flatten_triangle of the triangle in its own plane: its height from the cross product, so
    // that a sliver (a nearly straight stretch of boundary) keeps a rest shape of nonzero height
    // (a zero one makes the barrier +inf at every step, which stalls the optimizer for good).
    auto lift = [&](int v) { return Vec3(domain.uv[v].x(), domain.uv[v].y(), 0.0); };
    rest[s] = flatten_triangle(lift(f[0]), lift(f[1]), lift(f[2]));
  }
  return rest;
}

double scaffold_barrier_weight(double relative_weight, double chart_energy, const UnfoldingDomain& domain) {
  return relative_weight * chart_energy / domain.surface_area;
}

double scaffold_barrier_at_rest(const std::vector<SurfaceTriangle>& rest, double weight) {
  double rest_area = 0.0;
  for (const SurfaceTriangle& shape : rest) rest_area += shape.area;
  return weight * 4.0 * rest_area;  // symmetric Dirichlet of an isometry is 4
}

double scaffold_barrier(const UnfoldingDomain& domain, const std::vector<SurfaceTriangle>& rest, double weight,
                        std::vector<double>* gradient) {
  const SymmetricDirichletMetric barrier;
  double sum = 0.0;
  Vector6 local;
  for (size_t s = 0; s < rest.size(); ++s) {
    const Face& f = domain.triangles[domain.num_chart_triangles + s];
    const UVTriangle uv = {domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]};
    if (!(signed_area(uv) > 0.0)) return std::numeric_limits<double>::infinity();
    if (!gradient) {
      sum += rest[s].area * barrier.energy(rest[s], uv);
      continue;
    }
    sum += rest[s].area * barrier.energy(rest[s], uv, local);
    for (int k = 0; k < 3; ++k) {
      (*gradient)[2 * f[k]] += weight * rest[s].area * local[2 * k];
      (*gradient)[2 * f[k] + 1] += weight * rest[s].area * local[2 * k + 1];
    }
  }
  return weight * sum;
}

}  // namespace fa
