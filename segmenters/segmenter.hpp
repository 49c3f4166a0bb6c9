#pragma once
// The Segmenter plug-in interface: one connected, manifold, orientable component in, disk-shaped
// charts out. Implementations register under a name in Registry<Segmenter>.

#include <string>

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
};

using SegmenterRegistry = Registry<Segmenter>;

//! Registers the segmenters of this folder (idempotent).
void register_segmenters();

}  // namespace fa
