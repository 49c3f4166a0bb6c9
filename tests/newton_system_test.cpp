#include "solvers/optimize/newton_system.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <link.h>

#include <climits>
#include <cstdlib>
#include <string>
#include <thread>

#include "solvers/optimize/serial_blas.hpp"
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
  for (int round = 0; round < 4; ++round) {
    if (round == 1 || round == 2) problem.move(round);
    if (round == 3) problem.fix(problem.domain.num_chart_vertices / 2);
    bool solved_kept = false, solved_fresh = false, solved_simplicial = false;
    const Eigen::VectorXd a = problem.solve(kept, solved_kept);
    const Eigen::VectorXd b = problem.solve(fresh, solved_fresh);
    const Eigen::VectorXd c = problem.solve(simplicial, solved_simplicial);
    ASSERT_TRUE(solved_kept && solved_fresh && solved_simplicial) << round;
    EXPECT_LT((a - c).norm(), 1e-7 * c.norm()) << round;
    EXPECT_LT((b - c).norm(), 1e-7 * c.norm()) << round;
  }
  // The scaffold moved with the boundary: the pattern was rebuilt (rebuild fraction 0), then the
  // variables changed; only the first analysis of the kept system ordered.
  EXPECT_GT(kept.analyses(), 2);
  EXPECT_EQ(kept.orderings(), 1);
  EXPECT_EQ(fresh.orderings(), fresh.analyses());
  EXPECT_EQ(simplicial.orderings(), 0);
}

TEST(NewtonSystem, SupernodalSystemsOrderedByAmdOrByNestedDissectionSolveAsTheSimplicialSolver) {
  NewtonProblem problem;
  NewtonSolveOptions amd = supernodal(1.0), nested = supernodal(1.0), simplicial_options;
  amd.ordering_min_unknowns = 1 << 30;
  nested.ordering_min_unknowns = 0;
  simplicial_options.supernodal_min_unknowns = 1 << 30;
  NewtonSystem by_amd(amd), by_nested(nested), simplicial(simplicial_options);
  bool solved_amd = false, solved_nested = false, solved_simplicial = false;
  const Eigen::VectorXd a = problem.solve(by_amd, solved_amd);
  const Eigen::VectorXd b = problem.solve(by_nested, solved_nested);
  const Eigen::VectorXd c = problem.solve(simplicial, solved_simplicial);
  ASSERT_TRUE(solved_amd && solved_nested && solved_simplicial);
  EXPECT_LT((a - c).norm(), 1e-7 * c.norm());
  EXPECT_LT((b - c).norm(), 1e-7 * c.norm());
  EXPECT_EQ(by_amd.orderings(), 1);
  EXPECT_EQ(by_nested.orderings(), 1);
}

// Projected Newton solves for its step and for H⁻¹∇A with one factorization, as two columns.
TEST(NewtonSystem, ColumnsSolvedTogetherAreEachColumnSolvedAlone) {
  NewtonProblem problem;
  NewtonSolveOptions simplicial_options;
  simplicial_options.supernodal_min_unknowns = 1 << 30;
  for (const NewtonSolveOptions& options : {supernodal(1.0), simplicial_options}) {
    NewtonSystem system(options);
    bool solved = false;
    const Eigen::VectorXd first = problem.solve(system, solved);
    ASSERT_TRUE(solved);
    Eigen::MatrixXd columns(problem.unknowns, 2), together;
    columns.col(0) = problem.rhs();
    for (int i = 0; i < problem.unknowns; ++i) columns(i, 1) = std::cos(0.11 * i) - 0.3;
    ASSERT_TRUE(system.solve(columns, together));
    Eigen::VectorXd second;
    ASSERT_TRUE(system.solve(Eigen::VectorXd(columns.col(1)), second));
    ASSERT_EQ(together.cols(), 2);
    EXPECT_LT((together.col(0) - first).norm(), 1e-12 * first.norm());
    EXPECT_LT((together.col(1) - second).norm(), 1e-12 * second.norm());
    EXPECT_GT((first - second).norm(), 0.1 * first.norm());  // two right-hand sides, two answers
  }
}

// CHOLMOD binds its BLAS calls to the first library in the process that defines them. Debian's
// Ceres package names ATLAS's libf77blas and libatlas too; unless the build drops them they come
// first, and the system's choice of libblas.so.3 (update-alternatives) is ignored.
TEST(NewtonSystem, TheSupernodalFactorizationUsesTheSystemsLibblas) {
  NewtonProblem problem;
  NewtonSystem system(supernodal(1.0));
  bool solved = false;
  problem.solve(system, solved);
  ASSERT_TRUE(solved);
  void* libblas = dlopen("libblas.so.3", RTLD_NOW | RTLD_NOLOAD);
  if (!libblas) GTEST_SKIP() << "CHOLMOD's BLAS is not a libblas.so.3: " << blas_library();
  link_map* map = nullptr;
  ASSERT_EQ(dlinfo(libblas, RTLD_DI_LINKMAP, &map), 0);
  char resolved[PATH_MAX];
  ASSERT_NE(realpath(map->l_name, resolved), nullptr);
  const std::string selected = resolved, in_use = blas_library();
  dlclose(libblas);
  auto is_atlas = [](const std::string& path) {
    return path.find("atlas") != std::string::npos || path.find("libf77blas") != std::string::npos;
  };
  if (is_atlas(selected)) GTEST_SKIP() << "the system's BLAS is ATLAS";
  EXPECT_FALSE(is_atlas(in_use)) << in_use << " takes the calls, not " << selected;
}

TEST(NewtonSystem, OpenBlasRunsEachCallOfAFactorizationOnItsCallingThread) {
  using GetThreads = int (*)();
  auto get_threads = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  if (!get_threads) GTEST_SKIP() << "the BLAS is not OpenBLAS: " << blas_library();
  NewtonProblem problem;
  NewtonSystem system(supernodal(1.0));
  bool solved = false;
  problem.solve(system, solved);
  ASSERT_TRUE(solved);
  EXPECT_EQ(get_threads(), 1);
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

TEST(NewtonSystem, OrderingsOnTwoThreadsAtOnceGiveTheStepOfAnOrderingAlone) {
  // METIS, which orders for CHOLMOD's nested dissection, draws from the C library's one random
  // sequence: two orderings at once must not interleave their draws, or the ordering, and with
  // it the step's rounding, would depend on timing.
  const NewtonProblem problem(60);
  for (FillOrdering ordering : {FillOrdering::NestedDissection, FillOrdering::Metis}) {
    NewtonSolveOptions options = supernodal(1.0);
    options.ordering = ordering;
    NewtonSystem alone(options);
    bool solved = false;
    const Eigen::VectorXd expected = problem.solve(alone, solved);
    ASSERT_TRUE(solved);
    for (int round = 0; round < 6; ++round) {
      Eigen::VectorXd steps[2];
      bool solved_on[2] = {false, false};
      std::thread threads[2];
      for (int k = 0; k < 2; ++k)
        threads[k] = std::thread([&, k] {
          NewtonSystem system(options);
          steps[k] = problem.solve(system, solved_on[k]);
        });
      for (std::thread& thread : threads) thread.join();
      for (int k = 0; k < 2; ++k) {
        ASSERT_TRUE(solved_on[k]);
        EXPECT_EQ(steps[k], expected) << static_cast<int>(ordering) << " round " << round << " thread " << k;
      }
    }
  }
}

}  // namespace
}  // namespace fa
