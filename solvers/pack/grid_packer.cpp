#include "solvers/pack/grid_packer.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <random>

#include "core/errors.hpp"
#include "solvers/pack/cell_canvas.hpp"
#include "solvers/pack/raster_cache.hpp"

namespace fa {
namespace {

double signed_area(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

struct Placement {
  int tile = 0, variation = 0, a = 0, b = 0;
};

struct Attempt {
  bool fits = false;
  double scale = 0.0;         //!< cells per local unit
  int tiles = 0;              //!< canvases used
  int width = 0, height = 0;  //!< of the occupied cells' box (over all tiles)
  int used = 0;               //!< M = max(width, height in columns): the occupied canvas-shaped box's width
  double used_rows = 0.0;     //!< that box's height (M on a square canvas)
  double cell_area = 0.0;
  int plan = 0, order = 0;            //!< which search plan and placement order made it
  std::vector<Placement> placements;  //!< per prepared chart
  //! Whether this layout beats `other` (which may not fit): in a single square the higher ratio
  //! of chart area to the M x M square (the packing efficiency once M is stretched onto [0,1]^2);
  //! with tiles, whose cells stay texels, the larger scale (more texels per unit of surface),
  //! then fewer tiles, then the smaller occupied square.
  //! In a single square, `margin` is the relative gain in density required.
  bool better_than(const Attempt& other, bool single_square, double margin = 0.0) const {
    if (!fits) return false;
    if (!other.fits) return true;
    if (single_square)
      return cell_area / (std::max(1.0, 1.0 * used) * used_rows) >
             (1.0 + margin) * other.cell_area / (std::max(1.0, 1.0 * other.used) * other.used_rows);
    if (scale != other.scale) return scale > other.scale;
    return tiles != other.tiles ? tiles < other.tiles : used < other.used;
  }
};

//! Places the charts in `order`, each on the first tile where it fits (a tile is opened when
//! none does, up to `max_tiles`); fails when a chart fits no tile, and (with one tile) gives up
//! as soon as the used square M reaches `limit`: that layout would lose to one already found.
//! `canvases` are the tiles' canvases, kept from one call to the next (clearing one costs only
//! the rows the last layout occupied).
Attempt pack_in_order(const std::vector<RasterizedChart>& rasters, const std::vector<int>& order,
                      const std::vector<std::vector<int>>& variations, PlacementRule rule,
                      const GridPackerOptions& options, int max_tiles, int limit, std::vector<Canvas>& canvases) {
  const std::array<int, 2> texture = texture_size(options);
  Attempt attempt;
  attempt.placements.resize(rasters.size());
  int opened = 0;
  for (const int i : order) {
    const RasterizedChart& raster = rasters[i];
    Placement& placement = attempt.placements[i];
    std::optional<CellPlacement> found;
    for (int tile = 0; !found; ++tile) {
      const bool fresh = tile == opened;
      if (fresh) {
        if (tile == max_tiles) return attempt;
        if (tile == static_cast<int>(canvases.size()))
          canvases.emplace_back(texture[0], texture[1]);
        else
          canvases[tile].clear();
        ++opened;
      }
      found = best_placement(canvases[tile], raster.masks, variations[i], rule, attempt.used, limit);
      if (!found && fresh) return attempt;  // a chart that does not fit an empty tile fits none
      placement.tile = tile;
    }
    placement.variation = found->variation;
    placement.a = found->a;
    placement.b = found->b;
    const CellMask& mask = raster.masks[found->variation];
    canvases[placement.tile].occupy(mask, found->a, found->b, options.gutter);
    attempt.width = std::max(attempt.width, found->a + mask.width);
    attempt.height = std::max(attempt.height, found->b + mask.height);
    attempt.used = std::max(attempt.width, canvases.front().rows_as_columns(attempt.height));
    attempt.used_rows = 1.0 * attempt.used * texture[1] / texture[0];
    attempt.tiles = std::max(attempt.tiles, placement.tile + 1);
    if (attempt.used >= limit) return attempt;
  }
  attempt.fits = true;
  return attempt;
}

//! One way of searching layouts: a placement rule and, per prepared chart, the variations tried.
struct SearchPlan {
  PlacementRule rule = PlacementRule::Corner;
  int angles = 1;  //!< base angles of the large charts
  bool square_turn = false;  //!< the large charts also turned to their smallest bounding square
  std::vector<std::vector<int>> variations;
};

//! What every plan's search shares.
struct SearchInput {
  const std::vector<ChartUV>& charts;
  const std::vector<PreparedChart>& prepared;
  const std::vector<std::vector<int>>& orders;
  const GridPackerOptions& options;
  int max_tiles;
  bool single_square;
  RasterCache& rasters;
  std::vector<Canvas>& canvases;  //!< the tiles, reused by every layout the search packs
};

//! The charts' area in cells at `scale`.
double chart_cells(const std::vector<PreparedChart>& prepared, double scale) {
  double cells = 0.0;
  for (const PreparedChart& chart : prepared) cells += chart.area * scale * scale;
  return cells;
}

//! The placement orders at one scale; the densest layout wins, the earlier order on ties. In one
//! square all orders have the same chart area, so the smallest M wins: an order is given up once
//! its M reaches `limit` or the M that beats it among the orders packed before it (M only grows
//! as charts are added). Order `first` is packed first (the last scale's winner, whose M is
//! likely the smallest, so the others are given up soonest); the winner does not depend on it.
Attempt pack_at_scale(const SearchInput& input, const SearchPlan& plan, double scale,
                      int limit = std::numeric_limits<int>::max(), int first = 0) {
  const std::vector<RasterizedChart>& rasters = input.rasters.at(scale, plan.variations);
  const double cell_area = chart_cells(input.prepared, scale);
  const int count = static_cast<int>(input.orders.size());
  std::vector<Attempt> candidates(count);
  for (int step = 0; step < count; ++step) {
    const int k = (first + step) % count;
    int order_limit = std::numeric_limits<int>::max();
    if (input.single_square) {
      order_limit = limit;
      for (int j = 0; j < count; ++j)  // a later order needs a smaller M, an earlier one the same
        if (candidates[j].fits) order_limit = std::min(order_limit, candidates[j].used + (j > k ? 1 : 0));
    }
    candidates[k] = pack_in_order(rasters, input.orders[k], plan.variations, plan.rule, input.options,
                                  input.max_tiles, order_limit, input.canvases);
    candidates[k].scale = scale;
    candidates[k].cell_area = cell_area;
    candidates[k].order = k;
  }
  Attempt best;
  best.scale = scale;
  for (Attempt& candidate : candidates)
    if (candidate.better_than(best, input.single_square)) best = std::move(candidate);
  return best;
}

//! The least M at which a layout in one square of `cell_area` cells no longer beats `rival` by
//! `margin` (1 past the canvas when every M does).
int losing_side(const Attempt& rival, double margin, double cell_area, const std::array<int, 2>& texture) {
  Attempt probe;
  probe.fits = true;
  probe.cell_area = cell_area;
  int beats = 0, loses = texture[0] + 1;  // better_than falls as M grows
  while (loses - beats > 1) {
    probe.used = (beats + loses) / 2;
    probe.used_rows = 1.0 * probe.used * texture[1] / texture[0];
    (probe.better_than(rival, true, margin) ? beats : loses) = probe.used;
  }
  return loses;
}

//! The densest layout of `plan` over a search of the scale (cells per local unit) from `scale`,
//! at most `budget` scales: with one tile the packed square M is brought close to the canvas
//! (then the final texture has `resolution` texels where the canvas had cells and every gutter
//! is >= `gutter` texels), with several tiles the scale grows while all charts fit. Returns a
//! layout that does not fit when none was found; `largest_scale` is the largest that fitted.
//! With a `rival` (which the caller keeps unless this plan beats it by `rival_margin`) the last
//! round, whose layout steers no further round, gives up every order that cannot beat both it and
//! this plan's best; `largest_scale` may then miss that round's scale.
Attempt search_scale(const SearchInput& input, const SearchPlan& plan, double scale, int budget,
                     int& attempts, double& largest_scale, Progress& progress, const Attempt* rival = nullptr,
                     double rival_margin = 0.0) {
  const std::array<int, 2> texture = texture_size(input.options);
  const double canvas_area = 1.0 * texture[0] * texture[1], n = std::sqrt(canvas_area);
  double total_area = 0.0;
  for (const PreparedChart& chart : input.prepared) total_area += chart.area;
  Attempt best, largest;  // the densest layout, and the one at the largest scale that fits
  double failed_scale = std::numeric_limits<double>::infinity();
  int first = 0;  // the order that won the last round
  for (int round = 0; round < 60; ++round) {
    ++attempts;
    int limit = std::numeric_limits<int>::max();
    if (rival && input.single_square && largest.fits && round + 1 >= budget) {
      const double cells = chart_cells(input.prepared, scale);
      limit = std::min(losing_side(*rival, rival_margin, cells, texture), losing_side(best, 0.0, cells, texture));
    }
    Attempt attempt = pack_at_scale(input, plan, scale, limit, first);
    progress.report("packing", std::min(1.0, attempts / 16.0));
    if (!attempt.fits) {
      failed_scale = std::min(failed_scale, scale);
    } else {
      first = attempt.order;
      if (!largest.fits || attempt.scale > largest.scale) largest = attempt;
    }
    if (attempt.better_than(best, input.single_square)) best = std::move(attempt);
    // Nearly the whole canvas in use: a larger scale cannot fit. The paper's rule grows a square,
    // so its side tells (as before issue 18, whose layouts the other plans must beat); the others
    // fill the canvas's width first, so their box's area tells.
    const bool corner = plan.rule == PlacementRule::Corner;
    const double box =
        std::max(1.0, corner ? largest.used * largest.used_rows : 1.0 * largest.width * largest.height);
    const bool full =
        input.single_square && (corner ? largest.used >= 0.985 * texture[0] : box >= 0.97 * canvas_area);
    if (largest.fits && (full || failed_scale < largest.scale * 1.01 || round + 1 >= budget)) break;
    if (!largest.fits) {
      scale *= 0.85;
      if (scale * std::max(1e-300, std::sqrt(total_area)) < 1e-6)
        throw InputError("grid packer: " + std::to_string(input.prepared.size()) + " charts do not fit a " +
                         std::to_string(texture[0]) + " x " + std::to_string(texture[1]) +
                         " canvas with a gutter of " +
                         std::to_string(input.options.gutter) + " texels; raise the resolution");
    } else {
      // Grow towards the scale at which the occupied box would fill the canvas.
      const double grown =
          input.single_square ? largest.scale * n / std::sqrt(box) * 0.995 : largest.scale * 1.2;
      scale = std::isfinite(failed_scale) ? std::min(grown, 0.5 * (largest.scale + failed_scale)) : grown;
      if (scale <= largest.scale) break;
    }
  }
  largest_scale = largest.fits ? largest.scale : 0.0;
  return best;
}

//! Largest first by area, by longest side, by bounding rectangle; then the area order with
//! neighbours swapped by a fixed pseudo-random pattern (std::mt19937 is the same everywhere).
//! The index breaks ties so each order is total; repeated orders are dropped.
std::vector<std::vector<int>> placement_orders(const std::vector<PreparedChart>& prepared, int count) {
  const std::function<double(const PreparedChart&)> sizes[] = {
      [](const PreparedChart& c) { return c.area; },
      [](const PreparedChart& c) { return c.frames.front().extent.maxCoeff(); },
      [](const PreparedChart& c) { return c.frames.front().extent.prod(); }};
  std::vector<std::vector<int>> orders;
  for (int k = 0; k < count; ++k) {
    std::vector<int> order(prepared.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int p, int q) {
      return sizes[std::min(k, 2)](prepared[p]) > sizes[std::min(k, 2)](prepared[q]);
    });
    if (k >= 3) {
      std::mt19937 random(static_cast<unsigned>(k));
      for (size_t i = 0; i + 1 < order.size(); ++i)
        if (random() % 3 == 0) std::swap(order[i], order[i + 1]), ++i;
    }
    if (std::find(orders.begin(), orders.end(), order) == orders.end()) orders.push_back(std::move(order));
  }
  return orders;
}

}  // namespace

double input_uv_area(const std::vector<ChartUV>& charts) {
  double area = 0.0;
  for (const ChartUV& chart : charts)
    for (int f = 0; f < chart.chart.mesh.num_faces(); ++f) {
      if (chart.chart.is_filler(f)) continue;
      const Face& face = chart.chart.mesh.faces[f];
      area += std::abs(signed_area(chart.uv[face[0]], chart.uv[face[1]], chart.uv[face[2]]));
    }
  return area;
}

std::array<int, 2> texture_size(const GridPackerOptions& options) {
  const int shorter = static_cast<int>(std::lround(options.resolution / std::max(options.aspect, 1.0 / options.aspect)));
  return options.aspect >= 1.0 ? std::array<int, 2>{options.resolution, shorter}
                               : std::array<int, 2>{shorter, options.resolution};
}

GridPackerOptions read_grid_packer_options(OptionReader& reader) {
  GridPackerOptions options;
  reader.read("resolution", options.resolution);
  reader.read("gutter", options.gutter);
  reader.read("mirroring", options.mirroring);
  reader.read("orders", options.orders);
  reader.read("angles", options.angles);
  reader.read("search_faces", options.search_faces);
  reader.read("tiles", options.tiles);
  reader.read("texels_per_unit", options.texels_per_unit);
  reader.read("aspect", options.aspect);
  reader.read_choice(
      "rotation", options.rotation,
      {{"free", ChartRotation::Free}, {"quarter", ChartRotation::Quarter}, {"none", ChartRotation::None}});
  reader.read_choice("placement", options.placement,
                     {{"corner", PlacementChoice::Corner},
                      {"bottom-left", PlacementChoice::BottomLeft},
                      {"square", PlacementChoice::Square},
                      {"all", PlacementChoice::All}});
  reader.read_choice("chart_scale", options.chart_scale,
                     {{"uniform", ChartScale::Uniform}, {"keep", ChartScale::Keep}});
  auto check = [&](bool valid, const std::string& what) {
    if (!valid) throw ConfigError(reader.where() + ": " + what);
  };
  check(options.resolution >= 8 && options.resolution <= 16384,
        "resolution must be in [8, 16384], got " + std::to_string(options.resolution));
  check(std::isfinite(options.aspect) && options.aspect >= 1.0 / 16 && options.aspect <= 16.0,
        "aspect (texture width / height) must be in [1/16, 16], got " + std::to_string(options.aspect));
  const std::array<int, 2> texture = texture_size(options);
  const int shorter = std::min(texture[0], texture[1]);
  check(shorter >= 8, "the texture's shorter side (resolution / aspect) must be >= 8 texels, got " +
                          std::to_string(shorter));
  check(options.gutter >= 0 && options.gutter * 4 <= shorter,
        "gutter must be in [0, shorter texture side / 4], got " + std::to_string(options.gutter));
  check(options.orders >= 1 && options.orders <= 16,
        "orders must be in [1, 16], got " + std::to_string(options.orders));
  check(options.angles >= 1 && options.angles <= 8,
        "angles must be in [1, 8], got " + std::to_string(options.angles));
  check(options.search_faces >= 0, "search_faces must be >= 0, got " + std::to_string(options.search_faces));
  check(options.tiles >= 0 && options.tiles <= 1000,
        "tiles must be in [0, 1000], got " + std::to_string(options.tiles));
  check(std::isfinite(options.texels_per_unit) && options.texels_per_unit >= 0.0,
        "texels_per_unit must be a finite number >= 0 (0: searched), got " +
            std::to_string(options.texels_per_unit));
  return options;
}

nlohmann::json pack_charts_on_grid(std::vector<ChartUV>& charts, const GridPackerOptions& options,
                                   Progress& progress) {
  if (charts.empty()) throw InputError("grid packer: the atlas has no charts to pack");
  for (size_t c = 0; c < charts.size(); ++c) {
    if (charts[c].uv.size() != charts[c].chart.mesh.positions.size())
      throw InputError("grid packer: chart " + std::to_string(c) + " has " +
                       std::to_string(charts[c].uv.size()) + " texture coordinates for " +
                       std::to_string(charts[c].chart.mesh.num_vertices()) + " vertices");
    for (const Vec2& uv : charts[c].uv)
      if (!uv.allFinite())
        throw InputError("grid packer: chart " + std::to_string(c) + " has a non-finite uv");
  }

  const std::array<int, 2> texture = texture_size(options);
  std::vector<PreparedChart> prepared;
  for (size_t c = 0; c < charts.size(); ++c) {
    PreparedChart chart =
        prepare_chart(charts[c], static_cast<int>(c), options.chart_scale, options.rotation, options.angles,
                      1.0 * texture[0] / texture[1]);
    if (!chart.input_faces.empty()) prepared.push_back(std::move(chart));
  }
  const std::vector<std::vector<int>> orders = placement_orders(prepared, options.orders);
  const bool fixed_density = options.texels_per_unit > 0.0;
  const int max_tiles =
      options.tiles > 0 ? options.tiles : (fixed_density ? std::numeric_limits<int>::max() : 1);
  // One searched square is stretched onto [0,1]^2; tiles (or a given density) keep cells = texels.
  const bool single_square = max_tiles == 1 && !fixed_density;
  const double n = std::sqrt(1.0 * texture[0] * texture[1]);
  const int longer = std::max(texture[0], texture[1]), shorter = std::min(texture[0], texture[1]);
  double total_area = 0.0, widest = 0.0;
  for (const PreparedChart& chart : prepared) {
    total_area += chart.area;
    widest = std::max(widest, chart.frames.front().extent.maxCoeff());
  }

  // The plans: the paper's rule with one base angle per chart first (the layouts before issue 18,
  // so the others can only add denser ones), then each rule asked for with the extra angles. Extra angles
  // are given to the charts holding at least 1 % of the area: small charts fill gaps in any turn,
  // and each angle costs a full scan of the canvas.
  const int turns = options.rotation == ChartRotation::None ? 1 : 4;
  std::vector<int> symmetries;  // the grid symmetries allowed (variation % 8)
  for (int mirrored = 0; mirrored <= (options.mirroring ? 1 : 0); ++mirrored)
    for (int turn = 0; turn < turns; ++turn) symmetries.push_back(4 * mirrored + turn);
  std::vector<SearchPlan> plans;
  auto plan_for = [&](PlacementRule rule, int angles, bool square_turn = false) {
    SearchPlan plan;
    plan.rule = rule;
    plan.angles = angles;
    plan.square_turn = square_turn;
    for (const PreparedChart& chart : prepared) {
      std::vector<int> frames = {0};
      if (chart.area >= 0.01 * total_area) {
        for (int frame = 1; frame < std::min<int>(angles, chart.frames.size()); ++frame)
          if (frame != chart.square_frame) frames.push_back(frame);
        if (square_turn && chart.square_frame > 0) frames.push_back(chart.square_frame);
      }
      std::vector<int> variations;
      for (const int frame : frames)
        for (const int symmetry : symmetries) variations.push_back(frame * kGridSymmetries + symmetry);
      plan.variations.push_back(std::move(variations));
    }
    return plan;
  };
  size_t faces = 0;
  for (const PreparedChart& chart : prepared) faces += chart.input_faces.size();
  const bool small = faces <= static_cast<size_t>(options.search_faces);
  const bool all = options.placement == PlacementChoice::All;
  if (all || options.placement == PlacementChoice::Corner)
    plans.push_back(plan_for(PlacementRule::Corner, 1));
  if ((all && small) || options.placement == PlacementChoice::BottomLeft)
    plans.push_back(plan_for(PlacementRule::BottomLeft, 1));
  if ((all && small) || options.placement == PlacementChoice::Square)
    plans.push_back(plan_for(PlacementRule::Square, 1));
  if (small && options.angles > 1 && options.rotation == ChartRotation::Free) {
    const size_t single = plans.size();
    for (size_t k = 0; k < single; ++k) plans.push_back(plan_for(plans[k].rule, options.angles));
    // The paper's rule once more with the large charts also turned to their smallest bounding
    // square: a long chart fits a square best about the diagonal. (On the shared meshes' charts
    // this one plan gained nearly as much as the same with every rule: mean efficiency 0.647 vs
    // 0.648 over 65 atlases, from 0.625.)
    if (all || options.placement == PlacementChoice::Corner)
      plans.push_back(plan_for(PlacementRule::Corner, 1, true));
  }

  RasterCache rasters(charts, prepared, symmetries);
  std::vector<Canvas> canvases;
  const SearchInput input{charts, prepared, orders, options, max_tiles, single_square, rasters, canvases};
  Attempt best;
  int attempts = 0;
  // Another plan's layout replaces the paper's (plan 0) only when denser by more than kPaperMargin:
  // a smaller gain is the greedy search's noise, and it would trade the paper's layout for another
  // at no gain in texels (on triple_vierbein a 0.04 % denser layout had 18 % more image error at 256).
  constexpr double kPaperMargin = 0.005;
  auto margin_over_best = [&] { return best.fits && best.plan == 0 ? kPaperMargin : 0.0; };
  auto keep_denser = [&](Attempt attempt) {
    if (attempt.better_than(best, single_square, margin_over_best()))
      best = std::move(attempt);
  };
  if (fixed_density && !prepared.empty()) {
    // A chart wider than a tile in its minimum-area rectangle's turn (the one every plan tries)
    // would fit no tile; found before rasterizing it at that density.
    for (const PreparedChart& chart : prepared)
      if (std::floor(chart.frames.front().extent.maxCoeff() * options.texels_per_unit) + 1 > longer ||
          std::floor(chart.frames.front().extent.minCoeff() * options.texels_per_unit) + 1 > shorter)
        throw InputError("grid packer: at texels_per_unit " + std::to_string(options.texels_per_unit) +
                         " chart " + std::to_string(chart.index) + " is wider than a " +
                         std::to_string(texture[0]) + " x " + std::to_string(texture[1]) +
                         " texel tile; lower texels_per_unit or raise resolution");
    for (size_t k = 0; k < plans.size(); ++k) {
      ++attempts;
      Attempt found = pack_at_scale(input, plans[k], options.texels_per_unit);
      found.plan = static_cast<int>(k);
      keep_denser(std::move(found));
    }
    if (!best.fits)
      throw InputError("grid packer: at texels_per_unit " + std::to_string(options.texels_per_unit) +
                       " the charts need more than " + std::to_string(options.tiles) +
                       " tiles; lower texels_per_unit or raise resolution or tiles");
  } else if (!prepared.empty()) {
    const int tiles = std::min(max_tiles, 1000);
    double scale = total_area > 0.0 ? std::sqrt(0.5 * tiles * n * n / total_area) : 1.0;
    // Thin charts have little area for their extent: start where the widest one fits the canvas.
    if (widest > 0.0) scale = std::min(scale, longer / widest);
    double first_largest = 0.0;
    for (size_t k = 0; k < plans.size(); ++k) {
      // Later plans start where the first one ended, which saves most of its search.
      double largest = 0.0;
      // The paper's plan sets where the others start, so its last round is searched in full.
      Attempt found = search_scale(input, plans[k], k == 0 ? scale : std::max(first_largest, 1e-300),
                                   k == 0 ? 8 : 3, attempts, largest, progress, k == 0 ? nullptr : &best,
                                   margin_over_best());
      found.plan = static_cast<int>(k);
      keep_denser(std::move(found));
      if (k == 0) first_largest = largest > 0.0 ? largest : scale;
    }
    if (!best.fits)
      throw InputError("grid packer: could not fit " + std::to_string(prepared.size()) +
                       " charts on a " + std::to_string(texture[0]) + " x " + std::to_string(texture[1]) +
                       " texture");
  }

  // One searched box is stretched onto [0,1]^2, keeping the texture's shape; tiles keep cells = texels.
  const Vec2 divisor = single_square ? Vec2(std::max(1.0, 1.0 * best.used), std::max(1.0, best.used_rows))
                                     : Vec2(1.0 * texture[0], 1.0 * texture[1]);
  int mirrored = 0, turned = 0;
  std::vector<bool> placed(charts.size(), false);
  for (size_t i = 0; i < prepared.size(); ++i) {
    const PreparedChart& chart = prepared[i];
    const Placement& placement = best.placements[i];
    const int frame_index = placement.variation / kGridSymmetries;
    const ChartFrame& frame = chart.frames[frame_index];
    const int base_width = static_cast<int>(std::floor(frame.extent.x() * best.scale)) + 1;
    const int base_height = static_cast<int>(std::floor(frame.extent.y() * best.scale)) + 1;
    mirrored += placement.variation % kGridSymmetries >= 4;
    turned += placement.variation % kGridSymmetries % 4 != 0 || frame_index != 0 || chart.rotated;
    const Vec2 tile_lo(placement.tile, 0.0), tile_hi(placement.tile + 1.0, 1.0);
    for (Vec2& uv : charts[chart.index].uv) {
      const Vec2 local = (frame.linear * uv - frame.origin) * best.scale;
      const Vec2 cell = transform_point(placement.variation, local, base_width, base_height);
      uv = ((cell + Vec2(placement.a, placement.b)).cwiseQuotient(divisor) + tile_lo)
               .cwiseMax(tile_lo)
               .cwiseMin(tile_hi);
    }
    placed[chart.index] = true;
  }
  // Charts without input triangles never reach the atlas; they only need valid coordinates.
  for (size_t c = 0; c < charts.size(); ++c)
    if (!placed[c]) std::fill(charts[c].uv.begin(), charts[c].uv.end(), Vec2::Zero());

  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::vector<double> tile_area(std::max(1, best.tiles), 0.0);
  for (size_t i = 0; i < prepared.size(); ++i) {
    const ChartUV& chart = charts[prepared[i].index];
    tile_area[best.placements[i].tile] += input_uv_area({chart});
    for (int f = 0; f < chart.chart.mesh.num_faces(); ++f)
      if (!chart.chart.is_filler(f))
        for (int v : chart.chart.mesh.faces[f]) {
          lo = lo.cwiseMin(chart.uv[v]);
          hi = hi.cwiseMax(chart.uv[v]);
        }
  }
  const double area = input_uv_area(charts);
  const int tiles = std::max(1, best.tiles);
  const Vec2 box = prepared.empty() ? Vec2(1.0, 1.0) : Vec2(hi - lo);
  progress.report("packing", 1.0);
  const char* rule_names[] = {"corner", "bottom-left", "square"};
  nlohmann::json report = {
      {"packer", "grid"},
      {"charts", charts.size()},
      {"resolution", options.resolution},
      {"gutter", options.gutter},
      {"used_cells", best.used},
      {"scale_attempts", attempts},
      {"efficiency", area / tiles},
      {"efficiency_bounding_rectangle", box.prod() > 0.0 ? area / box.prod() : 0.0},
      {"efficiency_uv_square", box.maxCoeff() > 0.0 ? area / (box.maxCoeff() * box.maxCoeff()) : 0.0},
      {"mirrored_charts", mirrored},
      {"rotated_charts", turned},
      {"tiles", tiles},
      {"layout",
       {{"rule", rule_names[static_cast<int>(plans[best.plan].rule)]},
        {"angles", plans[best.plan].angles},
        {"square_turn", plans[best.plan].square_turn},
        {"order", best.order}}},
      {"texels_per_unit", best.scale * texture[0] / divisor.x()}};
  if (tiles > 1) report["efficiency_per_tile"] = tile_area;
  if (texture[0] != texture[1]) report["texture_size"] = texture;
  return report;
}

}  // namespace fa
