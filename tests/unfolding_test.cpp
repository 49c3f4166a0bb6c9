#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <tbb/task_arena.h>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "metrics/atlas_stats.hpp"
#include "metrics/register.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/unfold/lscm.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/scaffold_parameterizer.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

std::unique_ptr<Parameterizer> make_scaffold(const std::string& optimizer, bool scaffold = true,
                                             const std::string& metric = "green-lagrange",
                                             const std::string& initializer = "floater") {
  register_solvers();
  YAML::Node node;
  node["name"] = "scaffold";
  node["metric"] = metric;
  node["optimizer"] = YAML::Load(optimizer);
  node["scaffold"] = scaffold;
  node["initializer"] = initializer;
  return ParameterizerRegistry::instance().create(node, "parameterizer");
}

double gl_mean(const ChartUV& chart) { return measure_stretch(std::vector<ChartUV>{chart}).gl_mean_e; }

ChartUV floater_chart(const Chart& chart) {
  ChartUV result;
  result.chart = chart;
  result.uv = floater_parameterization(chart.mesh, "floater");
  return result;
}

const char* const kOptimizers[] = {"random-line-search", "parallel-newton", "projected-newton", "ceres"};

TEST(Unfolding, TwoCubeFacesUnfoldToAnIsometryOnlyWithTheScaffold) {
  const Chart chart = chart_of(two_cube_faces(4));
  Progress progress;
  const double floater = gl_mean(floater_chart(chart));
  EXPECT_GT(floater, 0.1);
  for (const char* optimizer : {"parallel-newton", "projected-newton", "ceres"}) {
    const ChartUV with = make_scaffold(optimizer)->parameterize(chart, "cube2", 1, progress);
    EXPECT_LT(gl_mean(with), 1e-6) << optimizer;
    const ChartUV without = make_scaffold(optimizer, false)->parameterize(chart, "cube2", 1, progress);
    EXPECT_GT(gl_mean(without), 0.05) << optimizer;
    EXPECT_LT(gl_mean(without), floater) << optimizer;
  }
  // The paper's optimizer gets there too, more slowly.
  const ChartUV line = make_scaffold("{name: random-line-search, max_sweeps: 2000, tolerance: 0}")
                           ->parameterize(chart, "cube2", 1, progress);
  EXPECT_LT(gl_mean(line), 1e-3);
}

TEST(Unfolding, CutCylinderAndConeUnfoldToNearIsometries) {
  Progress progress;
  for (const Mesh& mesh : {cut_cylinder(32, 8), cut_cone(32, 8)}) {
    const Chart chart = chart_of(mesh);
    // The global solvers reach it; the vertex-local ones are slow to spread a large deformation.
    for (const char* optimizer : {"projected-newton", "ceres"}) {
      const ChartUV result = make_scaffold(optimizer)->parameterize(chart, "developable", 1, progress);
      const AtlasStretchStats stats = measure_stretch(std::vector<ChartUV>{result});
      EXPECT_LT(stats.gl_mean_e, 1e-4) << optimizer;
      EXPECT_NEAR(stats.sander_l2, 1.0, 1e-6) << optimizer;
      EXPECT_EQ(stats.flipped, 0);
    }
  }
}

TEST(Unfolding, EveryOptimizerLowersStretchWithoutFlipsOrOverlap) {
  Progress progress;
  const Chart charts[] = {wavy_patch_with_filled_hole(), chart_of(two_cube_faces(3)), chart_of(cut_cone(20, 6))};
  for (const Chart& chart : charts) {
    const double floater = gl_mean(floater_chart(chart));
    for (const char* optimizer : kOptimizers)
      for (const char* metric : {"green-lagrange", "sander-l2", "symmetric-dirichlet"}) {
        const auto parameterizer = make_scaffold(optimizer, true, metric);
        OptimizationReport report;
        const ChartUV result = static_cast<const ScaffoldParameterizer&>(*parameterizer)
                                   .parameterize(chart, "patch", 3, progress, report);
        EXPECT_TRUE(check_embedding(result.chart, result.uv).ok()) << optimizer << " " << metric;
        EXPECT_LE(report.final_energy, report.initial_energy) << optimizer << " " << metric;
        if (std::string(metric) == "green-lagrange") {
          EXPECT_LT(gl_mean(result), 0.9 * floater) << optimizer;
        }
      }
  }
}

