#pragma once
// What validation (core/validation.hpp) found in a file and changed: figures per kind of defect,
// the face records concerned, and the warnings a user reads.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mesh_io.hpp"

namespace fa {

//! What validation found and changed. Face numbers are input face records (file order).
struct RepairReport {
  int input_vertices = 0;
  int input_faces = 0;  //!< face records in the file, skipped ones included
  std::vector<PolygonSoup::SkippedRecord> skipped_records;
  int triangulated_polygons = 0;  //!< input faces with more than three corners
  std::vector<int> repeated_index_faces;  //!< dropped triangles with a repeated vertex, by input face
  std::vector<int> zero_area_faces;       //!< dropped zero-area triangles, by input face
  int collapsed_edges = 0;  //!< zero-length edges collapsed (their faces are in zero_area_faces)
  std::vector<int> duplicate_faces;       //!< dropped repeats of an earlier face, by input face
  int non_manifold_edges = 0;
  int non_manifold_vertices = 0;
  int faces_cut_loose = 0;     //!< faces detached from a non-manifold edge
  int vertex_copies_added = 0;  //!< by splitting vertices (non-manifold, orientation cuts)
  int flipped_faces = 0;        //!< faces re-oriented to agree with their component
  int non_orientable_components = 0;
  int orientation_cut_edges = 0;  //!< edges cut open to make non-orientable components orientable
  int unreferenced_vertices = 0;
  std::vector<std::string> warnings;  //!< one line per kind of repair, for the user

  //! True when anything was dropped, split, flipped or cut (unreferenced vertices do not count).
  bool repaired() const;
  nlohmann::json to_json() const;
  //! Fills `warnings` from the figures above (one line per kind of repair).
  void write_warnings();
};

}  // namespace fa
