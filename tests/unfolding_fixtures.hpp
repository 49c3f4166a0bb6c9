#pragma once
// Charts with known unfoldings for the unfolding tests and benchmarks: developable patches (two
// cube faces as in the paper's Fig. 12, a cut cylinder, a cut cone) and a curved patch with a hole
// that filler faces close, as segmentation leaves it.

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "metrics/register.hpp"
#include "solvers/unfold/unfolding_domain.hpp"

namespace fa::fixtures {

// The first connected component of a shared mesh as loaded, or nothing without the shared meshes.
inline std::optional<Submesh> first_component_of_shared_mesh(const std::string& file) {
  const std::filesystem::path path = std::filesystem::path(FEATUREATLAS_SHARED_MESHES_DIR) / file;
  if (!std::filesystem::exists(path)) return std::nullopt;
  const ValidatedMesh loaded = load_mesh(path.string());
  const ComponentLabels components = connected_components(loaded.mesh);
  std::vector<int> faces;
  for (int f = 0; f < loaded.mesh.num_faces(); ++f)
    if (components.face_component[f] == 0) faces.push_back(f);
  return extract_submesh(loaded.mesh, faces);
}

inline Chart chart_of(const Mesh& mesh) {
  Chart chart;
  static_cast<TrackedMesh&>(chart) = TrackedMesh::from_input(mesh);
  return chart;
}

// Two adjacent faces of a cube (paper Fig. 12): developable, but not with a convex boundary.
inline Mesh two_cube_faces(int n) {
  const Mesh cube = shapes::cube(n);
  std::vector<int> faces;
  for (int f = 0; f < cube.num_faces(); ++f) {
    Vec3 centroid = Vec3::Zero();
    for (int v : cube.faces[f]) centroid += cube.positions[v] / 3.0;
    if (centroid.x() > 0.999 || centroid.y() > 0.999) faces.push_back(f);
  }
  return extract_submesh(cube, faces).mesh;
}

// A cylinder (radius 1, height 2) cut open along a vertical line: the seam's vertices are doubled.
inline Mesh cut_cylinder(int around, int up) {
  Mesh mesh = shapes::grid(around, up, 2.0 * std::numbers::pi, 2.0);
  for (Vec3& p : mesh.positions) p = Vec3(std::cos(p.x()), std::sin(p.x()), p.y());
  return mesh;
}

// A cone (base radius 1, height 1.5) cut open along a line from the apex to the base.
inline Mesh cut_cone(int around, int rings) {
  Mesh mesh;
  mesh.positions.emplace_back(0.0, 0.0, 1.5);
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s <= around; ++s) {
      const double t = static_cast<double>(r) / rings, angle = 2.0 * std::numbers::pi * s / around;
      mesh.positions.emplace_back(t * std::cos(angle), t * std::sin(angle), 1.5 * (1.0 - t));
    }
  auto index = [&](int r, int s) { return 1 + (r - 1) * (around + 1) + s; };
  for (int s = 0; s < around; ++s) mesh.faces.push_back({0, index(1, s), index(1, s + 1)});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < around; ++s) {
      mesh.faces.push_back({index(r, s), index(r + 1, s), index(r + 1, s + 1)});
      mesh.faces.push_back({index(r, s), index(r + 1, s + 1), index(r, s + 1)});
    }
  return mesh;
}

// A finger: a hemisphere of radius 1 on an open cylinder of length `length`, from a disk of
// `rings` × `segments` mapped by arc length from the tip. Floater's map (the rim on the circle)
// compresses the tip by about e^-length, as segmentation's protrusions are.
inline Chart finger(int rings, int segments, double length) {
  Mesh mesh = shapes::disk(rings, segments, 1.0);
  const double total = 0.5 * std::numbers::pi + length;
  for (Vec3& p : mesh.positions) {
    const double s = p.head<2>().norm() * total, theta = std::atan2(p.y(), p.x());
    const double radius = s < 0.5 * std::numbers::pi ? std::sin(s) : 1.0;
    const double z = s < 0.5 * std::numbers::pi ? std::cos(s) : 0.5 * std::numbers::pi - s;
    p = Vec3(radius * std::cos(theta), radius * std::sin(theta), z);
  }
  return chart_of(mesh);
}

// A curved patch with a hole filled by filler faces (face_source = -1), as segmentation leaves it.
//! `n` by `n` quads (2n² faces) over [0,2]², a filled hole near (1.2, 0.9).
inline Chart wavy_patch_with_filled_hole(int n = 24) {
  Mesh mesh = shapes::grid(n, n, 2.0, 2.0);
  for (Vec3& p : mesh.positions) p.z() = 0.5 * std::sin(2.0 * p.x()) * std::sin(1.5 * p.y()) + 0.3 * p.x() * p.x();
  Chart chart = chart_of(mesh);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Vec3 centroid = Vec3::Zero();
    for (int v : mesh.faces[f]) centroid += mesh.positions[v] / 3.0;
    if ((centroid.head<2>() - Eigen::Vector2d(1.2, 0.9)).norm() < 0.35) chart.face_source[f] = -1;
  }
  return chart;
}

// The registered Green-Lagrange metric, as the configuration names it.
inline std::unique_ptr<StretchMetric> green_lagrange() {
  register_metrics();
  return StretchMetricRegistry::instance().create(YAML::Node("green-lagrange"), "metric");
}

// A flat unit square of 20 × 20 cells mapped to itself.
inline UnfoldingDomain unit_square_to_itself() {
  const Mesh square = shapes::grid(20, 20, 1.0, 1.0);
  std::vector<Vec2> identity;
  for (const Vec3& p : square.positions) identity.push_back(p.head<2>());
  return make_unfolding_domain(chart_of(square), identity, ScaffoldOptions{}, "square");
}

// The vertex at the square's centre (−1 if there is none).
inline int centre_of_square(const UnfoldingDomain& domain) {
  for (int v = 0; v < domain.num_chart_vertices; ++v)
    if ((domain.positions[v].head<2>() - Vec2(0.5, 0.5)).norm() < 1e-9) return v;
  return -1;
}

}  // namespace fa::fixtures
