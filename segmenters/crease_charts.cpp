#include "segmenters/crease_charts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "segmenters/disk_cut.hpp"

namespace fa {
namespace {

double cos_degrees(double degrees) { return std::cos(degrees * std::numbers::pi / 180.0); }

// Per face its region, grown from the largest faces first across edges that are not sharp, each
// region within its cone. Faces without a normal (zero area) go to a region next to them.
std::vector<int> grow_regions(const Mesh& mesh, const Topology& topology, const CreaseChartOptions& options) {
  const int n = mesh.num_faces();
  std::vector<Vec3> normal(n);
  std::vector<double> area(n);
  for (int f = 0; f < n; ++f) {
    const Face& face = mesh.faces[f];
    const Vec3 cross = (mesh.positions[face[1]] - mesh.positions[face[0]])
                           .cross(mesh.positions[face[2]] - mesh.positions[face[0]]);
    area[f] = cross.norm();
    normal[f] = area[f] > 0.0 ? Vec3(cross / area[f]) : Vec3::Zero();
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });
  const double crease = cos_degrees(options.crease_degrees), cone = cos_degrees(options.cone_degrees);
  std::vector<int> label(n, -1);
  int regions = 0;
  std::vector<int> queue;
  for (int seed : order) {
    if (label[seed] >= 0 || !(area[seed] > 0.0)) continue;
    const Vec3 axis = normal[seed];
    label[seed] = regions;
    queue.assign(1, seed);
    for (size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      for (int g : topology.face_neighbors[f]) {
        if (g < 0 || label[g] >= 0 || !(area[g] > 0.0)) continue;
        if (normal[f].dot(normal[g]) < crease || axis.dot(normal[g]) < cone) continue;
        label[g] = regions;
        queue.push_back(g);
      }
    }
    ++regions;
  }
  // Zero-area faces join a neighbour's region, sweep by sweep; a component of nothing else is one.
  for (bool changed = true; changed;) {
    changed = false;
    for (int f = 0; f < n; ++f) {
      if (label[f] >= 0) continue;
      for (int g : topology.face_neighbors[f])
        if (g >= 0 && label[g] >= 0) {
          label[f] = label[g];
          changed = true;
          break;
        }
    }
  }
  for (int& l : label)
    if (l < 0) l = regions;
  return label;
}

// The largest |2π − Σ 3D corner angles| over the inner (not boundary) vertices of `mesh`.
double angle_defect_at_inner_vertices(const Mesh& mesh) {
  const Topology topology = build_topology(mesh);
  std::vector<double> angle(mesh.positions.size(), 0.0);
  for (const Face& face : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = mesh.positions[face[(k + 1) % 3]] - mesh.positions[face[k]];
      const Vec3 b = mesh.positions[face[(k + 2) % 3]] - mesh.positions[face[k]];
      const double norms = a.norm() * b.norm();
      if (norms > 0.0) angle[face[k]] += std::acos(std::clamp(a.dot(b) / norms, -1.0, 1.0));
    }
  std::vector<char> on_boundary(mesh.positions.size(), 0);
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.is_boundary_edge(e)) on_boundary[topology.edges[e][0]] = on_boundary[topology.edges[e][1]] = 1;
  double worst = 0.0;
  for (int v = 0; v < static_cast<int>(mesh.positions.size()); ++v)
    if (!on_boundary[v] && topology.vertex_faces.row_size(v) > 0)
      worst = std::max(worst, std::abs(2.0 * std::numbers::pi - angle[v]));
  return worst;
}

