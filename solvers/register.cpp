#include "solvers/grid_packer.hpp"
#include "solvers/packer.hpp"
#include "solvers/parameterizer.hpp"
#include "solvers/floater_parameterizer.hpp"

#include <mutex>

namespace fa {

void register_solvers() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Each parameterizer, optimizer and packer adds itself here.
    PackerRegistry::instance().add(
        "grid", "grid canvas, 8 orientations, largest first (Zhang et al. 2005, section 5)",
        [](OptionReader& options) { return std::make_unique<GridPacker>(read_grid_packer_options(options)); });
    ParameterizerRegistry::instance().add(
        "floater", "Floater 1997 shape-preserving map, boundary on a circle (no optimization)",
        [](OptionReader&) { return std::make_unique<FloaterParameterizer>(); });
  });
}

}  // namespace fa
