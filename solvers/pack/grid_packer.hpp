#pragma once
// The packer of Zhang, Mischaikow & Turk 2005, §5: charts are rasterized conservatively onto a
// grid at the texture resolution and placed largest first, each in the orientation and at the
// position that keeps it closest to the lower-left corner (minimizing max(a + m, b + n)); one
// uniform scale then maps the occupied M x M square onto [0,1]^2.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "core/options.hpp"
#include "core/progress.hpp"
#include "solvers/pack/packer.hpp"

namespace fa {

//! How a chart may be turned before it is placed.
enum class ChartRotation {
  Free,     //!< first turned so its minimum-area bounding rectangle is axis aligned, then 90° steps
  Quarter,  //!< only multiples of 90° (the grid's own symmetries)
  None,     //!< kept as the parameterizer laid it out
};

//! How the charts are scaled relative to each other before packing.
enum class ChartScale {
  Uniform,  //!< every chart's UV area is made equal to its 3D area: one texel density everywhere
  Keep,     //!< the relative sizes the parameterizer produced are kept
};

struct GridPackerOptions {
  //! Texels per side of the texture the atlas is packed for; the canvas has this many cells.
  int resolution = 1024;
  //! Empty texels between any two charts at `resolution` (in x and in y), so that bilinear and
  //! mipmapped lookups do not bleed from one chart into its neighbour.
  int gutter = 2;
  //! Allow the four reflected variations. A reflected chart has its UV winding flipped, which
  //! many pipelines reject, so by default the input winding is kept and only rotations are used.
  bool mirroring = false;
  ChartRotation rotation = ChartRotation::Free;
  ChartScale chart_scale = ChartScale::Uniform;
  //! How many placement orders are tried at each scale, the one giving the smallest square kept
  //! (default 3): 1 = largest area first (the paper's), 2 adds longest side first, 3 adds largest
  //! bounding rectangle first. Greedy placement is sensitive to the order: one long chart placed
  //! early can leave a strip no later chart fills.
  int orders = 3;
};

//! Reads resolution, gutter, mirroring, rotation (free|quarter|none), chart_scale (uniform|keep),
//! orders (1-3).
//! \throw ConfigError for a value out of range.
GridPackerOptions read_grid_packer_options(OptionReader& reader);

//! Packs `charts` in place: afterwards every uv lies in [0,1]^2, the cells of different charts'
//! input (non-filler) triangles are `gutter` texels apart at `resolution`, and each chart was
//! moved by a similarity (reflections only when `mirroring`). A chart too large for the canvas is
//! shrunk with all the others (never dropped). Deterministic for any number of threads.
//! Returns figures for the report: `efficiency` (chart area over the square [0,1]^2, the paper's
//! packing ratio), `efficiency_bounding_rectangle`, `efficiency_uv_square` (over the square on
//! the longer side of the UV bounding box, as PEERS.md scores it), the used grid size M, ...
//! \throw InputError when `charts` is empty, a chart's uv count does not match its vertices, or a
//! uv is not finite (naming the chart).
nlohmann::json pack_charts_on_grid(std::vector<ChartUV>& charts, const GridPackerOptions& options,
                                   Progress& progress);

//! The Packer plug-in `grid`.
class GridPacker : public Packer {
 public:
  explicit GridPacker(GridPackerOptions options) : options_(options) {}
  std::string name() const override { return "grid"; }
  nlohmann::json pack(std::vector<ChartUV>& charts, Progress& progress) const override {
    return pack_charts_on_grid(charts, options_, progress);
  }

 private:
  GridPackerOptions options_;
};

//! Σ |area| of the input (non-filler) uv triangles of all charts.
double input_uv_area(const std::vector<ChartUV>& charts);

}  // namespace fa
