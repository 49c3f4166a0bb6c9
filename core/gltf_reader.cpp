// glTF 2.0, as JSON (.gltf, buffers embedded as data URIs or in files beside it) or binary (.glb),
// parsed by tinygltf (Debian's libtinygltf-dev). The surface is every triangle primitive of the
// scene (the default scene, else the first; a file without scenes gives each mesh once,
// untransformed), each mesh instance placed by its node's world transform, computed in double.
// A transform with a negative determinant mirrors the mesh, and glTF then reverses the winding
// (spec 3.7.4), so those faces are read in reverse order of corners to keep their outward side.
// Face records are the triangles in scene order (nodes depth-first, primitives, then indices).
// Exporters split a vertex wherever its normal or uv changes, so read_polygon_soup welds the
// positions, as for STL; otherwise every uv seam would cut the surface apart.

#include <Eigen/Geometry>

#include <cstring>
#include <filesystem>
#include <limits>

#include <tiny_gltf.h>

#include "core/errors.hpp"
#include "core/mesh_readers.hpp"

namespace fa::io {
namespace {

using Matrix4 = Eigen::Matrix4d;

// What an accessor's bytes are: element i, component c at base + i * stride + c * size.
struct AccessorView {
  const unsigned char* base = nullptr;
  size_t count = 0, stride = 0, component_size = 0;
  int component_type = 0, components = 0;

