#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/mesh_paths.hpp"
#include "core/nonseparating_loop.hpp"
#include "core/shapes.hpp"
#include "core/shapes_genus.hpp"
#include "core/topology.hpp"
#include "core/tree_cotree.hpp"

namespace fa {
namespace {

// A simple edge cycle whose cut leaves one component with two more boundary loops and one
// handle less.
void expect_nonseparating_cycle(const Mesh& mesh, const std::vector<int>& cycle, int genus) {
  ASSERT_GE(cycle.size(), 3u);
  EXPECT_EQ(std::set<int>(cycle.begin(), cycle.end()).size(), cycle.size()) << "not simple";
  const Topology topo = build_topology(mesh);
  for (size_t i = 0; i < cycle.size(); ++i) EXPECT_GE(topo.find_edge(cycle[i], cycle[(i + 1) % cycle.size()]), 0);
  const CutResult cut = cut_along_cycle(TrackedMesh::from_input(mesh), cycle);
  const std::vector<ComponentInfo> info = component_info(cut.mesh.mesh);
  ASSERT_EQ(info.size(), 1u) << "the loop separates";
  EXPECT_EQ(info[0].boundary_loops, 2);
  EXPECT_EQ(info[0].genus, genus - 1);
}

// The loop T(u) + uv + T(v) without the stem the two tree paths share from the root: a simple cycle.
std::vector<int> tree_loop(const EdgePaths& tree, int u, int v) {
  const std::vector<int> walk = extract_edge_path(tree, u), back = extract_edge_path(tree, v);
  size_t stem = 0;
  while (stem + 1 < walk.size() && stem + 1 < back.size() && walk[stem + 1] == back[stem + 1]) ++stem;
  std::vector<int> cycle(walk.begin() + static_cast<long>(stem), walk.end());
  for (size_t i = back.size() - 1; i > stem; --i) cycle.push_back(back[i]);
  return cycle;
}

// Through a vertex of the outer equator of a torus the shortest nonseparating loop is the
// meridian ring of edges there: 2 n r sin(pi / n) for n tube segments.
TEST(NonseparatingLoop, TorusGivesTheMeridian) {
  const double r = 0.5;
  const int tube = 24;
  const Mesh torus = shapes::torus(2.0, r, 64, tube);
  int outer = 0;
  for (int v = 0; v < torus.num_vertices(); ++v)
    if (torus.positions[v].head<2>().norm() > torus.positions[outer].head<2>().norm()) outer = v;
  const std::vector<int> loop = shortest_nonseparating_loop(torus, build_topology(torus), outer);
  expect_nonseparating_cycle(torus, loop, 1);
  EXPECT_NE(std::find(loop.begin(), loop.end(), outer), loop.end());
  EXPECT_NEAR(polyline_length(torus, loop, true), 2.0 * tube * r * std::sin(M_PI / tube), 1e-9);
}

// Checks the greedy claim against brute force: over every edge outside the shortest-path tree,
// the loop T(u) + uv + T(v) that is nonseparating and shortest is as long as the one returned.
TEST(NonseparatingLoop, MatchesBruteForceOnACoarseDoubleTorus) {
  const Mesh mesh = shapes::double_torus(3);
  const Topology topo = build_topology(mesh);
  for (int base : {0, mesh.num_vertices() / 3, mesh.num_vertices() - 1}) {
    SCOPED_TRACE(base);
    const std::vector<int> loop = shortest_nonseparating_loop(mesh, topo, base);
    expect_nonseparating_cycle(mesh, loop, 2);
    const int source[1] = {base};
    const EdgePaths tree = shortest_edge_paths(mesh, topo, source);
    double best = std::numeric_limits<double>::infinity();
    for (int e = 0; e < topo.num_edges(); ++e) {
      const auto [u, v] = topo.edges[e];
      if (tree.predecessor[u] == v || tree.predecessor[v] == u) continue;
      const std::vector<int> cycle = tree_loop(tree, u, v);
      const CutResult cut = cut_along_cycle(TrackedMesh::from_input(mesh), cycle);
      if (component_info(cut.mesh.mesh).size() != 1) continue;
      best = std::min(best, tree.distance[u] + tree.distance[v] + (mesh.positions[u] - mesh.positions[v]).norm());
    }
    // The returned cycle is σ(e) without its stem from the base to the vertex nearest to it.
    double stem = std::numeric_limits<double>::infinity();
    for (int v : loop) stem = std::min(stem, tree.distance[v]);
    EXPECT_NEAR(polyline_length(mesh, loop, true) + 2.0 * stem, best, 1e-9);
  }
}

TEST(NonseparatingLoop, EverySurfaceOfGenusAboveZeroGetsOne) {
  const Mesh plate = shapes::genus3_plate(4);
  expect_nonseparating_cycle(plate, shortest_nonseparating_loop(plate, build_topology(plate), 7), 3);
  const Mesh sphere = shapes::icosphere(2);
  EXPECT_TRUE(shortest_nonseparating_loop(sphere, build_topology(sphere), 0).empty());
}

// T has V - 1 edges and C* F - 1 (spanning trees), disjoint, so by Euler's formula 2g edges are
// left in neither; each of them closes a nonseparating loop with T.
TEST(TreeCotree, LeavesTwoGEdgesOnClosedSurfacesAndSpansTheFaces) {
  const std::pair<Mesh, int> cases[] = {{shapes::icosphere(2), 0},
                                        {shapes::torus(2.0, 0.5, 20, 9), 1},
                                        {shapes::double_torus(3), 2},
                                        {shapes::genus3_plate(3), 3}};
  for (const auto& [mesh, genus] : cases) {
    SCOPED_TRACE(genus);
    const Topology topo = build_topology(mesh);
    const TreeCotree tc = greedy_tree_cotree(mesh, topo, mesh.num_vertices() / 2);
    int tree_edges = 0, cotree_edges = 0, left = 0;
    for (int e = 0; e < topo.num_edges(); ++e) {
      EXPECT_FALSE(tc.in_tree[e] && tc.in_cotree[e]) << "edge " << e << " in T and C*";
      tree_edges += tc.in_tree[e];
      cotree_edges += tc.in_cotree[e];
      left += !tc.in_tree[e] && !tc.in_cotree[e];
    }
    EXPECT_EQ(tree_edges, mesh.num_vertices() - 1);
    EXPECT_EQ(cotree_edges, mesh.num_faces() - 1);
    EXPECT_EQ(left, 2 * genus);
    // What the construction is for: the loop each leftover edge closes with T does not separate.
    for (int e = 0; e < topo.num_edges(); ++e) {
      if (tc.in_tree[e] || tc.in_cotree[e]) continue;
      expect_nonseparating_cycle(mesh, tree_loop(tc.tree, topo.edges[e][0], topo.edges[e][1]), genus);
    }
  }
  EXPECT_THROW(greedy_tree_cotree(shapes::icosphere(1), build_topology(shapes::icosphere(1)), -1), InputError);
}

TEST(NonseparatingLoop, RejectsOpenSurfacesAndBadVertices) {
  Mesh holed = shapes::torus(2.0, 0.6, 16, 8);
  holed.faces.pop_back();
  EXPECT_THROW(shortest_nonseparating_loop(holed, build_topology(holed), 0), TopologyError);
  EXPECT_THROW(shortest_nonseparating_loop(holed, build_topology(holed), -1), InputError);
}

}  // namespace
}  // namespace fa
