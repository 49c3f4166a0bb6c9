#include "segmenters/segmenter.hpp"
#include "segmenters/disk_cut.hpp"

#include <mutex>

#include "segmenters/feature_segmenter.hpp"

namespace fa {

void register_segmenters() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Each segmenter adds itself here: SegmenterRegistry::instance().add(name, description, factory).
    SegmenterRegistry::instance().add("disk-cut", "baseline: each component cut into one disk along shortest paths",
                                      [](OptionReader&) { return std::make_unique<DiskCutSegmenter>(); });
    SegmenterRegistry::instance().add(
        "feature", "Zhang et al. 2005: genus reduction, feature regions, linear/flat/baseball patches",
        [](OptionReader& options) -> std::unique_ptr<Segmenter> {
          return std::make_unique<FeatureSegmenter>(FeatureSegmenterOptions::read(options));
        });
  });
}

}  // namespace fa
