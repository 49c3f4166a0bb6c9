#include "solvers/pack/grid_packer.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>
#include <random>

#include "apps/pipeline/builtin.hpp"
#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/triangle_raster.hpp"
#include "solvers/pack/shelf_packer.hpp"
#include "tests/packing_fixtures.hpp"

namespace fa {
namespace {

double signed_uv_area(const ChartUV& chart, int f) {
  const Face& face = chart.chart.mesh.faces[f];
  const Vec2 e1 = chart.uv[face[1]] - chart.uv[face[0]], e2 = chart.uv[face[2]] - chart.uv[face[0]];
  return 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
}

//! Number of pixels of a resolution^2 grid over [0,1]^2 claimed by two charts, where each chart
//! claims the cells its triangles touch (conservative) grown by `grow` cells, or with
//! `grow` < 0 only the pixel centres its triangles cover (a true overlap test).
int shared_pixels(const std::vector<ChartUV>& charts, int resolution, int grow) {
  std::vector<int> owner(static_cast<size_t>(resolution) * resolution, -1);
  int shared = 0;
  std::vector<std::uint8_t> mine(owner.size(), 0), wide(owner.size(), 0);
  for (size_t c = 0; c < charts.size(); ++c) {
    int x0 = resolution, y0 = resolution, x1 = -1, y1 = -1;
    auto mark = [&](int x, int y) {
      mine[static_cast<size_t>(y) * resolution + x] = 1;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    };
    for (const Face& face : charts[c].chart.mesh.faces) {
      const Vec2 a = charts[c].uv[face[0]] * resolution, b = charts[c].uv[face[1]] * resolution,
                 d = charts[c].uv[face[2]] * resolution;
      if (grow < 0)
        rasterize_pixel_centres(a, b, d, resolution, resolution,
                                [&](int x, int y, const Vec3&) { mark(x, y); });
      else
        rasterize_conservative(a, b, d, resolution, resolution, mark);
    }
    // Grow by g cells in x, then in y (a square neighbourhood), inside the grown bounding box.
    const int g = std::max(0, grow);
    const int bx0 = std::max(0, x0 - g), bx1 = std::min(resolution - 1, x1 + g);
    const int by0 = std::max(0, y0 - g), by1 = std::min(resolution - 1, y1 + g);
    auto at = [&](std::vector<std::uint8_t>& image, int x, int y) -> std::uint8_t& {
      return image[static_cast<size_t>(y) * resolution + x];
    };
    for (int y = by0; y <= by1; ++y)
      for (int x = bx0; x <= bx1; ++x)
        if (at(mine, x, y))
          for (int sx = std::max(bx0, x - g); sx <= std::min(bx1, x + g); ++sx) at(wide, sx, y) = 1;
    for (int x = bx0; x <= bx1; ++x)
      for (int y = by0; y <= by1; ++y) {
        bool near = false;
        for (int sy = std::max(by0, y - g); sy <= std::min(by1, y + g) && !near; ++sy) near = at(wide, x, sy);
        if (!near) continue;
        int& who = owner[static_cast<size_t>(y) * resolution + x];
        if (who >= 0 && who != static_cast<int>(c)) ++shared;
        who = static_cast<int>(c);
      }
    for (int y = by0; y <= by1; ++y)
      for (int x = bx0; x <= bx1; ++x) at(mine, x, y) = at(wide, x, y) = 0;
  }
  return shared;
}

std::vector<ChartUV> packed(std::vector<ChartUV> charts, const GridPackerOptions& options,
                            nlohmann::json* report = nullptr) {
  Progress quiet;
  nlohmann::json figures = pack_charts_on_grid(charts, options, quiet);
  if (report) *report = figures;
  return charts;
}

//! Today's layouts before issue 18: the paper's rule, one base angle per chart.
GridPackerOptions papers_greedy() {
  GridPackerOptions options;
  options.placement = PlacementChoice::Corner;
  options.angles = 1;
  return options;
}

TEST(GridPacker, ChartsDoNotOverlapAndStayInTheUnitSquare) {
  GridPackerOptions options;
  options.resolution = 256;
  options.gutter = 0;
  const std::vector<ChartUV> charts = packed(fixtures::assorted_charts(30), options);
  for (const ChartUV& chart : charts)
    for (const Vec2& uv : chart.uv) {
      EXPECT_GE(uv.minCoeff(), 0.0);
      EXPECT_LE(uv.maxCoeff(), 1.0);
    }
  EXPECT_EQ(shared_pixels(charts, 4096, -1), 0);
}

TEST(GridPacker, GutterIsRespected) {
  GridPackerOptions options;
  options.resolution = 256;
  options.gutter = 2;
  const std::vector<ChartUV> charts = packed(fixtures::assorted_charts(20), options);
  // At 8x the resolution the gutter is >= 16 pixels wide, so the touched cells of two charts are
  // >= 15 apart: growing both by 7 must not make them meet ...
  EXPECT_EQ(shared_pixels(charts, 2048, 7), 0);
  // ... while growing them by four gutters does (the check can fail: the packing is tight).
  EXPECT_GT(shared_pixels(charts, 2048, 32), 0);
}

TEST(GridPacker, SameResultForOneAndTwoThreads) {
  GridPackerOptions single, tiles, wide;
  single.resolution = 512;
  tiles.resolution = 256;
  tiles.tiles = 2;
  wide.resolution = 256;
  wide.aspect = 2.0;
  for (const GridPackerOptions& options : {single, tiles, wide}) {
    std::vector<ChartUV> one, two;
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = packed(fixtures::assorted_charts(25), options);
    }
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      two = packed(fixtures::assorted_charts(25), options);
    }
    ASSERT_EQ(one.size(), two.size());
    for (size_t c = 0; c < one.size(); ++c)
      for (size_t v = 0; v < one[c].uv.size(); ++v) ASSERT_EQ(one[c].uv[v], two[c].uv[v]) << c << " " << v;
  }
}

