#include "solvers/newton_system.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "metrics/green_lagrange.hpp"
#include "metrics/symmetric_dirichlet.hpp"
#include "solvers/floater.hpp"
#include "solvers/scaffold_barrier.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

// Projected Newton's system on a real chart: the curved patch with its filled hole, Floater's map
// and the scaffold; the chart's Green-Lagrange Hessians and the scaffold barrier's.
struct Problem {
  UnfoldingDomain domain;
  std::vector<int> variable;
  int unknowns = 0;

  Problem() {
    const Chart chart = fixtures::wavy_patch_with_filled_hole(40);
    domain = make_unfolding_domain(chart, floater_parameterization(chart.mesh, "wavy"), ScaffoldOptions{}, "wavy");
    variable.assign(domain.uv.size(), -1);
    for (size_t v = 0; v < domain.uv.size(); ++v)
      if (domain.movable[v] && domain.vertex_triangles.row_size(static_cast<int>(v)) > 0) variable[v] = unknowns++;
    unknowns *= 2;
  }

  // Moves the chart's vertices a little and rebuilds the scaffold, which then joins other pairs.
  void move(std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-0.002, 0.002);
    const std::vector<Vec2> before = domain.uv;
    for (int v = 0; v < domain.num_chart_vertices; ++v) domain.uv[v] += Vec2(jitter(random), jitter(random));
    if (!domain_is_embedded(domain)) domain.uv = before;
    retriangulate_scaffold(domain);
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

  // Prepares, assembles and solves for a fixed right-hand side. The ridge is far above projected
  // Newton's (1e-9 of the mean diagonal), so that the rigid motions, which the energy does not see,
  // leave the system well conditioned and the solvers can be compared to near rounding.
  Eigen::VectorXd solve(NewtonSystem& system, bool& solved, double sign = 1.0) const {
    system.prepare(domain, variable, unknowns, 0.0);
    system.assemble(blocks(sign));
    double mean_diagonal = 0.0;
    for (int i = 0; i < unknowns; ++i) mean_diagonal += std::abs(system.diagonal(i)) / unknowns;
    for (int i = 0; i < unknowns; ++i) system.diagonal(i) += sign * 1e-3 * mean_diagonal;
    Eigen::VectorXd rhs(unknowns), x;
    for (int i = 0; i < unknowns; ++i) rhs[i] = std::sin(0.37 * i) + 0.2;
    solved = system.solve(rhs, x);
    return x;
  }
};

NewtonSolveOptions supernodal(double reorder_fill_growth) {
  NewtonSolveOptions options;
  options.supernodal_min_unknowns = 0;
  options.reorder_fill_growth = reorder_fill_growth;
  return options;
}

TEST(NewtonSystem, AKeptOrderingSolvesARebuiltPatternAsAFreshOrderingAndTheSimplicialSolverDo) {
  Problem problem;
  NewtonSystem kept(supernodal(1e9)), fresh(supernodal(1.0));
  NewtonSolveOptions simplicial_options;
  simplicial_options.supernodal_min_unknowns = 1 << 30;
  NewtonSystem simplicial(simplicial_options);
  for (int round = 0; round < 3; ++round) {
    if (round > 0) problem.move(round);
    bool solved_kept = false, solved_fresh = false, solved_simplicial = false;
    const Eigen::VectorXd a = problem.solve(kept, solved_kept);
    const Eigen::VectorXd b = problem.solve(fresh, solved_fresh);
    const Eigen::VectorXd c = problem.solve(simplicial, solved_simplicial);
    ASSERT_TRUE(solved_kept && solved_fresh && solved_simplicial) << round;
    EXPECT_LT((a - c).norm(), 1e-7 * c.norm()) << round;
    EXPECT_LT((b - c).norm(), 1e-7 * c.norm()) << round;
  }
  // The scaffold moved with the boundary: the pattern was rebuilt (rebuild fraction 0), and only
  // the first analysis of the kept system ordered.
  EXPECT_GT(kept.analyses(), 1);
  EXPECT_EQ(kept.orderings(), 1);
  EXPECT_EQ(fresh.orderings(), fresh.analyses());
  EXPECT_EQ(simplicial.orderings(), 0);
}

TEST(NewtonSystem, EveryOrderingAndRelaxationGivesTheSameStep) {
  Problem problem;
  NewtonSystem reference(supernodal(1.0));
  bool solved = false;
  const Eigen::VectorXd expected = problem.solve(reference, solved);
  ASSERT_TRUE(solved);
  for (FillOrdering ordering :
       {FillOrdering::Automatic, FillOrdering::Amd, FillOrdering::Metis, FillOrdering::NestedDissection})
    for (double relaxation : {1.0, 4.0}) {
      NewtonSolveOptions options = supernodal(1.2);
      options.ordering = ordering;
      options.supernode_relaxation = relaxation;
      NewtonSystem system(options);
      const Eigen::VectorXd x = problem.solve(system, solved);
      ASSERT_TRUE(solved);
      EXPECT_LT((x - expected).norm(), 1e-7 * expected.norm()) << static_cast<int>(ordering) << " " << relaxation;
    }
}

TEST(NewtonSystem, AnIndefiniteMatrixFailsTheSupernodalFactorizationInsteadOfGivingAStep) {
  Problem problem;
  NewtonSystem system(supernodal(1.2));
  bool solved = true;
  problem.solve(system, solved, -1.0);
  EXPECT_FALSE(solved);
  // The same system recovers once the matrix is definite again.
  problem.solve(system, solved, 1.0);
  EXPECT_TRUE(solved);
}

}  // namespace
}  // namespace fa
