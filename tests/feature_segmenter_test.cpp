#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/shapes_genus.hpp"
#include "core/shapes_protrusions.hpp"
#include "core/shapes_revolution.hpp"
#include "core/topology.hpp"
#include "segmenters/feature_segmenter.hpp"

namespace fa {
namespace {

// The segmenter's contract: every chart a disk, every input face in exactly one chart once
// (filler faces flagged), vertex sources valid, seams consistent with the charts.
void expect_valid_segmentation(const Mesh& mesh, const Segmentation& segmentation) {
  std::vector<int> seen(mesh.num_faces(), 0);
  for (const Chart& chart : segmentation.charts) {
    EXPECT_TRUE(is_topological_disk(chart.mesh));
    ASSERT_EQ(chart.face_source.size(), chart.mesh.faces.size());
    ASSERT_EQ(chart.vertex_source.size(), chart.mesh.positions.size());
    EXPECT_TRUE(chart.profile == "linear" || chart.profile == "flat" || chart.profile == "sphere");
    EXPECT_GE(chart.region, 0);
    for (int f = 0; f < chart.mesh.num_faces(); ++f) {
      if (chart.is_filler(f)) continue;
      const int source = chart.face_source[f];
      ASSERT_LT(source, mesh.num_faces());
      ++seen[source];
      // An input face keeps its corners (as copies of the same input vertices, in order).
      for (int k = 0; k < 3; ++k) EXPECT_EQ(chart.vertex_source[chart.mesh.faces[f][k]], mesh.faces[source][k]);
    }
  }
  for (int count : seen) EXPECT_EQ(count, 1);
}

Segmentation segment(const Mesh& mesh) {
  const Segmentation segmentation = segment_by_features(mesh, {});
  expect_valid_segmentation(mesh, segmentation);
  return segmentation;
}

TEST(FeatureSegmenter, ElongatedEllipsoidIsOneLinearPatch) {
  const Segmentation s = segment(shapes::ellipsoid(1, 1, 3, 4));
  ASSERT_EQ(s.charts.size(), 1u);
  EXPECT_EQ(s.charts[0].profile, "linear");
  EXPECT_EQ(s.diagnostics["regions"], 1);
  // The one cut runs pole to pole: about 3 * 2 / edge length seam edges, all on input edges.
  EXPECT_GT(s.cut_edges.size(), 10u);
}

TEST(FeatureSegmenter, FlattenedEllipsoidIsTwoPatches) {
  const Segmentation s = segment(shapes::ellipsoid(2, 2, 0.5, 4));
  ASSERT_EQ(s.charts.size(), 2u);
  for (const Chart& chart : s.charts) EXPECT_EQ(chart.profile, "flat");
}

TEST(FeatureSegmenter, SphereIsTwoBaseballPatchesOfNearlyEqualArea) {
  const Segmentation s = segment(shapes::ellipsoid(1, 1.01, 0.99, 4));
  ASSERT_EQ(s.charts.size(), 2u);
  for (const Chart& chart : s.charts) EXPECT_EQ(chart.profile, "sphere");
  EXPECT_NEAR(surface_area(s.charts[0].mesh) / surface_area(s.charts[1].mesh), 1.0, 0.1);
}

// Meshes oriented inward (the Stanford bunny is one) must not lose their sphere or flat profile:
// the centre's winding number is -1 then.
TEST(FeatureSegmenter, InwardOrientedSphereIsStillABaseball) {
  Mesh mesh = shapes::ellipsoid(1, 1.01, 0.99, 4);
  for (Face& face : mesh.faces) std::swap(face[1], face[2]);
  const Segmentation s = segment(mesh);
  ASSERT_EQ(s.charts.size(), 2u);
  for (const Chart& chart : s.charts) EXPECT_EQ(chart.profile, "sphere");
}

TEST(FeatureSegmenter, CapsuleIsLinear) {
  const Segmentation s = segment(shapes::capsule(1.0, 4.0, 48, 40, 12));
  ASSERT_EQ(s.charts.size(), 1u);
  EXPECT_EQ(s.charts[0].profile, "linear");
}

TEST(FeatureSegmenter, SphereWithFourArmsHasFiveRegions) {
  const shapes::ProtrusionShape shape = shapes::sphere_with_four_arms();
  const Segmentation s = segment(shape.mesh);
  EXPECT_EQ(s.diagnostics["regions"], 5);
  std::vector<int> regions;
  for (const Chart& chart : s.charts) regions.push_back(chart.region);
  std::sort(regions.begin(), regions.end());
  regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
  EXPECT_EQ(regions.size(), 5u);
  // Each arm is a linear region: one chart for it.
  EXPECT_GE(s.charts.size(), 5u);
  EXPECT_LE(s.charts.size(), 6u);
}

TEST(FeatureSegmenter, TorusIsReducedToGenusZeroFirst) {
  const Mesh torus = shapes::torus(2.0, 0.6, 48, 24);
  const Segmentation s = segment(torus);
  EXPECT_EQ(s.diagnostics["genus"], 1);
  EXPECT_EQ(s.diagnostics["genus_reduction"]["cuts"], 1);
  EXPECT_GE(s.charts.size(), 1u);
  // The genus cut's holes were filled; the filler that reaches a chart's boundary is trimmed.
  int filler = s.diagnostics["filler_trim"]["filler_faces_removed"];
  for (const Chart& chart : s.charts)
    for (int f = 0; f < chart.mesh.num_faces(); ++f) filler += chart.is_filler(f) ? 1 : 0;
  EXPECT_GT(filler, 0);
  const Segmentation two = segment(shapes::double_torus());
  EXPECT_EQ(two.diagnostics["genus"], 2);
  EXPECT_EQ(two.diagnostics["genus_reduction"]["cuts"], 2);
}

TEST(FeatureSegmenter, OpenSurfaceIsClosedFirst) {
  const Mesh cylinder = shapes::open_cylinder(1.0, 3.0, 32, 24);
  const Segmentation s = segment(cylinder);
  EXPECT_EQ(s.diagnostics["holes_closed"], 2);
}

TEST(FeatureSegmenter, RegisteredWithOptionsFromYaml) {
  register_segmenters();
  const YAML::Node config = YAML::Load(
      "{name: feature, feature_threshold: 1.3, bands: 80, gaussian_passes: 20, epsilon: 0.03, alpha: 1.2,"
      " agd: {n: 2, sources: 16, solver: fast-marching}, filler: {subdivisions: 1}}");
  const std::unique_ptr<Segmenter> segmenter = SegmenterRegistry::instance().create(config, "segmenter");
  EXPECT_EQ(segmenter->name(), "feature");
  Progress progress;
  expect_valid_segmentation(shapes::ellipsoid(1, 1, 3, 4), segmenter->segment(shapes::ellipsoid(1, 1, 3, 4), progress));
  EXPECT_THROW(SegmenterRegistry::instance().create(YAML::Load("{name: feature, treshold: 1.3}"), "segmenter"),
               ConfigError);
  EXPECT_THROW(SegmenterRegistry::instance().create(YAML::Load("{name: feature, epsilon: 0.7}"), "segmenter"),
               ConfigError);
  EXPECT_THROW(SegmenterRegistry::instance().create(YAML::Load("{name: feature, agd: {solver: magic}}"), "segmenter"),
               ConfigError);
}

TEST(FeatureSegmenter, BadInputIsAClearError) {
  EXPECT_THROW(segment_by_features(Mesh{}, {}), InputError);
  Mesh two = shapes::icosphere(1);
  const Mesh other = shapes::icosphere(1);
  const int offset = two.num_vertices();
  for (const Vec3& p : other.positions) two.positions.push_back(p + Vec3(5, 0, 0));
  for (const Face& f : other.faces) two.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  EXPECT_THROW(segment_by_features(two, {}), TopologyError);
}

}  // namespace
}  // namespace fa
