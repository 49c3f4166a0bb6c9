#include "metrics/register.hpp"

#include <mutex>

namespace fa {

void register_metrics() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Each stretch metric adds itself here.
  });
}

}  // namespace fa
