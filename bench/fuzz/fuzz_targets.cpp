#include "bench/fuzz/fuzz_targets.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/experiment.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/errors.hpp"
#include "core/mesh_readers.hpp"
#include "core/validation.hpp"
#include "tests/soup_records.hpp"

namespace fa::fuzz {
namespace {

//! A broken promise: says which and stops the process, so that libFuzzer keeps the input.
[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::abort();
}

void check(bool condition, const std::string& what) {
  if (!condition) fail(what);
}

//! A typed error must say what went wrong about which input: its message starts with the name
//! the input was given (the file, or "configuration text").
void check_message(const Error& error, const std::string& name) {
  const std::string message = error.what();
  check(message.rfind(name, 0) == 0, "the error does not name the input '" + name + "': " + message);
  check(message.size() > name.size() + 2, "the error says nothing beyond the input's name: " + message);
}

std::set<int> readable_records(const PolygonSoup& soup) {
  return {soup.polygon_record.begin(), soup.polygon_record.end()};
}

//! A scratch folder for the targets that need files, made once per process and removed by its
//! static destructor when the process exits normally (the corpus replay test; libFuzzer ends a
//! -runs run with exit()); after a crash it stays for the system's temporary-file cleaning.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "featureatlas_fuzz_XXXXXX").string();
    if (!mkdtemp(pattern.data())) fail("cannot make a scratch folder");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

const std::filesystem::path& scratch_dir() {
  static const ScratchDir dir;
  return dir.path();
}

}  // namespace

void mesh_reader(std::string_view format, std::string_view bytes) {
  const std::string name = "fuzz." + std::string(format);
  PolygonSoup soup;
  try {
    soup = parse_polygon_soup(bytes, std::string(format), name);
  } catch (const InputError& e) {
    check_message(e, name);
    return;
  }
  check(soup.polygon_record.size() == soup.polygons.size(), "polygon_record is not one per polygon");
  check(std::is_sorted(soup.polygon_record.begin(), soup.polygon_record.end()), "face records out of file order");
  ValidatedMesh validated;
  try {
    validated = validate_and_repair(soup);
  } catch (const InputError& e) {
    check_message(e, name);
    return;
  }
  const Mesh& mesh = validated.mesh;
  check(validated.face_source.size() == mesh.faces.size(), "face_source is not one per face");
  check(validated.vertex_source.size() == mesh.positions.size(), "vertex_source is not one per vertex");
  for (const Face& face : mesh.faces)
    for (int v : face) check(v >= 0 && v < mesh.num_vertices(), "a face index out of range after repair");
  for (int source : validated.vertex_source)
    check(source >= 0 && source < static_cast<int>(soup.positions.size()), "vertex_source out of range");
  std::set<int> records(validated.face_source.begin(), validated.face_source.end());
  for (const DroppedFace& dropped : validated.dropped_faces) {
    records.insert(dropped.record);
    check(dropped.kept_faces_before >= 0 && dropped.kept_faces_before <= mesh.num_faces(),
          "a dropped face's place is out of range");
  }
  check(records == readable_records(soup), "the repaired mesh and its dropped faces do not hold every face record");
}

void configuration(std::string_view bytes) {
  // Empty text means "the built-in configuration" to the loader; that is not what is fuzzed.
  if (bytes.empty()) return;
  register_builtin_plugins();
  const ConfigurationSource source{.yaml = std::string(bytes), .file = {}, .overrides = {}};
  try {
    const UnwrapOptions options = make_unwrap_options(source, std::nullopt, false);
    validate_config(options.config);
  } catch (const ConfigError& e) {
    // validate_config names the section and key, not the source (its callers prefix that).
    check(std::string(e.what()).size() > 2, "an empty configuration error");
  }
}

void experiment(std::string_view bytes) {
  register_builtin_plugins();
  const std::filesystem::path& dir = scratch_dir();
  const std::filesystem::path mesh = dir / "mesh.obj";
  if (!std::filesystem::exists(mesh)) std::ofstream(mesh) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string path = (dir / "experiment.yaml").string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    const Experiment loaded = load_experiment(path);
    const std::vector<ExperimentRun> runs = expand_runs(loaded);
    for (size_t i = 0; i < std::min<size_t>(runs.size(), 4); ++i) {
      const YAML::Node config = run_config(loaded, runs[i]);
      check(config.IsMap(), "a run's configuration is not a map");
    }
  } catch (const ConfigError& e) {
    check_message(e, path);
  }
}

void unwrap_tiny(std::string_view bytes) {
  const std::string name = "fuzz.obj";
  PolygonSoup soup;
  try {
    soup = parse_polygon_soup(bytes, "obj", name);
  } catch (const InputError& e) {
    check_message(e, name);
    return;
  }
  if (soup.positions.size() > 64 || soup.polygons.size() > 64) return;
  register_builtin_plugins();
  // The image-based error renders 20 views per texture size: seconds per input, and it measures
  // the atlas rather than making it. Packing for 1024 texels a side is most of what is left (0.7 s
  // for 48 faces); 128 packs the same code for a texture a tiny mesh needs no more than.
  const UnwrapOptions options = make_unwrap_options(
      {.yaml = {}, .file = {}, .overrides = {"quality.image_error.enabled=false", "packer.resolution=128"}}, 1, false);
  // A tiny mesh takes well under a second; a run still going after five is stopped as the
  // library's progress callback would stop it, so that only a stage that stops reporting
  // progress (a real hang) reaches libFuzzer's timeout.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  Progress progress([&](std::string_view stage, double) {
    if (std::chrono::steady_clock::now() > deadline)
      throw CancelledError(name + ": stopped after 5 s (at " + std::string(stage) + ")");
  });
  Atlas atlas;
  try {
    tbb::task_arena one_thread(1);
    one_thread.execute([&] { atlas = unwrap_soup(soup, options, progress); });
  } catch (const CancelledError&) {
    return;
  } catch (const Error& e) {
    check_message(e, name);
    return;
  }
  const Mesh& mesh = atlas.mesh;
  check(atlas.input_face.size() == mesh.faces.size() && atlas.uv_faces.size() == mesh.faces.size() &&
            atlas.face_chart.size() == mesh.faces.size(),
        "the atlas's per-face arrays differ in length");
  check(atlas.input_face == expected_face_records(soup),
        "the atlas does not hold every triangle of every readable face record, in input order");
  for (const Face& face : mesh.faces)
    for (int v : face) check(v >= 0 && v < mesh.num_vertices(), "an atlas face index out of range");
  for (const Face& face : atlas.uv_faces)
    for (int t : face) check(t >= 0 && t < static_cast<int>(atlas.uv.size()), "an atlas UV index out of range");
  for (const Vec2& uv : atlas.uv)
    check(uv.x() >= 0 && uv.x() <= 1 && uv.y() >= 0 && uv.y() <= 1, "a UV outside [0,1]^2");
}

}  // namespace fa::fuzz
