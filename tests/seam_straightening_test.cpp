// Seam straightening (segmenters/seam_straightening.hpp): a staircase border becomes the straight
// edge path (its analytic length), a closed border gets shorter, filler and cuts inside a chart
// stay where they are, and on a real model every chart stays a disk, every face in one chart,
// and no border gets longer; the same input gives the same charts.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <yaml-cpp/yaml.h>

#include "apps/pipeline/chart_budget.hpp"
#include "core/errors.hpp"
#include "core/options.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "core/validation.hpp"
#include "featureatlas/featureatlas.hpp"
#include "segmenters/chart_split.hpp"
#include "segmenters/feature_segmenter.hpp"
#include "segmenters/seam_straightening.hpp"
#include "solvers/unfold/embedding_check.hpp"

namespace fa {
namespace {

SeamStraighteningOptions on() {
  SeamStraighteningOptions options;
  options.straighten = true;
  return options;
}

// Every chart a disk, and every input face of `input` in exactly one chart.
void expect_partition(const Mesh& input, const std::vector<Chart>& charts) {
  std::vector<int> seen(input.num_faces(), 0);
  for (const Chart& chart : charts) {
    EXPECT_TRUE(is_topological_disk(chart.mesh)) << disk_defect(chart.mesh, build_topology(chart.mesh));
    for (int f = 0; f < chart.mesh.num_faces(); ++f) {
      if (chart.is_filler(f)) continue;
      ++seen[chart.face_source[f]];
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(chart.vertex_source[chart.mesh.faces[f][k]], input.faces[chart.face_source[f]][k]);
    }
  }
  for (int f = 0; f < input.num_faces(); ++f) EXPECT_EQ(seen[f], 1) << "face " << f;
}

double seam_length(const Mesh& input, const std::vector<Chart>& charts) {
  double length = 0.0;
  for (const auto& [a, b] : chart_seams(input, charts)) length += (input.positions[a] - input.positions[b]).norm();
  return length;
}

// The faces of `input` as charts, face f in chart label[f].
std::vector<Chart> charts_of(const Mesh& input, const std::vector<int>& label, int count) {
  const TrackedMesh whole = TrackedMesh::from_input(input);
  std::vector<std::vector<int>> faces(count);
  for (int f = 0; f < input.num_faces(); ++f) faces[label[f]].push_back(f);
  std::vector<Chart> charts;
  for (const std::vector<int>& list : faces) charts.push_back(make_chart(extract_tracked_submesh(whole, list), "flat", 0));
  return charts;
}

Vec3 centroid(const Mesh& mesh, int f) {
  const Face& t = mesh.faces[f];
  return (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
}

// The unit square in n x n cells (diagonals along (1, 1)), the cells on or above the diagonal in
// chart 0 and those below it in chart 1: the border is a staircase of n - 1 steps from (1/n, 0)
// to (1, 1 - 1/n), 2 (n - 1) / n long, and the cell diagonals from one end to the other are the
// straight segment, sqrt(2) (n - 1) / n.
std::vector<int> staircase_labels(const Mesh& grid, int n) {
  std::vector<int> label(grid.num_faces());
  for (int f = 0; f < grid.num_faces(); ++f) {
    const Vec3 c = centroid(grid, f);
    label[f] = std::floor(c.x() * n) <= std::floor(c.y() * n) ? 0 : 1;
  }
  return label;
}

TEST(SeamStraightening, StaircaseBecomesTheStraightSegment) {
  const int n = 12;
  const Mesh grid = shapes::grid(n, n);
  std::vector<Chart> charts = charts_of(grid, staircase_labels(grid, n), 2);
  const double staircase = seam_length(grid, charts);
  ASSERT_NEAR(staircase, 2.0 * (n - 1) / n, 1e-12);
  const SeamStraighteningReport report = straighten_seams(charts, on());
  expect_partition(grid, charts);
  EXPECT_NEAR(seam_length(grid, charts), std::sqrt(2.0) * (n - 1) / n, 1e-12);
  EXPECT_NEAR(report.length_before, staircase, 1e-12);
  EXPECT_NEAR(report.length_after, std::sqrt(2.0) * (n - 1) / n, 1e-12);
  EXPECT_GE(report.straightened, 1);
  EXPECT_EQ(charts[0].num_input_faces() + charts[1].num_input_faces(), grid.num_faces());
}

TEST(SeamStraighteningOff, ChangesNothing) {
  const int n = 8;
  const Mesh grid = shapes::grid(n, n);
  std::vector<Chart> charts = charts_of(grid, staircase_labels(grid, n), 2);
  const std::vector<Chart> before = charts;
  const SeamStraighteningReport report = straighten_seams(charts, {});
  EXPECT_EQ(report.rounds, 0);
  for (size_t c = 0; c < charts.size(); ++c) {
    EXPECT_EQ(charts[c].mesh.faces, before[c].mesh.faces);
    EXPECT_EQ(charts[c].face_source, before[c].face_source);
  }
}

TEST(SeamStraightening, StraightBorderStaysAsItIs) {
  // Split along the column x = 1/2: already the shortest path between its ends.
  const int n = 10;
  const Mesh grid = shapes::grid(n, n);
  std::vector<int> label(grid.num_faces());
  for (int f = 0; f < grid.num_faces(); ++f) label[f] = centroid(grid, f).x() < 0.5 ? 0 : 1;
  std::vector<Chart> charts = charts_of(grid, label, 2);
  const std::vector<Chart> before = charts;
  const SeamStraighteningReport report = straighten_seams(charts, on());
  EXPECT_EQ(report.straightened, 0);
  EXPECT_NEAR(report.length_after, 1.0, 1e-12);
  for (size_t c = 0; c < charts.size(); ++c) EXPECT_EQ(charts[c].face_source, before[c].face_source);
}

TEST(SeamStraightening, ClosedBorderOnASphereGetsShorter) {
  // Two caps split by a tilted plane: a closed staircase across the latitude-longitude grid.
  const Mesh sphere = shapes::uv_sphere(24, 48);
  const Vec3 normal = Vec3(1.0, 0.4, 0.7).normalized();
  std::vector<int> label(sphere.num_faces());
  for (int f = 0; f < sphere.num_faces(); ++f) label[f] = centroid(sphere, f).dot(normal) < 0.05 ? 0 : 1;
  std::vector<Chart> charts = charts_of(sphere, label, 2);
  ASSERT_TRUE(is_topological_disk(charts[0].mesh));
  ASSERT_TRUE(is_topological_disk(charts[1].mesh));
  const double before = seam_length(sphere, charts);
  const SeamStraighteningReport report = straighten_seams(charts, on());
  expect_partition(sphere, charts);
  const double after = seam_length(sphere, charts);
  EXPECT_LT(after, 0.95 * before);
  EXPECT_NEAR(report.length_after, after, 1e-9);
  // No closed curve splitting the sphere into two caps of that size is shorter than the circle
  // of the plane's intersection (radius sqrt(1 - 0.05^2)) by much: edge paths lie on the chords.
  EXPECT_GT(after, 0.9 * 2.0 * std::acos(-1.0) * std::sqrt(1.0 - 0.05 * 0.05));
}

TEST(SeamStraightening, FacesAtFillerStayInTheirChart) {
  // Chart 0's faces near the border hold a filled hole: a hole's rim cannot move.
  const int n = 12;
  const Mesh grid = shapes::grid(n, n);
  std::vector<Chart> charts = charts_of(grid, staircase_labels(grid, n), 2);
  Chart& upper = charts[0];
  std::vector<int> rim;  // input faces of chart 0 with an edge on the filler
  std::vector<char> at_filler(upper.mesh.num_vertices(), 0);
  for (int f = 0; f < upper.mesh.num_faces(); ++f) {
    const Vec3 c = centroid(upper.mesh, f);
    if ((c - Vec3(0.42, 0.55, 0.0)).norm() < 0.09) {
      upper.face_source[f] = -1;
      for (int v : upper.mesh.faces[f]) at_filler[v] = 1;
    }
  }
  for (int f = 0; f < upper.mesh.num_faces(); ++f) {
    const Face& t = upper.mesh.faces[f];
    if (!upper.is_filler(f) && at_filler[t[0]] + at_filler[t[1]] + at_filler[t[2]] >= 2)
      rim.push_back(upper.face_source[f]);
  }
  ASSERT_FALSE(rim.empty());
  const int filler_faces = upper.mesh.num_faces() - upper.num_input_faces();
  ASSERT_GT(filler_faces, 0);
  ASSERT_TRUE(is_topological_disk(upper.mesh));
  const SeamStraighteningReport report = straighten_seams(charts, on());
  EXPECT_LT(report.length_after, report.length_before);
  EXPECT_EQ(charts[0].mesh.num_faces() - charts[0].num_input_faces(), filler_faces);
  for (const Chart& chart : charts) EXPECT_TRUE(is_topological_disk(chart.mesh));
  std::vector<int> chart_of(grid.num_faces(), -1);
  for (int c = 0; c < 2; ++c)
    for (int f = 0; f < charts[c].mesh.num_faces(); ++f)
      if (!charts[c].is_filler(f)) chart_of[charts[c].face_source[f]] = c;
  for (int f : rim) EXPECT_EQ(chart_of[f], 0) << "face " << f;
  // The filler's input faces are the hole: only the others are in charts.
  int held = 0;
  for (int c : chart_of) held += c >= 0 ? 1 : 0;
  EXPECT_EQ(held, charts[0].num_input_faces() + charts[1].num_input_faces());
}

TEST(SeamStraightening, SplitChartPiecesGetAStraighterBorder) {
  const Chart chart = make_chart(TrackedMesh::from_input(shapes::disk(16, 48)), "flat", 2);
  ChartSplitOptions options;
  const std::vector<Chart> plain = split_chart(chart, options);
  options.seams = on();
  const std::vector<Chart> straight = split_chart(chart, options);
  ASSERT_EQ(plain.size(), 2u);
  ASSERT_EQ(straight.size(), 2u);
  expect_partition(chart.mesh, straight);
  for (const Chart& piece : straight) EXPECT_EQ(piece.region, 2);
  EXPECT_LE(seam_length(chart.mesh, straight), seam_length(chart.mesh, plain));
}

class SeamStraighteningBunny : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new Mesh(load_mesh(std::string(FEATUREATLAS_SOURCE_DIR) + "/data/bunny.obj").mesh);
  }
  static void TearDownTestSuite() { delete mesh_; }
  static Mesh* mesh_;
};
Mesh* SeamStraighteningBunny::mesh_ = nullptr;

TEST_F(SeamStraighteningBunny, EveryChartADiskEveryFaceOnceNoSeamLonger) {
  FeatureSegmenterOptions options;
  const Segmentation plain = segment_by_features(*mesh_, options);
  options.seams = on();
  const Segmentation straight = segment_by_features(*mesh_, options);
  expect_partition(*mesh_, straight.charts);
  ASSERT_EQ(straight.charts.size(), plain.charts.size());
  const double before = seam_length(*mesh_, plain.charts), after = seam_length(*mesh_, straight.charts);
  EXPECT_LT(after, before);
  const nlohmann::json& report = straight.diagnostics.at("seam_straightening");
  EXPECT_GE(report.at("straightened").get<int>(), 1);
  EXPECT_LE(report.at("length_after").get<double>(), report.at("length_before").get<double>());
  // Each chart keeps its profile and region, and its filler.
  for (size_t c = 0; c < plain.charts.size(); ++c) {
    EXPECT_EQ(straight.charts[c].profile, plain.charts[c].profile);
    EXPECT_EQ(straight.charts[c].region, plain.charts[c].region);
    EXPECT_EQ(straight.charts[c].mesh.num_faces() - straight.charts[c].num_input_faces(),
              plain.charts[c].mesh.num_faces() - plain.charts[c].num_input_faces());
  }
  // The same input gives the same charts.
  const Segmentation again = segment_by_features(*mesh_, options);
  ASSERT_EQ(again.charts.size(), straight.charts.size());
  for (size_t c = 0; c < again.charts.size(); ++c) {
    EXPECT_EQ(again.charts[c].mesh.faces, straight.charts[c].mesh.faces);
    EXPECT_EQ(again.charts[c].face_source, straight.charts[c].face_source);
    EXPECT_EQ(again.charts[c].vertex_source, straight.charts[c].vertex_source);
  }
}

TEST(SeamStraighteningAtlas, BunnyAtlasHasNoFlipNoOverlapAndTheSameBytesOnOneAndTwoThreads) {
  UnwrapSettings settings;
  settings.config.overrides = {"segmenter.seams.straighten=true", "quality.image_error.enabled=false"};
  std::vector<UnwrapResult> runs;
  for (int threads : {1, 2}) {
    settings.threads = threads;
    runs.push_back(unwrap(std::string(FEATUREATLAS_SOURCE_DIR) + "/data/bunny.obj", settings));
  }
  EXPECT_EQ(runs[0].uv, runs[1].uv);
  EXPECT_EQ(runs[0].uv_faces, runs[1].uv_faces);
  EXPECT_EQ(runs[0].chart, runs[1].chart);
  const nlohmann::json report = nlohmann::json::parse(runs[0].report);
  EXPECT_EQ(report["stretch"]["flipped"], 0);
  EXPECT_GE(report["segmentation"][0]["seam_straightening"]["straightened"].get<int>(), 1);
  // No two UV edges cross unless they share a texture vertex: no overlap within or between charts.
  std::vector<Vec2> points;
  for (size_t i = 0; i + 1 < runs[0].uv.size(); i += 2) points.emplace_back(runs[0].uv[i], runs[0].uv[i + 1]);
  std::vector<std::array<int, 2>> edges;
  for (size_t t = 0; t + 2 < runs[0].uv_faces.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const int a = runs[0].uv_faces[t + k], b = runs[0].uv_faces[t + (k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  EXPECT_EQ(count_segment_crossings(points, edges), 0);
}

TEST(SeamStraighteningConfig, ReadFromTheSegmenterSection) {
  YAML::Node section = YAML::Load("{name: feature, seams: {straighten: true, band_rings: 2, rounds: 5}}");
  OptionReader reader(section, "segmenter");
  const SeamStraighteningOptions options = SeamStraighteningOptions::read(reader);
  EXPECT_TRUE(options.straighten);
  EXPECT_EQ(options.band_rings, 2);
  EXPECT_EQ(options.rounds, 5);
  for (const char* bad : {"{seams: {band_rings: 0}}", "{seams: {rounds: -1}}", "{seams: {width: 3}}",
                          "{seams: {straighten: maybe}}"}) {
    OptionReader bad_reader(YAML::Load(bad), "segmenter");
    EXPECT_THROW(SeamStraighteningOptions::read(bad_reader), ConfigError) << bad;
  }
  OptionReader absent(YAML::Load("{name: feature}"), "segmenter");
  EXPECT_FALSE(SeamStraighteningOptions::read(absent).straighten);
  OptionReader feature(YAML::Load("{seams: {straighten: true}}"), "segmenter");
  EXPECT_TRUE(FeatureSegmenterOptions::read(feature).seams.straighten);
  // The budget's splits read the same map, which stays in the section for the segmenter.
  const SegmenterSection both = read_segmenter_section(YAML::Load("{name: feature, seams: {straighten: true, rounds: 1}}"));
  EXPECT_TRUE(both.budget.seams.straighten);
  EXPECT_EQ(both.budget.seams.rounds, 1);
  EXPECT_TRUE(both.segmenter["seams"]);
  EXPECT_THROW(read_segmenter_section(YAML::Load("{name: feature, seams: {rounds: -2}}")), ConfigError);
}

}  // namespace
}  // namespace fa
