// The library's façade (include/featureatlas/featureatlas.hpp): arrays in give the CLI's atlas,
// calls on several threads at once give the same atlas as one alone, a progress callback that
// says no stops the run within a second with CancelledError, and bad arrays are InputErrors that
// say what is wrong.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "featureatlas/featureatlas.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kBunny = std::string(FEATUREATLAS_DATA_DIR) + "/bunny.obj";
// The image-based error is the CLI tests' business; here it would only slow the suite.
const std::string kNoImageError = "quality.image_error.enabled=false";

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `json` without what depends on timing: every key that starts with "seconds" or is
// "stage_seconds", at any depth.
void erase_times(nlohmann::json& json) {
  if (json.is_array())
    for (nlohmann::json& item : json) erase_times(item);
  if (!json.is_object()) return;
  for (auto it = json.begin(); it != json.end();) {
    if (it.key().rfind("seconds", 0) == 0 || it.key() == "stage_seconds") {
      it = json.erase(it);
    } else {
      erase_times(*it);
      ++it;
    }
  }
}

nlohmann::json without_times(const std::string& report) {
  nlohmann::json json = nlohmann::json::parse(report);
  erase_times(json);
  return json;
}

UnwrapSettings bunny_settings() {
  UnwrapSettings settings;
  settings.config.overrides = {kNoImageError};
  return settings;
}

// The bunny as arrays, and its atlas made once from them (shared by the tests that compare).
class Facade : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    bunny_ = new LoadedMesh(load_mesh_file(kBunny));
    reference_ = new UnwrapResult(unwrap(input(), bunny_settings()));
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete bunny_;
  }
  static MeshInput input() { return {bunny_->positions, bunny_->faces, {}, "bunny arrays"}; }

  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("featureatlas_api_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static LoadedMesh* bunny_;
  static UnwrapResult* reference_;
  fs::path dir_;
};
LoadedMesh* Facade::bunny_ = nullptr;
UnwrapResult* Facade::reference_ = nullptr;

TEST_F(Facade, ArraysGiveTheAtlasOfTheCli) {
  const UnwrapResult& atlas = *reference_;
  const size_t triangles = bunny_->faces.size() / 3;
  ASSERT_EQ(atlas.faces, bunny_->faces);
  ASSERT_EQ(atlas.positions, bunny_->positions);
  ASSERT_EQ(atlas.uv_faces.size(), 3 * triangles);
  ASSERT_EQ(atlas.chart.size(), triangles);
  ASSERT_EQ(atlas.input_face.size(), triangles);
  for (double t : atlas.uv) EXPECT_TRUE(t >= 0.0 && t <= 1.0);
  for (int t : atlas.uv_faces) ASSERT_TRUE(t >= 0 && 2 * static_cast<size_t>(t) < atlas.uv.size());
  const nlohmann::json report = nlohmann::json::parse(atlas.report);
  EXPECT_EQ(report["input"]["format"], "arrays");
  EXPECT_EQ(report["input"]["file"], "bunny arrays");
  EXPECT_GT(report["charts"].get<int>(), 1);
  EXPECT_EQ(*std::max_element(atlas.chart.begin(), atlas.chart.end()) + 1, report["charts"].get<int>());

  // The CLI on the file writes the very same OBJ.
  const fs::path cli_obj = dir_ / "cli.obj", api_obj = dir_ / "api.obj";
  const std::string command = std::string(FEATUREATLAS_CLI) + " --quiet unwrap " + kBunny + " -o " +
                              cli_obj.string() + " --set " + kNoImageError;
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  write_atlas(atlas, api_obj.string());
  const std::string cli_text = read_file(cli_obj);
  ASSERT_FALSE(cli_text.empty());
  EXPECT_TRUE(cli_text == read_file(api_obj)) << "the façade's atlas differs from the CLI's";
}

TEST_F(Facade, ConcurrentCallsGiveTheAtlasOfOneAlone) {
  // One call on one thread and one on two, at the same time, beside the reference made alone on
  // all cores: the thread count and the other call change nothing.
  UnwrapResult results[2];
  std::thread calls[2];
  for (int i = 0; i < 2; ++i)
    calls[i] = std::thread([&, i] {
      UnwrapSettings settings = bunny_settings();
      settings.threads = i + 1;
      results[i] = unwrap(input(), settings);
    });
  for (std::thread& call : calls) call.join();
  for (const UnwrapResult& result : results) {
    EXPECT_TRUE(result.uv == reference_->uv);
    EXPECT_EQ(result.uv_faces, reference_->uv_faces);
    EXPECT_EQ(result.chart, reference_->chart);
    EXPECT_EQ(without_times(result.report), without_times(reference_->report));
  }
}

