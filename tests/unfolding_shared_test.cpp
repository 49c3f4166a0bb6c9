// Unfolding the shared meshes: the disks (hemisphere, camel head) as they are, closed meshes cut
// into one disk by the `disk-cut` baseline. Every optimizer must lower Green-Lagrange stretch
// against Floater's map, without a flip or a self-crossing boundary, and give the same UVs for 1
// and 2 threads.

#include <gtest/gtest.h>

#include <filesystem>

#include <tbb/task_arena.h>

#include "core/validation.hpp"
#include "metrics/atlas_stats.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/scaffold_parameterizer.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

std::vector<Chart> charts_of(const std::string& file) {
  const std::filesystem::path path = std::filesystem::path(FEATUREATLAS_SHARED_MESHES_DIR) / file;
  const Mesh mesh = load_mesh(path.string()).mesh;
  if (component_info(mesh)[0].boundary_loops == 1 && component_info(mesh)[0].euler_characteristic == 1)
    return {fixtures::chart_of(mesh)};
  register_segmenters();
  Progress quiet;
  return SegmenterRegistry::instance().create(YAML::Node("disk-cut"), "segmenter")->segment(mesh, quiet).charts;
}

std::unique_ptr<Parameterizer> scaffold_with(const std::string& optimizer) {
  register_solvers();
  YAML::Node node;
  node["name"] = "scaffold";
  node["metric"] = "green-lagrange";
  node["optimizer"] = YAML::Load(optimizer);
  return ParameterizerRegistry::instance().create(node, "parameterizer");
}

double gl_mean(const Chart& chart, const std::vector<Vec2>& uv) {
  return measure_stretch(std::vector<ChartUV>{ChartUV{chart, uv, {}}}).gl_mean_e;
}

struct Case {
  const char* mesh;
  std::vector<const char*> optimizers;
};

TEST(UnfoldingShared, EveryOptimizerLowersStretchOnSharedMeshes) {
  if (!std::filesystem::exists(FEATUREATLAS_SHARED_MESHES_DIR)) GTEST_SKIP() << "no shared meshes";
  // The slow optimizers run a bounded number of sweeps: they must still improve on Floater.
  const char* line_search = "{name: random-line-search, max_sweeps: 20}";
  const char* ceres = "{name: ceres, max_sweeps: 2, iterations_per_round: 20}";
  const std::vector<Case> cases = {
      {"hemisphere.off", {line_search, "parallel-newton", "projected-newton", ceres}},
      {"camelhead.off", {"projected-newton"}},
      {"cow.off", {"parallel-newton", "projected-newton"}},
      {"dinosaur_4k.obj", {line_search, "parallel-newton", "projected-newton"}},
  };
  Progress quiet;
  for (const Case& c : cases) {
    const std::vector<Chart> charts = charts_of(c.mesh);
    ASSERT_FALSE(charts.empty()) << c.mesh;
    for (size_t i = 0; i < charts.size(); ++i) {
      const double floater = gl_mean(charts[i], floater_parameterization(charts[i].mesh, c.mesh));
      for (const char* optimizer : c.optimizers) {
        const ChartUV result = scaffold_with(optimizer)->parameterize(charts[i], c.mesh, 1, quiet);
        const EmbeddingCheck check = check_embedding(result.chart, result.uv);
        EXPECT_TRUE(check.ok()) << c.mesh << " " << optimizer << ": " << check.describe();
        EXPECT_LT(gl_mean(charts[i], result.uv), floater) << c.mesh << " " << optimizer;
      }
    }
  }
}

TEST(UnfoldingShared, SameUVsForOneAndTwoThreads) {
  if (!std::filesystem::exists(FEATUREATLAS_SHARED_MESHES_DIR)) GTEST_SKIP() << "no shared meshes";
  const Chart chart = charts_of("dinosaur_4k.obj")[0];
  Progress quiet;
  for (const char* optimizer : {"parallel-newton", "projected-newton"}) {
    auto run = [&](int threads) {
      tbb::task_arena arena(threads);
      std::vector<Vec2> uv;
      arena.execute([&] { uv = scaffold_with(optimizer)->parameterize(chart, "dinosaur", 5, quiet).uv; });
      return uv;
    };
    EXPECT_EQ(run(1), run(2)) << optimizer;
  }
}

}  // namespace
}  // namespace fa
