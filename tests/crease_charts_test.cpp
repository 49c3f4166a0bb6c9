// Charts of small components along their creases (segmenters/crease_charts.hpp): a box, a capped
// cylinder, an L-bracket, a plate with holes and an assembly of parts, checked for disks, every
// face once, charts that follow the creases (each flat or one developable strip), and no stretch
// through the whole pipeline.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/shapes.hpp"
#include "core/shapes_genus.hpp"
#include "core/shapes_revolution.hpp"
#include "core/topology.hpp"
#include "segmenters/crease_charts.hpp"
#include "segmenters/crease_profile.hpp"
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

// Every inner vertex of the chart keeps 2π of surface angle: the chart is flat or one developable
// strip, and unfolds without stretch.
void expect_developable(const Chart& chart) {
  const Topology topology = build_topology(chart.mesh);
  const std::vector<double> defect = vertex_angle_defects(chart.mesh);
  const std::vector<char> on_boundary = boundary_vertices(topology);
  for (size_t v = 0; v < defect.size(); ++v) {
    if (!on_boundary[v]) {
      EXPECT_NEAR(defect[v], 0.0, 1e-9) << "vertex " << v;
    }
  }
}

// An L-shaped profile (the square [0, 2]² less [1, 2]²) extruded from z = 0 to 1: six side walls,
// each two triangles, and two caps fanned from the inner corner's opposite (0, 0).
Mesh l_bracket() {
  const std::array<Vec2, 6> outline = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)};
  Mesh mesh;
  for (double z : {0.0, 1.0})
    for (const Vec2& p : outline) mesh.positions.push_back(Vec3(p.x(), p.y(), z));
  for (int k = 1; k + 1 < 6; ++k) {
    mesh.faces.push_back({0, k + 1, k});          // bottom, facing -z
    mesh.faces.push_back({6, 6 + k, 6 + k + 1});  // top, facing +z
  }
  for (int k = 0; k < 6; ++k) {
    const int next = (k + 1) % 6;
    mesh.faces.push_back({k, next, 6 + next});
    mesh.faces.push_back({k, 6 + next, 6 + k});
  }
  return mesh;
}

// A cylinder of radius 1 from z = -1 to 1 with flat caps, `slices` around.
Mesh capped_cylinder(int slices) {
  return shapes::surface_of_revolution({-1.0, -1.0 + 1e-12, 1.0 - 1e-12, 1.0}, {0.0, 1.0, 1.0, 0.0}, slices);
}

Atlas unwrap_parts(const Mesh& mesh, std::vector<std::string> overrides) {
  overrides.push_back("quality.image_error.enabled=false");
  Progress quiet;
  const UnwrapOptions options = make_unwrap_options({.yaml = {}, .file = {}, .overrides = overrides}, 1, false);
  return unwrap_soup(soup_of(mesh, "parts.obj"), options, quiet);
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

TEST(CreaseCharts, LBracketChartsAreFlatOrDevelopableStrips) {
  const Mesh bracket = l_bracket();
  ASSERT_EQ(euler_characteristic(bracket), 2);
  const std::optional<Segmentation> segmentation = segment_by_creases(bracket, {});
  ASSERT_TRUE(segmentation);
  expect_disks_holding_every_face_once(*segmentation, bracket);
  for (const Chart& chart : segmentation->charts) expect_developable(chart);
  EXPECT_LT(segmentation->charts.size(), 8u);  // fewer than its eight flat faces
  const Atlas atlas = unwrap_parts(bracket, {});
  EXPECT_LT(atlas.report["stretch"]["gl_mean_E"].get<double>(), 1e-3);
  EXPECT_EQ(atlas.report["stretch"]["flipped"], 0);
}

TEST(CreaseCharts, PlateWithHolesChartsAreFlatOrDevelopableStrips) {
  const std::array<shapes::CellRect, 2> holes = {{{1, 1, 2, 2}, {3, 1, 4, 2}}};
  const Mesh plate = shapes::holed_plate(5, 3, holes, 0.4, 1);
  const std::optional<Segmentation> segmentation = segment_by_creases(plate, {});
  ASSERT_TRUE(segmentation);
  expect_disks_holding_every_face_once(*segmentation, plate);
  for (const Chart& chart : segmentation->charts) expect_developable(chart);
  // Through the pipeline too, however many faces it has: a man-made component asked for creases.
  const Atlas atlas = unwrap_parts(plate, {"segmenter.man_made_charts=creases"});
  EXPECT_LT(atlas.report["stretch"]["gl_mean_E"].get<double>(), 1e-3);
  EXPECT_EQ(atlas.report["stretch"]["flipped"], 0);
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

TEST(CreaseCharts, AssemblyOfBoxesGetsEachBoxsCharts) {
  const Mesh box = shapes::cube(2);
  const std::optional<Segmentation> alone = segment_by_creases(box, {});
  ASSERT_TRUE(alone);
  Mesh parts;
  const int copies = 6;
  for (int copy = 0; copy < copies; ++copy) {
    const int offset = parts.num_vertices();
    for (const Vec3& p : box.positions) parts.positions.push_back(p + Vec3(3.0 * copy, -0.7 * copy, 0.2 * copy));
    for (const Face& f : box.faces) parts.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  }
  const Atlas atlas = unwrap_parts(parts, {});
  EXPECT_EQ(atlas.report["charts"].get<size_t>(), copies * alone->charts.size());
  // Each chart holds faces of one box, and the same faces as the lone box's charts.
  std::map<int, std::set<int>> chart_faces;
  for (int f = 0; f < parts.num_faces(); ++f) chart_faces[atlas.face_chart[f]].insert(f);
  std::set<std::set<int>> lone;
  for (const Chart& chart : alone->charts) lone.insert({chart.face_source.begin(), chart.face_source.end()});
  for (const auto& [chart, faces] : chart_faces) {
    const int copy = *faces.begin() / box.num_faces();
    std::set<int> local;
    for (int f : faces) local.insert(f - copy * box.num_faces());
    EXPECT_TRUE(lone.contains(local)) << "chart " << chart << " of box " << copy;
  }
  EXPECT_LT(atlas.report["stretch"]["gl_mean_E"].get<double>(), 1e-3);
}

TEST(CreaseCharts, BadAnglesNameTheirKey) {
  register_builtin_plugins();
  for (const std::string key : {"crease_degrees", "cone_degrees", "developable_degrees", "merge_cone_degrees",
                                "small_region_share", "man_made_flat_share", "man_made_sharp_share",
                                "coplanar_degrees", "man_made_max_stretch"}) {
    try {
      SegmenterRegistry::instance().create(YAML::Load("{name: feature, " + key + ": -3}"), "segmenter");
      ADD_FAILURE() << key << " = -3 was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  for (const std::string key : {"small_components", "man_made_charts"})
    EXPECT_THROW(SegmenterRegistry::instance().create(YAML::Load("{name: feature, " + key + ": boxes}"), "segmenter"),
                 ConfigError);
}

}  // namespace
}  // namespace fa
