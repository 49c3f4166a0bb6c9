#include "core/tree_cotree.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "core/union_find.hpp"

namespace fa {

TreeCotree greedy_tree_cotree(const Mesh& mesh, const Topology& topology, int root) {
  if (root < 0 || root >= mesh.num_vertices())
    throw InputError("tree-cotree: " + std::to_string(root) + " is not a vertex");
  TreeCotree result;
  const int source[1] = {root};
  result.tree = shortest_edge_paths(mesh, topology, source);
  const EdgePaths& tree = result.tree;

  const int ne = topology.num_edges();
  result.in_tree.assign(ne, 0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (tree.predecessor[v] >= 0) result.in_tree[topology.find_edge(v, tree.predecessor[v])] = 1;

  // Kruskal, longest loop first; T's edges (length -1) come last, in index order among equals.
  result.loop_length.assign(ne, -1.0);
  std::vector<int> candidates;
  for (int e = 0; e < ne; ++e) {
    const auto [a, b] = topology.edges[e];
    if (!std::isfinite(tree.distance[a]) || topology.edge_faces.row_size(e) != 2) continue;
    if (!result.in_tree[e])
      result.loop_length[e] = tree.distance[a] + tree.distance[b] + (mesh.positions[a] - mesh.positions[b]).norm();
    candidates.push_back(e);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int x, int y) { return result.loop_length[x] > result.loop_length[y]; });
  result.in_cotree.assign(ne, 0);
  UnionFind face_sets(mesh.num_faces());
  for (int e : candidates) {
    const std::span<const int> faces = topology.edge_faces.row(e);
    if (face_sets.unite(faces[0], faces[1])) result.in_cotree[e] = 1;
  }
  return result;
}

}  // namespace fa
