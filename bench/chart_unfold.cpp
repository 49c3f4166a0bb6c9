// Unfolds one chart of a large mesh alone, so that a change to the unfolding of a 300k-triangle
// chart can be measured in minutes instead of re-running the whole 1.7M-face pipeline:
//   build/bench/chart_unfold save MESH DIR [--set section.key=value ...]
//     segments MESH as `featureatlas unwrap` does (every component, the same seeds) and writes
//     each chart to DIR/chart_N.bin (N the pipeline's chart number);
//   build/bench/chart_unfold unfold DIR/chart_N.bin [--set section.key=value ...]
//     unfolds that chart with the configured parameterizer and the seed the pipeline gives chart N,
//     and prints its unfolding report (sweeps, energies) and the process CPU seconds as JSON.
// The configuration is the built-in configs/paper.yaml with the overrides, as for unwrap; the
// chart files hold the mesh with its filler faces and their tracking, in this machine's byte order
// (a scratch format, not an interchange one).

#include <chrono>
#include <ctime>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/chart_budget.hpp"
#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/run_seeds.hpp"
#include "core/errors.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/unfold/parameterizer.hpp"

namespace fa {
namespace {

constexpr std::uint32_t kMagic = 0x46414348;  // "FACH"

template <class T>
void write_array(std::ofstream& out, const std::vector<T>& values) {
  const std::uint64_t count = values.size();
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(count * sizeof(T)));
}

template <class T>
std::vector<T> read_array(std::ifstream& in, const std::string& path) {
  std::uint64_t count = 0;
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!in || count > (std::uint64_t{1} << 32)) throw InputError(path + ": truncated or not a chart file");
  std::vector<T> values(count);
  in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(count * sizeof(T)));
  if (!in) throw InputError(path + ": truncated chart file");
  return values;
}

void write_chart(const Chart& chart, int number, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot be written");
  out.write(reinterpret_cast<const char*>(&kMagic), sizeof kMagic);
  const std::int32_t header[2] = {number, chart.region};
  out.write(reinterpret_cast<const char*>(header), sizeof header);
  write_array(out, std::vector<char>(chart.profile.begin(), chart.profile.end()));
  write_array(out, chart.mesh.positions);
  write_array(out, chart.mesh.faces);
  write_array(out, chart.vertex_source);
  write_array(out, chart.face_source);
  if (!out) throw InputError(path + ": write failed");
}

Chart read_chart(const std::string& path, int& number) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened");
  std::uint32_t magic = 0;
  std::int32_t header[2] = {0, 0};
  in.read(reinterpret_cast<char*>(&magic), sizeof magic);
  in.read(reinterpret_cast<char*>(header), sizeof header);
  if (!in || magic != kMagic) throw InputError(path + ": not a chart file written by chart_unfold save");
  Chart chart;
  number = header[0];
  chart.region = header[1];
  const std::vector<char> profile = read_array<char>(in, path);
  chart.profile.assign(profile.begin(), profile.end());
  chart.mesh.positions = read_array<Vec3>(in, path);
  chart.mesh.faces = read_array<Face>(in, path);
  chart.vertex_source = read_array<int>(in, path);
  chart.face_source = read_array<int>(in, path);
  const auto vertices = static_cast<int>(chart.mesh.positions.size());
  if (chart.vertex_source.size() != chart.mesh.positions.size() || chart.face_source.size() != chart.mesh.faces.size())
    throw InputError(path + ": inconsistent chart file");
  for (const Face& f : chart.mesh.faces)
    for (int v : f)
      if (v < 0 || v >= vertices) throw InputError(path + ": a face refers to a missing vertex");
  return chart;
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void save(const std::string& mesh_path, const std::string& folder, const UnwrapOptions& options) {
  register_builtin_plugins();
  const std::unique_ptr<Segmenter> segmenter =
      SegmenterRegistry::instance().create(read_segmenter_section(options.config["segmenter"]).segmenter, "segmenter");
  const ValidatedMesh input = load_mesh(mesh_path);
  const ComponentLabels components = connected_components(input.mesh);
  std::vector<std::vector<int>> component_faces(components.count);
  for (int f = 0; f < input.mesh.num_faces(); ++f) component_faces[components.face_component[f]].push_back(f);
  std::filesystem::create_directories(folder);
  Progress quiet;
  int number = 0;
  for (int c = 0; c < components.count; ++c) {
    const Submesh part = extract_submesh(input.mesh, component_faces[c]);
    const Segmentation segmentation = segmenter->seeded_segment(part.mesh, component_seed(options.seed, c), quiet);
    for (const Chart& chart : segmentation.charts) {
      const std::string path = folder + "/chart_" + std::to_string(number) + ".bin";
      write_chart(chart, number, path);
      std::cout << path << ": " << chart.mesh.num_faces() << " faces (" << chart.num_input_faces() << " input)\n";
      ++number;
    }
  }
}

void unfold(const std::string& chart_path, const UnwrapOptions& options) {
  register_builtin_plugins();
  int number = 0;
  const Chart chart = read_chart(chart_path, number);
  const std::unique_ptr<Parameterizer> parameterizer =
      ParameterizerRegistry::instance().create(options.config["parameterizer"], "parameterizer");
  Progress quiet;
  const double cpu_start = cpu_seconds();
  const auto wall_start = std::chrono::steady_clock::now();
  const ChartUV result = parameterizer->parameterize(chart, chart_path, chart_seed(options.seed, number), quiet);
  nlohmann::json report = {
      {"chart", chart_path},
      {"number", number},
      {"triangles", chart.num_input_faces()},
      {"unfolding", result.unfolding},
      {"warnings", result.warnings},
      {"cpu_seconds", cpu_seconds() - cpu_start},
      {"wall_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count()}};
  std::cout << report.dump(2) << "\n";
}

}  // namespace
}  // namespace fa

int main(int argc, char** argv) {
  const std::string usage =
      "usage: chart_unfold save MESH DIR [--set k=v ...] | chart_unfold unfold CHART.bin [--set k=v ...]";
  std::vector<std::string> arguments(argv + 1, argv + argc);
  fa::ConfigurationSource source;
  std::vector<std::string> positional;
  for (size_t i = 0; i < arguments.size(); ++i) {
    if (arguments[i] == "--set" && i + 1 < arguments.size())
      source.overrides.push_back(arguments[++i]);
    else
      positional.push_back(arguments[i]);
  }
  try {
    const fa::UnwrapOptions options = fa::make_unwrap_options(source, std::nullopt, false);
    if (positional.size() == 3 && positional[0] == "save") {
      fa::save(positional[1], positional[2], options);
    } else if (positional.size() == 2 && positional[0] == "unfold") {
      fa::unfold(positional[1], options);
    } else {
      std::cerr << usage << "\n";
      return 2;
    }
  } catch (const std::exception& e) {
    std::cerr << "chart_unfold: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
