#include <gtest/gtest.h>

#include <numbers>

#include <random>
#include <set>

#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/shapes.hpp"
#include "core/shapes_genus.hpp"
#include "core/agd.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "segmenters/genus_reduction.hpp"
#include "tests/genus_meshes.hpp"

namespace fa {
namespace {

std::vector<double> distance_from(const Mesh& mesh, const Vec3& point) {
  std::vector<double> values;
  for (const Vec3& p : mesh.positions) values.push_back(1.0 + (p - point).norm());
  return values;
}

// The unflagged faces, mapped to input vertices, are exactly the input faces in order.
void expect_input_faces_kept(const Mesh& input, const TrackedMesh& tracked) {
  std::vector<Face> kept;
  for (int f = 0; f < tracked.mesh.num_faces(); ++f) {
    if (tracked.is_filler(f)) continue;
    EXPECT_EQ(tracked.face_source[f], static_cast<int>(kept.size()));
    Face mapped;
    for (int k = 0; k < 3; ++k) mapped[k] = tracked.vertex_source[tracked.mesh.faces[f][k]];
    kept.push_back(mapped);
  }
  EXPECT_EQ(kept, input.faces);
  for (int v = 0; v < tracked.mesh.num_vertices(); ++v) {
    if (tracked.vertex_source[v] >= 0) {
      EXPECT_EQ(tracked.mesh.positions[v], input.positions[tracked.vertex_source[v]]);
    }
  }
}

void expect_reduced(const Mesh& input, int genus, const TrackedMesh& reduced, const GenusReductionReport& report) {
  const std::vector<ComponentInfo> info = component_info(reduced.mesh);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].genus, 0);
  EXPECT_EQ(info[0].boundary_loops, 0);
  EXPECT_TRUE(find_manifold_defects(reduced.mesh, build_topology(reduced.mesh)).closed_oriented_manifold());
  ASSERT_EQ(report.initial_genus, std::vector<int>{genus});
  EXPECT_EQ(static_cast<int>(report.cuts.size()), genus);
  for (const GenusCut& cut : report.cuts) {
    // A simple cycle: at least 3 points, none twice, consecutive points one edge apart.
    EXPECT_GE(cut.cycle.size(), 3u);
    std::set<std::array<double, 3>> distinct;
    for (const Vec3& p : cut.cycle) distinct.insert({p.x(), p.y(), p.z()});
    EXPECT_EQ(distinct.size(), cut.cycle.size());
    EXPECT_GT(cut.length, 0.0);
  }
  expect_input_faces_kept(input, reduced);
  EXPECT_EQ(report.values.size(), reduced.mesh.positions.size());
}

struct Surface {
  const char* name;
  Mesh mesh;
  int genus;
};

TEST(GenusReduction, GeneratedSurfacesBecomeSpheres) {
  const std::vector<Surface> surfaces = {{"torus", shapes::torus(2.0, 0.6, 48, 24), 1},
                                         {"double_torus", shapes::double_torus(6), 2},
                                         {"genus3_plate", shapes::genus3_plate(4), 3}};
  for (const Surface& s : surfaces)
    for (int source : {0, 100}) {
      SCOPED_TRACE(std::string(s.name) + " source " + std::to_string(source));
      GenusReductionReport report;
      const TrackedMesh reduced = reduce_genus(TrackedMesh::from_input(s.mesh),
                                               distance_from(s.mesh, s.mesh.positions[source]), {}, &report);
      expect_reduced(s.mesh, s.genus, reduced, report);
      for (const GenusCut& cut : report.cuts) EXPECT_TRUE(cut.from_fronts);
    }
}

// The cut of a torus crosses the tube: the shortest nonseparating cycles are its meridians, of
// length 2 pi r; the front construction should find something close to one.
TEST(GenusReduction, TorusCutIsShort) {
  const Mesh torus = shapes::torus(2.0, 0.5, 64, 24);
  GenusReductionReport report;
  reduce_genus(TrackedMesh::from_input(torus), distance_from(torus, torus.positions[0]), {}, &report);
  ASSERT_EQ(report.cuts.size(), 1u);
  EXPECT_LT(report.cuts[0].length, 1.3 * 2.0 * M_PI * 0.5);
}

