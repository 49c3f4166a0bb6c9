// The readers keep positions exactly as the file holds them (text to the nearest double, binary
// widened exactly) and read every PLY the format allows: each property type, list counts of
// any integer type, both byte orders, triangle strips with -1 restarts.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/pipeline/pipeline.hpp"
#include "core/errors.hpp"
#include "core/mesh_io.hpp"
#include "core/mesh_readers.hpp"
#include "core/validation.hpp"
#include "tests/scratch_dir_fixture.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

class MeshReaders : public testing::ScratchDirTest {
 protected:
  MeshReaders() : ScratchDirTest("readers") {}
};

// The coordinates of an OBJ's `v` lines or an ASCII OFF's vertex lines, each token through the C
// library's strtod (correctly rounded), independently of the project's reader.
std::vector<Vec3> coordinates_by_strtod(const fs::path& path) {
  std::ifstream in(path);
  std::vector<Vec3> points;
  const bool off = path.extension() == ".off";
  long long vertices = -1;
  bool header = off;
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, off ? line.find('#') : std::string::npos);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    if (off) {
      if (header) {
        header = false;
        if (w[0].find_first_not_of("STCNOF4n") == std::string::npos) {
          if (w.size() == 1) continue;
          w.erase(w.begin());
        } else {
          w[0] = w[0].substr(w[0].find_first_not_of("STCNOF4n"));
        }
      }
      if (vertices < 0) {
        vertices = std::stoll(w[0]);
        continue;
      }
      if (static_cast<long long>(points.size()) == vertices) break;
      points.emplace_back(std::strtod(w[0].c_str(), nullptr), std::strtod(w[1].c_str(), nullptr),
                          std::strtod(w[2].c_str(), nullptr));
    } else if (w[0] == "v") {
      points.emplace_back(std::strtod(w[1].c_str(), nullptr), std::strtod(w[2].c_str(), nullptr),
                          std::strtod(w[3].c_str(), nullptr));
    }
  }
  return points;
}

TEST_F(MeshReaders, PositionsOfEverySharedTextMeshAreTheFilesNumbers) {
  const fs::path dir = FEATUREATLAS_SHARED_MESHES_DIR;
  if (!fs::exists(dir)) GTEST_SKIP() << "no shared meshes at " << dir;
  int meshes = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string extension = file_extension(entry.path().string());
    if (extension != "obj" && extension != "off") continue;
    SCOPED_TRACE(entry.path().filename().string());
    PolygonSoup soup;
    try {
      soup = read_polygon_soup(entry.path().string());
    } catch (const std::exception&) {
      continue;
    }
    const std::vector<Vec3> expected = coordinates_by_strtod(entry.path());
    ASSERT_EQ(soup.positions.size(), expected.size());
    // Bit for bit (== would let -0.0 pass for 0.0).
    for (size_t v = 0; v < expected.size(); ++v)
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(soup.positions[v][k]), std::bit_cast<std::uint64_t>(expected[v][k]))
            << "vertex " << v;
    ++meshes;
  }
  EXPECT_GE(meshes, 40);
}

TEST_F(MeshReaders, TheObjWrittenHoldsTheNumbersAsTheyWereWritten) {
  const std::string path = write("exact.obj",
                                 "v 0.151632 -1e-300 123456789.123\nv 1 0 0.1\nv 0 1 3.0000000000000004\n"
                                 "v 1e300 -0.000123 7\nf 1 2 3\nf 2 4 3\n");
  const PolygonSoup soup = read_polygon_soup(path);
  Atlas atlas;
  atlas.mesh.positions = soup.positions;
  atlas.mesh.faces = {{0, 1, 2}, {1, 3, 2}};
  atlas.uv = {Vec2(0, 0)};
  atlas.uv_faces.assign(atlas.mesh.faces.size(), Face{0, 0, 0});
  const std::string out = (dir_ / "out.obj").string();
  write_obj(atlas, out);
  std::ifstream in(out);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("v ", 0) == 0) lines.push_back(line);
  EXPECT_EQ(lines, (std::vector<std::string>{"v 0.151632 -1e-300 123456789.123", "v 1 0 0.1",
                                             "v 0 1 3.0000000000000004", "v 1e+300 -0.000123 7"}));
}

