// Man-made or not (segmenters/crease_profile.hpp), and what the feature segmenter does with each:
// the angle defects against Gauss-Bonnet, the shares on boxes, plates, spheres and tori, a man-made
// component's distortion budget through the whole pipeline, and organic charts left as they were.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/shapes.hpp"
#include "core/shapes_genus.hpp"
#include "core/topology.hpp"
#include "segmenters/crease_profile.hpp"
#include "segmenters/feature_segmenter.hpp"
#include "tests/soup_of_mesh.hpp"

namespace fa {
namespace {

CreaseProfile profile_of(const Mesh& mesh) { return measure_crease_profile(mesh, build_topology(mesh), {}); }

Mesh plate_with_two_holes() {
  const std::array<shapes::CellRect, 2> holes = {{{2, 2, 4, 4}, {6, 2, 8, 4}}};
  return shapes::holed_plate(10, 6, holes, 0.6, 2);
}

TEST(CreaseProfile, AngleDefectsSumToTwoPiTimesEulerCharacteristic) {
  for (const Mesh& mesh : {shapes::cube(3), shapes::icosphere(2), shapes::torus(2.0, 0.5, 16, 8), plate_with_two_holes()}) {
    const std::vector<double> defect = vertex_angle_defects(mesh);
    EXPECT_NEAR(std::accumulate(defect.begin(), defect.end(), 0.0), 2.0 * std::numbers::pi * euler_characteristic(mesh),
                1e-9);
  }
  // A cube's corners carry all of it, π/2 each; its other vertices are flat.
  const Mesh cube = shapes::cube(2);
  int corners = 0;
  for (double d : vertex_angle_defects(cube)) {
    if (std::abs(d - std::numbers::pi / 2) < 1e-12) ++corners;
    else EXPECT_NEAR(d, 0.0, 1e-12);
  }
  EXPECT_EQ(corners, 8);
}

TEST(CreaseProfile, BoxesAndPlatesLookManMade) {
  const CreaseProfile cube = profile_of(shapes::cube(4));  // 192 triangles, 8 per side row
  EXPECT_DOUBLE_EQ(cube.flat_share, 1.0);
  // Of a cube(4)'s 288 edges the 48 along its 12 creases are sharp (the diagonals are flat).
  EXPECT_NEAR(cube.sharp_share, 48.0 / 288.0, 1e-12);
  EXPECT_TRUE(cube.man_made);
  const CreaseProfile plate = profile_of(plate_with_two_holes());
  EXPECT_DOUBLE_EQ(plate.flat_share, 1.0);
  EXPECT_GT(plate.sharp_share, 0.05);
  EXPECT_TRUE(plate.man_made);
}

TEST(CreaseProfile, SpheresAndToriDoNot) {
  // No two faces of a subdivided icosahedron are coplanar.
  const CreaseProfile sphere = profile_of(shapes::icosphere(3));
  EXPECT_LT(sphere.flat_share, 0.01);
  EXPECT_FALSE(sphere.man_made);
  // A torus's quads are planar trapezoids, but nothing on it is sharp.
  const CreaseProfile torus = profile_of(shapes::torus(2.0, 0.5, 32, 16));
  EXPECT_GT(torus.flat_share, 0.99);
  EXPECT_EQ(torus.sharp_share, 0.0);
  EXPECT_FALSE(torus.man_made);
}

TEST(CreaseProfile, FeatureSegmenterGivesManMadeComponentsTheirBudget) {
  const Mesh plate = plate_with_two_holes();
  ASSERT_GE(plate.num_faces(), 64);
  const FeatureSegmenterOptions defaults;
  const Segmentation split = segment_by_features(plate, defaults);
  EXPECT_EQ(split.max_stretch, defaults.man_made_max_stretch);
  EXPECT_TRUE(split.diagnostics["crease_profile"]["man_made"].get<bool>());
  // The crease charts instead: flat pieces, every one a disk.
  FeatureSegmenterOptions creases = defaults;
  creases.man_made_charts = FeatureSegmenterOptions::ManMadeCharts::Creases;
  const Segmentation flat = segment_by_features(plate, creases);
  EXPECT_TRUE(flat.diagnostics.contains("crease_charts"));
  for (const Chart& chart : flat.charts) {
    EXPECT_EQ(chart.profile, "flat");
    EXPECT_TRUE(is_topological_disk(chart.mesh));
  }
}

TEST(CreaseProfile, OrganicChartsAreTheSameAsWithoutTheTest) {
  const Mesh sphere = shapes::ellipsoid(2.0, 1.0, 0.7, 3);
  FeatureSegmenterOptions paper;
  paper.man_made_charts = FeatureSegmenterOptions::ManMadeCharts::Paper;
  const Segmentation tested = segment_by_features(sphere, {});
  const Segmentation untested = segment_by_features(sphere, paper);
  EXPECT_FALSE(tested.diagnostics["crease_profile"]["man_made"].get<bool>());
  EXPECT_EQ(tested.max_stretch, 0.0);
  ASSERT_EQ(tested.charts.size(), untested.charts.size());
  for (size_t c = 0; c < tested.charts.size(); ++c) EXPECT_EQ(tested.charts[c].face_source, untested.charts[c].face_source);
  EXPECT_EQ(tested.cut_edges, untested.cut_edges);
}

TEST(CreaseProfile, ManMadeChartsMeetTheirBudgetThroughThePipeline) {
  Progress quiet;
  const UnwrapOptions options = make_unwrap_options(
      {.yaml = {}, .file = {}, .overrides = {"quality.image_error.enabled=false", "segmenter.man_made_max_stretch=0.1",
                                      "segmenter.min_split_faces=20"}},
      1, false);
  const Atlas atlas = unwrap_soup(soup_of(plate_with_two_holes(), "plate.obj"), options, quiet);
  EXPECT_EQ(atlas.report["stretch"]["flipped"], 0);
  for (int chart : atlas.face_chart) EXPECT_GE(chart, 0);
  ASSERT_TRUE(atlas.report.contains("chart_budget"));
  // The paper's charts of the plate stretch by 0.3–0.5; the split pieces by 0.1 at most.
  EXPECT_GE(atlas.report["chart_budget"]["charts_split"].get<int>(), 1);
  const int min_split_faces = atlas.report["chart_budget"]["min_split_faces"];
  for (const nlohmann::json& chart : atlas.report["parameterize_charts"])
    if (chart["faces"].get<int>() >= min_split_faces) {
      EXPECT_LE(chart["stretch"].get<double>(), 0.1);
    }
}

}  // namespace
}  // namespace fa
