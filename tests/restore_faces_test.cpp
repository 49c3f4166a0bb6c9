// Every input face in the output: the triangles validation sets aside (duplicates, zero-area and
// repeated-index faces) go back into the atlas in input order, with UVs on a chart.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "apps/pipeline/default_config.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "apps/pipeline/restore_faces.hpp"
#include "core/errors.hpp"
#include "core/validation.hpp"
#include "tests/soup_records.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

// An atlas of the validated mesh as the pipeline would hand it over: every face its own UV
// triangle, charts by face number modulo 3 (so that a neighbour's chart often lacks a corner).
Atlas stand_in_atlas(const ValidatedMesh& input) {
  Atlas atlas;
  atlas.mesh = input.mesh;
  atlas.input_face = input.face_source;
  for (int f = 0; f < input.mesh.num_faces(); ++f) {
    atlas.face_chart.push_back(f % 3);
    atlas.uv_faces.push_back({3 * f, 3 * f + 1, 3 * f + 2});
    const double s = (f % 97) / 100.0;
    atlas.uv.insert(atlas.uv.end(), {Vec2(s, s), Vec2(s + 0.01, s), Vec2(s, s + 0.01)});
  }
  return atlas;
}

// Checks a restored atlas against the file: face count and order, corner positions as read, the
// kept faces' UVs untouched, duplicates on their twin's UVs, every UV index valid.
void expect_every_input_face(const PolygonSoup& soup, const ValidatedMesh& input, const Atlas& before,
                             const Atlas& after) {
  const std::vector<int> records = expected_face_records(soup);
  ASSERT_EQ(after.mesh.num_faces(), static_cast<int>(records.size()));
  ASSERT_EQ(after.input_face, records);
  ASSERT_EQ(after.uv_faces.size(), records.size());
  ASSERT_EQ(after.face_chart.size(), records.size());
  std::map<int, const std::vector<int>*> polygon_of;
  for (size_t p = 0; p < soup.polygons.size(); ++p) polygon_of[soup.polygon_record[p]] = &soup.polygons[p];
  for (int v = 0; v < before.mesh.num_vertices(); ++v) ASSERT_EQ(after.mesh.positions[v], before.mesh.positions[v]);
  int kept = 0;
  size_t dropped = 0;
  for (int f = 0; f < after.mesh.num_faces(); ++f) {
    // Corners at the positions of the record's corners, exactly.
    std::set<std::array<double, 3>> corners;
    for (int v : *polygon_of.at(records[f]))
      corners.insert({soup.positions[v].x(), soup.positions[v].y(), soup.positions[v].z()});
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = after.mesh.positions.at(after.mesh.faces[f][k]);
      ASSERT_TRUE(corners.count({p.x(), p.y(), p.z()})) << "face " << f;
      ASSERT_LT(after.uv_faces[f][k], static_cast<int>(after.uv.size()));
    }
    const bool is_kept =
        kept < before.mesh.num_faces() && (dropped == input.dropped_faces.size() ||
                                           input.dropped_faces[dropped].kept_faces_before > kept);
    if (is_kept) {
      ASSERT_EQ(after.mesh.faces[f], before.mesh.faces[kept]);
      ASSERT_EQ(after.uv_faces[f], before.uv_faces[kept]);
      ASSERT_EQ(after.face_chart[f], before.face_chart[kept]);
      ++kept;
      continue;
    }
    const DroppedFace& d = input.dropped_faces[dropped++];
    if (d.twin >= 0) {
      ASSERT_EQ(after.face_chart[f], before.face_chart[d.twin]);
      std::set<int> twin_uvs(before.uv_faces[d.twin].begin(), before.uv_faces[d.twin].end());
      for (int t : after.uv_faces[f]) ASSERT_TRUE(twin_uvs.count(t)) << "face " << f;
    }
    const Vec2& t = after.uv[after.uv_faces[f][0]];
    ASSERT_TRUE(t.allFinite() && t.minCoeff() >= 0.0 && t.maxCoeff() <= 1.0);
  }
  EXPECT_EQ(kept, before.mesh.num_faces());
  EXPECT_EQ(dropped, input.dropped_faces.size());
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("featureatlas_restore_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(RestoreFaces, DuplicatesZeroAreaAndRepeatedIndexFacesComeBackInOrder) {
  // A square of two triangles, then a repeat of the first (reversed), a zero-area sliver on
  // the diagonal with a vertex of its own (5, on the diagonal's middle), a face with a repeated
  // index, and a zero-area island far away (6, 7, 8 collinear).
  const fs::path path = write_file("square.obj",
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 0\n"
                                   "v 5 5 5\nv 6 6 6\nv 7 7 7\n"
                                   "f 1 2 3\nf 1 3 4\nf 3 2 1\nf 1 5 3\nf 2 2 4\nf 6 7 8\n");
  const PolygonSoup soup = read_polygon_soup(path.string());
  const ValidatedMesh input = validate_and_repair(soup);
  ASSERT_EQ(input.mesh.num_faces(), 2);
  ASSERT_EQ(input.dropped_faces.size(), 4u);
  EXPECT_EQ(input.dropped_faces[0].reason, DroppedFace::Reason::duplicate);
  EXPECT_EQ(input.dropped_faces[0].twin, 0);
  EXPECT_EQ(input.report.duplicate_faces, (std::vector<int>{2}));
  EXPECT_EQ(input.report.zero_area_faces, (std::vector<int>{3, 5}));
  EXPECT_EQ(input.report.repeated_index_faces, (std::vector<int>{4}));
  const Atlas before = stand_in_atlas(input);
  Atlas after = before;
  restore_dropped_faces(input, after);
  expect_every_input_face(soup, input, before, after);
  // The duplicate in its own winding on its twin's UVs: corner k of face 2 is vertex 3 - k.
  EXPECT_EQ(after.uv_faces[2], (Face{before.uv_faces[0][2], before.uv_faces[0][1], before.uv_faces[0][0]}));
  // The sliver 1 5 3 lies on the chart of face 0 (the lowest face at vertex 1), its corners 1 and
  // 3 at face 0's UVs, its vertex 5 (used by no kept face) added at its position and put at the
  // centroid of face 0's UV triangle.
  EXPECT_EQ(after.face_chart[3], before.face_chart[0]);
  EXPECT_EQ(after.uv_faces[3][0], before.uv_faces[0][0]);
  EXPECT_EQ(after.uv_faces[3][2], before.uv_faces[0][2]);
  EXPECT_EQ(after.mesh.positions[after.mesh.faces[3][1]], Vec3(0.5, 0.5, 0));
  const Vec2 centroid = (before.uv[0] + before.uv[1] + before.uv[2]) / 3.0;
  EXPECT_EQ(after.uv[after.uv_faces[3][1]], centroid);
  // The island touches nothing: chart of face 0, three new vertices, one point.
  EXPECT_EQ(after.face_chart[5], before.face_chart[0]);
  EXPECT_EQ(after.mesh.num_vertices(), input.mesh.num_vertices() + 4);
  fs::remove(path);
}

