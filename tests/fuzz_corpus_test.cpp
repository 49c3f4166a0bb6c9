// The fuzzers' committed corpus (bench/fuzz/corpus: the seeds and every input that once failed)
// replayed through the fuzz targets' own bodies in the normal build, so that a fixed crash stays
// fixed even where libFuzzer is not built. A broken promise aborts the process (fuzz_targets.hpp),
// an escaping exception fails the test.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "bench/fuzz/fuzz_targets.hpp"

namespace {

namespace fs = std::filesystem;

// Replays every file of corpus/<folder> through `target`; returns how many there were.
size_t replay(const std::string& folder, const std::function<void(std::string_view)>& target) {
  const fs::path dir = fs::path(FEATUREATLAS_SOURCE_DIR) / "bench/fuzz/corpus" / folder;
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NO_THROW(target(bytes));
  }
  return files.size();
}

TEST(FuzzCorpus, MeshReadersHandleEveryInput) {
  for (const char* format : {"obj", "off", "ply", "stl", "gltf", "glb"})
    EXPECT_GE(replay(format, [&](std::string_view bytes) { fa::fuzz::mesh_reader(format, bytes); }), 5u) << format;
}

TEST(FuzzCorpus, ConfigurationLoaderHandlesEveryInput) {
  EXPECT_GE(replay("configuration", fa::fuzz::configuration), 3u);
}

TEST(FuzzCorpus, ExperimentLoaderHandlesEveryInput) {
  EXPECT_GE(replay("experiment", fa::fuzz::experiment), 3u);
}

TEST(FuzzCorpus, TinyMeshesUnwrapOrFailClearly) {
  EXPECT_GE(replay("unwrap_tiny", fa::fuzz::unwrap_tiny), 10u);
}

}  // namespace
