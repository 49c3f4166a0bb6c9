// The distortion and chart budgets (apps/pipeline/chart_budget.hpp): splitting until every chart
// meets T, nothing changed by a budget nothing exceeds, merging that keeps disks and respects N,
// the same atlas on one thread and two, and clear errors for bad budgets.

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <fstream>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/chart_budget.hpp"
#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/shapes_protrusions.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "segmenters/chart_split.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/unfold/parameterizer.hpp"
#include "tests/scratch_dir_fixture.hpp"
#include "tests/soup_of_mesh.hpp"

namespace fa {
namespace {

// The built-in configuration without the image error (not what is tested, and the slow part).
UnwrapOptions options_with(std::vector<std::string> overrides) {
  overrides.push_back("quality.image_error.enabled=false");
  return make_unwrap_options({.yaml = {}, .file = {}, .overrides = overrides}, 1, false);
}

Atlas unwrap_mesh(const Mesh& mesh, const std::vector<std::string>& overrides) {
  Progress quiet;
  return unwrap_soup(soup_of(mesh, "shape.obj"), options_with(overrides), quiet);
}

class ChartBudget : public testing::ScratchDirTest {
 protected:
  ChartBudget() : ScratchDirTest("chart_budget") {}
  std::string obj_bytes(const Atlas& atlas, const std::string& name) const {
    const std::string path = (dir_ / name).string();
    write_obj(atlas, path);
    std::ostringstream bytes;
    bytes << std::ifstream(path, std::ios::binary).rdbuf();
    return bytes.str();
  }
};

TEST_F(ChartBudget, ChartAboveTheBudgetIsSplitUntilEveryChartMeetsIt) {
  // The disk-cut baseline makes one chart of a sphere, cut open along a path: far above T. The
  // packer's slicing is off, so that the charts counted are the segmenter's and the budget's.
  const Mesh sphere = shapes::icosphere(3);
  const Atlas plain = unwrap_mesh(sphere, {"segmenter.name=disk-cut", "packer.slice_aspect=0"});
  ASSERT_EQ(plain.report["charts"], 1);
  const double threshold = 0.25;
  ASSERT_GT(plain.report["parameterize_charts"][0]["stretch"].get<double>(), threshold);

  const Atlas budgeted = unwrap_mesh(sphere, {"segmenter.name=disk-cut", "segmenter.max_stretch=0.25",
                                              "segmenter.min_split_faces=40", "packer.slice_aspect=0"});
  EXPECT_GT(budgeted.report["charts"].get<int>(), 1);
  EXPECT_GT(budgeted.report["chart_budget"]["charts_split"].get<int>(), 0);
  for (const auto& chart : budgeted.report["parameterize_charts"]) {
    EXPECT_EQ(chart["origin"], "split");
    EXPECT_TRUE(chart["stretch"].get<double>() <= threshold || chart["faces"].get<int>() < 40) << chart.dump();
  }
  EXPECT_LT(budgeted.report["stretch"]["gl_mean_E"].get<double>(), plain.report["stretch"]["gl_mean_E"].get<double>());
  // More charts, more seams.
  EXPECT_GT(budgeted.report["seams"]["length"].get<double>(), plain.report["seams"]["length"].get<double>());
  // The pipeline checks that every input face is in exactly one chart; it is also in the atlas.
  for (int chart : budgeted.face_chart) EXPECT_GE(chart, 0);
}

TEST_F(ChartBudget, BudgetNothingExceedsGivesTodaysAtlasByteForByte) {
  const Mesh shape = shapes::sphere_with_four_arms({.face_subdivisions = 8, .arm_width = 2}).mesh;
  // The shape is boxes (flat faces, right-angled creases): man-made, with a budget of its own
  // unless it is left to the paper's charts, as here, to see the user's budget alone.
  const Atlas today = unwrap_mesh(shape, {"segmenter.man_made_charts=paper"});
  const Atlas budgeted = unwrap_mesh(
      shape, {"segmenter.man_made_charts=paper", "segmenter.max_stretch=1000", "segmenter.max_charts=1000"});
  EXPECT_FALSE(today.report.contains("chart_budget"));
  EXPECT_EQ(budgeted.report["chart_budget"]["charts_split"], 0);
  EXPECT_EQ(budgeted.report["chart_budget"]["merges"], 0);
  EXPECT_EQ(obj_bytes(today, "today.obj"), obj_bytes(budgeted, "budgeted.obj"));
}

TEST_F(ChartBudget, SameAtlasOnOneThreadAndTwoThreads) {
  const Mesh sphere = shapes::icosphere(3);
  std::map<int, std::string> bytes;
  std::map<int, nlohmann::json> budget;
  for (int threads : {1, 2})
    tbb::task_arena(threads).execute([&] {
      const Atlas atlas = unwrap_mesh(sphere, {"segmenter.name=disk-cut", "segmenter.max_stretch=0.15",
                                               "segmenter.min_split_faces=40", "segmenter.max_charts=3"});
      bytes[threads] = obj_bytes(atlas, "threads" + std::to_string(threads) + ".obj");
      budget[threads] = atlas.report["chart_budget"];
    });
  EXPECT_GT(budget[1]["charts_split"].get<int>(), 0) << budget[1].dump();
  EXPECT_GT(budget[1]["merges"].get<int>(), 0) << budget[1].dump();
  EXPECT_EQ(budget[1]["charts_after"], budget[2]["charts_after"]);
  EXPECT_EQ(bytes[1], bytes[2]);
}

// Every input face of `charts` once, every chart a disk.
void expect_disks_holding_every_face_once(const std::vector<UnfoldedChart>& charts, int num_faces) {
  std::vector<int> seen(num_faces, 0);
  for (const UnfoldedChart& chart : charts) {
    EXPECT_TRUE(is_topological_disk(chart.uv.chart.mesh));
    for (int f = 0; f < chart.uv.chart.mesh.num_faces(); ++f)
      if (!chart.uv.chart.is_filler(f)) ++seen[chart.uv.chart.face_source[f]];
  }
  for (int f = 0; f < num_faces; ++f) EXPECT_EQ(seen[f], 1) << "face " << f;
}

class ChartBudgetMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    register_builtin_plugins();
    const YAML::Node config = options_with({}).config;
    parameterizer_ = ParameterizerRegistry::instance().create(config["parameterizer"], "parameterizer");
  }
  // The charts unfolded by the built-in parameterizer, one after the other, with their stretch.
  std::vector<UnfoldedChart> unfold(const std::vector<Chart>& charts, const ChartBudgetOptions& options) const {
    std::vector<UnfoldRequest> requests;
    for (size_t c = 0; c < charts.size(); ++c) requests.push_back({&charts[c], static_cast<int>(c), 0});
    std::vector<UnfoldedChart> unfolded = batch()(requests);
    for (UnfoldedChart& chart : unfolded) chart.stretch = chart_stretch(chart.uv, options);
    return unfolded;
  }
  UnfoldBatch batch() const {
    return [this](const std::vector<UnfoldRequest>& requests) {
      std::vector<UnfoldedChart> unfolded;
      Progress quiet;
      for (const UnfoldRequest& request : requests) {
        UnfoldedChart chart;
        chart.number = request.number;
        chart.component = request.component;
        chart.uv = parameterizer_->parameterize(*request.chart, "chart", request.number + 1, quiet);
        unfolded.push_back(std::move(chart));
      }
      return unfolded;
    };
  }
  std::unique_ptr<Parameterizer> parameterizer_;
};

