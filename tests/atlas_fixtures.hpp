#pragma once
// Atlases with a known structure, for the image-error and picture tests and the benchmarks.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "apps/pipeline/pipeline.hpp"
#include "core/chart.hpp"
#include "core/mesh.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "solvers/pack/grid_packer.hpp"

namespace fa::fixtures {

//! A latitude-longitude atlas of a uv_sphere with one uv per face corner: u = longitude / 2π
//! (faces across the seam continue past 1, then u is shrunk back into [0,1]), v = colatitude / π.
inline void latitude_longitude_atlas(const Mesh& sphere, std::vector<Vec2>& uv, std::vector<Face>& uv_faces) {
  uv.clear();
  uv_faces.clear();
  for (const Face& face : sphere.faces) {
    double u[3], v[3];
    bool pole[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = sphere.positions[face[k]];
      pole[k] = std::hypot(p.x(), p.y()) < 1e-9;
      u[k] = std::atan2(p.y(), p.x()) / (2.0 * std::numbers::pi) + 0.5;
      v[k] = std::acos(std::clamp(p.z(), -1.0, 1.0)) / std::numbers::pi;
    }
    double lo = 2.0, hi = -1.0;
    for (int k = 0; k < 3; ++k)
      if (!pole[k]) lo = std::min(lo, u[k]), hi = std::max(hi, u[k]);
    for (int k = 0; k < 3; ++k)
      if (!pole[k] && hi - lo > 0.5 && u[k] < 0.5) u[k] += 1.0;
    double others = 0.0;
    int count = 0;
    for (int k = 0; k < 3; ++k)
      if (!pole[k]) others += u[k], ++count;
    Face corners;
    for (int k = 0; k < 3; ++k) {
      const double uk = pole[k] ? others / count : u[k];
      corners[k] = static_cast<int>(uv.size());
      uv.emplace_back(uk / 1.1, v[k]);
    }
    uv_faces.push_back(corners);
  }
}

//! The cube of shapes::cube(n) cut into its six sides, each projected onto its own plane (an
//! isometry, winding kept) and packed with the grid packer at `resolution`.
inline Atlas cube_atlas(int n, int resolution = 256) {
  Atlas atlas;
  atlas.mesh = shapes::cube(n);
  std::vector<std::vector<int>> side_faces(6);
  std::vector<int> side_of(atlas.mesh.faces.size());
  for (int f = 0; f < atlas.mesh.num_faces(); ++f) {
    const Vec3 normal = face_normal(atlas.mesh, f);
    int axis = 0;
    normal.cwiseAbs().maxCoeff(&axis);
    side_of[f] = 2 * axis + (normal[axis] > 0 ? 1 : 0);
    side_faces[side_of[f]].push_back(f);
  }
  std::vector<ChartUV> charts;
  std::vector<std::vector<int>> chart_faces;
  for (int side = 0; side < 6; ++side) {
    const Submesh sub = extract_submesh(atlas.mesh, side_faces[side]);
    ChartUV chart;
    static_cast<TrackedMesh&>(chart.chart) = TrackedMesh::from_input(sub.mesh);
    const int axis = side / 2;
    const double sign = side % 2 ? 1.0 : -1.0;
    for (const Vec3& p : sub.mesh.positions)
      chart.uv.emplace_back(sign * p[(axis + 1) % 3], p[(axis + 2) % 3]);
    charts.push_back(std::move(chart));
    chart_faces.push_back(sub.face_source);
  }
  GridPackerOptions options;
  options.resolution = resolution;
  Progress quiet;
  pack_charts_on_grid(charts, options, quiet);
  atlas.uv_faces.resize(atlas.mesh.faces.size());
  atlas.face_chart.resize(atlas.mesh.faces.size());
  atlas.input_face.resize(atlas.mesh.faces.size());
  for (size_t c = 0; c < charts.size(); ++c) {
    const int offset = static_cast<int>(atlas.uv.size());
    atlas.uv.insert(atlas.uv.end(), charts[c].uv.begin(), charts[c].uv.end());
    for (size_t i = 0; i < chart_faces[c].size(); ++i) {
      const int f = chart_faces[c][i];
      const Face& local = charts[c].chart.mesh.faces[i];
      atlas.uv_faces[f] = {offset + local[0], offset + local[1], offset + local[2]};
      atlas.face_chart[f] = static_cast<int>(c);
      atlas.input_face[f] = f;
    }
  }
  return atlas;
}

}  // namespace fa::fixtures