TEST(Unfolding, MeasuredAtItsSurfaceAreaAChartHasLessStretchAtThatArea) {
  // What the atlas reports is the stretch at UV area = 3D area (ρ of eq. 16). Optimized at the
  // absolute scale, Green-Lagrange settles at a size of its own (larger: it punishes
  // undersampling more) and loses when scaled back; measured at the 3D area it does not. The
  // difference shows where Floater's start is strongly compressed, as on protrusions: from there
  // the optimizers at the absolute scale stop far from the minimum at ρ = 1 (on this finger
  // projected Newton's RMS E was 3.6 against 2.1 when this was written; asserted: 5 % lower for
  // every optimizer).
  register_solvers();
  Progress progress;
  const Chart chart = finger(14, 24, 3.0);
  for (const char* optimizer : {"projected-newton", "ceres", "parallel-newton"}) {
    YAML::Node node = YAML::Load("{name: scaffold, metric: green-lagrange}");
    node["optimizer"] = optimizer;
    node["scale"] = "absolute";
    const ChartUV absolute = ParameterizerRegistry::instance().create(node, "p")->parameterize(chart, "c", 1, progress);
    node["scale"] = "surface-area";
    const ChartUV surface = ParameterizerRegistry::instance().create(node, "p")->parameterize(chart, "c", 1, progress);
    const AtlasStretchStats at_absolute = measure_stretch(std::vector<ChartUV>{absolute});
    const AtlasStretchStats at_surface = measure_stretch(std::vector<ChartUV>{surface});
    // What is minimized is Σ A·E² at ρ = 1, i.e. the RMS of E.
    EXPECT_LT(at_surface.metrics[0].rms, 0.95 * at_absolute.metrics[0].rms) << optimizer;
    EXPECT_TRUE(check_embedding(surface.chart, surface.uv).ok()) << optimizer;
    EXPECT_NEAR(at_surface.rho, 1.0, 1e-9) << optimizer;  // it leaves at its 3D area
  }
}

TEST(Unfolding, SameSeedSameUVsForAnyThreadCount) {
  const Chart chart = wavy_patch_with_filled_hole();
  Progress progress;
  for (const char* optimizer : kOptimizers) {
    auto run = [&](int threads) {
      tbb::task_arena arena(threads);
      ChartUV result;
      arena.execute([&] { result = make_scaffold(optimizer)->parameterize(chart, "patch", 42, progress); });
      return result.uv;
    };
    const std::vector<Vec2> one = run(1), two = run(2);
    ASSERT_EQ(one.size(), two.size());
    for (size_t v = 0; v < one.size(); ++v) EXPECT_EQ(one[v], two[v]) << optimizer << " vertex " << v;
  }
}

TEST(Unfolding, LscmInitializerIsConformalOnAFlatPatch) {
  Mesh mesh = shapes::grid(10, 6, 2.0, 1.2);
  const std::vector<Vec2> uv = lscm_parameterization(mesh, "flat");
  // A flat patch is mapped by a similarity: every edge length ratio is the same.
  double ratio = -1.0;
  for (const Face& t : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double r = (uv[a] - uv[b]).norm() / (mesh.positions[a] - mesh.positions[b]).norm();
      if (ratio < 0) ratio = r;
      EXPECT_NEAR(r, ratio, 1e-8);
    }
  EXPECT_NEAR(ratio, 1.0, 1e-8);  // scaled to the surface area
  Progress progress;
  const Chart chart = wavy_patch_with_filled_hole();
  const ChartUV result = make_scaffold("parallel-newton", true, "green-lagrange", "lscm")
                             ->parameterize(chart, "patch", 1, progress);
  EXPECT_TRUE(check_embedding(result.chart, result.uv).ok());
}

TEST(Unfolding, BadChartsAndOptionsAreClearErrors) {
  Progress progress;
  try {
    make_scaffold("parallel-newton")->parameterize(chart_of(shapes::open_cylinder(1, 1, 12, 3)), "tube 3", 1, progress);
    FAIL();
  } catch (const TopologyError& error) {
    EXPECT_NE(std::string(error.what()).find("tube 3"), std::string::npos);
  }
  EXPECT_THROW(make_scaffold("{name: parallel-newton, typo: 1}"), ConfigError);
  EXPECT_THROW(make_scaffold("no-such-optimizer"), ConfigError);
  EXPECT_THROW(make_scaffold("ceres", true, "no-such-metric"), ConfigError);
  EXPECT_THROW(make_scaffold("ceres", true, "green-lagrange", "tutte"), ConfigError);
}

}  // namespace
}  // namespace fa
