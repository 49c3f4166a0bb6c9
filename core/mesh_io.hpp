#pragma once
// Reading mesh files (OBJ, OFF ascii/binary, PLY ascii/binary, STL ascii/binary, glTF 2.0 .gltf
// and .glb) into the raw vertices and polygons they hold, in double precision (mesh_readers.hpp:
// the readers are the project's own, so that text coordinates are read to the nearest double and
// no face record is lost unseen; glTF is parsed by tinygltf); checking and repairing happens on
// the index arrays (validation.hpp).

#include <span>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! A file's contents as the parser saw them: unchecked positions and polygons by vertex index.
struct PolygonSoup {
  std::string path;
  std::string format;  //!< "obj", "off", "ply", "stl", "gltf" or "glb"
  std::vector<Vec3> positions;
  std::vector<std::vector<int>> polygons;  //!< indices as stored; may be out of range or repeated
  //! #polygons: the number of the face record in the file each polygon comes from (0-based, in
  //! file order). Differs from the polygon index only after skipped records.
  std::vector<int> polygon_record;
  //! Face records the parser could not use (a float where an index belongs, fewer than three
  //! vertex references): they are not in `polygons`, and the report lists them.
  struct SkippedRecord {
    int record = -1;  //!< face record number, as in polygon_record
    int line = -1;    //!< 1-based line in the file (-1 in binary files)
    std::string reason;
  };
  std::vector<SkippedRecord> skipped_records;

  //! What an OBJ holds beyond the surface, so that its atlas keeps it (empty for other formats):
  //! the `mtllib` lines' file names in order, the `usemtl` names, per polygon its material (index
  //! into materials; -1 before any usemtl), the `vn` normals and per polygon the normal of each
  //! corner (index into normals; -1 where the reference has none; no entries at all when none of
  //! the polygon's references has one, which spares a scan without normals a list per face).
  struct ObjAttributes {
    std::vector<std::string> material_libraries;
    std::vector<std::string> materials;
    std::vector<int> polygon_material;
    std::vector<Vec3> normals;
    std::vector<std::vector<int>> polygon_normals;
  };
  ObjAttributes obj;
};

//! The lower-case extension of `path` without the dot ("obj"), or "" when it has none.
std::string file_extension(const std::string& path);

//! True for the extensions read_polygon_soup understands.
bool is_supported_mesh_extension(const std::string& extension);

//! Reads a mesh file. STL and glTF files are welded by exact position (STL stores every corner
//! separately, glTF a vertex per distinct normal and uv).
//! \throw InputError naming the file when it is missing, unreadable, has an unknown extension,
//! or the parser rejects it. Index range and geometry are not checked here.
PolygonSoup read_polygon_soup(const std::string& path);

//! Merges vertices with bit-identical positions: returns the new index of every old vertex and
//! shrinks `positions` to the distinct ones, in order of first appearance.
std::vector<int> weld_identical_positions(std::vector<Vec3>& positions);

//! Splits a simple polygon (any shape, convex or not, not necessarily planar) into size-2
//! triangles by ear clipping in its best-fit plane; the triangles keep the polygon's winding.
//! A self-intersecting polygon still gives size-2 triangles (the least bad ear is cut when no
//! proper ear exists). \pre polygon.size() >= 3 and every index is valid.
std::vector<Face> triangulate_polygon(std::span<const Vec3> positions, std::span<const int> polygon);

}  // namespace fa
