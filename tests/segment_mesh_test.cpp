// segment_mesh: every face of every component gets a chart, charts are numbered component after
// component; the CLI's `segment` command reports the same counts.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "apps/pipeline/segment_mesh.hpp"
#include "core/ply_writer.hpp"
#include "core/shapes.hpp"
#include "tests/scratch_dir_fixture.hpp"

namespace fa {
namespace {

class SegmentMesh : public testing::ScratchDirTest {
 protected:
  SegmentMesh() : ScratchDirTest("segment_mesh") {}
};

// Two spheres apart: two components of 320 faces each.
Mesh two_spheres() {
  Mesh mesh = shapes::icosphere(2);
  const int n = mesh.num_vertices(), m = mesh.num_faces();
  for (int v = 0; v < n; ++v) mesh.positions.push_back(mesh.positions[v] + Vec3(3, 0, 0));
  for (int f = 0; f < m; ++f) mesh.faces.push_back({mesh.faces[f][0] + n, mesh.faces[f][1] + n, mesh.faces[f][2] + n});
  return mesh;
}

TEST_F(SegmentMesh, EveryFaceHasAChartNumberedByComponent) {
  register_segmenters();
  const Mesh mesh = two_spheres();
  const auto segmenter = SegmenterRegistry::instance().create(YAML::Load("{name: disk-cut}"), "segmenter");
  Progress progress;
  const MeshSegmentation segmentation = segment_mesh(mesh, *segmenter, "two spheres", 1, progress);
  EXPECT_EQ(segmentation.components, 2);
  EXPECT_EQ(segmentation.charts, 2);  // disk-cut: one chart per component
  ASSERT_EQ(segmentation.face_chart.size(), mesh.faces.size());
  const int half = mesh.num_faces() / 2;
  for (int f = 0; f < mesh.num_faces(); ++f) EXPECT_EQ(segmentation.face_chart[f], f < half ? 0 : 1) << f;
  EXPECT_EQ(segmentation.diagnostics.size(), 2u);

  // The feature segmenter on the same mesh: charts of the first sphere come before the second's.
  const auto feature = SegmenterRegistry::instance().create(YAML::Load("{name: feature}"), "segmenter");
  const MeshSegmentation features = segment_mesh(mesh, *feature, "two spheres", 1, progress);
  int last_of_first = -1, first_of_second = features.charts;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    ASSERT_GE(features.face_chart[f], 0);
    if (f < half) last_of_first = std::max(last_of_first, features.face_chart[f]);
    else first_of_second = std::min(first_of_second, features.face_chart[f]);
  }
  EXPECT_LT(last_of_first, first_of_second);
}

TEST_F(SegmentMesh, TheCliReportsTheCounts) {
  const std::string mesh = (dir_ / "two_spheres.ply").string(), report = (dir_ / "report.json").string();
  write_ply(mesh, two_spheres(), {}, {});
  const std::string command = std::string(FEATUREATLAS_CLI) + " --quiet segment " + mesh + " -o " +
                              (dir_ / "charts.ply").string() + " --segmenter disk-cut --report " + report;
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  std::ifstream in(report);
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["charts"], 2);
  EXPECT_EQ(json["segmenter"], "disk-cut");
  EXPECT_EQ(json["components"].size(), 2u);
}

}  // namespace
}  // namespace fa
