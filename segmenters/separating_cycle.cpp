#include "segmenters/separating_cycle.hpp"

#include <algorithm>
#include <numeric>
#include <queue>
#include <tuple>

namespace fa {

std::vector<int> collapse_to_skeleton(const Topology& topology, std::span<const int> region_faces,
                                      const std::vector<double>& vertex_agd) {
  const int ne = topology.num_edges();
  std::vector<char> face_alive(topology.face_edges.size(), 0);
  std::vector<int> edge_faces_alive(ne, 0);  // live triangles of the complex on each edge
  std::vector<char> edge_in_complex(ne, 0);
  for (int f : region_faces) {
    if (face_alive[f]) continue;
    face_alive[f] = 1;
    for (int e : topology.face_edges[f]) {
      ++edge_faces_alive[e];
      edge_in_complex[e] = 1;
    }
  }
  auto edge_agd = [&](int e) {
    return 0.5 * (vertex_agd[topology.edges[e][0]] + vertex_agd[topology.edges[e][1]]);
  };
  // Max-heap of candidate free edges; entries are re-checked when popped (lazy deletion).
  using Candidate = std::tuple<double, int>;  // (agd, -edge): larger agd first, then smaller edge
  std::priority_queue<Candidate> heap;
  for (int e = 0; e < ne; ++e)
    if (edge_in_complex[e] && edge_faces_alive[e] == 1) heap.emplace(edge_agd(e), -e);

  auto collapse = [&](int e) {
    int face = -1;
    for (int f : topology.edge_faces.row(e))
      if (face_alive[f]) face = f;
    face_alive[face] = 0;
    edge_in_complex[e] = 0;
    edge_faces_alive[e] = 0;
    for (int other : topology.face_edges[face]) {
      if (other == e) continue;
      if (--edge_faces_alive[other] == 1) heap.emplace(edge_agd(other), -other);
    }
  };
  for (;;) {
    while (!heap.empty()) {
      const int e = -std::get<1>(heap.top());
      heap.pop();
      if (edge_in_complex[e] && edge_faces_alive[e] == 1) collapse(e);
    }
    // Whatever triangles are left have no free edge: R contained a closed surface. Removing one
    // of them (lowest index, for determinism) opens it so the collapse can continue.
    int stuck = -1;
    for (int f : region_faces)
      if (face_alive[f] && (stuck < 0 || f < stuck)) stuck = f;
    if (stuck < 0) break;
    face_alive[stuck] = 0;
    for (int e : topology.face_edges[stuck])
      if (--edge_faces_alive[e] == 1) heap.emplace(edge_agd(e), -e);
  }

  // Dangling edges: peel vertices of degree 1 off the 1-complex.
  const int nv = topology.vertex_neighbors.num_rows();
  std::vector<int> degree(nv, 0);
  for (int e = 0; e < ne; ++e)
    if (edge_in_complex[e])
      for (int v : topology.edges[e]) ++degree[v];
  std::vector<int> leaves;
  for (int v = 0; v < nv; ++v)
    if (degree[v] == 1) leaves.push_back(v);
  while (!leaves.empty()) {
    const int v = leaves.back();
    leaves.pop_back();
    if (degree[v] != 1) continue;
    for (int e : topology.vertex_edges.row(v)) {
      if (!edge_in_complex[e]) continue;
      edge_in_complex[e] = 0;
      --degree[v];
      const int w = topology.other_vertex(e, v);
      if (--degree[w] == 1) leaves.push_back(w);
      break;
    }
  }
  std::vector<int> skeleton;
  for (int e = 0; e < ne; ++e)
    if (edge_in_complex[e]) skeleton.push_back(e);
  return skeleton;
}

std::vector<std::vector<int>> skeleton_loops(const Topology& topology, std::span<const int> skeleton_edges) {
  const int nv = topology.vertex_neighbors.num_rows();
  std::vector<char> in_skeleton(topology.num_edges(), 0);
  for (int e : skeleton_edges) in_skeleton[e] = 1;
  std::vector<int> parent(nv, -2), parent_edge(nv, -1), depth(nv, 0);
  std::vector<char> tree_edge(topology.num_edges(), 0);
  std::vector<std::vector<int>> loops;
  for (int e0 : skeleton_edges) {
    const int root = topology.edges[e0][0];
    if (parent[root] != -2) continue;
    // BFS spanning tree of this component, then one fundamental cycle per non-tree edge.
    std::vector<int> component{root};
    std::vector<int> component_edges;
    parent[root] = -1;
    for (size_t head = 0; head < component.size(); ++head) {
      const int v = component[head];
      for (int e : topology.vertex_edges.row(v)) {
        if (!in_skeleton[e]) continue;
        component_edges.push_back(e);
        const int w = topology.other_vertex(e, v);
        if (parent[w] != -2) continue;
        parent[w] = v;
        parent_edge[w] = e;
        depth[w] = depth[v] + 1;
        tree_edge[e] = 1;
        component.push_back(w);
      }
    }
    std::sort(component_edges.begin(), component_edges.end());
    component_edges.erase(std::unique(component_edges.begin(), component_edges.end()), component_edges.end());
    for (int e : component_edges) {
      if (tree_edge[e]) continue;
      int a = topology.edges[e][0], b = topology.edges[e][1];
      std::vector<int> from_a, from_b;
      while (a != b) {
        if (depth[a] >= depth[b]) {
          from_a.push_back(a);
          a = parent[a];
        } else {
          from_b.push_back(b);
          b = parent[b];
        }
      }
      from_a.push_back(a);
      from_a.insert(from_a.end(), from_b.rbegin(), from_b.rend());
      loops.push_back(std::move(from_a));
    }
  }
  return loops;
}

std::vector<int> grow_faces(const Topology& topology, int seed_face, const std::vector<char>& blocked) {
  std::vector<char> visited(topology.face_edges.size(), 0);
  std::vector<int> faces{seed_face};
  visited[seed_face] = 1;
  for (size_t head = 0; head < faces.size(); ++head) {
    const int f = faces[head];
    for (int k = 0; k < 3; ++k) {
      if (blocked[topology.face_edges[f][k]]) continue;
      for (int g : topology.edge_faces.row(topology.face_edges[f][k])) {
        if (visited[g]) continue;
        visited[g] = 1;
        faces.push_back(g);
      }
    }
  }
  // Ascending: read off the flags (a pass over #F bytes, which allocating them cost already)
  // rather than sorting the list.
  size_t next = 0;
  for (int f = 0; f < static_cast<int>(visited.size()); ++f)
    if (visited[f]) faces[next++] = f;
  return faces;
}

std::vector<int> choose_separating_cycle(const Mesh& mesh, const Topology& topology, int tip,
                                         std::span<const int> skeleton_edges,
                                         const std::vector<double>& vertex_agd, int* inner_loops) {
  if (inner_loops) *inner_loops = 0;
  if (topology.vertex_faces.row_size(tip) == 0 || skeleton_edges.empty()) return {};
  std::vector<char> blocked(topology.num_edges(), 0);
  for (int e : skeleton_edges) blocked[e] = 1;
  const std::vector<int> reached = grow_faces(topology, topology.vertex_faces.row(tip)[0], blocked);
  if (static_cast<int>(reached.size()) == mesh.num_faces()) return {};

  const Submesh region = extract_submesh(mesh, reached);
  const std::vector<std::vector<int>> loops = boundary_loops(region.mesh, build_topology(region.mesh));
  std::vector<int> best;
  double best_mean = INFINITY;
  for (const std::vector<int>& loop : loops) {
    double sum = 0.0;
    for (int v : loop) sum += vertex_agd[region.vertex_source[v]];
    const double mean = sum / static_cast<double>(loop.size());
    if (mean < best_mean) {
      best_mean = mean;
      best.clear();
      for (int v : loop) best.push_back(region.vertex_source[v]);
    }
  }
  if (inner_loops) *inner_loops = std::max(0, static_cast<int>(loops.size()) - 1);
  return best;
}

}  // namespace fa
