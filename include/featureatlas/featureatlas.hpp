#pragma once
// featureatlas as a library: the whole pipeline (validate and repair, segment, parameterize, pack,
// measure; see README.md) behind one call, for a mesh given as arrays or as a file.
//
//   #include <featureatlas/featureatlas.hpp>
//   fa::UnwrapSettings settings;
//   settings.config.overrides = {"packer.resolution=512"};
//   const fa::UnwrapResult atlas = fa::unwrap(fa::MeshInput{positions, triangles}, settings);
//   // atlas.uv[2 * atlas.uv_faces[3 * t + k] + 0 / 1]: the UV of corner k of triangle t
//
// Calls may run on several threads at once: each runs in its own oneTBB arena of
// `UnwrapSettings::threads` threads, reads its configuration afresh, and gives the same result as
// when run alone (the output does not depend on the thread count either). Errors are the
// project's typed exceptions (core/errors.hpp): InputError (bad mesh, naming it), ConfigError,
// TopologyError, SolverError, and CancelledError when the progress callback returned false.
//
// Plug-ins of one's own (a StretchMetric, Segmenter, Optimizer, Packer) are added to the
// registries of metrics/stretch_metric.hpp, segmenters/segmenter.hpp, solvers/optimize/optimizer.hpp and
// solvers/pack/packer.hpp before the call and named in the configuration (examples/custom_metric).

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"

namespace fa {

//! A mesh as arrays (shapes in the libigl manner; nothing is copied until the call).
struct MeshInput {
  std::span<const double> positions;  //!< #V·3: x, y, z of vertex 0, then vertex 1, ...
  std::span<const int> indices;       //!< the faces' corners (0-based vertex indices), face after face
  //! #F: how many corners each face has (≥ 3; polygons are triangulated by ear clipping). Empty:
  //! every face is a triangle, and indices.size() must be a multiple of 3.
  std::span<const int> face_sizes;
  std::string name = "arrays";  //!< names the mesh in error messages and the report's input.file
};

//! Where the configuration comes from: at most one of `yaml` and `file`, then the overrides.
struct ConfigSource {
  std::string yaml;  //!< the text of a whole configuration; empty: see `file`
  std::string file;  //!< a YAML file; both empty: the built-in configs/paper.yaml
  //! "section.key=value", as the CLI's --set, applied in order (naming another plug-in starts its
  //! section afresh).
  std::vector<std::string> overrides;
};

//! Receives the stage name and the fraction done in [0, 1]; returning false cancels the run,
//! which then throws CancelledError within about a second. Called from worker threads, one call at
//! a time (the façade serializes them), several times a second while a run works.
using ProgressCallback = std::function<bool(std::string_view stage, double fraction)>;

struct UnwrapSettings {
  ConfigSource config;
  std::optional<std::uint64_t> seed;  //!< default: the configuration's `seed` key, else 1 (as the CLI)
  int threads = 0;                    //!< worker threads of this call; 0: all cores
  bool strict = false;                //!< repairable mesh defects are errors instead of warnings
  ProgressCallback progress;          //!< default: none
};

//! The atlas: the input surface as repaired (faces triangulated) with per-corner UVs.
struct UnwrapResult {
  std::vector<double> positions;   //!< #V·3: the atlas mesh's vertices, positions exactly as given
  std::vector<int> input_vertex;   //!< #V: the input vertex each one copies (repairs may split one)
  std::vector<int> faces;          //!< #T·3: the triangles, by vertex
  std::vector<int> input_face;     //!< #T: the input face (polygon) each triangle comes from
  std::vector<double> uv;          //!< #UV·2: texture coordinates, all in [0,1]²
  std::vector<int> uv_faces;       //!< #T·3: for each corner of each triangle, its index into uv
  std::vector<int> chart;          //!< #T: the chart of each triangle
  std::string report;              //!< the JSON report (what the CLI's --report writes)
};

//! Runs the configured pipeline on a mesh given as arrays.
//! \throw InputError for a bad mesh (shape, index out of range, NaN, no faces), ConfigError,
//! TopologyError, SolverError, CancelledError.
UnwrapResult unwrap(const MeshInput& mesh, const UnwrapSettings& settings = {});

//! Runs the configured pipeline on a mesh file (OBJ, OFF, PLY, STL, glTF), as `featureatlas unwrap`.
UnwrapResult unwrap(const std::string& path, const UnwrapSettings& settings = {});

//! A mesh file read, checked and repaired as unwrap() would (faces triangulated).
struct LoadedMesh {
  std::vector<double> positions;  //!< #V·3
  std::vector<int> faces;         //!< #T·3
  std::vector<int> input_face;    //!< #T: the face record of the file each triangle comes from
  std::string report;             //!< JSON: the repairs made (the report's `repairs`)
};
//! \throw InputError naming the file.
LoadedMesh load_mesh_file(const std::string& path, bool strict = false);

//! Writes the atlas as the CLI's -o does, in the format the extension names: glTF 2.0 for .gltf
//! and .glb (POSITION, TEXCOORD_0, indices), else an OBJ with `v`, `vt` and `f v/vt` lines.
//! \throw InputError when the file cannot be written or `atlas` is inconsistent.
void write_atlas(const UnwrapResult& atlas, const std::string& path);

//! A UV layout of a triangle mesh, for stretch(): shapes as in UnwrapResult.
struct LayoutInput {
  std::span<const double> positions;  //!< #V·3
  std::span<const int> faces;         //!< #T·3
  std::span<const double> uv;         //!< #UV·2
  std::span<const int> uv_faces;      //!< #T·3
  std::span<const int> chart;         //!< #T; empty: one chart (flips are counted per chart)
};
//! The stretch figures of a layout, as the report's `stretch` section (JSON; README "Stretch
//! figures"), for the named registered metrics (empty: the five built-in ones).
//! \throw InputError when the arrays do not fit together, ConfigError for an unknown metric.
std::string stretch(const LayoutInput& layout, const std::vector<std::string>& metrics = {});

//! The whole configuration `source` describes, as YAML text (checked: unknown plug-ins and keys
//! are ConfigErrors).
std::string resolve_config(const ConfigSource& source);

//! A registered plug-in (built-in or added by the program).
struct PluginInfo {
  std::string kind;  //!< "segmenter", "parameterizer", "optimizer", "packer" or "stretch metric"
  std::string name;
  std::string description;
};
std::vector<PluginInfo> plugins();

//! The library's version ("0.1.0").
std::string version();

}  // namespace fa
