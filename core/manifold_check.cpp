#include "core/manifold_check.hpp"

#include <algorithm>

#include "core/union_find.hpp"

namespace fa {

ManifoldDefects find_manifold_defects(const Mesh& mesh, const Topology& topo) {
  ManifoldDefects defects;
  const auto mark = [&](int v) {
    if (defects.first_bad_vertex < 0) defects.first_bad_vertex = v;
  };
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Face& t = mesh.faces[f];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++defects.degenerate_faces;
      mark(t[0]);
    }
  }
  for (int e = 0; e < topo.num_edges(); ++e) {
    const auto faces = topo.edge_faces.row(e);
    if (faces.size() == 1) ++defects.boundary_edges;
    if (faces.size() > 2) {
      ++defects.non_manifold_edges;
      mark(topo.edges[e][0]);
    }
    if (faces.size() != 2) continue;
    // Each face walks the edge from corner k to k+1; a consistent pair walks it both ways.
    const auto direction = [&](int f) {
      for (int k = 0; k < 3; ++k)
        if (topo.face_edges[f][k] == e) return mesh.faces[f][k] == topo.edges[e][0];
      return false;
    };
    if (direction(faces[0]) == direction(faces[1])) {
      ++defects.misoriented_edges;
      mark(topo.edges[e][0]);
    }
  }
  UnionFind fan_sets;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const auto faces = topo.vertex_faces.row(v);
    if (faces.empty()) continue;
    fan_sets.reset(static_cast<int>(faces.size()));
    int fans = static_cast<int>(faces.size());
    for (const int e : topo.vertex_edges.row(v)) {
      const auto across = topo.edge_faces.row(e);
      if (across.size() != 2) continue;
      const int i = static_cast<int>(std::find(faces.begin(), faces.end(), across[0]) - faces.begin());
      const int j = static_cast<int>(std::find(faces.begin(), faces.end(), across[1]) - faces.begin());
      if (fan_sets.unite(i, j)) --fans;
    }
    if (fans > 1) {
      ++defects.non_manifold_vertices;
      mark(v);
    }
  }
  return defects;
}

}  // namespace fa
