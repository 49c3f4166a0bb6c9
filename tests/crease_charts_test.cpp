// Charts of small components along their creases (segmenters/crease_charts.hpp): a box, a capped
// cylinder and an assembly of both, checked for disks, every face once, charts that follow the
// creases, and no stretch through the whole pipeline.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/shapes.hpp"
#include "core/shapes_revolution.hpp"
#include "core/topology.hpp"
#include "segmenters/crease_charts.hpp"
#include "segmenters/feature_segmenter.hpp"
#include "tests/soup_of_mesh.hpp"

namespace fa {
namespace {

Vec3 unit_normal(const Mesh& mesh, int f) {
  const Face& face = mesh.faces[f];
  return (mesh.positions[face[1]] - mesh.positions[face[0]])
      .cross(mesh.positions[face[2]] - mesh.positions[face[0]])
      .normalized();
}

// Every face of `mesh` in exactly one chart, every chart a disk.
void expect_disks_holding_every_face_once(const Segmentation& segmentation, const Mesh& mesh) {
  std::vector<int> seen(mesh.num_faces(), 0);
  for (const Chart& chart : segmentation.charts) {
    EXPECT_TRUE(is_topological_disk(chart.mesh));
    for (int f = 0; f < chart.mesh.num_faces(); ++f) {
      ASSERT_FALSE(chart.is_filler(f));
      ++seen[chart.face_source[f]];
    }
  }
  for (int f = 0; f < mesh.num_faces(); ++f) EXPECT_EQ(seen[f], 1) << "face " << f;
}

// A cylinder of radius 1 from z = -1 to 1 with flat caps, `slices` around.
Mesh capped_cylinder(int slices) {
  return shapes::surface_of_revolution({-1.0, -1.0 + 1e-12, 1.0 - 1e-12, 1.0}, {0.0, 1.0, 1.0, 0.0}, slices);
}

TEST(CreaseCharts, BoxBecomesTwoStripsOfThreeFlatFaces) {
  const Mesh box = shapes::cube(2);  // 48 triangles, 8 per side
  const std::optional<Segmentation> segmentation = segment_by_creases(box, {});
  ASSERT_TRUE(segmentation);
  expect_disks_holding_every_face_once(*segmentation, box);
  ASSERT_EQ(segmentation->charts.size(), 2u);
  for (const Chart& chart : segmentation->charts) {
    EXPECT_EQ(chart.mesh.num_faces(), 24);
    // Three sides: the normals take three directions, each axis-aligned.
    std::vector<Vec3> directions;
    for (int f = 0; f < chart.mesh.num_faces(); ++f) {
      const Vec3 n = unit_normal(chart.mesh, f);
      EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-12);
      bool known = false;
      for (const Vec3& d : directions) known = known || d.dot(n) > 0.999;
      if (!known) directions.push_back(n);
    }
    EXPECT_EQ(directions.size(), 3u);
  }
  // Without joining, each side is a chart.
  EXPECT_EQ(segment_by_creases(box, {.developable_degrees = 0.0})->charts.size(), 6u);
}

TEST(CreaseCharts, CappedCylinderUnfoldsAsANet) {
  const Mesh cylinder = capped_cylinder(12);  // 48 triangles; 30° between side faces, 90° at the rims
  // Regions alone: the caps apart from the side, the side in strips within the 60° cone.
  const std::optional<Segmentation> regions = segment_by_creases(cylinder, {.developable_degrees = 0.0});
  ASSERT_TRUE(regions);
  expect_disks_holding_every_face_once(*regions, cylinder);
  int caps = 0;
  for (const Chart& chart : regions->charts) {
    const bool cap = std::abs(unit_normal(chart.mesh, 0).z()) > 0.999;
    caps += cap ? 1 : 0;
    for (int f = 0; f < chart.mesh.num_faces(); ++f)
      EXPECT_NEAR(std::abs(unit_normal(chart.mesh, f).z()), cap ? 1.0 : 0.0, 1e-6) << "cap and side in one region";
  }
  EXPECT_EQ(caps, 2);
  EXPECT_GT(regions->charts.size(), 3u);
  // Joined where nothing stretches: the two caps on one strip of the side (a cylinder's net), and
  // the rest of the side, which cannot close into its annulus.
  const std::optional<Segmentation> net = segment_by_creases(cylinder, {});
  ASSERT_TRUE(net);
  expect_disks_holding_every_face_once(*net, cylinder);
  EXPECT_EQ(net->charts.size(), 2u);
}

Atlas unwrap_parts(const Mesh& mesh, std::vector<std::string> overrides) {
  overrides.push_back("quality.image_error.enabled=false");
  Progress quiet;
  const UnwrapOptions options = make_unwrap_options({.yaml = {}, .file = {}, .overrides = overrides}, 1, false);
  return unwrap_soup(soup_of(mesh, "parts.obj"), options, quiet);
}

TEST(CreaseCharts, AssemblyOfPartsUnfoldsWithoutStretch) {
  Mesh parts;
  for (int copy = 0; copy < 3; ++copy) {
    const Mesh box = shapes::cube(2);
    const int offset = parts.num_vertices();
    for (const Vec3& p : box.positions) parts.positions.push_back(p + Vec3(3.0 * copy, 0.5 * copy, 0.0));
    for (const Face& f : box.faces) parts.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  }
  for (int copy = 0; copy < 2; ++copy) {  // and two capped cylinders
    const Mesh cylinder = capped_cylinder(12);
    const int offset = parts.num_vertices();
    for (const Vec3& p : cylinder.positions) parts.positions.push_back(p + Vec3(3.0 * copy, 4.0, 0.0));
    for (const Face& f : cylinder.faces) parts.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  }
  const Atlas atlas = unwrap_parts(parts, {});
  EXPECT_EQ(atlas.report["charts"], 10);
  EXPECT_LT(atlas.report["stretch"]["gl_mean_E"].get<double>(), 1e-3);
  EXPECT_EQ(atlas.report["stretch"]["flipped"], 0);
  for (int chart : atlas.face_chart) EXPECT_GE(chart, 0);
  // The baseline: one chart per part, cut open along a path, stretched.
  const Atlas cut = unwrap_parts(parts, {"segmenter.small_components=disk-cut"});
  EXPECT_EQ(cut.report["charts"], 5);
  EXPECT_GT(cut.report["stretch"]["gl_mean_E"].get<double>(), 0.1);
}

TEST(CreaseCharts, BadAnglesNameTheirKey) {
  register_builtin_plugins();
  for (const std::string key : {"crease_degrees", "cone_degrees", "developable_degrees"}) {
    try {
      SegmenterRegistry::instance().create(YAML::Load("{name: feature, " + key + ": -3}"), "segmenter");
      ADD_FAILURE() << key << " = -3 was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(SegmenterRegistry::instance().create(YAML::Load("{name: feature, small_components: boxes}"), "segmenter"),
               ConfigError);
}

}  // namespace
}  // namespace fa
