#include "solvers/unfold/embedding_check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include "core/topology.hpp"

namespace fa {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Exact, like the scaffold's triangulation: a double-precision test misreads nearly touching edges.
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return CGAL::do_intersect(Kernel::Segment_2({a.x(), a.y()}, {b.x(), b.y()}),
                            Kernel::Segment_2({c.x(), c.y()}, {d.x(), d.y()}));
}

}  // namespace

std::string EmbeddingCheck::describe() const {
  return std::to_string(non_finite_vertices) + " non-finite vertices, " + std::to_string(flipped_triangles) +
         " flipped, " + std::to_string(degenerate_triangles) + " degenerate and " +
         std::to_string(negligible_triangles) + " nearly collapsed triangles, " + std::to_string(boundary_crossings) +
         " boundary crossings";
}

double signed_uv_area(const std::vector<Vec2>& uv, const Face& t) {
  const Vec2 a = uv[t[1]] - uv[t[0]], b = uv[t[2]] - uv[t[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

std::vector<std::array<int, 2>> crossing_segment_pairs(const std::vector<Vec2>& points,
                                                       const std::vector<std::array<int, 2>>& segments) {
  const int n = static_cast<int>(segments.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto min_x = [&](int s) { return std::min(points[segments[s][0]].x(), points[segments[s][1]].x()); };
  auto max_x = [&](int s) { return std::max(points[segments[s][0]].x(), points[segments[s][1]].x()); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return min_x(a) < min_x(b); });
  std::vector<std::array<int, 2>> pairs;
  for (int i = 0; i < n; ++i) {
    const int s = order[i];
    for (int j = i + 1; j < n && min_x(order[j]) <= max_x(s); ++j) {
      const int r = order[j];
      const auto& e = segments[s];
      const auto& f = segments[r];
      if (e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1]) continue;  // adjacent
      if (segments_intersect(points[e[0]], points[e[1]], points[f[0]], points[f[1]]))
        pairs.push_back({std::min(s, r), std::max(s, r)});
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

int count_segment_crossings(const std::vector<Vec2>& points, const std::vector<std::array<int, 2>>& segments) {
  return static_cast<int>(crossing_segment_pairs(points, segments).size());
}

EmbeddingCheck check_embedding(const TrackedMesh& chart, const std::vector<Vec2>& uv,
                               const EmbeddingCheckOptions& options) {
  EmbeddingCheck check;
  for (const Vec2& p : uv)
    if (!p.allFinite()) ++check.non_finite_vertices;
  if (check.non_finite_vertices > 0) return check;
  Mesh input;
  input.positions = chart.mesh.positions;
  std::vector<double> open_area, open_uv_area;  // 3D and signed UV areas of the positively oriented input faces
  double surface = 0.0, uv_area = 0.0;
  for (int f = 0; f < chart.mesh.num_faces(); ++f) {
    if (chart.is_filler(f)) continue;
    input.faces.push_back(chart.mesh.faces[f]);
    const Face& t = chart.mesh.faces[f];
    const CGAL::Orientation orientation =
        CGAL::orientation(Kernel::Point_2(uv[t[0]].x(), uv[t[0]].y()), Kernel::Point_2(uv[t[1]].x(), uv[t[1]].y()),
                          Kernel::Point_2(uv[t[2]].x(), uv[t[2]].y()));
    const double area = face_area(chart.mesh, f), signed_area_uv = signed_uv_area(uv, t);
    if (orientation == CGAL::RIGHT_TURN) ++check.flipped_triangles;
    if (orientation == CGAL::COLLINEAR) ++check.degenerate_triangles;
    if (orientation == CGAL::LEFT_TURN) {
      open_area.push_back(area);
      open_uv_area.push_back(signed_area_uv);
    }
    surface += area;
    uv_area += std::abs(signed_area_uv);
  }
  if (uv_area > 0.0 && surface > 0.0) {
    const double rho_squared = surface / uv_area;
    for (size_t i = 0; i < open_area.size(); ++i)
      if (rho_squared * open_uv_area[i] <= options.min_area_ratio * open_area[i]) ++check.negligible_triangles;
  }
  const Topology topology = build_topology(input);
  std::vector<std::array<int, 2>> boundary;
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.is_boundary_edge(e)) boundary.push_back(topology.edges[e]);
  check.boundary_crossings = count_segment_crossings(uv, boundary);
  return check;
}

}  // namespace fa
