// The grid packer's raster side against exhaustive references: masks turned cell by cell, a
// canvas's runs recounted from its cells, and the best placement found by trying every position.
// The packer's shortcuts (masks turned from their runs, runs rewritten a run at a time, rows and
// columns cut by the best key and by a limit) must give exactly what the slow way gives.

#include "solvers/pack/cell_canvas.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <tuple>

namespace fa {
namespace {

//! A blob of cells: a few random rectangles and discs (with holes and separate pieces), or noise.
std::vector<std::uint8_t> random_cells(std::mt19937& random, int width, int height, bool noise) {
  std::vector<std::uint8_t> cells(static_cast<size_t>(width) * height, 0);
  if (noise) {
    for (std::uint8_t& cell : cells) cell = random() % 3 == 0;
    return cells;
  }
  for (int piece = 0; piece < 3; ++piece) {
    const int cx = random() % width, cy = random() % height, rx = 1 + random() % width, ry = 1 + random() % height;
    const bool disc = random() % 2 == 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const double u = 1.0 * (x - cx) / rx, v = 1.0 * (y - cy) / ry;
        if (disc ? u * u + v * v <= 1.0 : std::abs(u) <= 0.5 && std::abs(v) <= 0.5)
          cells[static_cast<size_t>(y) * width + x] = 1;
      }
  }
  return cells;
}

//! The mask's cells as a row-major grid.
std::vector<std::uint8_t> grid_of(const CellMask& mask) {
  std::vector<std::uint8_t> cells(static_cast<size_t>(mask.width) * mask.height, 0);
  for (const CellMask::Run& run : mask.runs)
    for (int x = run.lo; x <= run.hi; ++x) cells[static_cast<size_t>(run.row) * mask.width + x] = 1;
  return cells;
}

TEST(CellCanvas, MasksOfEverySymmetryAreTheCellsMovedOneByOne) {
  std::mt19937 random(5);
  const std::vector<int> symmetries = {0, 1, 2, 3, 4, 5, 6, 7};
  for (int trial = 0; trial < 60; ++trial) {
    const int width = 1 + random() % 23, height = 1 + random() % 17;
    const std::vector<std::uint8_t> cells = random_cells(random, width, height, trial % 4 == 0);
    const std::vector<CellMask> masks = make_masks(cells, width, height, symmetries);
    ASSERT_EQ(masks.size(), symmetries.size());
    for (const int symmetry : symmetries) {
      const CellMask& mask = masks[symmetry];
      const bool odd = symmetry % 2 == 1;
      ASSERT_EQ(mask.width, odd ? height : width);
      ASSERT_EQ(mask.height, odd ? width : height);
      // Each cell's centre moved as the packer moves the chart's points.
      std::vector<std::uint8_t> expected(cells.size(), 0);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          if (!cells[static_cast<size_t>(y) * width + x]) continue;
          const Vec2 p = transform_point(symmetry, Vec2(x + 0.5, y + 0.5), width, height);
          expected[static_cast<size_t>(std::floor(p.y())) * mask.width + static_cast<size_t>(std::floor(p.x()))] = 1;
        }
      EXPECT_EQ(grid_of(mask), expected) << "trial " << trial << " symmetry " << symmetry;
      // Runs are maximal and in order: row by row, left to right, never touching.
      for (size_t k = 1; k < mask.runs.size(); ++k) {
        const CellMask::Run &before = mask.runs[k - 1], &run = mask.runs[k];
        EXPECT_TRUE(run.row > before.row || (run.row == before.row && run.lo > before.hi + 1))
            << "trial " << trial << " symmetry " << symmetry << " run " << k;
      }
    }
  }
}

//! A canvas kept cell by cell beside a Canvas: the cells a mask occupies grown by the gutter.
struct ReferenceCanvas {
  int width, height;
  std::vector<std::uint8_t> occupied;
  ReferenceCanvas(int w, int h) : width(w), height(h), occupied(static_cast<size_t>(w) * h, 0) {}
  void occupy(const CellMask& mask, int a, int b, int gutter) {
    for (const CellMask::Run& run : mask.runs)
      for (int y = b + run.row - gutter; y <= b + run.row + gutter; ++y)
        for (int x = a + run.lo - gutter; x <= a + run.hi + gutter; ++x)
          if (x >= 0 && x < width && y >= 0 && y < height) occupied[static_cast<size_t>(y) * width + x] = 1;
  }
  bool free_at(const CellMask& mask, int a, int b) const {
    for (const CellMask::Run& run : mask.runs)
      for (int x = a + run.lo; x <= a + run.hi; ++x)
        if (occupied[static_cast<size_t>(b + run.row) * width + x]) return false;
    return true;
  }
  //! The signed length of the run of equal cells from (x, y) rightwards.
  int run_right(int x, int y) const {
    const std::uint8_t* row = occupied.data() + static_cast<size_t>(y) * width;
    int end = x;
    while (end < width && row[end] == row[x]) ++end;
    return row[x] ? x - end : end - x;
  }
};

void expect_same_runs(const Canvas& canvas, const ReferenceCanvas& reference, const std::string& where) {
  for (int y = 0; y < reference.height; ++y) {
    int widest_gap = 0, tail_start = reference.width;
    for (int x = 0; x < reference.width; ++x) {
      const int run = reference.run_right(x, y);
      ASSERT_EQ(canvas.run_right(x, y), run) << where << " at " << x << ", " << y;
      const bool starts = x == 0 || reference.occupied[static_cast<size_t>(y) * reference.width + x - 1];
      if (run > 0 && starts) {
        if (x + run == reference.width)
          tail_start = x;
        else
          widest_gap = std::max(widest_gap, run);
      }
    }
    EXPECT_EQ(canvas.widest_gap(y), widest_gap) << where << " row " << y;
    EXPECT_EQ(canvas.tail_start(y), tail_start) << where << " row " << y;
  }
}

