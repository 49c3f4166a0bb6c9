#include "solvers/newton_system.hpp"

#include <gtest/gtest.h>

#include "tests/newton_fixtures.hpp"

namespace fa {
namespace {

using fixtures::NewtonProblem;

NewtonSolveOptions supernodal(double reorder_fill_growth) {
  NewtonSolveOptions options;
  options.supernodal_min_unknowns = 0;
  options.reorder_fill_growth = reorder_fill_growth;
  return options;
}

TEST(NewtonSystem, AKeptOrderingSolvesARebuiltPatternAsAFreshOrderingAndTheSimplicialSolverDo) {
  NewtonProblem problem;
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
  NewtonProblem problem;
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
  NewtonProblem problem;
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
