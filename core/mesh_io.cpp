#include "core/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "core/errors.hpp"
#include "core/mesh_readers.hpp"

namespace fa {
namespace {

// Twice the signed area of the 2D triangle (a, b, c): positive when counter-clockwise.
double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

bool inside_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return orient2d(a, b, p) >= 0.0 && orient2d(b, c, p) >= 0.0 && orient2d(c, a, p) >= 0.0;
}

}  // namespace

std::string file_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool is_supported_mesh_extension(const std::string& extension) {
  return extension == "obj" || extension == "off" || extension == "ply" || extension == "stl" || extension == "gltf" ||
         extension == "glb";
}

PolygonSoup read_polygon_soup(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(path, error)) throw InputError(path + ": no such file");
  if (fs::is_directory(path, error)) throw InputError(path + ": is a directory, not a mesh file");
  const std::string extension = file_extension(path);
  if (!is_supported_mesh_extension(extension))
    throw InputError(path + ": unknown extension '" + (extension.empty() ? "" : "." + extension) +
                     "' (supported: .obj, .off, .ply, .stl, .gltf, .glb)");
  if (!std::ifstream(path, std::ios::binary).good()) throw InputError(path + ": cannot open the file for reading");
  if (fs::file_size(path, error) == 0) throw InputError(path + ": the file is empty");

  std::string bytes;
  {
    std::ifstream file(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    if (file.bad()) throw InputError(path + ": read error");
  }
  return parse_polygon_soup(bytes, extension, path);
}

PolygonSoup parse_polygon_soup(std::string_view bytes, const std::string& format, const std::string& path) {
  if (!is_supported_mesh_extension(format))
    throw InputError(path + ": unknown mesh format '" + format + "' (supported: obj, off, ply, stl, gltf, glb)");
  PolygonSoup soup;
  soup.path = path;
  soup.format = format;
  if (format == "obj") io::read_obj(bytes, soup);
  else if (format == "off") io::read_off(bytes, soup);
  else if (format == "ply") io::read_ply(bytes, soup);
  else if (format == "stl") io::read_stl(bytes, soup);
  else io::read_gltf(bytes, soup);
  if (format == "stl" || format == "gltf" || format == "glb") {
    const std::vector<int> new_index = weld_identical_positions(soup.positions);
    for (std::vector<int>& polygon : soup.polygons)
      for (int& v : polygon)
        if (v >= 0 && v < static_cast<int>(new_index.size())) v = new_index[v];
  }
  return soup;
}

std::vector<int> weld_identical_positions(std::vector<Vec3>& positions) {
  // Bit-identical comparison on purpose: STL repeats each corner exactly, and welding by a
  // tolerance would merge distinct nearby vertices of fine meshes.
  auto less = [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::map<Vec3, int, decltype(less)> first_index(less);
  std::vector<int> new_index(positions.size());
  std::vector<Vec3> distinct;
  for (size_t v = 0; v < positions.size(); ++v) {
    const auto [it, inserted] = first_index.emplace(positions[v], static_cast<int>(distinct.size()));
    if (inserted) distinct.push_back(positions[v]);
    new_index[v] = it->second;
  }
  positions = std::move(distinct);
  return new_index;
}

std::vector<Face> triangulate_polygon(std::span<const Vec3> positions, std::span<const int> polygon) {
  const int n = static_cast<int>(polygon.size());
  if (n == 3) return {Face{polygon[0], polygon[1], polygon[2]}};

  // Best-fit plane through Newell's normal, which is robust for non-planar and non-convex loops.
  Vec3 normal = Vec3::Zero();
  Vec3 centroid = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3& p = positions[polygon[i]];
    const Vec3& q = positions[polygon[(i + 1) % n]];
    normal += Vec3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                   (p.x() - q.x()) * (p.y() + q.y()));
    centroid += p;
  }
  centroid /= n;
  if (normal.norm() == 0.0) normal = Vec3::UnitZ();
  normal.normalize();
  const Vec3 axis_u = normal.unitOrthogonal();
  const Vec3 axis_v = normal.cross(axis_u);
  std::vector<Vec2> projected(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 d = positions[polygon[i]] - centroid;
    projected[i] = Vec2(d.dot(axis_u), d.dot(axis_v));
  }

  // Ear clipping on the polygon's remaining corners; the Newell normal makes the projected loop
  // counter-clockwise, so an ear is a convex corner with no other corner inside its triangle.
  std::vector<int> remaining(n);
  for (int i = 0; i < n; ++i) remaining[i] = i;
  std::vector<Face> triangles;
  triangles.reserve(n - 2);
  while (remaining.size() > 3) {
    const int m = static_cast<int>(remaining.size());
    int best = -1;
    std::pair<bool, double> best_quality{false, -std::numeric_limits<double>::infinity()};
    for (int i = 0; i < m; ++i) {
      const int a = remaining[(i + m - 1) % m], b = remaining[i], c = remaining[(i + 1) % m];
      const double turn = orient2d(projected[a], projected[b], projected[c]);
      bool is_ear = turn > 0.0;
      for (int j = 0; is_ear && j < m; ++j) {
        const int other = remaining[j];
        if (other == a || other == b || other == c) continue;
        if (inside_triangle(projected[other], projected[a], projected[b], projected[c])) is_ear = false;
      }
      // Among proper ears take the fattest one (avoids slivers); without any proper ear (a
      // self-intersecting loop) take the corner that turns most to the left.
      const double scale = (projected[a] - projected[b]).squaredNorm() + (projected[c] - projected[b]).squaredNorm();
      const std::pair<bool, double> quality{is_ear, scale > 0.0 ? turn / scale : 0.0};
      if (best < 0 || quality > best_quality) {
        best_quality = quality;
        best = i;
      }
    }
    const int a = remaining[(best + m - 1) % m], b = remaining[best], c = remaining[(best + 1) % m];
    triangles.push_back({polygon[a], polygon[b], polygon[c]});
    remaining.erase(remaining.begin() + best);
  }
  triangles.push_back({polygon[remaining[0]], polygon[remaining[1]], polygon[remaining[2]]});
  return triangles;
}

}  // namespace fa
