#include "solvers/packer.hpp"
#include "solvers/parameterizer.hpp"

#include <mutex>

namespace fa {

void register_solvers() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Each parameterizer, optimizer and packer adds itself here.
  });
}

}  // namespace fa
