#include "core/nonseparating_loop.hpp"

#include <algorithm>
#include <limits>
#include <queue>
#include <string>
#include <tuple>

#include "core/errors.hpp"
#include "core/mesh_paths.hpp"

namespace fa {

std::vector<int> shortest_nonseparating_loop(const Mesh& mesh, const Topology& topology, int base) {
  if (base < 0 || base >= mesh.num_vertices())
    throw InputError("shortest nonseparating loop: " + std::to_string(base) + " is not a vertex");
  const int source[1] = {base};
  const EdgePaths tree = shortest_edge_paths(mesh, topology, source);
  const auto reached = [&](int v) { return tree.distance[v] < std::numeric_limits<double>::infinity(); };

  const int ne = topology.num_edges();
  std::vector<char> in_tree(ne, 0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (tree.predecessor[v] >= 0) in_tree[topology.find_edge(v, tree.predecessor[v])] = 1;
  std::vector<double> weight(ne, 0.0);
  int first_face = -1;
  for (int e = 0; e < ne; ++e) {
    const auto [a, b] = topology.edges[e];
    if (!reached(a)) continue;
    if (topology.edge_faces.row_size(e) != 2)
      throw TopologyError("shortest nonseparating loop: the component of vertex " + std::to_string(base) +
                          " is not closed (edge " + std::to_string(a) + "-" + std::to_string(b) + " has " +
                          std::to_string(topology.edge_faces.row_size(e)) + " faces)");
    weight[e] = tree.distance[a] + tree.distance[b] + (mesh.positions[a] - mesh.positions[b]).norm();
    if (first_face < 0) first_face = topology.edge_faces.row(e)[0];
  }
  if (first_face < 0) return {};

  // C*: Prim's algorithm on the dual graph, heaviest dual edge first (ties: lower edge index).
  std::vector<char> in_cotree(ne, 0), face_done(mesh.num_faces(), 0);
  using Entry = std::tuple<double, int, int>;  // weight, -edge, face across
  std::priority_queue<Entry> queue;
  const auto enter = [&](int f) {
    face_done[f] = 1;
    for (int k = 0; k < 3; ++k) {
      const int e = topology.face_edges[f][k];
      const int g = topology.face_neighbors[f][k];
      if (!in_tree[e] && g >= 0 && !face_done[g]) queue.emplace(weight[e], -e, g);
    }
  };
  enter(first_face);
  while (!queue.empty()) {
    const auto [w, negative_edge, g] = queue.top();
    queue.pop();
    if (face_done[g]) continue;
    in_cotree[-negative_edge] = 1;
    enter(g);
  }

  int lightest = -1;
  for (int e = 0; e < ne; ++e)
    if (reached(topology.edges[e][0]) && !in_tree[e] && !in_cotree[e] && (lightest < 0 || weight[e] < weight[lightest]))
      lightest = e;
  if (lightest < 0) return {};

  // The two tree paths from the edge's ends meet at their lowest common ancestor; the cycle is
  // the ancestor down to u, across the edge, and v back up to (not including) the ancestor.
  const auto [u, v] = topology.edges[lightest];
  std::vector<char> above_u(mesh.num_vertices(), 0);
  for (int x = u; x >= 0; x = tree.predecessor[x]) above_u[x] = 1;
  std::vector<int> from_v;
  int ancestor = v;
  for (; !above_u[ancestor]; ancestor = tree.predecessor[ancestor]) from_v.push_back(ancestor);
  std::vector<int> cycle;
  for (int x = u; x != ancestor; x = tree.predecessor[x]) cycle.push_back(x);
  cycle.push_back(ancestor);
  std::reverse(cycle.begin(), cycle.end());
  cycle.insert(cycle.end(), from_v.begin(), from_v.end());
  return cycle;
}

}  // namespace fa
