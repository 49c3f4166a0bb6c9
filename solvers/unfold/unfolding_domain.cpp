#include "solvers/unfold/unfolding_domain.hpp"

#include <algorithm>
#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "core/errors.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/scaffold.hpp"

namespace fa {

void UnfoldingDomain::update_connectivity() {
  const int n = static_cast<int>(uv.size());
  vertex_triangles.offsets.assign(n + 1, 0);
  for (const Face& t : triangles)
    for (int v : t) ++vertex_triangles.offsets[v + 1];
  for (int v = 0; v < n; ++v) vertex_triangles.offsets[v + 1] += vertex_triangles.offsets[v];
  vertex_triangles.list.assign(vertex_triangles.offsets[n], 0);
  std::vector<int> fill(vertex_triangles.offsets.begin(), vertex_triangles.offsets.end() - 1);
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    for (int v : triangles[t]) vertex_triangles.list[fill[v]++] = t;

  // Greedy colouring: a vertex takes the smallest colour none of its triangle-neighbours has.
  std::vector<int> colour(n, -1);
  std::vector<int> last_seen;  // last_seen[c] == v: colour c is taken around v
  colour_classes.clear();
  for (int v = 0; v < n; ++v) {
    if (!movable[v] || vertex_triangles.row_size(v) == 0) continue;
    for (int t : vertex_triangles.row(v))
      for (int w : triangles[t])
        if (w != v && colour[w] >= 0) {
          if (static_cast<int>(last_seen.size()) <= colour[w]) last_seen.resize(colour[w] + 1, -1);
          last_seen[colour[w]] = v;
        }
    int c = 0;
    while (c < static_cast<int>(last_seen.size()) && last_seen[c] == v) ++c;
    colour[v] = c;
    if (static_cast<int>(colour_classes.size()) <= c) colour_classes.resize(c + 1);
    colour_classes[c].push_back(v);
  }
}

bool is_well_oriented(const UVTriangle& uv) {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  return CGAL::orientation(Point(uv[0].x(), uv[0].y()), Point(uv[1].x(), uv[1].y()), Point(uv[2].x(), uv[2].y())) ==
         CGAL::LEFT_TURN;
}

UVTriangle uv_triangle(const UnfoldingDomain& domain, int t) {
  const Face& f = domain.triangles[t];
  return {domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]};
}

bool is_robustly_oriented(const UVTriangle& uv) {
  if (!is_well_oriented(uv)) return false;
  double longest = 0.0, magnitude = 0.0;
  for (int k = 0; k < 3; ++k) {
    longest = std::max(longest, (uv[(k + 1) % 3] - uv[k]).norm());
    magnitude = std::max(magnitude, uv[k].cwiseAbs().maxCoeff());
  }
  // Its height over the longest edge against the rounding error of its coordinates (≈ 1e-16 of
  // their magnitude), with a margin of 10⁴.
  return 2.0 * signed_area(uv) >= 1e-12 * longest * std::max(longest, magnitude);
}

bool domain_is_embedded(const UnfoldingDomain& domain) {
  for (const Vec2& p : domain.uv)
    if (!p.allFinite()) return false;
  for (const Face& t : domain.triangles)
    if (!is_well_oriented({domain.uv[t[0]], domain.uv[t[1]], domain.uv[t[2]]})) return false;
  return true;
}

