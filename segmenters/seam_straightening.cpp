#include "segmenters/seam_straightening.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/errors.hpp"
#include "core/mesh_paths.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"

namespace fa {
namespace {

// The input faces of all charts glued back together by their input vertices: the surface on which
// borders are curves and a face's chart is a label.
struct Surface {
  Mesh mesh;                     // vertices indexed by input vertex, faces in chart order
  Topology topology;
  std::vector<int> input_face;   // #F: the input face
  std::vector<int> chart;        // #F: the chart holding the face
  std::vector<int> chart_face;   // #F: its index in that chart's mesh (same corner order)
  std::vector<int> face_of_input;  // input face -> surface face, -1 when no chart holds it
  // #V: vertices no replacement may move: on the surface's boundary or a non-manifold edge, at
  // filler, repeated in one chart, or on a cut inside one chart.
  std::vector<char> fixed;
  std::vector<char> repeated;  // #V: with two copies in one chart (a cut inside it)
};

// Fills chart/chart_face for the faces of chart c.
void index_chart(Surface& surface, const Chart& chart, int c) {
  for (int f = 0; f < chart.mesh.num_faces(); ++f) {
    if (chart.is_filler(f)) continue;
    const int s = surface.face_of_input[chart.face_source[f]];
    surface.chart[s] = c;
    surface.chart_face[s] = f;
  }
}

// False when the charts cannot be read as one surface (an input face held twice, an input face
// with a corner segmentation made): then nothing is straightened.
bool build_surface(const std::vector<Chart>& charts, Surface& surface) {
  int num_vertices = 0, num_input_faces = 0;
  for (const Chart& chart : charts) {
    for (int v : chart.vertex_source) num_vertices = std::max(num_vertices, v + 1);
    for (int f : chart.face_source) num_input_faces = std::max(num_input_faces, f + 1);
  }
  surface.mesh.positions.assign(num_vertices, Vec3::Zero());
  surface.face_of_input.assign(num_input_faces, -1);
  for (const Chart& chart : charts) {
    for (int v = 0; v < chart.mesh.num_vertices(); ++v)
      if (chart.vertex_source[v] >= 0) surface.mesh.positions[chart.vertex_source[v]] = chart.mesh.positions[v];
    for (int f = 0; f < chart.mesh.num_faces(); ++f) {
      if (chart.is_filler(f)) continue;
      Face corners;
      for (int k = 0; k < 3; ++k) corners[k] = chart.vertex_source[chart.mesh.faces[f][k]];
      if (corners[0] < 0 || corners[1] < 0 || corners[2] < 0) return false;
      if (surface.face_of_input[chart.face_source[f]] >= 0) return false;
      surface.face_of_input[chart.face_source[f]] = surface.mesh.num_faces();
      surface.mesh.faces.push_back(corners);
      surface.input_face.push_back(chart.face_source[f]);
    }
  }
  const int num_faces = surface.mesh.num_faces();
  surface.chart.assign(num_faces, -1);
  surface.chart_face.assign(num_faces, -1);
  for (int c = 0; c < static_cast<int>(charts.size()); ++c) index_chart(surface, charts[c], c);
  surface.topology = build_topology(surface.mesh);
  const Topology& topology = surface.topology;

  std::vector<char>& fixed = surface.fixed;
  fixed.assign(num_vertices, 0);
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.edge_faces.row_size(e) != 2)
      for (int v : topology.edges[e]) fixed[v] = 1;
  surface.repeated.assign(num_vertices, 0);
  std::vector<int> last_chart(num_vertices, -1);
  for (int c = 0; c < static_cast<int>(charts.size()); ++c) {
    const Chart& chart = charts[c];
    for (int v : chart.vertex_source) {
      if (v < 0) continue;
      if (last_chart[v] == c) fixed[v] = surface.repeated[v] = 1;
      last_chart[v] = c;
    }
    for (int f = 0; f < chart.mesh.num_faces(); ++f)
      if (chart.is_filler(f))
        for (int v : chart.mesh.faces[f])
          if (chart.vertex_source[v] >= 0) fixed[chart.vertex_source[v]] = 1;
  }
  // An edge between two faces of one chart that the chart does not glue is a cut inside it.
  for (int e = 0; e < topology.num_edges(); ++e) {
    const std::span<const int> faces = topology.edge_faces.row(e);
    if (faces.size() != 2 || surface.chart[faces[0]] != surface.chart[faces[1]]) continue;
    const Chart& chart = charts[surface.chart[faces[0]]];
    for (int v : topology.edges[e]) {
      std::array<int, 2> copies{};
      for (int i = 0; i < 2; ++i) {
        const Face& corners = surface.mesh.faces[faces[i]];
        const int k = static_cast<int>(std::find(corners.begin(), corners.end(), v) - corners.begin());
        copies[i] = chart.mesh.faces[surface.chart_face[faces[i]]][k];
      }
      if (copies[0] != copies[1]) fixed[topology.edges[e][0]] = fixed[topology.edges[e][1]] = 1;
    }
  }
  return true;
}

bool is_border(const Surface& surface, int e) {
  const std::span<const int> faces = surface.topology.edge_faces.row(e);
  return faces.size() == 2 && surface.chart[faces[0]] != surface.chart[faces[1]];
}

double edge_length(const Surface& surface, int e) {
  const auto& [a, b] = surface.topology.edges[e];
  return (surface.mesh.positions[a] - surface.mesh.positions[b]).norm();
}

double border_length(const Surface& surface) {
  double length = 0.0;
  for (int e = 0; e < surface.topology.num_edges(); ++e)
    if (is_border(surface, e)) length += edge_length(surface, e);
  return length;
}

// A border curve between charts `a` and `b`: vertices from one end to the other, ends included.
struct Curve {
  std::vector<int> vertices;
  int a = -1, b = -1;
};

class Straightener {
 public:
  Straightener(std::vector<Chart>& charts, Surface& surface, const SeamStraighteningOptions& options,
               SeamStraighteningReport& report)
      : charts_(charts), surface_(surface), options_(options), report_(report) {
    const int nv = surface.mesh.num_vertices(), ne = surface.topology.num_edges();
    in_band_.assign(nv, 0);
    hops_.assign(nv, -1);
    on_curve_.assign(nv, 0);
    old_border_.assign(ne, 0);
    new_border_.assign(ne, 0);
    band_face_.assign(surface.mesh.num_faces(), 0);
    new_chart_.assign(surface.mesh.num_faces(), -1);
    // Rounds refine within the band of the borders as they were, so that repeated shortcuts cannot
    // carry a border away from where the segmenter put it (the baseball's S-curve, for one, is long
    // on purpose: it lets each half flatten).
    std::vector<int> frontier;
    near_border_.assign(nv, 0);
    for (int e = 0; e < ne; ++e)
      if (is_border(surface, e))
        for (int v : surface.topology.edges[e])
          if (!near_border_[v]) near_border_[v] = 1, frontier.push_back(v);
    for (int ring = 0; ring < options.band_rings; ++ring) {
      std::vector<int> next;
      for (int v : frontier)
        for (int w : surface.topology.vertex_neighbors.row(v))
          if (!near_border_[w]) near_border_[w] = 1, next.push_back(w);
      frontier = std::move(next);
    }
  }

