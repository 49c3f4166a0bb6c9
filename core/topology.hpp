#pragma once
// Connectivity of a Mesh on flat index arrays (CSR), built once and queried in hot loops.
// Works on any triangle list; on a non-manifold edge face_neighbors holds -1 and the edge's faces
// are all listed in edge_faces.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! Compressed sparse rows: the items of row i are list[offsets[i] .. offsets[i+1]).
struct Csr {
  std::vector<int> offsets;  //!< #rows + 1
  std::vector<int> list;

  std::span<const int> row(int i) const {
    return {list.data() + offsets[i], static_cast<size_t>(offsets[i + 1] - offsets[i])};
  }
  int row_size(int i) const { return offsets[i + 1] - offsets[i]; }
  int num_rows() const { return static_cast<int>(offsets.size()) - 1; }
};

struct Topology {
  std::vector<std::array<int, 2>> edges;  //!< #E undirected edges, edges[e][0] < edges[e][1]
  //! #F: face_edges[f][k] is the edge from corner k to corner (k+1)%3 of face f.
  std::vector<std::array<int, 3>> face_edges;
  //! #F: the face across edge k of f, or -1 on a boundary or non-manifold edge.
  std::vector<std::array<int, 3>> face_neighbors;
  Csr edge_faces;        //!< #E rows: the faces containing each edge
  Csr vertex_faces;      //!< #V rows: the faces incident to each vertex
  Csr vertex_neighbors;  //!< #V rows: adjacent vertices, sorted ascending
  Csr vertex_edges;      //!< #V rows: the edge to each vertex_neighbors entry (same layout)

  int num_edges() const { return static_cast<int>(edges.size()); }
  bool is_boundary_edge(int e) const { return edge_faces.row_size(e) == 1; }
  bool is_manifold_edge(int e) const { return edge_faces.row_size(e) <= 2; }
  //! The edge between vertices a and b, or -1.
  int find_edge(int a, int b) const;
  //! The vertex at the other end of edge e from v.
  int other_vertex(int e, int v) const { return edges[e][0] == v ? edges[e][1] : edges[e][0]; }
};

//! Builds all connectivity of `mesh`. O(#V + #F) time.
Topology build_topology(const Mesh& mesh);

//! The edge of a face corner: from face[corner] to face[(corner + 1) % 3], keyed by its ends.
struct HalfEdgeKey {
  int lo, hi;  //!< the smaller and the larger end
  int face, corner;
};

//! The corner edges of every face ordered by (lo, hi) and, within one edge, by (face, corner):
//! the half-edges of an edge are adjacent, in the order build_topology numbers the edges. Linear
//! time.
std::vector<HalfEdgeKey> sorted_half_edges(const Mesh& mesh);
//! The same for the faces listed (indices into mesh.faces), within one edge in their list order.
std::vector<HalfEdgeKey> sorted_half_edges(const Mesh& mesh, std::span<const int> faces);

//! The vertices in breadth-first order over vertex_neighbors, each component from its lowest
//! vertex (`order`: position → vertex; `rank`: vertex → position). Work that walks rings in that
//! order touches memory close together, whatever order the input lists its vertices in.
void breadth_first_vertex_order(const Topology& topology, int num_vertices, std::vector<int>& order,
                                std::vector<int>& rank);

//! The boundary as closed loops of vertex indices, each loop following the orientation of its
//! faces (a face's boundary edge a→b gives a then b). A vertex where two loops touch appears in
//! both. Non-manifold edges are not boundary edges.
std::vector<std::vector<int>> boundary_loops(const Mesh& mesh, const Topology& topology);
//! The loops boundary_loops() makes of the boundary half-edges `half_edges` (a→b each, listed by
//! face and then corner) of a mesh with `num_vertices` vertices, for callers that know them
//! without a topology.
std::vector<std::vector<int>> chain_boundary_loops(int num_vertices, std::span<const std::array<int, 2>> half_edges);

//! Faces connected through shared vertices get the same label 0..count-1; labels are numbered in
//! order of their lowest face index.
struct ComponentLabels {
  std::vector<int> face_component;  //!< #F
  int count = 0;
};
ComponentLabels connected_components(const Mesh& mesh);

//! Topological figures of one connected component.
struct ComponentInfo {
  int vertices = 0;  //!< referenced vertices
  int edges = 0;
  int faces = 0;
  int boundary_loops = 0;
  int euler_characteristic = 0;  //!< V - E + F
  int genus = 0;                 //!< (2 - chi - boundary_loops) / 2, for orientable manifolds
  bool closed() const { return boundary_loops == 0; }
};
//! One entry per component of connected_components(mesh), in label order.
std::vector<ComponentInfo> component_info(const Mesh& mesh);
//! The same from `topology` = build_topology(mesh) and `labels` = connected_components(mesh),
//! which callers that hold them pass instead of having them rebuilt: every edge, referenced vertex
//! and boundary loop lies in one component, so counting them per label gives each component's
//! figures. O(#V + #F).
std::vector<ComponentInfo> component_info(const Mesh& mesh, const Topology& topology, const ComponentLabels& labels);

//! V - E + F over the referenced vertices of the whole mesh.
int euler_characteristic(const Mesh& mesh);

//! What a chart must be, checked in one place for segmenters and parameterizers alike: a
//! topological disk is non-empty, has manifold edges only, is consistently oriented, connected,
//! has chi = 1 and one boundary loop of at least 3 vertices that visits each vertex once (a
//! boundary touching itself pinches the disk). Returns what is violated first ("is not a disk:
//! ...", to follow a name), or an empty string for a disk; `loop` (optional) gets the boundary
//! loop in the orientation of the faces.
std::string disk_defect(const Mesh& mesh, const Topology& topology, std::vector<int>* loop = nullptr);
//! disk_defect(mesh, build_topology(mesh)).empty().
bool is_topological_disk(const Mesh& mesh);

//! A submesh made of some faces of a mesh, with the maps back to the original indices.
struct Submesh {
  Mesh mesh;
  std::vector<int> vertex_source;  //!< #V of the submesh: vertex index in the original mesh
  std::vector<int> face_source;    //!< #F of the submesh: face index in the original mesh
};
//! The faces listed (in that order) and the vertices they reference, renumbered compactly.
Submesh extract_submesh(const Mesh& mesh, std::span<const int> faces);

}  // namespace fa
