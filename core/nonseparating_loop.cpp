#include "core/nonseparating_loop.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "core/tree_cotree.hpp"

namespace fa {

std::vector<int> shortest_nonseparating_loop(const Mesh& mesh, const Topology& topology, int base) {
  const TreeCotree tc = greedy_tree_cotree(mesh, topology, base);
  const EdgePaths& tree = tc.tree;
  int lightest = -1;
  for (int e = 0; e < topology.num_edges(); ++e) {
    const auto [a, b] = topology.edges[e];
    if (!std::isfinite(tree.distance[a])) continue;
    if (topology.edge_faces.row_size(e) != 2)
      throw TopologyError("shortest nonseparating loop: the component of vertex " + std::to_string(base) +
                          " is not closed (edge " + std::to_string(a) + "-" + std::to_string(b) + " has " +
                          std::to_string(topology.edge_faces.row_size(e)) + " faces)");
    if (!tc.in_tree[e] && !tc.in_cotree[e] && (lightest < 0 || tc.loop_length[e] < tc.loop_length[lightest]))
      lightest = e;
  }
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
