#pragma once
// A triangle mesh as the polygon soup an OBJ reader would give for it, so that tests can run the
// whole pipeline (unwrap_soup) on shapes they build.

#include <string>

#include "core/mesh_io.hpp"

namespace fa {

inline PolygonSoup soup_of(const Mesh& mesh, const std::string& name) {
  PolygonSoup soup;
  soup.path = name;
  soup.format = "obj";
  soup.positions = mesh.positions;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    soup.polygons.push_back({mesh.faces[f][0], mesh.faces[f][1], mesh.faces[f][2]});
    soup.polygon_record.push_back(static_cast<int>(f));
  }
  return soup;
}

}  // namespace fa