// A 3 x 3 square cut into a 2 x 2 square, a 1 x 2 and a 2 x 1 rectangle and a unit square: the
// optimum fills the square exactly (efficiency 1). Conservative cells cost one row and column of
// cells per chart, so at 1024 the packing must come within a few percent of it.
TEST(GridPacker, RectanglesWithAKnownOptimumPackNearlyPerfectly) {
  std::vector<ChartUV> charts;
  const double sizes[4][2] = {{2, 2}, {1, 2}, {2, 1}, {1, 1}};
  for (const auto& size : sizes)
    charts.push_back(fixtures::flat_chart(shapes::grid(2, 2, size[0], size[1]), 1.0, 0.0));
  GridPackerOptions options;
  options.gutter = 0;
  options.rotation = ChartRotation::Quarter;
  nlohmann::json report;
  const std::vector<ChartUV> result = packed(charts, options, &report);
  EXPECT_GT(report["efficiency"].get<double>(), 0.99);
  EXPECT_NEAR(input_uv_area(result), report["efficiency"].get<double>(), 1e-12);
  EXPECT_EQ(shared_pixels(result, 2048, -1), 0);
}

// Four equal 2 x 1 rectangles: the best square holds them as a pinwheel in 3 x 3 (efficiency
// 8/9; side by side they need 4 x 4, 0.5). Greedy lower-left placement finds the optimum.
TEST(GridPacker, EqualRectanglesReachTheOptimalSquare) {
  std::vector<ChartUV> charts;
  for (int i = 0; i < 4; ++i)
    charts.push_back(fixtures::flat_chart(shapes::grid(2, 1, 2.0, 1.0), 1.0, 0.3 * i));
  GridPackerOptions options;
  options.gutter = 0;
  nlohmann::json report;
  packed(charts, options, &report);
  EXPECT_GT(report["efficiency"].get<double>(), 8.0 / 9.0 - 0.01);
}

