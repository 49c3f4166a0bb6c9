#include "solvers/pack/cell_canvas.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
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

CellMask make_mask(const std::vector<std::uint8_t>& cells, int width, int height, int variation) {
  CellMask mask;
  const bool swapped = (variation % 4) % 2 == 1;
  mask.width = swapped ? height : width;
  mask.height = swapped ? width : height;
  // Where transform_point takes the centre of cell (x, y), in integer arithmetic: a mask can have
  // millions of cells.
  const int symmetry = variation % kGridSymmetries;
  const bool mirrored = symmetry >= 4;
  std::vector<std::uint8_t> turned(static_cast<size_t>(mask.width) * mask.height, 0);
  for (int y = 0; y < height; ++y)
    for (int x0 = 0; x0 < width; ++x0) {
      if (!cells[static_cast<size_t>(y) * width + x0]) continue;
      const int x = mirrored ? width - 1 - x0 : x0;
      int tx = x, ty = y;
      switch (symmetry % 4) {
        case 1:
          tx = height - 1 - y, ty = x;
          break;
        case 2:
          tx = width - 1 - x, ty = height - 1 - y;
          break;
        case 3:
          tx = y, ty = width - 1 - x;
          break;
        default:
          break;
      }
      turned[static_cast<size_t>(ty) * mask.width + tx] = 1;
    }
  for (int y = 0; y < mask.height; ++y) {
    int x = 0;
    while (x < mask.width) {
      if (!turned[static_cast<size_t>(y) * mask.width + x]) {
        ++x;
        continue;
      }
      const int lo = x;
      while (x < mask.width && turned[static_cast<size_t>(y) * mask.width + x]) ++x;
      mask.runs.push_back({y, lo, x - 1});
    }
  }
  return mask;
}

Canvas::Canvas(int size)
    : size_(size),
      occupied_(static_cast<size_t>(size) * size, 0),
      run_right_(static_cast<size_t>(size) * size) {
  for (int y = 0; y < size; ++y) update_row(y);
}

void Canvas::occupy(const CellMask& mask, int a, int b, int gutter) {
  for (const CellMask::Run& run : mask.runs) {
    const int y0 = std::max(0, b + run.row - gutter), y1 = std::min(size_ - 1, b + run.row + gutter);
    const int x0 = std::max(0, a + run.lo - gutter), x1 = std::min(size_ - 1, a + run.hi + gutter);
    for (int y = y0; y <= y1; ++y)
      std::fill(occupied_.begin() + static_cast<size_t>(y) * size_ + x0,
                occupied_.begin() + static_cast<size_t>(y) * size_ + x1 + 1, 1);
  }
  for (int y = std::max(0, b - gutter); y <= std::min(size_ - 1, b + mask.height - 1 + gutter); ++y)
    update_row(y);
}

void Canvas::update_row(int y) {
  int run = 0;
  for (int x = size_ - 1; x >= 0; --x) {
    const size_t i = static_cast<size_t>(y) * size_ + x;
    if (occupied_[i])
      run = run < 0 ? run - 1 : -1;
    else
      run = run > 0 ? run + 1 : 1;
    run_right_[i] = run;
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
  for (size_t step = 0; step < count; ++step) {
    const size_t r = (hint + step) % count;
    const CellMask::Run& run = mask.runs[r];
    const int cells = canvas.run_right(a + run.lo, b + run.row);
    if (cells < run.hi - run.lo + 1) {
      hint = r;
      // Inside an occupied run, skip to its end; a free run that is too short can only be used
      // by starting past the obstacle that ends it.
      return cells < 0 ? a - cells : a + cells + 1;
    }
  }
  return -1;
}

}  // namespace

std::optional<CellPlacement> best_placement(const Canvas& canvas, const std::vector<CellMask>& masks,
                                            const std::vector<int>& variations, PlacementRule rule,
                                            int floor) {
  const std::uint64_t none = std::numeric_limits<std::uint64_t>::max();
  std::atomic<std::uint64_t> best{none};
  const int size = canvas.size();
  tbb::parallel_for(0, static_cast<int>(variations.size()), [&](int vi) {
    const int variation = variations[vi];
    const CellMask& mask = masks[variation];
    if (mask.width > size || mask.height > size || mask.runs.empty()) return;
    tbb::parallel_for(tbb::blocked_range<int>(0, size - mask.height + 1, 16), [&](const auto& rows) {
      size_t hint = 0;
      for (int b = rows.begin(); b != rows.end(); ++b) {
        const std::uint64_t current = best.load(std::memory_order_relaxed);
        const int bound = current == none ? size : key_extent(current);
        if (b + mask.height > bound) break;
        const int a_max = (rule == PlacementRule::BottomLeft ? size : std::min(size, bound)) - mask.width;
        int a = 0;
        while (a <= a_max) {
          const int next = test_position(canvas, mask, a, b, hint);
          if (next >= 0) {
            a = next;
            continue;
          }
          const int corner = std::max(a + mask.width, b + mask.height), top = b + mask.height;
          const std::uint64_t key = rule == PlacementRule::Corner ? placement_key(corner, 0, variation, b, a)
                                    : rule == PlacementRule::BottomLeft
                                        ? placement_key(top, 0, variation, b, a)
                                        : placement_key(std::max(floor, corner), top, variation, b, a);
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