  //! One pass over every border; the number of replacements kept.
  int pass(int round) {
    int kept = 0;
    for (const Curve& curve : border_curves(round)) {
      ++report_.curves;
      if (straighten(curve)) ++kept;
    }
    return kept;
  }

 private:
  int border_degree(int v) const {
    int degree = 0;
    for (int e : surface_.topology.vertex_edges.row(v)) degree += is_border(surface_, e) ? 1 : 0;
    return degree;
  }

  // Whether every face at v belongs to chart a or b.
  bool only_charts(int v, int a, int b) const {
    for (int f : surface_.topology.vertex_faces.row(v))
      if (surface_.chart[f] != a && surface_.chart[f] != b) return false;
    return true;
  }

  // A vertex inside a curve: movable, two border edges, faces of two charts only.
  bool passes_through(int v) const {
    if (surface_.fixed[v] || border_degree(v) != 2) return false;
    const int first = surface_.chart[surface_.topology.vertex_faces.row(v)[0]];
    int second = first;
    for (int f : surface_.topology.vertex_faces.row(v))
      if (surface_.chart[f] != first) second = surface_.chart[f];
    return only_charts(v, first, second);
  }

  // Border curves in order of their lowest border edge; closed ones are split in two halves at
  // vertices that move a quarter of the loop from one round to the next, so that no vertex of a
  // loop stays where it is for good.
  std::vector<Curve> border_curves(int round) const {
    const Topology& topology = surface_.topology;
    std::vector<char> visited(topology.num_edges(), 0);
    std::vector<Curve> curves;
    auto trace = [&](int start, int e) {
      Curve curve;
      const std::span<const int> faces = topology.edge_faces.row(e);
      curve.a = std::min(surface_.chart[faces[0]], surface_.chart[faces[1]]);
      curve.b = std::max(surface_.chart[faces[0]], surface_.chart[faces[1]]);
      curve.vertices.push_back(start);
      for (int v = start;;) {
        visited[e] = 1;
        v = topology.other_vertex(e, v);
        if (v == start) break;  // closed
        curve.vertices.push_back(v);
        if (!passes_through(v)) break;
        int next = -1;
        for (int g : topology.vertex_edges.row(v))
          if (g != e && is_border(surface_, g)) next = g;
        if (next < 0 || visited[next]) break;
        e = next;
      }
      return curve;
    };
    for (int e = 0; e < topology.num_edges(); ++e) {
      if (visited[e] || !is_border(surface_, e)) continue;
      for (int v : topology.edges[e])
        if (!visited[e] && !passes_through(v)) curves.push_back(trace(v, e));
    }
    for (int e = 0; e < topology.num_edges(); ++e) {
      if (visited[e] || !is_border(surface_, e)) continue;
      const Curve loop = trace(topology.edges[e][0], e);
      const std::vector<int>& ring = loop.vertices;
      const int n = static_cast<int>(ring.size());
      if (n < 4) continue;
      std::vector<double> along(n + 1, 0.0);
      for (int i = 0; i < n; ++i)
        along[i + 1] = along[i] + (surface_.mesh.positions[ring[(i + 1) % n]] - surface_.mesh.positions[ring[i]]).norm();
      auto at = [&](double fraction) {
        return static_cast<int>(std::lower_bound(along.begin(), along.end() - 1, fraction * along[n]) - along.begin());
      };
      const int i0 = at(0.25 * (round % 2)), i1 = std::max(i0 + 1, at(0.25 * (round % 2) + 0.5));
      Curve first = loop, second = loop;
      first.vertices.assign(ring.begin() + i0, ring.begin() + std::min(i1, n - 1) + 1);
      second.vertices.assign(ring.begin() + std::min(i1, n - 1), ring.end());
      second.vertices.insert(second.vertices.end(), ring.begin(), ring.begin() + i0 + 1);
      curves.push_back(std::move(first));
      curves.push_back(std::move(second));
    }
    return curves;
  }

