// Cost of one Newton solve of projected Newton (solvers/optimize/newton_system) on a chart of about 34k
// unknowns (a curved 130² patch with a filled hole, Floater's map and the scaffold, like
// kitten_106k's largest chart), per ordering and supernode relaxation: the numeric factorization
// and one solve of an analyzed pattern. (The grid's regular pattern orders well by any method:
// kitten's chart gains more from nested dissection, see bench/README.)

#include <benchmark/benchmark.h>

#include <map>

#include "tests/newton_fixtures.hpp"

namespace fa {
namespace {

struct SolveConfiguration {
  const char* label;
  FillOrdering ordering;
  double relaxation;
};
const SolveConfiguration kConfigurations[] = {
    {"nested dissection, relaxation 2 (default)", FillOrdering::NestedDissection, 2.0},
    {"nested dissection, relaxation 1", FillOrdering::NestedDissection, 1.0},
    {"CHOLMOD's automatic ordering (AMD here), relaxation 1 (session 6)", FillOrdering::Automatic, 1.0},
    {"AMD, relaxation 2", FillOrdering::Amd, 2.0},
    {"METIS, relaxation 2", FillOrdering::Metis, 2.0}};

const fixtures::NewtonProblem& problem() {
  static const fixtures::NewtonProblem instance(130);
  return instance;
}

NewtonSolveOptions options_of(const SolveConfiguration& configuration) {
  NewtonSolveOptions options;
  options.supernodal_min_unknowns = 0;
  options.ordering = configuration.ordering;
  options.supernode_relaxation = configuration.relaxation;
  return options;
}

void BM_NewtonFactorization(benchmark::State& state) {
  const SolveConfiguration& configuration = kConfigurations[state.range(0)];
  NewtonSystem system(options_of(configuration));
  bool solved = false;
  problem().solve(system, solved);  // the analysis
  const Eigen::VectorXd rhs = problem().rhs();
  Eigen::VectorXd x;
  for (auto _ : state) {
    state.PauseTiming();
    problem().assemble(system);
    state.ResumeTiming();
    solved = system.solve(rhs, x) && solved;
  }
  if (!solved) state.SkipWithError("a factorization failed");
  state.SetLabel(configuration.label);
  state.counters["unknowns"] = problem().unknowns;
}
BENCHMARK(BM_NewtonFactorization)->ArgName("configuration")->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

// The simplicial/supernodal threshold (NewtonSolveOptions::supernodal_min_unknowns): numeric
// factorization and one solve of an analyzed pattern, by each solver, on patches of 20² to 130²
// vertices (about 0.8k to 34k unknowns).
void BM_NewtonFactorizationBySize(benchmark::State& state) {
  static std::map<int, fixtures::NewtonProblem> problems;
  const int n = static_cast<int>(state.range(0));
  const fixtures::NewtonProblem& sized = problems.try_emplace(n, n).first->second;
  NewtonSolveOptions options;
  options.supernodal_min_unknowns = state.range(1) ? 0 : 1 << 30;
  NewtonSystem system(options);
  bool solved = false;
  sized.solve(system, solved);  // the analysis
  const Eigen::VectorXd rhs = sized.rhs();
  Eigen::VectorXd x;
  for (auto _ : state) {
    state.PauseTiming();
    sized.assemble(system);
    state.ResumeTiming();
    solved = system.solve(rhs, x) && solved;
  }
  if (!solved) state.SkipWithError("a factorization failed");
  state.SetLabel(state.range(1) ? "supernodal" : "simplicial");
  state.counters["unknowns"] = sized.unknowns;
}
BENCHMARK(BM_NewtonFactorizationBySize)
    ->ArgNames({"side", "supernodal"})
    ->ArgsProduct({{20, 30, 40, 60, 80, 100, 130}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
