#include "segmenters/patch_creation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "core/covariance.hpp"
#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/mesh_paths.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "segmenters/disk_growing.hpp"

namespace fa {
namespace {

// `part` as one chart when it is a disk, else split into disks (and counted as a repair).
void add_disk_charts(TrackedMesh part, const std::string& profile, int region, PatchCreationReport& report,
                     std::vector<Chart>& charts) {
  if (is_topological_disk(part.mesh)) {
    charts.push_back(make_chart(std::move(part), profile, region));
    return;
  }
  ++report.repairs;
  std::vector<TrackedMesh> disks = split_into_disks(part);
  report.extra_charts += static_cast<int>(disks.size()) - 1;
  for (TrackedMesh& disk : disks) charts.push_back(make_chart(std::move(disk), profile, region));
}

// The input faces of a flat region split into `sides`, as one piece, when one side is mostly filler
// (more filler area than input area) and the input faces are a disk; otherwise nothing. Such a
// region is an open dome or dish closed over its rim, whose filled side would become a ring of
// input faces around the filler, a chart that packs around an empty hole. Along the rim the flat
// ellipsoid's two halves are the input and the filler, and the filler needs no chart.
std::optional<TrackedMesh> joined_input_faces(const TrackedMesh& surface, const std::vector<std::vector<int>>& sides) {
  if (sides.size() != 2) return std::nullopt;
  bool mostly_filler = false;
  for (const std::vector<int>& side : sides) {
    double input = 0.0, filler = 0.0;
    for (int f : side) (surface.is_filler(f) ? filler : input) += face_area(surface.mesh, f);
    mostly_filler = mostly_filler || filler > input;
  }
  if (!mostly_filler) return std::nullopt;
  std::vector<int> input;
  for (int f = 0; f < surface.mesh.num_faces(); ++f)
    if (!surface.is_filler(f)) input.push_back(f);
  if (input.empty()) return std::nullopt;
  TrackedMesh joined = extract_tracked_submesh(surface, input);
  if (!is_topological_disk(joined.mesh)) return std::nullopt;
  return joined;
}

// The geodesic Voronoi regions of two sites (vertex sets: the flat ellipsoid's two extreme points,
// the baseball's two C-curves), grown as disks from a face at each anchor vertex; with
// `join_filled_side`, the input faces alone where one region is mostly filler
// (joined_input_faces). False, with nothing added, when a site is empty or the anchors
// share their face (no split to make).
bool add_voronoi_charts(const TrackedMesh& surface, const Topology& topology, const GeodesicSolver& solver,
                        const std::array<std::vector<int>, 2>& sites, const std::array<int, 2>& anchors,
                        const std::string& profile, int region, bool join_filled_side, PatchCreationReport& report,
                        std::vector<Chart>& charts) {
  if (sites[0].empty() || sites[1].empty()) return false;
  const std::vector<int> seeds{topology.vertex_faces.row(anchors[0])[0], topology.vertex_faces.row(anchors[1])[0]};
  if (seeds[0] == seeds[1]) return false;
  const std::vector<std::vector<double>> distances{solver.distances(sites[0]), solver.distances(sites[1])};
  const DiskRegions regions = grow_disk_regions(surface.mesh, topology, seeds, distances);
  std::vector<std::vector<int>> faces(regions.count);
  for (int f = 0; f < surface.mesh.num_faces(); ++f) faces[regions.face_region[f]].push_back(f);
  if (join_filled_side) {
    if (std::optional<TrackedMesh> joined = joined_input_faces(surface, faces)) {
      ++report.filled_sides_joined;
      charts.push_back(make_chart(std::move(*joined), profile, region));
      return true;
    }
  }
  if (regions.extra_regions > 0) ++report.repairs, report.extra_charts += regions.extra_regions;
  for (const std::vector<int>& list : faces)
    if (!list.empty()) add_disk_charts(extract_tracked_submesh(surface, list), profile, region, report, charts);
  return true;
}

int farthest_vertex(const std::vector<double>& distance) {
  int best = 0;
  for (int v = 1; v < static_cast<int>(distance.size()); ++v)
    if (std::isfinite(distance[v]) && (!std::isfinite(distance[best]) || distance[v] > distance[best])) best = v;
  return best;
}

}  // namespace

nlohmann::json PatchCreationReport::to_json() const {
  return {{"linear", linear},     {"flat", flat},       {"sphere", sphere}, {"curved_cylinders", curved_cylinders},
          {"repairs", repairs}, {"extra_charts", extra_charts}, {"filled_sides_joined", filled_sides_joined}};
}

int farthest_ray_exit(const Mesh& mesh, const Vec3& origin, const Vec3& direction) {
  // Moller-Trumbore against every face; the largest positive parameter is the last exit.
  double best_t = -INFINITY;
  int best_face = -1;
  Vec3 best_point = origin;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Vec3& a = mesh.positions[mesh.faces[f][0]];
    const Vec3 e1 = mesh.positions[mesh.faces[f][1]] - a;
    const Vec3 e2 = mesh.positions[mesh.faces[f][2]] - a;
    const Vec3 p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300) continue;
    const Vec3 s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 q = s.cross(e1);
    const double v = direction.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = e2.dot(q) / det;
    if (t > 0.0 && t > best_t) {
      best_t = t;
      best_face = f;
      best_point = origin + t * direction;
    }
  }
  if (best_face < 0) return -1;
  int best = mesh.faces[best_face][0];
  for (int v : mesh.faces[best_face])
    if ((mesh.positions[v] - best_point).norm() < (mesh.positions[best] - best_point).norm()) best = v;
  return best;
}