  // `curve` replaced by the shortest path between its ends within its band; true when kept.
  bool straighten(const Curve& curve) {
    const std::vector<int>& path = curve.vertices;
    if (path.size() < 3) return false;  // one edge is already the shortest path
    // A border between feature regions is a separating cycle or a genus cut, already shortened
    // by its own construction (§3.3, §3.4); region growing made the borders inside a region.
    if (charts_[curve.a].region != charts_[curve.b].region) return false;
    const Topology& topology = surface_.topology;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const int e = topology.find_edge(path[i], path[i + 1]);
      if (e < 0 || !is_border(surface_, e)) return false;
    }
    const bool kept = try_replacement(curve);
    clear_scratch();
    return kept;
  }

  bool try_replacement(const Curve& curve) {
    const Topology& topology = surface_.topology;
    const Mesh& mesh = surface_.mesh;
    const std::vector<int>& path = curve.vertices;
    const int s = path.front(), t = path.back();
    const int a = curve.a, b = curve.b;
    for (size_t i = 0; i + 1 < path.size(); ++i) mark_edge(old_border_, topology.find_edge(path[i], path[i + 1]));
    for (int v : path) on_curve_[v] = 1, touched_vertices_.push_back(v);

    // The band: vertices a few edges from the curve that no third chart, filler, cut or other
    // border reaches, and the faces all of whose corners are such vertices or the curve's ends.
    auto movable = [&](int v) {
      if (surface_.fixed[v] || !near_border_[v] || !only_charts(v, a, b)) return false;
      return on_curve_[v] || border_degree(v) == 0;
    };
    std::vector<int> frontier;
    for (size_t i = 1; i + 1 < path.size(); ++i) {
      if (!movable(path[i])) return false;
      hops_[path[i]] = 0;
      frontier.push_back(path[i]);
    }
    for (int ring = 1; ring <= options_.band_rings; ++ring) {
      std::vector<int> next;
      for (int v : frontier)
        for (int w : topology.vertex_neighbors.row(v))
          if (hops_[w] < 0 && !on_curve_[w] && movable(w)) hops_[w] = ring, next.push_back(w);
      for (int v : frontier) in_band_[v] = 1, touched_vertices_.push_back(v);
      frontier = std::move(next);
    }
    for (int v : frontier) in_band_[v] = 1, touched_vertices_.push_back(v);
    in_band_[s] = in_band_[t] = 1;
    touched_vertices_.push_back(s);
    touched_vertices_.push_back(t);
    for (int v : touched_vertices_)
      for (int f : topology.vertex_faces.row(v)) {
        if (band_face_[f]) continue;
        const Face& corners = mesh.faces[f];
        // A face on both ends would move the border where it meets the third chart; one on an end
        // repeated in a chart could not be glued to the right copy of it.
        const auto ends = std::count(corners.begin(), corners.end(), s) + std::count(corners.begin(), corners.end(), t);
        const bool repeated_end = surface_.repeated[s] && std::count(corners.begin(), corners.end(), s) > 0;
        const bool repeated_other = surface_.repeated[t] && std::count(corners.begin(), corners.end(), t) > 0;
        if (ends < 2 && !repeated_end && !repeated_other && in_band_[corners[0]] && in_band_[corners[1]] &&
            in_band_[corners[2]]) {
          band_face_[f] = 1;
          band_faces_.push_back(f);
        }
      }
    EdgePathOptions within;
    within.allowed_faces = band_face_;
    within.allowed_edges = old_border_;
    within.allowed_vertices = in_band_;
    const std::vector<int> targets{t};
    within.targets = targets;
    const std::vector<int> replacement =
        extract_edge_path(shortest_edge_paths(mesh, topology, std::vector<int>{s}, within), t);
    const double old_length = polyline_length(mesh, path, false);
    const double new_length = polyline_length(mesh, replacement, false);
    if (replacement.size() < 2 || !(new_length < old_length * (1.0 - 1e-9))) return false;
    for (size_t i = 0; i + 1 < replacement.size(); ++i)
      mark_edge(new_border_, topology.find_edge(replacement[i], replacement[i + 1]));

    if (!relabel_band(a, b)) return false;
    std::vector<int> to_a, to_b;  // surface faces changing chart
    for (int f : band_faces_)
      if (new_chart_[f] != surface_.chart[f]) (new_chart_[f] == a ? to_a : to_b).push_back(f);
    if (to_a.empty() && to_b.empty()) return false;
    Chart chart_a = exchange_faces(a, to_b, to_a);
    Chart chart_b = exchange_faces(b, to_a, to_b);
    if (!is_topological_disk(chart_a.mesh) || !is_topological_disk(chart_b.mesh)) {
      ++report_.not_disk;
      return false;
    }
    charts_[a] = std::move(chart_a);
    charts_[b] = std::move(chart_b);
    index_chart(surface_, charts_[a], a);
    index_chart(surface_, charts_[b], b);
    return true;
  }

