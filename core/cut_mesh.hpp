#pragma once
// Cutting a surface open along mesh edges. Around every vertex touched by the cut, the incident
// faces fall into wedges separated by cut edges (and by edges already on the boundary); each
// wedge gets its own copy of the vertex. So a closed simple cycle becomes two boundary loops, and
// a path through the interior becomes one slit whose two endpoints stay single vertices.

#include <array>
#include <span>
#include <vector>

#include "core/chart.hpp"
#include "core/topology.hpp"

namespace fa {

struct CutResult {
  TrackedMesh mesh;                //!< the cut surface: same faces (re-indexed corners), more vertices
  std::vector<int> parent_vertex;  //!< #V of the result: the vertex of the mesh before the cut
};

//! Cuts along the listed undirected edges (vertex pairs, each an edge of the mesh).
//! \throw InputError when a pair is not an edge; TopologyError when a cut edge is non-manifold.
CutResult cut_along_edges(const TrackedMesh& mesh, std::span<const std::array<int, 2>> edges);
//! The same with `topology` = build_topology(mesh.mesh), for callers that hold it already (the
//! segmenters cut surfaces of 10^4-10^5 faces many times; each rebuild is a pass over all of them).
CutResult cut_along_edges(const TrackedMesh& mesh, const Topology& topology,
                          std::span<const std::array<int, 2>> edges);

//! Cuts along a simple closed cycle of vertices (consecutive ones adjacent, the last adjacent to
//! the first, no vertex twice). \throw InputError when the cycle is not a simple edge cycle.
CutResult cut_along_cycle(const TrackedMesh& mesh, std::span<const int> cycle);
//! The same with `topology` = build_topology(mesh.mesh).
CutResult cut_along_cycle(const TrackedMesh& mesh, const Topology& topology, std::span<const int> cycle);

//! The boundary loops, as boundary_loops() gives them, of `side` = extract_tracked_submesh(cut,
//! side_faces), where `cut` is a closed manifold surface cut along the edges flagged in
//! `cut_edges` (#E of `topology`, the surface's topology before the cut) and side_faces are
//! surface faces. Without building the side's topology: on a closed manifold the side's boundary
//! half-edges are exactly its faces' corners on cut edges (feature identification cuts a body of
//! 10^5 faces in two some 50 times).
std::vector<std::vector<int>> cut_side_boundary_loops(const Mesh& side, std::span<const int> side_faces,
                                                      const Topology& topology, const std::vector<char>& cut_edges);

//! Cuts along a simple open edge path (no vertex twice). Interior endpoints are not duplicated.
//! \throw InputError when the path is not a simple edge path.
CutResult cut_along_path(const TrackedMesh& mesh, std::span<const int> path);

}  // namespace fa
