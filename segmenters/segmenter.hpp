#pragma once
// The Segmenter plug-in interface: one connected, manifold, orientable component in, disk-shaped
// charts out. Implementations register under a name in Registry<Segmenter>.

#include <cstdint>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "core/progress.hpp"
#include "core/registry.hpp"

namespace fa {

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  virtual std::string name() const = 0;
  //! Every face of `component` appears in exactly one chart; every chart is a topological disk.
  //! \throw TopologyError when the component cannot be segmented (naming the problem).
  virtual Segmentation segment(const Mesh& component, Progress& progress) const = 0;
  //! The same with a seed for the segmenter's random choices; one without any ignores it.
  virtual Segmentation seeded_segment(const Mesh& component, std::uint64_t seed, Progress& progress) const {
    (void)seed;
    return segment(component, progress);
  }
  //! The random choices the seed reaches with these options, for the report ("agd start").
  virtual std::vector<std::string> seeded_choices() const { return {}; }
};

using SegmenterRegistry = Registry<Segmenter>;

//! Registers the segmenters of this folder (idempotent).
void register_segmenters();

}  // namespace fa