TEST_F(ChartBudgetMerge, PiecesOfOneChartMergeDownToTheChartBudget) {
  // A sphere cut open into one chart, then split into pieces that border each other along arcs.
  const Mesh sphere = shapes::icosphere(3);
  Progress quiet;
  std::vector<Chart> charts =
      SegmenterRegistry::instance().create(YAML::Node("disk-cut"), "segmenter")->segment(sphere, quiet).charts;
  for (int round = 0; round < 2; ++round) {
    std::vector<Chart> pieces;
    for (const Chart& chart : charts)
      for (Chart& piece : split_chart(chart)) pieces.push_back(std::move(piece));
    charts = std::move(pieces);
  }
  ASSERT_GE(charts.size(), 4u);
  ChartBudgetOptions options;
  std::vector<UnfoldedChart> unfolded = unfold(charts, options);
  options.max_charts = 2;
  int next_number = static_cast<int>(unfolded.size());
  const nlohmann::json report = apply_chart_budget(unfolded, options, batch(), next_number);
  EXPECT_EQ(unfolded.size(), 2u) << report.dump();
  EXPECT_EQ(report["merges"].get<int>(), static_cast<int>(charts.size()) - 2);
  expect_disks_holding_every_face_once(unfolded, sphere.num_faces());

  // A distortion budget no union meets stops the merging where it is (no chart is large enough
  // to be split by it).
  std::vector<UnfoldedChart> again = unfold(charts, options);
  options.max_stretch = 1e-9;
  options.min_split_faces = sphere.num_faces() + 1;
  apply_chart_budget(again, options, batch(), next_number);
  EXPECT_EQ(again.size(), charts.size());
}

