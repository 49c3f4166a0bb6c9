#include "solvers/embedding_check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/topology.hpp"

namespace fa {
namespace {

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) || (d3 == 0 && on_segment(a, b, c)) ||
         (d4 == 0 && on_segment(a, b, d));
}

}  // namespace

std::string EmbeddingCheck::describe() const {
  return std::to_string(non_finite_vertices) + " non-finite vertices, " + std::to_string(flipped_triangles) +
         " flipped and " + std::to_string(degenerate_triangles) + " degenerate triangles, " +
         std::to_string(boundary_crossings) + " boundary crossings";
}

double signed_uv_area(const std::vector<Vec2>& uv, const Face& t) { return 0.5 * orient(uv[t[0]], uv[t[1]], uv[t[2]]); }

int count_segment_crossings(const std::vector<Vec2>& points, const std::vector<std::array<int, 2>>& segments) {
  const int n = static_cast<int>(segments.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto min_x = [&](int s) { return std::min(points[segments[s][0]].x(), points[segments[s][1]].x()); };
  auto max_x = [&](int s) { return std::max(points[segments[s][0]].x(), points[segments[s][1]].x()); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return min_x(a) < min_x(b); });
  int crossings = 0;
  for (int i = 0; i < n; ++i) {
    const int s = order[i];
    for (int j = i + 1; j < n && min_x(order[j]) <= max_x(s); ++j) {
      const int r = order[j];
      const auto& e = segments[s];
      const auto& f = segments[r];
      if (e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1]) continue;  // adjacent
      if (segments_intersect(points[e[0]], points[e[1]], points[f[0]], points[f[1]])) ++crossings;
    }
  }
  return crossings;
}

EmbeddingCheck check_embedding(const TrackedMesh& chart, const std::vector<Vec2>& uv) {
  EmbeddingCheck check;
  for (const Vec2& p : uv)
    if (!p.allFinite()) ++check.non_finite_vertices;
  if (check.non_finite_vertices > 0) return check;
  Mesh input;
  input.positions = chart.mesh.positions;
  for (int f = 0; f < chart.mesh.num_faces(); ++f) {
    if (chart.is_filler(f)) continue;
    input.faces.push_back(chart.mesh.faces[f]);
    const double area = signed_uv_area(uv, chart.mesh.faces[f]);
    if (area < 0.0) ++check.flipped_triangles;
    if (area == 0.0) ++check.degenerate_triangles;
  }
  const Topology topology = build_topology(input);
  std::vector<std::array<int, 2>> boundary;
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.is_boundary_edge(e)) boundary.push_back(topology.edges[e]);
  check.boundary_crossings = count_segment_crossings(uv, boundary);
  return check;
}

}  // namespace fa
