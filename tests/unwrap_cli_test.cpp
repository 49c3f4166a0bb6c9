// End to end through the featureatlas program: the atlas OBJ holds every input face once with its
// positions unchanged and finite UVs in [0,1]^2; bad input exits with 2 and one clear message.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/mesh_io.hpp"
#include "solvers/unfold/embedding_check.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

// The image-based error is measured once (on the bunny); elsewhere it would only slow the suite.
const std::string kNoImageError = " --set quality.image_error.enabled=false";

struct CliRun {
  int exit_code = -1;
  std::string stderr_text;
};

CliRun run_cli(const std::string& arguments, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string command = std::string(FEATUREATLAS_CLI) + " " + arguments + " 2> " + err.string();
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

struct ObjAtlas {
  std::vector<Vec3> positions;
  std::vector<Vec2> uvs;
  std::vector<std::array<int, 6>> faces;  // v0 t0 v1 t1 v2 t2, 0-based
};

ObjAtlas read_atlas(const fs::path& path) {
  ObjAtlas atlas;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      Vec3 p;
      words >> p.x() >> p.y() >> p.z();
      atlas.positions.push_back(p);
    } else if (tag == "vt") {
      Vec2 t;
      words >> t.x() >> t.y();
      atlas.uvs.push_back(t);
    } else if (tag == "f") {
      std::array<int, 6> f{};
      for (int k = 0; k < 3; ++k) {  // v/vt, or v/vt/vn for an input with normals
        std::string corner;
        words >> corner;
        f[2 * k] = std::stoi(corner);
        f[2 * k + 1] = std::stoi(corner.substr(corner.find('/') + 1));
      }
      for (int& i : f) --i;
      atlas.faces.push_back(f);
    }
  }
  return atlas;
}

class UnwrapCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("featureatlas_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Checks the atlas of a clean triangle mesh against the file it came from.
void expect_faithful_atlas(const std::string& input, const fs::path& output) {
  const PolygonSoup soup = read_polygon_soup(input);
  const ObjAtlas atlas = read_atlas(output);
  ASSERT_EQ(atlas.faces.size(), soup.polygons.size());
  for (const Vec2& t : atlas.uvs) {
    ASSERT_TRUE(t.allFinite());
    ASSERT_GE(t.minCoeff(), 0.0);
    ASSERT_LE(t.maxCoeff(), 1.0);
  }
  for (size_t f = 0; f < atlas.faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      // Every input face once, in file order, each corner at its original position exactly.
      ASSERT_EQ(atlas.positions.at(atlas.faces[f][2 * k]), soup.positions.at(soup.polygons[f][k])) << "face " << f;
      ASSERT_LT(atlas.faces[f][2 * k + 1], static_cast<int>(atlas.uvs.size()));
    }
  }
}

TEST_F(UnwrapCli, BundledBunnyGivesAFaithfulAtlasAndReport) {
  const std::string input = std::string(FEATUREATLAS_DATA_DIR) + "/bunny.obj";
  const fs::path output = dir_ / "sub" / "bunny_atlas.obj", report = dir_ / "reports" / "bunny.json";
  const CliRun run = run_cli("unwrap " + input + " -o " + output.string() + " --report " + report.string() +
                              " --config " + FEATUREATLAS_SOURCE_DIR "/configs/baseline.yaml",
                          dir_);
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  expect_faithful_atlas(input, output);
  std::ifstream report_in(report);
  const nlohmann::json json = nlohmann::json::parse(report_in);
  EXPECT_EQ(json["input"]["faces"], 10000);
  EXPECT_GE(json["charts"].get<int>(), 1);
  EXPECT_EQ(json["stretch"]["flipped"], 0);
  EXPECT_TRUE(json.contains("image_error"));
  for (const char* stage : {"load", "segment", "parameterize", "pack", "measure"})
    EXPECT_TRUE(json["stage_seconds"].contains(stage)) << stage;
}

