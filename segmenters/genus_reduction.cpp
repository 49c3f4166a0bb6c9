#include "segmenters/genus_reduction.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>

#include <tbb/parallel_invoke.h>

#include "core/close_boundaries.hpp"
#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/fast_marching.hpp"
#include "core/manifold_check.hpp"
#include "core/mesh_paths.hpp"
#include "core/nonseparating_loop.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string component_name(int component) { return "component " + std::to_string(component); }

// Appends an edge path to a walk; consecutive paths meet in one triangle, whose vertices are all
// adjacent, so they either share their end vertex or are one edge apart.
void append_path(std::vector<int>& walk, std::span<const int> path) {
  if (path.empty()) return;
  size_t first = !walk.empty() && walk.back() == path.front() ? 1 : 0;
  walk.insert(walk.end(), path.begin() + static_cast<long>(first), path.end());
}

// Breaks a closed walk into simple cycles at its repeated vertices (the walk is the sum of them).
std::vector<std::vector<int>> simple_cycles(std::vector<int> walk) {
  std::vector<std::vector<int>> cycles;
  if (walk.empty()) return cycles;
  walk.push_back(walk.front());
  std::vector<int> stack;
  std::unordered_map<int, size_t> position;
  for (int v : walk) {
    const auto it = position.find(v);
    if (it == position.end()) {
      position.emplace(v, stack.size());
      stack.push_back(v);
      continue;
    }
    const size_t start = it->second;
    if (stack.size() - start >= 3) cycles.emplace_back(stack.begin() + static_cast<long>(start), stack.end());
    for (size_t i = start + 1; i < stack.size(); ++i) position.erase(stack[i]);
    stack.resize(start + 1);
  }
  return cycles;
}

// True when cutting along `cycle` leaves the faces of `component` connected.
bool nonseparating(const Mesh& mesh, const Topology& topo, const ComponentLabels& labels, int component,
                   std::span<const int> cycle) {
  std::vector<char> on_cycle(topo.num_edges(), 0);
  for (size_t i = 0; i < cycle.size(); ++i) {
    const int e = topo.find_edge(cycle[i], cycle[(i + 1) % cycle.size()]);
    if (e < 0) return false;
    on_cycle[e] = 1;
  }
  int total = 0, start = -1;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (labels.face_component[f] == component) {
      ++total;
      if (start < 0) start = f;
    }
  std::vector<char> seen(mesh.num_faces(), 0);
  std::vector<int> stack = {start};
  seen[start] = 1;
  int reached = 0;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    ++reached;
    for (int k = 0; k < 3; ++k) {
      const int g = topo.face_neighbors[f][k];
      if (g >= 0 && !seen[g] && !on_cycle[topo.face_edges[f][k]]) {
        seen[g] = 1;
        stack.push_back(g);
      }
    }
  }
  return reached == total;
}

// The shortest nonseparating simple cycle of a closed walk, empty if it has none.
std::vector<int> best_nonseparating(const Mesh& mesh, const Topology& topo, const ComponentLabels& labels,
                                    int component, const std::vector<int>& walk) {
  std::vector<int> best;
  double best_length = kInfinity;
  for (const std::vector<int>& cycle : simple_cycles(walk)) {
    const double length = polyline_length(mesh, cycle, true);
    if (length < best_length && nonseparating(mesh, topo, labels, component, cycle)) {
      best = cycle;
      best_length = length;
    }
  }
  return best;
}

