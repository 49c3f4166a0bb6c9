#include "solvers/scaffold_barrier.hpp"

#include <cmath>
#include <limits>

#include "metrics/symmetric_dirichlet.hpp"

namespace fa {

std::vector<SurfaceTriangle> scaffold_rest_shapes(const UnfoldingDomain& domain) {
  std::vector<SurfaceTriangle> rest(domain.triangles.size() - domain.num_chart_triangles);
  for (size_t s = 0; s < rest.size(); ++s) {
    const Face& f = domain.triangles[domain.num_chart_triangles + s];
    // In the plane's own frame, the height from the cross product: flatten_triangle's height,
    // √(|e2|² − along²), cancels to exactly 0 on a sliver thinner than ~1e-8 (a nearly straight
    // stretch of boundary), and a rest shape of zero height makes the barrier +inf at every
    // step, which stalls the optimizer for good.
    const Vec2 e1 = domain.uv[f[1]] - domain.uv[f[0]], e2 = domain.uv[f[2]] - domain.uv[f[0]];
    const double length = e1.norm(), cross = e1.x() * e2.y() - e1.y() * e2.x();
    rest[s].area = 0.5 * std::abs(cross);
    rest[s].q1 = Vec2(length, 0.0);
    rest[s].q2 = length > 0.0 ? Vec2(e1.dot(e2) / length, std::abs(cross) / length) : Vec2(0.0, e2.norm());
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