//! A unit square cut recursively (guillotine cuts) into `count` rectangles: packed optimally
//! they fill a square exactly.
std::vector<ChartUV> guillotine_rectangles(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> cut(0.3, 0.7);
  std::vector<Eigen::Vector4d> pieces = {Eigen::Vector4d(0, 0, 1, 1)};  // x, y, w, h
  while (static_cast<int>(pieces.size()) < count) {
    // Split the largest piece across its longer side.
    auto largest = std::max_element(pieces.begin(), pieces.end(),
                                    [](const auto& p, const auto& q) { return p[2] * p[3] < q[2] * q[3]; });
    Eigen::Vector4d piece = *largest, other = piece;
    const double t = cut(random);
    if (piece[2] >= piece[3]) {
      piece[2] *= t, other[0] += piece[2], other[2] -= piece[2];
    } else {
      piece[3] *= t, other[1] += piece[3], other[3] -= piece[3];
    }
    *largest = piece;
    pieces.push_back(other);
  }
  std::vector<ChartUV> charts;
  for (const auto& piece : pieces)
    charts.push_back(fixtures::flat_chart(shapes::grid(2, 2, piece[2], piece[3]), 1.0, 0.0));
  return charts;
}

TEST(GridPacker, PacksRectanglesAtLeastAsWellAsTheShelfPacker) {
  const std::vector<std::vector<ChartUV>> sets = {guillotine_rectangles(4, 1), guillotine_rectangles(9, 2),
                                                  guillotine_rectangles(16, 3), guillotine_rectangles(30, 4)};
  Progress quiet;
  for (size_t i = 0; i < sets.size(); ++i) {
    std::vector<ChartUV> grid = sets[i], shelf = sets[i];
    const double grid_efficiency = pack_charts_on_grid(grid, {}, quiet)["efficiency"].get<double>();
    const double shelf_efficiency = shelf_pack(shelf, {}, quiet)["efficiency"].get<double>();
    EXPECT_GE(grid_efficiency, shelf_efficiency) << "set " << i;
    EXPECT_GT(grid_efficiency, 0.6) << "set " << i;  // the optimum is 1
    RecordProperty("grid_vs_shelf_" + std::to_string(i),
                   std::to_string(grid_efficiency) + " vs " + std::to_string(shelf_efficiency));
    EXPECT_EQ(shared_pixels(grid, 2048, -1), 0);
  }
  // The assorted curved charts too.
  std::vector<ChartUV> grid = fixtures::assorted_charts(40), shelf = grid;
  EXPECT_GT(pack_charts_on_grid(grid, {}, quiet)["efficiency"].get<double>(),
            shelf_pack(shelf, {}, quiet)["efficiency"].get<double>());
}

TEST(GridPacker, KeepsWindingUnlessMirroringIsAllowed) {
  const std::vector<ChartUV> input = fixtures::assorted_charts(12);
  GridPackerOptions options;
  options.resolution = 256;
  nlohmann::json report;
  const std::vector<ChartUV> charts = packed(input, options, &report);
  EXPECT_EQ(report["mirrored_charts"].get<int>(), 0);
  for (size_t c = 0; c < charts.size(); ++c)
    for (int f = 0; f < charts[c].chart.mesh.num_faces(); ++f)
      ASSERT_GT(signed_uv_area(charts[c], f) * signed_uv_area(input[c], f), 0.0) << c << " " << f;
  options.mirroring = true;
  const std::vector<ChartUV> mirrored = packed(input, options, &report);
  EXPECT_EQ(shared_pixels(mirrored, 2048, -1), 0);
}

TEST(GridPacker, UniformChartScaleEqualizesTexelDensity) {
  // Two unit squares whose parameterizations differ in scale by 10: afterwards equal UV areas.
  std::vector<ChartUV> charts = {fixtures::flat_chart(shapes::grid(2, 2), 1.0, 0.0),
                                 fixtures::flat_chart(shapes::grid(2, 2), 10.0, 0.0)};
  GridPackerOptions options;
  const std::vector<ChartUV> uniform = packed(charts, options);
  std::vector<ChartUV> first = {uniform[0]}, second = {uniform[1]};
  EXPECT_NEAR(input_uv_area(first) / input_uv_area(second), 1.0, 1e-9);
  options.chart_scale = ChartScale::Keep;
  const std::vector<ChartUV> kept = packed(charts, options);
  first = {kept[0]}, second = {kept[1]};
  EXPECT_NEAR(input_uv_area(second) / input_uv_area(first), 100.0, 1e-6);
}