  // New charts of the band faces: across an edge the chart changes exactly where the new border
  // runs (the curve's edges replaced by the path's), starting from the faces around the band,
  // which keep theirs. False when that is contradictory or leaves a band face without a chart.
  bool relabel_band(int a, int b) {
    const Topology& topology = surface_.topology;
    auto border_after = [&](int e) { return new_border_[e] || (is_border(surface_, e) && !old_border_[e]); };
    auto chart_of = [&](int f) { return band_face_[f] ? new_chart_[f] : surface_.chart[f]; };
    auto across = [&](int chart, int e) { return border_after(e) ? (chart == a ? b : a) : chart; };
    std::vector<int> queue;
    for (int f : band_faces_)
      for (int e : topology.face_edges[f])
        for (int g : topology.edge_faces.row(e))
          if (!band_face_[g] && new_chart_[f] < 0) {
            new_chart_[f] = across(surface_.chart[g], e);
            queue.push_back(f);
          }
    for (size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      for (int e : topology.face_edges[f])
        for (int g : topology.edge_faces.row(e))
          if (band_face_[g] && new_chart_[g] < 0) {
            new_chart_[g] = across(new_chart_[f], e);
            queue.push_back(g);
          }
    }
    for (int f : band_faces_) {
      if (new_chart_[f] < 0) return false;
      for (int e : topology.face_edges[f])
        for (int g : topology.edge_faces.row(e))
          if (g != f && across(chart_of(g), e) != new_chart_[f]) return false;
    }
    return true;
  }