TEST_F(MeshReaders, ObjContinuationLinesJoinAndLinesKeepTheirNumbers) {
  const PolygonSoup soup = read_polygon_soup(
      write("continued.obj", "v 0 0 0\nv 1 0 \\\n0\nv 0 1 0\nf 1 2 \\\r\n3\nf 1 2 x\n"));
  ASSERT_EQ(soup.positions.size(), 3u);
  EXPECT_EQ(soup.positions[1], Vec3(1, 0, 0));
  EXPECT_EQ(soup.polygons, (std::vector<std::vector<int>>{{0, 1, 2}}));
  ASSERT_EQ(soup.skipped_records.size(), 1u);
  EXPECT_EQ(soup.skipped_records[0].line, 7);
  // Without continuations the line numbers are the file's too.
  const PolygonSoup plain = read_polygon_soup(write("plain.obj", "v 0 0 0\nv 1 0 0\n\nv 0 1 0\nf 1 2 3\nf 1 2\n"));
  ASSERT_EQ(plain.skipped_records.size(), 1u);
  EXPECT_EQ(plain.skipped_records[0].line, 6);
}

// A PLY header for `elements` (each "element ... / property ..." block) in `format`.
std::string ply_header(const std::string& format, const std::string& elements) {
  return "ply\nformat " + format + " 1.0\ncomment made by the test\n" + elements + "end_header\n";
}

template <class T>
void put(std::string& out, T value, bool big_endian) {
  auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(value);
  if (big_endian) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), bytes.size());
}

const double kSquare[4][3] = {{0.1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.3}};

TEST(LineScanner, GivesEveryLineWithoutItsEnd) {
  using Lines = std::vector<std::string_view>;
  EXPECT_EQ(io::split_lines("a\r\nb\n\nc"), (Lines{"a", "b", "", "c"}));
  EXPECT_EQ(io::split_lines("v 1 2 3\n"), (Lines{"v 1 2 3", ""}));
  EXPECT_EQ(io::split_lines(""), (Lines{""}));
  io::LineScanner scanner("x\ny");
  std::string_view line;
  ASSERT_TRUE(scanner.next(line));
  EXPECT_EQ(line, "x");
  ASSERT_TRUE(scanner.next(line));
  EXPECT_EQ(line, "y");
  EXPECT_FALSE(scanner.next(line));
  EXPECT_FALSE(scanner.next(line));
}

TEST_F(MeshReaders, PlyTriangleStripsWithRestartsGiveTheirTriangles) {
  // One strip 0 1 3 2 (two triangles, the second with the winding turned back), a restart, and
  // a strip 1 2 4 (one triangle); an extra element in between is read past.
  std::string text = ply_header("ascii",
                                "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                                "element material 1\nproperty uchar red\nproperty list uchar float weights\n"
                                "element tristrips 1\nproperty list int int vertex_indices\n");
  text += "0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 1 0\n7 2 0.5 0.25\n8 0 1 3 2 -1 1 4 2\n";
  const PolygonSoup soup = read_polygon_soup(write("strips.ply", text));
  ASSERT_EQ(soup.positions.size(), 5u);
  EXPECT_EQ(soup.polygons, (std::vector<std::vector<int>>{{0, 1, 3}, {3, 1, 2}, {1, 4, 2}}));
  EXPECT_EQ(soup.polygon_record, (std::vector<int>{0, 1, 2}));
  const ValidatedMesh mesh = validate_and_repair(soup);
  EXPECT_FALSE(mesh.report.repaired());  // the strip's alternating winding is consistent
  EXPECT_EQ(mesh.mesh.num_faces(), 3);
}

