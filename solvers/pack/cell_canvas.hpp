#pragma once
// The grid packer's raster side: a chart as rows of occupied cells (one mask per variation),
// the canvas of one texture tile, and the search for the best free position of a mask on it.
// The position test skips whole runs of occupied or too-short free cells, so a scan costs about
// one probe per obstacle a row crosses rather than one per cell.

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! Rows of occupied cells of a width x height grid as runs [lo, hi] per row.
struct CellMask {
  int width = 0;
  int height = 0;
  struct Run {
    int row, lo, hi;
  };
  std::vector<Run> runs;
};

//! Turns of a chart on the grid: variation % 8 = 4 * mirrored + quarter turns (counter-clockwise,
//! inside the box, which stays anchored at the origin); variation / 8 selects the chart's base
//! frame (one per base angle the packer tries).
constexpr int kGridSymmetries = 8;
constexpr int kMaxVariations = 64;

//! Maps a point of a width x height box by the grid symmetry variation % 8: first x -> width - x
//! if mirrored, then the quarter turns.
Vec2 transform_point(int variation, Vec2 p, int width, int height);

//! The masks of `cells` (row-major, width x height) under the grid symmetries variation % 8 of
//! `variations`, in that order.
std::vector<CellMask> make_masks(const std::vector<std::uint8_t>& cells, int width, int height,
                                 const std::vector<int>& variations);

//! One texture tile's cells (width x height): per cell, the length of the run of equal cells that
//! starts there going right, positive for free runs and negative for occupied ones (already grown
//! by the gutter), which lets a failed placement test jump past the obstacle at once. 16 bits a
//! cell (a side is at most 16384 cells): the search reads these cells more than anything else.
class Canvas {
 public:
  Canvas(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  int run_right(int x, int y) const { return run_right_[static_cast<size_t>(y) * width_ + x]; }
  //! The longest free run of row y that an occupied cell ends (0 if none).
  int widest_gap(int y) const { return widest_gap_[y]; }
  //! Where the free run of row y that reaches the right edge starts (width if it is occupied).
  int tail_start(int y) const { return tail_start_[y]; }
  //! `rows` measured in columns at the canvas's aspect, rounded up: ceil(rows * width / height),
  //! so that a corner of the canvas's shape compares its two sides as one figure (rows on a
  //! square canvas).
  int rows_as_columns(int rows) const;
  //! Marks the mask's cells at offset (a, b), grown by `gutter` cells in x and y.
  void occupy(const CellMask& mask, int a, int b, int gutter);
  //! Frees every cell again, rewriting only the rows occupied since the last clear.
  void clear();

 private:
  //! Recomputes the runs of row y after cells x0..x1 of it changed (the sign of each cell's run
  //! is already right: an occupied cell is negative).
  void update_row(int y, int x0, int x1);
  //! widest_gap and tail_start of row y from its runs.
  void summarize_row(int y);

  int width_, height_;
  int dirty_lo_, dirty_hi_;  //!< the rows occupied since the last clear (empty when lo > hi)
  std::vector<std::int16_t> run_right_;
  std::vector<int> widest_gap_, tail_start_;
};

//! What a placement minimizes first.
enum class PlacementRule {
  Corner,      //!< max(a + m, b + n): the square from the origin the chart needs (the paper's); on
               //!< a canvas of another shape b + n is measured in columns (Canvas::rows_as_columns)
  BottomLeft,  //!< b + n, the chart's top edge: rows are filled across the whole canvas width
  Square,      //!< max(M, a + m, b + n), M the square already used, then b + n: the used square is
               //!< filled from the bottom before it grows
};

//! A position found for a chart: its variation and the offset (a, b) of its mask.
struct CellPlacement {
  int variation = 0, a = 0, b = 0;
  int extent = 0;  //!< the rule's figure: max(a + m, b + n) (in columns) or b + n
};

//! Among the allowed variations (indices into `masks`) and every position where a mask's cells are
//! all free, the one ranked first by (the rule's figure, variation, b, a): with `Corner` the
//! paper's criterion (closest to the lower-left corner), with a total order, so the winner does
//! not depend on which thread finds what first. Nothing if no variation fits. Rows are searched
//! in parallel. `floor` is M for the rule `Square`.
//! `limit` is for a caller that discards a layout whose used square M reaches it: when the
//! winner's max(a + m, b + n in columns) would be `limit` or more, nothing may be returned (the
//! search then stops early); whatever is returned is the winner.
std::optional<CellPlacement> best_placement(const Canvas& canvas, const std::vector<CellMask>& masks,
                                            const std::vector<int>& variations, PlacementRule rule,
                                            int floor = 0, int limit = std::numeric_limits<int>::max());

}  // namespace fa
