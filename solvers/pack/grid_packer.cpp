#include "solvers/pack/grid_packer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>

#include "core/errors.hpp"
#include "core/topology.hpp"
#include "core/triangle_raster.hpp"

namespace fa {
namespace {

double signed_area(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

//! A chart in its packing frame: local = linear * uv, shifted so its bounding box starts at 0.
struct PreparedChart {
  int index = 0;
  Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
  Vec2 origin = Vec2::Zero();
  Vec2 extent = Vec2::Zero();
  double area = 0.0;  //!< of the input triangles, in local units
  bool rotated = false;
  std::vector<int> input_faces;
};

//! Rows of occupied cells of an m x n grid as runs [lo, hi] per row.
struct CellMask {
  int width = 0;
  int height = 0;
  struct Run {
    int row, lo, hi;
  };
  std::vector<Run> runs;
};

//! Variation v = 4 * mirrored + quarter turns: first x -> width - x if mirrored, then turned
//! counter-clockwise by 90° per quarter turn inside the box, which stays anchored at the origin.
Vec2 transform_point(int variation, Vec2 p, int width, int height) {
  if (variation >= 4) p.x() = width - p.x();
  for (int turn = 0; turn < variation % 4; ++turn) {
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
  std::vector<std::uint8_t> turned(static_cast<size_t>(mask.width) * mask.height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (!cells[static_cast<size_t>(y) * width + x]) continue;
      const Vec2 centre = transform_point(variation, Vec2(x + 0.5, y + 0.5), width, height);
      const int tx = static_cast<int>(std::floor(centre.x()));
      const int ty = static_cast<int>(std::floor(centre.y()));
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

//! The canvas: occupied cells (already grown by the gutter) and, per cell, the length of the run of
//! equal cells that starts there going right (positive for free runs, negative for occupied ones),
//! which lets a failed placement test jump past the obstacle at once.
class Canvas {
 public:
  explicit Canvas(int size)
      : size_(size),
        occupied_(static_cast<size_t>(size) * size, 0),
        run_right_(static_cast<size_t>(size) * size) {
    for (int y = 0; y < size; ++y) update_row(y);
  }
  int size() const { return size_; }
  int run_right(int x, int y) const { return run_right_[static_cast<size_t>(y) * size_ + x]; }

  void occupy(const CellMask& mask, int a, int b, int gutter) {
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

 private:
  void update_row(int y) {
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

  int size_;
  std::vector<std::uint8_t> occupied_;
  std::vector<int> run_right_;
};

//! Placements are ranked by (max(a + m, b + n), variation, b, a): one total order, so the
//! winner does not depend on which thread finds what first.
constexpr int kCoordinateBits = 20;
std::uint64_t placement_key(int k, int variation, int b, int a) {
  return ((((static_cast<std::uint64_t>(k) << 3) | variation) << kCoordinateBits | b) << kCoordinateBits) | a;
}
int key_extent(std::uint64_t key) {
  return static_cast<int>(key >> (3 + 2 * kCoordinateBits));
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

//! The best placement over the allowed variations, or nothing if none fits on the canvas.
std::optional<std::uint64_t> best_placement(const Canvas& canvas, const std::vector<CellMask>& masks,
                                            const std::vector<int>& variations) {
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
        const int a_max = std::min(size, bound) - mask.width;
        int a = 0;
        while (a <= a_max) {
          const int next = test_position(canvas, mask, a, b, hint);
          if (next >= 0) {
            a = next;
            continue;
          }
          const std::uint64_t key = placement_key(std::max(a + mask.width, b + mask.height), variation, b, a);
          std::uint64_t seen = best.load(std::memory_order_relaxed);
          while (key < seen && !best.compare_exchange_weak(seen, key, std::memory_order_relaxed)) {
          }
          break;
        }
      }
    });
  });
  if (best.load() == none) return std::nullopt;
  return best.load();
}

std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](const Vec2& p, const Vec2& q) { return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  size_t k = 0;
  auto cross = [](const Vec2& o, const Vec2& p, const Vec2& q) {
    return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x();
  };
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

//! The rotation that makes the minimum-area bounding rectangle of `points` axis aligned (one of
//! its sides lies along a convex hull edge).
Eigen::Matrix2d minimum_rectangle_rotation(const std::vector<Vec2>& points) {
  const std::vector<Vec2> hull = convex_hull(points);
  Eigen::Matrix2d best = Eigen::Matrix2d::Identity();
  if (hull.size() < 3) return best;
  double best_area = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 edge = hull[(i + 1) % hull.size()] - hull[i];
    const double length = edge.norm();
    if (length == 0.0) continue;
    Eigen::Matrix2d rotation;
    rotation << edge.x() / length, edge.y() / length, -edge.y() / length, edge.x() / length;
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec2& p : hull) {
      const Vec2 q = rotation * p;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const double area = (hi - lo).prod();
    if (area < best_area * (1.0 - 1e-9)) {
      best_area = area;
      best = rotation;
    }
  }
  return best;
}

// Length of the boundary of `faces`.
double boundary_length(const Mesh& mesh, const std::vector<int>& faces) {
  Mesh part;
  part.positions = mesh.positions;
  for (int f : faces) part.faces.push_back(mesh.faces[f]);
  const Topology topology = build_topology(part);
  double length = 0.0;
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.is_boundary_edge(e))
      length += (mesh.positions[topology.edges[e][0]] - mesh.positions[topology.edges[e][1]]).norm();
  return length;
}

PreparedChart prepare_chart(const ChartUV& chart, int index, const GridPackerOptions& options) {
  PreparedChart prepared;
  prepared.index = index;
  const Mesh& mesh = chart.chart.mesh;
  double uv_area = 0.0, surface = 0.0;
  std::vector<Vec2> points;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (chart.chart.is_filler(f)) continue;
    prepared.input_faces.push_back(f);
    const Face& face = mesh.faces[f];
    uv_area += std::abs(signed_area(chart.uv[face[0]], chart.uv[face[1]], chart.uv[face[2]]));
    surface += face_area(mesh, f);
    for (int v : face) points.push_back(chart.uv[v]);
  }
  if (points.empty()) return prepared;
  double scale = 1.0;
  if (options.chart_scale == ChartScale::Uniform && uv_area > 0.0 && surface > 0.0) {
    scale = std::sqrt(surface / uv_area);
    // A chart whose map nearly collapses its triangles would be blown up without bound by the
    // area ratio. A flattening without stretch is no wider than half the chart's 3D boundary
    // length (a planar disk's diameter is at most half its perimeter): allow twice that. (The 3D
    // bounding box is no bound: a long curled strip, such as a baseball patch, unrolls wider.)
    Vec2 uv_lo = points.front(), uv_hi = points.front();
    for (const Vec2& p : points) {
      uv_lo = uv_lo.cwiseMin(p);
      uv_hi = uv_hi.cwiseMax(p);
    }
    const double uv_extent = (uv_hi - uv_lo).maxCoeff();
    const double perimeter = boundary_length(mesh, prepared.input_faces);
    if (uv_extent > 0.0 && perimeter > 0.0) scale = std::min(scale, perimeter / uv_extent);
  }
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  if (options.rotation == ChartRotation::Free) {
    rotation = minimum_rectangle_rotation(points);
    prepared.rotated = !rotation.isIdentity();
  }
  prepared.linear = scale * rotation;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec2& p : points) {
    const Vec2 q = prepared.linear * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  prepared.origin = lo;
  prepared.extent = hi - lo;
  prepared.area = scale * scale * uv_area;
  return prepared;
}

//! The base cell grid of a chart at `scale` cells per local unit.
std::vector<std::uint8_t> rasterize_chart(const ChartUV& chart, const PreparedChart& prepared, double scale,
                                          int& width, int& height) {
  width = static_cast<int>(std::floor(prepared.extent.x() * scale)) + 1;
  height = static_cast<int>(std::floor(prepared.extent.y() * scale)) + 1;
  std::vector<std::uint8_t> cells(static_cast<size_t>(width) * height, 0);
  auto local = [&](int v) { return Vec2((prepared.linear * chart.uv[v] - prepared.origin) * scale); };
  for (int f : prepared.input_faces) {
    const Face& face = chart.chart.mesh.faces[f];
    rasterize_conservative(local(face[0]), local(face[1]), local(face[2]), width, height,
                           [&](int x, int y) { cells[static_cast<size_t>(y) * width + x] = 1; });
  }
  return cells;
}

//! A chart rasterized at one scale, in each allowed variation (masks indexed by variation).
struct RasterizedChart {
  int base_width = 0, base_height = 0;
  std::vector<CellMask> masks = std::vector<CellMask>(8);
};

std::vector<RasterizedChart> rasterize_charts(const std::vector<ChartUV>& charts,
                                              const std::vector<PreparedChart>& prepared,
                                              const std::vector<int>& variations, double scale) {
  std::vector<RasterizedChart> rasters(prepared.size());
  tbb::parallel_for(0, static_cast<int>(prepared.size()), [&](int i) {
    RasterizedChart& raster = rasters[i];
    const std::vector<std::uint8_t> cells =
        rasterize_chart(charts[prepared[i].index], prepared[i], scale, raster.base_width, raster.base_height);
    for (int variation : variations)
      raster.masks[variation] = make_mask(cells, raster.base_width, raster.base_height, variation);
  });
  return rasters;
}

struct Placement {
  int variation = 0, a = 0, b = 0, width = 0, height = 0, base_width = 0, base_height = 0;
};

struct Attempt {
  bool fits = false;
  int used = 0;                       //!< M: the side of the occupied square
  std::vector<Placement> placements;  //!< per prepared chart
};

Attempt pack_in_order(const std::vector<RasterizedChart>& rasters, const std::vector<int>& order,
                      const std::vector<int>& variations, const GridPackerOptions& options) {
  Attempt attempt;
  attempt.placements.resize(rasters.size());
  Canvas canvas(options.resolution);
  for (const int i : order) {
    const RasterizedChart& raster = rasters[i];
    Placement& placement = attempt.placements[i];
    placement.base_width = raster.base_width;
    placement.base_height = raster.base_height;
    const std::optional<std::uint64_t> key = best_placement(canvas, raster.masks, variations);
    if (!key) return attempt;
    placement.a = static_cast<int>(*key & ((1u << kCoordinateBits) - 1));
    placement.b = static_cast<int>((*key >> kCoordinateBits) & ((1u << kCoordinateBits) - 1));
    placement.variation = static_cast<int>((*key >> (2 * kCoordinateBits)) & 7);
    placement.width = raster.masks[placement.variation].width;
    placement.height = raster.masks[placement.variation].height;
    canvas.occupy(raster.masks[placement.variation], placement.a, placement.b, options.gutter);
    attempt.used = std::max({attempt.used, placement.a + placement.width, placement.b + placement.height});
  }
  attempt.fits = true;
  return attempt;
}

//! The placement orders at one scale, each on its own canvas (in parallel); the smallest square
//! wins, the earlier order on ties.
Attempt pack_at_scale(const std::vector<ChartUV>& charts, const std::vector<PreparedChart>& prepared,
                      const std::vector<std::vector<int>>& orders, const std::vector<int>& variations,
                      double scale, const GridPackerOptions& options) {
  const std::vector<RasterizedChart> rasters = rasterize_charts(charts, prepared, variations, scale);
  std::vector<Attempt> candidates(orders.size());
  tbb::parallel_for(0, static_cast<int>(orders.size()),
                    [&](int k) { candidates[k] = pack_in_order(rasters, orders[k], variations, options); });
  Attempt best;
  for (Attempt& candidate : candidates)
    if (candidate.fits && (!best.fits || candidate.used < best.used)) best = std::move(candidate);
  return best;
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

GridPackerOptions read_grid_packer_options(OptionReader& reader) {
  GridPackerOptions options;
  reader.read("resolution", options.resolution);
  reader.read("gutter", options.gutter);
  reader.read("mirroring", options.mirroring);
  reader.read("orders", options.orders);
  if (options.orders < 1 || options.orders > 3)
    throw ConfigError(reader.where() + ": orders must be 1, 2 or 3, got " + std::to_string(options.orders));
  reader.read_choice("rotation", options.rotation,
                     {{"free", ChartRotation::Free}, {"quarter", ChartRotation::Quarter}, {"none", ChartRotation::None}});
  reader.read_choice("chart_scale", options.chart_scale,
                     {{"uniform", ChartScale::Uniform}, {"keep", ChartScale::Keep}});
  if (options.resolution < 8 || options.resolution > 16384)
    throw ConfigError(reader.where() + ": resolution must be in [8, 16384], got " +
                      std::to_string(options.resolution));
  if (options.gutter < 0 || options.gutter * 4 > options.resolution)
    throw ConfigError(reader.where() + ": gutter must be in [0, resolution / 4], got " +
                      std::to_string(options.gutter));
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

  std::vector<PreparedChart> prepared;
  for (size_t c = 0; c < charts.size(); ++c) {
    PreparedChart chart = prepare_chart(charts[c], static_cast<int>(c), options);
    if (!chart.input_faces.empty()) prepared.push_back(std::move(chart));
  }
  // Largest first by area, by longest side, by bounding rectangle; the index breaks ties so each
  // order is total.
  const std::function<double(const PreparedChart&)> sizes[] = {
      [](const PreparedChart& c) { return c.area; }, [](const PreparedChart& c) { return c.extent.maxCoeff(); },
      [](const PreparedChart& c) { return c.extent.prod(); }};
  std::vector<std::vector<int>> orders;
  for (int k = 0; k < options.orders; ++k) {
    std::vector<int> order(prepared.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int p, int q) { return sizes[k](prepared[p]) > sizes[k](prepared[q]); });
    if (std::find(orders.begin(), orders.end(), order) == orders.end()) orders.push_back(std::move(order));
  }

  std::vector<int> variations;
  const int turns = options.rotation == ChartRotation::None ? 1 : 4;
  for (int mirrored = 0; mirrored <= (options.mirroring ? 1 : 0); ++mirrored)
    for (int turn = 0; turn < turns; ++turn) variations.push_back(4 * mirrored + turn);

  // The scale (cells per local unit) is searched so that the packed square M comes close to the
  // canvas: then the final texture has `resolution` texels where the canvas had cells and every
  // gutter is at least `gutter` texels wide.
  double total_area = 0.0;
  for (const PreparedChart& chart : prepared) total_area += chart.area;
  const double n = options.resolution;
  double scale = total_area > 0.0 ? std::sqrt(0.5 * n * n / total_area) : 1.0;
  // Thin charts have little area for their extent: start where the widest one fits the canvas.
  for (const PreparedChart& chart : prepared)
    if (chart.extent.maxCoeff() > 0.0) scale = std::min(scale, n / chart.extent.maxCoeff());
  Attempt best;
  double best_scale = 0.0, failed_scale = std::numeric_limits<double>::infinity();
  int attempts = 0;
  for (int round = 0; round < 60 && !prepared.empty(); ++round) {
    ++attempts;
    Attempt attempt = pack_at_scale(charts, prepared, orders, variations, scale, options);
    progress.report("packing", std::min(1.0, attempts / 8.0));
    if (attempt.fits) {
      if (scale > best_scale) {
        best_scale = scale;
        best = std::move(attempt);
      }
    } else {
      failed_scale = std::min(failed_scale, scale);
    }
    if (best.fits && (best.used >= 0.985 * n || failed_scale < best_scale * 1.01)) break;
    if (best.fits && attempts >= 8) break;
    if (!best.fits) {
      scale *= 0.85;
      if (scale * std::max(1e-300, std::sqrt(total_area)) < 1e-6)
        throw InputError("grid packer: " + std::to_string(prepared.size()) + " charts do not fit a " +
                         std::to_string(options.resolution) + "^2 canvas with a gutter of " +
                         std::to_string(options.gutter) + " texels; raise the resolution");
    } else {
      const double grown = best_scale * n / std::max(1, best.used) * 0.995;
      scale = std::isfinite(failed_scale) ? std::min(grown, 0.5 * (best_scale + failed_scale)) : grown;
      if (scale <= best_scale) break;
    }
  }
  if (!prepared.empty() && !best.fits)
    throw InputError("grid packer: could not fit " + std::to_string(prepared.size()) +
                     " charts at resolution " + std::to_string(options.resolution));

  const double used = std::max(1, best.used);
  int mirrored = 0, turned = 0;
  std::vector<bool> placed(charts.size(), false);
  for (size_t i = 0; i < prepared.size(); ++i) {
    const PreparedChart& chart = prepared[i];
    const Placement& placement = best.placements[i];
    mirrored += placement.variation >= 4;
    turned += placement.variation % 4 != 0 || chart.rotated;
    for (Vec2& uv : charts[chart.index].uv) {
      const Vec2 local = (chart.linear * uv - chart.origin) * best_scale;
      const Vec2 cell =
          transform_point(placement.variation, local, placement.base_width, placement.base_height);
      uv = ((cell + Vec2(placement.a, placement.b)) / used).cwiseMax(0.0).cwiseMin(1.0);
    }
    placed[chart.index] = true;
  }
  // Charts without input triangles never reach the atlas; they only need valid coordinates.
  for (size_t c = 0; c < charts.size(); ++c)
    if (!placed[c]) std::fill(charts[c].uv.begin(), charts[c].uv.end(), Vec2::Zero());

  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const ChartUV& chart : charts)
    for (int f = 0; f < chart.chart.mesh.num_faces(); ++f)
      if (!chart.chart.is_filler(f))
        for (int v : chart.chart.mesh.faces[f]) {
          lo = lo.cwiseMin(chart.uv[v]);
          hi = hi.cwiseMax(chart.uv[v]);
        }
  const double area = input_uv_area(charts);
  const Vec2 box = prepared.empty() ? Vec2(1.0, 1.0) : Vec2(hi - lo);
  progress.report("packing", 1.0);
  return {{"packer", "grid"},
          {"charts", charts.size()},
          {"resolution", options.resolution},
          {"gutter", options.gutter},
          {"used_cells", best.used},
          {"scale_attempts", attempts},
          {"efficiency", area},
          {"efficiency_bounding_rectangle", box.prod() > 0.0 ? area / box.prod() : 0.0},
          {"efficiency_uv_square", box.maxCoeff() > 0.0 ? area / (box.maxCoeff() * box.maxCoeff()) : 0.0},
          {"mirrored_charts", mirrored},
          {"rotated_charts", turned}};
}

}  // namespace fa
