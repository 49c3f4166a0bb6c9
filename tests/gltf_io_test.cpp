// glTF in and out: an atlas written as .gltf or .glb reads back with the same positions, faces
// (in order) and UVs; a scene's node transforms are applied (a mirroring one reverses the
// winding), strips and fans become faces, points and lines are not surfaces; a bad file is an
// InputError naming it, and the CLI exits with 2.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <tiny_gltf.h>

// The decoder of the embedded texture, private to this file (tinygltf's library has its own).
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

#include "apps/pipeline/gltf_writer.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/errors.hpp"
#include "core/mesh_io.hpp"
#include "core/shapes.hpp"
#include "metrics/checker_signal.hpp"
#include "tests/scratch_dir_fixture.hpp"

namespace fa {
namespace {

class GltfIo : public testing::ScratchDirTest {
 protected:
  GltfIo() : ScratchDirTest("gltf") {}
};

// A cube whose faces alternate between uvs shared by position and uvs of their own, so the file
// has seams (a position with several uvs) and shared corners.
Atlas cube_atlas() {
  Atlas atlas;
  atlas.mesh = shapes::cube(2);  // coordinates are multiples of 1/2: exact in float32
  for (const Vec3& p : atlas.mesh.positions) atlas.uv.emplace_back(0.25 + 0.125 * p.x(), 0.25 + 0.125 * (p.y() + p.z()));
  for (int f = 0; f < atlas.mesh.num_faces(); ++f) {
    Face t = atlas.mesh.faces[f];
    if (f % 2 == 1)
      for (int k = 0; k < 3; ++k) {
        atlas.uv.emplace_back(0.5 + 0.01 * (f % 40), 0.1 * k + 0.003 * f / 7);
        t[k] = static_cast<int>(atlas.uv.size()) - 1;
      }
    atlas.uv_faces.push_back(t);
  }
  atlas.face_chart.assign(atlas.mesh.faces.size(), 0);
  return atlas;
}

// tinygltf decodes images by default; the tests look at the embedded bytes instead.
bool keep_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

tinygltf::Model load_model(const std::string& path) {
  tinygltf::TinyGLTF parser;
  parser.SetImageLoader(&keep_image, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = file_extension(path) == "glb" ? parser.LoadBinaryFromFile(&model, &error, &warning, path)
                                                : parser.LoadASCIIFromFile(&model, &error, &warning, path);
  EXPECT_TRUE(ok) << error;
  return model;
}

// Element i of a float or unsigned-int accessor, component c.
double element(const tinygltf::Model& model, int accessor_index, size_t i, int c) {
  const tinygltf::Accessor& accessor = model.accessors[accessor_index];
  const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
  const unsigned char* p = model.buffers[view.buffer].data.data() + view.byteOffset + accessor.byteOffset +
                           i * accessor.ByteStride(view) + 4 * c;
  if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

void expect_round_trip(const Atlas& atlas, const std::string& path) {
  write_gltf(atlas, path);
  // Through the project's reader: every face in order, at the same corners.
  const PolygonSoup soup = read_polygon_soup(path);
  EXPECT_EQ(soup.format, file_extension(path));
  ASSERT_EQ(soup.polygons.size(), atlas.mesh.faces.size());
  EXPECT_EQ(soup.positions.size(), atlas.mesh.positions.size()) << "the seams' copies are welded";
  for (size_t f = 0; f < soup.polygons.size(); ++f) {
    EXPECT_EQ(soup.polygon_record[f], static_cast<int>(f));
    ASSERT_EQ(soup.polygons[f].size(), 3u);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(soup.positions[soup.polygons[f][k]], atlas.mesh.positions[atlas.mesh.faces[f][k]]) << f << " " << k;
  }
  // The file itself: one vertex per distinct (position, uv) corner, TEXCOORD_0 = (u, 1 - v).
  const tinygltf::Model model = load_model(path);
  ASSERT_EQ(model.meshes.size(), 1u);
  const tinygltf::Primitive& primitive = model.meshes[0].primitives.at(0);
  std::map<std::pair<int, int>, int> pairs;
  for (size_t f = 0; f < atlas.mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) pairs[{atlas.mesh.faces[f][k], atlas.uv_faces[f][k]}] = 0;
  EXPECT_EQ(model.accessors[primitive.attributes.at("TEXCOORD_0")].count, pairs.size());
  ASSERT_EQ(model.accessors[primitive.indices].count, 3 * atlas.mesh.faces.size());
  for (size_t f = 0; f < atlas.mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto vertex = static_cast<size_t>(element(model, primitive.indices, 3 * f + k, 0));
      const Vec2& uv = atlas.uv[atlas.uv_faces[f][k]];
      EXPECT_NEAR(element(model, primitive.attributes.at("TEXCOORD_0"), vertex, 0), uv.x(), 1e-7);
      EXPECT_NEAR(1.0 - element(model, primitive.attributes.at("TEXCOORD_0"), vertex, 1), uv.y(), 1e-7);
    }
}

TEST_F(GltfIo, AtlasRoundTripsAsGltf) { expect_round_trip(cube_atlas(), (dir_ / "cube.gltf").string()); }

TEST_F(GltfIo, AtlasRoundTripsAsGlb) { expect_round_trip(cube_atlas(), (dir_ / "cube.glb").string()); }

TEST_F(GltfIo, EmbedsTheTextureAsBaseColour) {
  const std::string png = "\x89PNG\r\n\x1a\n pretend pixels";
  for (const char* name : {"textured.gltf", "textured.glb"}) {
    const std::string path = (dir_ / name).string();
    write_gltf(cube_atlas(), path, png);
    const tinygltf::Model model = load_model(path);
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.meshes[0].primitives[0].material, 0);
    const int texture = model.materials[0].pbrMetallicRoughness.baseColorTexture.index;
    ASSERT_EQ(texture, 0);
    const tinygltf::Image& image = model.images.at(model.textures[texture].source);
    EXPECT_EQ(image.mimeType, "image/png");
    const tinygltf::BufferView& view = model.bufferViews.at(image.bufferView);
    const auto* bytes = model.buffers[view.buffer].data.data() + view.byteOffset;
    EXPECT_EQ(std::string(bytes, bytes + view.byteLength), png) << name;
  }
}

// A scene made with tinygltf: one mesh (a triangle, a strip of four vertices, a point list)
// under a translated node and, as its child, a mirroring scale; a node outside the scene.
std::string write_scene(const std::string& path, const std::vector<std::uint16_t>& triangle = {0, 1, 2}) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const std::vector<std::uint16_t> strip = {0, 1, 2, 3};
  tinygltf::Buffer buffer;
  auto append = [&](const void* data, size_t size) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.data.size();
    view.byteLength = size;
    buffer.data.insert(buffer.data.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + size);
    buffer.data.resize((buffer.data.size() + 3) / 4 * 4);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
  };
  auto accessor = [&](int view, int component, int type, size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  };
  const int position = accessor(append(positions.data(), 48), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
  model.accessors.back().minValues = {0, 0, 0};
  model.accessors.back().maxValues = {1, 1, 0};
  const int triangle_indices = accessor(append(triangle.data(), 6), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 3);
  const int strip_indices = accessor(append(strip.data(), 8), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 4);
  model.buffers.push_back(buffer);
  tinygltf::Mesh mesh;
  for (const auto& [mode, indices] : {std::pair(TINYGLTF_MODE_TRIANGLES, triangle_indices),
                                      std::pair(TINYGLTF_MODE_TRIANGLE_STRIP, strip_indices),
                                      std::pair(TINYGLTF_MODE_POINTS, -1)}) {
    tinygltf::Primitive primitive;
    primitive.mode = mode;
    primitive.indices = indices;
    primitive.attributes["POSITION"] = position;
    mesh.primitives.push_back(primitive);
  }
  model.meshes.push_back(mesh);
  tinygltf::Node root, mirrored, outside;
  root.mesh = mirrored.mesh = outside.mesh = 0;
  root.translation = {10, 20, 30};
  root.children = {1};
  mirrored.scale = {-2, 1, 1};
  model.nodes = {root, mirrored, outside};
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  tinygltf::TinyGLTF().WriteGltfSceneToFile(&model, path, true, true, true, false);
  return path;
}

TEST_F(GltfIo, SceneNodesPlaceTheirMeshesAndMirroringReversesTheWinding) {
  const PolygonSoup soup = read_polygon_soup(write_scene((dir_ / "scene.gltf").string()));
  // Per instance: the triangle and the strip's two triangles; the points are no surface, the
  // node outside the scene is not drawn.
  ASSERT_EQ(soup.polygons.size(), 6u);
  auto corner = [&](int f, int k) { return soup.positions[soup.polygons[f][k]]; };
  EXPECT_EQ(corner(0, 0), Vec3(10, 20, 30));
  EXPECT_EQ(corner(0, 1), Vec3(11, 20, 30));
  EXPECT_EQ(corner(0, 2), Vec3(10, 21, 30));
  // The strip's second triangle (1, 2, 3) is wound (2, 1, 3).
  EXPECT_EQ(corner(2, 0), Vec3(10, 21, 30));
  EXPECT_EQ(corner(2, 1), Vec3(11, 20, 30));
  EXPECT_EQ(corner(2, 2), Vec3(11, 21, 30));
  // Under the mirror x -> -2x the triangle (0, 1, 2) is read as (0, 2, 1): its normal still +z.
  EXPECT_EQ(corner(3, 0), Vec3(10, 20, 30));
  EXPECT_EQ(corner(3, 1), Vec3(10, 21, 30));
  EXPECT_EQ(corner(3, 2), Vec3(8, 20, 30));
  for (int f = 0; f < 6; ++f)
    EXPECT_GT((corner(f, 1) - corner(f, 0)).cross(corner(f, 2) - corner(f, 0)).z(), 0.0) << "face " << f;
  // The two instances share the root's origin vertex: welded.
  EXPECT_EQ(soup.polygons[0][0], soup.polygons[3][0]);
}

TEST_F(GltfIo, BadFilesAreInputErrorsNamingTheFile) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {write("broken.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ "), "not a valid glTF file"},
      {write("truncated.glb", std::string("glTF\x02\0\0\0\x40\0\0\0", 12)), "not a valid glTF file"},
      {write("no_triangles.gltf", "{ \"asset\": { \"version\": \"2.0\" } }"), "no triangle primitives"},
      // A buffer that is a device, not a file (a pipe would block the reader): refused unread.
      // Buffer paths are taken relative to the file's folder.
      {write("device_buffer.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"buffers\": [ { \"uri\": \"" +
                                       std::filesystem::relative("/dev/zero", dir_).string() +
                                       "\", \"byteLength\": 64 } ] }"),
       "dev/zero' is not a regular file"},
  };
  for (const auto& [path, problem] : cases) {
    try {
      read_polygon_soup(path);
      ADD_FAILURE() << path << " was read";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  }
  // An index past the primitive's vertices would reach another primitive's: an error.
  const std::string bad_index = write_scene((dir_ / "bad_index.gltf").string(), {0, 1, 4});
  try {
    read_polygon_soup(bad_index);
    ADD_FAILURE() << "an index out of range was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("index 4 is out of range (4 vertices)"), std::string::npos) << e.what();
  }
}

// The exit code of the program with `arguments`; its stderr goes to `stderr_path`.
int run_cli(const std::string& arguments, const std::string& stderr_path) {
  const int status =
      std::system((std::string(FEATUREATLAS_CLI) + " --quiet " + arguments + " 2> " + stderr_path).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string embedded_image(const tinygltf::Model& model) {
  EXPECT_EQ(model.images.size(), 1u);
  const tinygltf::BufferView& view = model.bufferViews.at(model.images.at(0).bufferView);
  const auto* bytes = model.buffers[view.buffer].data.data() + view.byteOffset;
  return {bytes, bytes + view.byteLength};
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(GltfIo, CliWritesATexturedGlbAndRejectsABadGltf) {
  const std::string mesh = std::string(FEATUREATLAS_DATA_DIR) + "/tiny_torus.obj";
  const std::string glb = (dir_ / "out" / "torus.glb").string(), pictures = (dir_ / "pictures").string();
  const std::string err = (dir_ / "stderr.txt").string(), no_image_error = " --set quality.image_error.enabled=false";
  ASSERT_EQ(run_cli("unwrap " + mesh + " -o " + glb + " --pictures " + pictures + no_image_error, err), 0);
  const PolygonSoup input = read_polygon_soup(mesh), output = read_polygon_soup(glb);
  ASSERT_EQ(output.polygons.size(), input.polygons.size());
  for (size_t f = 0; f < input.polygons.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(output.positions[output.polygons[f][k]].cast<float>(), input.positions[input.polygons[f][k]].cast<float>());
  const tinygltf::Model model = load_model(glb);
  const std::string png = embedded_image(model);
  EXPECT_EQ(png, file_bytes(dir_ / "pictures" / "atlas_checker.png")) << "the glb embeds the picture as written";

  // What a viewer shows: the texture looked up at TEXCOORD_0 (origin top left) is the checker
  // signal of the surface point, at the centroid of (nearly) every face.
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                                static_cast<int>(png.size()), &width, &height, &channels, 3);
  ASSERT_NE(pixels, nullptr);
  Mesh surface;
  for (const Vec3& p : input.positions) surface.positions.push_back(p);
  const CheckerSignal checker(bounding_box(surface));
  const tinygltf::Primitive& primitive = model.meshes[0].primitives[0];
  const int position = primitive.attributes.at("POSITION"), texcoord = primitive.attributes.at("TEXCOORD_0");
  const size_t faces = model.accessors[primitive.indices].count / 3;
  size_t matching = 0;
  for (size_t f = 0; f < faces; ++f) {
    Vec3 p = Vec3::Zero();
    Vec2 t = Vec2::Zero();
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<size_t>(element(model, primitive.indices, 3 * f + k, 0));
      p += Vec3(element(model, position, v, 0), element(model, position, v, 1), element(model, position, v, 2)) / 3;
      t += Vec2(element(model, texcoord, v, 0), element(model, texcoord, v, 1)) / 3;
    }
    const int x = std::min(width - 1, static_cast<int>(t.x() * width)), y = std::min(height - 1, static_cast<int>(t.y() * height));
    const unsigned char* texel = pixels + 3 * (static_cast<size_t>(y) * width + x);
    const Vec3 shown(texel[0] / 255.0, texel[1] / 255.0, texel[2] / 255.0);
    if ((shown - checker(p)).cwiseAbs().maxCoeff() < 0.05) ++matching;
  }
  stbi_image_free(pixels);
  EXPECT_GE(matching, faces * 95 / 100) << matching << " of " << faces << " faces";

  const std::string gltf = (dir_ / "torus.gltf").string();
  ASSERT_EQ(run_cli("unwrap " + mesh + " -o " + gltf + " --pictures " + pictures + " --gltf-texture normal-map" +
                        no_image_error,
                    err),
            0);
  EXPECT_EQ(embedded_image(load_model(gltf)), file_bytes(dir_ / "pictures" / "atlas_normal_map.png"));

  const std::string broken = write("broken.gltf", "not json");
  EXPECT_EQ(run_cli("unwrap " + broken + " -o " + (dir_ / "x.obj").string(), err), 2);
  std::ifstream message(err);
  std::string line;
  std::getline(message, line);
  EXPECT_EQ(line.rfind("featureatlas: error: " + broken + ": not a valid glTF file: ", 0), 0u) << line;
}

}  // namespace
}  // namespace fa