UnfoldingDomain make_unfolding_domain(const Chart& chart, const std::vector<Vec2>& initial_uv,
                                      const ScaffoldOptions& options, const std::string& chart_name) {
  const Mesh& mesh = chart.mesh;
  if (static_cast<int>(initial_uv.size()) != mesh.num_vertices())
    throw SolverError("chart '" + chart_name + "': the initial map has the wrong number of vertices");
  UnfoldingDomain domain;
  domain.chart_name = chart_name;
  domain.scaffold = options;
  domain.num_chart_vertices = mesh.num_vertices();
  domain.uv = initial_uv;
  domain.positions = mesh.positions;

  Mesh input;  // the input faces alone: their boundary is what the scaffold must keep
  input.positions = mesh.positions;
  std::vector<Face> filler;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Face& t = mesh.faces[f];
    if (chart.is_filler(f)) {
      filler.push_back(t);
      continue;
    }
    input.faces.push_back(t);
    domain.triangles.push_back(t);
    const SurfaceTriangle s = flatten_triangle(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
    domain.surface.push_back(s);
    domain.surface_area += s.area;
  }
  domain.num_chart_triangles = static_cast<int>(domain.triangles.size());
  if (domain.num_chart_triangles == 0) throw SolverError("chart '" + chart_name + "' has no input faces");

  std::vector<char> used_by_input(mesh.num_vertices(), 0), used(mesh.num_vertices(), 0);
  for (const Face& t : input.faces)
    for (int v : t) used_by_input[v] = used[v] = 1;
  for (const Face& t : filler)
    for (int v : t) used[v] = 1;
  domain.movable.assign(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) domain.movable[v] = used[v];

  {
    const std::vector<std::vector<int>> loops = boundary_loops(mesh, build_topology(mesh));
    if (loops.size() == 1) domain.outer_boundary = loops[0];
  }
  if (options.enabled) {
    const Topology topology = build_topology(input);
    for (int e = 0; e < topology.num_edges(); ++e)
      if (topology.is_boundary_edge(e)) domain.constraint_edges.push_back(topology.edges[e]);
    for (int v = 0; v < mesh.num_vertices(); ++v)
      if (used[v] && !used_by_input[v]) domain.filler_only_vertices.push_back(v);
    const int boundary_vertices = static_cast<int>(domain.constraint_edges.size());
    const int per_side = std::max(1, boundary_vertices / std::max(1, 4 * options.boundary_vertices_per_square_vertex));
    domain.num_square_vertices = 4 * per_side;
    domain.uv.resize(domain.num_chart_vertices + domain.num_square_vertices, Vec2::Zero());
    domain.movable.resize(domain.uv.size(), 0);  // the square stays put
  } else {
    const Topology topology = build_topology(mesh);
    for (int e = 0; e < topology.num_edges(); ++e)
      if (topology.is_boundary_edge(e))
        for (int v : topology.edges[e]) domain.movable[v] = 0;
    domain.triangles.insert(domain.triangles.end(), filler.begin(), filler.end());
  }
  for (int t = 0; t < domain.num_chart_triangles; ++t)
    if (!is_well_oriented({domain.uv[domain.triangles[t][0]], domain.uv[domain.triangles[t][1]],
                           domain.uv[domain.triangles[t][2]]}))
      throw SolverError("chart '" + chart_name + "': the initial map flips or collapses triangle " + std::to_string(t));
  retriangulate_scaffold(domain);
  if (!options.enabled) domain.update_connectivity();
  return domain;
}

namespace {

// Removes from the scaffold's points every filler-only vertex of a scaffold triangle thinner than
// scaffold.trapped_filler_thinness; true if it removed any. Such a vertex is a free point inside
// a filled hole, and where the hole closes (a crack whose sides the optimum presses together) the
// triangles around it collapse, bound every step and stall the optimizer; without it the hole is
// triangulated from its boundary. Its UV is no longer used (filler faces never reach the atlas).
bool drop_trapped_filler_vertices(UnfoldingDomain& domain, const std::vector<Face>& scaffold) {
  if (domain.filler_only_vertices.empty()) return false;
  std::vector<char> trapped(domain.uv.size(), 0);
  bool any = false;
  for (const Face& t : scaffold) {
    if (thinness({domain.uv[t[0]], domain.uv[t[1]], domain.uv[t[2]]}) >= domain.scaffold.trapped_filler_thinness)
      continue;
    for (int v : t) trapped[v] = 1;
    any = true;
  }
  if (!any) return false;
  const size_t before = domain.filler_only_vertices.size();
  std::erase_if(domain.filler_only_vertices, [&](int v) { return trapped[v] != 0; });
  return domain.filler_only_vertices.size() != before;
}

}  // namespace

void retriangulate_scaffold(UnfoldingDomain& domain) {
  if (!domain.scaffold.enabled) return;
  place_virtual_square(domain);
  std::vector<Face> scaffold = triangulate_scaffold(domain);
  if (drop_trapped_filler_vertices(domain, scaffold)) scaffold = triangulate_scaffold(domain);
  domain.triangles.resize(domain.num_chart_triangles);
  domain.triangles.insert(domain.triangles.end(), scaffold.begin(), scaffold.end());
  domain.update_connectivity();
}

}  // namespace fa
