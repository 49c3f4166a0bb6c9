#pragma once
// The embedded Reeb graph of §3.2 of Zhang et al. 2005: region growing over triangles in
// increasing f(T) = min of f at its vertices, from a global minimum of each connected component,
// tracking the boundary loops of the visited region exactly, with the α filter of eq. 8.
//
// Loop bookkeeping: the visited region is a closed set of triangles, so where its front touches
// itself at a single vertex the two passages of the front through that vertex are joined there.
// Concretely a boundary loop continues at a vertex through the unvisited faces (one passage per
// fan of unvisited faces around the vertex). With this rule every added triangle is exactly one of
// the five kinds: it shares 3 edges with the region (maximum: a 3-edge loop vanishes), 2 edges
// (regular), or 1 edge and its third vertex is either untouched (regular) or already on the front
// (a saddle: the loop through the shared edge and the loop passing the third vertex's fan are the
// same loop → splitting saddle, different loops → merging saddle). So eq. 7 holds exactly on
// every closed oriented manifold: N_ms = genus and N_max - N_ss + N_ms + N_min = 2 per component.

#include <span>
#include <string_view>
#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

enum class CriticalKind { Regular, Minimum, Maximum, SplittingSaddle, MergingSaddle };
std::string_view critical_kind_name(CriticalKind kind);  //!< "regular", "minimum", "maximum", ...

struct ReebGraphOptions {
  //! Eq. 8: when the next triangle t would split a boundary loop, the smallest-value triangle t'
  //! that splits none is added instead if f(t') < alpha f(t). 1 disables the filter. Assumes
  //! f > 0 (AGD is normalised to a minimum of 1). The paper uses 1.1.
  double alpha = 1.1;
  //! Compute the shortest edge path of every arc (inside its two triangles and its region).
  bool embed_paths = true;
};

//! A critical triangle.
struct ReebNode {
  int face = -1;
  CriticalKind kind = CriticalKind::Regular;
  Vec3 position = Vec3::Zero();  //!< centre of the triangle
  int visit = -1;                //!< when it was added (index into ReebGraph::visit_order)
  int component = -1;            //!< connected component (connected_components order)
  std::vector<int> in_arcs;      //!< arcs from parents: one, or two at a merging saddle, none at a minimum
  std::vector<int> out_arcs;     //!< arcs to children
};

//! The swept cylinder between a parent and a child critical triangle.
struct ReebArc {
  int parent = -1, child = -1;  //!< node indices
  std::vector<int> faces;       //!< the regular triangles of the region, in visiting order
  std::vector<int> start_front; //!< the loop (closed vertex sequence) the region grew from, at the parent
  //! Shortest edge path from a vertex of the parent triangle to a vertex of the child's, along
  //! edges of the two triangles and the region (vertex indices).
  std::vector<int> path;
  double length = 0.0;
  //! False when the region alone does not connect the two triangles: the path may then also use
  //! the edges of start_front, which always connects them within the same cylinder. This is
  //! common (a third of the arcs on the shared meshes): in the discrete growth a loop does not
  //! sweep forward as a whole; it grows where f is lowest and ends at the child wherever it first
  //! touches itself or another loop, often on a stretch of its starting front that no triangle of
  //! the region has touched yet (the continuous picture of §3.2, a full cylinder from A to B,
  //! holds only for the closure: the region together with its starting front).
  bool path_in_region = true;
};

struct ReebGraph {
  std::vector<ReebNode> nodes;  //!< in visiting order
  std::vector<ReebArc> arcs;
  std::vector<int> visit_order;          //!< #F faces in the order they were added
  std::vector<CriticalKind> face_kind;   //!< #F
  std::vector<int> face_arc;             //!< #F the arc of a regular face, -1 for critical faces
  int filtered_splits = 0;               //!< times eq. 8 replaced a splitting triangle

  int count(CriticalKind kind) const;
  int count(CriticalKind kind, int component) const;
};

//! Builds the embedded Reeb graph of `values` (#V, e.g. AGD) on `mesh`, which must be a closed
//! oriented manifold (every component). Deterministic: ties are broken by face index.
//! \throw InputError when values has the wrong size or is not finite; TopologyError naming the
//! component when it is not a closed oriented manifold, or when its loops come out inconsistent.
ReebGraph build_reeb_graph(const Mesh& mesh, std::span<const double> values, const ReebGraphOptions& options = {});
//! The same with `topology` = build_topology(mesh), for callers that hold it (genus reduction
//! builds one graph per handle).
ReebGraph build_reeb_graph(const Mesh& mesh, const Topology& topology, std::span<const double> values,
                           const ReebGraphOptions& options = {});

}  // namespace fa
