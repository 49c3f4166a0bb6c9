#pragma once
// Projected Newton's system on a real chart (tests and benchmarks of solvers/optimize/newton_system).

#include <cmath>
#include <random>

#include "metrics/green_lagrange.hpp"
#include "metrics/symmetric_dirichlet.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/optimize/newton_system.hpp"
#include "solvers/unfold/scaffold_barrier.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa::fixtures {

// Projected Newton's system on a real chart: the curved patch with its filled hole, Floater's map
// and the scaffold; the chart's Green-Lagrange Hessians and the scaffold barrier's.
struct NewtonProblem {
  UnfoldingDomain domain;
  std::vector<int> variable;
  int unknowns = 0;

  explicit NewtonProblem(int n = 40) {
    const Chart chart = wavy_patch_with_filled_hole(n);
    domain = make_unfolding_domain(chart, floater_parameterization(chart.mesh, "wavy"), ScaffoldOptions{}, "wavy");
    variable.assign(domain.uv.size(), -1);
    for (size_t v = 0; v < domain.uv.size(); ++v)
      if (domain.movable[v] && domain.vertex_triangles.row_size(static_cast<int>(v)) > 0) variable[v] = unknowns++;
    unknowns *= 2;
  }

  // Moves the chart's vertices by up to `amplitude` and rebuilds the scaffold, which then joins
  // other pairs (the move is undone if it would flip a triangle).
  void move(std::uint32_t seed, double amplitude = 0.002) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-amplitude, amplitude);
    const std::vector<Vec2> before = domain.uv;
    for (int v = 0; v < domain.num_chart_vertices; ++v) domain.uv[v] += Vec2(jitter(random), jitter(random));
    if (!domain_is_embedded(domain)) domain.uv = before;
    retriangulate_scaffold(domain);
  }

  // Fixes a vertex: the variables change (as when a filler vertex leaves the scaffold).
  void fix(int vertex) {
    domain.movable[vertex] = 0;
    variable.assign(domain.uv.size(), -1);
    unknowns = 0;
    for (size_t v = 0; v < domain.uv.size(); ++v)
      if (domain.movable[v] && domain.vertex_triangles.row_size(static_cast<int>(v)) > 0) variable[v] = unknowns++;
    unknowns *= 2;
  }

  std::vector<Matrix6> blocks(double sign = 1.0) const {
    const GreenLagrangeMetric metric;
    const SymmetricDirichletMetric barrier;
    const std::vector<SurfaceTriangle> rest = scaffold_rest_shapes(domain);
    std::vector<Matrix6> result(domain.triangles.size());
    for (size_t t = 0; t < domain.triangles.size(); ++t) {
      const Face& f = domain.triangles[t];
      const UVTriangle uv = {domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]};
      result[t] = sign * (domain.is_chart_triangle(static_cast<int>(t))
                              ? projected_triangle_hessian(metric, domain.surface[t], uv)
                              : 0.03 * projected_triangle_hessian(barrier, rest[t - domain.num_chart_triangles], uv));
    }
    return result;
  }

  // Prepares (rebuilding the pattern if the scaffold joins any new pair) and assembles the
  // system. The ridge is far above projected Newton's (1e-9 of the mean diagonal), so that the
  // rigid motions, which the energy does not see, leave the system well conditioned and the
  // solvers can be compared to near rounding.
  void assemble(NewtonSystem& system, double sign = 1.0) const {
    system.prepare(domain, variable, unknowns, 0.0);
    system.assemble(blocks(sign));
    double mean_diagonal = 0.0;
    for (int i = 0; i < unknowns; ++i) mean_diagonal += std::abs(system.diagonal(i)) / unknowns;
    for (int i = 0; i < unknowns; ++i) system.diagonal(i) += sign * 1e-3 * mean_diagonal;
  }

  Eigen::VectorXd rhs() const {
    Eigen::VectorXd b(unknowns);
    for (int i = 0; i < unknowns; ++i) b[i] = std::sin(0.37 * i) + 0.2;
    return b;
  }

  Eigen::VectorXd solve(NewtonSystem& system, bool& solved, double sign = 1.0) const {
    assemble(system, sign);
    Eigen::VectorXd x;
    solved = system.solve(rhs(), x);
    return x;
  }
};

}  // namespace fa::fixtures
