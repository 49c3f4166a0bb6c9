#pragma once
// A coarse stand-in for a large surface, for the quantities that are global and smooth (geodesic
// distance fields, AGD): the mesh decimated by quadric-error half-edge collapses (Garland & Heckbert
// 1997; the link condition kept, no face turned over; on flat arrays, as OpenMesh's Decimater took
// about 25 us per collapse here, bench/README.md session 12), and every fine vertex
// carried onto one proxy triangle by barycentric weights. A collapse keeps the surviving vertex
// where it is, so each removed vertex is followed along its chain of collapses to the proxy vertex
// it ended in and projected onto the nearest triangle around that vertex: a field on the proxy
// vertices is then a field on the fine ones by linear interpolation. Cost: O(#F log #F) for the
// collapses, O(#V · valence) for the carriers; the proxy mesh and 24 bytes per fine vertex are kept.

#include <array>
#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

//! Where a fine vertex lies on the proxy: `weight[j]` of proxy vertex `corner[j]`, the weights
//! non-negative and summing to 1. An isolated fine vertex (no incident face) has corners -1.
struct ProxyCarrier {
  std::array<int, 3> corner{-1, -1, -1};
  std::array<float, 3> weight{0.0f, 0.0f, 0.0f};
  //! The corner of largest weight (the first on ties): the proxy vertex standing for this one.
  int nearest() const;
};

struct DecimatedProxy {
  Mesh mesh;                           //!< the proxy: the surviving vertices and their faces
  std::vector<ProxyCarrier> carriers;  //!< #V of the fine mesh
  std::vector<int> fine_vertex;        //!< #V of the proxy: the fine vertex each one is
};

//! Decimates `mesh` (an oriented manifold, closed or with boundary) to about `target_faces` faces
//! and carries its vertices onto the result. Deterministic (the collapses run serially in
//! priority order). A mesh with no more faces than the target is returned as it is, every vertex
//! its own carrier. \throw InputError if `mesh` is not an oriented manifold or target_faces < 4.
DecimatedProxy decimate_proxy(const Mesh& mesh, int target_faces);
//! The same where the mesh's connectivity is built already.
DecimatedProxy decimate_proxy(const Mesh& mesh, const Topology& topology, int target_faces);

}  // namespace fa
