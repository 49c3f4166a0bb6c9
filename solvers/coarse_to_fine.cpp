#include "solvers/coarse_to_fine.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <unordered_map>

#include "core/errors.hpp"

namespace fa {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct CoarseIndex {
  int index = -1;  //!< the coarse vertex
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<CoarseIndex, Kernel>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<VertexBase>>;

// True when the loop turns left (or goes straight) at every vertex.
bool is_convex(const std::vector<Vec2>& uv, const std::vector<int>& loop) {
  const size_t n = loop.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = uv[loop[(i + n - 1) % n]], b = uv[loop[i]], c = uv[loop[(i + 1) % n]];
    if (2.0 * signed_area({a, b, c}) < -1e-12 * (b - a).norm() * (c - b).norm()) return false;
  }
  return true;
}

// Vertices (in `candidates` order) each at least `radius` away in 3D from all taken before it;
// empty if the radius is not positive or is too small for the chart's extent.
std::vector<int> sample_evenly(const std::vector<Vec3>& positions, const std::vector<int>& candidates,
                               double radius) {
  if (!(radius > 0.0) || candidates.empty()) return {};
  Vec3 lo = positions[candidates[0]], hi = lo;
  for (int v : candidates) {
    lo = lo.cwiseMin(positions[v]);
    hi = hi.cwiseMax(positions[v]);
  }
  if (!((hi - lo).maxCoeff() / radius < 1e9)) return {};
  using Cell = Eigen::Matrix<std::int64_t, 3, 1>;
  auto cell_of = [&](const Vec3& p) {
    return Cell(((p - lo) / radius).array().floor().cast<std::int64_t>());
  };
  auto key = [](const Cell& c) { return c.x() * 73856093 ^ c.y() * 19349663 ^ c.z() * 83492791; };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  std::vector<int> taken;
  for (int v : candidates) {
    const Vec3& p = positions[v];
    const Cell cell = cell_of(p);
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          const auto found = grid.find(key(cell + Cell(dx, dy, dz)));
          if (found == grid.end()) continue;
          for (int w : found->second)
            if ((positions[w] - p).squaredNorm() < radius * radius) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    grid[key(cell)].push_back(v);
    taken.push_back(v);
  }
  return taken;
}

}  // namespace

std::optional<CoarseLevel> make_coarse_level(const UnfoldingDomain& fine,
                                             const CoarseToFineOptions& options) {
  if (options.min_triangles <= 0 || fine.num_chart_triangles < options.min_triangles ||
      !fine.scaffold.enabled)
    return std::nullopt;
  if (!is_convex(fine.uv, fine.outer_boundary)) return std::nullopt;

  // The outer boundary first, so that the coarse level's boundary follows the chart's.
  std::vector<char> listed(fine.num_chart_vertices, 0);
  std::vector<int> candidates;
  for (int v : fine.outer_boundary)
    if (!listed[v]) {
      listed[v] = 1;
      candidates.push_back(v);
    }
  for (int v = 0; v < fine.num_chart_vertices; ++v)
    if (fine.movable[v] && !listed[v]) candidates.push_back(v);
  const double radius =
      std::sqrt(options.coarsening * fine.surface_area / static_cast<double>(candidates.size()));
  const std::vector<int> samples = sample_evenly(fine.positions, candidates, radius);

  Delaunay triangulation;
  std::vector<int> sample_of_coarse;  // coarse vertex → fine vertex
  for (int v : samples) {
    const Delaunay::Vertex_handle handle =
        triangulation.insert(Delaunay::Point(fine.uv[v].x(), fine.uv[v].y()));
    if (handle->info().index >= 0) continue;  // the same UV as a vertex taken before: keep that one
    handle->info().index = static_cast<int>(sample_of_coarse.size());
    sample_of_coarse.push_back(v);
  }
  if (triangulation.dimension() < 2) return std::nullopt;

  Chart coarse_chart;
  Mesh coarse_mesh;
  std::vector<Vec2> coarse_uv;
  for (int v : sample_of_coarse) {
    coarse_mesh.positions.push_back(fine.positions[v]);
    coarse_uv.push_back(fine.uv[v]);
  }
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face)
    coarse_mesh.faces.push_back(
        {face->vertex(0)->info().index, face->vertex(1)->info().index, face->vertex(2)->info().index});
  if (2 * coarse_mesh.num_faces() > fine.num_chart_triangles) return std::nullopt;
  static_cast<TrackedMesh&>(coarse_chart) = TrackedMesh::from_input(std::move(coarse_mesh));

  CoarseLevel level;
  try {
    level.domain =
        make_unfolding_domain(coarse_chart, coarse_uv, fine.scaffold, fine.chart_name + " (coarse level)");
  } catch (const SolverError&) {
    return std::nullopt;
  }
  level.domain.scale = fine.scale;

  // Each fine vertex in the coarse triangle it lies in; outside the coarse boundary (between a
  // coarse boundary edge and the chart's boundary), in the triangle on that edge.
  level.corners.assign(fine.num_chart_vertices, {-1, -1, -1});
  level.weights.assign(fine.num_chart_vertices, {0.0, 0.0, 0.0});
  Delaunay::Face_handle hint;
  for (int v = 0; v < fine.num_chart_vertices; ++v) {
    if (!fine.movable[v]) continue;
    const Delaunay::Point p(fine.uv[v].x(), fine.uv[v].y());
    Delaunay::Face_handle face = triangulation.locate(p, hint);
    hint = face;
    if (triangulation.is_infinite(face)) face = face->neighbor(face->index(triangulation.infinite_vertex()));
    UVTriangle corner;
    for (int k = 0; k < 3; ++k) {
      level.corners[v][k] = face->vertex(k)->info().index;
      corner[k] = coarse_uv[level.corners[v][k]];
    }
    const double area = signed_area(corner);
    for (int k = 0; k < 3; ++k)  // a sliver too thin for doubles: its centroid
      level.weights[v][k] =
          area > 0.0 ? signed_area({fine.uv[v], corner[(k + 1) % 3], corner[(k + 2) % 3]}) / area : 1.0 / 3.0;
  }
  return level;
}

