#include "core/validation.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "core/errors.hpp"
#include "core/surface_gluing.hpp"
#include "core/union_find.hpp"

namespace fa {

using gluing::bucket_sort;
using gluing::cut_loose_unpaired_faces;
using gluing::faces_from_corners;
using gluing::glue_shared_edges;
using gluing::Gluing;
using gluing::kNone;
using gluing::orient_components;
using gluing::split_into_fans;

namespace {


// The classes of vertices each face corner belongs to, with the faces around each class.
struct VertexClasses {
  UnionFind sets;
  std::unordered_map<int, std::vector<int>> faces;  // root -> faces incident to any member (sorted)

  // What one pass over the fan of class `root` shows: for each neighbour class, the number of the
  // fan's faces on the edge to it, and the third corners of the faces that also use class
  // `other`. Faces already collapsed (two corners in one class) are skipped.
  struct Fan {
    std::map<int, int> edge_face_counts;
    std::set<int> opposite_to_other;
  };
  Fan scan_fan(const std::vector<Face>& all_faces, int root, int other = -1) {
    Fan fan;
    for (int f : faces[root]) {
      const std::array<int, 3> r = {sets.find(all_faces[f][0]), sets.find(all_faces[f][1]), sets.find(all_faces[f][2])};
      if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
      bool uses_other = false;
      int third = -1;
      for (int c : r) {
        if (c != root) ++fan.edge_face_counts[c];
        if (c == other) uses_other = true;
        if (c != root && c != other) third = c;
      }
      if (uses_other) fan.opposite_to_other.insert(third);
    }
    return fan;
  }
};

bool touches_boundary(const std::map<int, int>& edge_face_counts) {
  return std::any_of(edge_face_counts.begin(), edge_face_counts.end(), [](const auto& e) { return e.second == 1; });
}

// Collapses every edge whose two ends have the same position (the left-over of an unfinished
// edge collapse) where the link condition holds, so that the collapse keeps the surface a
// manifold: the ends' common neighbours are exactly the third corners of the faces on the edge,
// and two boundary vertices are merged only along a boundary edge. Dropping the edge's zero-area
// faces instead would leave a slit of zero width, which hole filling can only close with
// zero-area triangles. Corners are renumbered to the lowest vertex of their class (positions are
// equal, so no geometry changes), those of the faces already dropped too; the faces on a collapsed
// edge get a repeated vertex. Returns the number of edges collapsed.
int collapse_zero_length_edges(const std::vector<Vec3>& positions, std::vector<Face>& faces,
                               std::vector<DroppedFace>& dropped) {
  std::vector<std::array<int, 2>> candidates;
  for (const Face& t : faces)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a != b && positions[a] == positions[b]) candidates.push_back({std::min(a, b), std::max(a, b)});
    }
  if (candidates.empty()) return 0;
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  VertexClasses classes{UnionFind(static_cast<int>(positions.size())), {}};
  for (const auto& edge : candidates)
    for (int v : edge) classes.faces.try_emplace(v);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int v : faces[f])
      if (auto it = classes.faces.find(v); it != classes.faces.end()) it->second.push_back(f);
  int collapsed = 0;
  for (const auto& [a, b] : candidates) {
    const int ra = classes.sets.find(a), rb = classes.sets.find(b);
    if (ra == rb) continue;
    const VertexClasses::Fan fan_a = classes.scan_fan(faces, ra, rb);
    const std::map<int, int>& around_a = fan_a.edge_face_counts;
    const std::map<int, int> around_b = classes.scan_fan(faces, rb).edge_face_counts;
    const auto on_edge = around_a.find(rb);
    if (on_edge == around_a.end() || on_edge->second > 2) continue;
    // The third corners of the faces on the edge are the common neighbours they must be.
    const std::set<int>& opposite = fan_a.opposite_to_other;
    std::set<int> common;
    for (const auto& [n, count] : around_a)
      if (n != rb && around_b.count(n)) common.insert(n);
    if (common != opposite) continue;
    if (touches_boundary(around_a) && touches_boundary(around_b) && on_edge->second != 1) continue;
    classes.sets.unite(ra, rb);
    const int root = std::min(ra, rb), other = std::max(ra, rb);
    std::vector<int>& merged = classes.faces[root];
    const std::vector<int>& moved = classes.faces[other];
    merged.insert(merged.end(), moved.begin(), moved.end());
    std::sort(merged.begin(), merged.end());
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
    classes.faces.erase(other);
    ++collapsed;
  }
  if (collapsed > 0) {
    for (Face& t : faces)
      for (int& v : t) v = classes.sets.find(v);
    for (DroppedFace& d : dropped)
      for (int& v : d.vertices) v = classes.sets.find(v);
  }
  return collapsed;
}

}  // namespace

