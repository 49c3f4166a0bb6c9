#include "solvers/pack/grid_packer.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/parameterizer.hpp"
#include "solvers/optimize/ceres_optimizer.hpp"
#include "solvers/unfold/floater_parameterizer.hpp"
#include "solvers/optimize/optimizer.hpp"
#include "solvers/optimize/parallel_newton.hpp"
#include "solvers/optimize/projected_newton.hpp"
#include "solvers/optimize/random_line_search.hpp"
#include "solvers/unfold/scaffold_parameterizer.hpp"
#include "solvers/pack/shelf_packer.hpp"

#include <mutex>

namespace fa {
namespace {

// An optimizer whose options struct reads itself from its YAML section.
template <class OptimizerType, class Options>
void add_optimizer(const std::string& name, const std::string& description) {
  OptimizerRegistry::instance().add(name, description, [](OptionReader& reader) {
    Options options;
    options.read(reader);
    return std::make_unique<OptimizerType>(options);
  });
}

}  // namespace

void register_solvers() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Each parameterizer, optimizer and packer adds itself here.
    PackerRegistry::instance().add(
        "grid", "grid canvas, 8 orientations, largest first (Zhang et al. 2005, section 5)",
        [](OptionReader& options) { return std::make_unique<GridPacker>(read_grid_packer_options(options)); });
    PackerRegistry::instance().add(
        "shelf", "baseline: uniform texel density, next-fit shelves by decreasing height",
        [](OptionReader& options) { return std::make_unique<ShelfPacker>(read_shelf_packer_options(options)); });
    ParameterizerRegistry::instance().add(
        "floater", "Floater 1997 shape-preserving map, boundary on a circle (no optimization)",
        [](OptionReader&) { return std::make_unique<FloaterParameterizer>(); });
    ParameterizerRegistry::instance().add(
        "scaffold", "paper 4: initial map + scaffold triangles + optimizer minimizing a stretch metric",
        [](OptionReader& options) { return ScaffoldParameterizer::from_options(options); });
    add_optimizer<RandomLineSearchOptimizer, RandomLineSearchOptions>(
        "random-line-search", "paper / Sander 2001: one vertex at a time along a random line");
    add_optimizer<ParallelNewtonOptimizer, ParallelNewtonOptions>(
        "parallel-newton", "vertex-local Newton moves on colour classes in parallel (fast path)");
    add_optimizer<ProjectedNewtonOptimizer, ProjectedNewtonOptions>(
        "projected-newton", "global projected Newton, scaffold barrier, flip-free line search (fast path)");
    add_optimizer<CeresOptimizer, CeresOptimizerOptions>(
        "ceres", "Ceres: Levenberg-Marquardt for sums of squares, L-BFGS otherwise");
  });
}

}  // namespace fa
