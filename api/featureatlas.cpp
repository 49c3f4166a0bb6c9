#include "featureatlas/featureatlas.hpp"

#include <mutex>
#include <string_view>

#include <tbb/task_arena.h>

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

ConfigurationSource configuration_source(const ConfigSource& source) {
  return {source.yaml, source.file, source.overrides};
}

// The sink the pipeline reports to: it asks the caller's callback, one call at a time (worker
// threads report concurrently), and once the callback has said no, every later report throws too,
// so that each worker leaves its chart at its next report.
class CancellableSink {
 public:
  CancellableSink(const ProgressCallback& callback, std::string name) : callback_(callback), name_(std::move(name)) {}

  void operator()(std::string_view stage, double fraction) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!cancelled_ && !callback_(stage, fraction)) cancelled_ = true;
    if (cancelled_) throw CancelledError(name_ + ": cancelled by the progress callback (at " + std::string(stage) + ")");
  }

 private:
  const ProgressCallback& callback_;
  std::string name_;
  std::mutex mutex_;
  bool cancelled_ = false;
};

// `call` (the pipeline on one input) in an arena of settings.threads threads, with the settings'
// configuration and progress callback; the Atlas as arrays.
template <class Call>
UnwrapResult run(const std::string& name, const UnwrapSettings& settings, const Call& call) {
  if (settings.threads < 0)
    throw ConfigError("threads must be >= 0 (0: all cores), not " + std::to_string(settings.threads));
  register_builtin_plugins();
  const ConfigurationSource source = configuration_source(settings.config);
  const std::string config_name = configuration_name(source);
  // A configuration of its own for every call: yaml-cpp nodes share their memory between copies.
  const UnwrapOptions options = make_unwrap_options(source, settings.seed, settings.strict);
  CancellableSink sink(settings.progress, name);
  Progress progress;
  if (settings.progress) progress = Progress([&](std::string_view stage, double fraction) { sink(stage, fraction); });

  Atlas atlas;
  tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    try {
      atlas = call(options, progress);
    } catch (const ConfigError& e) {
      throw ConfigError(config_name + ": " + e.what());
    }
  });

  UnwrapResult result;
  result.positions.reserve(3 * atlas.mesh.positions.size());
  for (const Vec3& p : atlas.mesh.positions) result.positions.insert(result.positions.end(), {p.x(), p.y(), p.z()});
  result.input_vertex = std::move(atlas.input_vertex);
  result.faces.reserve(3 * atlas.mesh.faces.size());
  for (const Face& f : atlas.mesh.faces) result.faces.insert(result.faces.end(), f.begin(), f.end());
  result.input_face = std::move(atlas.input_face);
  result.uv.reserve(2 * atlas.uv.size());
  for (const Vec2& t : atlas.uv) result.uv.insert(result.uv.end(), {t.x(), t.y()});
  result.uv_faces.reserve(3 * atlas.uv_faces.size());
  for (const Face& f : atlas.uv_faces) result.uv_faces.insert(result.uv_faces.end(), f.begin(), f.end());
  result.chart = std::move(atlas.face_chart);
  result.report = atlas.report.dump(2);
  return result;
}

