#pragma once
// The closed shared meshes of genus > 0 (MANIFEST.md), for the Reeb graph and genus reduction
// suites, and those that are open with genus > 0. Tests skip themselves when the shared set is
// absent.

#include <filesystem>
#include <string>
#include <vector>

namespace fa::testing {

struct GenusMesh {
  const char* file;
  int genus;
};

inline const std::vector<GenusMesh>& shared_genus_meshes() {
  static const std::vector<GenusMesh> meshes = {
      {"tiny_torus.obj", 1}, {"torus.obj", 1},     {"double_torus.obj", 2}, {"3holes.off", 3},
      {"eight.off", 2},      {"knot.obj", 1},      {"dragon.obj", 1},       {"buddha.obj", 6},
      {"fertility.off", 4},  {"kitten.off", 1},    {"rocker_arm.obj", 1},   {"plate_holes.stl", 5},
      {"kitten_106k.obj", 1}};
  return meshes;
}

//! Shared meshes of genus > 0 that are open as loaded (holes in the file, or left where loading
//! drops zero-area faces); genus counts their handles once every hole is filled.
inline const std::vector<GenusMesh>& shared_open_genus_meshes() {
  static const std::vector<GenusMesh> meshes = {
      {"featuretype.stl", 1}, {"eight_hole.off", 2}, {"hand_zero_area.obj", 1}};
  return meshes;
}

inline std::filesystem::path shared_mesh_path(const char* file) {
  return std::filesystem::path(FEATUREATLAS_SHARED_MESHES_DIR) / file;
}

inline bool shared_meshes_present() { return std::filesystem::exists(FEATUREATLAS_SHARED_MESHES_DIR); }

}  // namespace fa::testing
