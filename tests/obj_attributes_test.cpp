// An OBJ's materials and normals survive unwrapping: the atlas OBJ has its mtllib lines, switches
// material where the input did, and gives every corner the normal the input gave it.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "apps/pipeline/default_config.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "tests/scratch_dir_fixture.hpp"

namespace fa {
namespace {

class ObjAttributes : public testing::ScratchDirTest {
 protected:
  ObjAttributes() : ScratchDirTest("obj_attributes") {}
};

TEST_F(ObjAttributes, MaterialsAndNormalsOfACubeReachItsAtlas) {
  // A cube of six quads, each with its own normal: three faces "red" (references i//n), three
  // "blue" (i/t/n), with a texture coordinate the atlas replaces.
  const std::string cube =
      "mtllib my materials.mtl\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "vt 0.5 0.5\n"
      "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n"
      "usemtl red\n"
      "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
      "usemtl blue\n"
      "f 2/1/4 3/1/4 7/1/4 6/1/4\nf 3/1/-2 4/1/-2 8/1/-2 7/1/-2\nf 4/1/6 1/1/6 5/1/6 8/1/6\n";
  const std::string input = write("cube.obj", cube);
  UnwrapOptions options;
  options.config = YAML::Load(std::string(kDefaultConfigYaml));
  options.config["quality"]["image_error"]["enabled"] = false;
  Progress quiet;
  const Atlas atlas = unwrap_file(input, options, quiet);
  const std::string output = (dir_ / "atlas.obj").string();
  write_obj(atlas, output);

  std::ifstream in(output);
  std::vector<std::string> libraries, switches;
  std::vector<Vec3> positions, normals;
  std::vector<std::string> face_material;
  std::vector<std::array<int, 3>> face_vertices, face_normals;
  std::string current;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "mtllib") libraries.push_back(line.substr(7));
    if (tag == "usemtl") words >> current, switches.push_back(current);
    if (tag == "v" || tag == "vn") {
      Vec3 p;
      words >> p.x() >> p.y() >> p.z();
      (tag == "v" ? positions : normals).push_back(p);
    }
    if (tag == "f") {
      std::array<int, 3> v{}, n{};
      for (int k = 0; k < 3; ++k) {
        std::string corner;
        words >> corner;
        ASSERT_EQ(std::count(corner.begin(), corner.end(), '/'), 2) << line;
        v[k] = std::stoi(corner) - 1;
        n[k] = std::stoi(corner.substr(corner.rfind('/') + 1)) - 1;
      }
      face_vertices.push_back(v);
      face_normals.push_back(n);
      face_material.push_back(current);
    }
  }
  EXPECT_EQ(libraries, std::vector<std::string>{"my materials.mtl"});
  EXPECT_EQ(switches, (std::vector<std::string>{"red", "blue"}));
  ASSERT_EQ(normals.size(), 6u);
  ASSERT_EQ(face_vertices.size(), 12u);  // six quads, two triangles each, in input order
  for (size_t f = 0; f < 12; ++f) {
    const int record = static_cast<int>(f / 2);
    EXPECT_EQ(face_material[f], record < 3 ? "red" : "blue");
    // Each corner's normal is its quad's, and points out of the cube through that corner's face.
    for (int k = 0; k < 3; ++k) {
      const Vec3& n = normals.at(face_normals[f][k]);
      EXPECT_EQ(n, normals[record]) << "face " << f;  // record 4 names its normal as -2
      const Vec3& p = positions.at(face_vertices[f][k]);
      const Vec3 centre(0.5, 0.5, 0.5);
      EXPECT_DOUBLE_EQ((p - centre).dot(n), 0.5) << "face " << f;
    }
  }
}

}  // namespace
}  // namespace fa