// No two UV edges of the atlas cross or touch unless they share a texture vertex: no overlap
// inside a chart and none between charts (a triangle inside another without crossing edges is
// left out). Exact predicates on the coordinates as written.
int atlas_edge_crossings(const ObjAtlas& atlas) {
  std::vector<std::array<int, 2>> edges;
  for (const auto& f : atlas.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[2 * k + 1], b = f[2 * ((k + 1) % 3) + 1];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return count_segment_crossings(atlas.uvs, edges);
}

TEST_F(UnwrapCli, DefaultAtlasOfTheBunnyHasNoOverlap) {
  // The paper pipeline with its default optimizer and with the vertex-local one, which used to
  // bring chart boundaries within rounding of themselves.
  const std::string input = std::string(FEATUREATLAS_DATA_DIR) + "/bunny.obj";
  for (const char* optimizer : {"projected-newton", "parallel-newton"}) {
    SCOPED_TRACE(optimizer);
    const fs::path output = dir_ / (std::string(optimizer) + ".obj");
    const CliRun run = run_cli("unwrap " + input + " -o " + output.string() + " --quiet" + kNoImageError +
                                   " --set parameterizer.optimizer=" + optimizer,
                               dir_);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    expect_faithful_atlas(input, output);
    EXPECT_EQ(atlas_edge_crossings(read_atlas(output)), 0);
  }
}

// ceres without the scaffold barrier stalls where a chart's boundary presses against the
// scaffold: every step then flips a scaffold triangle and is rejected. Levenberg-Marquardt (GL) on
// the bunny: after 4 rounds atlas GL 0.66 with the barrier, 6182 without (and ~24000 after any
// number of rounds; projected Newton 0.32). L-BFGS (symmetric Dirichlet) on the low-poly rabbit:
// mean 4.39 with the barrier, 8.5 without, projected Newton 4.40.
TEST_F(UnwrapCli, CeresNeedsTheScaffoldBarrier) {
  auto mean = [&](const std::string& mesh, const std::string& metric, const std::string& optimizer) {
    const fs::path output = dir_ / "atlas.obj", report = dir_ / "atlas.json";
    const CliRun run = run_cli("unwrap " + std::string(FEATUREATLAS_DATA_DIR) + "/" + mesh + " -o " + output.string() +
                                   " --report " + report.string() + " --quiet" + kNoImageError +
                                   // one unfolded chart per chart: the packer slices none
                                   " --set packer.slice_aspect=0" +
                                   " --set parameterizer.metric=" + metric + " --set parameterizer.optimizer=" + optimizer,
                               dir_);
    EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    std::ifstream in(report);
    const nlohmann::json json = nlohmann::json::parse(in);
    EXPECT_EQ(json["stretch"]["flipped"], 0);
    // Each chart's account of its unfolding: the optimizer never raises the energy it starts from.
    const nlohmann::json& charts = json["parameterize_charts"];
    EXPECT_EQ(charts.size(), json["charts"].get<size_t>());
    int faces = 0;
    for (size_t c = 0; c < charts.size(); ++c) {
      EXPECT_EQ(charts[c]["chart"], c);
      EXPECT_LE(charts[c]["final_energy"].get<double>(), charts[c]["initial_energy"].get<double>());
      EXPECT_EQ(charts[c]["initializer"], "floater");
      faces += charts[c]["faces"].get<int>();
    }
    EXPECT_GE(faces, json["input"]["faces"].get<int>());  // filler faces come on top
    return json["stretch"]["metrics"][metric]["mean"].get<double>();
  };
  const char* const lm = "'{name: ceres, max_sweeps: 4}'";
  const char* const lm_pinned = "'{name: ceres, max_sweeps: 4, scaffold_weight: 0}'";
  EXPECT_LT(mean("bunny.obj", "green-lagrange", lm), 1.0);
  EXPECT_GT(mean("bunny.obj", "green-lagrange", lm_pinned), 100.0);
  const double newton = mean("rabbit_lowpoly.off", "symmetric-dirichlet", "projected-newton");
  EXPECT_LT(mean("rabbit_lowpoly.off", "symmetric-dirichlet", "ceres"), 1.05 * newton);
  EXPECT_GT(mean("rabbit_lowpoly.off", "symmetric-dirichlet", "'{name: ceres, scaffold_weight: 0}'"), 1.5 * newton);
}

TEST_F(UnwrapCli, ManyComponentsAndPolygonsWithTheDefaultConfig) {
  const fs::path dir = FEATUREATLAS_SHARED_MESHES_DIR;
  if (!fs::exists(dir)) GTEST_SKIP() << "no shared meshes";
  for (const char* name : {"soup.stl", "platonic_shelf.obj", "annulus.obj", "moebius.obj", "hourglass_ico.obj"}) {
    SCOPED_TRACE(name);
    const fs::path output = dir_ / (std::string(name) + ".obj");
    const CliRun run = run_cli("unwrap " + (dir / name).string() + " -o " + output.string() + " --quiet" + kNoImageError, dir_);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    EXPECT_TRUE(run.stderr_text.empty()) << run.stderr_text;  // --quiet
    const ObjAtlas atlas = read_atlas(output);
    for (const Vec2& t : atlas.uvs) ASSERT_TRUE(t.allFinite() && t.minCoeff() >= 0.0 && t.maxCoeff() <= 1.0);
    if (std::string(name) == "annulus.obj") expect_faithful_atlas((dir / name).string(), output);
  }
}

TEST_F(UnwrapCli, SameSeedSameAtlasForAnyThreadCount) {
  const std::string input = std::string(FEATUREATLAS_DATA_DIR) + "/bunny.obj";
  const fs::path one = dir_ / "one.obj", two = dir_ / "two.obj";
  ASSERT_EQ(run_cli("unwrap " + input + " -o " + one.string() + " --threads 1 --seed 7 --quiet" + kNoImageError +
                        " --set packer.gutter=2 --set packer.resolution=1024",
                    dir_).exit_code, 0);
  // Global option before the command, repeated --set before the input.
  ASSERT_EQ(run_cli("--threads 2 unwrap --set packer.gutter=2 --set packer.resolution=1024 " + input + " -o " +
                        two.string() + " --seed 7 --quiet" + kNoImageError,
                    dir_)
                .exit_code,
            0);
  std::ifstream a(one), b(two);
  std::stringstream text_a, text_b;
  text_a << a.rdbuf();
  text_b << b.rdbuf();
  EXPECT_EQ(text_a.str(), text_b.str());
}

TEST_F(UnwrapCli, BadInputExitsWithTwoAndOneMessage) {
  const fs::path bad = dir_ / "bad_indices.obj";
  std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n";
  const fs::path repaired = dir_ / "duplicate.obj";
  std::ofstream(repaired) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3\n";
  const std::string out = " -o " + (dir_ / "out.obj").string() + " --quiet" + kNoImageError;
  struct Case {
    std::string arguments, expected;
  };
  const std::vector<Case> cases = {
      {"unwrap " + (dir_ / "missing.obj").string() + out, (dir_ / "missing.obj").string() + ": no such file"},
      {"unwrap " + bad.string() + out, bad.string() + ": face index out of range"},
      {"unwrap " + repaired.string() + out + " --strict", "--strict"},
      {"unwrap " + repaired.string() + out + " --set segmenter.name=nope", "valid names: disk-cut"},
      {"unwrap " + repaired.string() + out + " --set packer.nonsense=1", "nonsense"},
      {"unwrap " + repaired.string() + out + " --config " + (dir_ / "none.yaml").string(), "none.yaml"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const CliRun run = run_cli(c.arguments, dir_);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(run.stderr_text.rfind("featureatlas: error: ", 0), 0u) << run.stderr_text;
    EXPECT_NE(run.stderr_text.find(c.expected), std::string::npos) << run.stderr_text;
    EXPECT_EQ(std::count(run.stderr_text.begin(), run.stderr_text.end(), '\n'), 1) << run.stderr_text;
  }
  // Without --strict the duplicate is dropped with a warning and the run succeeds.
  const CliRun run = run_cli("unwrap " + repaired.string() + " -o " + (dir_ / "out.obj").string() + kNoImageError, dir_);
  EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
  EXPECT_NE(run.stderr_text.find("warning"), std::string::npos);
  EXPECT_NE(run.stderr_text.find("duplicate"), std::string::npos);
}

TEST_F(UnwrapCli, ParameterizeProgressCountsChartsAndFaces) {
  // On a pipe (not a terminal) one line per quarter; the parameterize lines say how many charts
  // and faces are done, the last all of them.
  const std::string input = std::string(FEATUREATLAS_DATA_DIR) + "/bunny.obj";
  const CliRun run = run_cli("unwrap " + input + " -o " + (dir_ / "out.obj").string() + kNoImageError, dir_);
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  std::istringstream lines(run.stderr_text);
  std::vector<std::string> parameterize;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("featureatlas: parameterize ", 0) == 0) parameterize.push_back(line);
  ASSERT_GE(parameterize.size(), 2u) << run.stderr_text;
  EXPECT_NE(parameterize.front().find("0% (0 of "), std::string::npos) << parameterize.front();
  const std::string& last = parameterize.back();
  EXPECT_NE(last.find("100% ("), std::string::npos) << last;
  // "N of N charts": every chart done.
  const size_t open = last.find('('), of = last.find(" of ", open), charts = last.find(" charts", of);
  ASSERT_NE(charts, std::string::npos) << last;
  EXPECT_EQ(last.substr(open + 1, of - open - 1), last.substr(of + 4, charts - of - 4)) << last;
  EXPECT_NE(last.find("faces/s"), std::string::npos) << last;
}

}  // namespace
}  // namespace fa
