#pragma once
// Turning what a file holds into a surface every stage can work on: checks that make a file
// unusable (errors), and repairs of defects the pipeline can live with once they are fixed
// (reported, or errors with `strict`).
//
// Errors (InputError naming the file, always): no faces; a NaN or infinite coordinate; a face
// index out of range.
// Repairs (warnings; errors with `strict`):
//  - face records the parser could not use (a float where an index belongs, fewer than three
//    distinct vertices): skipped, listed;
//  - zero-length edges (two vertices with the same position joined by an edge): collapsed, the
//    ends welded into one vertex, where the surface stays a manifold (link condition), so that the
//    edge's zero-area faces vanish without leaving a slit; counted;
//  - faces with a repeated vertex index, zero-area faces, duplicate faces (same vertex set in
//    any order; the first is kept): left out of the surface, listed by input face, and kept aside
//    (ValidatedMesh::dropped_faces) so that the output can still hold every input face;
//  - non-manifold edges (more than two faces) and vertices (more than one fan of faces): the
//    surface is split so that every edge has at most two faces and every vertex one fan; on an
//    edge with more than two faces one pair of faces stays joined and the other faces are cut
//    loose along their edges;
//  - inconsistent orientation: faces are flipped so that each component is consistently oriented
//    (the orientation of most of its faces wins); a non-orientable component (a Moebius strip)
//    is cut open along the edges where the orientation conflicts, and reported as such.
// Unreferenced vertices are dropped and counted (not a defect). Every triangle of every readable
// input face is either in the result exactly once or in its dropped_faces; positions are never
// changed (a collapse welds equal positions).

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mesh.hpp"
#include "core/mesh_io.hpp"
#include "core/repair_report.hpp"

namespace fa {

struct ValidationOptions {
  bool strict = false;  //!< repairable defects are errors
  //! A triangle whose area is at most this times the squared bounding-box diagonal is a zero-area
  //! face (1e-14: rounding noise of coordinates stored with ~7 significant digits is far above).
  double zero_area_tolerance = 1e-14;
};

//! A triangle that validation left out of the surface, kept so that an output can hold it anyway.
struct DroppedFace {
  enum class Reason { repeated_index, zero_area, duplicate };
  Reason reason = Reason::zero_area;
  int record = -1;  //!< the input face record it comes from
  //! Its corners in the input's winding, by vertex of the file as vertex_source numbers them
  //! (the ends of a collapsed zero-length edge are one vertex).
  Face vertices{};
  std::array<Vec3, 3> positions = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  //!< of `vertices`, as read
  //! A duplicate: the face of ValidatedMesh::mesh with the same vertex set; -1 otherwise (and for
  //! a duplicate of a face that was dropped itself).
  int twin = -1;
  //! Where it belongs in input order: after this many faces of ValidatedMesh::mesh.
  int kept_faces_before = 0;
};

//! A checked and repaired triangle mesh with the maps back to the file.
struct ValidatedMesh {
  Mesh mesh;
  std::vector<int> face_source;    //!< #F: the input face record each triangle comes from
  std::vector<int> vertex_source;  //!< #V: the vertex of the file (after STL welding) it copies
  //! The triangles left out of `mesh`, in input order; `mesh` and these together are every
  //! triangle of every readable face record, in the file's order.
  std::vector<DroppedFace> dropped_faces;
  RepairReport report;
};

//! Checks, triangulates and repairs `soup` (see the top of this file).
//! \throw InputError naming soup.path and the problem.
ValidatedMesh validate_and_repair(const PolygonSoup& soup, const ValidationOptions& options = {});

//! read_polygon_soup + validate_and_repair.
ValidatedMesh load_mesh(const std::string& path, const ValidationOptions& options = {});

}  // namespace fa
