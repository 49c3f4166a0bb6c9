// The `featureatlas reeb` command end to end: files written, counts that obey eq. 7, cuts, and
// clear errors on bad input.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/shapes_genus.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("featureatlas_reeb_command_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_obj(const Mesh& mesh, const fs::path& path) {
  std::ofstream out(path);
  out.precision(17);
  for (const Vec3& p : mesh.positions) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const Face& t : mesh.faces) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

int run(const std::string& arguments, const fs::path& log) {
  const std::string command = std::string(FEATUREATLAS_CLI) + " --quiet reeb " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ReebCommand, WritesGraphAndCutsOfADoubleTorus) {
  const fs::path dir = scratch("double_torus");
  write_obj(shapes::double_torus(5), dir / "double_torus.obj");
  ASSERT_EQ(run((dir / "double_torus.obj").string() + " -o " + (dir / "out").string() + " --cuts", dir / "log"), 0)
      << read(dir / "log");
  const nlohmann::json report = nlohmann::json::parse(read(dir / "out" / "reeb.json"));
  const nlohmann::json& counts = report["counts"];
  EXPECT_EQ(counts["minimum"], 1);
  EXPECT_EQ(counts["merging_saddle"], 2);
  EXPECT_EQ(counts["maximum"].get<int>() - counts["splitting_saddle"].get<int>() + 2 + 1, 2);
  EXPECT_EQ(report["critical_points"].size(),
            counts["minimum"].get<size_t>() + counts["maximum"].get<size_t>() +
                counts["splitting_saddle"].get<size_t>() + counts["merging_saddle"].get<size_t>());
  for (const nlohmann::json& arc : report["arcs"]) EXPECT_FALSE(arc["path"].empty());
  ASSERT_EQ(report["cuts"].size(), 2u);
  for (const nlohmann::json& cut : report["cuts"]) {
    EXPECT_GE(cut["cycle"].size(), 3u);
    EXPECT_GT(cut["length"].get<double>(), 0.0);
  }
  EXPECT_GT(report["total_cut_length_over_sqrt_area"].get<double>(), 0.0);
  const std::string ply = read(dir / "out" / "reeb_graph.ply");
  EXPECT_EQ(ply.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_NE(ply.find("element edge"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "cuts.ply"));
}

TEST(ReebCommand, BadInputExitsWithAClearError) {
  const fs::path dir = scratch("bad");
  EXPECT_EQ(run((dir / "missing.obj").string() + " -o " + (dir / "out").string(), dir / "log"), 2);
  EXPECT_NE(read(dir / "log").find("missing.obj"), std::string::npos) << read(dir / "log");
}

}  // namespace
}  // namespace fa
