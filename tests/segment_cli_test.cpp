// End to end through `featureatlas segment`: the PLY holds every input face in input order, the
// faces validation set aside (duplicates, repeated-index faces) included, coloured as the chart
// they join.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/shapes.hpp"
#include "tests/harness_fixtures.hpp"
#include "tests/scratch_dir_fixture.hpp"

namespace fa {
namespace {

// A labelled PLY as write_labelled_ply writes it (ascii: x y z r g b; faces "3 a b c"), as the
// corner positions and colours of each face.
struct PlyFace {
  std::array<Vec3, 3> positions;
  std::array<std::array<int, 3>, 3> colours;
};

std::vector<PlyFace> read_labelled_ply(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  size_t vertices = 0, faces = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string word, element;
    words >> word;
    if (word == "element") {
      words >> element;
      (element == "vertex" ? vertices : faces) = std::stoul(std::string(std::istreambuf_iterator<char>(words), {}));
    }
  }
  std::vector<Vec3> positions(vertices);
  std::vector<std::array<int, 3>> colours(vertices);
  for (size_t v = 0; v < vertices; ++v)
    in >> positions[v].x() >> positions[v].y() >> positions[v].z() >> colours[v][0] >> colours[v][1] >> colours[v][2];
  std::vector<PlyFace> result(faces);
  for (PlyFace& face : result) {
    int corners = 0;
    in >> corners;
    EXPECT_EQ(corners, 3);
    for (int k = 0; k < 3; ++k) {
      size_t v = 0;
      in >> v;
      EXPECT_LT(v, vertices);
      if (v >= vertices) continue;
      face.positions[k] = positions[v];
      face.colours[k] = colours[v];
    }
  }
  EXPECT_TRUE(in.good()) << path;
  return result;
}

class SegmentCli : public testing::ScratchDirTest {
 protected:
  SegmentCli() : ScratchDirTest("segment_cli") {}
};

TEST_F(SegmentCli, EveryInputFaceIsInThePlyInInputOrder) {
  // An icosphere (80 faces, several charts) with a repeat of face 10 after face 20 and a face with
  // a repeated index at the end: 82 face records.
  const Mesh sphere = shapes::icosphere(1);
  std::vector<Face> faces = sphere.faces;
  const Face twin = faces[10];
  faces.insert(faces.begin() + 21, Face{twin[1], twin[2], twin[0]});
  faces.push_back(Face{0, 0, 1});
  std::ostringstream obj;
  obj.precision(17);
  for (const Vec3& p : sphere.positions) obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const Face& f : faces) obj << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  const std::string input = write("sphere.obj", obj.str());

  const testing::CliResult run = testing::run_cli("--quiet segment " + input + " -o " + (dir_ / "out.ply").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<PlyFace> ply = read_labelled_ply((dir_ / "out.ply").string());
  ASSERT_EQ(ply.size(), faces.size());
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(ply[f].positions[k], sphere.positions[faces[f][k]]) << "face " << f << " corner " << k;
  // One colour per face (its chart's), and the repeat takes its twin's.
  for (const PlyFace& face : ply) EXPECT_TRUE(face.colours[0] == face.colours[1] && face.colours[1] == face.colours[2]);
  EXPECT_EQ(ply[21].colours[0], ply[10].colours[0]);
  // The charts are not all one colour, so that the check above can tell a wrong chart.
  EXPECT_TRUE(std::any_of(ply.begin(), ply.end(), [&](const PlyFace& face) { return face.colours[0] != ply[10].colours[0]; }));
}

}  // namespace
}  // namespace fa
