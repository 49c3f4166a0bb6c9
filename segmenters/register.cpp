#include "segmenters/segmenter.hpp"

#include <mutex>

namespace fa {

void register_segmenters() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Each segmenter adds itself here: SegmenterRegistry::instance().add(name, description, factory).
  });
}

}  // namespace fa
