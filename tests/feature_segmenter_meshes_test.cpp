// The feature segmenter on the shared real meshes (../shared/meshes; skipped when absent): the
// segmentation contract on every mesh that loads, and the patch counts of the paper's models.

#include <gtest/gtest.h>

#include <cstdlib>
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

// Meshes above this size are left to the benchmark, so the suite stays fast. (The larger shared
// meshes pass the same checks with FEATUREATLAS_ALL_SHARED_MESHES=1 in the environment; about
// 30 s more on 2 cores.)
constexpr int kMaxFaces = 21000;

struct Counts {
  int charts = 0;
  int regions = 0;
  int small_charts = 0;  //!< charts of fewer than 3 input faces
  std::string error;  //!< the TopologyError the segmenter raised, if any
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
      if (chart.num_input_faces() < FeatureSegmenterOptions{}.min_chart_faces) ++counts.small_charts;
    }
    counts.charts += static_cast<int>(segmentation.charts.size());
    counts.regions += regions;
  }
  for (int f = 0; f < mesh.num_faces(); ++f) EXPECT_EQ(seen[f], 1) << name << ", face " << f;
  return counts;
}

// Every shared mesh that loads, segmented once for both tests (checked as it is segmented).
const std::map<std::string, Counts>& segmented_shared_meshes() {
  static const std::map<std::string, Counts> segmented = [] {
    std::map<std::string, Counts> result;
    const fs::path directory(FEATUREATLAS_SHARED_MESHES_DIR);
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(directory))
      if (is_supported_mesh_extension(file_extension(entry.path().string()))) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    const bool all = std::getenv("FEATUREATLAS_ALL_SHARED_MESHES") != nullptr;
    for (const fs::path& file : files) {
      ValidatedMesh input;
      try {
        input = load_mesh(file.string());
      } catch (const InputError&) {
        continue;  // the invalid inputs of the set are the loader's tests
      }
      if (input.mesh.num_faces() > kMaxFaces && !all) continue;
      const std::string name = file.filename().string();
      SCOPED_TRACE(name);
      try {
        result[name] = segment_and_check(input.mesh, name);
        std::cout << name << ": " << input.mesh.num_faces() << " faces, " << result[name].regions
                  << " feature regions, " << result[name].charts << " charts\n";
      } catch (const TopologyError& e) {
        result[name].error = e.what();
        std::cout << name << ": " << e.what() << "\n";
      }
    }
    return result;
  }();
  return segmented;
}

TEST(FeatureSegmenterMeshes, EveryChartIsADiskOnEverySharedMesh) {
  const fs::path directory(FEATUREATLAS_SHARED_MESHES_DIR);
  if (!fs::is_directory(directory)) GTEST_SKIP() << "no shared meshes at " << directory;
  int segmented = 0;
  for (const auto& [name, counts] : segmented_shared_meshes()) {
    // Only surfaces the segmenter cannot take (it names them) may fail, never with a crash.
    if (counts.error.empty()) ++segmented;
  }
  EXPECT_GT(segmented, 40);
}

TEST(FeatureSegmenterMeshes, PaperModelsHavePatchCountsNearTableI) {
  const fs::path directory(FEATUREATLAS_SHARED_MESHES_DIR);
  if (!fs::is_directory(directory)) GTEST_SKIP() << "no shared meshes at " << directory;
  // Zhang et al. 2005, Table I: #patches of each model (their own versions of the models; the
  // dragon and the Buddha are the 20k-face ones, genus 1 and 6).
  const std::map<std::string, int> paper = {
      {"bunny.obj", 6}, {"cow.off", 29}, {"dinosaur_4k.obj", 14}, {"dragon.obj", 24}, {"buddha.obj", 28}};
  const std::map<std::string, Counts>& segmented = segmented_shared_meshes();
  for (const auto& [name, patches] : paper) {
    const auto found = segmented.find(name);
    if (found == segmented.end()) continue;
    SCOPED_TRACE(name);
    const Counts& counts = found->second;
    EXPECT_EQ(counts.error, "");
    std::cout << name << ": " << counts.regions << " feature regions, " << counts.charts << " charts (paper "
              << patches << ")\n";
    EXPECT_GE(2 * counts.charts, patches);
    EXPECT_LE(counts.charts, 2 * patches);
    // Filler trimming splits off pieces of one or two input triangles (16 of the Buddha's 40 charts
    // before they were merged back into their neighbours); each of these meshes takes them all back.
    EXPECT_EQ(counts.small_charts, 0);
  }
}

}  // namespace
}  // namespace fa
