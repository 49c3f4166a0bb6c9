#include "featureatlas/featureatlas.hpp"

#include "api/arrays.hpp"
#include "api/call.hpp"
#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/progress.hpp"
#include "core/validation.hpp"
#include "metrics/atlas_stats.hpp"
#include "metrics/stretch_metric.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/optimize/optimizer.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/parameterizer.hpp"

namespace fa {
namespace {

// `call` (the pipeline on one input) in an arena of settings.threads threads, with the settings'
// configuration and progress callback; the Atlas as arrays.
template <class Call>
UnwrapResult run(const std::string& name, const UnwrapSettings& settings, const Call& call) {
  register_builtin_plugins();
  const ConfigurationSource source = api::configuration_source(settings.config);
  const std::string config_name = configuration_name(source);
  // A configuration of its own for every call: yaml-cpp nodes share their memory between copies.
  const UnwrapOptions options = make_unwrap_options(source, settings.seed, settings.strict);
  Atlas atlas = api::run_in_arena(settings.threads, settings.progress, name, [&](Progress& progress) {
    try {
      return call(options, progress);
    } catch (const ConfigError& e) {
      throw ConfigError(config_name + ": " + e.what());
    }
  });

  UnwrapResult result;
  result.positions = api::flat(atlas.mesh.positions);
  result.input_vertex = std::move(atlas.input_vertex);
  result.faces = api::flat(atlas.mesh.faces);
  result.input_face = std::move(atlas.input_face);
  result.uv.reserve(2 * atlas.uv.size());
  for (const Vec2& t : atlas.uv) result.uv.insert(result.uv.end(), {t.x(), t.y()});
  result.uv_faces = api::flat(atlas.uv_faces);
  result.chart = std::move(atlas.face_chart);
  result.report = atlas.report.dump(2);
  return result;
}

template <class Interface>
void list_plugins(const char* kind, std::vector<PluginInfo>& list) {
  const auto& registry = Registry<Interface>::instance();
  for (const std::string& name : registry.names()) list.push_back({kind, name, registry.description(name)});
}

}  // namespace

UnwrapResult unwrap(const MeshInput& mesh, const UnwrapSettings& settings) {
  const PolygonSoup soup = api::soup_of(mesh);
  return run(mesh.name, settings,
             [&](const UnwrapOptions& options, Progress& progress) { return unwrap_soup(soup, options, progress); });
}

UnwrapResult unwrap(const std::string& path, const UnwrapSettings& settings) {
  return run(path, settings,
             [&](const UnwrapOptions& options, Progress& progress) { return unwrap_file(path, options, progress); });
}

LoadedMesh load_mesh_file(const std::string& path, bool strict) {
  const ValidatedMesh mesh = load_mesh(path, {.strict = strict});
  LoadedMesh loaded;
  loaded.positions = api::flat(mesh.mesh.positions);
  loaded.faces = api::flat(mesh.mesh.faces);
  loaded.input_face = mesh.face_source;
  loaded.report = mesh.report.to_json().dump(2);
  return loaded;
}

void write_atlas(const UnwrapResult& atlas, const std::string& path) {
  const size_t nv = atlas.positions.size() / 3, nf = atlas.faces.size() / 3;
  if (atlas.positions.size() % 3 != 0 || atlas.faces.size() % 3 != 0 || atlas.uv.size() % 2 != 0 ||
      atlas.uv_faces.size() != atlas.faces.size() || atlas.chart.size() != nf)
    throw InputError(path + ": the atlas's arrays do not fit together (positions, faces, uv, uv_faces, chart)");
  Atlas out;
  for (size_t v = 0; v < nv; ++v)
    out.mesh.positions.emplace_back(atlas.positions[3 * v], atlas.positions[3 * v + 1], atlas.positions[3 * v + 2]);
  for (size_t f = 0; f < nf; ++f) {
    out.mesh.faces.push_back({atlas.faces[3 * f], atlas.faces[3 * f + 1], atlas.faces[3 * f + 2]});
    out.uv_faces.push_back({atlas.uv_faces[3 * f], atlas.uv_faces[3 * f + 1], atlas.uv_faces[3 * f + 2]});
  }
  for (size_t t = 0; t < atlas.uv.size(); t += 2) out.uv.emplace_back(atlas.uv[t], atlas.uv[t + 1]);
  for (size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (out.mesh.faces[f][k] < 0 || out.mesh.faces[f][k] >= static_cast<int>(nv) || out.uv_faces[f][k] < 0 ||
          out.uv_faces[f][k] >= static_cast<int>(out.uv.size()))
        throw InputError(path + ": face " + std::to_string(f) + " of the atlas has an index out of range");
  out.input_vertex = atlas.input_vertex;
  out.input_face = atlas.input_face;
  out.face_chart = atlas.chart;
  out.report = atlas.report.empty() ? nlohmann::json::object() : nlohmann::json::parse(atlas.report);
  write_atlas(out, path);
}

std::string stretch(const LayoutInput& layout, const std::vector<std::string>& metrics) {
  register_builtin_plugins();
  const api::Layout arrays = api::layout_of(layout, "stretch");
  StretchStatsOptions options;
  if (!metrics.empty()) options.metrics = metrics;
  return measure_stretch(arrays.mesh, arrays.uv, arrays.uv_faces, arrays.chart, options).to_json().dump(2);
}

std::string resolve_config(const ConfigSource& source) {
  register_builtin_plugins();
  const ConfigurationSource configuration = api::configuration_source(source);
  const YAML::Node config = load_configuration(configuration);
  try {
    validate_config(config);
  } catch (const ConfigError& e) {
    throw ConfigError(configuration_name(configuration) + ": " + e.what());
  }
  YAML::Emitter out;
  out << config;
  return out.c_str();
}

std::vector<PluginInfo> plugins() {
  register_builtin_plugins();
  std::vector<PluginInfo> list;
  list_plugins<Segmenter>("segmenter", list);
  list_plugins<Parameterizer>("parameterizer", list);
  list_plugins<Optimizer>("optimizer", list);
  list_plugins<Packer>("packer", list);
  list_plugins<StretchMetric>("stretch metric", list);
  return list;
}

std::string version() { return FEATUREATLAS_VERSION; }

}  // namespace fa
