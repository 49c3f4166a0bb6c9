#pragma once
// The packer of Zhang, Mischaikow & Turk 2005, §5: charts are rasterized conservatively onto a
// grid at the texture resolution and placed largest first, each in the orientation and at the
// position that keeps it closest to the lower-left corner (minimizing max(a + m, b + n)); one
// uniform scale then maps the occupied M x M square onto [0,1]^2. Beyond the paper: several
// placement orders and base angles are tried and the densest square kept, and the atlas may
// spill into further unit squares (UDIM tiles) at a searched or a given texel density.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "core/options.hpp"
#include "core/progress.hpp"
#include "solvers/pack/chart_frame.hpp"
#include "solvers/pack/packer.hpp"

namespace fa {

//! Which placement rules are searched. Each rule's layouts get a scale search of their own
//! (a rule that packs tight at one scale may not fit at another) and the densest layout is kept.
enum class PlacementChoice {
  Corner,      //!< each chart closest to the lower-left corner, max(a + m, b + n) (the paper's)
  BottomLeft,  //!< each chart's top edge lowest: rows filled across the canvas
  Square,      //!< the square used so far filled from the bottom before it grows
  All,         //!< the paper's rule first, then the other two (only the paper's on large inputs)
};

struct GridPackerOptions {
  //! Texels per side of the texture the atlas is packed for (its longer side when `aspect` is not
  //! 1); the canvas has this many cells.
  int resolution = 1024;
  //! Width / height of the texture (default 1: square). With aspect A >= 1 the texture is
  //! resolution x round(resolution / A) texels (A < 1: round(resolution * A) x resolution), the
  //! charts are packed into a box of that shape, and [0,1]^2 maps onto the whole texture: in uv a
  //! chart is then stretched by A along u, in texels it keeps its shape. For a long chart (an
  //! unrolled strip) or a texture format that is not square.
  double aspect = 1.0;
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
  //! 4 and more add the area order with neighbours swapped by a fixed pseudo-random pattern
  //! (each order is packed on its own canvas, in parallel).
  int orders = 3;
  PlacementChoice placement = PlacementChoice::All;
  //! Base angles per chart with rotation `free` (default 3): the minimum-area rectangle's, and
  //! angles - 1 more splitting the quarter turn after it evenly, each then in the 4 (or 8) grid
  //! variations. More angles let charts nest into each other's concavities. Only charts holding
  //! at least 1 % of the area get them (small ones fill gaps in any turn); each rule is then
  //! searched again with them. With 1 < angles < 8 the paper's rule is searched once more with
  //! those charts also offered the turn that gives them the smallest bounding square (a long
  //! chart along the diagonal).
  int angles = 3;
  //! Above this many input faces (default 50000) only the paper's rule with one base angle is
  //! searched: the other rules and angles cost five to nine times its CPU time, which would take
  //! a large mesh's packing well past a second (and gained nothing on the shared ones).
  int search_faces = 50000;
  //! Texture tiles (UDIM style: tile k is [k, k+1] x [0, 1], each `resolution` texels wide). 0
  //! (default): one tile, or as many as the charts need when `texels_per_unit` is set. T > 0:
  //! at most T tiles; the texel density is the largest at which the charts fit, unless
  //! `texels_per_unit` fixes it (then more than T needed is an error).
  int tiles = 0;
  //! Texels per unit of surface length (with chart_scale `uniform`; per unit of the
  //! parameterizer's UV otherwise). 0 (default): searched so the atlas fills its tiles.
  double texels_per_unit = 0.0;
};

//! Reads resolution, gutter, mirroring, rotation (free|quarter|none), chart_scale (uniform|keep),
//! orders (1-16), placement (corner|bottom-left|square|all), angles (1-8),
//! search_faces (>= 0), tiles (0-1000), texels_per_unit (>= 0), aspect ([1/16, 16], the shorter
//! side >= 8 texels and >= 4 gutters).
//! \throw ConfigError for a value out of range.
GridPackerOptions read_grid_packer_options(OptionReader& reader);

//! Packs `charts` in place: afterwards every uv lies in [0,1]^2 (with several tiles, each chart in
//! one [k, k+1] x [0,1]), the cells of different charts'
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

//! The texture's width and height in texels: `resolution` on the longer side, `aspect` = width / height.
std::array<int, 2> texture_size(const GridPackerOptions& options);

//! Σ |area| of the input (non-filler) uv triangles of all charts.
double input_uv_area(const std::vector<ChartUV>& charts);

}  // namespace fa
