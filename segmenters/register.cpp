#include "segmenters/segmenter.hpp"
#include "segmenters/disk_cut.hpp"

#include <mutex>

namespace fa {

void register_segmenters() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Each segmenter adds itself here: SegmenterRegistry::instance().add(name, description, factory).
    SegmenterRegistry::instance().add("disk-cut", "baseline: each component cut into one disk along shortest paths",
                                      [](OptionReader&) { return std::make_unique<DiskCutSegmenter>(); });
  });
}

}  // namespace fa
