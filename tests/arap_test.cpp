// The ARAP starting map (solvers/unfold/arap.hpp) and the scaffold parameterizer's initializers: ARAP
// recovers isometries, lowers stretch against LSCM and Floater's circle, is the same for any thread
// count, and `arap` and `lscm` fall back on Floater's map where theirs flips or overlaps itself.

#include "solvers/unfold/arap.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/validation.hpp"
#include "metrics/atlas_stats.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/unfold/lscm.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/scaffold_parameterizer.hpp"
#include "solvers/unfold/unfolding_domain.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

double gl_mean(const Chart& chart, const std::vector<Vec2>& uv) {
  return measure_stretch(std::vector<ChartUV>{ChartUV{chart, uv, {}}}).gl_mean_e;
}

// Largest relative change of an edge's length from the surface to the map.
double worst_edge_ratio_error(const Mesh& mesh, const std::vector<Vec2>& uv) {
  double worst = 0.0;
  for (const Face& t : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      worst = std::max(
          worst, std::abs((uv[a] - uv[b]).norm() / (mesh.positions[a] - mesh.positions[b]).norm() - 1.0));
    }
  return worst;
}

bool every_face_well_oriented(const Mesh& mesh, const std::vector<Vec2>& uv) {
  for (const Face& f : mesh.faces)
    if (!is_well_oriented({uv[f[0]], uv[f[1]], uv[f[2]]})) return false;
  return true;
}

const ScaffoldParameterizer& scaffold_with_initializer(const std::string& initializer) {
  register_solvers();
  static std::map<std::string, std::unique_ptr<Parameterizer>> made;
  std::unique_ptr<Parameterizer>& slot = made[initializer];
  if (!slot) {
    YAML::Node node;
    node["name"] = "scaffold";
    node["initializer"] = initializer;
    node["optimizer"] = "projected-newton";
    slot = ParameterizerRegistry::instance().create(node, "parameterizer");
  }
  return static_cast<const ScaffoldParameterizer&>(*slot);
}

// A disk whose vertices near the centre go alternately up and down by `height`: a pleated
// saddle whose angles sum to far more than 2π.
Chart pleated_disk(double height, double radius) {
  Mesh mesh = shapes::disk(8, 24, 1.0);
  for (Vec3& p : mesh.positions) {
    const double r = p.head<2>().norm();
    if (r < 1e-9 || r > radius) continue;
    const int sector =
        static_cast<int>(std::lround(std::atan2(p.y(), p.x()) / (2.0 * std::numbers::pi / 24) + 24)) % 24;
    p.z() = (sector % 2 == 0 ? height : -height) * (1.0 - r / radius);
  }
  return chart_of(mesh);
}

// A ramp of `turns` turns around the z axis (radii 1 to 1.3, rising slowly): nearly isometric to an
// annulus sector of 2π·turns, so beyond one turn its free-boundary maps lay it over itself.
Chart spiral_ramp(double turns) {
  Mesh mesh = shapes::grid(120, 6, 1.0, 1.0);
  for (Vec3& p : mesh.positions) {
    const double theta = 2.0 * std::numbers::pi * turns * p.x(), r = 1.0 + 0.3 * p.y();
    p = Vec3(r * std::cos(theta), r * std::sin(theta), 0.05 * theta);
  }
  return chart_of(mesh);
}

TEST(Arap, RecoversTheIsometryOfDevelopableCharts) {
  // Two faces of a cube (a non-convex, developable chart) from Floater's circle, whose boundary
  // and interior are far from isometric: ARAP lays them out flat.
  const Mesh cube_faces = two_cube_faces(4);
  const std::vector<Vec2> floater = floater_parameterization(cube_faces, "cube2");
  EXPECT_GT(worst_edge_ratio_error(cube_faces, floater), 0.2);
  const std::vector<Vec2> arap = arap_parameterization(cube_faces, floater, {.iterations = 100}, "cube2");
  EXPECT_LT(worst_edge_ratio_error(cube_faces, arap), 1e-4);
  // A cut cone is developable too; LSCM keeps its angles, ARAP its lengths.
  const Mesh cone = cut_cone(32, 8);
  const std::vector<Vec2> cone_arap =
      arap_parameterization(cone, lscm_parameterization(cone, "cone"), {}, "cone");
  EXPECT_LT(worst_edge_ratio_error(cone, cone_arap), 1e-3);
}

