#include "api/arrays.hpp"

#include "core/errors.hpp"

namespace fa::api {

PolygonSoup soup_of(const MeshInput& mesh) {
  const std::string& name = mesh.name;
  if (mesh.positions.size() % 3 != 0)
    throw InputError(name + ": positions hold " + std::to_string(mesh.positions.size()) +
                     " numbers, not 3 (x, y, z) per vertex");
  PolygonSoup soup;
  soup.path = name;
  soup.format = "arrays";
  soup.positions.reserve(mesh.positions.size() / 3);
  for (size_t i = 0; i < mesh.positions.size(); i += 3)
    soup.positions.emplace_back(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
  if (mesh.face_sizes.empty() && mesh.indices.size() % 3 != 0)
    throw InputError(name + ": " + std::to_string(mesh.indices.size()) +
                     " triangle indices, not a multiple of 3 (give face_sizes for polygons)");
  size_t corner = 0;
  const size_t faces = mesh.face_sizes.empty() ? mesh.indices.size() / 3 : mesh.face_sizes.size();
  for (size_t f = 0; f < faces; ++f) {
    const int size = mesh.face_sizes.empty() ? 3 : mesh.face_sizes[f];
    if (size < 3) throw InputError(name + ": face " + std::to_string(f) + " has " + std::to_string(size) + " corners");
    if (corner + size > mesh.indices.size())
      throw InputError(name + ": face_sizes add up to more than the " + std::to_string(mesh.indices.size()) + " indices");
    soup.polygons.emplace_back(mesh.indices.begin() + corner, mesh.indices.begin() + corner + size);
    soup.polygon_record.push_back(static_cast<int>(f));
    corner += size;
  }
  if (corner != mesh.indices.size())
    throw InputError(name + ": face_sizes add up to " + std::to_string(corner) + " of the " +
                     std::to_string(mesh.indices.size()) + " indices");
  return soup;
}

Layout layout_of(const LayoutInput& layout, const std::string& caller) {
  const size_t nv = layout.positions.size() / 3, nf = layout.faces.size() / 3, nuv = layout.uv.size() / 2;
  if (layout.positions.size() % 3 != 0 || layout.faces.size() % 3 != 0 || layout.uv.size() % 2 != 0 ||
      layout.uv_faces.size() != layout.faces.size() || (!layout.chart.empty() && layout.chart.size() != nf))
    throw InputError(caller + ": the arrays do not fit together: positions " + std::to_string(layout.positions.size()) +
                     " (#V·3), faces " + std::to_string(layout.faces.size()) + " (#T·3), uv " +
                     std::to_string(layout.uv.size()) + " (#UV·2), uv_faces " + std::to_string(layout.uv_faces.size()) +
                     " (#T·3), chart " + std::to_string(layout.chart.size()) + " (#T or none)");
  Layout result;
  Mesh& mesh = result.mesh;
  std::vector<Vec2>& uv = result.uv;
  std::vector<Face>& uv_faces = result.uv_faces;
  for (size_t v = 0; v < nv; ++v)
    mesh.positions.emplace_back(layout.positions[3 * v], layout.positions[3 * v + 1], layout.positions[3 * v + 2]);
  for (size_t t = 0; t < nuv; ++t) uv.emplace_back(layout.uv[2 * t], layout.uv[2 * t + 1]);
  for (size_t f = 0; f < nf; ++f) {
    mesh.faces.push_back({layout.faces[3 * f], layout.faces[3 * f + 1], layout.faces[3 * f + 2]});
    uv_faces.push_back({layout.uv_faces[3 * f], layout.uv_faces[3 * f + 1], layout.uv_faces[3 * f + 2]});
    for (int k = 0; k < 3; ++k)
      if (mesh.faces[f][k] < 0 || mesh.faces[f][k] >= static_cast<int>(nv) || uv_faces[f][k] < 0 ||
          uv_faces[f][k] >= static_cast<int>(nuv))
        throw InputError(caller + ": face " + std::to_string(f) + " has an index out of range");
  }
  result.chart = layout.chart.empty() ? std::vector<int>(nf, 0) : std::vector<int>(layout.chart.begin(), layout.chart.end());
  return result;
}

std::vector<double> flat(const std::vector<Vec3>& points) {
  std::vector<double> numbers;
  numbers.reserve(3 * points.size());
  for (const Vec3& p : points) numbers.insert(numbers.end(), {p.x(), p.y(), p.z()});
  return numbers;
}

std::vector<int> flat(const std::vector<Face>& faces) {
  std::vector<int> indices;
  indices.reserve(3 * faces.size());
  for (const Face& f : faces) indices.insert(indices.end(), f.begin(), f.end());
  return indices;
}

}  // namespace fa::api