// The arrays as a polygon soup; the checks validation makes on any soup (index range, NaN/Inf,
// no faces) are left to it, so that arrays and files fail with the same messages.
PolygonSoup soup_of(const MeshInput& mesh) {
  const std::string& name = mesh.name;
  if (mesh.positions.size() % 3 != 0)
    throw InputError(name + ": positions hold " + std::to_string(mesh.positions.size()) +
                     " numbers, not 3 (x, y, z) per vertex");
  PolygonSoup soup;
  soup.path = name;
  soup.format = "arrays";
  soup.positions.reserve(mesh.positions.size() / 3);
  for (size_t i = 0; i < mesh.positions.size(); i += 3)
    soup.positions.emplace_back(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
  if (mesh.face_sizes.empty() && mesh.indices.size() % 3 != 0)
    throw InputError(name + ": " + std::to_string(mesh.indices.size()) +
                     " triangle indices, not a multiple of 3 (give face_sizes for polygons)");
  size_t corner = 0;
  const size_t faces = mesh.face_sizes.empty() ? mesh.indices.size() / 3 : mesh.face_sizes.size();
  for (size_t f = 0; f < faces; ++f) {
    const int size = mesh.face_sizes.empty() ? 3 : mesh.face_sizes[f];
    if (size < 3) throw InputError(name + ": face " + std::to_string(f) + " has " + std::to_string(size) + " corners");
    if (corner + size > mesh.indices.size())
      throw InputError(name + ": face_sizes add up to more than the " + std::to_string(mesh.indices.size()) + " indices");
    soup.polygons.emplace_back(mesh.indices.begin() + corner, mesh.indices.begin() + corner + size);
    soup.polygon_record.push_back(static_cast<int>(f));
    corner += size;
  }
  if (corner != mesh.indices.size())
    throw InputError(name + ": face_sizes add up to " + std::to_string(corner) + " of the " +
                     std::to_string(mesh.indices.size()) + " indices");
  return soup;
}

template <class Interface>
void list_plugins(const char* kind, std::vector<PluginInfo>& list) {
  const auto& registry = Registry<Interface>::instance();
  for (const std::string& name : registry.names()) list.push_back({kind, name, registry.description(name)});
}

}  // namespace

UnwrapResult unwrap(const MeshInput& mesh, const UnwrapSettings& settings) {
  const PolygonSoup soup = soup_of(mesh);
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
  for (const Vec3& p : mesh.mesh.positions) loaded.positions.insert(loaded.positions.end(), {p.x(), p.y(), p.z()});
  for (const Face& f : mesh.mesh.faces) loaded.faces.insert(loaded.faces.end(), f.begin(), f.end());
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
  const size_t nv = layout.positions.size() / 3, nf = layout.faces.size() / 3, nuv = layout.uv.size() / 2;
  if (layout.positions.size() % 3 != 0 || layout.faces.size() % 3 != 0 || layout.uv.size() % 2 != 0 ||
      layout.uv_faces.size() != layout.faces.size() || (!layout.chart.empty() && layout.chart.size() != nf))
    throw InputError("stretch: the arrays do not fit together: positions " + std::to_string(layout.positions.size()) +
                     " (#V·3), faces " + std::to_string(layout.faces.size()) + " (#T·3), uv " +
                     std::to_string(layout.uv.size()) + " (#UV·2), uv_faces " + std::to_string(layout.uv_faces.size()) +
                     " (#T·3), chart " + std::to_string(layout.chart.size()) + " (#T or none)");
  Mesh mesh;
  std::vector<Vec2> uv;
  std::vector<Face> uv_faces;
  for (size_t v = 0; v < nv; ++v)
    mesh.positions.emplace_back(layout.positions[3 * v], layout.positions[3 * v + 1], layout.positions[3 * v + 2]);
  for (size_t t = 0; t < nuv; ++t) uv.emplace_back(layout.uv[2 * t], layout.uv[2 * t + 1]);
  for (size_t f = 0; f < nf; ++f) {
    mesh.faces.push_back({layout.faces[3 * f], layout.faces[3 * f + 1], layout.faces[3 * f + 2]});
    uv_faces.push_back({layout.uv_faces[3 * f], layout.uv_faces[3 * f + 1], layout.uv_faces[3 * f + 2]});
    for (int k = 0; k < 3; ++k)
      if (mesh.faces[f][k] < 0 || mesh.faces[f][k] >= static_cast<int>(nv) || uv_faces[f][k] < 0 ||
          uv_faces[f][k] >= static_cast<int>(nuv))
        throw InputError("stretch: face " + std::to_string(f) + " has an index out of range");
  }
  const std::vector<int> chart = layout.chart.empty() ? std::vector<int>(nf, 0)
                                                      : std::vector<int>(layout.chart.begin(), layout.chart.end());
  StretchStatsOptions options;
  if (!metrics.empty()) options.metrics = metrics;
  return measure_stretch(mesh, uv, uv_faces, chart, options).to_json().dump(2);
}

std::string resolve_config(const ConfigSource& source) {
  register_builtin_plugins();
  const ConfigurationSource configuration = configuration_source(source);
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
