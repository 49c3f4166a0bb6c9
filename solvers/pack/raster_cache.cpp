#include "solvers/pack/raster_cache.hpp"

#include <tbb/parallel_for.h>

#include <cstdint>

namespace fa {

const std::vector<RasterizedChart>& RasterCache::at(double scale, const std::vector<std::vector<int>>& variations) {
  std::vector<RasterizedChart>& rasters = rasters_[scale];
  if (rasters.empty()) rasters.resize(prepared_.size());
  tbb::parallel_for(0, static_cast<int>(prepared_.size()), [&](int i) {
    RasterizedChart& raster = rasters[i];
    const size_t frames = prepared_[i].frames.size();
    if (raster.frame_done.empty()) {
      raster.base_width.resize(frames);
      raster.base_height.resize(frames);
      raster.masks.resize(frames * kGridSymmetries);
      raster.frame_done.resize(frames, false);
    }
    for (const int variation : variations[i]) {
      const size_t f = variation / kGridSymmetries;
      if (raster.frame_done[f]) continue;
      const std::vector<std::uint8_t> cells =
          rasterize_frame(charts_[prepared_[i].index], prepared_[i], prepared_[i].frames[f], scale,
                          raster.base_width[f], raster.base_height[f]);
      std::vector<CellMask> masks =
          make_masks(cells, raster.base_width[f], raster.base_height[f], symmetries_);
      for (size_t k = 0; k < symmetries_.size(); ++k)
        raster.masks[f * kGridSymmetries + symmetries_[k]] = std::move(masks[k]);
      raster.frame_done[f] = true;
    }
  });
  return rasters;
}

}  // namespace fa
