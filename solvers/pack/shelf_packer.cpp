#include "solvers/pack/shelf_packer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/errors.hpp"

namespace fa {
namespace {

double signed_uv_area(const ChartUV& chart, const Face& f) {
  const Vec2 a = chart.uv[f[1]] - chart.uv[f[0]], b = chart.uv[f[2]] - chart.uv[f[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

struct Box {
  Vec2 min, max;
  Vec2 size() const { return max - min; }
};

Box uv_box(const ChartUV& chart) {
  Box box{Vec2::Constant(std::numeric_limits<double>::infinity()), Vec2::Constant(-std::numeric_limits<double>::infinity())};
  for (const Vec2& p : chart.uv) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

}  // namespace

ShelfPackerOptions read_shelf_packer_options(OptionReader& reader) {
  ShelfPackerOptions options;
  reader.read("resolution", options.resolution);
  reader.read("gutter", options.gutter);
  if (options.resolution < 16) throw ConfigError(reader.where() + ": resolution must be at least 16");
  if (options.gutter < 0 || options.gutter >= options.resolution / 4)
    throw ConfigError(reader.where() + ": gutter must be in [0, resolution / 4)");
  return options;
}

nlohmann::json shelf_pack(std::vector<ChartUV>& charts, const ShelfPackerOptions& options, Progress& progress) {
  if (charts.empty()) throw InputError("shelf packer: no charts to pack");
  progress.report("pack", 0.0);
  const int n = static_cast<int>(charts.size());

  // One texel density: UV area = 3D area over each chart's input faces.
  for (int c = 0; c < n; ++c) {
    ChartUV& chart = charts[c];
    if (chart.uv.size() != chart.chart.mesh.positions.size())
      throw InputError("shelf packer: chart " + std::to_string(c) + " has " + std::to_string(chart.uv.size()) +
                       " uvs for " + std::to_string(chart.chart.mesh.positions.size()) + " vertices");
    for (const Vec2& p : chart.uv)
      if (!p.allFinite()) throw InputError("shelf packer: chart " + std::to_string(c) + " has a non-finite uv");
    double area_3d = 0.0, area_uv = 0.0;
    for (int f = 0; f < chart.chart.mesh.num_faces(); ++f) {
      if (chart.chart.is_filler(f)) continue;
      area_3d += face_area(chart.chart.mesh, f);
      area_uv += std::abs(signed_uv_area(chart, chart.chart.mesh.faces[f]));
    }
    if (!(area_3d > 0.0) || !(area_uv > 0.0))
      throw InputError("shelf packer: chart " + std::to_string(c) + " has no input face with area");
    const double scale = std::sqrt(area_3d / area_uv);
    Box box = uv_box(chart);
    // Upright: wider than tall. A quarter turn keeps the winding.
    const bool turn = box.size().y() > box.size().x();
    for (Vec2& p : chart.uv) {
      p = (p - box.min) * scale;
      if (turn) p = Vec2(-p.y(), p.x());
    }
    box = uv_box(chart);
    for (Vec2& p : chart.uv) p -= box.min;
  }

  std::vector<Vec2> size(n);
  double max_width = 0.0, total_area = 0.0;
  for (int c = 0; c < n; ++c) {
    size[c] = uv_box(charts[c]).size();
    max_width = std::max(max_width, size[c].x());
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[a].y() > size[b].y(); });

  // The gutter is in texels of the final atlas, whose scale depends on the layout: lay out with
  // a guessed margin, and grow it until the final scale gives at least the requested gutter.
  std::vector<Vec2> offset(n);
  double side = 0.0, margin = 0.0;
  int shelves = 0;
  for (int c = 0; c < n; ++c) total_area += (size[c].x() + margin) * (size[c].y() + margin);
  margin = std::sqrt(total_area) * options.gutter / options.resolution;
  for (int attempt = 0; attempt < 32; ++attempt) {
    double padded_area = 0.0;
    for (int c = 0; c < n; ++c) padded_area += (size[c].x() + margin) * (size[c].y() + margin);
    const double width = std::max(max_width + margin, std::sqrt(padded_area));
    double x = 0.0, y = 0.0, shelf_height = 0.0, used_width = 0.0;
    shelves = 1;
    for (int c : order) {
      if (x > 0.0 && x + size[c].x() + margin > width) {
        y += shelf_height;
        x = shelf_height = 0.0;
        ++shelves;
      }
      offset[c] = Vec2(x + margin, y + margin);
      x += size[c].x() + margin;
      used_width = std::max(used_width, x);
      shelf_height = std::max(shelf_height, size[c].y() + margin);
    }
    side = std::max(used_width, y + shelf_height) + margin;
    // Margin in texels once the layout is scaled by 1 / side.
    if (margin / side * options.resolution >= options.gutter - 1e-9) break;
    margin = std::max(margin * 1.25, side * options.gutter / options.resolution);
  }
  double area = 0.0;
  for (int c = 0; c < n; ++c) {
    ChartUV& chart = charts[c];
    for (Vec2& p : chart.uv) p = ((p + offset[c]) / side).cwiseMax(0.0).cwiseMin(1.0);
    for (int f = 0; f < chart.chart.mesh.num_faces(); ++f)
      if (!chart.chart.is_filler(f)) area += std::abs(signed_uv_area(chart, chart.chart.mesh.faces[f]));
    progress.report("pack", static_cast<double>(c + 1) / n);
  }
  return {{"packer", "shelf"}, {"efficiency", area}, {"shelves", shelves}, {"scale", 1.0 / side},
          {"resolution", options.resolution}, {"gutter", options.gutter}};
}

}  // namespace fa
