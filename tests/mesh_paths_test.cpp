#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh_paths.hpp"
#include "core/shapes.hpp"

namespace fa {
namespace {

// On a grid whose quads are split along one diagonal, the edge distance between two vertices is
// known in closed form: diagonal steps along the split direction, axis steps for the rest.
TEST(MeshPaths, GridDistancesAreExact) {
  const Mesh grid = shapes::grid(6, 6, 6.0, 6.0);
  const Topology topo = build_topology(grid);
  const int source[1] = {0};
  const EdgePaths paths = shortest_edge_paths(grid, topo, source);
  for (int v = 0; v < grid.num_vertices(); ++v) {
    const double dx = grid.positions[v].x(), dy = grid.positions[v].y();
    const double straight = std::abs(dx - dy), diagonal = std::min(dx, dy);
    const double expected = straight + std::sqrt(2.0) * diagonal;
    // Which diagonal the grid uses is its own choice; the other one gives the plain L1 distance.
    EXPECT_TRUE(std::abs(paths.distance[v] - expected) < 1e-9 || std::abs(paths.distance[v] - (dx + dy)) < 1e-9)
        << "vertex " << v;
    const std::vector<int> path = extract_edge_path(paths, v);
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(path.front(), 0);
    EXPECT_EQ(path.back(), v);
    EXPECT_NEAR(polyline_length(grid, path, false), paths.distance[v], 1e-9);
    for (size_t i = 0; i + 1 < path.size(); ++i) EXPECT_GE(topo.find_edge(path[i], path[i + 1]), 0);
  }
}

TEST(MeshPaths, MultiSourceTakesTheNearest) {
  const Mesh grid = shapes::grid(10, 1, 10.0, 1.0);
  const Topology topo = build_topology(grid);
  const int sources[2] = {0, 10};  // both ends of the bottom row
  const EdgePaths paths = shortest_edge_paths(grid, topo, sources);
  for (int i = 0; i <= 10; ++i) EXPECT_NEAR(paths.distance[i], std::min(i, 10 - i), 1e-12);
}

TEST(MeshPaths, RestrictionToFacesAndVertices) {
  const Mesh grid = shapes::grid(4, 1, 4.0, 1.0);  // 2 x 5 vertices, 8 faces
  const Topology topo = build_topology(grid);
  // Only faces touching the first row of quads [0, 1]: the rest cannot be walked.
  std::vector<char> faces(grid.num_faces(), 0);
  for (int f = 0; f < grid.num_faces(); ++f) {
    double max_x = 0.0;
    for (int v : grid.faces[f]) max_x = std::max(max_x, grid.positions[v].x());
    faces[f] = max_x <= 1.0;
  }
  EdgePathOptions options;
  options.allowed_faces = faces;
  const int source[1] = {0};
  const EdgePaths restricted = shortest_edge_paths(grid, topo, source, options);
  for (int v = 0; v < grid.num_vertices(); ++v)
    EXPECT_EQ(std::isfinite(restricted.distance[v]), grid.positions[v].x() <= 1.0) << v;

  // Forbidding the bottom vertex at x = 2 forces the path over the top row.
  int blocked = -1, target = -1;
  for (int v = 0; v < grid.num_vertices(); ++v) {
    if (grid.positions[v].isApprox(Vec3(2, 0, 0))) blocked = v;
    if (grid.positions[v].isApprox(Vec3(4, 0, 0))) target = v;
  }
  std::vector<char> vertices(grid.num_vertices(), 1);
  vertices[blocked] = 0;
  EdgePathOptions around;
  around.allowed_vertices = vertices;
  const std::vector<int> path = shortest_edge_path(grid, topo, 0, target, around);
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(std::count(path.begin(), path.end(), blocked), 0);
  EXPECT_GT(polyline_length(grid, path, false), 4.0 + 1e-9);

  EXPECT_TRUE(shortest_edge_path(grid, topo, 0, target, options).empty());
}

TEST(MeshPaths, StopsAtTheFirstTarget) {
  const Mesh grid = shapes::grid(10, 1, 10.0, 1.0);
  const Topology topo = build_topology(grid);
  const int source[1] = {0};
  const int targets[2] = {7, 3};
  EdgePathOptions options;
  options.targets = targets;
  const EdgePaths paths = shortest_edge_paths(grid, topo, source, options);
  EXPECT_EQ(paths.reached_target, 3);
}

TEST(MeshPaths, StopsOnceEveryWantedVertexIsSettled) {
  const Mesh grid = shapes::grid(10, 1, 10.0, 1.0);  // bottom row 0..10, top row 11..21
  const Topology topo = build_topology(grid);
  const int source[1] = {0};
  const EdgePaths full = shortest_edge_paths(grid, topo, source, {});
  const int wanted[2] = {6, 3};
  EdgePathOptions options;
  options.wanted = wanted;
  const EdgePaths paths = shortest_edge_paths(grid, topo, source, options);
  EXPECT_EQ(paths.reached_target, -1);
  for (int v : wanted) {
    EXPECT_EQ(paths.distance[v], full.distance[v]) << v;
    EXPECT_EQ(extract_edge_path(paths, v), extract_edge_path(full, v)) << v;
  }
  EXPECT_FALSE(std::isfinite(paths.distance[10]));  // beyond the farther wanted vertex: never reached
}

TEST(MeshPaths, TerminalVerticesAreReachedButNotCrossed) {
  const Mesh grid = shapes::grid(4, 1, 4.0, 1.0);  // bottom row 0..4, top row 5..9
  const Topology topo = build_topology(grid);
  std::vector<char> terminal(grid.num_vertices(), 0);
  terminal[2] = terminal[7] = 1;  // the column x = 2 is a wall that can be reached only
  EdgePathOptions options;
  options.terminal_vertices = terminal;
  const int source[1] = {0};
  const EdgePaths paths = shortest_edge_paths(grid, topo, source, options);
  EXPECT_NEAR(paths.distance[2], 2.0, 1e-12);
  EXPECT_TRUE(std::isfinite(paths.distance[7]));
  for (int v : {3, 4, 8, 9}) EXPECT_FALSE(std::isfinite(paths.distance[v])) << v;
}

}  // namespace
}  // namespace fa
