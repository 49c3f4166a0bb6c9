#pragma once
// How much seam an atlas has: the mesh edges along which the texture is discontinuous. An edge is
// a seam when two of its faces give one of its vertices different texture coordinates (a chart
// border, or a cut inside one chart such as a linear ellipsoid's). The length is reported over
// sqrt(surface area), so that it does not depend on the model's scale or units.

#include <vector>

#include <nlohmann/json.hpp>

#include "core/mesh.hpp"

namespace fa {

struct SeamStats {
  int edges = 0;              //!< seam edges
  double length = 0.0;        //!< their total 3D length
  double relative_length = 0.0;  //!< length / sqrt(surface area of the mesh); 0 for zero area
  nlohmann::json to_json() const;
};

//! The seams of an atlas over `mesh` (#F faces) whose face f has texture corners `uv_faces[f]`
//! (indices into any uv array, corner k for mesh.faces[f][k]). Boundary edges of the mesh are not
//! seams. O(#F).
SeamStats measure_seams(const Mesh& mesh, const std::vector<Face>& uv_faces);

}  // namespace fa