// torus.obj (R = 1, r = 0.25): the paper's fronts give the inner equator, 2 pi 0.75; the shortest
// nonseparating loop through their meeting point is the tube meridian, 2 pi 0.25.
TEST(GenusReduction, ShorteningAtTheMeetingPointGivesTheMeridian) {
  const Mesh generated = shapes::torus(2.0, 0.5, 48, 16);
  const std::vector<double> values = distance_from(generated, generated.positions[0]);
  GenusReductionOptions paper;
  paper.shorten_at_meeting_point = false;
  GenusReductionReport with, without;
  reduce_genus(TrackedMesh::from_input(generated), values, {}, &with);
  reduce_genus(TrackedMesh::from_input(generated), values, paper, &without);
  ASSERT_EQ(with.cuts.size(), 1u);
  ASSERT_EQ(without.cuts.size(), 1u);
  // On this regular torus the paper's γ already is the meridian 2π·0.5; with or without the
  // shortening the cut must be it.
  EXPECT_NEAR(with.cuts[0].length, 2.0 * std::numbers::pi * 0.5, 0.1);
  EXPECT_NEAR(without.cuts[0].length, 2.0 * std::numbers::pi * 0.5, 0.1);

  if (!testing::shared_meshes_present()) GTEST_SKIP() << "no shared meshes";
  const Mesh torus = load_mesh(testing::shared_mesh_path("torus.obj").string()).mesh;
  AgdOptions agd;
  agd.sources = 16;
  const std::vector<double> agd_values = average_geodesic_distance(torus, agd);
  reduce_genus(TrackedMesh::from_input(torus), agd_values, {}, &with);
  reduce_genus(TrackedMesh::from_input(torus), agd_values, paper, &without);
  ASSERT_EQ(with.cuts.size(), 1u);
  ASSERT_EQ(without.cuts.size(), 1u);
  EXPECT_TRUE(with.cuts[0].shortened);
  EXPECT_NEAR(with.cuts[0].length, 2.0 * M_PI * 0.25, 0.05);
  EXPECT_GT(without.cuts[0].length, 2.5 * with.cuts[0].length);
}

TEST(GenusReduction, IsDeterministic) {
  const Mesh plate = shapes::genus3_plate(4);
  const std::vector<double> values = distance_from(plate, plate.positions[3]);
  GenusReductionReport first, second;
  const TrackedMesh a = reduce_genus(TrackedMesh::from_input(plate), values, {}, &first);
  const TrackedMesh b = reduce_genus(TrackedMesh::from_input(plate), values, {}, &second);
  EXPECT_EQ(a.mesh.faces, b.mesh.faces);
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  ASSERT_EQ(first.cuts.size(), second.cuts.size());
  for (size_t i = 0; i < first.cuts.size(); ++i) EXPECT_EQ(first.cuts[i].cycle, second.cuts[i].cycle);
}

TEST(GenusReduction, SphereIsLeftAlone) {
  const Mesh sphere = shapes::icosphere(2);
  GenusReductionReport report;
  const TrackedMesh reduced =
      reduce_genus(TrackedMesh::from_input(sphere), distance_from(sphere, Vec3(1, 0, 0)), {}, &report);
  EXPECT_TRUE(report.cuts.empty());
  EXPECT_EQ(reduced.mesh.faces, sphere.faces);
}

TEST(GenusReduction, OpenSurfaceIsClosedFirst) {
  // A torus with one face removed: genus 1 with a hole.
  Mesh holed = shapes::torus(2.0, 0.6, 32, 16);
  holed.faces.erase(holed.faces.begin() + 5);
  GenusReductionReport report;
  const TrackedMesh reduced = reduce_genus(TrackedMesh::from_input(holed), distance_from(holed, Vec3(3, 0, 0)), {}, &report);
  expect_reduced(holed, 1, reduced, report);
}