  double get(size_t i, int c) const {
    const unsigned char* p = base + i * stride + static_cast<size_t>(c) * component_size;
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
      default: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }  // UNSIGNED_INT
    }
  }
};

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, PolygonSoup& soup) : model_(model), soup_(soup) {}

  void read() {
    for (const std::string& extension : model_.extensionsRequired)
      if (extension == "KHR_draco_mesh_compression" || extension == "EXT_meshopt_compression" ||
          extension == "KHR_mesh_quantization")
        fail("it requires " + extension + ", which featureatlas does not read");
    if (model_.scenes.empty()) {
      for (size_t m = 0; m < model_.meshes.size(); ++m) add_mesh(static_cast<int>(m), Matrix4::Identity());
    } else {
      const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (scene >= static_cast<int>(model_.scenes.size())) fail("the default scene " + std::to_string(scene) + " does not exist");
      on_path_.assign(model_.nodes.size(), false);
      for (int node : model_.scenes[scene].nodes) add_node(node, Matrix4::Identity());
    }
    if (triangle_primitives_ == 0)
      fail("the scene has no triangle primitives (" + std::to_string(other_primitives_) + " point or line primitives)");
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(soup_.path + ": " + problem); }

  Matrix4 local_transform(const tinygltf::Node& node) const {
    Matrix4 m = Matrix4::Identity();
    if (node.matrix.size() == 16) {
      for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = node.matrix[k];  // column-major
      return m;
    }
    // T * R * S (spec 3.5.3); the quaternion is stored (x, y, z, w).
    Eigen::Affine3d trs = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3) trs.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
      trs.rotate(Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]).normalized());
    if (node.scale.size() == 3) trs.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
    return trs.matrix();
  }

  void add_node(int index, const Matrix4& parent) {
    if (index < 0 || index >= static_cast<int>(model_.nodes.size())) fail("node " + std::to_string(index) + " does not exist");
    // The node hierarchy must be a forest; a cycle would recurse forever.
    if (on_path_[index]) fail("node " + std::to_string(index) + " is its own ancestor");
    on_path_[index] = true;
    const tinygltf::Node& node = model_.nodes[index];
    const Matrix4 world = parent * local_transform(node);
    if (node.mesh >= 0) add_mesh(node.mesh, world);
    for (int child : node.children) add_node(child, world);
    on_path_[index] = false;
  }

  AccessorView view(int index, const std::string& what) const {
    if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
      fail(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& accessor = model_.accessors[index];
    const std::string name = what + " (accessor " + std::to_string(index) + ")";
    if (accessor.sparse.isSparse) fail(name + " is sparse, which featureatlas does not read");
    if (accessor.bufferView < 0 || accessor.bufferView >= static_cast<int>(model_.bufferViews.size()))
      fail(name + " has no buffer view");
    const tinygltf::BufferView& buffer_view = model_.bufferViews[accessor.bufferView];
    if (buffer_view.buffer < 0 || buffer_view.buffer >= static_cast<int>(model_.buffers.size()))
      fail(name + ": its buffer view has no buffer");
    const std::vector<unsigned char>& buffer = model_.buffers[buffer_view.buffer].data;
    AccessorView v;
    v.count = accessor.count;
    v.component_type = accessor.componentType;
    v.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
    v.component_size = static_cast<size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType)));
    const int stride = accessor.ByteStride(buffer_view);
    if (v.components <= 0 || stride <= 0) fail(name + " has an invalid type or stride");
    v.stride = static_cast<size_t>(stride);
    const size_t begin = buffer_view.byteOffset + accessor.byteOffset;
    const size_t element = v.component_size * static_cast<size_t>(v.components);
    if (v.count > 0 && (begin + (v.count - 1) * v.stride + element > buffer_view.byteOffset + buffer_view.byteLength ||
                        buffer_view.byteOffset + buffer_view.byteLength > buffer.size()))
      fail(name + " reaches past the end of its buffer");
    v.base = buffer.data() + begin;
    return v;
  }

  void add_mesh(int index, const Matrix4& world) {
    if (index < 0 || index >= static_cast<int>(model_.meshes.size())) fail("mesh " + std::to_string(index) + " does not exist");
    const bool mirrored = world.topLeftCorner<3, 3>().determinant() < 0.0;
    const std::vector<tinygltf::Primitive>& primitives = model_.meshes[index].primitives;
    for (size_t p = 0; p < primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = primitives[p];
      const std::string name = "mesh " + std::to_string(index) + " primitive " + std::to_string(p);
      if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          primitive.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ++other_primitives_;
        continue;
      }
      ++triangle_primitives_;
      if (primitive.extensions.count("KHR_draco_mesh_compression"))
        fail(name + " is Draco-compressed, which featureatlas does not read");
      const auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) fail(name + " has no POSITION");
      const AccessorView positions = view(position->second, name + " POSITION");
      if (positions.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT || positions.components != 3)
        fail(name + " POSITION is not float VEC3");
      const size_t first = soup_.positions.size();
      for (size_t i = 0; i < positions.count; ++i) {
        const Eigen::Vector4d p = world * Eigen::Vector4d(positions.get(i, 0), positions.get(i, 1), positions.get(i, 2), 1.0);
        soup_.positions.emplace_back(p.x(), p.y(), p.z());
      }

      std::vector<size_t> corners;  // into this primitive's vertices
      if (primitive.indices >= 0) {
        const AccessorView indices = view(primitive.indices, name + " indices");
        if (indices.components != 1 || indices.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT)
          fail(name + " indices are not unsigned integer scalars");
        for (size_t i = 0; i < indices.count; ++i) {
          corners.push_back(static_cast<size_t>(indices.get(i, 0)));
          if (corners.back() >= positions.count)
            fail(name + ": index " + std::to_string(corners.back()) + " is out of range (" +
                 std::to_string(positions.count) + " vertices)");
        }
      } else {
        for (size_t i = 0; i < positions.count; ++i) corners.push_back(i);
      }
      add_triangles(primitive.mode, corners, first, mirrored);
    }
  }

  void add_triangles(int mode, const std::vector<size_t>& corners, size_t first, bool mirrored) {
    auto add = [&](size_t a, size_t b, size_t c) {
      if (mirrored) std::swap(b, c);
      add_face_record(soup_, record_, -1, {stored(first + a), stored(first + b), stored(first + c)}, "");
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (size_t i = 0; i + 2 < corners.size(); i += 3) add(corners[i], corners[i + 1], corners[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      for (size_t i = 1; i + 1 < corners.size(); ++i) add(corners[0], corners[i], corners[i + 1]);
    } else {
      // Every other strip triangle is wound the other way round; as in a PLY's tristrips, a
      // triangle with a repeated index joins two pieces of the strip and is not a face.
      for (size_t i = 0; i + 2 < corners.size(); ++i) {
        const size_t a = corners[i], b = corners[i + 1], c = corners[i + 2];
        if (a == b || b == c || a == c) continue;
        if (i % 2 == 0) add(a, b, c);
        else add(b, a, c);
      }
    }
  }

  int stored(size_t vertex) const {
    if (vertex > static_cast<size_t>(std::numeric_limits<int>::max())) fail("more vertices than featureatlas can index");
    return static_cast<int>(vertex);
  }

  const tinygltf::Model& model_;
  PolygonSoup& soup_;
  std::vector<bool> on_path_;
  int record_ = 0;
  int triangle_primitives_ = 0, other_primitives_ = 0;
};

// Textures are not needed for the surface: the image is kept undecoded, so a file whose images
// are missing or in a format stb cannot decode still gives its mesh.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

// External buffers are read only from regular files: a glTF that names a device or a pipe
// ("/dev/stdin", a FIFO) would otherwise have the reader block or read without end.
bool read_regular_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user_data) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    if (err) *err += "buffer '" + path + "' is not a regular file\n";
    return false;
  }
  return tinygltf::ReadWholeFile(out, err, path, user_data);
}

bool refuse_write(std::string* err, const std::string& path, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the reader writes no file ('" + path + "')\n";
  return false;
}

}  // namespace

void read_gltf(std::string_view bytes, PolygonSoup& soup) {
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) throw InputError(soup.path + ": the file is too large for the glTF reader (4 GB)");
  tinygltf::TinyGLTF parser;
  parser.SetImageLoader(&skip_image, nullptr);
  parser.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_regular_file, &refuse_write, nullptr});
  tinygltf::Model model;
  std::string error, warning;
  // External buffers ("mesh.bin") are found beside the file.
  const std::string folder = std::filesystem::path(soup.path).parent_path().string();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto length = static_cast<unsigned int>(bytes.size());
  const bool binary = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  const bool ok = binary ? parser.LoadBinaryFromMemory(&model, &error, &warning, data, length, folder)
                         : parser.LoadASCIIFromString(&model, &error, &warning, bytes.data(), length, folder);
  if (!ok) {
    // tinygltf ends each of its messages with a newline; the CLI's message is one line.
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    for (size_t at = error.find('\n'); at != std::string::npos; at = error.find('\n', at)) error.replace(at, 1, "; ");
    throw InputError(soup.path + ": not a valid glTF file: " + (error.empty() ? "parse error" : error));
  }
  GltfReader(model, soup).read();
}

}  // namespace fa::io