ValidatedMesh validate_and_repair(const PolygonSoup& soup, const ValidationOptions& options) {
  const std::string& file = soup.path;
  const int nv = static_cast<int>(soup.positions.size());
  RepairReport report;
  report.input_vertices = nv;
  report.input_faces = static_cast<int>(soup.polygons.size() + soup.skipped_records.size());
  report.skipped_records = soup.skipped_records;

  // Errors first: nothing below can make sense of these.
  if (soup.polygons.empty()) {
    if (!soup.skipped_records.empty())
      throw InputError(file + ": no usable faces (all " + std::to_string(soup.skipped_records.size()) +
                       " face records are malformed, e.g. line " + std::to_string(soup.skipped_records[0].line) +
                       ": " + soup.skipped_records[0].reason + ")");
    throw InputError(file + ": no faces (" + std::to_string(nv) + " vertices, 0 faces)");
  }
  for (int v = 0; v < nv; ++v)
    if (!soup.positions[v].allFinite())
      throw InputError(file + ": vertex " + std::to_string(v) + " has a NaN or infinite coordinate");
  {
    int bad_faces = 0, first_bad = -1, first_index = 0;
    for (size_t p = 0; p < soup.polygons.size(); ++p) {
      for (int v : soup.polygons[p])
        if (v < 0 || v >= nv) {
          if (bad_faces++ == 0) {
            first_bad = soup.polygon_record[p];
            first_index = v;
          }
          break;
        }
    }
    if (bad_faces > 0)
      throw InputError(file + ": face index out of range in " + std::to_string(bad_faces) + " face(s); face " +
                       std::to_string(first_bad) + " refers to vertex " + std::to_string(first_index) +
                       " but the file has " + std::to_string(nv) + " vertices (0.." + std::to_string(nv - 1) + ")");
  }

  // Triangulate; set aside triangles with a repeated index. Every triangle gets a number in file
  // order (`order`, `dropped_order`), so that the dropped ones can be put back where they were.
  std::vector<Face> faces;
  std::vector<int> face_source, order;
  std::vector<DroppedFace> dropped;
  std::vector<int> dropped_order;
  int triangle = 0;
  auto drop = [&](DroppedFace::Reason reason, int record, const Face& corners, int number) {
    DroppedFace& d = dropped.emplace_back();
    d.reason = reason;
    d.record = record;
    d.vertices = corners;
    dropped_order.push_back(number);
  };
  faces.reserve(soup.polygons.size());
  face_source.reserve(soup.polygons.size());
  order.reserve(soup.polygons.size());
  std::vector<int> polygon;
  for (size_t p = 0; p < soup.polygons.size(); ++p) {
    const int record = soup.polygon_record[p];
    const std::vector<int>& raw = soup.polygons[p];
    polygon.clear();
    for (int v : raw)
      if (polygon.empty() || polygon.back() != v) polygon.push_back(v);
    while (polygon.size() > 1 && polygon.front() == polygon.back()) polygon.pop_back();
    if (polygon.size() < 3) {
      // Fewer than three distinct corners: one triangle of its first corners, as written.
      const int n = static_cast<int>(raw.size());
      report.repeated_index_faces.push_back(record);
      drop(DroppedFace::Reason::repeated_index, record, Face{raw[0], raw[1 % n], raw[2 % n]}, triangle++);
      continue;
    }
    auto add_triangle = [&](const Face& t) {
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        report.repeated_index_faces.push_back(record);
        drop(DroppedFace::Reason::repeated_index, record, t, triangle++);
        return;
      }
      faces.push_back(t);
      face_source.push_back(record);
      order.push_back(triangle++);
    };
    if (polygon.size() == 3) {  // most faces: no triangulation (and no allocation)
      add_triangle({polygon[0], polygon[1], polygon[2]});
      continue;
    }
    ++report.triangulated_polygons;
    for (const Face& t : triangulate_polygon(soup.positions, polygon)) add_triangle(t);
  }

  report.collapsed_edges = collapse_zero_length_edges(soup.positions, faces, dropped);

  // Zero-area (collapsed edges' faces included) and duplicate faces.
  {
    Mesh probe{soup.positions, faces};
    const double diagonal = bounding_box(probe).diagonal();
    const double min_area = options.zero_area_tolerance * diagonal * diagonal;
    std::vector<std::array<int, 3>> keys(faces.size());
    for (size_t f = 0; f < faces.size(); ++f) {
      keys[f] = faces[f];
      std::sort(keys[f].begin(), keys[f].end());
    }
    std::vector<int> by_key(faces.size());
    std::iota(by_key.begin(), by_key.end(), 0);
    by_key = bucket_sort(by_key, nv, [&](int f) { return keys[f][0]; }, [&](int a, int b) {
      return std::tie(keys[a][1], keys[a][2]) < std::tie(keys[b][1], keys[b][2]);
    });
    std::vector<int> first_of_key(faces.size());  // the earliest face with the same vertex set
    for (size_t i = 0; i < by_key.size(); ++i)
      first_of_key[by_key[i]] = i > 0 && keys[by_key[i]] == keys[by_key[i - 1]] ? first_of_key[by_key[i - 1]] : by_key[i];
    std::vector<Face> kept_faces;
    std::vector<int> kept_source, kept_order;
    std::vector<int> kept_index(faces.size(), kNone);
    std::vector<std::pair<size_t, int>> twin_of;  // dropped duplicate -> face it repeats (pre-compaction)
    for (size_t f = 0; f < faces.size(); ++f) {
      if (first_of_key[f] != static_cast<int>(f)) {
        report.duplicate_faces.push_back(face_source[f]);
        twin_of.emplace_back(dropped.size(), first_of_key[f]);
        drop(DroppedFace::Reason::duplicate, face_source[f], faces[f], order[f]);
      } else if (face_area(probe, static_cast<int>(f)) <= min_area) {
        report.zero_area_faces.push_back(face_source[f]);
        drop(DroppedFace::Reason::zero_area, face_source[f], faces[f], order[f]);
      } else {
        kept_index[f] = static_cast<int>(kept_faces.size());
        kept_faces.push_back(faces[f]);
        kept_source.push_back(face_source[f]);
        kept_order.push_back(order[f]);
      }
    }
    for (const auto& [d, twin] : twin_of) dropped[d].twin = kept_index[twin];
    faces = std::move(kept_faces);
    face_source = std::move(kept_source);
    order = std::move(kept_order);
  }
  if (faces.empty())
    throw InputError(file + ": no faces left after dropping " + std::to_string(report.zero_area_faces.size()) +
                     " zero-area, " + std::to_string(report.repeated_index_faces.size()) + " repeated-index and " +
                     std::to_string(report.duplicate_faces.size()) + " duplicate faces");

  // Manifold structure and orientation on the glued faces.
  Gluing gluing;
  report.non_manifold_edges = glue_shared_edges(faces, gluing);
  // The input's non-manifold vertices are those with several fans before orientation cuts any
  // edge. Flipping faces keeps every fan, so without cuts they are counted on the first split
  // below, which spares a split of every corner (a tenth of a 1.7M-face scan's validation).
  orient_components(faces, gluing, report, [&](const std::vector<Face>& uncut_faces, const Gluing& uncut_gluing) {
    int fans_added = 0;
    split_into_fans(uncut_faces, uncut_gluing, nv, fans_added, report.non_manifold_vertices);
  });
  std::vector<int> corner_vertex;
  for (bool first = true;; first = false) {
    int fans_added = 0, split_vertices = 0;
    corner_vertex = split_into_fans(faces, gluing, nv, fans_added, split_vertices);
    if (first && report.orientation_cut_edges == 0) report.non_manifold_vertices = split_vertices;
    report.vertex_copies_added = fans_added;
    // Where every edge has at most two faces and orientation cut none, each edge's two faces are
    // glued to each other and stay a pair on the fans: nothing can be loose (the search for it is
    // a tenth of a clean 1.7M-face mesh's load).
    if (report.non_manifold_edges == 0 && report.orientation_cut_edges == 0) break;
    const int loose = cut_loose_unpaired_faces(faces_from_corners(corner_vertex), faces, gluing);
    if (loose == 0) break;
    report.faces_cut_loose += loose;
  }

  // Compact: referenced vertices only, in order of first use by vertex index.
  ValidatedMesh result;
  const int split_count = nv + report.vertex_copies_added;
  std::vector<int> source_of(split_count, kNone);
  for (size_t c = 0; c < corner_vertex.size(); ++c) source_of[corner_vertex[c]] = faces[c / 3][c % 3];
  std::vector<int> new_index(split_count, kNone);
  for (int v = 0; v < split_count; ++v) {
    if (source_of[v] == kNone) continue;
    new_index[v] = static_cast<int>(result.mesh.positions.size());
    result.mesh.positions.push_back(soup.positions[source_of[v]]);
    result.vertex_source.push_back(source_of[v]);
  }
  std::vector<char> referenced(nv, 0);
  for (int v : result.vertex_source) referenced[v] = 1;
  // A collapse leaves the higher end of its edge unused; that is a repair, not a file's unused vertex.
  report.unreferenced_vertices =
      static_cast<int>(std::count(referenced.begin(), referenced.end(), 0)) - report.collapsed_edges;
  result.mesh.faces.resize(faces.size());
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) result.mesh.faces[f][k] = new_index[corner_vertex[3 * f + k]];
  result.face_source = std::move(face_source);

  // The dropped triangles in file order, each placed after the kept faces that precede it.
  {
    std::vector<int> by_order(dropped.size());
    std::iota(by_order.begin(), by_order.end(), 0);
    std::sort(by_order.begin(), by_order.end(), [&](int a, int b) { return dropped_order[a] < dropped_order[b]; });
    result.dropped_faces.reserve(dropped.size());
    for (int d : by_order) {
      DroppedFace face = dropped[d];
      face.kept_faces_before =
          static_cast<int>(std::lower_bound(order.begin(), order.end(), dropped_order[d]) - order.begin());
      for (int k = 0; k < 3; ++k) face.positions[k] = soup.positions[face.vertices[k]];
      result.dropped_faces.push_back(face);
    }
  }

  // Messages, and --strict.
  report.write_warnings();
  const auto& w = report.warnings;
  if (options.strict && report.repaired()) {
    std::string all;
    for (const std::string& line : w) all += (all.empty() ? "" : "; ") + line;
    throw InputError(file + ": the mesh needs repairs, which --strict forbids: " + all);
  }
  result.report = std::move(report);
  return result;
}

ValidatedMesh load_mesh(const std::string& path, const ValidationOptions& options) {
  return validate_and_repair(read_polygon_soup(path), options);
}

}  // namespace fa
