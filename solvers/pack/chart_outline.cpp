#include "solvers/pack/chart_outline.hpp"

#include <algorithm>
#include <cmath>

#include "core/topology.hpp"
#include "core/triangle_raster.hpp"

namespace fa {

ChartOutline chart_outline(const ChartUV& chart, const std::vector<int>& input_faces) {
  ChartOutline outline;
  const Mesh& mesh = chart.chart.mesh;
  std::vector<char> degenerate(mesh.num_faces(), 0);
  bool positive = false, negative = false;
  for (const int f : input_faces) {
    const Face& face = mesh.faces[f];
    const Vec2 &a = chart.uv[face[0]], &b = chart.uv[face[1]], &c = chart.uv[face[2]];
    const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area2 == 0.0) {
      outline.degenerate_faces.push_back(f);
      degenerate[f] = 1;
      continue;
    }
    (area2 > 0.0 ? positive : negative) = true;
  }
  outline.oriented = !(positive && negative);
  // Edge after edge in (smaller, larger) order, so neither the chain nor the length depends on
  // hashing: each edge's runs by the triangles of nonzero area summed (+1 from its smaller end),
  // and its 3D length added when it has one triangle only.
  const std::vector<HalfEdgeKey> half_edges = sorted_half_edges(mesh, input_faces);
  for (size_t i = 0; i < half_edges.size();) {
    const int lo = half_edges[i].lo, hi = half_edges[i].hi;
    const size_t first = i;
    int sum = 0;
    for (; i < half_edges.size() && half_edges[i].lo == lo && half_edges[i].hi == hi; ++i)
      if (!degenerate[half_edges[i].face])
        sum += mesh.faces[half_edges[i].face][half_edges[i].corner] == lo ? 1 : -1;
    if (i == first + 1) outline.boundary_length += (mesh.positions[lo] - mesh.positions[hi]).norm();
    if (!outline.oriented) continue;
    if (sum > 0) outline.edges.push_back({lo, hi, sum});
    if (sum < 0) outline.edges.push_back({hi, lo, -sum});
  }
  return outline;
}

void rasterize_outline(const ChartOutline& outline, const Mesh& mesh, const std::vector<Vec2>& points, int width,
                       int height, std::vector<std::uint8_t>& cells) {
  auto mark = [&](int x, int y) { cells[static_cast<size_t>(y) * width + x] = 1; };
  for (const int f : outline.degenerate_faces) {
    const Face& face = mesh.faces[f];
    rasterize_conservative(points[face[0]], points[face[1]], points[face[2]], width, height, mark);
  }
  // Where the outline crosses each row's centre line y + 0.5 (half-open in y, so a vertex on the
  // line is counted once), with the signed multiplicity of the crossing edge.
  struct Crossing {
    int row;
    double x;
    int winding;
    bool operator<(const Crossing& other) const { return row != other.row ? row < other.row : x < other.x; }
  };
  std::vector<Crossing> crossings;
  for (const ChartOutline::Edge& edge : outline.edges) {
    const Vec2 &p = points[edge.from], &q = points[edge.to];
    rasterize_conservative(p, q, q, width, height, mark);
    const double low = std::min(p.y(), q.y()), high = std::max(p.y(), q.y());
    const int first = std::max(0, static_cast<int>(std::ceil(low - 0.5)));
    const int last = std::min(height - 1, static_cast<int>(std::ceil(high - 0.5)) - 1);
    const int winding = q.y() > p.y() ? edge.multiplicity : -edge.multiplicity;
    for (int y = first; y <= last; ++y) {
      const double centre = y + 0.5;
      if (!((p.y() <= centre) != (q.y() <= centre))) continue;
      crossings.push_back({y, p.x() + (centre - p.y()) * (q.x() - p.x()) / (q.y() - p.y()), winding});
    }
  }
  std::sort(crossings.begin(), crossings.end());
  for (size_t i = 0; i + 1 < crossings.size(); ++i) {
    int winding = 0;
    const int row = crossings[i].row;
    for (; i + 1 < crossings.size() && crossings[i + 1].row == row; ++i) {
      winding += crossings[i].winding;
      if (winding == 0) continue;
      // Cells whose centre lies between this crossing and the next are inside.
      const int x0 = std::max(0, static_cast<int>(std::ceil(crossings[i].x - 0.5)));
      const int x1 = std::min(width - 1, static_cast<int>(std::floor(crossings[i + 1].x - 0.5)));
      if (x0 <= x1)
        std::fill(cells.begin() + static_cast<size_t>(row) * width + x0,
                  cells.begin() + static_cast<size_t>(row) * width + x1 + 1, 1);
    }
  }
}

}  // namespace fa