double winding_number(const Mesh& mesh, const Vec3& point) {
  // Van Oosterom & Strackee's solid angle of each triangle seen from the point.
  double total = 0.0;
  for (const Face& face : mesh.faces) {
    const Vec3 a = mesh.positions[face[0]] - point;
    const Vec3 b = mesh.positions[face[1]] - point;
    const Vec3 c = mesh.positions[face[2]] - point;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * std::acos(-1.0));
}

std::vector<TrackedMesh> split_into_disks(const TrackedMesh& surface) {
  const Mesh& mesh = surface.mesh;
  if (mesh.num_faces() == 0) return {};
  const Topology topology = build_topology(mesh);
  const Vec3 origin = mesh.positions[mesh.faces[0][0]];
  std::vector<double> distance(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) distance[v] = (mesh.positions[v] - origin).norm();
  const std::vector<int> seeds{0};
  const DiskRegions regions = grow_disk_regions(mesh, topology, seeds, {distance});
  std::vector<std::vector<int>> faces(regions.count);
  for (int f = 0; f < mesh.num_faces(); ++f) faces[regions.face_region[f]].push_back(f);
  std::vector<TrackedMesh> disks;
  for (const std::vector<int>& list : faces) disks.push_back(extract_tracked_submesh(surface, list));
  return disks;
}

std::vector<Chart> create_patches(const FeatureRegion& region, int region_id, const PatchCreationOptions& options,
                                  PatchCreationReport& report) {
  const TrackedMesh& surface = region.surface;
  const Mesh& mesh = surface.mesh;
  {
    const std::vector<ComponentInfo> info = component_info(mesh);
    if (info.size() != 1 || !info[0].closed())
      throw TopologyError("patch creation: feature region " + std::to_string(region_id) +
                          " is not one closed connected surface");
  }
  const Topology topology = build_topology(mesh);
  const std::unique_ptr<GeodesicSolver> solver = make_geodesic_solver(mesh, options.backend);
  const SurfaceCovariance covariance = surface_covariance(mesh);
  ShapeProfile profile = classify_profile(covariance.eigenvalues).profile;
  if (profile == ShapeProfile::Sphere && !options.baseball) profile = ShapeProfile::Flat;

  std::vector<Chart> charts;
  // Flat and sphere constructions need the antipodal points along principal axes through mu.
  std::vector<int> antipodal;
  if (profile != ShapeProfile::Linear) {
    const bool inside = std::abs(winding_number(mesh, covariance.mean)) > 0.5;
    const std::vector<int> axes = profile == ShapeProfile::Flat ? std::vector<int>{2} : std::vector<int>{0, 1, 2};
    for (int axis : axes) {
      if (!inside) break;
      const Vec3 direction = covariance.axes.col(axis);
      antipodal.push_back(farthest_ray_exit(mesh, covariance.mean, direction));
      antipodal.push_back(farthest_ray_exit(mesh, covariance.mean, -direction));
    }
    std::vector<int> sorted = antipodal;
    std::sort(sorted.begin(), sorted.end());
    const bool complete = inside && sorted.size() == 2 * axes.size() && sorted.front() >= 0 &&
                          std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
    if (!complete) {
      ++report.curved_cylinders;
      profile = ShapeProfile::Linear;
    }
  }

  if (profile == ShapeProfile::Flat) {
    const int x1 = antipodal[0], x2 = antipodal[1];
    if (add_voronoi_charts(surface, topology, *solver, {std::vector<int>{x1}, std::vector<int>{x2}}, {x1, x2}, "flat",
                           region_id, options.join_filled_sides, report, charts)) {
      ++report.flat;
      return charts;
    }
    ++report.curved_cylinders;
    profile = ShapeProfile::Linear;
  }

  if (profile == ShapeProfile::Sphere) {
    // Antipodal pairs along the three axes: x (largest), y, z. The C-curves are x1-y1-x2 and z1-y2-z2.
    const int x1 = antipodal[0], x2 = antipodal[1], y1 = antipodal[2], y2 = antipodal[3];
    const int z1 = antipodal[4], z2 = antipodal[5];
    auto c_curve = [&](int a, int middle, int b) {
      std::vector<int> curve = shortest_edge_path(mesh, topology, a, middle);
      const std::vector<int> second = shortest_edge_path(mesh, topology, middle, b);
      if (curve.empty() || second.empty()) return std::vector<int>{};
      curve.insert(curve.end(), second.begin() + 1, second.end());
      return curve;
    };
    if (add_voronoi_charts(surface, topology, *solver, {c_curve(x1, y1, x2), c_curve(z1, y2, z2)}, {y1, y2}, "sphere",
                           region_id, false, report, charts)) {
      ++report.sphere;
      return charts;
    }
    ++report.curved_cylinders;
    profile = ShapeProfile::Linear;
  }

  // Linear ellipsoid: p the global AGD maximum, q the farthest point from p, cut along p-q.
  ++report.linear;
  const int p = static_cast<int>(std::max_element(region.agd.begin(), region.agd.end(),
                                                  [](double a, double b) {
                                                    return (std::isfinite(a) ? a : -INFINITY) <
                                                           (std::isfinite(b) ? b : -INFINITY);
                                                  }) -
                                 region.agd.begin());
  const int q = farthest_vertex(solver->distances(std::vector<int>{p}));
  const std::vector<int> path = shortest_edge_path(mesh, topology, p, q);
  add_disk_charts(path.size() >= 2 ? cut_along_path(surface, path).mesh : surface, "linear", region_id, report, charts);
  return charts;
}

}  // namespace fa