TEST(GridPacker, MoreOrdersNeverPackWorse) {
  // At every scale the orders' best square is kept, so trying more orders can only help; over
  // several seeds it must help at least once, and no chart may overlap another.
  int better = 0;
  for (unsigned seed : {3u, 7u, 11u, 19u, 23u}) {
    GridPackerOptions options = papers_greedy();
    options.resolution = 256;
    nlohmann::json one, three;
    options.orders = 1;
    packed(fixtures::assorted_charts(12, seed), options, &one);
    options.orders = 3;
    const std::vector<ChartUV> result = packed(fixtures::assorted_charts(12, seed), options, &three);
    EXPECT_GE(three["efficiency"].get<double>(), one["efficiency"].get<double>() - 1e-12) << seed;
    better += three["efficiency"].get<double>() > one["efficiency"].get<double>() + 1e-6;
    EXPECT_EQ(shared_pixels(result, 2048, -1), 0);
  }
  EXPECT_GT(better, 0);
}

TEST(GridPacker, UniformChartScaleKeepsALongCurledStripAtItsArea) {
  // An 8 × 0.5 strip wound three times round a thin cylinder (a helix, so it does not touch
  // itself), next to a unit square: flattened, the strip is far wider than its 3D bounding box,
  // and still both must leave with UV area in proportion to 3D area.
  ChartUV strip = fixtures::flat_chart(shapes::grid(96, 2, 8.0, 0.5), 1.0, 0.0);
  for (Vec3& p : strip.chart.mesh.positions) {
    const double angle = p.x() / 0.4;
    p = Vec3(0.4 * std::cos(angle), 0.4 * std::sin(angle), p.y() + 0.6 * angle / (2.0 * std::numbers::pi));
  }
  const std::vector<ChartUV> charts = {strip, fixtures::flat_chart(shapes::grid(2, 2), 3.0, 0.0)};
  const std::vector<ChartUV> result = packed(charts, GridPackerOptions{});
  const double uv_ratio = input_uv_area({result[0]}) / input_uv_area({result[1]});
  const double surface_ratio = surface_area(charts[0].chart.mesh) / surface_area(charts[1].chart.mesh);
  EXPECT_NEAR(uv_ratio / surface_ratio, 1.0, 1e-6);
}

TEST(GridPacker, HugeChartIsScaledNotDropped) {
  // One chart 1000 times larger than the others, relative sizes kept: everything still fits and
  // every chart keeps a positive area.
  std::vector<ChartUV> charts = fixtures::assorted_charts(6);
  charts.push_back(fixtures::flat_chart(shapes::disk(3, 16, 1.0), 1e4, 0.0));
  GridPackerOptions options;
  options.resolution = 128;
  options.chart_scale = ChartScale::Keep;
  const std::vector<ChartUV> result = packed(charts, options);
  for (const ChartUV& chart : result) {
    EXPECT_GT(input_uv_area({chart}), 0.0);
    for (const Vec2& uv : chart.uv) EXPECT_TRUE(uv.minCoeff() >= 0.0 && uv.maxCoeff() <= 1.0);
  }
  EXPECT_EQ(shared_pixels(result, 2048, -1), 0);
}

TEST(GridPacker, DegenerateChartsArePlacedToo) {
  // A chart whose uv collapsed to a point, one collapsed to a segment and a single triangle.
  std::vector<ChartUV> charts = fixtures::assorted_charts(5);
  charts.push_back(fixtures::flat_chart(shapes::grid(3, 3), 1.0, 0.0));
  for (Vec2& uv : charts.back().uv) uv = Vec2(0.3, 0.3);
  charts.push_back(fixtures::flat_chart(shapes::grid(3, 3), 1.0, 0.0));
  for (Vec2& uv : charts.back().uv) uv.y() = 0.0;
  Mesh triangle;
  triangle.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  triangle.faces = {{0, 1, 2}};
  charts.push_back(fixtures::flat_chart(triangle, 1.0, 0.0));
  GridPackerOptions options;
  options.resolution = 256;
  nlohmann::json report;
  const std::vector<ChartUV> result = packed(charts, options, &report);
  for (const ChartUV& chart : result)
    for (const Vec2& uv : chart.uv)
      ASSERT_TRUE(uv.allFinite() && uv.minCoeff() >= 0.0 && uv.maxCoeff() <= 1.0);
  // Even the collapsed charts got cells of their own: growing every chart's cells by one texel
  // at the packing resolution (gutter 2) still separates all of them.
  EXPECT_EQ(shared_pixels(result, 256, 0), 0);
  EXPECT_GT(report["efficiency"].get<double>(), 0.3);
}