TEST(Arap, LowersStretchAgainstLscmAndFloaterOnACurvedChart) {
  // A finger: Floater's circle compresses its tip, LSCM its areas; ARAP asks for both.
  const Chart chart = finger(24, 32, 2.0);
  const std::vector<Vec2> floater = floater_parameterization(chart.mesh, "finger");
  const std::vector<Vec2> lscm = lscm_parameterization(chart.mesh, "finger");
  const std::vector<Vec2> arap = arap_parameterization(chart.mesh, lscm, {}, "finger");
  ASSERT_TRUE(check_embedding(chart, arap).ok());
  EXPECT_LT(gl_mean(chart, arap), 0.5 * gl_mean(chart, lscm));
  EXPECT_LT(gl_mean(chart, arap), 0.1 * gl_mean(chart, floater));
  // Zero iterations give the start back; a start of the wrong size is an error naming the chart.
  EXPECT_EQ(arap_parameterization(chart.mesh, lscm, {.iterations = 0}, "finger"), lscm);
  try {
    arap_parameterization(chart.mesh, std::vector<Vec2>(3, Vec2::Zero()), {}, "finger 7");
    FAIL();
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("finger 7"), std::string::npos);
  }
}

TEST(Arap, InitializersFallBackOnFloaterWhereTheirMapIsNoEmbedding) {
  // The pleat folds LSCM's map (flipped triangles); the ramp's maps have no flip, but their
  // boundary crosses itself. Both initializers then give Floater's map.
  const Chart pleat = pleated_disk(1.0, 0.3), ramp = spiral_ramp(1.25);
  EXPECT_GT(check_embedding(pleat, lscm_parameterization(pleat.mesh, "pleat")).flipped_triangles, 0);
  const EmbeddingCheck ramp_lscm = check_embedding(ramp, lscm_parameterization(ramp.mesh, "ramp"));
  EXPECT_EQ(ramp_lscm.flipped_triangles, 0);
  EXPECT_GT(ramp_lscm.boundary_crossings, 0);
  const EmbeddingCheck ramp_arap = check_embedding(
      ramp, arap_parameterization(ramp.mesh, lscm_parameterization(ramp.mesh, "ramp"), {}, "ramp"));
  EXPECT_EQ(ramp_arap.flipped_triangles, 0);
  EXPECT_GT(ramp_arap.boundary_crossings, 0);
  for (const Chart* chart : {&pleat, &ramp})
    for (const char* initializer : {"lscm", "arap"}) {
      std::string used;
      EXPECT_EQ(scaffold_with_initializer(initializer).initial_map(*chart, "c", used),
                floater_parameterization(chart->mesh, "c"))
          << initializer;
      EXPECT_EQ(used, "floater") << initializer;
      // And the unfolding from there is an embedding, as from Floater's map.
      Progress quiet;
      const ChartUV result = scaffold_with_initializer(initializer).parameterize(*chart, "c", 1, quiet);
      EXPECT_TRUE(check_embedding(*chart, result.uv).ok()) << initializer;
      EXPECT_TRUE(result.warnings.empty()) << initializer;
    }
  // Where LSCM's map is an embedding, `lscm` keeps it and `arap` starts ARAP from it.
  const Chart smooth = finger(12, 24, 1.0);
  std::string used;
  EXPECT_EQ(scaffold_with_initializer("lscm").initial_map(smooth, "finger", used),
            lscm_parameterization(smooth.mesh, "finger"));
  EXPECT_EQ(used, "lscm");
  EXPECT_EQ(scaffold_with_initializer("arap").initial_map(smooth, "finger", used),
            arap_parameterization(smooth.mesh, lscm_parameterization(smooth.mesh, "finger"), {}, "finger"));
  EXPECT_EQ(used, "arap");
}

