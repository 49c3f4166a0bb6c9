#pragma once
// Fast marching on triangle meshes (Kimmel & Sethian 1998, "Computing geodesic paths on
// manifolds"): a Dijkstra-like front propagation where each vertex takes the smallest value that
// a planar wave through two already accepted vertices of a triangle gives it.
//
// The update unfolds the triangle into the plane and places the virtual point source that lies at
// the accepted distances from both known vertices; the new value is its distance to the updated
// vertex if the ray from it crosses the opposite edge, else the shorter of the two edge paths.
// (This is Kimmel & Sethian's planar update written as a point source instead of a plane wave:
// it is exact on flat meshes.) An obtuse angle at the updated vertex breaks the causality of the
// update, so, as in Kimmel & Sethian §4, such a corner is split: the triangles across the
// opposite edge are unfolded into its plane until a vertex falls into the section of directions
// that make acute angles with both edges, and that vertex is used as a virtual third vertex (two
// acute virtual triangles replace the obtuse one). All of this is precomputed once per mesh.

#include <span>
#include <vector>

#include "core/geodesic_solver.hpp"
#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

class FastMarchingSolver : public GeodesicSolver {
 public:
  //! Precomputes the update triangles of every vertex (with the virtual splits of obtuse
  //! corners) and the reverse dependencies. O(#F) time and memory; `mesh` may go away afterwards.
  explicit FastMarchingSolver(const Mesh& mesh);
  FastMarchingSolver(const Mesh& mesh, const Topology& topology);

  std::vector<double> distances(std::span<const int> sources) const override;
  //! Marches only while the new distance is smaller than `nearest` (a front never needs to
  //! enter the region of an earlier source), so a farthest-point sampling of K points costs about
  //! log K full marches instead of K.
  void lower_distances(int source, std::vector<double>& nearest,
                       std::vector<int>& nearest_source) const override;
  int num_vertices() const override { return static_cast<int>(isolated_.size()); }

  //! One way a vertex, once accepted ("known"), updates a neighbour ("target"): through the
  //! (possibly virtual) triangle (target, known, other), laid out in the plane with target at the
  //! origin, known at (length_known, 0) and other above the x axis. Each triangle is stored twice,
  //! once under each of its two known vertices, so accepting a vertex touches only its own list.
  //! The planar update needs the triangle only as the length of the edge known-other and the
  //! target's coordinates in that edge's frame, so those are what is stored (a square root and two
  //! divisions per update fewer).
  struct Propagation {
    int target = -1, other = -1;
    double length_known = 0.0;
    double edge_length = 0.0;  //!< |known other|; 0 for a degenerate triangle (edges only)
    //! The target in the frame of edge known→other: along it from known, and (< 0) across it
    //! away from the side where the virtual source lies.
    double target_along = 0.0, target_across = 0.0;
  };


  //! Number of obtuse corners that could not be split (the unfolding hit a boundary or a
  //! non-manifold edge, or found no vertex in the section within its step limit); they use the
  //! obtuse triangle as it is.
  int unsplit_obtuse_corners() const { return unsplit_obtuse_corners_; }

 private:
  void march(std::span<const int> sources, std::vector<double>& distance,
             const std::vector<double>* bound) const;

  // Propagations and the march use internal vertex numbers (breadth-first order).
  std::vector<int> internal_index_;       //!< #V: input vertex -> internal number
  std::vector<int> vertex_order_;         //!< #V: internal number -> input vertex
  std::vector<int> propagation_offsets_;  //!< #V + 1: the propagations of internal vertex v
  std::vector<Propagation> propagations_;
  std::vector<char> isolated_;  //!< #V: no incident face
  int unsplit_obtuse_corners_ = 0;
};

//! Distances from `sources` to every vertex of `mesh` by fast marching (one-off; build a
//! FastMarchingSolver to query many sources on one mesh). \throw InputError as
//! GeodesicSolver::distances.
std::vector<double> fast_marching_distances(const Mesh& mesh, std::span<const int> sources);

}  // namespace fa
