// End to end through `featureatlas agd`: the PLY holds the input mesh with the AGD that the library
// computes (bit for bit in binary, to 17 digits in ASCII) and the banded colours; bad input exits
// with 2 and a message naming the problem.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/agd.hpp"
#include "core/validation.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string output;
};

CliRun run_cli(const std::string& arguments) {
  const fs::path log = fs::temp_directory_path() / ("agd_cli_" + std::to_string(::getpid()) + ".txt");
  const std::string command = std::string(FEATUREATLAS_CLI) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// The vertices of a PLY written by write_ply with one scalar and colours: x y z agd r g b.
struct PlyVertices {
  std::vector<Vec3> positions;
  std::vector<double> agd;
  std::vector<std::array<int, 3>> colors;
  int faces = 0;
};

PlyVertices read_agd_ply(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line, format;
  int vertices = 0;
  PlyVertices result;
  std::vector<std::string> properties;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") words >> format;
    if (word == "element") {
      std::string what;
      int count = 0;
      words >> what >> count;
      (what == "vertex" ? vertices : result.faces) = count;
    }
    if (word == "property") {
      std::string type, name;
      words >> type >> name;
      if (type != "list") properties.push_back(type + " " + name);
    }
  }
  const std::vector<std::string> expected = {"double x",  "double y",    "double z",   "double agd",
                                             "uchar red", "uchar green", "uchar blue"};
  EXPECT_EQ(properties, expected);
  for (int v = 0; v < vertices; ++v) {
    double values[4];
    int rgb[3];
    if (format == "ascii") {
      for (double& x : values) in >> x;
      for (int& c : rgb) in >> c;
    } else {
      in.read(reinterpret_cast<char*>(values), sizeof(values));
      for (int& c : rgb) c = static_cast<std::uint8_t>(in.get());
    }
    result.positions.emplace_back(values[0], values[1], values[2]);
    result.agd.push_back(values[3]);
    result.colors.push_back({rgb[0], rgb[1], rgb[2]});
  }
  EXPECT_TRUE(in.good()) << path;
  return result;
}

const std::string kRabbit = std::string(FEATUREATLAS_DATA_DIR) + "/rabbit_lowpoly.off";

TEST(AgdCli, WritesTheLibraryAgdWithBandedColours) {
  const fs::path out = fs::temp_directory_path() / "agd_cli_rabbit.ply";
  const Mesh mesh = load_mesh(kRabbit).mesh;
  const std::vector<double> expected = average_geodesic_distance(mesh, {.sources = 32});
  for (const bool ascii : {false, true}) {
    const CliRun run = run_cli("agd " + kRabbit + " -o " + out.string() + " --sources 32" + (ascii ? " --ascii" : ""));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("above 1.4"), std::string::npos) << run.output;
    const PlyVertices ply = read_agd_ply(out);
    ASSERT_EQ(ply.agd.size(), expected.size());
    EXPECT_EQ(ply.faces, mesh.num_faces());
    for (size_t v = 0; v < expected.size(); ++v) {
      if (ascii)
        ASSERT_DOUBLE_EQ(ply.agd[v], expected[v]);
      else
        ASSERT_EQ(ply.agd[v], expected[v]);
      ASSERT_EQ(ply.positions[v], mesh.positions[v]);
    }
    // The minimum is pure red, the start of the first band.
    const size_t lowest = std::min_element(expected.begin(), expected.end()) - expected.begin();
    EXPECT_EQ(ply.colors[lowest], (std::array<int, 3>{255, 0, 0}));
  }
  fs::remove(out);
}

TEST(AgdCli, HeatBackendAndInfinityExponentRun) {
  const fs::path out = fs::temp_directory_path() / "agd_cli_rabbit_heat.ply";
  const CliRun run = run_cli("agd " + kRabbit + " -o " + out.string() + " --solver heat --n inf --sources 16");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("AGD_inf by heat"), std::string::npos) << run.output;
  fs::remove(out);
}

TEST(AgdCli, BadInputExitsWithTwoAndAMessage) {
  const fs::path out = fs::temp_directory_path() / "agd_cli_bad.ply";
  CliRun run = run_cli("agd /nonexistent/mesh.obj -o " + out.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("/nonexistent/mesh.obj"), std::string::npos) << run.output;
  run = run_cli("agd " + kRabbit + " -o " + out.string() + " --n 3");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--n must be 1, 2 or inf"), std::string::npos) << run.output;
  run = run_cli("agd " + kRabbit + " -o /nonexistent/dir/out.ply");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("/nonexistent/dir/out.ply"), std::string::npos) << run.output;
  run = run_cli("agd " + kRabbit + " -o " + out.string() + " --solver dijkstra");
  EXPECT_NE(run.exit_code, 0);
}

}  // namespace
}  // namespace fa