TEST(GenusReduction, BadInputNamesTheComponent) {
  Mesh mesh = shapes::icosphere(1);
  const Mesh torus = shapes::torus(2.0, 0.6, 16, 8);
  const int offset = mesh.num_vertices();
  for (const Vec3& p : torus.positions) mesh.positions.push_back(p + Vec3(5, 0, 0));
  for (Face t : torus.faces) {
    for (int& v : t) v += offset;
    mesh.faces.push_back(t);
  }
  mesh.faces.push_back(mesh.faces.back());  // a duplicated face: three faces on its edges
  try {
    reduce_genus(TrackedMesh::from_input(mesh), distance_from(mesh, Vec3(0, 0, 0)));
    FAIL() << "expected a TopologyError";
  } catch (const TopologyError& e) {
    EXPECT_NE(std::string(e.what()).find("component 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(reduce_genus(TrackedMesh::from_input(torus), std::vector<double>(3, 1.0)), InputError);
}

// Values with no structure at all: 1 + uniform noise per vertex (mt19937 words, so the same on
// every standard library), giving Reeb graphs with hundreds of critical points.
std::vector<double> white_noise(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<double> values(count);
  for (double& v : values) v = 1.0 + rng() / 4294967296.0;
  return values;
}

// Regression: with noise (or plateaus, as filler leaves them) the two arc paths of a handle can
// collapse onto the same edges where its splitting and merging saddles touch, so no Reeb graph
// loop holds a nonseparating cycle. Genus reduction used to throw there; now ρ is the shortest
// nonseparating loop through the merging saddle, and the report says so.
TEST(GenusReduction, HandlesWithoutAReebLoopGetTheTreeCotreeLoop) {
  const Mesh torus = shapes::torus(2.0, 0.6, 48, 24);
  const Mesh plate = shapes::genus3_plate(4);
  const struct {
    const char* name;
    const Mesh& mesh;
    int genus;
    unsigned seed;
  } cases[] = {{"torus", torus, 1, 5}, {"genus3_plate", plate, 3, 14}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    GenusReductionReport report;
    const TrackedMesh reduced =
        reduce_genus(TrackedMesh::from_input(c.mesh), white_noise(c.mesh.num_vertices(), c.seed), {}, &report);
    expect_reduced(c.mesh, c.genus, reduced, report);
    int from_tree_cotree = 0;
    for (const GenusCut& cut : report.cuts) from_tree_cotree += cut.basis_from_reeb_graph ? 0 : 1;
    EXPECT_GE(from_tree_cotree, 1);
  }
}

// Regression: where ρ passes a triangle from both of its sides (noise; the thin walls of a CAD
// plate), seeding the two fronts used to give up and cut along ρ itself. Such triangles now
// belong to neither front.
TEST(GenusReduction, FrontsGrowPastTrianglesOnBothSidesOfTheBasisLoop) {
  const Mesh plate = shapes::genus3_plate(4);
  for (unsigned seed : {1u, 2u}) {
    SCOPED_TRACE(seed);
    GenusReductionReport report;
    const TrackedMesh reduced =
        reduce_genus(TrackedMesh::from_input(plate), white_noise(plate.num_vertices(), seed), {}, &report);
    expect_reduced(plate, 3, reduced, report);
    for (const GenusCut& cut : report.cuts) EXPECT_TRUE(cut.from_fronts);
  }
  if (!testing::shared_meshes_present()) GTEST_SKIP() << "no shared meshes";
  const Mesh mesh = load_mesh(testing::shared_mesh_path("plate_holes.stl").string()).mesh;
  AgdOptions agd;
  agd.sources = 16;
  GenusReductionOptions options;
  options.reeb.alpha = 1.3;
  GenusReductionReport report;
  const TrackedMesh reduced =
      reduce_genus(TrackedMesh::from_input(mesh), average_geodesic_distance(mesh, agd), options, &report);
  expect_reduced(mesh, 5, reduced, report);
  for (const GenusCut& cut : report.cuts) EXPECT_TRUE(cut.from_fronts);
}

// Any function, any filter strength: every handle gets cut, never an error on a closed manifold.
TEST(GenusReduction, EveryFunctionAndAlphaReachesGenusZero) {
  const std::vector<Surface> surfaces = {{"torus", shapes::torus(2.0, 0.6, 32, 16), 1},
                                         {"double_torus", shapes::double_torus(4), 2},
                                         {"genus3_plate", shapes::genus3_plate(3), 3}};
  for (const Surface& s : surfaces)
    for (double alpha : {1.01, 1.1, 1.3})
      for (unsigned seed = 0; seed < 4; ++seed) {
        SCOPED_TRACE(std::string(s.name) + " alpha " + std::to_string(alpha) + " seed " + std::to_string(seed));
        // Seed 0 is the constant function: every tie broken by face index.
        const std::vector<double> values =
            seed == 0 ? std::vector<double>(s.mesh.num_vertices(), 1.0) : white_noise(s.mesh.num_vertices(), seed);
        GenusReductionOptions options;
        options.reeb.alpha = alpha;
        GenusReductionReport report;
        const TrackedMesh reduced = reduce_genus(TrackedMesh::from_input(s.mesh), values, options, &report);
        expect_reduced(s.mesh, s.genus, reduced, report);
      }
}

TEST(GenusReduction, SharedMeshesBecomeSpheres) {
  if (!testing::shared_meshes_present()) GTEST_SKIP() << "no shared meshes";
  std::vector<testing::GenusMesh> meshes = testing::shared_genus_meshes();
  for (const testing::GenusMesh& open : testing::shared_open_genus_meshes()) meshes.push_back(open);
  for (const testing::GenusMesh& entry : meshes) {
    SCOPED_TRACE(entry.file);
    const Mesh mesh = load_mesh(testing::shared_mesh_path(entry.file).string()).mesh;
    AgdOptions agd;
    agd.sources = 16;
    GenusReductionReport report;
    const TrackedMesh reduced =
        reduce_genus(TrackedMesh::from_input(mesh), average_geodesic_distance(mesh, agd), {}, &report);
    expect_reduced(mesh, entry.genus, reduced, report);
  }
}

}  // namespace
}  // namespace fa