bool prolong(const CoarseLevel& coarse, UnfoldingDomain& fine, int smoothing_rounds) {
  for (size_t v = 0; v < coarse.corners.size(); ++v) {
    if (coarse.corners[v][0] < 0) continue;
    Vec2 p = Vec2::Zero();
    for (int k = 0; k < 3; ++k) p += coarse.weights[v][k] * coarse.domain.uv[coarse.corners[v][k]];
    fine.uv[v] = p;
  }
  auto well_oriented = [&](int t) {
    const Face& f = fine.triangles[t];
    return is_well_oriented({fine.uv[f[0]], fine.uv[f[1]], fine.uv[f[2]]});
  };
  // Boundary vertices move to the mean of their boundary neighbours only, so that smoothing
  // does not pull the boundary into the chart; the others to the mean of all their neighbours,
  // which then join the vertices smoothed in the next round.
  std::vector<std::vector<int>> boundary_neighbours(fine.num_chart_vertices);
  for (const auto& e : fine.constraint_edges) {
    boundary_neighbours[e[0]].push_back(e[1]);
    boundary_neighbours[e[1]].push_back(e[0]);
  }
  std::vector<char> smooth(fine.num_chart_vertices, 0);
  bool flipped = false;
  for (int t = 0; t < fine.num_chart_triangles; ++t)
    if (!well_oriented(t)) {
      flipped = true;
      for (int v : fine.triangles[t]) smooth[v] = 1;
    }
  for (int round = 0; round < smoothing_rounds && flipped; ++round) {
    std::vector<char> next = smooth;
    for (int v = 0; v < fine.num_chart_vertices; ++v) {  // in place, in index order: deterministic
      if (!smooth[v] || !fine.movable[v]) continue;
      Vec2 sum = Vec2::Zero();
      int count = 0;
      if (!boundary_neighbours[v].empty()) {
        for (int w : boundary_neighbours[v]) sum += fine.uv[w];
        count = static_cast<int>(boundary_neighbours[v].size());
      } else {
        for (int t : fine.vertex_triangles.row(v)) {
          if (!fine.is_chart_triangle(t)) continue;
          for (int w : fine.triangles[t])
            if (w != v) {
              sum += fine.uv[w];
              ++count;
              next[w] = 1;
            }
        }
      }
      if (count > 0) fine.uv[v] = sum / count;
    }
    smooth = std::move(next);
    flipped = false;
    for (int t = 0; t < fine.num_chart_triangles && !flipped; ++t) flipped = !well_oriented(t);
  }
  return !flipped;
}

}  // namespace fa
