#include "core/shapes_genus.hpp"

#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/topology.hpp"

namespace fa::shapes {
namespace {

// Taubin's lambda|mu smoothing with uniform weights: rounds corners without shrinking the shape.
void taubin_smooth(Mesh& mesh, int iterations) {
  const Topology topo = build_topology(mesh);
  std::vector<Vec3> next(mesh.positions.size());
  for (int it = 0; it < 2 * iterations; ++it) {
    const double factor = it % 2 == 0 ? 0.5 : -0.53;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      const auto neighbors = topo.vertex_neighbors.row(v);
      Vec3 mean = Vec3::Zero();
      for (int w : neighbors) mean += mesh.positions[w];
      next[v] = neighbors.empty() ? mesh.positions[v]
                                  : Vec3(mesh.positions[v] + factor * (mean / neighbors.size() - mesh.positions[v]));
    }
    mesh.positions.swap(next);
  }
}

}  // namespace

Mesh holed_plate(int nx, int ny, std::span<const CellRect> holes, double thickness, int wall_layers) {
  if (nx < 1 || ny < 1 || wall_layers < 1 || !(thickness > 0.0))
    throw InputError("holed_plate: grid size, wall layers and thickness must be positive");
  std::vector<char> solid(static_cast<size_t>(nx) * ny, 1);
  const auto cell = [&](int i, int j) -> char& { return solid[static_cast<size_t>(j) * nx + i]; };
  for (size_t h = 0; h < holes.size(); ++h) {
    const auto [x0, y0, x1, y1] = holes[h];
    if (x0 < 1 || y0 < 1 || x1 > nx - 1 || y1 > ny - 1 || x0 >= x1 || y0 >= y1)
      throw InputError("holed_plate: hole " + std::to_string(h) + " is empty or touches the border");
    for (int j = y0 - 1; j <= y1; ++j)
      for (int i = x0 - 1; i <= x1; ++i)
        if (!cell(i, j)) throw InputError("holed_plate: hole " + std::to_string(h) + " touches another hole");
    for (int j = y0; j < y1; ++j)
      for (int i = x0; i < x1; ++i) cell(i, j) = 0;
  }
  const auto is_solid = [&](int i, int j) { return i >= 0 && j >= 0 && i < nx && j < ny && cell(i, j); };

  // Vertex (grid point g, level l): level 0 is the top, wall_layers the bottom; the levels in
  // between exist only on the walls.
  Mesh mesh;
  const int levels = wall_layers + 1;
  std::vector<int> index(static_cast<size_t>(nx + 1) * (ny + 1) * levels, -1);
  const auto vertex = [&](int i, int j, int level) {
    int& id = index[(static_cast<size_t>(j) * (nx + 1) + i) * levels + level];
    if (id < 0) {
      id = mesh.num_vertices();
      mesh.positions.emplace_back(i, j, thickness * (0.5 - static_cast<double>(level) / wall_layers));
    }
    return id;
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!is_solid(i, j)) continue;
      const int t00 = vertex(i, j, 0), t10 = vertex(i + 1, j, 0), t11 = vertex(i + 1, j + 1, 0),
                t01 = vertex(i, j + 1, 0);
      const int b00 = vertex(i, j, wall_layers), b10 = vertex(i + 1, j, wall_layers),
                b11 = vertex(i + 1, j + 1, wall_layers), b01 = vertex(i, j + 1, wall_layers);
      mesh.faces.push_back({t00, t10, t11});
      mesh.faces.push_back({t00, t11, t01});
      mesh.faces.push_back({b00, b11, b10});
      mesh.faces.push_back({b00, b01, b11});
      // The cell's sides in counter-clockwise order (solid on the left); a wall where the cell
      // across is empty.
      const std::array<std::array<int, 4>, 4> sides = {{{i, j, i + 1, j},
                                                         {i + 1, j, i + 1, j + 1},
                                                         {i + 1, j + 1, i, j + 1},
                                                         {i, j + 1, i, j}}};
      const std::array<std::array<int, 2>, 4> across = {{{i, j - 1}, {i + 1, j}, {i, j + 1}, {i - 1, j}}};
      for (int s = 0; s < 4; ++s) {
        if (is_solid(across[s][0], across[s][1])) continue;
        const auto [pi, pj, qi, qj] = sides[s];
        for (int l = 0; l < wall_layers; ++l) {
          const int p_up = vertex(pi, pj, l), q_up = vertex(qi, qj, l);
          const int p_down = vertex(pi, pj, l + 1), q_down = vertex(qi, qj, l + 1);
          mesh.faces.push_back({q_up, p_up, p_down});
          mesh.faces.push_back({q_up, p_down, q_down});
        }
      }
    }
  return mesh;
}

Mesh double_torus(int resolution) {
  const int r = std::max(resolution, 1);
  // Two square holes of r x r cells, r/2 (at least one) cell of rim around and between them.
  const int rim = std::max(1, r / 2);
  const std::array<CellRect, 2> holes = {{{rim, rim, rim + r, rim + r}, {2 * rim + r, rim, 2 * rim + 2 * r, rim + r}}};
  Mesh mesh = holed_plate(3 * rim + 2 * r, 2 * rim + r, holes, 0.6 * (2 * rim + r) / 2.0, std::max(1, r / 2));
  const double scale = 2.0 / (2 * rim + r);
  for (Vec3& p : mesh.positions) p *= scale;
  taubin_smooth(mesh, 10);
  return mesh;
}

Mesh genus3_plate(int resolution) {
  const int r = std::max(resolution, 1);
  const std::array<CellRect, 3> holes = {
      {{1, 1, 1 + r, 1 + r}, {2 + r, 1, 2 + 2 * r, 1 + r}, {3 + 2 * r, 1, 3 + 3 * r, 1 + r}}};
  Mesh mesh = holed_plate(4 + 3 * r, 2 + r, holes, 0.5, 1);
  const double scale = 1.0 / (2 + r);
  for (Vec3& p : mesh.positions) p *= scale;
  return mesh;
}

}  // namespace fa::shapes
