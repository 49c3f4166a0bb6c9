#pragma once
// Shared by the experiment-harness tests: scratch folders with small meshes and experiment files,
// and running the featureatlas binary (FEATUREATLAS_CLI) as a user would.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace fa::testing {

//! A fresh folder under the system's temporary directory, removed with the object.
class ScratchDir {
 public:
  ScratchDir() {
    std::string name = (std::filesystem::temp_directory_path() / "fa-harness-test-XXXXXX").string();
    path_ = mkdtemp(name.data());
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_obj_file(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path);
  for (const Vec3& p : mesh.positions) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const Face& f : mesh.faces) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  ASSERT_TRUE(out.good()) << path;
}

//! The repository's configs/ folder (data/ is its sibling).
inline std::string configs_dir() {
  return (std::filesystem::path(FEATUREATLAS_DATA_DIR).parent_path() / "configs").string();
}

struct CliResult {
  int exit_code = -1;
  std::string output;  //!< stdout and stderr together
};

//! Runs `featureatlas ARGS` through the shell, in `directory`.
inline CliResult run_cli(const std::string& args, const std::string& directory = ".") {
  const std::string command =
      "cd '" + directory + "' && '" + std::string(FEATUREATLAS_CLI) + "' " + args + " 2>&1";
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline std::vector<nlohmann::json> read_jsonl(const std::string& path) {
  std::vector<nlohmann::json> records;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) records.push_back(nlohmann::json::parse(line));
  return records;
}

}  // namespace fa::testing
