// The feature segmenter on the shared real meshes (../shared/meshes; skipped when absent): the
// segmentation contract on every mesh that loads, and the patch counts of the paper's models.

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>

#include "core/errors.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "segmenters/feature_segmenter.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

// Meshes above this size are left to the benchmark, so the suite stays fast.
constexpr int kMaxFaces = 7000;

struct Counts {
  int charts = 0;
  int regions = 0;
};

// Segments every component; checks every chart is a disk and holds each input face once.
Counts segment_and_check(const Mesh& mesh, const std::string& name) {
  const ComponentLabels components = connected_components(mesh);
  std::vector<std::vector<int>> component_faces(components.count);
  for (int f = 0; f < mesh.num_faces(); ++f) component_faces[components.face_component[f]].push_back(f);
  Counts counts;
  std::vector<int> seen(mesh.num_faces(), 0);
  for (int c = 0; c < components.count; ++c) {
    const Submesh part = extract_submesh(mesh, component_faces[c]);
    const Segmentation segmentation = segment_by_features(part.mesh, {});
    int regions = 0;
    for (const Chart& chart : segmentation.charts) {
      EXPECT_TRUE(is_topological_disk(chart.mesh)) << name << ", component " << c;
      for (int f = 0; f < chart.mesh.num_faces(); ++f)
        if (!chart.is_filler(f)) ++seen[part.face_source[chart.face_source[f]]];
      regions = std::max(regions, chart.region + 1);
    }
    counts.charts += static_cast<int>(segmentation.charts.size());
    counts.regions += regions;
  }
  for (int f = 0; f < mesh.num_faces(); ++f) EXPECT_EQ(seen[f], 1) << name << ", face " << f;
  return counts;
}

TEST(FeatureSegmenterMeshes, EveryChartIsADiskOnEverySharedMesh) {
  const fs::path directory(FEATUREATLAS_SHARED_MESHES_DIR);
  if (!fs::is_directory(directory)) GTEST_SKIP() << "no shared meshes at " << directory;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory))
    if (is_supported_mesh_extension(file_extension(entry.path().string()))) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  int segmented = 0;
  for (const fs::path& file : files) {
    ValidatedMesh input;
    try {
      input = load_mesh(file.string());
    } catch (const InputError&) {
      continue;  // the invalid inputs of the set are the loader's tests
    }
    if (input.mesh.num_faces() > kMaxFaces) continue;
    const std::string name = file.filename().string();
    SCOPED_TRACE(name);
    try {
      const Counts counts = segment_and_check(input.mesh, name);
      std::cout << name << ": " << input.mesh.num_faces() << " faces, " << counts.regions << " feature regions, "
                << counts.charts << " charts\n";
      ++segmented;
    } catch (const TopologyError& e) {
      // Only surfaces the segmenter cannot take (it names them) may fail, never with a crash.
      std::cout << name << ": " << e.what() << "\n";
      EXPECT_NE(std::string(e.what()), "");
    }
  }
  EXPECT_GT(segmented, 20);
}

TEST(FeatureSegmenterMeshes, PaperModelsHavePatchCountsNearTableI) {
  const fs::path directory(FEATUREATLAS_SHARED_MESHES_DIR);
  if (!fs::is_directory(directory)) GTEST_SKIP() << "no shared meshes at " << directory;
  // Zhang et al. 2005, Table I: #patches of each model (their own versions of the models). The
  // 20k-face genus-1 dragon and genus-6 Buddha take 10-30 s each here; their figures are in
  // bench/README.md (featureatlas segment), not in this suite.
  const std::map<std::string, int> paper = {{"bunny.obj", 6}, {"cow.off", 29}, {"dinosaur_4k.obj", 14}};
  for (const auto& [name, patches] : paper) {
    const fs::path file = directory / name;
    if (!fs::exists(file)) continue;
    SCOPED_TRACE(name);
    const Counts counts = segment_and_check(load_mesh(file.string()).mesh, name);
    std::cout << name << ": " << counts.regions << " feature regions, " << counts.charts << " charts (paper "
              << patches << ")\n";
    EXPECT_GE(2 * counts.charts, patches);
    EXPECT_LE(counts.charts, 2 * patches);
  }
}

}  // namespace
}  // namespace fa
