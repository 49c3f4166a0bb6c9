#pragma once
// Experiments as data: a YAML file names meshes (paths or globs), a base pipeline configuration,
// variants that override any configuration key, seeds and repetitions. Expanding it gives the list
// of runs (mesh × variant × seed × repetition) that `featureatlas bench` executes, shards and
// resumes, and that bench/Snakefile fans out one job per run.
//
// File format (every key but `meshes` optional; unknown keys are errors):
//   name: table1                      # default: the file's stem
//   description: free text
//   config: paper.yaml                # base configuration, relative to this file; default: the
//                                     # built-in configs/paper.yaml
//   set: {packer.resolution: 512}     # overrides for every variant (dotted keys)
//   meshes: [../../shared/meshes/bunny.obj, "../../shared/meshes/*.off"]   # relative to this file
//   exclude: ["*_bad_*"]              # file-name patterns dropped from the globbed list
//   variants:                         # default: one variant "base" with no overrides
//     - {name: gl, set: {parameterizer.metric: green-lagrange}}
//     - {sweep: {segmenter.alpha: [1.1, 1.3]}}   # one variant per value (cross product for
//                                                 # several keys), named "segmenter.alpha=1.1"
//   seeds: [1, 2]                     # default [1]
//   repetitions: 1                    # runs per (mesh, variant, seed); default 1
//   timeout: 600                      # seconds per run for `bench` unless --timeout is given
//   layout: table1                    # the default layout of `featureatlas table`

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fa {

//! One column of an experiment: a name and the configuration overrides that define it.
struct ExperimentVariant {
  std::string name;
  //! Dotted key (e.g. "segmenter.alpha") and its value, applied in this order after `set`.
  std::vector<std::pair<std::string, YAML::Node>> overrides;
};

struct Experiment {
  std::string path;                 //!< the experiment file as given
  std::string name;                 //!< `name`, or the file's stem
  std::string description;          //!< free text
  std::string config_path;          //!< the base configuration file; empty for the built-in paper.yaml
  YAML::Node base_config;           //!< the base configuration with the experiment-wide `set` applied
  std::vector<std::string> meshes;  //!< absolute paths, sorted, without duplicates
  std::vector<ExperimentVariant> variants;
  std::vector<std::uint64_t> seeds;
  int repetitions = 1;
  double timeout_seconds = 0;  //!< 0: no limit
  std::string layout;          //!< default table layout, may be empty
};

//! One job of an experiment.
struct ExperimentRun {
  int index = 0;     //!< position in expand_runs() order
  std::string mesh;  //!< absolute path
  int variant = 0;   //!< index into Experiment::variants
  std::uint64_t seed = 1;
  int repetition = 0;
  //! Unique within the experiment and stable when meshes or variants are added:
  //! "<mesh path relative to the experiment file>|<variant>|seed=<s>|rep=<r>".
  std::string id;
};

//! Reads and checks an experiment file: unknown keys, a glob or path that matches no file, a
//! duplicate variant name, and every variant's configuration (by constructing the pipeline's
//! components from it) are checked here, so that a suite never fails on a typo hours in.
//! \throw ConfigError naming the file and the offending entry.
Experiment load_experiment(const std::string& path);

//! All runs, mesh-major: for each mesh, each variant, each seed, each repetition.
std::vector<ExperimentRun> expand_runs(const Experiment& experiment);

//! The runs of shard `shard` (0-based) out of `count`: the k-th run of expand_runs() belongs to
//! shard k mod count, so shards are disjoint, cover every run, and differ in size by at most one.
//! \throw ConfigError unless 0 <= shard < count.
std::vector<ExperimentRun> select_shard(const std::vector<ExperimentRun>& runs, int shard, int count);

//! The full pipeline configuration of a run: base config, `set`, the variant's overrides, and the
//! run's seed as `seed`.
YAML::Node run_config(const Experiment& experiment, const ExperimentRun& run);

//! What a results line (results_file.hpp) says about the run before its outcome: experiment, run
//! (the id), index, mesh, model (the mesh file's stem), variant, layout, overrides (the variant's,
//! as JSON), seed, repetition, version.
nlohmann::json run_description(const Experiment& experiment, const ExperimentRun& run);

}  // namespace fa
