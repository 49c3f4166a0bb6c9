#include "core/cut_mesh.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/errors.hpp"
#include "core/topology.hpp"
#include "core/union_find.hpp"

namespace fa {
namespace {


// The edges between consecutive vertices of a simple vertex sequence (closing edge if `closed`).
std::vector<std::array<int, 2>> sequence_edges(const TrackedMesh& mesh, std::span<const int> vertices, bool closed,
                                               const char* what) {
  const int nv = mesh.mesh.num_vertices();
  const size_t min_size = closed ? 3 : 2;
  if (vertices.size() < min_size)
    throw InputError(std::string(what) + " needs at least " + std::to_string(min_size) + " vertices");
  std::vector<char> seen(nv, 0);
  for (int v : vertices) {
    if (v < 0 || v >= nv) throw InputError(std::string(what) + ": vertex " + std::to_string(v) + " is not in the mesh");
    if (seen[v]) throw InputError(std::string(what) + " is not simple: vertex " + std::to_string(v) + " repeats");
    seen[v] = 1;
  }
  std::vector<std::array<int, 2>> edges;
  for (size_t i = 0; i + 1 < vertices.size(); ++i) edges.push_back({vertices[i], vertices[i + 1]});
  if (closed) edges.push_back({vertices.back(), vertices.front()});
  return edges;
}

}  // namespace

CutResult cut_along_edges(const TrackedMesh& input, std::span<const std::array<int, 2>> cut_edges) {
  return cut_along_edges(input, build_topology(input.mesh), cut_edges);
}

CutResult cut_along_edges(const TrackedMesh& input, const Topology& topo,
                          std::span<const std::array<int, 2>> cut_edges) {
  const Mesh& mesh = input.mesh;
  std::vector<char> is_cut(topo.num_edges(), 0);
  std::vector<char> touched(mesh.num_vertices(), 0);
  for (const auto& [a, b] : cut_edges) {
    const int e = (a >= 0 && b >= 0 && a < mesh.num_vertices() && b < mesh.num_vertices()) ? topo.find_edge(a, b) : -1;
    if (e < 0) throw InputError("cut: (" + std::to_string(a) + ", " + std::to_string(b) + ") is not a mesh edge");
    if (topo.edge_faces.row_size(e) > 2)
      throw TopologyError("cut: edge (" + std::to_string(a) + ", " + std::to_string(b) + ") is non-manifold");
    is_cut[e] = 1;
    touched[a] = touched[b] = 1;
  }

  CutResult result;
  result.mesh = input;
  result.parent_vertex.resize(mesh.num_vertices());
  std::iota(result.parent_vertex.begin(), result.parent_vertex.end(), 0);
  UnionFind wedges;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!touched[v]) continue;
    // Wedges: the faces around v joined across their uncut interior edges at v.
    const auto faces = topo.vertex_faces.row(v);
    const int n = static_cast<int>(faces.size());
    wedges.reset(n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const int e = topo.face_edges[faces[i]][k];
        if (is_cut[e] || topo.edge_faces.row_size(e) != 2 || (topo.edges[e][0] != v && topo.edges[e][1] != v)) continue;
        const auto across = topo.edge_faces.row(e);
        const int other = across[0] == faces[i] ? across[1] : across[0];
        const int j = static_cast<int>(std::find(faces.begin(), faces.end(), other) - faces.begin());
        wedges.unite(i, j);
      }
    // The wedge of the lowest-index face keeps v; every other wedge gets a copy, numbered in the
    // order of its lowest face so that the result does not depend on hashing or scheduling.
    std::vector<int> copy_of_root(n, -1);
    bool kept = false;
    for (int i = 0; i < n; ++i) {
      const int root = wedges.find(i);
      if (copy_of_root[root] < 0) {
        if (!kept) {
          copy_of_root[root] = v;
          kept = true;
        } else {
          copy_of_root[root] = result.mesh.mesh.num_vertices();
          result.mesh.mesh.positions.push_back(mesh.positions[v]);
          result.mesh.vertex_source.push_back(input.vertex_source[v]);
          result.parent_vertex.push_back(v);
        }
      }
      for (int& corner : result.mesh.mesh.faces[faces[i]])
        if (corner == v) corner = copy_of_root[root];
    }
  }
  return result;
}

CutResult cut_along_cycle(const TrackedMesh& mesh, std::span<const int> cycle) {
  const auto edges = sequence_edges(mesh, cycle, true, "cut cycle");
  return cut_along_edges(mesh, edges);
}

CutResult cut_along_cycle(const TrackedMesh& mesh, const Topology& topology, std::span<const int> cycle) {
  const auto edges = sequence_edges(mesh, cycle, true, "cut cycle");
  return cut_along_edges(mesh, topology, edges);
}

std::vector<std::vector<int>> cut_side_boundary_loops(const Mesh& side, std::span<const int> side_faces,
                                                      const Topology& topology, const std::vector<char>& cut_edges) {
  std::vector<std::array<int, 2>> half_edges;
  for (size_t f = 0; f < side_faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (cut_edges[topology.face_edges[side_faces[f]][k]]) half_edges.push_back({side.faces[f][k], side.faces[f][(k + 1) % 3]});
  return chain_boundary_loops(side.num_vertices(), half_edges);
}

CutResult cut_along_path(const TrackedMesh& mesh, std::span<const int> path) {
  const auto edges = sequence_edges(mesh, path, false, "cut path");
  return cut_along_edges(mesh, edges);
}

}  // namespace fa