TEST(Arap, StartsAreEmbeddingsOnRealCharts) {
  if (!std::filesystem::exists(FEATUREATLAS_SHARED_MESHES_DIR)) GTEST_SKIP() << "no shared meshes";
  // The paper's segmentation of two shared meshes: whichever map each chart starts from, it is an
  // embedding (no flip, input or filler, no self-crossing boundary); where ARAP's map is used, it
  // is mostly far less stretched than Floater's circle. Not always: ARAP is not convex, and from
  // LSCM's strongly compressed map of one of dinosaur_4k's legs it stays at GL 16 (Floater's map
  // 6.2; 10.5 after 100 iterations).
  register_segmenters();
  const YAML::Node config = YAML::LoadFile(FEATUREATLAS_SOURCE_DIR "/configs/paper.yaml");
  Progress quiet;
  int arap_charts = 0, much_lower = 0, charts = 0;
  for (const char* file : {"bunny.obj", "dinosaur_4k.obj"}) {
    const std::optional<Submesh> part = first_component_of_shared_mesh(file);
    ASSERT_TRUE(part) << file;
    const Segmentation segmentation =
        SegmenterRegistry::instance().create(config["segmenter"], "segmenter")->segment(part->mesh, quiet);
    for (const Chart& chart : segmentation.charts) {
      std::string used;
      const std::vector<Vec2> start = scaffold_with_initializer("arap").initial_map(chart, file, used);
      const EmbeddingCheck check = check_embedding(chart, start);
      EXPECT_TRUE(check.ok()) << file << ": " << check.describe();
      EXPECT_TRUE(every_face_well_oriented(chart.mesh, start)) << file;
      ++charts;
      if (used != "arap") continue;
      ++arap_charts;
      if (gl_mean(chart, start) < 0.5 * gl_mean(chart, floater_parameterization(chart.mesh, file)))
        ++much_lower;
    }
  }
  EXPECT_GE(charts, 15);
  EXPECT_GE(arap_charts, charts / 2);
  EXPECT_GE(much_lower, arap_charts * 3 / 4);
}

TEST(Arap, SameMapForOneAndTwoThreads) {
  const Chart chart = wavy_patch_with_filled_hole(40);
  std::vector<Vec2> maps[2];
  std::string used;
  for (int threads : {1, 2})
    tbb::task_arena(threads).execute(
        [&] { maps[threads - 1] = scaffold_with_initializer("arap").initial_map(chart, "patch", used); });
  EXPECT_EQ(used, "arap");
  EXPECT_EQ(maps[0], maps[1]);
}

TEST(Arap, ConfiguredInYaml) {
  register_solvers();
  YAML::Node node = YAML::Load("{name: scaffold, initializer: arap, arap_iterations: 3}");
  EXPECT_NO_THROW(ParameterizerRegistry::instance().create(node, "parameterizer"));
  node["arap_iterations"] = -1;
  EXPECT_THROW(ParameterizerRegistry::instance().create(node, "parameterizer"), ConfigError);
  node = YAML::Load("{name: scaffold, initializer: harmonic}");
  EXPECT_THROW(ParameterizerRegistry::instance().create(node, "parameterizer"), ConfigError);
}

TEST(Arap, PinnedVerticesStayAndTheInsideFindsTheIsometry) {
  // A flat square mapped to itself but for its inner vertices, pushed about; the boundary pinned
  // where the isometry has it.
  const Mesh square = shapes::grid(12, 12, 1.0, 1.0);
  std::vector<Vec2> isometry, start;
  std::vector<char> pinned(square.num_vertices(), 0);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int v = 0; v < square.num_vertices(); ++v) {
    const Vec2 p = square.positions[v].head<2>();
    isometry.push_back(p);
    const bool on_boundary = p.x() < 1e-9 || p.y() < 1e-9 || p.x() > 1.0 - 1e-9 || p.y() > 1.0 - 1e-9;
    pinned[v] = on_boundary;
    start.push_back(on_boundary ? p : Vec2(p.x() + jitter(random), p.y() + jitter(random)));
  }
  const std::vector<Vec2> uv = arap_parameterization(square, start, {.iterations = 50}, "square", pinned);
  for (int v = 0; v < square.num_vertices(); ++v) {
    if (pinned[v]) {
      EXPECT_EQ(uv[v], start[v]);
    } else {
      EXPECT_LT((uv[v] - isometry[v]).norm(), 1e-6) << "vertex " << v;
    }
  }
  EXPECT_THROW(arap_parameterization(square, start, {}, "square", std::vector<char>(3, 0)), SolverError);
}

}  // namespace
}  // namespace fa
