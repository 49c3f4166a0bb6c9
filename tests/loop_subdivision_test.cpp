// Loop subdivision (core/loop_subdivision) and the `subdivide` command: ×4 faces per level, the
// topology kept, the result deterministic, bad input refused.

#include <cmath>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/loop_subdivision.hpp"
#include "core/manifold_check.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "harness_fixtures.hpp"

namespace fa {
namespace {

TEST(LoopSubdivision, QuadruplesFacesAndKeepsTopology) {
  const Mesh closed = shapes::torus(2.0, 0.5, 12, 8);
  const Mesh open = shapes::disk(3, 10);
  for (const Mesh* mesh : {&closed, &open}) {
    for (int levels = 0; levels <= 2; ++levels) {
      const Mesh fine = loop_subdivide(*mesh, levels);
      EXPECT_EQ(fine.num_faces(), mesh->num_faces() << (2 * levels));
      EXPECT_EQ(euler_characteristic(fine), euler_characteristic(*mesh));
      const std::vector<ComponentInfo> before = component_info(*mesh), after = component_info(fine);
      ASSERT_EQ(after.size(), 1u);
      EXPECT_EQ(after[0].genus, before[0].genus);
      EXPECT_EQ(after[0].boundary_loops, before[0].boundary_loops);
      EXPECT_TRUE(find_manifold_defects(fine, build_topology(fine)).oriented_manifold());
      // Orientation kept: the enclosed volume of the closed torus keeps its sign.
      if (mesh == &closed) {
        EXPECT_GT(signed_volume(fine) * signed_volume(*mesh), 0.0);
      }
    }
  }
}

TEST(LoopSubdivision, FollowsLoopsRules) {
  // One level on the icosahedron (every vertex of valence 5): an old vertex moves to
  // (1 − α)·v + α/5·Σ neighbours with α = (40 − (3 + 2 cos(2π/5))²) / 64, and the vertex on an
  // edge (a, b) with opposite corners c, d is 3/8·(a + b) + 1/8·(c + d).
  const Mesh coarse = shapes::icosphere(0);
  const Mesh fine = loop_subdivide(coarse, 1);
  const double t = 3.0 + 2.0 * std::cos(2.0 * M_PI / 5.0);
  const double alpha = (40.0 - t * t) / 64.0;
  for (int v = 0; v < coarse.num_vertices(); ++v) {
    std::set<int> neighbours;
    for (const Face& f : coarse.faces)
      if (f[0] == v || f[1] == v || f[2] == v)
        for (const int w : f)
          if (w != v) neighbours.insert(w);
    ASSERT_EQ(neighbours.size(), 5u);
    Vec3 expected = (1.0 - alpha) * coarse.positions[v];
    for (const int w : neighbours) expected += alpha / 5.0 * coarse.positions[w];
    EXPECT_LT((fine.positions[v] - expected).norm(), 1e-12) << "vertex " << v;
  }
  const Face& f = coarse.faces[0];
  int d = -1;  // the corner opposite edge (f[0], f[1]) in its other face
  for (const Face& g : coarse.faces)
    if (g != f)
      for (int k = 0; k < 3; ++k)
        if (g[k] == f[1] && g[(k + 1) % 3] == f[0]) d = g[(k + 2) % 3];
  ASSERT_GE(d, 0);
  const Vec3 edge_point = 3.0 / 8.0 * (coarse.positions[f[0]] + coarse.positions[f[1]]) +
                          1.0 / 8.0 * (coarse.positions[f[2]] + coarse.positions[d]);
  double nearest = 1e300;
  for (const Vec3& p : fine.positions) nearest = std::min(nearest, (p - edge_point).norm());
  EXPECT_LT(nearest, 1e-12);
}

TEST(LoopSubdivision, IsDeterministic) {
  const Mesh mesh = shapes::torus(2.0, 0.5, 10, 6);
  const Mesh a = loop_subdivide(mesh, 2), b = loop_subdivide(mesh, 2);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(a.faces, b.faces);
  for (size_t v = 0; v < a.positions.size(); ++v) EXPECT_EQ(a.positions[v], b.positions[v]);
}

TEST(LoopSubdivision, RefusesNonManifoldInput) {
  Mesh bowtie;  // two triangles sharing one vertex and nothing else, plus a third on their edge
  bowtie.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 1)};
  bowtie.faces = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};
  EXPECT_THROW(loop_subdivide(bowtie, 1), InputError);
  EXPECT_THROW(loop_subdivide(shapes::cube(1), -1), InputError);
}

TEST(SubdivideCommand, WritesAPlyWithFourTimesTheFaces) {
  const testing::ScratchDir scratch;
  const std::string dir = scratch.path().string();
  testing::write_obj_file(shapes::torus(2.0, 0.5, 12, 8), scratch / "torus.obj");
  const testing::CliResult result = testing::run_cli("subdivide torus.obj -o fine.ply --levels 2", dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const ValidatedMesh fine = load_mesh(scratch / "fine.ply");
  EXPECT_EQ(fine.mesh.num_faces(), 12 * 8 * 2 * 16);
  EXPECT_EQ(euler_characteristic(fine.mesh), 0);
  EXPECT_TRUE(fine.report.warnings.empty());
  // Same input, same bytes.
  ASSERT_EQ(testing::run_cli("subdivide torus.obj -o again.ply --levels 2", dir).exit_code, 0);
  std::ifstream first(scratch / "fine.ply", std::ios::binary), second(scratch / "again.ply", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(first), {}), std::string(std::istreambuf_iterator<char>(second), {}));

  const testing::CliResult bad = testing::run_cli("subdivide torus.obj -o fine.obj", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("fine.obj"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace fa