//! The tile each chart lies in ([k, k + 1] x [0, 1]), or -1 for a chart that crosses a tile's
//! border or leaves [0, 1] in v.
std::vector<int> tile_of_charts(const std::vector<ChartUV>& charts) {
  std::vector<int> tiles;
  for (const ChartUV& chart : charts) {
    Vec2 lo = chart.uv.front(), hi = lo;
    for (const Vec2& uv : chart.uv) lo = lo.cwiseMin(uv), hi = hi.cwiseMax(uv);
    const int tile = static_cast<int>(std::floor(lo.x()));
    tiles.push_back(hi.x() <= tile + 1.0 && lo.y() >= 0.0 && hi.y() <= 1.0 ? tile : -1);
  }
  return tiles;
}

//! The charts that lie in tile `tile`, moved onto [0,1]^2.
std::vector<ChartUV> charts_in_tile(const std::vector<ChartUV>& charts, int tile) {
  const std::vector<int> tiles = tile_of_charts(charts);
  std::vector<ChartUV> inside;
  for (size_t c = 0; c < charts.size(); ++c) {
    if (tiles[c] != tile) continue;
    inside.push_back(charts[c]);
    for (Vec2& uv : inside.back().uv) uv.x() -= tile;
  }
  return inside;
}

// The default searches the paper's greedy layouts first and keeps another only when it is denser,
// so on every chart set it packs at least as densely; over these sets it must be denser often.
TEST(GridPacker, DefaultPacksAtLeastAsDenselyAsThePapersGreedy) {
  std::vector<std::vector<ChartUV>> sets;
  for (unsigned seed : {3u, 7u, 11u, 19u}) sets.push_back(fixtures::assorted_charts(14, seed));
  sets.push_back(guillotine_rectangles(9, 5));
  sets.push_back(guillotine_rectangles(20, 6));
  int denser = 0;
  double gain = 0.0;
  for (size_t i = 0; i < sets.size(); ++i) {
    GridPackerOptions paper = papers_greedy(), now;
    paper.resolution = now.resolution = 256;
    nlohmann::json before, after;
    packed(sets[i], paper, &before);
    const std::vector<ChartUV> result = packed(sets[i], now, &after);
    const double old_efficiency = before["efficiency"].get<double>(),
                 new_efficiency = after["efficiency"].get<double>();
    EXPECT_GE(new_efficiency, old_efficiency - 1e-12) << "set " << i;
    denser += new_efficiency > old_efficiency + 1e-3;
    gain += new_efficiency - old_efficiency;
    RecordProperty("paper_vs_default_" + std::to_string(i),
                   std::to_string(old_efficiency) + " vs " + std::to_string(new_efficiency));
    EXPECT_EQ(shared_pixels(result, 2048, -1), 0) << "set " << i;
    // Gutter 2 at 256 is 16 pixels at 2048: growing both sides by 7 keeps them apart.
    EXPECT_EQ(shared_pixels(result, 2048, 7), 0) << "set " << i;
  }
  EXPECT_GE(denser, 3);
  EXPECT_GT(gain / sets.size(), 0.003);
}

TEST(GridPacker, EachPlacementRuleAndAngleCountPacksWithoutOverlap) {
  const std::vector<ChartUV> input = fixtures::assorted_charts(16, 5);
  for (PlacementChoice rule : {PlacementChoice::Corner, PlacementChoice::BottomLeft, PlacementChoice::Square})
    for (int angles : {1, 3}) {
      GridPackerOptions options;
      options.resolution = 256;
      options.placement = rule;
      options.angles = angles;
      nlohmann::json report;
      const std::vector<ChartUV> result = packed(input, options, &report);
      EXPECT_NEAR(input_uv_area(result), report["efficiency"].get<double>(), 1e-12);
      EXPECT_GT(report["efficiency"].get<double>(), 0.4);
      EXPECT_EQ(shared_pixels(result, 2048, 7), 0) << static_cast<int>(rule) << " " << angles;
      for (const ChartUV& chart : result)
        for (const Vec2& uv : chart.uv) ASSERT_TRUE(uv.minCoeff() >= 0.0 && uv.maxCoeff() <= 1.0);
    }
}

