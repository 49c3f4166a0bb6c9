#include <gtest/gtest.h>

#include <numeric>

#include "core/close_boundaries.hpp"
#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/hole_filling.hpp"
#include "core/manifold_check.hpp"
#include "core/shapes.hpp"
#include "core/shapes_genus.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

void expect_closed_manifold(const Mesh& mesh, int genus) {
  EXPECT_TRUE(find_manifold_defects(mesh, build_topology(mesh)).closed_oriented_manifold());
  const std::vector<ComponentInfo> info = component_info(mesh);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].boundary_loops, 0);
  EXPECT_EQ(info[0].genus, genus);
}

// The unflagged faces, mapped to input vertices, are exactly the input faces in order.
void expect_input_faces_kept(const Mesh& input, const TrackedMesh& tracked) {
  std::vector<Face> kept;
  for (int f = 0; f < tracked.mesh.num_faces(); ++f) {
    if (tracked.is_filler(f)) {
      for (int v : tracked.mesh.faces[f]) {
        if (tracked.vertex_source[v] >= 0) {
          EXPECT_TRUE(tracked.mesh.positions[v].isApprox(input.positions[tracked.vertex_source[v]]));
        }
      }
      continue;
    }
    EXPECT_EQ(tracked.face_source[f], static_cast<int>(kept.size()));
    Face mapped;
    for (int k = 0; k < 3; ++k) mapped[k] = tracked.vertex_source[tracked.mesh.faces[f][k]];
    kept.push_back(mapped);
  }
  EXPECT_EQ(kept, input.faces);
}

TEST(HoleFilling, OpenCylinderBecomesASphere) {
  const int segments = 12;
  const Mesh cylinder = shapes::open_cylinder(1.0, 2.0, segments, 3);
  TrackedMesh tracked = TrackedMesh::from_input(cylinder);
  const std::vector<FilledHole> holes = close_boundaries(tracked);
  ASSERT_EQ(holes.size(), 2u);
  expect_closed_manifold(tracked.mesh, 0);
  expect_input_faces_kept(cylinder, tracked);
  for (const FilledHole& hole : holes) {
    // Fan of n faces, then 1→3 along the rim and 1→4 inside, twice: n (3 + ...) faces.
    // Round 1: n rim faces → 3n (n rim, 2n inner); round 2: n rim → 3n, 2n inner → 8n.
    EXPECT_EQ(hole.new_faces.size(), static_cast<size_t>(11 * segments));
    for (int f : hole.new_faces) EXPECT_TRUE(tracked.is_filler(f));
    for (int v : hole.new_vertices) {
      EXPECT_EQ(tracked.vertex_source[v], -1);
      // The filler of a planar circular boundary stays in the boundary's plane and inside it.
      const Vec3& p = tracked.mesh.positions[v];
      const double z = tracked.mesh.positions[hole.boundary[0]].z();
      EXPECT_NEAR(p.z(), z, 1e-9);
      EXPECT_LT(std::hypot(p.x(), p.y()), 1.0);
    }
  }
  // Filler faces point the same way as the surface: the closed mesh has positive volume.
  double volume = 0.0;
  for (const Face& t : tracked.mesh.faces)
    volume += tracked.mesh.positions[t[0]].dot(tracked.mesh.positions[t[1]].cross(tracked.mesh.positions[t[2]])) / 6.0;
  EXPECT_GT(volume, 0.9 * 2.0 * 3.0);  // a 12-gon prism of height 2: 2 * 3 = 6
}

TEST(HoleFilling, SubdivisionRoundsAndSmoothingAreOptions) {
  const Mesh disk = shapes::disk(2, 8);
  for (int rounds : {0, 1, 3}) {
    TrackedMesh tracked = TrackedMesh::from_input(disk);
    HoleFillingOptions options;
    options.subdivisions = rounds;
    const std::vector<FilledHole> holes = close_boundaries(tracked, options);
    ASSERT_EQ(holes.size(), 1u);
    expect_closed_manifold(tracked.mesh, 0);
    expect_input_faces_kept(disk, tracked);
    // Euler: the filled disk is a sphere, so the new vertices and faces balance: F_new = 2 V_new + n - 2.
    EXPECT_EQ(holes[0].new_faces.size(), 2 * holes[0].new_vertices.size() + 8 - 2);
  }
}

TEST(HoleFilling, CutAndFillReducesGenus) {
  const Mesh torus = shapes::torus(2.0, 0.5, 16, 8);
  std::vector<int> meridian(8);
  std::iota(meridian.begin(), meridian.end(), 0);
  CutResult cut = cut_along_cycle(TrackedMesh::from_input(torus), meridian);
  close_boundaries(cut.mesh);
  expect_closed_manifold(cut.mesh.mesh, 0);
  expect_input_faces_kept(torus, cut.mesh);
}

TEST(HoleFilling, PinchedBoundaryIsRejected) {
  // Two squares touching at one corner: the boundary passes the corner twice.
  Mesh bowtie;
  bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}};
  bowtie.faces = {{0, 1, 2}, {0, 2, 3}, {2, 4, 5}, {2, 5, 6}};
  TrackedMesh tracked = TrackedMesh::from_input(bowtie);
  EXPECT_THROW(close_boundaries(tracked), TopologyError);
}

TEST(HoleFilling, RejectsBadLoops) {
  TrackedMesh tracked = TrackedMesh::from_input(shapes::grid(2, 2));
  const std::vector<int> two = {0, 1};
  EXPECT_THROW(fill_hole(tracked, two), TopologyError);
  const std::vector<int> repeated = {0, 1, 2, 1};
  EXPECT_THROW(fill_hole(tracked, repeated), TopologyError);
}

}  // namespace
}  // namespace fa
