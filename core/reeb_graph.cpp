#include "core/reeb_graph.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <string>

#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/mesh_paths.hpp"

namespace fa {

std::string_view critical_kind_name(CriticalKind kind) {
  switch (kind) {
    case CriticalKind::Regular: return "regular";
    case CriticalKind::Minimum: return "minimum";
    case CriticalKind::Maximum: return "maximum";
    case CriticalKind::SplittingSaddle: return "splitting_saddle";
    case CriticalKind::MergingSaddle: return "merging_saddle";
  }
  return "unknown";
}

int ReebGraph::count(CriticalKind kind) const {
  int n = 0;
  for (const ReebNode& node : nodes) n += node.kind == kind;
  return n;
}

int ReebGraph::count(CriticalKind kind, int component) const {
  int n = 0;
  for (const ReebNode& node : nodes) n += node.kind == kind && node.component == component;
  return n;
}

namespace {

// Half-edge h = 3 f + k runs from corner k to corner k + 1 of face f, with f on its left.
int face_of(int h) { return h / 3; }
int next_in_face(int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
int prev_in_face(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }

std::string component_name(int component, int faces) {
  return "component " + std::to_string(component) + " (" + std::to_string(faces) + " faces)";
}

// What adding an unvisited triangle would do, judged from the current front.
struct Step {
  CriticalKind kind = CriticalKind::Regular;
  int shared = 0;            // edges shared with the visited region; 0: not on the front
  int corner = -1;           // with shared == 1: the corner where the shared edge starts
  int apex_incoming = -1;    // at a saddle: the front's half-edge into the apex, bounding its fan
};

class RegionGrowth {
 public:
  RegionGrowth(const Mesh& mesh, const Topology& topo, std::span<const double> values, const ReebGraphOptions& options,
               ReebGraph& graph)
      : mesh_(mesh), topo_(topo), options_(options), graph_(graph) {
    const int nf = mesh.num_faces();
    face_value_.resize(nf);
    face_tie_.resize(nf);
    for (int f = 0; f < nf; ++f) {
      const Face& t = mesh.faces[f];
      face_value_[f] = std::min({values[t[0]], values[t[1]], values[t[2]]});
      face_tie_[f] = values[t[0]] + values[t[1]] + values[t[2]];
    }
    twin_.assign(3 * static_cast<size_t>(nf), -1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int n = topo.face_neighbors[f][k];
        for (int j = 0; j < 3 && n >= 0; ++j)
          if (mesh.faces[n][j] == mesh.faces[f][(k + 1) % 3] && mesh.faces[n][(j + 1) % 3] == mesh.faces[f][k])
            twin_[3 * f + k] = 3 * n + j;
      }
    visited_.assign(nf, 0);
    queued_.assign(nf, 0);
    touched_.assign(mesh.num_vertices(), 0);
    next_.assign(twin_.size(), -1);
    loop_of_.assign(twin_.size(), -1);
    graph_.face_kind.assign(nf, CriticalKind::Regular);
    graph_.face_arc.assign(nf, -1);
  }

  // Grows over one component from its lowest face; returns the number of faces added.
  int grow(int start, int component, int component_faces) {
    component_ = component;
    component_faces_ = component_faces;
    Step first;
    first.kind = CriticalKind::Minimum;
    add(start, first);
    int added = 1;
    const bool filtering = options_.alpha > 1.0;
    for (;;) {
      while (!front_.empty() && visited_[front_.top().face]) front_.pop();
      if (front_.empty()) break;
      if (added >= component_faces) fail("the front outlived the component");
      const int t = front_.top().face;
      Step step = evaluate(t);
      int chosen = t;
      if (filtering && step.kind == CriticalKind::SplittingSaddle) {
        // Eq. 8: the smallest triangle that splits nothing, if it is close enough.
        while (!unsplitting_.empty()) {
          const int f = unsplitting_.top().face;
          if (!visited_[f] && evaluate(f).kind != CriticalKind::SplittingSaddle) break;
          unsplitting_.pop();
        }
        if (!unsplitting_.empty() && face_value_[unsplitting_.top().face] < options_.alpha * face_value_[t]) {
          chosen = unsplitting_.top().face;
          unsplitting_.pop();
          step = evaluate(chosen);
          ++graph_.filtered_splits;
        }
      }
      if (chosen == t) front_.pop();
      add(chosen, step);
      ++added;
    }
    for (size_t id = first_loop_; id < loops_.size(); ++id)
      if (loops_[id].alive) fail("a boundary loop never closed");
    first_loop_ = loops_.size();
    return added;
  }

 private:
  struct Entry {
    double value, tie;
    int face;
    bool operator>(const Entry& o) const {
      if (value != o.value) return value > o.value;
      if (tie != o.tie) return tie > o.tie;
      return face > o.face;
    }
  };
  using MinHeap = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;
  struct Loop {
    int size = 0;
    int arc = -1;
    bool alive = true;
  };

  [[noreturn]] void fail(const std::string& what) const {
    throw TopologyError("Reeb graph: " + component_name(component_, component_faces_) + ": " + what +
                        " (the surface is not a closed oriented manifold where it matters)");
  }

  int twin(int h) const {
    const int t = twin_[h];
    if (t < 0) fail("an edge has no opposite face");
    return t;
  }
  int corner_of(int f, int v) const {
    for (int k = 0; k < 3; ++k)
      if (mesh_.faces[f][k] == v) return k;
    fail("a face lost a vertex");
  }
  int max_turns(int v) const { return topo_.vertex_faces.row_size(v) + 1; }

  // The front continues at the head b of boundary half-edge h through the unvisited fan on the
  // right of h, to the first boundary half-edge leaving b.
  int next_boundary(int h) const {
    const int b = mesh_.faces[face_of(h)][(h % 3 + 1) % 3];
    int g = twin(h);
    for (int turn = 0; turn < max_turns(b); ++turn) {
      const int t = twin(prev_in_face(g));
      if (visited_[face_of(t)]) return t;
      g = t;
    }
    fail("the faces around vertex " + std::to_string(b) + " do not close up");
  }

  // The boundary half-edge entering w whose unvisited fan contains face u.
  int incoming_boundary(int w, int u) const {
    int g = 3 * u + corner_of(u, w);
    for (int turn = 0; turn < max_turns(w); ++turn) {
      const int t = twin(g);
      if (visited_[face_of(t)]) return t;
      g = next_in_face(t);
    }
    fail("the faces around vertex " + std::to_string(w) + " do not close up");
  }

  Step evaluate(int t) const {
    Step step;
    for (int k = 0; k < 3; ++k)
      if (visited_[face_of(twin(3 * t + k))]) {
        ++step.shared;
        step.corner = k;
      }
    if (step.shared == 3) step.kind = CriticalKind::Maximum;
    if (step.shared != 1) return step;
    const int k = step.corner;
    const int apex = mesh_.faces[t][(k + 2) % 3];
    if (!touched_[apex]) return step;
    step.apex_incoming = incoming_boundary(apex, t);
    step.kind = loop_of_[twin(3 * t + k)] == loop_of_[step.apex_incoming] ? CriticalKind::SplittingSaddle
                                                                           : CriticalKind::MergingSaddle;
    return step;
  }

  int new_loop(int size) {
    loops_.push_back({size, -1, true});
    return static_cast<int>(loops_.size()) - 1;
  }
  int new_arc(int parent) {
    graph_.arcs.push_back({});
    graph_.arcs.back().parent = parent;
    const int arc = static_cast<int>(graph_.arcs.size()) - 1;
    graph_.nodes[parent].out_arcs.push_back(arc);
    return arc;
  }
  void end_arc(int arc, int child) {
    graph_.arcs[arc].child = child;
    graph_.nodes[child].in_arcs.push_back(arc);
  }

  // Stores the vertices of the loop through half-edge h as its arc's starting front.
  void record_front(int loop, int h) {
    std::vector<int>& front = graph_.arcs[loops_[loop].arc].start_front;
    int g = h;
    do {
      front.push_back(mesh_.faces[face_of(g)][g % 3]);
      if (front.size() > next_.size()) fail("a boundary loop does not close");
      g = next_[g];
    } while (g != h);
  }

  // Relabels the run of boundary half-edges from `from` up to (not including) `until`.
  int relabel_run(int from, int until, int loop) {
    int count = 0;
    for (int h = from; h != until; h = next_[h]) {
      if (++count > static_cast<int>(next_.size())) fail("a boundary loop does not close");
      loop_of_[h] = loop;
      refresh_fan(h);
    }
    return count;
  }

  // After loops changed identity, the triangles in the fan after h may have changed between
  // splitting and merging: offer the unsplitting ones to the filter again.
  void refresh_fan(int h) {
    if (options_.alpha <= 1.0) return;
    const int b = mesh_.faces[face_of(h)][(h % 3 + 1) % 3];
    int g = twin(h);
    for (int turn = 0; turn < max_turns(b) && !visited_[face_of(g)]; ++turn) {
      offer(face_of(g));
      g = twin(prev_in_face(g));
    }
  }
  void offer(int f) {
    const Step step = evaluate(f);
    if (step.shared > 0 && step.kind != CriticalKind::SplittingSaddle) unsplitting_.push(entry(f));
  }
  Entry entry(int f) const { return {face_value_[f], face_tie_[f], f}; }

  void add(int t, const Step& step) {
    const Face& face = mesh_.faces[t];
    int node = -1;
    if (step.kind != CriticalKind::Regular) {
      node = static_cast<int>(graph_.nodes.size());
      ReebNode n;
      n.face = t;
      n.kind = step.kind;
      n.position = (mesh_.positions[face[0]] + mesh_.positions[face[1]] + mesh_.positions[face[2]]) / 3.0;
      n.visit = static_cast<int>(graph_.visit_order.size());
      n.component = component_;
      graph_.nodes.push_back(std::move(n));
    }
    graph_.face_kind[t] = step.kind;
    graph_.visit_order.push_back(t);

    // Loops before the change: the one through a shared edge, and at a saddle the apex's.
    int shared_loop = -1;
    for (int k = 0; k < 3; ++k)
      if (visited_[face_of(twin(3 * t + k))]) shared_loop = loop_of_[twin(3 * t + k)];
    const int apex_loop = step.apex_incoming >= 0 ? loop_of_[step.apex_incoming] : -1;

    visited_[t] = 1;
    for (int v : face) touched_[v] = 1;
    std::vector<int> fresh;  // t's half-edges that are now on the front
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * t + k, o = twin(h);
      if (visited_[face_of(o)]) {
        loop_of_[o] = -1;
        next_[o] = -1;
      } else {
        fresh.push_back(h);
      }
    }
    // Every boundary half-edge into a vertex of t may now continue elsewhere.
    for (int v : face)
      for (int f : topo_.vertex_faces.row(v)) {
        if (!visited_[f]) continue;
        const int h = 3 * f + (corner_of(f, v) + 2) % 3;  // the half-edge of f ending at v
        if (!visited_[face_of(twin(h))]) next_[h] = next_boundary(h);
      }

    switch (step.kind) {
      case CriticalKind::Minimum: {
        const int loop = new_loop(3);
        for (int h : fresh) loop_of_[h] = loop;
        loops_[loop].arc = new_arc(node);
        record_front(loop, fresh[0]);
        break;
      }
      case CriticalKind::Maximum:
        if (loops_[shared_loop].size != 3) fail("a vanishing loop is not a triangle");
        loops_[shared_loop].alive = false;
        end_arc(loops_[shared_loop].arc, node);
        break;
      case CriticalKind::Regular: {
        for (int h : fresh) loop_of_[h] = shared_loop;
        loops_[shared_loop].size += 2 * static_cast<int>(fresh.size()) - 3;
        const int arc = loops_[shared_loop].arc;
        graph_.face_arc[t] = arc;
        graph_.arcs[arc].faces.push_back(t);
        break;
      }
      case CriticalKind::MergingSaddle: {
        // The shared edge runs u→v in t; t's new front edges are v→apex and apex→u.
        const int into_apex = 3 * t + (step.corner + 1) % 3, out_of_apex = 3 * t + (step.corner + 2) % 3;
        int keep = shared_loop, gone = apex_loop;
        if (loops_[apex_loop].size > loops_[shared_loop].size) std::swap(keep, gone);
        // The apex loop is the run after into_apex; the shared loop's the run after out_of_apex.
        if (gone == apex_loop)
          relabel_run(next_[into_apex], out_of_apex, keep);
        else
          relabel_run(next_[out_of_apex], into_apex, keep);
        loop_of_[into_apex] = loop_of_[out_of_apex] = keep;
        loops_[keep].size += loops_[gone].size + 1;
        loops_[gone].alive = false;
        end_arc(loops_[keep].arc, node);
        end_arc(loops_[gone].arc, node);
        loops_[keep].arc = new_arc(node);
        record_front(keep, into_apex);
        break;
      }
      case CriticalKind::SplittingSaddle: {
        const int into_apex = 3 * t + (step.corner + 1) % 3, out_of_apex = 3 * t + (step.corner + 2) % 3;
        loop_of_[into_apex] = loop_of_[out_of_apex] = shared_loop;
        // Walk both new loops in lockstep; the one that closes first is the smaller.
        int a = next_[into_apex], b = next_[out_of_apex], steps = 1;
        const int limit = loops_[shared_loop].size + 2;
        while (a != into_apex && b != out_of_apex) {
          if (++steps > limit) fail("a split boundary loop does not close");
          a = next_[a];
          b = next_[b];
        }
        const int small_start = a == into_apex ? into_apex : out_of_apex;
        const int split_off = new_loop(steps);
        loop_of_[small_start] = split_off;
        refresh_fan(small_start);
        relabel_run(next_[small_start], small_start, split_off);
        loops_[shared_loop].size += 1 - steps;
        end_arc(loops_[shared_loop].arc, node);
        loops_[shared_loop].arc = new_arc(node);
        loops_[split_off].arc = new_arc(node);
        record_front(shared_loop, small_start == into_apex ? out_of_apex : into_apex);
        record_front(split_off, small_start);
        break;
      }
    }

    for (int k = 0; k < 3; ++k) {
      const int n = face_of(twin(3 * t + k));
      if (!visited_[n] && !queued_[n]) {
        queued_[n] = 1;
        front_.push(entry(n));
      }
    }
    if (options_.alpha > 1.0)
      for (int v : face)
        for (int f : topo_.vertex_faces.row(v))
          if (!visited_[f]) offer(f);
  }

  const Mesh& mesh_;
  const Topology& topo_;
  const ReebGraphOptions& options_;
  ReebGraph& graph_;
  std::vector<double> face_value_, face_tie_;
  std::vector<int> twin_;
  std::vector<char> visited_, queued_, touched_;
  std::vector<int> next_, loop_of_;
  std::vector<Loop> loops_;
  size_t first_loop_ = 0;
  MinHeap front_, unsplitting_;
  int component_ = -1, component_faces_ = 0;
};

void embed_arc_paths(const Mesh& mesh, const Topology& topo, ReebGraph& graph) {
  std::vector<char> allowed_faces(mesh.num_faces(), 0);
  std::vector<char> allowed_edges(topo.num_edges(), 0);
  for (ReebArc& arc : graph.arcs) {
    const ReebNode& parent = graph.nodes[arc.parent];
    const ReebNode& child = graph.nodes[arc.child];
    EdgePathOptions options;
    options.allowed_faces = allowed_faces;
    options.targets = mesh.faces[child.face];
    const auto run = [&] {
      const EdgePaths paths = shortest_edge_paths(mesh, topo, mesh.faces[parent.face], options);
      return extract_edge_path(paths, paths.reached_target);
    };
    allowed_faces[parent.face] = allowed_faces[child.face] = 1;
    for (int f : arc.faces) allowed_faces[f] = 1;
    arc.path = run();
    if (arc.path.empty()) {
      arc.path_in_region = false;
      const std::vector<int>& front = arc.start_front;
      for (size_t i = 0; i < front.size(); ++i) allowed_edges[topo.find_edge(front[i], front[(i + 1) % front.size()])] = 1;
      options.allowed_edges = allowed_edges;
      arc.path = run();
      for (size_t i = 0; i < front.size(); ++i) allowed_edges[topo.find_edge(front[i], front[(i + 1) % front.size()])] = 0;
      if (arc.path.empty())
        throw TopologyError("Reeb graph: component " + std::to_string(parent.component) +
                            ": an arc's region does not connect its critical triangles");
    }
    allowed_faces[parent.face] = allowed_faces[child.face] = 0;
    for (int f : arc.faces) allowed_faces[f] = 0;
    arc.length = polyline_length(mesh, arc.path, false);
  }
}

}  // namespace

ReebGraph build_reeb_graph(const Mesh& mesh, std::span<const double> values, const ReebGraphOptions& options) {
  return build_reeb_graph(mesh, build_topology(mesh), values, options);
}

ReebGraph build_reeb_graph(const Mesh& mesh, const Topology& topo, std::span<const double> values,
                           const ReebGraphOptions& options) {
  if (static_cast<int>(values.size()) != mesh.num_vertices())
    throw InputError("Reeb graph: " + std::to_string(values.size()) + " values for " +
                     std::to_string(mesh.num_vertices()) + " vertices");
  for (double v : values)
    if (!std::isfinite(v)) throw InputError("Reeb graph: the function has a non-finite value");
  const ComponentLabels components = connected_components(mesh);
  std::vector<int> component_faces(components.count, 0);
  for (int c : components.face_component) ++component_faces[c];

  const ManifoldDefects defects = find_manifold_defects(mesh, topo);
  if (!defects.closed_oriented_manifold()) {
    int component = 0;
    if (defects.first_bad_vertex >= 0 && topo.vertex_faces.row_size(defects.first_bad_vertex) > 0)
      component = components.face_component[topo.vertex_faces.row(defects.first_bad_vertex)[0]];
    else
      for (int e = 0; e < topo.num_edges(); ++e)
        if (topo.is_boundary_edge(e)) {
          component = components.face_component[topo.edge_faces.row(e)[0]];
          break;
        }
    throw TopologyError("Reeb graph: " + component_name(component, component_faces[component]) +
                        " is not a closed oriented manifold (" + std::to_string(defects.boundary_edges) +
                        " boundary edges, " + std::to_string(defects.non_manifold_edges) + " non-manifold edges, " +
                        std::to_string(defects.non_manifold_vertices) + " non-manifold vertices, " +
                        std::to_string(defects.misoriented_edges) + " misoriented edges, " +
                        std::to_string(defects.degenerate_faces) + " degenerate faces)");
  }

  ReebGraph graph;
  RegionGrowth growth(mesh, topo, values, options, graph);
  std::vector<int> start(components.count, -1);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    int& s = start[components.face_component[f]];
    const auto key = [&](int g) {
      const Face& t = mesh.faces[g];
      return std::make_tuple(std::min({values[t[0]], values[t[1]], values[t[2]]}),
                             values[t[0]] + values[t[1]] + values[t[2]], g);
    };
    if (s < 0 || key(f) < key(s)) s = f;
  }
  const std::vector<ComponentInfo> info = component_info(mesh, topo, components);
  for (int c = 0; c < components.count; ++c) {
    const int added = growth.grow(start[c], c, component_faces[c]);
    const std::string name = component_name(c, component_faces[c]);
    if (added != component_faces[c])
      throw TopologyError("Reeb graph: " + name + ": region growing reached " + std::to_string(added) + " faces");
    const int merges = graph.count(CriticalKind::MergingSaddle, c);
    const int euler = graph.count(CriticalKind::Maximum, c) - graph.count(CriticalKind::SplittingSaddle, c) + merges +
                      graph.count(CriticalKind::Minimum, c);
    if (merges != info[c].genus || euler != 2)
      throw TopologyError("Reeb graph: " + name + ": inconsistent critical points (" + std::to_string(merges) +
                          " merging saddles for genus " + std::to_string(info[c].genus) + ")");
  }
  if (options.embed_paths) embed_arc_paths(mesh, topo, graph);
  return graph;
}

}  // namespace fa
