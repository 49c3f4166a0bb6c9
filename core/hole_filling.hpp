#pragma once
// Closing a hole with flagged filler (scaffold) triangles, as in §3.3 of Zhang et al. 2005: a
// new vertex at the centroid of the boundary, a fan to the boundary vertices, the fan subdivided
// (1→4 inside, 1→3 on faces along the boundary, so the boundary edges are never split and the
// surrounding input faces stay as they are), then Laplacian smoothing of the new vertices.

#include <span>
#include <vector>

#include "core/chart.hpp"

namespace fa {

struct HoleFillingOptions {
  int subdivisions = 2;            //!< subdivision rounds of the fan (the paper: twice)
  int smoothing_iterations = 20;   //!< uniform Laplacian (Jacobi) passes over the new vertices
};

//! What one filling added to the mesh.
struct FilledHole {
  std::vector<int> boundary;      //!< the loop that was filled
  std::vector<int> new_vertices;  //!< vertex_source -1
  std::vector<int> new_faces;     //!< face_source -1 (filler)
};

//! Fills the hole bounded by `loop`, a simple boundary loop in the orientation boundary_loops()
//! returns (a face's boundary edge a→b lists a then b). The filler faces are oriented
//! consistently with the surface. \throw TopologyError when the loop has fewer than 3 vertices
//! or repeats a vertex.
FilledHole fill_hole(TrackedMesh& mesh, std::span<const int> loop, const HoleFillingOptions& options = {});

}  // namespace fa
