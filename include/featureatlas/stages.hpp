#pragma once
// The pipeline's stages one by one, beside fa::unwrap (featureatlas.hpp), for a program that
// looks at a stage on its own: the average geodesic distance field the segmenter starts from, the
// segmentation alone, the image-based error of any UV layout (one made by another tool too), and
// an experiment file run in this process. Each call validates and repairs a mesh as unwrap does,
// runs in its own oneTBB arena, and throws the project's typed exceptions (core/errors.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "featureatlas/featureatlas.hpp"

namespace fa {

struct AgdSettings {
  int n = 2;            //!< the exponent of AGD_n: 1, 2 (the paper's) or 0 for infinity
  int sources = 128;    //!< sources per connected component (0: every vertex, exact); core/agd.hpp
  std::string solver = "fast-marching";  //!< the geodesic backend: "fast-marching" or "heat"
  int threads = 0;      //!< 0: all cores
  bool strict = false;  //!< repairable mesh defects are errors
  ProgressCallback progress;
};

//! AGD_n (Zhang et al. §3.1) of every input vertex (#V), normalized so that each connected
//! component's minimum is 1. A vertex the repairs copied gets its first copy's value, a vertex in
//! no face NaN. \throw InputError for a bad mesh, ConfigError for bad settings, CancelledError.
std::vector<double> agd(const MeshInput& mesh, const AgdSettings& settings = {});

//! The charts the configured segmenter makes, without flattening them.
struct SegmentResult {
  std::vector<double> positions;  //!< #V·3: the surface as repaired (as UnwrapResult's)
  std::vector<int> faces;         //!< #T·3
  std::vector<int> input_face;    //!< #T: the input face each triangle comes from
  std::vector<int> chart;         //!< #T: numbered as unwrap numbers its charts (same segmenter: same charts)
  std::vector<int> region;        //!< #T: the feature region, -1 where the segmenter has none
  std::string report;             //!< JSON: segmenter, charts, regions, components (its diagnostics), repairs
};

//! Segments every connected component with the configuration's `segmenter`, as unwrap does
//! (settings.seed matters only with `segmenter.agd.start: seeded`). \throw InputError, ConfigError, TopologyError,
//! CancelledError.
SegmentResult segment(const MeshInput& mesh, const UnwrapSettings& settings = {});

struct ImageErrorSettings {
  //! Its `quality.image_error` section is read (sizes, views, image_size, samples, padding; its
  //! `enabled` is ignored: this call is the asking).
  ConfigSource config;
  std::optional<std::uint64_t> seed;  //!< of the surface samples; default: the configuration's, else 1
  int threads = 0;                    //!< 0: all cores
  ProgressCallback progress;
};

//! The image-based error of §6.1 of a layout (README "Image error"): the report's `image_error`
//! section, as JSON. Given an atlas's arrays and its run's configuration and seed, the very figures
//! of its report. \throw InputError when the arrays do not fit, ConfigError, CancelledError.
std::string image_error(const LayoutInput& layout, const ImageErrorSettings& settings = {});

struct ExperimentSettings {
  int shard = 0, shards = 1;  //!< run only the runs k with k mod shards = shard (as bench --shard)
  int threads = 0;            //!< 0: all cores
  //! Stages are named "<run id>: <stage>"; returning false stops the experiment (CancelledError).
  ProgressCallback progress;
};

//! Runs an experiment file (README "Experiments"; apps/pipeline/experiment.hpp) here, one run
//! after the other, instead of one child process per run as `featureatlas bench` does (so no
//! timeout and no peak memory). Returns a JSON array of the records bench writes, one per run in
//! expand order: the run's description, `status` ("ok" or "failed"), `wall_seconds`, and
//! `report` (ok) or `error` (the message). \throw ConfigError for a bad experiment file;
//! CancelledError.
std::string run_experiment(const std::string& path, const ExperimentSettings& settings = {});

}  // namespace fa
