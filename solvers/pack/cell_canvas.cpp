#include "solvers/pack/cell_canvas.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

namespace fa {

Vec2 transform_point(int variation, Vec2 p, int width, int height) {
  const int symmetry = variation % kGridSymmetries;
  if (symmetry >= 4) p.x() = width - p.x();
  for (int turn = 0; turn < symmetry % 4; ++turn) {
    p = Vec2(height - p.y(), p.x());
    std::swap(width, height);
  }
  return p;
}

namespace {

//! The runs of the row-major rows x cols array `source` of 0 and 1, row by row, left to right.
CellMask run_encode(const std::vector<std::uint8_t>& source, int rows, int cols) {
  CellMask mask;
  mask.width = cols;
  mask.height = rows;
  for (int y = 0; y < rows; ++y) {
    const std::uint8_t* row = source.data() + static_cast<size_t>(y) * cols;
    const std::uint8_t* end = row + cols;
    for (const std::uint8_t* x = row; x != end;) {  // memchr: a mask can have millions of cells
      const void* lo = std::memchr(x, 1, end - x);
      if (!lo) break;
      const void* hi = std::memchr(lo, 0, end - static_cast<const std::uint8_t*>(lo));
      x = hi ? static_cast<const std::uint8_t*>(hi) : end;
      mask.runs.push_back({y, static_cast<int>(static_cast<const std::uint8_t*>(lo) - row),
                           static_cast<int>(x - row) - 1});
    }
  }
  return mask;
}

//! The runs of the transpose of `mask` (its columns as rows), from its runs alone: a column's run
//! opens or closes only where a row's runs differ from the row's below, so the cost is the
//! outline's length in cells, not the mask's area.
CellMask transposed(const CellMask& mask) {
  struct Column {
    int column, lo, hi;
  };
  std::vector<Column> closed;
  std::vector<int> opened(mask.width, -1);  // per column, the row its current run started in
  std::vector<int> points;
  size_t row_begin = 0;
  for (int y = 0, below_begin = 0, below_end = 0; y <= mask.height; ++y) {
    size_t row_end = row_begin;
    while (row_end < mask.runs.size() && mask.runs[row_end].row == y) ++row_end;
    // The pieces of the row where membership of this row and the one below is the same.
    points.clear();
    for (size_t k = below_begin; k < static_cast<size_t>(below_end); ++k)
      points.insert(points.end(), {mask.runs[k].lo, mask.runs[k].hi + 1});
    for (size_t k = row_begin; k < row_end; ++k) points.insert(points.end(), {mask.runs[k].lo, mask.runs[k].hi + 1});
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    size_t in_below = below_begin, in_row = row_begin;
    for (size_t p = 0; p + 1 < points.size(); ++p) {
      const int from = points[p], to = points[p + 1];
      while (in_below < static_cast<size_t>(below_end) && mask.runs[in_below].hi < from) ++in_below;
      while (in_row < row_end && mask.runs[in_row].hi < from) ++in_row;
      const bool was = in_below < static_cast<size_t>(below_end) && mask.runs[in_below].lo <= from;
      const bool is = in_row < row_end && mask.runs[in_row].lo <= from;
      if (was == is) continue;
      for (int x = from; x < to; ++x) {
        if (is)
          opened[x] = y;
        else
          closed.push_back({x, opened[x], y - 1});
      }
    }
    below_begin = static_cast<int>(row_begin);
    below_end = static_cast<int>(row_end);
    row_begin = row_end;
  }
  // Runs closed row by row: sorted by column (stably, so each column's stay in row order).
  std::vector<size_t> column_start(static_cast<size_t>(mask.width) + 1, 0);
  for (const Column& run : closed) ++column_start[run.column + 1];
  for (int x = 0; x < mask.width; ++x) column_start[x + 1] += column_start[x];
  CellMask out;
  out.width = mask.height;
  out.height = mask.width;
  out.runs.resize(closed.size());
  for (const Column& run : closed) out.runs[column_start[run.column]++] = {run.column, run.lo, run.hi};
  return out;
}

//! `mask` with its rows in reverse order when `flip_rows` and each row read right to left when
//! `reverse`, runs again row by row, left to right: O(runs).
CellMask flipped(const CellMask& mask, bool flip_rows, bool reverse) {
  std::vector<size_t> row_start(static_cast<size_t>(mask.height) + 1, 0);
  for (const CellMask::Run& run : mask.runs) ++row_start[run.row + 1];
  for (int y = 0; y < mask.height; ++y) row_start[y + 1] += row_start[y];
  CellMask out;
  out.width = mask.width;
  out.height = mask.height;
  out.runs.reserve(mask.runs.size());
  for (int t = 0; t < mask.height; ++t) {
    const int y = flip_rows ? mask.height - 1 - t : t;
    const size_t begin = row_start[y], end = row_start[y + 1];
    for (size_t k = 0; k < end - begin; ++k) {
      const CellMask::Run& run = mask.runs[reverse ? end - 1 - k : begin + k];
      out.runs.push_back(reverse ? CellMask::Run{t, mask.width - 1 - run.hi, mask.width - 1 - run.lo}
                                 : CellMask::Run{t, run.lo, run.hi});
    }
  }
  return out;
}

}  // namespace

std::vector<CellMask> make_masks(const std::vector<std::uint8_t>& cells, int width, int height,
                                 const std::vector<int>& variations) {
  // Each symmetry is the runs of the cells (or of their transpose, for odd quarter turns) with
  // rows and columns flipped as transform_point moves the cells' centres, so only the cells are
  // read one by one (a mask can have millions of them); the rest costs passes over the runs.
  const CellMask straight = run_encode(cells, height, width);
  CellMask turned;
  std::vector<CellMask> masks;
  masks.reserve(variations.size());
  for (const int variation : variations) {
    const int symmetry = variation % kGridSymmetries;
    const bool mirrored = symmetry >= 4, odd = symmetry % 2 == 1;
    if (odd && turned.width == 0) turned = transposed(straight);
    switch (symmetry % 4) {
      case 0:
        masks.push_back(flipped(straight, false, mirrored));
        break;
      case 1:
        masks.push_back(flipped(turned, mirrored, true));
        break;
      case 2:
        masks.push_back(flipped(straight, true, !mirrored));
        break;
      default:
        masks.push_back(flipped(turned, !mirrored, false));
        break;
    }
  }
  return masks;
}

Canvas::Canvas(int width, int height)
    : width_(width), height_(height), dirty_lo_(0), dirty_hi_(height - 1),
      run_right_(static_cast<size_t>(width) * height), widest_gap_(height, 0), tail_start_(height, 0) {
  clear();
}

void Canvas::clear() {
  // Every row of an empty canvas is one free run.
  for (int x = 0; x < width_; ++x) run_right_[x] = static_cast<std::int16_t>(width_ - x);
  for (int y = std::max(1, dirty_lo_); y <= dirty_hi_; ++y)
    std::copy(run_right_.begin(), run_right_.begin() + width_, run_right_.begin() + static_cast<size_t>(y) * width_);
  for (int y = dirty_lo_; y <= dirty_hi_; ++y) widest_gap_[y] = tail_start_[y] = 0;
  dirty_lo_ = height_;
  dirty_hi_ = -1;
}

int Canvas::rows_as_columns(int rows) const {
  return static_cast<int>((static_cast<std::int64_t>(rows) * width_ + height_ - 1) / height_);
}

void Canvas::occupy(const CellMask& mask, int a, int b, int gutter) {
  const int y_lo = std::max(0, b - gutter), y_hi = std::min(height_ - 1, b + mask.height - 1 + gutter);
  if (y_hi < y_lo) return;
  // Per canvas row, the span of cells this chart marks.
  std::vector<int> span_lo(y_hi - y_lo + 1, width_), span_hi(y_hi - y_lo + 1, -1);
  for (const CellMask::Run& run : mask.runs) {
    const int y0 = std::max(0, b + run.row - gutter), y1 = std::min(height_ - 1, b + run.row + gutter);
    const int x0 = std::max(0, a + run.lo - gutter), x1 = std::min(width_ - 1, a + run.hi + gutter);
    if (x1 < x0) continue;
    for (int y = y0; y <= y1; ++y) {
      std::fill(run_right_.begin() + static_cast<size_t>(y) * width_ + x0,
                run_right_.begin() + static_cast<size_t>(y) * width_ + x1 + 1, std::int16_t{-1});
      span_lo[y - y_lo] = std::min(span_lo[y - y_lo], x0);
      span_hi[y - y_lo] = std::max(span_hi[y - y_lo], x1);
    }
  }
  for (int y = y_lo; y <= y_hi; ++y)
    if (span_hi[y - y_lo] >= 0) {
      update_row(y, span_lo[y - y_lo], span_hi[y - y_lo]);
      summarize_row(y);
    }
  dirty_lo_ = std::min(dirty_lo_, y_lo);
  dirty_hi_ = std::max(dirty_hi_, y_hi);
}

void Canvas::summarize_row(int y) {
  const std::int16_t* runs = run_right_.data() + static_cast<size_t>(y) * width_;
  int widest = 0, tail = width_;
  for (int x = 0; x < width_; x += std::abs(runs[x]))
    if (runs[x] > 0) {
      if (x + runs[x] == width_)
        tail = x;
      else
        widest = std::max<int>(widest, runs[x]);
    }
  widest_gap_[y] = widest;
  tail_start_[y] = tail;
}

void Canvas::update_row(int y, int x0, int x1) {
  // A cell's run depends only on the cells from it rightwards: right of x1 nothing changed, and
  // left of x0 only the run that reaches x0 changes. So the row is rewritten from x1 leftwards one
  // run of equal cells at a time (a ramp of lengths, which the compiler vectorizes), until a run
  // has been written that starts left of x0: the runs before it end where it starts, as before.
  std::int16_t* runs = run_right_.data() + static_cast<size_t>(y) * width_;
  int right = x1 + 1 < width_ ? runs[x1 + 1] : 0;  // the run just right of the cells being written
  for (int x = x1; x >= 0;) {
    const bool occupied = runs[x] < 0;
    const int sign = occupied ? -1 : 1;
    const int base = (right < 0) == occupied && right != 0 ? std::abs(right) : 0;  // a run that goes on past x
    if (x < x0 && runs[x] == sign * (base + 1)) break;  // unchanged, and so is every cell left of it
    int start = x;
    // Four cells at a time while their sign bits all say the same, then one by one.
    constexpr std::uint64_t kSigns = 0x8000800080008000ull;
    const std::uint64_t same = occupied ? kSigns : 0;
    for (std::uint64_t four; start >= 4; start -= 4) {
      std::memcpy(&four, runs + start - 4, sizeof four);
      if ((four & kSigns) != same) break;
    }
    while (start > 0 && (runs[start - 1] < 0) == occupied) --start;
    for (int i = start; i <= x; ++i) runs[i] = static_cast<std::int16_t>(sign * (base + x - i + 1));
    if (start < x0) break;
    right = runs[start];
    x = start - 1;
  }
}

namespace {

// Placements are ranked by one integer key: the rule's figure (15 bits: canvases are at most
// 16384 cells), a second figure (15 bits), variation (6 bits), b and a (14 bits each).
constexpr int kCoordinateBits = 14;
constexpr int kFigureBits = 15;
constexpr int kVariationBits = 6;
static_assert(kMaxVariations <= (1 << kVariationBits));

std::uint64_t placement_key(int extent, int second, int variation, int b, int a) {
  std::uint64_t key = static_cast<std::uint64_t>(extent);
  key = key << kFigureBits | static_cast<std::uint64_t>(second);
  key = key << kVariationBits | static_cast<std::uint64_t>(variation);
  key = key << kCoordinateBits | static_cast<std::uint64_t>(b);
  return key << kCoordinateBits | static_cast<std::uint64_t>(a);
}

int key_extent(std::uint64_t key) {
  return static_cast<int>(key >> (kFigureBits + kVariationBits + 2 * kCoordinateBits));
}

//! -1 if `mask` fits at (a, b), else the next a worth testing on this row.
int test_position(const Canvas& canvas, const CellMask& mask, int a, int b, size_t& hint) {
  const size_t count = mask.runs.size();
  for (size_t step = 0, r = hint; step < count; ++step, r = r + 1 == count ? 0 : r + 1) {
    const CellMask::Run& run = mask.runs[r];
    const int x = a + run.lo, y = b + run.row;
    const int cells = canvas.run_right(x, y);
    if (cells < run.hi - run.lo + 1) {
      hint = r;
      // Inside an occupied run, skip to its end; a free run that is too short can only be used
      // by starting past the obstacle that ends it.
      if (cells < 0) return a - cells;
      return x + cells < canvas.width() ? a + cells - canvas.run_right(x + cells, y) : a + cells + 1;
    }
  }
  return -1;
}

}  // namespace

std::optional<CellPlacement> best_placement(const Canvas& canvas, const std::vector<CellMask>& masks,
                                            const std::vector<int>& variations, PlacementRule rule,
                                            int floor, int limit) {
  const std::uint64_t none = std::numeric_limits<std::uint64_t>::max();
  std::atomic<std::uint64_t> best{none};
  const int width = canvas.width(), height = canvas.height();
  tbb::parallel_for(0, static_cast<int>(variations.size()), [&](int vi) {
    const int variation = variations[vi];
    const CellMask& mask = masks[variation];
    if (mask.width > width || mask.height > height || mask.runs.empty()) return;
    // The mask's longest run: where a canvas row has no gap as long, the run can only lie in the
    // row's free tail, which bounds a from below before any cell is read (more runs than this one
    // cost more reads per row than they save).
    const CellMask::Run& longest = *std::max_element(
        mask.runs.begin(), mask.runs.end(), [](const auto& p, const auto& q) { return p.hi - p.lo < q.hi - q.lo; });
    tbb::parallel_for(tbb::blocked_range<int>(0, height - mask.height + 1, 16), [&](const auto& rows) {
      size_t hint = 0;
      for (int b = rows.begin(); b != rows.end(); ++b) {
        const int top = b + mask.height, tall = canvas.rows_as_columns(top);
        auto key_at = [&](int a) {
          const int corner = std::max(a + mask.width, tall);
          return rule == PlacementRule::Corner       ? placement_key(corner, 0, variation, b, a)
                 : rule == PlacementRule::BottomLeft ? placement_key(top, 0, variation, b, a)
                                                     : placement_key(std::max(floor, corner), top, variation, b, a);
        };
        // Every key of this row is at least the one at a = 0, and that bound grows with b: once
        // it is not below the best key found, no row above can hold a better position.
        const std::uint64_t current = best.load(std::memory_order_relaxed);
        if (tall >= limit || (current != none && key_at(0) >= current)) break;
        int a_max = width - mask.width;
        if (rule != PlacementRule::BottomLeft) {
          // The rule's figure is at least a + m: positions past the best figure or the limit lose.
          a_max = std::min(a_max, limit - 1 - mask.width);
          if (current != none) a_max = std::min(a_max, key_extent(current) - mask.width);
        }
        int a = 0;
        if (canvas.widest_gap(b + longest.row) < longest.hi - longest.lo + 1)
          a = std::max(a, canvas.tail_start(b + longest.row) - longest.lo);
        while (a <= a_max) {
          const int next = test_position(canvas, mask, a, b, hint);
          if (next >= 0) {
            a = next;
            continue;
          }
          const std::uint64_t key = key_at(a);
          std::uint64_t seen = best.load(std::memory_order_relaxed);
          while (key < seen && !best.compare_exchange_weak(seen, key, std::memory_order_relaxed)) {
          }
          break;
        }
      }
    });
  });
  const std::uint64_t key = best.load();
  if (key == none) return std::nullopt;
  const std::uint64_t coordinate_mask = (std::uint64_t{1} << kCoordinateBits) - 1;
  CellPlacement placement;
  placement.a = static_cast<int>(key & coordinate_mask);
  placement.b = static_cast<int>((key >> kCoordinateBits) & coordinate_mask);
  placement.variation = static_cast<int>((key >> (2 * kCoordinateBits)) & ((1u << kVariationBits) - 1));
  placement.extent = key_extent(key);
  return placement;
}

}  // namespace fa
