#pragma once
// Region growing that keeps every region a topological disk: the geodesic Voronoi regions of §3.5
// (flat ellipsoid: two points; sphere: the two C-curves of the baseball) are grown face by face in
// increasing distance from their sites, and a face joins a region only when the region stays a
// disk (it shares exactly one edge with the region and its third vertex is new to it, or it fills
// a notch of two edges). Faces that no region can take without losing its disk shape start regions
// of their own, so the result is a set of disks by construction.

#include <span>
#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

struct DiskRegions {
  std::vector<int> face_region;  //!< #F: region of every face, 0 .. count-1
  int count = 0;
  //! Regions beyond the seeded ones: faces that the seeded regions could not take as disks.
  int extra_regions = 0;
};

//! Grows one region per seed face, region r in increasing order of its vertex distance field
//! `distances[r]` (#V each; a face's key is the mean over its corners), all regions at once so that
//! each face goes to the region that reaches it first (the nearest site, as in a Voronoi diagram).
//! Leftover faces are grown into extra regions, ordered by distance from their first face.
//! \pre `mesh` is an edge-manifold surface; seed_faces.size() == distances.size(), seeds distinct.
DiskRegions grow_disk_regions(const Mesh& mesh, const Topology& topology, std::span<const int> seed_faces,
                              const std::vector<std::vector<double>>& distances);

}  // namespace fa
