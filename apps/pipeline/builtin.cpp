#include "apps/pipeline/builtin.hpp"

#include "metrics/register.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/pack/packer.hpp"

namespace fa {

void register_builtin_plugins() {
  register_metrics();
  register_solvers();
  register_segmenters();
}

}  // namespace fa
