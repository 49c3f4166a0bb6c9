#pragma once
// The façade's arrays as the project's types (internal to api/), checked so that arrays and files
// fail with the same messages: what validation checks on any soup (index range, NaN/Inf, no faces)
// is left to it.

#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/mesh_io.hpp"
#include "featureatlas/featureatlas.hpp"

namespace fa::api {

//! The mesh's polygons as a soup named mesh.name. \throw InputError when the arrays' sizes do not
//! fit (positions not 3 per vertex, face_sizes not adding up, a face of fewer than 3 corners).
PolygonSoup soup_of(const MeshInput& mesh);

//! A UV layout as the metrics take it.
struct Layout {
  Mesh mesh;
  std::vector<Vec2> uv;
  std::vector<Face> uv_faces;
  std::vector<int> chart;  //!< #T: all 0 when the input gives none
};
//! \throw InputError starting with `caller` when the arrays do not fit together or an index is
//! out of range.
Layout layout_of(const LayoutInput& layout, const std::string& caller);

//! #V·3 numbers from positions, #T·3 from faces.
std::vector<double> flat(const std::vector<Vec3>& points);
std::vector<int> flat(const std::vector<Face>& faces);

}  // namespace fa::api
