#include "apps/pipeline/obj_attributes.hpp"

#include <algorithm>

namespace fa {

void carry_obj_attributes(const PolygonSoup& soup, Atlas& atlas) {
  const PolygonSoup::ObjAttributes& obj = soup.obj;
  const bool any_material = std::any_of(obj.polygon_material.begin(), obj.polygon_material.end(), [](int m) { return m >= 0; });
  if (obj.material_libraries.empty() && !any_material && obj.normals.empty()) return;
  if (obj.polygon_material.size() != soup.polygons.size() || obj.polygon_normals.size() != soup.polygons.size()) return;
  atlas.material_libraries = obj.material_libraries;
  atlas.materials = obj.materials;
  atlas.normals = obj.normals;
  const int nf = atlas.mesh.num_faces();
  atlas.face_material.assign(nf, -1);
  atlas.normal_faces.assign(nf, Face{-1, -1, -1});
  for (int f = 0; f < nf; ++f) {
    // polygon_record is increasing: the polygon of a record by binary search.
    const auto it = std::lower_bound(soup.polygon_record.begin(), soup.polygon_record.end(), atlas.input_face[f]);
    if (it == soup.polygon_record.end() || *it != atlas.input_face[f]) continue;
    const size_t p = static_cast<size_t>(it - soup.polygon_record.begin());
    atlas.face_material[f] = obj.polygon_material[p];
    const std::vector<int>& corners = soup.polygons[p];
    for (int k = 0; k < 3; ++k) {
      const Vec3& position = atlas.mesh.positions[atlas.mesh.faces[f][k]];
      for (size_t c = 0; c < corners.size(); ++c)
        if (soup.positions[corners[c]] == position) {
          if (c < obj.polygon_normals[p].size()) atlas.normal_faces[f][k] = obj.polygon_normals[p][c];
          break;
        }
    }
  }
}

}  // namespace fa
