#include "segmenters/crease_charts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "segmenters/crease_profile.hpp"
#include "segmenters/disk_cut.hpp"

namespace fa {
namespace {

double cos_degrees(double degrees) { return std::cos(degrees * std::numbers::pi / 180.0); }

// Twice the area times the unit normal of face f.
Vec3 area_normal(const Mesh& mesh, int f) {
  const Face& face = mesh.faces[f];
  return (mesh.positions[face[1]] - mesh.positions[face[0]]).cross(mesh.positions[face[2]] - mesh.positions[face[0]]);
}

// Per face its region, grown from the largest faces first across edges that are not sharp, each
// region within its cone. Faces without a normal (zero area) go to a region next to them.
std::vector<int> grow_regions(const Mesh& mesh, const Topology& topology, const CreaseChartOptions& options) {
  const int n = mesh.num_faces();
  std::vector<Vec3> normal(n);
  std::vector<double> area(n);
  for (int f = 0; f < n; ++f) {
    const Vec3 cross = area_normal(mesh, f);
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

// Per region label 0 .. regions-1 its faces (ascending) and area.
struct RegionFaces {
  std::vector<std::vector<int>> faces;
  std::vector<double> area;
};
RegionFaces region_faces(const Mesh& mesh, const std::vector<int>& label, int regions) {
  RegionFaces table{std::vector<std::vector<int>>(regions), std::vector<double>(regions, 0.0)};
  for (int f = 0; f < mesh.num_faces(); ++f) {
    table.area[label[f]] += face_area(mesh, f);
    table.faces[label[f]].push_back(f);
  }
  return table;
}

// The largest |2π − Σ 3D corner angles| over the inner (not boundary) vertices of `mesh`.
double angle_defect_at_inner_vertices(const Mesh& mesh) {
  const Topology topology = build_topology(mesh);
  const std::vector<double> defect = vertex_angle_defects(mesh);
  const std::vector<char> on_boundary = boundary_vertices(topology);
  double worst = 0.0;
  for (int v = 0; v < static_cast<int>(mesh.positions.size()); ++v)
    if (!on_boundary[v] && topology.vertex_faces.row_size(v) > 0) worst = std::max(worst, std::abs(defect[v]));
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
    const RegionFaces table = region_faces(mesh, label, regions);
    const std::vector<double>& area = table.area;
    const std::vector<std::vector<int>>& faces = table.faces;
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
}

// The smallest cosine between a face's normal and the faces' area-weighted mean normal: the
// faces' normal cone.
double normal_cone_cosine(const Mesh& mesh, std::span<const int> faces) {
  Vec3 sum = Vec3::Zero();
  for (int f : faces) sum += area_normal(mesh, f);
  if (!(sum.norm() > 0.0)) return -1.0;
  const Vec3 axis = sum.normalized();
  double worst = 1.0;
  for (int f : faces) {
    const Vec3 n = area_normal(mesh, f);
    if (n.norm() > 0.0) worst = std::min(worst, axis.dot(n.normalized()));
  }
  return worst;
}

// Regions under `small_region_share` of the component's area, smallest first, join the neighbour
// they share the longest border with among those where the union keeps the larger region's Euler
// characteristic (a disk stays a disk, a plate with holes keeps its holes) and all its normals
// within `merge_cone_degrees` of their mean: a height field over that plane, which unfolds without
// folding and with little stretch. Fillets, chamfers and the slivers that a coarse tessellation
// leaves between creases cost a chart and a seam each otherwise.
void merge_small_regions(const Mesh& mesh, const Topology& topology, const CreaseChartOptions& options,
                         std::vector<int>& label) {
  const double cone = cos_degrees(options.merge_cone_degrees);
  double total = 0.0;
  for (int f = 0; f < mesh.num_faces(); ++f) total += face_area(mesh, f);
  std::vector<char> stuck;
  for (bool merged = true; merged;) {
    merged = false;
    const int regions = *std::max_element(label.begin(), label.end()) + 1;
    stuck.resize(regions, 0);
    const RegionFaces table = region_faces(mesh, label, regions);
    const std::vector<double>& area = table.area;
    const std::vector<std::vector<int>>& faces = table.faces;
    std::vector<int> order;
    for (int r = 0; r < regions; ++r)
      if (!faces[r].empty() && !stuck[r] && area[r] < options.small_region_share * total) order.push_back(r);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] < area[b]; });
    for (int r : order) {
      std::vector<std::pair<double, int>> border;  // (minus shared length, neighbour)
      for (int f : faces[r])
        for (int k = 0; k < 3; ++k) {
          const int g = topology.face_neighbors[f][k];
          if (g < 0 || label[g] == r) continue;
          const auto& [a, b] = topology.edges[topology.face_edges[f][k]];
          border.push_back({-(mesh.positions[a] - mesh.positions[b]).norm(), label[g]});
        }
      std::sort(border.begin(), border.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
      std::vector<std::pair<double, int>> shared;
      for (const auto& [length, q] : border)
        if (!shared.empty() && shared.back().second == q) shared.back().first += length;
        else shared.push_back({length, q});
      std::stable_sort(shared.begin(), shared.end());
      for (const auto& [length, q] : shared) {
        std::vector<int> both = faces[q];
        both.insert(both.end(), faces[r].begin(), faces[r].end());
        if (normal_cone_cosine(mesh, both) < cone) continue;
        const int larger = area[q] >= area[r] ? q : r;
        if (euler_characteristic(extract_submesh(mesh, both).mesh) <
            euler_characteristic(extract_submesh(mesh, faces[larger]).mesh))
          continue;
        for (int f : faces[r]) label[f] = q;
        merged = true;
        break;
      }
      if (merged) break;
      stuck[r] = 1;
    }
  }
}

// Labels 0 .. count-1 again, in order of first face.
void renumber_regions(std::vector<int>& label) {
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
  renumber_regions(label);
  const int developable = *std::max_element(label.begin(), label.end()) + 1;
  if (options.small_region_share > 0.0) merge_small_regions(component, topology, options, label);
  renumber_regions(label);
  const int regions = *std::max_element(label.begin(), label.end()) + 1;

  std::vector<std::array<int, 2>> cut;
  for (int e = 0; e < topology.num_edges(); ++e) {
    const std::span<const int> faces = topology.edge_faces.row(e);
    if (faces.size() == 2 && label[faces[0]] != label[faces[1]]) cut.push_back(topology.edges[e]);
  }
  int regions_cut = 0;
  for (const std::vector<int>& faces : region_faces(component, label, regions).faces) {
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
                              {"developable_unions", developable},
                              {"after_small_regions_merged", regions},
                              {"crease_regions_cut_to_disks", regions_cut},
                              {"charts", segmentation.charts.size()}};
  return segmentation;
}

}  // namespace fa
