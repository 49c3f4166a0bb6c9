#pragma once
// The grid packer's rasters of every chart at each scale its search tries. The search's plans
// revisit scales (every plan after the first starts where the first ended) and share base frames
// (frame 0 is in every plan), so each frame of each chart is rasterized once per scale, with all
// its allowed grid symmetries; memory is the masks' runs, O(rows of all masks) per scale.

#include <map>
#include <vector>

#include "core/chart.hpp"
#include "solvers/pack/cell_canvas.hpp"
#include "solvers/pack/chart_frame.hpp"

namespace fa {

//! A chart rasterized at one scale: per base frame its cell box, per variation its mask.
struct RasterizedChart {
  std::vector<int> base_width, base_height;
  std::vector<CellMask> masks;
  std::vector<bool> frame_done;
};

class RasterCache {
 public:
  //! `symmetries`: the grid symmetries (variation % 8) the packer allows.
  RasterCache(const std::vector<ChartUV>& charts, const std::vector<PreparedChart>& prepared,
              std::vector<int> symmetries)
      : charts_(charts), prepared_(prepared), symmetries_(std::move(symmetries)) {}

  //! The rasters at `scale` with (at least) the masks of `variations` per prepared chart. Charts
  //! are rasterized in parallel; not to be called from two threads at once.
  const std::vector<RasterizedChart>& at(double scale, const std::vector<std::vector<int>>& variations);

 private:
  const std::vector<ChartUV>& charts_;
  const std::vector<PreparedChart>& prepared_;
  std::vector<int> symmetries_;
  std::map<double, std::vector<RasterizedChart>> rasters_;
};

}  // namespace fa
