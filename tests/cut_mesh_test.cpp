#include <gtest/gtest.h>

#include <numeric>

#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"

namespace fa {
namespace {

// Every face of the cut mesh, mapped back through parent_vertex, is the face it was cut from.
void expect_same_faces(const Mesh& before, const CutResult& cut) {
  ASSERT_EQ(cut.mesh.mesh.num_faces(), before.num_faces());
  ASSERT_EQ(cut.parent_vertex.size(), cut.mesh.mesh.positions.size());
  for (int f = 0; f < before.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = cut.mesh.mesh.faces[f][k];
      EXPECT_EQ(cut.parent_vertex[v], before.faces[f][k]);
      EXPECT_EQ(cut.mesh.vertex_source[v], before.faces[f][k]);
      EXPECT_TRUE(cut.mesh.mesh.positions[v].isApprox(before.positions[before.faces[f][k]]));
    }
}

TEST(CutMesh, TorusMeridianGivesACylinder) {
  const int around = 16, tube = 8;
  const Mesh torus = shapes::torus(2.0, 0.5, around, tube);
  std::vector<int> meridian(tube);
  std::iota(meridian.begin(), meridian.end(), 0);
  const CutResult cut = cut_along_cycle(TrackedMesh::from_input(torus), meridian);
  expect_same_faces(torus, cut);
  EXPECT_EQ(cut.mesh.mesh.num_vertices(), torus.num_vertices() + tube);
  const Mesh& mesh = cut.mesh.mesh;
  EXPECT_TRUE(find_manifold_defects(mesh, build_topology(mesh)).oriented_manifold());
  const std::vector<ComponentInfo> info = component_info(mesh);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].euler_characteristic, 0);
  EXPECT_EQ(info[0].boundary_loops, 2);
  EXPECT_EQ(info[0].genus, 0);

  // Cutting the cylinder again along a longitude path from one boundary to the other gives a disk.
  std::vector<int> longitude;
  for (int i = 0; i < around; ++i) longitude.push_back(i * tube);
  // Vertex 0 was duplicated by the first cut: the path ends at the copy on the other side.
  const int copy_of_0 = static_cast<int>(std::find(cut.parent_vertex.begin() + torus.num_vertices(),
                                                   cut.parent_vertex.end(), 0) -
                                         cut.parent_vertex.begin());
  longitude.push_back(copy_of_0);
  const CutResult disk = cut_along_path(cut.mesh, longitude);
  const std::vector<ComponentInfo> disk_info = component_info(disk.mesh.mesh);
  ASSERT_EQ(disk_info.size(), 1u);
  EXPECT_EQ(disk_info[0].euler_characteristic, 1);
  EXPECT_EQ(disk_info[0].boundary_loops, 1);
  EXPECT_TRUE(find_manifold_defects(disk.mesh.mesh, build_topology(disk.mesh.mesh)).oriented_manifold());
}

// The loops read off the cut edges must be those the side's own topology gives: a torus cut along
// one meridian (one side, two loops) and along two (two tubes, two loops each).
TEST(CutMesh, SideBoundaryLoopsMatchTheRebuiltSides) {
  const int around = 12, tube = 6;
  const Mesh torus = shapes::torus(2.0, 0.5, around, tube);
  const Topology topology = build_topology(torus);
  for (const std::vector<int>& at : {std::vector<int>{0}, std::vector<int>{0, around / 2}}) {
    std::vector<std::array<int, 2>> edges;
    for (int i : at)
      for (int t = 0; t < tube; ++t) edges.push_back({i * tube + t, i * tube + (t + 1) % tube});
    std::vector<char> flags(topology.num_edges(), 0);
    for (const auto& [a, b] : edges) flags[topology.find_edge(a, b)] = 1;
    const CutResult cut = cut_along_edges(TrackedMesh::from_input(torus), topology, edges);
    const ComponentLabels labels = connected_components(cut.mesh.mesh);
    ASSERT_EQ(labels.count, static_cast<int>(at.size()));
    for (int c = 0; c < labels.count; ++c) {
      std::vector<int> faces;
      for (int f = 0; f < torus.num_faces(); ++f)
        if (labels.face_component[f] == c) faces.push_back(f);
      const TrackedMesh side = extract_tracked_submesh(cut.mesh, faces);
      const auto expected = boundary_loops(side.mesh, build_topology(side.mesh));
      EXPECT_EQ(expected.size(), 2u);
      EXPECT_EQ(cut_side_boundary_loops(side.mesh, faces, topology, flags), expected);
    }
  }
}

TEST(CutMesh, InteriorSlitKeepsItsEndpoints) {
  const Mesh grid = shapes::grid(8, 8);
  // The middle row from x = 2 to x = 6: vertex (i, 4) has index 4 * 9 + i.
  const std::vector<int> slit = {38, 39, 40, 41, 42};
  const CutResult cut = cut_along_path(TrackedMesh::from_input(grid), slit);
  expect_same_faces(grid, cut);
  EXPECT_EQ(cut.mesh.mesh.num_vertices(), grid.num_vertices() + static_cast<int>(slit.size()) - 2);
  const std::vector<ComponentInfo> info = component_info(cut.mesh.mesh);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].euler_characteristic, 0);
  EXPECT_EQ(info[0].boundary_loops, 2);
  for (int v : {38, 42})
    EXPECT_EQ(std::count(cut.parent_vertex.begin(), cut.parent_vertex.end(), v), 1) << v;
}

TEST(CutMesh, PathAcrossADiskSplitsIt) {
  const Mesh grid = shapes::grid(4, 4);
  const std::vector<int> across = {10, 11, 12, 13, 14};  // row y = 2, boundary to boundary
  const CutResult cut = cut_along_path(TrackedMesh::from_input(grid), across);
  expect_same_faces(grid, cut);
  EXPECT_EQ(connected_components(cut.mesh.mesh).count, 2);
  EXPECT_EQ(cut.mesh.mesh.num_vertices(), grid.num_vertices() + 5);
}

TEST(CutMesh, RejectsWhatIsNotAnEdgePath) {
  const TrackedMesh grid = TrackedMesh::from_input(shapes::grid(4, 4));
  const std::vector<int> gap = {0, 2};
  EXPECT_THROW(cut_along_path(grid, gap), InputError);
  const std::vector<int> repeat = {0, 1, 0};
  EXPECT_THROW(cut_along_path(grid, repeat), InputError);
  const std::vector<int> short_cycle = {0, 1};
  EXPECT_THROW(cut_along_cycle(grid, short_cycle), InputError);
  const std::vector<int> outside = {0, 1000};
  EXPECT_THROW(cut_along_path(grid, outside), InputError);
}

}  // namespace
}  // namespace fa
