#pragma once
// Orthographic z-buffered views of a mesh, for the image-based error of §6.1 and for pictures.
// A view stores, per pixel, the face seen there and the barycentric coordinates of the point hit,
// so that any signal (the exact one, a texture lookup, a chart colour) can be shaded afterwards
// from one rasterization.

#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! The unit directions to the 20 vertices of a regular dodecahedron centred at the origin:
//! (±1, ±1, ±1), (0, ±1/φ, ±φ), (±1/φ, ±φ, 0), (±φ, 0, ±1/φ), normalized.
std::vector<Vec3> dodecahedron_directions();

//! `count` view directions: the dodecahedron's 20 for count = 20, otherwise a Fibonacci spiral
//! of `count` nearly evenly spaced directions on the sphere.
std::vector<Vec3> view_directions(int count);

//! An orthographic camera looking at the bounding sphere of a mesh from `direction`.
struct OrthographicCamera {
  Vec3 centre = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();  //!< from the centre towards the camera
  Vec3 right = Vec3::UnitX(), up = Vec3::UnitY();
  double radius = 1.0;  //!< half the width of the view in model units
  int size = 512;       //!< pixels per side

  //! Looking from `direction` at the sphere around the bounding box of `mesh` (5% margin).
  static OrthographicCamera looking_at(const Mesh& mesh, const Vec3& direction, int size);
  //! Pixel coordinates (x right, y up, in [0, size]) and depth (larger is nearer the camera).
  Vec3 project(const Vec3& p) const;
  double pixel_size() const { return 2.0 * radius / size; }
};

//! Per pixel: the face seen (or -1) and the barycentric coordinates of the point seen on it.
struct ViewBuffer {
  OrthographicCamera camera;
  std::vector<int> face;          //!< size^2, row-major from the bottom row
  std::vector<double> depth;      //!< size^2
  std::vector<Vec3> barycentric;  //!< size^2
};

//! Z-buffered rasterization of every face (no back-face culling, so open surfaces show both
//! sides); of two faces at the same depth the lower index wins, which makes it deterministic.
ViewBuffer render_view(const Mesh& mesh, const OrthographicCamera& camera);

}  // namespace fa