TEST(GridPacker, TilesHoldEveryChartInsideOneTileApartFromTheOthers) {
  // Charts of similar sizes, so that no single one bounds the density.
  std::vector<ChartUV> input;
  for (int i = 0; i < 40; ++i) {
    Mesh disk = shapes::disk(3, 16, 1.0);
    for (Vec3& p : disk.positions) p.x() *= 1.0 + 0.02 * i;
    input.push_back(fixtures::flat_chart(std::move(disk), 0.5 + 0.1 * i, 0.3 * i));
  }
  GridPackerOptions options;
  options.resolution = 256;
  options.tiles = 3;
  nlohmann::json report;
  const std::vector<ChartUV> result = packed(input, options, &report);
  const std::vector<int> tiles = tile_of_charts(result);
  const int used = report["tiles"].get<int>();
  EXPECT_GE(used, 2);
  EXPECT_LE(used, 3);
  for (size_t c = 0; c < tiles.size(); ++c) {
    EXPECT_GE(tiles[c], 0) << c;
    EXPECT_LT(tiles[c], used) << c;
  }
  double area = 0.0;
  for (int tile = 0; tile < used; ++tile) {
    const std::vector<ChartUV> inside = charts_in_tile(result, tile);
    EXPECT_FALSE(inside.empty()) << tile;
    EXPECT_EQ(shared_pixels(inside, 2048, 7), 0) << tile;
    area += input_uv_area(inside);
  }
  EXPECT_NEAR(area, input_uv_area(result), 1e-9);  // no chart left out of every tile
  EXPECT_NEAR(report["efficiency"].get<double>(), area / used, 1e-12);
  // More room gives every chart more texels: the density grows with the tile count.
  GridPackerOptions one = options;
  one.tiles = 1;
  nlohmann::json single;
  packed(input, one, &single);
  EXPECT_GT(report["texels_per_unit"].get<double>(), 1.3 * single["texels_per_unit"].get<double>());
}

TEST(GridPacker, TexelsPerUnitFixesTheDensityAndSpillsIntoFurtherTiles) {
  // Unit squares at 100 texels per unit are 100 x 100 texels: 30 of them need 2 tiles of 256^2 ...
  std::vector<ChartUV> input;
  for (int i = 0; i < 30; ++i)
    input.push_back(fixtures::flat_chart(shapes::grid(2, 2), 0.1 + 0.3 * i, 0.2 * i));
  GridPackerOptions options;
  options.resolution = 256;
  options.texels_per_unit = 100.0;
  nlohmann::json report;
  const std::vector<ChartUV> result = packed(input, options, &report);
  const int used = report["tiles"].get<int>();
  EXPECT_GE(used, 5);  // 30 squares of 102^2 cells (a gutter of 2), at most 4 a tile
  for (int tile : tile_of_charts(result)) {
    EXPECT_GE(tile, 0);
    EXPECT_LT(tile, used);
  }
  for (int tile = 0; tile < used; ++tile) EXPECT_EQ(shared_pixels(charts_in_tile(result, tile), 2048, 7), 0);
  // ... and every chart has exactly the asked density: its UV area is 1 / 256^2 per texel.
  for (const ChartUV& chart : result)
    EXPECT_NEAR(input_uv_area({chart}) * 256.0 * 256.0, 100.0 * 100.0, 1e-6);
  EXPECT_NEAR(report["texels_per_unit"].get<double>(), 100.0, 1e-9);
  // At most two tiles at that density is an error that says what to change.
  options.tiles = 2;
  std::vector<ChartUV> charts = input;
  Progress quiet;
  EXPECT_THROW(pack_charts_on_grid(charts, options, quiet), InputError);
  options.tiles = 0;
  options.texels_per_unit = 1000.0;  // a chart wider than a tile
  charts = input;
  EXPECT_THROW(pack_charts_on_grid(charts, options, quiet), InputError);
}

