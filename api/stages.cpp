#include "featureatlas/stages.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "api/arrays.hpp"
#include "api/call.hpp"
#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/chart_budget.hpp"
#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/experiment.hpp"
#include "apps/pipeline/image_quality.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "apps/pipeline/segment_mesh.hpp"
#include "core/agd.hpp"
#include "core/options.hpp"
#include "core/validation.hpp"
#include "segmenters/segmenter.hpp"

namespace fa {
namespace {

// The configuration and seed of a call, with errors naming where the configuration came from.
UnwrapOptions load_options(const ConfigSource& config, std::optional<std::uint64_t> seed, bool strict) {
  register_builtin_plugins();
  return make_unwrap_options(api::configuration_source(config), seed, strict);
}

}  // namespace

std::vector<double> agd(const MeshInput& mesh, const AgdSettings& settings) {
  AgdOptions options;
  options.n = settings.n;
  options.sources = settings.sources;
  options.backend = parse_geodesic_backend(settings.solver);
  check_agd_options(options);
  const PolygonSoup soup = api::soup_of(mesh);
  return api::run_in_arena(settings.threads, settings.progress, mesh.name, [&](Progress& progress) {
    const ValidatedMesh input = validate_and_repair(soup, {.strict = settings.strict});
    const std::vector<double> field = average_geodesic_distance(input.mesh, options, progress);
    // Back to the caller's vertices: repairs may have split one into copies (non-manifold sheets).
    std::vector<double> per_input(soup.positions.size(), std::numeric_limits<double>::quiet_NaN());
    for (size_t v = 0; v < field.size(); ++v) {
      double& value = per_input[input.vertex_source[v]];
      if (std::isnan(value)) value = field[v];
    }
    return per_input;
  });
}

SegmentResult segment(const MeshInput& mesh, const UnwrapSettings& settings) {
  const UnwrapOptions options = load_options(settings.config, settings.seed, settings.strict);
  const std::string config_name = configuration_name(api::configuration_source(settings.config));
  std::unique_ptr<Segmenter> segmenter;
  try {
    validate_config(options.config);
    // The budgets need unfolded charts: segmenting alone gives the segmenter's charts.
    segmenter = SegmenterRegistry::instance().create(read_segmenter_section(options.config["segmenter"]).segmenter,
                                                     "segmenter");
  } catch (const ConfigError& e) {
    throw ConfigError(config_name + ": " + e.what());
  }
  const PolygonSoup soup = api::soup_of(mesh);
  return api::run_in_arena(settings.threads, settings.progress, mesh.name, [&](Progress& progress) {
    const ValidatedMesh input = validate_and_repair(soup, {.strict = settings.strict});
    MeshSegmentation segmentation = segment_mesh(input.mesh, *segmenter, mesh.name, options.seed, progress);
    SegmentResult result;
    result.positions = api::flat(input.mesh.positions);
    result.faces = api::flat(input.mesh.faces);
    result.input_face = input.face_source;
    result.chart = std::move(segmentation.face_chart);
    result.region = std::move(segmentation.face_region);
    result.report = nlohmann::json{{"segmenter", segmenter->name()},
                                   {"charts", segmentation.charts},
                                   {"regions", segmentation.regions},
                                   {"components", segmentation.diagnostics},
                                   {"repairs", input.report.to_json()}}
                        .dump(2);
    return result;
  });
}

std::string image_error(const LayoutInput& layout, const ImageErrorSettings& settings) {
  const UnwrapOptions options = load_options(settings.config, settings.seed, false);
  const YAML::Node& config = options.config;  // const: reading must not add the sections
  const YAML::Node section = config["quality"] && config["quality"]["image_error"] ? config["quality"]["image_error"]
                                                                                   : YAML::Node(YAML::NodeType::Map);
  ImageQualityOptions quality;
  try {
    OptionReader reader(section, "quality.image_error");
    quality = read_image_quality_options(reader);
    reader.finish();
  } catch (const ConfigError& e) {
    throw ConfigError(configuration_name(api::configuration_source(settings.config)) + ": " + e.what());
  }
  quality.enabled = true;
  api::Layout arrays = api::layout_of(layout, "image_error");
  Atlas atlas;
  atlas.mesh = std::move(arrays.mesh);
  atlas.uv = std::move(arrays.uv);
  atlas.uv_faces = std::move(arrays.uv_faces);
  atlas.face_chart = std::move(arrays.chart);
  return api::run_in_arena(settings.threads, settings.progress, "image_error", [&](Progress& progress) {
    return measure_image_quality(atlas, quality, options.seed, progress).dump(2);
  });
}

std::string run_experiment(const std::string& path, const ExperimentSettings& settings) {
  register_builtin_plugins();
  api::check_threads(settings.threads);  // before the runs, which record their errors
  const Experiment experiment = load_experiment(path);
  const std::vector<ExperimentRun> runs = select_shard(expand_runs(experiment), settings.shard, settings.shards);
  nlohmann::json records = nlohmann::json::array();
  for (const ExperimentRun& run : runs) {
    nlohmann::json record = run_description(experiment, run);
    // The caller's callback hears which run a stage belongs to.
    const ProgressCallback progress = [&](std::string_view stage, double fraction) {
      return settings.progress(run.id + ": " + std::string(stage), fraction);
    };
    const auto start = std::chrono::steady_clock::now();
    try {
      UnwrapOptions options;
      options.config = run_config(experiment, run);
      options.seed = run.seed;
      record["report"] = api::run_in_arena(settings.threads, settings.progress ? progress : ProgressCallback(), path,
                                           [&](Progress& sink) { return unwrap_file(run.mesh, options, sink).report; });
      record["status"] = "ok";
    } catch (const CancelledError&) {
      throw;
    } catch (const Error& e) {  // a failed run is recorded, and the suite goes on (as bench)
      record["status"] = "failed";
      record["error"] = e.what();
    }
    record["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    records.push_back(std::move(record));
  }
  return records.dump(2);
}

}  // namespace fa
