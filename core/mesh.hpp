#pragma once
// The triangle mesh every stage works on: flat index arrays, no handles. Connectivity lives in
// Topology (topology.hpp) and is built on demand, so a Mesh is cheap to copy and to edit.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fa {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Face = std::array<int, 3>;  //!< vertex indices, counter-clockwise seen from outside

//! The corner (0, 1 or 2) of `f` at vertex v, which must be one of its corners.
inline int corner_of(const Face& f, int v) { return f[0] == v ? 0 : (f[1] == v ? 1 : 2); }

struct Mesh {
  std::vector<Vec3> positions;  //!< #V vertex positions
  std::vector<Face> faces;      //!< #F triangles

  int num_vertices() const { return static_cast<int>(positions.size()); }
  int num_faces() const { return static_cast<int>(faces.size()); }
};

struct BoundingBox {
  Vec3 min = Vec3::Constant(0.0);
  Vec3 max = Vec3::Constant(0.0);
  Vec3 extent() const { return max - min; }
  double diagonal() const { return extent().norm(); }
  double largest_side() const { return extent().maxCoeff(); }
};

//! Area of face f.
double face_area(const Mesh& mesh, int f);
//! Unit normal of face f (zero for a degenerate face).
Vec3 face_normal(const Mesh& mesh, int f);
//! Sum of all face areas.
double surface_area(const Mesh& mesh);
//! Signed enclosed volume (divergence theorem); positive when a closed mesh faces outward.
double signed_volume(const Mesh& mesh);
//! Per-vertex area: one third of the area of every incident face (#V).
std::vector<double> vertex_areas(const Mesh& mesh);
//! Axis-aligned bounding box of the referenced and unreferenced vertices alike.
BoundingBox bounding_box(const Mesh& mesh);

}  // namespace fa
