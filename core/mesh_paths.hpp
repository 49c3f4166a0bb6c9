#pragma once
// Shortest paths along mesh edges (Dijkstra with Euclidean edge lengths): multi-source, optionally
// restricted to some faces and/or vertices. The building block for embedded Reeb graph arcs, cut
// cycles and region paths.

#include <span>
#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

struct EdgePathOptions {
  //! #F flags and #E flags (Topology edge order); with both empty every edge may be walked,
  //! otherwise only an edge that is flagged itself or has a flagged face.
  std::span<const char> allowed_faces;
  std::span<const char> allowed_edges;
  //! #V flags, or empty for all vertices: a path may only pass through allowed vertices (the
  //! sources are always allowed).
  std::span<const char> allowed_vertices;
  //! #V flags, or empty: vertices a path may end at but not pass through (never expanded).
  std::span<const char> terminal_vertices;
  //! Vertices at which to stop: the search ends once the first of them is settled (empty: run
  //! until every reachable vertex is settled).
  std::span<const int> targets;
  //! Vertices whose paths are wanted, or empty: the search ends once all of them are settled
  //! (their paths are final then; the distances of vertices not settled yet may be too long).
  std::span<const int> wanted;
};

//! Distances from the nearest source and the tree that realises them.
struct EdgePaths {
  std::vector<double> distance;  //!< #V, +inf where unreached
  std::vector<int> predecessor;  //!< #V, the previous vertex on the path, -1 at sources and unreached
  int reached_target = -1;       //!< the first target settled, -1 if none (or no targets given)
};

//! Dijkstra from every vertex of `sources` at once (distance 0 each).
//! \throw InputError when a source is not a vertex of `mesh`.
EdgePaths shortest_edge_paths(const Mesh& mesh, const Topology& topology, std::span<const int> sources,
                              const EdgePathOptions& options = {});

//! The vertex sequence from the source that reaches `target` to `target` (both included), or
//! empty when `target` was not reached.
std::vector<int> extract_edge_path(const EdgePaths& paths, int target);

//! The shortest edge path from `from` to `to` (both included), empty when there is none.
std::vector<int> shortest_edge_path(const Mesh& mesh, const Topology& topology, int from, int to,
                                    EdgePathOptions options = {});

//! Sum of the Euclidean edge lengths along a vertex sequence; `closed` adds the closing edge.
double polyline_length(const Mesh& mesh, std::span<const int> vertices, bool closed);

}  // namespace fa