TEST_F(ChartBudgetMerge, FeatureChartsMergeOnlyWhereTheUnionIsADisk) {
  // A feature chart meets the body only through the body's filler, where no union is a disk: the
  // merging stops above N rather than make one.
  const Mesh shape = shapes::sphere_with_four_arms({.face_subdivisions = 8, .arm_width = 2}).mesh;
  Progress quiet;
  const std::vector<Chart> charts =
      SegmenterRegistry::instance().create(YAML::Node("feature"), "segmenter")->segment(shape, quiet).charts;
  ChartBudgetOptions options;
  std::vector<UnfoldedChart> unfolded = unfold(charts, options);
  options.max_charts = 1;
  int next_number = static_cast<int>(unfolded.size());
  const nlohmann::json report = apply_chart_budget(unfolded, options, batch(), next_number);
  EXPECT_GT(unfolded.size(), 1u);
  EXPECT_EQ(report["merges"].get<int>(), static_cast<int>(charts.size() - unfolded.size()));
  expect_disks_holding_every_face_once(unfolded, shape.num_faces());
}

TEST_F(ChartBudgetMerge, ShapeWeightMergesTheNotchIntoTheLShape) {
  // A 3 x 2 block of unit cells (4 x 4 quads each): A = the L of cells (0,0), (1,0), (0,1),
  // B = the notch (1,1), C = the column (2,0), (2,1), listed A, C, B. By stretch alone A + C is
  // the cheapest union; by hull fill A + B (a square) gains and the others lose.
  const int n = 4;
  Mesh plane = shapes::grid(3 * n, 2 * n, 3.0, 2.0);
  // A bump inside the notch makes every union with B stretch a little more than A + C.
  for (Vec3& p : plane.positions)
    if (p.x() > 1.0 && p.x() < 2.0 && p.y() > 1.0) p.z() = 0.3 * std::sin(std::numbers::pi * (p.x() - 1.0)) * std::sin(std::numbers::pi * (p.y() - 1.0));
  auto cell_of = [&](int f) {
    const Face& face = plane.faces[f];
    const Vec3 centre = (plane.positions[face[0]] + plane.positions[face[1]] + plane.positions[face[2]]) / 3.0;
    return std::pair<int, int>(static_cast<int>(centre.x()), static_cast<int>(centre.y()));
  };
  std::vector<std::vector<int>> faces(3);
  for (int f = 0; f < plane.num_faces(); ++f) {
    const auto [x, y] = cell_of(f);
    faces[x == 2 ? 1 : (x == 1 && y == 1 ? 2 : 0)].push_back(f);  // A, C, B
  }
  const TrackedMesh whole = TrackedMesh::from_input(plane);
  std::vector<Chart> charts;
  for (const std::vector<int>& part : faces) charts.push_back(make_chart(extract_tracked_submesh(whole, part), "flat", -1));
  ChartBudgetOptions options;
  options.max_charts = 2;
  options.merge_shape_weight = 1.0;
  std::vector<UnfoldedChart> unfolded = unfold(charts, options);
  int next_number = 3;
  apply_chart_budget(unfolded, options, batch(), next_number);
  ASSERT_EQ(unfolded.size(), 2u);
  expect_disks_holding_every_face_once(unfolded, plane.num_faces());
  for (const UnfoldedChart& chart : unfolded) {
    std::set<std::pair<int, int>> cells;
    for (int f = 0; f < chart.uv.chart.mesh.num_faces(); ++f) cells.insert(cell_of(chart.uv.chart.face_source[f]));
    const bool column = cells == std::set<std::pair<int, int>>{{2, 0}, {2, 1}};
    const bool square = cells == std::set<std::pair<int, int>>{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    EXPECT_TRUE(column || square) << chart.uv.chart.num_input_faces() << " faces";
  }
}

TEST(ChartBudgetOptions, BadBudgetsNameTheirKey) {
  const auto error_of = [](const std::string& yaml) {
    try {
      read_segmenter_section(YAML::Load(yaml));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("{name: feature, max_stretch: -0.5}").find("segmenter.max_stretch"), std::string::npos);
  EXPECT_NE(error_of("{name: feature, max_charts: -2}").find("segmenter.max_charts"), std::string::npos);
  EXPECT_NE(error_of("{name: feature, min_split_faces: 0}").find("segmenter.min_split_faces"), std::string::npos);
  EXPECT_NE(error_of("{name: feature, stretch_statistic: median}").find("stretch_statistic"), std::string::npos);
  EXPECT_NE(error_of("{name: feature, merge_shape_weight: -1}").find("segmenter.merge_shape_weight"), std::string::npos);
  EXPECT_NE(error_of("{name: feature, stretch_metric: nope}").find("segmenter.stretch_metric"), std::string::npos);
  const SegmenterSection section = read_segmenter_section(
      YAML::Load("{name: feature, alpha: 1.2, max_stretch: 0.3, stretch_statistic: p95}"));
  EXPECT_DOUBLE_EQ(section.budget.max_stretch, 0.3);
  EXPECT_EQ(section.budget.statistic, StretchStatistic::P95);
  EXPECT_FALSE(section.segmenter["max_stretch"]);
  EXPECT_DOUBLE_EQ(section.segmenter["alpha"].as<double>(), 1.2);
}

// A chart's own budget (the segmenter's, for man-made components) and the user's T: the smaller
// holds where both are set, either alone where one is, and none turns the budget on by itself.
TEST(ChartBudgetOptions, ChartsOwnBudgetAndTheUsersTheSmallerHolds) {
  UnfoldedChart chart;
  ChartBudgetOptions options;
  EXPECT_EQ(chart_max_stretch(chart, options), 0.0);
  EXPECT_FALSE(chart_budget_applies({chart}, options));
  chart.max_stretch = 0.15;
  EXPECT_DOUBLE_EQ(chart_max_stretch(chart, options), 0.15);
  EXPECT_TRUE(chart_budget_applies({chart}, options));
  options.max_stretch = 0.3;
  EXPECT_DOUBLE_EQ(chart_max_stretch(chart, options), 0.15);
  options.max_stretch = 0.1;
  EXPECT_DOUBLE_EQ(chart_max_stretch(chart, options), 0.1);
  chart.max_stretch = 0.0;
  EXPECT_DOUBLE_EQ(chart_max_stretch(chart, options), 0.1);
}

// A configuration without a segmenter section hands over the node yaml-cpp gives for a missing
// key: a ConfigError of the registry, not yaml-cpp's InvalidNode (found by fuzz_configuration).
TEST(ChartBudgetOptions, MissingSegmenterSectionIsAConfigError) {
  const YAML::Node config = YAML::Load("{parameterizer: scaffold}");
  const YAML::Node& const_config = config;
  const SegmenterSection section = read_segmenter_section(const_config["segmenter"]);
  register_builtin_plugins();
  EXPECT_THROW(SegmenterRegistry::instance().create(section.segmenter, "segmenter"), ConfigError);
  EXPECT_FALSE(section.budget.active());
}

TEST(ChartBudgetCli, NegativeMaxStretchIsAnErrorNamingTheOption) {
  const std::string command = std::string(FEATUREATLAS_CLI) + " unwrap " + FEATUREATLAS_SOURCE_DIR +
                              "/data/tiny_torus.obj -o /dev/null --max-stretch -1 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = ::pclose(pipe);
  EXPECT_NE(status, 0);
  EXPECT_NE(output.find("--max-stretch"), std::string::npos) << output;
}

}  // namespace
}  // namespace fa