// Removes the ears of a simple cycle: a vertex c between a and b where a, c, b is a face gets
// replaced by the edge a-b. The cycle moves across that face only, so it stays in its homotopy
// class, and afterwards each of its vertices has at least two faces on either side.
void tighten(const Mesh& mesh, const Topology& topo, std::vector<int>& cycle) {
  const auto is_face = [&](int a, int b, int c) {
    for (int f : topo.vertex_faces.row(a)) {
      const Face& t = mesh.faces[f];
      if (std::find(t.begin(), t.end(), b) != t.end() && std::find(t.begin(), t.end(), c) != t.end()) return true;
    }
    return false;
  };
  for (bool changed = true; changed && cycle.size() > 3;) {
    changed = false;
    for (size_t i = 0; i < cycle.size() && cycle.size() > 3; ++i) {
      const size_t n = cycle.size();
      const int a = cycle[(i + n - 1) % n], c = cycle[i], b = cycle[(i + 1) % n];
      if (is_face(a, b, c)) {
        cycle.erase(cycle.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
}

// Shortest backward distances in the Reeb graph from `start` towards the minimum, with the arc
// each ancestor takes on its way down to `start`.
struct Ancestry {
  std::vector<double> distance;
  std::vector<int> down_arc;
};
Ancestry ancestors(const ReebGraph& graph, int start) {
  Ancestry a{std::vector<double>(graph.nodes.size(), kInfinity), std::vector<int>(graph.nodes.size(), -1)};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  a.distance[start] = 0.0;
  queue.emplace(0.0, start);
  while (!queue.empty()) {
    const auto [d, node] = queue.top();
    queue.pop();
    if (d > a.distance[node]) continue;
    for (int arc : graph.nodes[node].in_arcs) {
      const int parent = graph.arcs[arc].parent;
      if (d + graph.arcs[arc].length < a.distance[parent]) {
        a.distance[parent] = d + graph.arcs[arc].length;
        a.down_arc[parent] = arc;
        queue.emplace(a.distance[parent], parent);
      }
    }
  }
  return a;
}

// ρ for merging saddle q: p (the latest common ancestor of q's two parents, -1 if none) down one
// branch to q and back up the other. Empty when that walk holds no nonseparating simple cycle:
// the arc paths run from triangle to triangle, so where a parent and its child touch, the two
// paths of a handle can collapse onto the same edges.
std::vector<int> reeb_basis_loop(const Mesh& mesh, const Topology& topo, const ComponentLabels& labels,
                                 const ReebGraph& graph, int q, int& p) {
  p = -1;
  const ReebNode& merge = graph.nodes[q];
  if (merge.in_arcs.size() != 2) return {};
  const Ancestry left = ancestors(graph, graph.arcs[merge.in_arcs[0]].parent);
  const Ancestry right = ancestors(graph, graph.arcs[merge.in_arcs[1]].parent);
  for (int n = 0; n < static_cast<int>(graph.nodes.size()); ++n)
    if (left.distance[n] < kInfinity && right.distance[n] < kInfinity && (p < 0 || graph.nodes[n].visit > graph.nodes[p].visit))
      p = n;
  if (p < 0) return {};

  std::vector<int> branches[2];
  const Ancestry* ancestry[2] = {&left, &right};
  for (int i = 0; i < 2; ++i) {
    for (int node = p, guard = 0; ancestry[i]->down_arc[node] >= 0 && guard <= static_cast<int>(graph.arcs.size());
         ++guard) {
      const ReebArc& arc = graph.arcs[ancestry[i]->down_arc[node]];
      append_path(branches[i], arc.path);
      node = arc.child;
    }
    append_path(branches[i], graph.arcs[merge.in_arcs[i]].path);
  }
  std::vector<int> walk = branches[0];
  std::reverse(branches[1].begin(), branches[1].end());
  append_path(walk, branches[1]);
  if (walk.size() > 1 && walk.back() == walk.front()) walk.pop_back();
  return best_nonseparating(mesh, topo, labels, merge.component, walk);
}

struct FrontCycle {
  std::vector<int> gamma;  // empty when the fronts gave no nonseparating simple cycle
  int r_vertex = -1;
};

// γ from ρ (simple, nonseparating, tightened): region growing from ρ to both of its sides in
// increasing geodesic distance from the triangle `source_face` until the fronts meet at r, then
// the shortest paths from r back to ρ inside each side's region.
FrontCycle cycle_from_fronts(const Mesh& mesh, const Topology& topo, const ComponentLabels& labels, int component,
                             const FastMarchingSolver& geodesics, const std::vector<int>& rho, int source_face) {
  FrontCycle result;
  // Geodesic distance from p (the function the paper also uses for feature identification).
  const std::vector<double> from_p = geodesics.distances(mesh.faces[source_face]);
  const auto key = [&](int f) {
    const Face& t = mesh.faces[f];
    return (from_p[t[0]] + from_p[t[1]] + from_p[t[2]]) / 3.0;
  };

  // The two sides of ρ: around each of its vertices c (between a and b), the fan of faces left of
  // a→c→b (side 1) and the fan right of it (side 2). A face that touches ρ from both sides (where
  // ρ passes a triangle twice, e.g. across a thin wall) belongs to neither: it never grows, and
  // fronts meeting there, right at ρ, give no cycle anyway.
  constexpr char kBothSides = 3;
  const int n = static_cast<int>(rho.size());
  std::vector<char> on_rho(topo.num_edges(), 0);
  std::vector<char> side(mesh.num_faces(), 0);
  using Entry = std::tuple<double, int, int>;  // key, face, side
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  const auto face_with = [&](int from, int to) {
    for (int f : topo.vertex_faces.row(from))
      for (int k = 0; k < 3; ++k)
        if (mesh.faces[f][k] == from && mesh.faces[f][(k + 1) % 3] == to) return f;
    return -1;
  };
  // Rotates around c from face f (which leaves c along an edge) across the edges entering c,
  // until the face whose edge into c comes from `last`; false when the fan does not close.
  const auto label_fan = [&](int f, int c, int last, char s) {
    for (int turn = 0; f >= 0 && turn <= topo.vertex_faces.row_size(c); ++turn) {
      if (side[f] != 0 && side[f] != s) side[f] = kBothSides;
      if (side[f] == 0) {
        side[f] = s;
        queue.emplace(key(f), f, s);
      }
      int k = 0;
      while (mesh.faces[f][k] != c) ++k;
      if (mesh.faces[f][(k + 2) % 3] == last) return true;
      f = topo.face_neighbors[f][(k + 2) % 3];
    }
    return false;
  };
  for (int i = 0; i < n; ++i) {
    const int a = rho[(i + n - 1) % n], c = rho[i], b = rho[(i + 1) % n];
    on_rho[topo.find_edge(c, b)] = 1;
    if (!label_fan(face_with(c, b), c, a, 1) || !label_fan(face_with(c, a), c, b, 2)) return result;
  }
  std::vector<char> on_rho_vertex(mesh.num_vertices(), 0);
  for (int v : rho) on_rho_vertex[v] = 1;

  // γ from a meeting vertex r: r to ρ inside side 1, back from ρ to r inside side 2, joined at the
  // ρ vertex c where the two paths are shortest together. Near r both paths may take the same
  // edge to ρ; then the next best joining vertex is tried. Empty when nothing gives a
  // nonseparating simple cycle.
  const auto cycle_from = [&](int r) {
    std::vector<char> side1(mesh.num_faces()), side2(mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) {
      side1[f] = side[f] == 1;
      side2[f] = side[f] == 2;
    }
    const int source[1] = {r};
    // The paths touch ρ only where they end, so γ crosses it once.
    EdgePathOptions options1, options2;
    options1.allowed_faces = side1;
    options2.allowed_faces = side2;
    options1.terminal_vertices = options2.terminal_vertices = on_rho_vertex;
    const EdgePaths paths1 = shortest_edge_paths(mesh, topo, source, options1);
    const EdgePaths paths2 = shortest_edge_paths(mesh, topo, source, options2);
    std::vector<std::pair<double, int>> joins;
    for (int v : rho)
      if (paths1.distance[v] + paths2.distance[v] < kInfinity)
        joins.emplace_back(paths1.distance[v] + paths2.distance[v], v);
    std::sort(joins.begin(), joins.end());
    constexpr size_t kJoinAttempts = 8;
    for (size_t i = 0; i < std::min(joins.size(), kJoinAttempts); ++i) {
      std::vector<int> gamma = extract_edge_path(paths1, joins[i].second);
      std::vector<int> back = extract_edge_path(paths2, joins[i].second);
      std::reverse(back.begin(), back.end());
      if (back.size() >= 2) gamma.insert(gamma.end(), back.begin() + 1, back.end() - 1);
      std::vector<int> cycle = best_nonseparating(mesh, topo, labels, component, gamma);
      if (!cycle.empty()) return cycle;
    }
    return std::vector<int>();
  };

  // Grow until the fronts meet at a vertex r off ρ (the meeting vertex nearer to p) that gives
  // a cycle. Fronts touching right beside ρ (where its two strands run close) give none; growth
  // then goes on to the next meeting, a bounded number of times.
  constexpr int kMeetingAttempts = 16;
  int attempts = 0;
  std::vector<char> expanded(mesh.num_faces(), 0), tried(mesh.num_vertices(), 0);
  while (!queue.empty() && attempts < kMeetingAttempts) {
    const auto [k, f, s] = queue.top();
    queue.pop();
    if (expanded[f] || (side[f] != 0 && side[f] != s)) continue;
    side[f] = static_cast<char>(s);
    expanded[f] = 1;
    for (int j = 0; j < 3; ++j) {
      if (on_rho[topo.face_edges[f][j]]) continue;
      const int g = topo.face_neighbors[f][j];
      if (g < 0) continue;
      if (side[g] == 0) {
        queue.emplace(key(g), g, s);
        continue;
      }
      if (side[g] == s || side[g] == kBothSides) continue;
      int a = mesh.faces[f][j], b = mesh.faces[f][(j + 1) % 3];
      if (on_rho_vertex[a] || (!on_rho_vertex[b] && from_p[b] < from_p[a])) std::swap(a, b);
      if (on_rho_vertex[a] || tried[a]) continue;
      tried[a] = 1;
      ++attempts;
      std::vector<int> cycle = cycle_from(a);
      if (!cycle.empty()) {
        result.gamma = std::move(cycle);
        result.r_vertex = a;
        return result;
      }
    }
  }
  return result;
}

struct HandleCycle {
  std::vector<int> gamma, rho;
  int p_face = -1, q_face = -1, r_vertex = -1;  //!< r_vertex >= 0 exactly when the fronts gave γ
  bool basis_from_reeb_graph = true;
  bool shortened = false;
};

// The cut for one handle of `component`: ρ from the first merging saddle whose Reeb graph loop
// gives one; when none does, the shortest nonseparating loop through the first merging saddle's
// triangle instead. Then γ from the fronts, or ρ itself when they give none; with `shorten`, the
// shortest nonseparating loop through the meeting point r instead when that is shorter.
HandleCycle handle_cycle(const Mesh& mesh, const Topology& topo, const ComponentLabels& labels,
                         const ReebGraph& graph, const FastMarchingSolver& geodesics, int component, bool shorten) {
  HandleCycle result;
  int first_q = -1, first_p = -1;
  for (int q = 0; q < static_cast<int>(graph.nodes.size()) && result.rho.empty(); ++q) {
    if (graph.nodes[q].kind != CriticalKind::MergingSaddle || graph.nodes[q].component != component) continue;
    int p = -1;
    result.rho = reeb_basis_loop(mesh, topo, labels, graph, q, p);
    if (first_q < 0 || !result.rho.empty()) {
      first_q = q;
      first_p = p;
    }
  }
  // Eq. 7 holds exactly (build_reeb_graph checks it), so a component of genus > 0 has a merging saddle.
  if (first_q < 0) throw TopologyError("genus reduction: " + component_name(component) + ": no merging saddle");
  result.q_face = graph.nodes[first_q].face;
  result.p_face = first_p >= 0 ? graph.nodes[first_p].face : result.q_face;
  if (result.rho.empty()) {
    result.basis_from_reeb_graph = false;
    result.rho = shortest_nonseparating_loop(mesh, topo, mesh.faces[result.q_face][0]);
    if (result.rho.empty() || !nonseparating(mesh, topo, labels, component, result.rho))
      throw TopologyError("genus reduction: " + component_name(component) +
                          ": neither the Reeb graph nor the tree-cotree loops give a nonseparating cycle");
  }
  tighten(mesh, topo, result.rho);
  FrontCycle fronts = cycle_from_fronts(mesh, topo, labels, component, geodesics, result.rho, result.p_face);
  result.gamma = fronts.gamma.empty() ? result.rho : std::move(fronts.gamma);
  result.r_vertex = fronts.r_vertex;
  if (shorten && result.r_vertex >= 0) {
    std::vector<int> loop = shortest_nonseparating_loop(mesh, topo, result.r_vertex);
    if (!loop.empty()) tighten(mesh, topo, loop);
    if (!loop.empty() && polyline_length(mesh, loop, true) < polyline_length(mesh, result.gamma, true) &&
        nonseparating(mesh, topo, labels, component, loop)) {
      result.gamma = std::move(loop);
      result.shortened = true;
    }
  }
  return result;
}

std::vector<Vec3> points_of(const Mesh& mesh, std::span<const int> vertices) {
  std::vector<Vec3> points;
  for (int v : vertices) points.push_back(mesh.positions[v]);
  return points;
}

// Fills a hole and gives its new vertices the mean value of the boundary.
void fill_with_values(TrackedMesh& mesh, std::vector<double>& values, std::span<const int> loop,
                      const HoleFillingOptions& options) {
  double mean = 0.0;
  for (int v : loop) mean += values[v];
  mean /= static_cast<double>(loop.size());
  fill_hole(mesh, loop, options);
  values.resize(mesh.mesh.num_vertices(), mean);
}

}  // namespace

TrackedMesh reduce_genus(TrackedMesh mesh, const std::vector<double>& input_values,
                         const GenusReductionOptions& options, GenusReductionReport* report,
                         const Progress& progress) {
  if (static_cast<int>(input_values.size()) != mesh.mesh.num_vertices())
    throw InputError("genus reduction: " + std::to_string(input_values.size()) + " values for " +
                     std::to_string(mesh.mesh.num_vertices()) + " vertices");
  std::vector<double> values = input_values;
  {
    const Topology topo = build_topology(mesh.mesh);
    const ManifoldDefects defects = find_manifold_defects(mesh.mesh, topo);
    if (!defects.oriented_manifold()) {
      const ComponentLabels labels = connected_components(mesh.mesh);
      const int v = defects.first_bad_vertex;
      const int component = v >= 0 && topo.vertex_faces.row_size(v) > 0 ? labels.face_component[topo.vertex_faces.row(v)[0]] : 0;
      throw TopologyError("genus reduction: " + component_name(component) +
                          " is not an oriented manifold (near vertex " + std::to_string(v) + ")");
    }
    if (defects.boundary_edges > 0)
      for (const std::vector<int>& loop : boundary_loops(mesh.mesh, topo))
        fill_with_values(mesh, values, loop, options.filling);
  }

  GenusReductionReport local_report;
  GenusReductionReport& out = report ? *report : local_report;
  out = {};
  // The topology and components of the current surface, rebuilt once after each cut and shared by
  // the Reeb graph, the cycle search, the cut and the genus check.
  Topology topo = build_topology(mesh.mesh);
  ComponentLabels labels = connected_components(mesh.mesh);
  std::vector<ComponentInfo> info = component_info(mesh.mesh, topo, labels);
  for (const ComponentInfo& c : info) out.initial_genus.push_back(c.genus);
  int total_genus = 0;
  for (const ComponentInfo& c : info) total_genus += c.genus;

  ReebGraphOptions reeb = options.reeb;
  reeb.embed_paths = true;
  // One cut per handle; each must lower its component's genus by one, so this loop is bounded.
  for (int cut = 0; cut < total_genus; ++cut) {
    progress.report("genus reduction", static_cast<double>(cut) / total_genus);
    int component = -1;
    for (int c = 0; c < static_cast<int>(info.size()) && component < 0; ++c)
      if (info[c].genus > 0) component = c;
    if (component < 0) throw TopologyError("genus reduction: the genus dropped by more than one per cut");

    // The fronts' distances from p need a solver, which does not depend on the Reeb graph: it is
    // built meanwhile.
    ReebGraph graph;
    std::optional<FastMarchingSolver> geodesics;
    tbb::parallel_invoke(
        [&] {
          const auto reeb_start = std::chrono::steady_clock::now();
          graph = build_reeb_graph(mesh.mesh, topo, values, reeb);
          out.reeb_graph_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - reeb_start).count();
        },
        [&] { geodesics.emplace(mesh.mesh, topo); });
    const HandleCycle handle =
        handle_cycle(mesh.mesh, topo, labels, graph, *geodesics, component, options.shorten_at_meeting_point);

    GenusCut record;
    record.component = component;
    record.cycle = points_of(mesh.mesh, handle.gamma);
    for (int v : handle.gamma) record.cycle_sources.push_back(mesh.vertex_source[v]);
    record.basis_loop = points_of(mesh.mesh, handle.rho);
    const auto centre = [&](int f) {
      const Face& t = mesh.mesh.faces[f];
      return Vec3((mesh.mesh.positions[t[0]] + mesh.mesh.positions[t[1]] + mesh.mesh.positions[t[2]]) / 3.0);
    };
    record.merging_saddle = centre(handle.q_face);
    record.splitting_saddle = centre(handle.p_face);
    if (handle.r_vertex >= 0) record.meeting_point = mesh.mesh.positions[handle.r_vertex];
    record.length = polyline_length(mesh.mesh, handle.gamma, true);
    record.from_fronts = handle.r_vertex >= 0;
    record.basis_from_reeb_graph = handle.basis_from_reeb_graph;
    record.shortened = handle.shortened;

    CutResult cut_result = cut_along_cycle(mesh, topo, handle.gamma);
    std::vector<double> cut_values(cut_result.parent_vertex.size());
    for (size_t v = 0; v < cut_values.size(); ++v) cut_values[v] = values[cut_result.parent_vertex[v]];
    mesh = std::move(cut_result.mesh);
    values = std::move(cut_values);
    const std::vector<std::vector<int>> holes = boundary_loops(mesh.mesh, build_topology(mesh.mesh));
    if (holes.size() != 2)
      throw TopologyError("genus reduction: " + component_name(component) + ": cutting left " +
                          std::to_string(holes.size()) + " holes instead of 2");
    for (const std::vector<int>& loop : holes) fill_with_values(mesh, values, loop, options.filling);

    topo = build_topology(mesh.mesh);
    labels = connected_components(mesh.mesh);
    const std::vector<ComponentInfo> after = component_info(mesh.mesh, topo, labels);
    if (after.size() != info.size() || after[component].genus != info[component].genus - 1)
      throw TopologyError("genus reduction: " + component_name(component) + ": a cut did not remove exactly one handle");
    info = after;
    out.cuts.push_back(std::move(record));
  }
  progress.report("genus reduction", 1.0);
  out.values = std::move(values);
  return mesh;
}

}  // namespace fa