//! The charts with v scaled by height / width: a texture of that shape laid out in a square's
//! units (u in [0,1], v in [0, height / width]), so pixels are square texels again.
std::vector<ChartUV> in_texel_shape(std::vector<ChartUV> charts, const std::array<int, 2>& texture) {
  for (ChartUV& chart : charts)
    for (Vec2& uv : chart.uv) uv.y() *= 1.0 * texture[1] / texture[0];
  return charts;
}

TEST(GridPacker, AspectPacksIntoATextureOfThatShape) {
  // One 4 x 1 strip: a square holds it at most at 2 * 4 / (4 + 1)^2 = 0.32 of its area (along
  // the diagonal); a 4:1 texture nearly fills up with it.
  const std::vector<ChartUV> strip = {fixtures::flat_chart(shapes::grid(8, 2, 4.0, 1.0), 1.0, 0.4)};
  GridPackerOptions square, wide;
  wide.aspect = 4.0;
  nlohmann::json in_square, in_wide;
  packed(strip, square, &in_square);
  const std::vector<ChartUV> wide_strip = packed(strip, wide, &in_wide);
  EXPECT_LE(in_square["efficiency"].get<double>(), 0.32);
  // The square-turn plan lays it about the diagonal (along a side it would be 0.25).
  EXPECT_GT(in_square["efficiency"].get<double>(), 0.29);
  EXPECT_TRUE(in_square["layout"]["square_turn"].get<bool>());
  EXPECT_GT(in_wide["efficiency"].get<double>(), 0.97);
  EXPECT_EQ(in_wide["texture_size"], nlohmann::json::array({1024, 256}));
  EXPECT_FALSE(in_square.contains("texture_size"));
  // In texels the strip keeps its shape: 4 times as wide as tall (u spans 4 times the texels v does).
  Vec2 lo = wide_strip[0].uv[0], hi = lo;
  for (const Vec2& uv : wide_strip[0].uv) lo = lo.cwiseMin(uv), hi = hi.cwiseMax(uv);
  EXPECT_NEAR((hi.x() - lo.x()) * 1024 / ((hi.y() - lo.y()) * 256), 4.0, 0.05);

  // Assorted charts on a wide and on a tall texture: inside [0,1]^2, apart by the gutter in texels.
  for (double aspect : {2.0, 0.5}) {
    GridPackerOptions options;
    options.resolution = 256;
    options.aspect = aspect;
    const std::array<int, 2> texture = texture_size(options);
    EXPECT_EQ(std::max(texture[0], texture[1]), 256);
    EXPECT_EQ(std::min(texture[0], texture[1]), 128);
    nlohmann::json report;
    const std::vector<ChartUV> result = packed(fixtures::assorted_charts(20, 3), options, &report);
    for (const ChartUV& chart : result)
      for (const Vec2& uv : chart.uv) ASSERT_TRUE(uv.minCoeff() >= 0.0 && uv.maxCoeff() <= 1.0);
    EXPECT_NEAR(input_uv_area(result), report["efficiency"].get<double>(), 1e-12);
    EXPECT_GT(report["efficiency"].get<double>(), 0.4);
    // A texel is 8 pixels at 2048 over the longer side: a gutter of 2 texels survives growing by 7.
    const std::vector<ChartUV> texels = in_texel_shape(result, texture);
    EXPECT_EQ(shared_pixels(texels, 2048, -1), 0) << aspect;
    EXPECT_EQ(shared_pixels(texels, 2048, 7), 0) << aspect;
  }
}

//! A digest of a layout that survives the last bits of floating point: every uv rounded to 1e-6.
std::uint64_t layout_digest(const std::vector<ChartUV>& charts) {
  std::uint64_t hash = 1469598103934665603ull;
  for (const ChartUV& chart : charts)
    for (const Vec2& uv : chart.uv)
      for (const double value : {uv.x(), uv.y()})
        hash = (hash ^ static_cast<std::uint64_t>(std::llround(value * 1e6))) * 1099511628211ull;
  return hash;
}

