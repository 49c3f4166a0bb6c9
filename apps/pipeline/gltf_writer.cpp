#include "apps/pipeline/gltf_writer.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include <tiny_gltf.h>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/mesh_io.hpp"

namespace fa {
namespace {

// Appends `size` bytes to the buffer, 4-byte aligned (glTF requires accessors to be aligned to
// their component size), and returns the index of a new buffer view over them; `target` 0 for
// data that is no vertex or index array (an image).
int add_buffer_view(tinygltf::Model& model, const void* bytes, size_t size, int target) {
  std::vector<unsigned char>& data = model.buffers[0].data;
  data.resize((data.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = size;
  view.target = target;
  data.resize(data.size() + size);
  if (size > 0) std::memcpy(data.data() + view.byteOffset, bytes, size);
  model.bufferViews.push_back(std::move(view));
  return static_cast<int>(model.bufferViews.size()) - 1;
}

template <class T>
int add_buffer_view(tinygltf::Model& model, const std::vector<T>& values, int target) {
  return add_buffer_view(model, values.data(), values.size() * sizeof(T), target);
}

int add_accessor(tinygltf::Model& model, int buffer_view, int component_type, int type, size_t count) {
  tinygltf::Accessor accessor;
  accessor.bufferView = buffer_view;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(std::move(accessor));
  return static_cast<int>(model.accessors.size()) - 1;
}

}  // namespace

bool is_gltf_path(const std::string& path) {
  const std::string extension = file_extension(path);
  return extension == "gltf" || extension == "glb";
}

void write_gltf(const Atlas& atlas, const std::string& path, std::string_view texture_png) {
  if (!is_gltf_path(path)) throw InputError(path + ": a glTF file ends in .gltf or .glb");
  const bool binary = file_extension(path) == "glb";
  const Mesh& mesh = atlas.mesh;
  if (atlas.uv_faces.size() != mesh.faces.size())
    throw InputError(path + ": the atlas has " + std::to_string(atlas.uv_faces.size()) + " uv faces for " +
                     std::to_string(mesh.faces.size()) + " faces");

  // A glTF vertex per distinct (position, uv) pair, numbered in order of first use.
  std::map<std::pair<int, int>, std::uint32_t> vertex_of;
  std::vector<float> positions, texcoords;
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * mesh.faces.size());
  std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto [it, inserted] = vertex_of.emplace(std::pair(mesh.faces[f][k], atlas.uv_faces[f][k]),
                                                    static_cast<std::uint32_t>(vertex_of.size()));
      if (inserted) {
        for (int c = 0; c < 3; ++c) {
          positions.push_back(static_cast<float>(mesh.positions[it->first.first][c]));
          lo[c] = std::min(lo[c], static_cast<double>(positions.back()));
          hi[c] = std::max(hi[c], static_cast<double>(positions.back()));
        }
        const Vec2& uv = atlas.uv[it->first.second];
        texcoords.push_back(static_cast<float>(uv.x()));
        texcoords.push_back(static_cast<float>(1.0 - uv.y()));
      }
      indices.push_back(it->second);
    }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = std::string("featureatlas ") + FEATUREATLAS_VERSION;
  model.buffers.emplace_back();
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  const size_t num_vertices = vertex_of.size();
  primitive.attributes["POSITION"] =
      add_accessor(model, add_buffer_view(model, positions, TINYGLTF_TARGET_ARRAY_BUFFER),
                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, num_vertices);
  model.accessors.back().minValues = lo;  // required for POSITION (spec 5.1.1)
  model.accessors.back().maxValues = hi;
  primitive.attributes["TEXCOORD_0"] =
      add_accessor(model, add_buffer_view(model, texcoords, TINYGLTF_TARGET_ARRAY_BUFFER),
                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, num_vertices);
  primitive.indices = add_accessor(model, add_buffer_view(model, indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());

  if (!texture_png.empty()) {
    tinygltf::Image image;
    image.mimeType = "image/png";
    image.bufferView = add_buffer_view(model, texture_png.data(), texture_png.size(), 0);
    model.images.push_back(std::move(image));
    tinygltf::Sampler sampler;  // bilinear, clamped: a texel outside [0,1] is no chart's
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
    model.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.source = 0;
    texture.sampler = 0;
    model.textures.push_back(texture);
    tinygltf::Material material;
    material.name = "atlas";
    material.pbrMetallicRoughness.baseColorTexture.index = 0;
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    // An open mesh (the bunny's holes) shows its inside, which viewers cull from one-sided ones.
    material.doubleSided = true;
    model.materials.push_back(material);
    primitive.material = 0;
  }

  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = "atlas";
  gltf_mesh.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(gltf_mesh));
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code error;  // as for the OBJ: a failure shows when the file cannot be made
  if (!parent.empty()) std::filesystem::create_directories(parent, error);
  std::ostringstream bytes;
  tinygltf::TinyGLTF serializer;
  if (!serializer.WriteGltfSceneToStream(&model, bytes, /*prettyPrint=*/!binary, /*writeBinary=*/binary))
    throw InputError(path + ": the glTF could not be serialized");
  write_file_atomically(path, bytes.str());
}

}  // namespace fa
