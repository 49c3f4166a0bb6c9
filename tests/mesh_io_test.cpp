#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/mesh_io.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "tests/scratch_dir_fixture.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

class MeshIo : public testing::ScratchDirTest {
 protected:
  MeshIo() : ScratchDirTest("mesh_io") {}

  // The InputError message of loading `path`, or "" if it loads.
  static std::string load_error(const std::string& path, bool strict = false) {
    try {
      load_mesh(path, {.strict = strict});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

const char* kTetrahedronObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";

TEST_F(MeshIo, EachBadInputHasItsOwnError) {
  struct Case {
    std::string path, expected;
  };
  const std::vector<Case> cases = {
      {(dir_ / "missing.obj").string(), "no such file"},
      {write("mesh.xyz", "1 2 3\n"), "unknown extension '.xyz'"},
      {write("empty.obj", ""), "the file is empty"},
      {write("garbage.off", "hello world\n"), "bad OFF header count"},
      {write("truncated.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nprop"), "end_header"},
      {write("vertices_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces"},
      {write("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "NaN or infinite"},
      {write("inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n"), "NaN or infinite"},
      {write("word.obj", "v 0 zero 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "is not a number"},
      {write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "face index out of range"},
      {write("range.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"),
       "refers to vertex 5"},
      {write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "no faces left after dropping 1 zero-area"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path);
    const std::string message = load_error(c.path);
    EXPECT_NE(message.find(c.path), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
  EXPECT_NE(load_error(dir_.string() + "/").find("directory"), std::string::npos);
}

TEST_F(MeshIo, ReadsAllFormatsAlike) {
  // The same tetrahedron in every format; binary STL with a header that starts with "solid".
  std::string off = "OFF\n# comment\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
  std::string ply_header =
      "ply\ncomment before format\nformat FORMAT 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const float points[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  std::string ply_ascii = ply_header;
  ply_ascii.replace(ply_ascii.find("FORMAT"), 6, "ascii");
  for (const auto& p : points) ply_ascii += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  for (const auto& f : faces) ply_ascii += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  std::string ply_binary = ply_header;
  ply_binary.replace(ply_binary.find("FORMAT"), 6, "binary_little_endian");
  for (const auto& p : points) ply_binary.append(reinterpret_cast<const char*>(p), sizeof(p));
  for (const auto& f : faces) {
    ply_binary.push_back(3);
    ply_binary.append(reinterpret_cast<const char*>(f), sizeof(f));
  }
  std::string stl_ascii = "solid tet\n";
  std::string stl_binary(80, ' ');
  std::memcpy(stl_binary.data(), "solid but binary", 16);
  const std::uint32_t count = 4;
  stl_binary.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& f : faces) {
    stl_ascii += "facet normal 0 0 0\nouter loop\n";
    const float normal[3] = {0, 0, 0};
    stl_binary.append(reinterpret_cast<const char*>(normal), sizeof(normal));
    for (int k = 0; k < 3; ++k) {
      const auto& p = points[f[k]];
      stl_ascii += "vertex " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
      stl_binary.append(reinterpret_cast<const char*>(p), sizeof(p));
    }
    stl_binary.append(2, '\0');
    stl_ascii += "endloop\nendfacet\n";
  }
  stl_ascii += "endsolid tet\n";

  for (const std::string& path : {write("tet.obj", kTetrahedronObj), write("tet.off", off), write("tet_ascii.ply", ply_ascii),
                                  write("tet_binary.ply", ply_binary), write("tet_ascii.stl", stl_ascii),
                                  write("tet_binary.stl", stl_binary)}) {
    SCOPED_TRACE(path);
    const ValidatedMesh loaded = load_mesh(path);
    ASSERT_EQ(loaded.mesh.num_vertices(), 4);  // STL corners welded
    ASSERT_EQ(loaded.mesh.num_faces(), 4);
    EXPECT_FALSE(loaded.report.repaired());
    const std::vector<ComponentInfo> info = component_info(loaded.mesh);
    ASSERT_EQ(info.size(), 1u);
    EXPECT_EQ(info[0].euler_characteristic, 2);
    EXPECT_EQ(info[0].boundary_loops, 0);
    for (int f = 0; f < 4; ++f) EXPECT_EQ(loaded.face_source[f], f);
    EXPECT_NEAR(surface_area(loaded.mesh), 1.5 + std::sqrt(3.0) / 2, 1e-6);
  }
}

TEST_F(MeshIo, TriangulatesNonConvexPolygonsKeepingTheirArea) {
  // An L-shaped hexagon and a star (non-convex, 10 corners) in the plane z = 1, plus a quad.
  std::string obj =
      "v 0 0 1\nv 2 0 1\nv 2 1 1\nv 1 1 1\nv 1 2 1\nv 0 2 1\n"
      "f 1 2 3 4 5 6\n";
  double star_area = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double angle = 2 * M_PI * i / 10, radius = i % 2 ? 0.4 : 1.0;
    obj += "v " + std::to_string(5 + radius * std::cos(angle)) + " " + std::to_string(radius * std::sin(angle)) + " 1\n";
  }
  star_area = 10 * 0.5 * 1.0 * 0.4 * std::sin(2 * M_PI / 10);
  obj += "f 7 8 9 10 11 12 13 14 15 16\n";
  const ValidatedMesh loaded = load_mesh(write("polygons.obj", obj));
  ASSERT_EQ(loaded.mesh.num_faces(), 4 + 8);
  EXPECT_EQ(loaded.report.triangulated_polygons, 2);
  double l_area = 0.0, s_area = 0.0;
  for (int f = 0; f < loaded.mesh.num_faces(); ++f) {
    // Every triangle keeps the polygon's (counter-clockwise, +z) winding: no fold.
    EXPECT_GT(face_normal(loaded.mesh, f).z(), 0.99);
    (loaded.face_source[f] == 0 ? l_area : s_area) += face_area(loaded.mesh, f);
  }
  EXPECT_NEAR(l_area, 3.0, 1e-9);
  EXPECT_NEAR(s_area, star_area, 1e-5);
}

TEST_F(MeshIo, RepairsAreCountedListedAndForbiddenWhenStrict) {
  // Two tetrahedra sharing vertex 1 (a non-manifold vertex), a flipped face (record 3), a
  // duplicate face (record 8), a face with a repeated index (record 9) and a zero-area face
  // (record 10); the last three are left out of the surface and kept aside for the output.
  const std::string obj = std::string(
                              "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                              "v -1 0 0\nv 0 -1 0\nv 0 0 -1\nv 5 5 5\n"
                              "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 3 4\n"   // record 3 flipped
                              "f 1 5 6\nf 1 7 5\nf 1 6 7\nf 5 7 6\n"   // second tetrahedron at vertex 1
                              "f 1 2 4\n"                              // duplicate of record 1
                              "f 2 2 3\n");                            // repeated index
  const std::string path = write("defects.obj", obj + "v 10 0 0\nv 11 0 0\nv 12 0 0\nf 9 10 11\n");
  const ValidatedMesh loaded = load_mesh(path);
  const RepairReport& r = loaded.report;
  EXPECT_TRUE(r.repaired());
  EXPECT_EQ(r.input_faces, 11);
  EXPECT_TRUE(r.skipped_records.empty());
  EXPECT_EQ(r.repeated_index_faces, std::vector<int>{9});
  EXPECT_EQ(r.duplicate_faces, std::vector<int>{8});
  EXPECT_EQ(r.zero_area_faces, std::vector<int>{10});
  EXPECT_EQ(r.non_manifold_vertices, 1);
  EXPECT_EQ(r.vertex_copies_added, 1);
  EXPECT_EQ(r.flipped_faces, 1);
  EXPECT_EQ(r.unreferenced_vertices, 4);  // vertex 8, and the three only the zero-area face used
  EXPECT_EQ(loaded.mesh.num_faces(), 8);
  const std::vector<ComponentInfo> info = component_info(loaded.mesh);
  ASSERT_EQ(info.size(), 2u);
  for (const ComponentInfo& c : info) {
    EXPECT_EQ(c.euler_characteristic, 2);
    EXPECT_EQ(c.boundary_loops, 0);
  }
  // Every kept input face reaches the result exactly once.
  std::vector<int> sources = loaded.face_source;
  std::sort(sources.begin(), sources.end());
  EXPECT_EQ(sources, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  ASSERT_EQ(loaded.dropped_faces.size(), 3u);
  EXPECT_EQ(loaded.dropped_faces[0].record, 8);
  EXPECT_EQ(loaded.dropped_faces[0].twin, 1);
  EXPECT_EQ(loaded.dropped_faces[1].vertices, (Face{1, 1, 2}));
  EXPECT_EQ(loaded.dropped_faces[2].positions[2], Vec3(12, 0, 0));
  for (const DroppedFace& d : loaded.dropped_faces) EXPECT_EQ(d.kept_faces_before, 8);
  const std::string strict = load_error(path, true);
  EXPECT_NE(strict.find("--strict"), std::string::npos) << strict;
  EXPECT_NE(strict.find("duplicate"), std::string::npos) << strict;
}

TEST_F(MeshIo, NonManifoldEdgeIsSplitIntoManifoldSheets) {
  // Three triangles on one edge (a "book" with three pages).
  const ValidatedMesh loaded =
      load_mesh(write("book.obj", "v 0 0 0\nv 0 0 1\nv 1 0 0\nv 0 1 0\nv -1 -1 0\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"));
  EXPECT_EQ(loaded.report.non_manifold_edges, 1);
  const Topology topology = build_topology(loaded.mesh);
  for (int e = 0; e < topology.num_edges(); ++e) EXPECT_LE(topology.edge_faces.row_size(e), 2);
  EXPECT_EQ(loaded.mesh.num_faces(), 3);
}

TEST_F(MeshIo, MalformedOffFaceLinesAreSkippedWithTheirLine) {
  const std::string path = write("cracked.off",
                                 "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n4 0 1 3 1.000 0.0 0.0\n3 1 2 3\n");
  const ValidatedMesh loaded = load_mesh(path);
  ASSERT_EQ(loaded.report.skipped_records.size(), 1u);
  EXPECT_EQ(loaded.report.skipped_records[0].record, 1);
  EXPECT_EQ(loaded.report.skipped_records[0].line, 8);
  EXPECT_EQ(loaded.face_source, (std::vector<int>{0, 2}));
  EXPECT_NE(load_error(path, true).find("malformed"), std::string::npos);

  // A face size as large as a long long holds is a count the line does not have (UBSan found
  // the size + 1 that overflowed).
  const ValidatedMesh huge = load_mesh(write("huge.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n9223372036854775807 0 1 2\n3 0 1 2\n"));
  ASSERT_EQ(huge.report.skipped_records.size(), 1u);
  EXPECT_NE(huge.report.skipped_records[0].reason.find("lists only 3 values"), std::string::npos)
      << huge.report.skipped_records[0].reason;
  EXPECT_EQ(huge.face_source, (std::vector<int>{1}));
}

TEST_F(MeshIo, AFileWhoseOnlyFaceRepeatsAVertexIsAnError) {
  // Every face dropped before the duplicate search: its bucket sort had no items, and UBSan (the
  // off reader's fuzzer) reported the null data() it offset. Run in the sanitized build, this test
  // keeps that fixed; everywhere it checks the message.
  const std::string path = write("repeated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 5 0\n3 0 1 0\n");
  const std::string message = load_error(path);
  EXPECT_EQ(message.rfind(path + ": no faces left", 0), 0u) << message;
  EXPECT_NE(message.find("1 repeated-index"), std::string::npos) << message;
}

// A Moebius strip of 8 quads as OBJ text: a closed band whose ends are glued with a half twist.
std::string moebius_strip_obj() {
  std::string obj;
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    for (int side = -1; side <= 1; side += 2) {
      const double w = 0.3 * side;
      const double r = 1 + w * std::cos(t / 2);
      obj += "v " + std::to_string(r * std::cos(t)) + " " + std::to_string(r * std::sin(t)) + " " +
             std::to_string(w * std::sin(t / 2)) + "\n";
    }
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i + 1, b = 2 * i + 2;
    int c = 2 * ((i + 1) % n) + 2, d = 2 * ((i + 1) % n) + 1;
    if (i == n - 1) std::swap(c, d);  // the half twist
    obj += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
  }
  return obj;
}

TEST_F(MeshIo, MoebiusStripIsCutOpenAndReported) {
  const std::string obj = moebius_strip_obj();
  const std::string path = write("moebius.obj", obj);
  const ValidatedMesh loaded = load_mesh(path);
  EXPECT_EQ(loaded.report.non_orientable_components, 1);
  EXPECT_GE(loaded.report.orientation_cut_edges, 1);
  const std::vector<ComponentInfo> info = component_info(loaded.mesh);
  ASSERT_EQ(info.size(), 1u);
  // Cut open, the strip is a disk.
  EXPECT_EQ(info[0].euler_characteristic, 1);
  EXPECT_EQ(info[0].boundary_loops, 1);
  EXPECT_NE(load_error(path, true).find("non-orientable"), std::string::npos);
}

TEST_F(MeshIo, NonManifoldVerticesAreCountedBeforeAnOrientationCut) {
  // The strip's cut gives the ends of the cut edge two fans each, which the file's surface does
  // not have; the bowtie beside it (two triangles sharing only vertex 17) has one.
  const std::string obj = moebius_strip_obj() +
                          "v 5 0 0\nv 6 0 0\nv 6 1 0\nv 4 0 0\nv 4 -1 0\n"
                          "f 17 18 19\nf 17 20 21\n";
  const ValidatedMesh loaded = load_mesh(write("moebius_bowtie.obj", obj));
  EXPECT_GE(loaded.report.orientation_cut_edges, 1);
  EXPECT_EQ(loaded.report.non_manifold_vertices, 1);
}

TEST_F(MeshIo, WeldsOnlyIdenticalPositions) {
  std::vector<Vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 0, 1e-12}};
  const std::vector<int> index = weld_identical_positions(positions);
  EXPECT_EQ(index, (std::vector<int>{0, 1, 0, 2}));
  EXPECT_EQ(positions.size(), 3u);
}

}  // namespace
}  // namespace fa
