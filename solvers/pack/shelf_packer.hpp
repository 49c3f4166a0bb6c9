#pragma once
// The baseline Packer `shelf`: charts scaled to one texel density, turned upright, sorted by
// height and laid left to right on shelves (rows), the classic next-fit decreasing-height strip
// packing. It stays as the comparison for the paper's grid packer.

#include "solvers/pack/packer.hpp"

namespace fa {

struct ShelfPackerOptions {
  int resolution = 1024;  //!< texels per side of the texture the atlas is packed for
  int gutter = 2;         //!< empty texels around every chart's bounding box at `resolution`
};

//! Reads resolution (>= 16) and gutter (>= 0, < resolution / 4). \throw ConfigError otherwise.
ShelfPackerOptions read_shelf_packer_options(OptionReader& reader);

//! Packs `charts` in place: each chart is scaled so its UV area equals its 3D area (input faces
//! only), turned by 90° when it is taller than wide (no reflection: the winding is kept), and all
//! are placed on shelves of a width chosen to make the layout close to square, then scaled
//! uniformly into [0,1]^2 with `gutter` texels between bounding boxes. Returns `efficiency`
//! (input UV area over the unit square), `shelves`, `scale`. \throw InputError when `charts` is
//! empty or a chart has no input faces or a non-finite uv (naming the chart).
nlohmann::json shelf_pack(std::vector<ChartUV>& charts, const ShelfPackerOptions& options, Progress& progress);

class ShelfPacker : public Packer {
 public:
  explicit ShelfPacker(ShelfPackerOptions options) : options_(options) {}
  std::string name() const override { return "shelf"; }
  nlohmann::json pack(std::vector<ChartUV>& charts, Progress& progress) const override {
    return shelf_pack(charts, options_, progress);
  }

 private:
  ShelfPackerOptions options_;
};

}  // namespace fa
