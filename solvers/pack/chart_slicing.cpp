#include "solvers/pack/chart_slicing.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>

#include <tbb/parallel_invoke.h>

#include "core/errors.hpp"
#include "core/options.hpp"
#include "core/topology.hpp"
#include "solvers/pack/chart_frame.hpp"

namespace fa {
namespace {

// Per face, where its uv centroid lies along the long side of `frame`, as a fraction of that side.
std::vector<double> face_along(const ChartUV& chart, const ChartFrame& frame) {
  const int axis = frame.extent.x() >= frame.extent.y() ? 0 : 1;
  std::vector<double> along;
  along.reserve(chart.chart.mesh.faces.size());
  for (const Face& face : chart.chart.mesh.faces) {
    const Vec2 centroid = (chart.uv[face[0]] + chart.uv[face[1]] + chart.uv[face[2]]) / 3.0;
    along.push_back((frame.linear * centroid - frame.origin)[axis] / frame.extent[axis]);
  }
  return along;
}

// The pieces of `chart` cut at `cuts` (ascending fractions of the long side; `along` per face from
// face_along), or nothing when one of them would not be a disk with an input face.
std::vector<ChartUV> slice_chart(const ChartUV& chart, const std::vector<double>& along, const std::vector<double>& cuts) {
  const Mesh& mesh = chart.chart.mesh;
  std::vector<std::vector<int>> slabs(cuts.size() + 1);
  for (int f = 0; f < mesh.num_faces(); ++f)
    slabs[std::upper_bound(cuts.begin(), cuts.end(), along[f]) - cuts.begin()].push_back(f);
  std::vector<ChartUV> result;
  for (const std::vector<int>& slab_faces : slabs) {
    const Submesh slab = extract_submesh(mesh, slab_faces);
    const ComponentLabels labels = connected_components(slab.mesh);
    std::vector<std::vector<int>> groups(labels.count);
    for (int f = 0; f < slab.mesh.num_faces(); ++f) groups[labels.face_component[f]].push_back(f);
    for (const std::vector<int>& group : groups) {
      Submesh piece = extract_submesh(slab.mesh, group);
      const bool has_input = std::any_of(group.begin(), group.end(),
                                         [&](int f) { return !chart.chart.is_filler(slab.face_source[f]); });
      if (!has_input || !is_topological_disk(piece.mesh)) return {};
      ChartUV out;
      out.chart.profile = chart.chart.profile;
      out.chart.region = chart.chart.region;
      for (int v : piece.vertex_source) {
        out.chart.vertex_source.push_back(chart.chart.vertex_source[slab.vertex_source[v]]);
        out.uv.push_back(chart.uv[slab.vertex_source[v]]);
      }
      for (int f : piece.face_source) out.chart.face_source.push_back(chart.chart.face_source[slab.face_source[f]]);
      out.chart.mesh = std::move(piece.mesh);
      out.unfolding = chart.unfolding;
      result.push_back(std::move(out));
    }
  }
  result.front().warnings = chart.warnings;
  return result;
}

}  // namespace

ChartSlicingOptions take_chart_slicing_options(YAML::Node& packer_section) {
  constexpr const char* kKeys[] = {"slice_aspect",    "slice_area_share",       "slice_max_pieces",  "slice_min_piece_faces",
                                   "slice_min_gain", "slice_strip_area_share", "slice_strip_aspect"};
  ChartSlicingOptions options;
  if (!packer_section || !packer_section.IsMap()) return options;
  YAML::Node keys(YAML::NodeType::Map);
  for (const char* key : kKeys)
    if (packer_section[key]) keys[key] = packer_section[key];
  packer_section = clone_yaml(packer_section);
  for (const char* key : kKeys) packer_section.remove(key);
  OptionReader reader(keys, "packer");
  reader.read("slice_aspect", options.min_aspect);
  reader.read("slice_area_share", options.min_area_share);
  reader.read("slice_max_pieces", options.max_pieces);
  reader.read("slice_min_piece_faces", options.min_piece_faces);
  reader.read("slice_min_gain", options.min_gain);
  reader.read("slice_strip_area_share", options.strip_area_share);
  reader.read("slice_strip_aspect", options.strip_aspect);
  reader.finish();
  if (!(options.min_aspect == 0.0 || options.min_aspect >= 1.0) || !std::isfinite(options.min_aspect))
    throw ConfigError("packer.slice_aspect must be 0 (never slice) or a number >= 1; got " +
                      std::to_string(options.min_aspect));
  if (!(options.min_area_share >= 0.0 && options.min_area_share <= 1.0))
    throw ConfigError("packer.slice_area_share must be in [0, 1]; got " + std::to_string(options.min_area_share));
  if (options.max_pieces < 2 || options.max_pieces > 64)
    throw ConfigError("packer.slice_max_pieces must be in [2, 64]; got " + std::to_string(options.max_pieces));
  if (options.min_piece_faces < 1)
    throw ConfigError("packer.slice_min_piece_faces must be >= 1; got " + std::to_string(options.min_piece_faces));
  if (!(options.strip_area_share >= 0.0 && options.strip_area_share <= 1.0))
    throw ConfigError("packer.slice_strip_area_share must be in [0, 1] (0: never); got " +
                      std::to_string(options.strip_area_share));
  if (!(options.strip_aspect >= 1.0) || !std::isfinite(options.strip_aspect))
    throw ConfigError("packer.slice_strip_aspect must be a number >= 1; got " + std::to_string(options.strip_aspect));
  if (!(options.min_gain >= 0.0) || !std::isfinite(options.min_gain))
    throw ConfigError("packer.slice_min_gain must be a number >= 0; got " + std::to_string(options.min_gain));
  return options;
}

namespace {

// Every chart's outline at its 3D area (the same as the packer's), and their total area.
struct Outlines {
  std::vector<PreparedChart> prepared;
  double total_area = 0.0;
};
Outlines prepare_outlines(const std::vector<ChartUV>& charts) {
  Outlines outlines;
  for (size_t c = 0; c < charts.size(); ++c) {
    outlines.prepared.push_back(
        prepare_chart(charts[c], static_cast<int>(c), ChartScale::Uniform, ChartRotation::Free, 1, 1.0));
    outlines.total_area += outlines.prepared.back().area;
  }
  return outlines;
}

// The charts whose minimum-area rectangle is at least `min_aspect` times longer than wide, that
// hold at least `min_area_share` of the surface and have enough faces for two pieces. Ascending.
std::vector<int> select_charts(const std::vector<ChartUV>& charts, const Outlines& outlines,
                               const ChartSlicingOptions& options, double min_aspect, double min_area_share) {
  if (!(min_aspect > 0.0)) return {};
  const std::vector<PreparedChart>& prepared = outlines.prepared;
  const double total_area = outlines.total_area;
  std::vector<int> selected;
  for (size_t c = 0; c < charts.size(); ++c) {
    if (prepared[c].frames.empty() || prepared[c].area < min_area_share * total_area) continue;
    const Vec2 extent = prepared[c].frames.front().extent;
    if (extent.minCoeff() > 0.0 && extent.maxCoeff() >= min_aspect * extent.minCoeff() &&
        charts[c].chart.mesh.num_faces() / options.min_piece_faces >= 2)
      selected.push_back(static_cast<int>(c));
  }
  return selected;
}

// Where a selected chart is cut: ascending fractions of its long side.
// `aspect` is the long side over the short one, `along` each face's place (face_along).
using CutPlan = std::function<std::vector<double>(const ChartUV&, double aspect, const std::vector<double>& along)>;

// Slabs of about `piece_aspect` each: round(aspect / piece_aspect) of them, 2 to max_pieces and
// one per min_piece_faces faces.
CutPlan equal_slabs(const ChartSlicingOptions& options, double piece_aspect) {
  return [&options, piece_aspect](const ChartUV& chart, double aspect, const std::vector<double>&) {
    const int most = std::min(options.max_pieces, chart.chart.mesh.num_faces() / options.min_piece_faces);
    const int count = std::clamp(static_cast<int>(std::lround(aspect / piece_aspect)), 2, most);
    std::vector<double> cuts;
    for (int k = 1; k < count; ++k) cuts.push_back(static_cast<double>(k) / count);
    return cuts;
  };
}

// One strip off an end, of the width that lets it, turned, lie along the rest's long side with the
// two filling a square: w = (W − H) / 2 for a W × H rectangle. Off the end whose strip holds more of
// the chart (a tapering end makes a strip of mostly gutter).
std::vector<double> end_strip(const ChartUV& chart, double aspect, const std::vector<double>& along) {
  const double width = 0.5 * (aspect - 1.0) / aspect;
  std::array<double, 2> end_area = {0.0, 0.0};
  for (int f = 0; f < chart.chart.mesh.num_faces(); ++f) {
    const Face& face = chart.chart.mesh.faces[f];
    const Vec2 a = chart.uv[face[1]] - chart.uv[face[0]], b = chart.uv[face[2]] - chart.uv[face[0]];
    const double area = std::abs(a.x() * b.y() - a.y() * b.x());
    if (along[f] < width) end_area[0] += area;
    if (along[f] > 1.0 - width) end_area[1] += area;
  }
  return {end_area[0] >= end_area[1] ? width : 1.0 - width};
}

// The charts `selected` cut by `plan`, their frames taken in their current uv: the aspect does
// not change when the packer moves a chart, the frame does.
SlicedCharts slice_selected(const std::vector<ChartUV>& charts, const std::vector<int>& selected, const CutPlan& plan) {
  SlicedCharts sliced;
  auto next = selected.begin();
  for (int c = 0; c < static_cast<int>(charts.size()); ++c) {
    std::vector<ChartUV> pieces;
    if (next != selected.end() && *next == c) {
      ++next;
      const ChartFrame frame =
          prepare_chart(charts[c], c, ChartScale::Uniform, ChartRotation::Free, 1, 1.0).frames.front();
      const std::vector<double> along = face_along(charts[c], frame);
      const std::vector<double> cuts = plan(charts[c], frame.extent.maxCoeff() / frame.extent.minCoeff(), along);
      pieces = slice_chart(charts[c], along, cuts);
      if (!pieces.empty()) sliced.pieces.push_back(static_cast<int>(cuts.size()) + 1);
    }
    if (pieces.empty()) {
      sliced.pieces.push_back(1);
      sliced.charts.push_back(charts[c]);
      sliced.parent.push_back(c);
      continue;
    }
    ++sliced.sliced;
    for (ChartUV& piece : pieces) {
      sliced.charts.push_back(std::move(piece));
      sliced.parent.push_back(c);
    }
  }
  return sliced;
}

}  // namespace

SlicedCharts slice_long_charts(const std::vector<ChartUV>& charts, const ChartSlicingOptions& options,
                               double piece_aspect) {
  const Outlines outlines = prepare_outlines(charts);
  return slice_selected(charts, select_charts(charts, outlines, options, options.min_aspect, options.min_area_share),
                        equal_slabs(options, piece_aspect));
}

namespace {

SlicedCharts cut_end_strips(const std::vector<ChartUV>& charts, const Outlines& outlines,
                            const ChartSlicingOptions& options) {
  if (!(options.min_aspect > 0.0 && options.strip_area_share > 0.0)) return {};
  return slice_selected(charts,
                        select_charts(charts, outlines, options, options.strip_aspect, options.strip_area_share),
                        end_strip);
}

}  // namespace

SlicedCharts cut_end_strips(const std::vector<ChartUV>& charts, const ChartSlicingOptions& options) {
  return cut_end_strips(charts, prepare_outlines(charts), options);
}

nlohmann::json pack_slicing_long_charts(const Packer& packer, const ChartSlicingOptions& options,
                                        std::vector<ChartUV>& charts, std::vector<int>& chart_component,
                                        Progress& progress) {
  // Pieces of aspect 1 first (without long charts, the end strips); only where those pay are the
  // other aspects tried, so that an atlas slicing does not help costs one packing more, not three
  // (the end strips, where a chart holds half the surface, one more). Those are cut from the charts
  // as packed whole: a similarity of each chart's map, which cuts the same faces.
  const Outlines outlines = prepare_outlines(charts);
  const std::vector<int> selected = select_charts(charts, outlines, options, options.min_aspect, options.min_area_share);
  std::vector<SlicedCharts> candidates;
  candidates.push_back(slice_selected(charts, selected, equal_slabs(options, 1.0)));
  SlicedCharts strips = cut_end_strips(charts, outlines, options);
  nlohmann::json best, first;
  if (candidates.front().sliced == 0 && strips.sliced == 0) {
    best = packer.pack(charts, progress);
    best["sliced_charts"] = 0;
    return best;
  }
  // Without long charts the strips take their place beside the charts whole.
  if (candidates.front().sliced == 0) std::swap(candidates.front(), strips);
  // The packer leaves a core idle part of the time: both layouts at once, the first half of the
  // stage's progress the mean of their fractions, the second half the other aspects' layouts (so
  // the reported fraction only grows).
  std::array<std::atomic<double>, 2> done = {0.0, 0.0};
  auto half = [&](int k) {
    return Progress([&done, &progress, k](std::string_view stage, double fraction) {
      done[k] = fraction;
      progress.report(stage, 0.25 * (done[0] + done[1]));
    });
  };
  Progress whole_progress = half(0), sliced_progress = half(1);
  tbb::parallel_invoke([&] { best = packer.pack(charts, whole_progress); },
                       [&] { first = packer.pack(candidates.front().charts, sliced_progress); });
  best["sliced_charts"] = 0;
  const double whole = best.value("efficiency", 0.0);
  int chosen = -1;
  auto keep_if_denser = [&](nlohmann::json layout, int k) {
    const double efficiency = layout.value("efficiency", 0.0);
    if (efficiency >= (1.0 + options.min_gain) * whole && efficiency > best.value("efficiency", 0.0)) {
      best = std::move(layout);
      best["sliced_charts"] = candidates[k].sliced;
      chosen = k;
    }
  };
  keep_if_denser(std::move(first), 0);
  if (chosen == 0)
    for (double piece_aspect : {1.5, 2.0}) {
      SlicedCharts sliced = slice_selected(charts, selected, equal_slabs(options, piece_aspect));
      const bool repeated = std::any_of(candidates.begin(), candidates.end(),
                                        [&](const SlicedCharts& other) { return other.pieces == sliced.pieces; });
      if (sliced.sliced > 0 && !repeated) candidates.push_back(std::move(sliced));
    }
  if (strips.sliced > 0) candidates.push_back(std::move(strips));
  for (size_t k = 1; k < candidates.size(); ++k) {
    const double from = 0.5 + 0.5 * static_cast<double>(k - 1) / static_cast<double>(candidates.size() - 1);
    const double width = 0.5 / static_cast<double>(candidates.size() - 1);
    Progress part([&](std::string_view stage, double fraction) { progress.report(stage, from + width * fraction); });
    keep_if_denser(packer.pack(candidates[k].charts, part), static_cast<int>(k));
  }
  progress.report("packing", 1.0);
  if (chosen < 0) return best;
  SlicedCharts& kept = candidates[chosen];
  std::vector<int> component(kept.parent.size());
  for (size_t c = 0; c < kept.parent.size(); ++c) component[c] = chart_component[kept.parent[c]];
  charts = std::move(kept.charts);
  chart_component = std::move(component);
  return best;
}

}  // namespace fa