TEST_F(MeshReaders, PlyOfEveryTypeAndByteOrder) {
  // Coordinates as double, float and int16 (exactly representable); a list count of every integer
  // type with indices of every integer type, other properties of every type around them.
  const std::vector<std::string> integer_types = {"char", "uchar", "short", "ushort", "int", "uint",
                                                  "int8", "uint8", "int16", "uint16", "int32", "uint32"};
  for (const bool big_endian : {false, true}) {
    for (size_t t = 0; t < integer_types.size(); ++t) {
      const std::string count_type = integer_types[t], index_type = integer_types[(t + 5) % integer_types.size()];
      SCOPED_TRACE((big_endian ? "big endian, count " : "little endian, count ") + count_type + ", index " + index_type);
      std::string body;
      for (const auto& p : kSquare) {
        put<double>(body, p[0], big_endian);
        put<std::int8_t>(body, -3, big_endian);  // property char flags
        put<float>(body, static_cast<float>(p[1]), big_endian);
        put<double>(body, p[2], big_endian);
        put<std::uint16_t>(body, 513, big_endian);  // property ushort id
      }
      auto put_integer = [&](const std::string& type, long long v) {
        if (type == "char" || type == "int8") put<std::int8_t>(body, static_cast<std::int8_t>(v), big_endian);
        if (type == "uchar" || type == "uint8") put<std::uint8_t>(body, static_cast<std::uint8_t>(v), big_endian);
        if (type == "short" || type == "int16") put<std::int16_t>(body, static_cast<std::int16_t>(v), big_endian);
        if (type == "ushort" || type == "uint16") put<std::uint16_t>(body, static_cast<std::uint16_t>(v), big_endian);
        if (type == "int" || type == "int32") put<std::int32_t>(body, static_cast<std::int32_t>(v), big_endian);
        if (type == "uint" || type == "uint32") put<std::uint32_t>(body, static_cast<std::uint32_t>(v), big_endian);
      };
      for (const std::vector<int>& face : std::vector<std::vector<int>>{{0, 1, 2, 3}, {0, 2, 1}}) {
        put<float>(body, 0.5f, big_endian);  // property float32 quality
        put_integer(count_type, static_cast<long long>(face.size()));
        for (int v : face) put_integer(index_type, v);
        put<std::uint32_t>(body, 77, big_endian);  // property uint32 label
      }
      const std::string header = ply_header(
          big_endian ? "binary_big_endian" : "binary_little_endian",
          "element vertex 4\nproperty double x\nproperty char flags\nproperty float y\nproperty float64 z\n"
          "property ushort id\nelement face 2\nproperty float32 quality\nproperty list " + count_type + " " +
              index_type + " vertex_indices\nproperty uint32 label\n");
      const PolygonSoup soup = read_polygon_soup(write("types.ply", header + body));
      ASSERT_EQ(soup.positions.size(), 4u);
      for (int v = 0; v < 4; ++v) EXPECT_EQ(soup.positions[v], Vec3(kSquare[v][0], kSquare[v][1], kSquare[v][2]));
      EXPECT_EQ(soup.polygons, (std::vector<std::vector<int>>{{0, 1, 2, 3}, {0, 2, 1}}));
    }
  }
}

TEST_F(MeshReaders, BadPlysHaveClearErrors) {
  const std::string vertex = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases = {
      {"type.ply", ply_header("ascii", vertex + "element face 1\nproperty list uchar long vertex_indices\n"),
       "unknown property type"},
      {"float_count.ply", ply_header("ascii", vertex + "element face 1\nproperty list float int vertex_indices\n"),
       "integer type"},
      {"short.ply", ply_header("binary_little_endian", vertex) + std::string(20, '\0'), "ends inside element 'vertex'"},
      {"no_z.ply", ply_header("ascii", "element vertex 1\nproperty float x\nproperty float y\n") + "0 0\n", "lacks an x, y or z"},
      {"format.ply", ply_header("binary_middle_endian", vertex), "unknown format"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write(c.name, c.text);
    try {
      read_polygon_soup(path);
      ADD_FAILURE() << "read without error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
  // A face line that is not integers is skipped with its line, the others are read.
  const PolygonSoup soup = read_polygon_soup(
      write("skip.ply", ply_header("ascii", vertex + "element face 2\nproperty list uchar int vertex_indices\n") +
                            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n3 0 1 2\n"));
  ASSERT_EQ(soup.skipped_records.size(), 1u);
  EXPECT_EQ(soup.skipped_records[0].line, 14);
  EXPECT_EQ(soup.polygon_record, std::vector<int>{1});

  // An ascii value out of its type's range is a problem of its face, as a float is (UBSan found
  // the index 2^63 - 1 of an `int` list turned into a double and back: undefined past 2^63).
  const PolygonSoup range = read_polygon_soup(
      write("range.ply", ply_header("ascii", vertex + "element face 3\nproperty list uchar int vertex_indices\n") +
                             "0 0 0\n1 0 0\n0 1 0\n3 0 1 9223372036854775807\n256 0 1 2\n3 0 1 2\n"));
  ASSERT_EQ(range.skipped_records.size(), 2u);
  EXPECT_NE(range.skipped_records[0].reason.find("'9223372036854775807' is out of the range"), std::string::npos)
      << range.skipped_records[0].reason;
  EXPECT_NE(range.skipped_records[1].reason.find("'256' is out of the range"), std::string::npos)
      << range.skipped_records[1].reason;
  EXPECT_EQ(range.polygon_record, std::vector<int>{2});
}

}  // namespace
}  // namespace fa