// Joins neighbouring regions, larger ones first, wherever the union is a disk whose inner vertices
// all keep a full 2π of surface angle: such a union unfolds without stretch (two faces of a box
// over their common edge, strips of a cylinder's side), so it saves charts and seams for nothing.
// A box becomes two strips of three faces, a capped cylinder its side and two caps.
void merge_developable_regions(const Mesh& mesh, const Topology& topology, const CreaseChartOptions& options,
                               std::vector<int>& label) {
  const double tolerance = options.developable_degrees * std::numbers::pi / 180.0;
  for (bool merged = true; merged;) {
    merged = false;
    const int regions = *std::max_element(label.begin(), label.end()) + 1;
    std::vector<double> area(regions, 0.0);
    std::vector<std::vector<int>> faces(regions);
    for (int f = 0; f < mesh.num_faces(); ++f) {
      area[label[f]] += face_area(mesh, f);
      faces[label[f]].push_back(f);
    }
    std::vector<int> order(regions);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });
    for (int r : order) {
      std::vector<int> neighbours;
      for (int f : faces[r])
        for (int g : topology.face_neighbors[f])
          if (g >= 0 && label[g] != r) neighbours.push_back(label[g]);
      std::sort(neighbours.begin(), neighbours.end());
      neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
      std::stable_sort(neighbours.begin(), neighbours.end(), [&](int a, int b) { return area[a] > area[b]; });
      for (int q : neighbours) {
        std::vector<int> both = faces[r];
        both.insert(both.end(), faces[q].begin(), faces[q].end());
        const Submesh joined = extract_submesh(mesh, both);
        if (!is_topological_disk(joined.mesh) || angle_defect_at_inner_vertices(joined.mesh) > tolerance) continue;
        for (int f : faces[q]) label[f] = r;
        merged = true;
        break;
      }
      if (merged) break;
    }
  }
  // Labels 0 .. count-1 again, in order of first face.
  std::vector<int> renumber(*std::max_element(label.begin(), label.end()) + 1, -1);
  int count = 0;
  for (int& l : label) {
    if (renumber[l] < 0) renumber[l] = count++;
    l = renumber[l];
  }
}

}  // namespace

std::optional<Segmentation> segment_by_creases(const Mesh& component, const CreaseChartOptions& options) {
  const Topology topology = build_topology(component);
  std::vector<int> label = grow_regions(component, topology, options);
  const int grown = *std::max_element(label.begin(), label.end()) + 1;
  if (options.developable_degrees > 0.0) merge_developable_regions(component, topology, options, label);
  const int regions = *std::max_element(label.begin(), label.end()) + 1;

  std::vector<std::array<int, 2>> cut;
  for (int e = 0; e < topology.num_edges(); ++e) {
    const std::span<const int> faces = topology.edge_faces.row(e);
    if (faces.size() == 2 && label[faces[0]] != label[faces[1]]) cut.push_back(topology.edges[e]);
  }
  std::vector<std::vector<int>> region_faces(regions);
  for (int f = 0; f < component.num_faces(); ++f) region_faces[label[f]].push_back(f);
  int regions_cut = 0;
  for (const std::vector<int>& faces : region_faces) {
    const Submesh region = extract_submesh(component, faces);
    if (is_topological_disk(region.mesh)) continue;
    try {
      for (const auto& [a, b] : disk_cut_graph(region.mesh))
        cut.push_back({std::min(region.vertex_source[a], region.vertex_source[b]),
                       std::max(region.vertex_source[a], region.vertex_source[b])});
    } catch (const TopologyError&) {
      return std::nullopt;
    }
    ++regions_cut;
  }
  std::sort(cut.begin(), cut.end());
  cut.erase(std::unique(cut.begin(), cut.end()), cut.end());

  Segmentation segmentation;
  CutResult pieces;
  try {
    pieces = cut_along_edges(TrackedMesh::from_input(component), cut);
  } catch (const TopologyError&) {  // a cut along a non-manifold edge
    return std::nullopt;
  }
  for (TrackedMesh& piece : split_tracked_components(pieces.mesh)) {
    if (!is_topological_disk(piece.mesh)) return std::nullopt;
    segmentation.charts.push_back(make_chart(std::move(piece), "flat", -1));
  }
  segmentation.cut_edges = std::move(cut);
  segmentation.diagnostics = {{"crease_regions", grown},
                              {"developable_unions", regions},
                              {"crease_regions_cut_to_disks", regions_cut},
                              {"charts", segmentation.charts.size()}};
  return segmentation;
}

}  // namespace fa