  // Chart c without the surface faces `lose` and with the faces `gain`, whose corners are glued to
  // the chart's copies of their input vertices (each appears once in the chart: not fixed).
  Chart exchange_faces(int c, const std::vector<int>& lose, const std::vector<int>& gain) const {
    const Chart& chart = charts_[c];
    TrackedMesh grown = chart;
    std::unordered_map<int, int> copy;  // input vertex -> chart vertex
    for (int f : gain)
      for (int v : surface_.mesh.faces[f]) copy.emplace(v, -1);
    for (int v = 0; v < chart.mesh.num_vertices(); ++v) {
      const auto it = copy.find(chart.vertex_source[v]);
      if (it != copy.end()) it->second = v;
    }
    std::vector<char> dropped(chart.mesh.num_faces(), 0);
    for (int f : lose) dropped[surface_.chart_face[f]] = 1;
    std::vector<int> keep;
    for (int f = 0; f < chart.mesh.num_faces(); ++f)
      if (!dropped[f]) keep.push_back(f);
    for (int f : gain) {
      Face corners;
      for (int k = 0; k < 3; ++k) {
        const int v = surface_.mesh.faces[f][k];
        int& local = copy[v];
        if (local < 0) {
          local = grown.mesh.num_vertices();
          grown.mesh.positions.push_back(surface_.mesh.positions[v]);
          grown.vertex_source.push_back(v);
        }
        corners[k] = local;
      }
      keep.push_back(grown.mesh.num_faces());
      grown.mesh.faces.push_back(corners);
      grown.face_source.push_back(surface_.input_face[f]);
    }
    return make_chart(extract_tracked_submesh(grown, keep), chart.profile, chart.region);
  }

  void mark_edge(std::vector<char>& flags, int e) {
    if (flags[e]) return;
    flags[e] = 1;
    touched_edges_.push_back(e);
  }

  void clear_scratch() {
    for (int v : touched_vertices_) in_band_[v] = 0, hops_[v] = -1, on_curve_[v] = 0;
    for (int e : touched_edges_) old_border_[e] = new_border_[e] = 0;
    for (int f : band_faces_) band_face_[f] = 0, new_chart_[f] = -1;
    touched_vertices_.clear();
    touched_edges_.clear();
    band_faces_.clear();
  }

  std::vector<Chart>& charts_;
  Surface& surface_;
  const SeamStraighteningOptions& options_;
  SeamStraighteningReport& report_;
  // Scratch of one curve, cleared after it (flags over the whole surface, and what was set).
  std::vector<char> in_band_, on_curve_, old_border_, new_border_, band_face_;
  std::vector<char> near_border_;  // #V: within band_rings edges of a border before the first round
  std::vector<int> hops_, new_chart_;
  std::vector<int> touched_vertices_, touched_edges_, band_faces_;
};

}  // namespace

SeamStraighteningOptions SeamStraighteningOptions::read(OptionReader& segmenter) {
  SeamStraighteningOptions options;
  OptionReader reader(segmenter.child("seams"), segmenter.where() + ".seams");
  reader.read("straighten", options.straighten);
  reader.read("band_rings", options.band_rings);
  reader.read("rounds", options.rounds);
  if (segmenter.child("seams")) reader.finish();
  if (options.band_rings < 1)
    throw ConfigError(reader.where() + ".band_rings must be >= 1; got " + std::to_string(options.band_rings));
  if (options.rounds < 0)
    throw ConfigError(reader.where() + ".rounds must be >= 0; got " + std::to_string(options.rounds));
  return options;
}

nlohmann::json SeamStraighteningReport::to_json() const {
  return {{"rounds", rounds},
          {"curves", curves},
          {"straightened", straightened},
          {"refused_not_disk", not_disk},
          {"length_before", length_before},
          {"length_after", length_after}};
}

SeamStraighteningReport straighten_seams(std::vector<Chart>& charts, const SeamStraighteningOptions& options) {
  SeamStraighteningReport report;
  if (!options.straighten || charts.size() < 2) return report;
  Surface surface;
  if (!build_surface(charts, surface)) return report;
  report.length_before = border_length(surface);
  Straightener straightener(charts, surface, options, report);
  for (int round = 0; round < options.rounds; ++round) {
    ++report.rounds;
    const int kept = straightener.pass(round);
    report.straightened += kept;
    if (kept == 0) break;
  }
  report.length_after = border_length(surface);
  return report;
}

}  // namespace fa