TEST(GridPacker, SearchShortcutsKeepTheExhaustiveSearchsLayouts) {
  // The search gives up orders and rows that provably cannot win (session 14); these layouts of
  // generated chart sets are what the search that packed every order in full chose (main at
  // 67e177c), for each kind of search: every rule and angle, several orders, a wide texture,
  // mirroring, tiles (where nothing is given up but the canvases are reused).
  struct Case {
    const char* name;
    int charts;
    unsigned seed;
    GridPackerOptions options;
    int used;
    int attempts;
    std::uint64_t digest;
  };
  GridPackerOptions base;
  base.resolution = 384;
  GridPackerOptions wide = base, mirrored = base, many_orders = papers_greedy(), tiles = base;
  wide.aspect = 2.0;
  mirrored.mirroring = true;
  many_orders.resolution = 384;
  many_orders.orders = 6;
  tiles.resolution = 128;
  tiles.tiles = 3;
  const Case cases[] = {
      {"default", 25, 7, base, 380, 11, 0xa85a6cadac3dfe1aull},
      {"default", 14, 3, base, 382, 12, 0x542f1dec07809d95ull},
      {"wide", 20, 11, wide, 370, 17, 0xec7017d3af587ba4ull},
      {"mirrored", 16, 19, mirrored, 382, 15, 0xf5cfb1dd86380e3aull},
      {"orders", 30, 23, many_orders, 380, 2, 0x437bec2bf462433full},
      {"tiles", 30, 5, tiles, 128, 24, 0x68a302316a1dd767ull},
  };
  for (const Case& c : cases) {
    nlohmann::json report;
    const std::vector<ChartUV> result = packed(fixtures::assorted_charts(c.charts, c.seed), c.options, &report);
    EXPECT_EQ(report["used_cells"].get<int>(), c.used) << c.name << " " << c.seed;
    EXPECT_EQ(report["scale_attempts"].get<int>(), c.attempts) << c.name << " " << c.seed;
    EXPECT_EQ(layout_digest(result), c.digest) << c.name << " " << c.seed;
  }
}

TEST(GridPacker, BadInputIsAnError) {
  std::vector<ChartUV> none;
  Progress quiet;
  EXPECT_THROW(pack_charts_on_grid(none, {}, quiet), InputError);
  std::vector<ChartUV> broken = {fixtures::flat_chart(shapes::grid(2, 2), 1.0, 0.0)};
  broken[0].uv.pop_back();
  EXPECT_THROW(pack_charts_on_grid(broken, {}, quiet), InputError);
  broken = {fixtures::flat_chart(shapes::grid(2, 2), 1.0, 0.0)};
  broken[0].uv[0].x() = std::nan("");
  EXPECT_THROW(pack_charts_on_grid(broken, {}, quiet), InputError);
}

TEST(GridPacker, RegisteredWithStrictOptions) {
  register_builtin_plugins();
  const auto packer = PackerRegistry::instance().create(
      YAML::Load("{name: grid, resolution: 512, gutter: 4, mirroring: true, rotation: quarter}"), "packer");
  EXPECT_EQ(packer->name(), "grid");
  EXPECT_THROW(PackerRegistry::instance().create(YAML::Load("{name: grid, gutterr: 4}"), "packer"),
               ConfigError);
  EXPECT_THROW(PackerRegistry::instance().create(YAML::Load("{name: grid, rotation: sideways}"), "packer"),
               ConfigError);
  EXPECT_THROW(PackerRegistry::instance().create(YAML::Load("{name: grid, resolution: 2}"), "packer"),
               ConfigError);
  for (const char* bad :
       {"{name: grid, angles: 0}", "{name: grid, angles: 9}", "{name: grid, orders: 17}",
        "{name: grid, tiles: -1}", "{name: grid, texels_per_unit: -2}", "{name: grid, placement: diagonal}",
        "{name: grid, aspect: 0}", "{name: grid, aspect: 17}", "{name: grid, resolution: 64, aspect: 16}",
        "{name: grid, resolution: 64, gutter: 10, aspect: 2}"})
    EXPECT_THROW(PackerRegistry::instance().create(YAML::Load(bad), "packer"), ConfigError) << bad;
  EXPECT_EQ(
      PackerRegistry::instance()
          .create(YAML::Load("{name: grid, placement: square, angles: 2, tiles: 4, texels_per_unit: 64}"),
                  "packer")
          ->name(),
      "grid");
}

}  // namespace
}  // namespace fa
