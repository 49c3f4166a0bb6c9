#pragma once
// A fixed atlas of a sphere with a known structure, for the image-error tests and benchmarks.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/mesh.hpp"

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

}  // namespace fa::fixtures