TEST_F(Facade, RefusedProgressCancelsWithinASecond) {
  for (const std::string stage : {"load", "parameterize"}) {
    std::atomic<int> calls_after{0};
    Clock::time_point refused;
    UnwrapSettings settings = bunny_settings();
    bool said_no = false;
    settings.progress = [&](std::string_view at, double) {
      if (said_no) ++calls_after;
      if (at != stage) return true;
      said_no = true;
      refused = Clock::now();
      return false;
    };
    try {
      unwrap(input(), settings);
      FAIL() << "not cancelled at " << stage;
    } catch (const CancelledError& e) {
      const double seconds = std::chrono::duration<double>(Clock::now() - refused).count();
      EXPECT_LT(seconds, 1.0) << stage;
      EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bunny arrays"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(said_no);
    EXPECT_EQ(calls_after.load(), 0) << "the callback is not asked again once it said no";
  }
}

TEST(FacadeInput, BadArraysAreInputErrorsThatSayWhy) {
  const std::vector<double> square = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::vector<int> triangles = {0, 1, 2, 0, 2, 3};
  auto message = [](const MeshInput& mesh) -> std::string {
    try {
      unwrap(mesh);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  };
  const std::vector<double> seven(square.begin(), square.begin() + 7);
  EXPECT_NE(message({seven, triangles, {}, "m"}).find("m: positions hold 7 numbers"), std::string::npos);
  const std::vector<int> five(triangles.begin(), triangles.begin() + 5);
  EXPECT_NE(message({square, five, {}, "m"}).find("m: 5 triangle indices"), std::string::npos);
  const std::vector<int> out_of_range = {0, 1, 2, 0, 2, 4};
  EXPECT_NE(message({square, out_of_range, {}, "m"}).find("out of range"), std::string::npos);
  std::vector<double> nan = square;
  nan[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message({nan, triangles, {}, "m"}).find("vertex 1 has a NaN"), std::string::npos);
  const std::vector<int> sizes_short = {3}, sizes_two = {4, 2};
  EXPECT_NE(message({square, triangles, sizes_short, "m"}).find("face_sizes add up to 3 of the 6"), std::string::npos);
  EXPECT_NE(message({square, triangles, sizes_two, "m"}).find("face 1 has 2 corners"), std::string::npos);
  EXPECT_NE(message({square, {}, {}, "m"}).find("no faces"), std::string::npos);
}

TEST(FacadeInput, PolygonsAreTriangulatedAndMapBack) {
  // A 9×9 grid of quads on a gently curved sheet: every quad becomes two triangles of its own.
  const int n = 9;
  std::vector<double> positions;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) positions.insert(positions.end(), {double(i), double(j), 0.05 * (i * i + j * j)});
  std::vector<int> indices, sizes;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = j * (n + 1) + i;
      indices.insert(indices.end(), {v, v + 1, v + n + 2, v + n + 1});
      sizes.push_back(4);
    }
  UnwrapSettings settings = bunny_settings();
  settings.seed = 7;
  const UnwrapResult atlas = unwrap(MeshInput{positions, indices, sizes, "quads"}, settings);
  ASSERT_EQ(atlas.faces.size(), 3u * 2 * n * n);
  std::vector<int> triangles_of(n * n, 0);
  for (int face : atlas.input_face) ++triangles_of.at(face);
  for (int count : triangles_of) EXPECT_EQ(count, 2);
  EXPECT_EQ(nlohmann::json::parse(atlas.report)["seed"], 7);
  EXPECT_EQ(nlohmann::json::parse(atlas.report)["repairs"]["triangulated_polygons"], n * n);
}

TEST(FacadeConfig, SourcesOverridesAndErrors) {
  ConfigSource gutter;
  gutter.overrides = {"packer.gutter=5"};
  const std::string yaml = resolve_config(gutter);
  EXPECT_NE(yaml.find("gutter: 5"), std::string::npos) << yaml;
  auto config_error = [](const UnwrapSettings& settings) -> std::string {
    const std::vector<double> square = {0, 0, 0, 1, 0, 0, 1, 1, 0};
    const std::vector<int> triangle = {0, 1, 2};
    try {
      unwrap(MeshInput{square, triangle, {}, "triangle"}, settings);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(no ConfigError)";
  };
  UnwrapSettings unknown_key;
  unknown_key.config.overrides = {"packer.gutters=5"};
  EXPECT_NE(config_error(unknown_key).find("unknown key 'gutters'; valid keys:"), std::string::npos)
      << config_error(unknown_key);
  UnwrapSettings both;
  both.config.yaml = "seed: 1";
  both.config.file = "paper.yaml";
  EXPECT_NE(config_error(both).find("not both"), std::string::npos);
  UnwrapSettings bad_text;
  bad_text.config.yaml = "segmenter: [";
  EXPECT_NE(config_error(bad_text).find("configuration text: YAML parse error"), std::string::npos);
  UnwrapSettings threads;
  threads.threads = -1;
  EXPECT_NE(config_error(threads).find("threads must be >= 0"), std::string::npos);
}

TEST(FacadePlugins, ListsEveryKind) {
  bool metric = false, packer = false, segmenter = false;
  for (const PluginInfo& plugin : plugins()) {
    metric |= plugin.kind == "stretch metric" && plugin.name == "green-lagrange";
    packer |= plugin.kind == "packer" && plugin.name == "grid";
    segmenter |= plugin.kind == "segmenter" && plugin.name == "feature";
    EXPECT_FALSE(plugin.description.empty()) << plugin.name;
  }
  EXPECT_TRUE(metric && packer && segmenter);
  EXPECT_EQ(version(), FEATUREATLAS_VERSION);
}

}  // namespace
}  // namespace fa
