#include "core/hole_filling.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "core/errors.hpp"

namespace fa {
namespace {

using EdgeKey = std::pair<int, int>;
EdgeKey edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace

FilledHole fill_hole(TrackedMesh& tracked, std::span<const int> loop, const HoleFillingOptions& options) {
  Mesh& mesh = tracked.mesh;
  const int n = static_cast<int>(loop.size());
  if (n < 3) throw TopologyError("hole filling: a boundary loop of " + std::to_string(n) + " vertices cannot be filled");
  std::set<int> distinct(loop.begin(), loop.end());
  if (static_cast<int>(distinct.size()) != n)
    throw TopologyError("hole filling: the boundary loop through vertex " + std::to_string(loop[0]) +
                        " passes a vertex twice (split it into simple loops first)");
  for (int v : loop)
    if (v < 0 || v >= mesh.num_vertices())
      throw TopologyError("hole filling: loop vertex " + std::to_string(v) + " is not in the mesh");

  FilledHole hole;
  hole.boundary.assign(loop.begin(), loop.end());
  const auto add_vertex = [&](const Vec3& position) {
    const int v = mesh.num_vertices();
    mesh.positions.push_back(position);
    tracked.vertex_source.push_back(-1);
    hole.new_vertices.push_back(v);
    return v;
  };

  Vec3 centroid = Vec3::Zero();
  for (int v : loop) centroid += mesh.positions[v];
  const int centre = add_vertex(centroid / n);
  // The surface has a→b on its side, so the filler runs b→a.
  std::vector<Face> filler;
  for (int i = 0; i < n; ++i) filler.push_back({loop[(i + 1) % n], loop[i], centre});

  std::set<EdgeKey> boundary_edges;
  for (int i = 0; i < n; ++i) boundary_edges.insert(edge_key(loop[i], loop[(i + 1) % n]));
  for (int round = 0; round < options.subdivisions; ++round) {
    std::map<EdgeKey, int> midpoint;
    const auto split = [&](int a, int b) {
      const auto [it, inserted] = midpoint.try_emplace(edge_key(a, b), -1);
      if (inserted) it->second = add_vertex(0.5 * (mesh.positions[a] + mesh.positions[b]));
      return it->second;
    };
    std::vector<Face> refined;
    refined.reserve(4 * filler.size());
    for (Face face : filler) {
      // Rotate a boundary edge, if any, to corners 0-1: it stays whole.
      for (int k = 0; k < 3; ++k)
        if (boundary_edges.count(edge_key(face[k], face[(k + 1) % 3]))) {
          std::rotate(face.begin(), face.begin() + k, face.end());
          break;
        }
      const auto [p0, p1, p2] = face;
      const int m12 = split(p1, p2), m20 = split(p2, p0);
      if (boundary_edges.count(edge_key(p0, p1))) {
        refined.push_back({p0, p1, m12});
        refined.push_back({p0, m12, m20});
        refined.push_back({m20, m12, p2});
      } else {
        const int m01 = split(p0, p1);
        refined.push_back({p0, m01, m20});
        refined.push_back({m01, p1, m12});
        refined.push_back({m20, m12, p2});
        refined.push_back({m01, m12, m20});
      }
    }
    filler.swap(refined);
  }

  // Uniform Laplacian smoothing of the new vertices over the filler's own edges; the boundary
  // vertices stay fixed, so the patch relaxes towards a minimal-ish membrane.
  const int first_new = hole.new_vertices.front();
  const int new_count = static_cast<int>(hole.new_vertices.size());
  std::vector<std::vector<int>> neighbors(new_count);
  for (const Face& face : filler)
    for (int k = 0; k < 3; ++k) {
      const int a = face[k], b = face[(k + 1) % 3];
      if (a >= first_new) neighbors[a - first_new].push_back(b);
      if (b >= first_new) neighbors[b - first_new].push_back(a);
    }
  for (auto& list : neighbors) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  std::vector<Vec3> next(new_count);
  for (int it = 0; it < options.smoothing_iterations; ++it) {
    for (int i = 0; i < new_count; ++i) {
      Vec3 mean = Vec3::Zero();
      for (int w : neighbors[i]) mean += mesh.positions[w];
      next[i] = mean / static_cast<double>(neighbors[i].size());
    }
    for (int i = 0; i < new_count; ++i) mesh.positions[first_new + i] = next[i];
  }

  for (const Face& face : filler) {
    hole.new_faces.push_back(mesh.num_faces());
    mesh.faces.push_back(face);
    tracked.face_source.push_back(-1);
  }
  return hole;
}

}  // namespace fa
