#pragma once
// The whole job: load and validate a mesh, segment every connected component, parameterize every
// chart, pack all charts into one atlas, measure it. The CLI's `unwrap`, the tests and the bench
// harness all call unwrap_file(); the library's façade (include/featureatlas/featureatlas.hpp)
// calls unwrap_soup() with a caller's arrays.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/mesh.hpp"
#include "core/mesh_io.hpp"
#include "core/progress.hpp"

namespace fa {

struct UnwrapOptions {
  YAML::Node config;        //!< the full configuration (configs/paper.yaml plus overrides)
  std::uint64_t seed = 1;   //!< every random choice derives from it
  bool strict = false;      //!< repairable defects are errors instead of warnings
};

//! The output atlas: the input surface (triangulated, repaired) with per-corner texture coordinates.
struct Atlas {
  Mesh mesh;                     //!< positions exactly as read; faces triangulated
  std::vector<int> input_face;   //!< #F: the face of the input file each face comes from
  std::vector<int> input_vertex;  //!< #V: the vertex of the input file each vertex copies
  std::vector<Vec2> uv;          //!< texture coordinates, all in [0,1]^2
  std::vector<Face> uv_faces;    //!< #F: indices into uv for the three corners of each face
  std::vector<int> face_chart;   //!< #F: the chart each face belongs to
  nlohmann::json report;         //!< input statistics, repairs, stage times, charts, metrics
  //! Carried over from an OBJ input (obj_attributes.hpp); empty otherwise.
  std::vector<std::string> material_libraries;  //!< `mtllib` file names
  std::vector<std::string> materials;           //!< `usemtl` names
  std::vector<int> face_material;               //!< #F or empty: index into materials, -1 none
  std::vector<Vec3> normals;                    //!< `vn`
  std::vector<Face> normal_faces;               //!< #F or empty: normal of each corner, -1 none
};

//! Checks a full configuration without running it: the root keys, every stage built from its
//! section (unknown plug-in names and keys), and the quality section.
//! \throw ConfigError naming the bad section and key.
void validate_config(const YAML::Node& config);

//! Runs the configured pipeline on the mesh file at `path`.
//! \throw InputError for a bad file (naming it), ConfigError for a bad configuration.
Atlas unwrap_file(const std::string& path, const UnwrapOptions& options, Progress& progress);

//! Runs the configured pipeline on polygons given as arrays (validated and repaired as a file's
//! are); soup.path names the mesh in messages and in the report, soup.format is reported.
//! \throw InputError for a bad mesh (naming soup.path), ConfigError for a bad configuration.
Atlas unwrap_soup(const PolygonSoup& soup, const UnwrapOptions& options, Progress& progress);

//! Writes `v`, `vt` and `f v/vt` lines (with an OBJ input's `mtllib`, `usemtl` and `vn`, and
//! `f v/vt/vn` where a corner has a normal); every atlas face once, positions unchanged.
void write_obj(const Atlas& atlas, const std::string& path);

//! Writes the atlas in the format `path`'s extension names: glTF for .gltf and .glb (write_gltf,
//! with `texture_png` embedded when given), OBJ for any other (without the texture).
void write_atlas(const Atlas& atlas, const std::string& path, std::string_view texture_png = {});

}  // namespace fa