TEST(RestoreFaces, EveryFaceOfEverySharedMesh) {
  const fs::path dir = FEATUREATLAS_SHARED_MESHES_DIR;
  if (!fs::exists(dir)) GTEST_SKIP() << "no shared meshes at " << dir;
  int meshes = 0, restored = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (!is_supported_mesh_extension(file_extension(entry.path().string()))) continue;
    SCOPED_TRACE(entry.path().filename().string());
    PolygonSoup soup;
    ValidatedMesh input;
    try {
      soup = read_polygon_soup(entry.path().string());
      input = validate_and_repair(soup);
    } catch (const InputError&) {
      continue;  // the rejected files: shared_meshes_test checks their messages
    }
    const Atlas before = stand_in_atlas(input);
    Atlas after = before;
    restore_dropped_faces(input, after);
    expect_every_input_face(soup, input, before, after);
    if (!input.dropped_faces.empty())
      RecordProperty(entry.path().filename().string(), static_cast<int>(input.dropped_faces.size()));
    ++meshes;
    restored += static_cast<int>(input.dropped_faces.size());
  }
  RecordProperty("meshes", meshes);
  RecordProperty("restored_faces", restored);
  EXPECT_GE(meshes, 60);
  EXPECT_GE(restored, 10);
}

// The whole pipeline on the shared meshes with duplicate and zero-area faces: the atlas holds every
// input face in order, and the stretch figures count only the surface's triangles.
TEST(RestoreFaces, UnwrapKeepsEveryFaceOfDefectiveMeshes) {
  const fs::path dir = FEATUREATLAS_SHARED_MESHES_DIR;
  if (!fs::exists(dir)) GTEST_SKIP() << "no shared meshes at " << dir;
  UnwrapOptions options;
  options.config = YAML::Load(std::string(kDefaultConfigYaml));
  options.config["quality"]["image_error"]["enabled"] = false;
  for (const char* name : {"degenerated_duplicate_faces.obj", "degtri_four.off", "degenerate_edge.obj",
                           "zero_length_edge.obj", "double_sided.obj"}) {
    SCOPED_TRACE(name);
    const std::string path = (dir / name).string();
    const PolygonSoup soup = read_polygon_soup(path);
    const ValidatedMesh input = validate_and_repair(soup);
    Progress quiet;
    const Atlas atlas = unwrap_file(path, options, quiet);
    EXPECT_EQ(atlas.input_face, expected_face_records(soup));
    EXPECT_EQ(atlas.report["input"]["restored_faces"].get<size_t>(), input.dropped_faces.size());
    EXPECT_EQ(atlas.report["stretch"]["triangles"].get<int>(), input.mesh.num_faces());
    for (const Face& t : atlas.uv_faces)
      for (int i : t) ASSERT_TRUE(atlas.uv.at(i).minCoeff() >= 0.0 && atlas.uv.at(i).maxCoeff() <= 1.0);
  }
}

}  // namespace
}  // namespace fa