TEST(CellCanvas, RunsStayTheCellsRunsThroughOccupyAndClear) {
  std::mt19937 random(11);
  Canvas canvas(57, 41);
  for (int round = 0; round < 3; ++round) {  // a cleared canvas is as good as a new one
    ReferenceCanvas reference(57, 41);
    for (int step = 0; step < 25; ++step) {
      const int w = 1 + random() % 15, h = 1 + random() % 12;
      const CellMask mask = make_masks(random_cells(random, w, h, step % 5 == 0), w, h, {0})[0];
      const int a = static_cast<int>(random() % (57 - w + 1)), b = static_cast<int>(random() % (41 - h + 1));
      const int gutter = static_cast<int>(random() % 3);
      canvas.occupy(mask, a, b, gutter);
      reference.occupy(mask, a, b, gutter);
      expect_same_runs(canvas, reference, "round " + std::to_string(round) + " step " + std::to_string(step));
    }
    canvas.clear();
    expect_same_runs(canvas, ReferenceCanvas(57, 41), "cleared after round " + std::to_string(round));
  }
}

//! The key the packer ranks positions by, as a tuple: (figure, second figure, variation, b, a).
using Key = std::tuple<int, int, int, int, int>;

Key rule_key(PlacementRule rule, const Canvas& canvas, const CellMask& mask, int variation, int a, int b, int floor) {
  const int top = b + mask.height, corner = std::max(a + mask.width, canvas.rows_as_columns(top));
  switch (rule) {
    case PlacementRule::Corner:
      return {corner, 0, variation, b, a};
    case PlacementRule::BottomLeft:
      return {top, 0, variation, b, a};
    default:
      return {std::max(floor, corner), top, variation, b, a};
  }
}

TEST(CellCanvas, BestPlacementIsTheLeastKeyOfEveryFreePosition) {
  std::mt19937 random(3);
  const PlacementRule rules[] = {PlacementRule::Corner, PlacementRule::BottomLeft, PlacementRule::Square};
  int compared = 0, limited = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int width = trial % 2 ? 48 : 64, height = trial % 3 ? 48 : 40;  // square and other shapes
    Canvas canvas(width, height);
    ReferenceCanvas reference(width, height);
    for (int step = 0; step < static_cast<int>(random() % 12); ++step) {
      const int w = 2 + random() % 14, h = 2 + random() % 14;
      const CellMask mask = make_masks(random_cells(random, w, h, false), w, h, {0})[0];
      const int a = static_cast<int>(random() % (width - w + 1)), b = static_cast<int>(random() % (height - h + 1));
      canvas.occupy(mask, a, b, 1);
      reference.occupy(mask, a, b, 1);
    }
    const int w = 1 + random() % 18, h = 1 + random() % 18;
    std::vector<int> variations = {0, 1, 2, 3};
    if (trial % 4 == 3) variations = {2, 3};  // a subset, as plans give small charts
    const std::vector<CellMask> masks = make_masks(random_cells(random, w, h, false), w, h, {0, 1, 2, 3});
    const int used = static_cast<int>(random() % width);
    for (const PlacementRule rule : rules) {
      std::optional<Key> least;
      for (const int v : variations) {
        const CellMask& mask = masks[v];
        if (mask.runs.empty()) continue;
        for (int b = 0; b + mask.height <= height; ++b)
          for (int a = 0; a + mask.width <= width; ++a)
            if (reference.free_at(mask, a, b)) {
              const Key key = rule_key(rule, canvas, mask, v, a, b, used);
              if (!least || key < *least) least = key;
            }
      }
      const std::optional<CellPlacement> found = best_placement(canvas, masks, variations, rule, used);
      ASSERT_EQ(found.has_value(), least.has_value()) << "trial " << trial;
      if (!least) continue;
      ++compared;
      EXPECT_EQ(found->variation, std::get<2>(*least)) << "trial " << trial;
      EXPECT_EQ(found->b, std::get<3>(*least)) << "trial " << trial;
      EXPECT_EQ(found->a, std::get<4>(*least)) << "trial " << trial;
      // With a limit: the same winner whenever its corner figure is below it, else nothing or the
      // same winner (the Square rule's floor stays below the limit, as the packer keeps it).
      const CellMask& winner = masks[found->variation];
      const int corner = std::max(found->a + winner.width, canvas.rows_as_columns(found->b + winner.height));
      for (const int limit : {corner + 1, corner, corner - 1, used + 1}) {
        if (limit <= used && rule == PlacementRule::Square) continue;
        const std::optional<CellPlacement> capped = best_placement(canvas, masks, variations, rule, used, limit);
        if (corner < limit) {
          ASSERT_TRUE(capped.has_value()) << "trial " << trial << " limit " << limit;
        }
        if (!capped) continue;
        ++limited;
        EXPECT_EQ(std::tie(capped->variation, capped->b, capped->a), std::tie(found->variation, found->b, found->a))
            << "trial " << trial << " limit " << limit;
      }
    }
  }
  // The trials are not vacuous: most rules found a place, and limits were met and passed.
  EXPECT_GT(compared, 60);
  EXPECT_GT(limited, 60);
}

}  // namespace
}  // namespace fa
