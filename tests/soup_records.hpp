#pragma once
// The oracle that the face-preservation tests and the fuzz targets check the pipeline's
// triangulation against, written from the README's rule rather than from the code under test.

#include <vector>

#include "core/mesh_io.hpp"

namespace fa {

//! The input face record of every output triangle, as the README documents the triangulation: an
//! n-gon gives n − 2 triangles once repeated consecutive corners are merged, and a face with fewer
//! than three distinct corners one triangle.
inline std::vector<int> expected_face_records(const PolygonSoup& soup) {
  std::vector<int> records;
  for (size_t p = 0; p < soup.polygons.size(); ++p) {
    std::vector<int> merged;
    for (int v : soup.polygons[p])
      if (merged.empty() || merged.back() != v) merged.push_back(v);
    while (merged.size() > 1 && merged.front() == merged.back()) merged.pop_back();
    const size_t triangles = merged.size() < 3 ? 1 : merged.size() - 2;
    records.insert(records.end(), triangles, soup.polygon_record[p]);
  }
  return records;
}

}  // namespace fa
