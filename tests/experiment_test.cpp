#include "apps/pipeline/experiment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "apps/pipeline/builtin.hpp"
#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "tests/harness_fixtures.hpp"

namespace fa {
namespace {

using testing::ScratchDir;
using testing::write_text;

class ExperimentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    register_builtin_plugins();
    std::filesystem::create_directories(dir_ / "meshes");
    testing::write_obj_file(shapes::icosphere(1), dir_ / "meshes/ball.obj");
    testing::write_obj_file(shapes::cube(2), dir_ / "meshes/box.obj");
    testing::write_obj_file(shapes::grid(3, 3), dir_ / "meshes/sheet.obj");
  }

  //! Writes `body` after a `config:` line naming the baseline configuration; returns the path.
  std::string experiment(const std::string& body) {
    const std::string path = dir_ / "experiment.yaml";
    write_text(path, "config: " + testing::configs_dir() + "/baseline.yaml\n" + body);
    return path;
  }

  //! The message of the ConfigError that loading `body` throws ("" if none is thrown).
  std::string load_error(const std::string& body) {
    try {
      load_experiment(experiment(body));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }

  ScratchDir dir_;
};

TEST_F(ExperimentTest, GlobsAreRelativeToTheFileSortedAndFiltered) {
  const Experiment e =
      load_experiment(experiment("meshes: ['meshes/*.obj', meshes/ball.obj]\nexclude: [sheet*]\n"));
  ASSERT_EQ(e.meshes.size(), 2u);  // ball listed twice counts once; sheet excluded
  EXPECT_EQ(e.meshes[0], dir_ / "meshes/ball.obj");
  EXPECT_EQ(e.meshes[1], dir_ / "meshes/box.obj");
  EXPECT_EQ(e.name, "experiment");
  ASSERT_EQ(e.variants.size(), 1u);
  EXPECT_EQ(e.variants[0].name, "base");
  EXPECT_EQ(e.seeds, std::vector<std::uint64_t>{1});
}

TEST_F(ExperimentTest, RejectsUnknownKeysNamingTheFile) {
  const std::string top = load_error("meshes: [meshes/ball.obj]\nrepetition: 2\n");
  EXPECT_NE(top.find("experiment.yaml"), std::string::npos) << top;
  EXPECT_NE(top.find("unknown key 'repetition'"), std::string::npos) << top;
  EXPECT_NE(top.find("repetitions"), std::string::npos) << top;  // lists the valid keys

  const std::string variant =
      load_error("meshes: [meshes/ball.obj]\nvariants: [{name: a, sett: {seed: 2}}]\n");
  EXPECT_NE(variant.find("variants[0]"), std::string::npos) << variant;
  EXPECT_NE(variant.find("unknown key 'sett'"), std::string::npos) << variant;
}

TEST_F(ExperimentTest, RejectsGlobsAndPathsThatMatchNothing) {
  const std::string glob = load_error("meshes: [meshes/ball.obj, 'meshes/*.ply']\n");
  EXPECT_NE(glob.find("experiment.yaml"), std::string::npos) << glob;
  EXPECT_NE(glob.find("meshes[1]"), std::string::npos) << glob;
  EXPECT_NE(glob.find("'meshes/*.ply' matches no file"), std::string::npos) << glob;

  const std::string path = load_error("meshes: [meshes/missing.obj]\n");
  EXPECT_NE(path.find("'meshes/missing.obj'"), std::string::npos) << path;
  EXPECT_NE(path.find("is not a file"), std::string::npos) << path;
  // A name longer than the system takes is not a file either, rather than a filesystem_error
  // (found by the experiment fuzzer).
  const std::string long_name = load_error("meshes: [" + std::string(5000, 'm') + ".obj]\n");
  EXPECT_NE(long_name.find("is not a file"), std::string::npos) << long_name;

  EXPECT_NE(load_error("meshes: ['meshes/*.obj']\nexclude: ['*.obj']\n").find("drops every mesh"),
            std::string::npos);
  EXPECT_NE(load_error("seeds: [1]\n").find("'meshes' is missing"), std::string::npos);
}

TEST_F(ExperimentTest, AMissingBaseConfigurationIsAnErrorOfTheExperiment) {
  // Found by the experiment fuzzer: the message named only the missing file, not the experiment
  // that asks for it.
  const std::string path = dir_ / "experiment.yaml";
  write_text(path, "config: nowhere.yaml\nmeshes: [meshes/ball.obj]\n");
  try {
    load_experiment(path);
    FAIL() << "no error for a missing base configuration";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": 'config': ", 0), 0u) << message;
    EXPECT_NE(message.find("nowhere.yaml: no such file"), std::string::npos) << message;
  }
}

TEST_F(ExperimentTest, ValidatesEveryVariantAgainstThePlugins) {
  const std::string option = load_error(
      "meshes: [meshes/ball.obj]\nvariants: [{name: ok}, {name: typo, set: {packer.no_such_option: 3}}]\n");
  EXPECT_NE(option.find("variant 'typo'"), std::string::npos) << option;
  EXPECT_NE(option.find("unknown key 'no_such_option'"), std::string::npos) << option;

  const std::string plugin =
      load_error("meshes: [meshes/ball.obj]\nset: {segmenter.name: no-such-segmenter}\n");
  EXPECT_NE(plugin.find("unknown segmenter 'no-such-segmenter'"), std::string::npos) << plugin;

  const std::string twice = load_error("meshes: [meshes/ball.obj]\nvariants: [{name: a}, {name: a}]\n");
  EXPECT_NE(twice.find("two variants are named 'a'"), std::string::npos) << twice;
}

TEST_F(ExperimentTest, SweepsExpandToOneVariantPerCombination) {
  const Experiment e =
      load_experiment(experiment("meshes: [meshes/ball.obj]\nvariants:\n  - {name: plain}\n  - sweep: "
                                 "{packer.gutter: [3, 4], packer.resolution: [256, 512]}\n"));
  std::vector<std::string> names;
  for (const ExperimentVariant& v : e.variants) names.push_back(v.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{
                "plain", "packer.gutter=3,packer.resolution=256", "packer.gutter=3,packer.resolution=512",
                "packer.gutter=4,packer.resolution=256", "packer.gutter=4,packer.resolution=512"}));
  ASSERT_EQ(e.variants[3].overrides.size(), 2u);
  EXPECT_EQ(e.variants[3].overrides[0].first, "packer.gutter");
  const YAML::Node config = run_config(e, expand_runs(e)[3]);
  EXPECT_EQ(config["packer"]["gutter"].as<int>(), 4);
  EXPECT_EQ(config["packer"]["resolution"].as<int>(), 256);
  EXPECT_NE(load_error("meshes: [meshes/ball.obj]\nset: {seed: 3}\n").find("'seeds'"), std::string::npos);
}

TEST_F(ExperimentTest, RunsCoverEveryCombinationWithStableUniqueIds) {
  const Experiment e = load_experiment(experiment(
      "meshes: ['meshes/*.obj']\nvariants: [{name: a}, {name: b}]\nseeds: [7, 8]\nrepetitions: 2\n"));
  const std::vector<ExperimentRun> runs = expand_runs(e);
  ASSERT_EQ(runs.size(), 3u * 2 * 2 * 2);
  std::set<std::string> ids;
  for (size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(runs[k].index, static_cast<int>(k));
    ids.insert(runs[k].id);
  }
  EXPECT_EQ(ids.size(), runs.size());
  EXPECT_EQ(runs[0].id, "meshes/ball.obj|a|seed=7|rep=0");
  EXPECT_EQ(runs.back().id, "meshes/sheet.obj|b|seed=8|rep=1");
  EXPECT_EQ(run_config(e, runs.back())["seed"].as<std::uint64_t>(), 8u);
}

TEST_F(ExperimentTest, ShardsPartitionTheRunsWithoutOverlapOrLoss) {
  const Experiment e =
      load_experiment(experiment("meshes: ['meshes/*.obj']\nseeds: [1, 2, 3]\nrepetitions: 2\n"));
  const std::vector<ExperimentRun> runs = expand_runs(e);  // 18 runs
  for (int count = 1; count <= 7; ++count) {
    std::vector<int> seen(runs.size(), 0);
    size_t smallest = runs.size(), largest = 0;
    for (int shard = 0; shard < count; ++shard) {
      const std::vector<ExperimentRun> part = select_shard(runs, shard, count);
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
      for (const ExperimentRun& run : part) ++seen[static_cast<size_t>(run.index)];
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; })) << count << " shards";
    EXPECT_LE(largest - smallest, 1u);
  }
  EXPECT_THROW(select_shard(runs, 2, 2), ConfigError);
  EXPECT_THROW(select_shard(runs, 0, 0), ConfigError);
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

// The shipped experiments name the shared meshes and real plug-in keys: each must load (its
// variants validated against the plug-ins) and expand to the runs the paper's tables need.
TEST(ShippedExperiments, LoadAndValidateEveryVariant) {
  if (!std::filesystem::exists(FEATUREATLAS_SHARED_MESHES_DIR)) GTEST_SKIP() << "no shared meshes";
  register_builtin_plugins();
  const Experiment table1 = load_experiment(testing::configs_dir() + "/table1.yaml");
  EXPECT_GE(table1.meshes.size(), 60u);
  EXPECT_EQ(table1.layout, "table1");
  const Experiment table2 = load_experiment(testing::configs_dir() + "/table2.yaml");
  ASSERT_EQ(table2.variants.size(), 2u);
  EXPECT_EQ(table2.variants[0].name, "sander");
  EXPECT_EQ(table2.variants[1].name, "green-lagrange");
  const Experiment ablations = load_experiment(testing::configs_dir() + "/ablations.yaml");
  EXPECT_EQ(ablations.meshes.size(), 6u);
  EXPECT_EQ(ablations.variants.size(), 1u + 4 + 3 + 1 + 1 + 3);
  const Experiment optimizers = load_experiment(testing::configs_dir() + "/optimizers.yaml");
  EXPECT_EQ(optimizers.meshes.size(), table1.meshes.size());
  ASSERT_EQ(optimizers.variants.size(), 5u);
  EXPECT_EQ(optimizers.variants[0].name, "floater");
}

}  // namespace
}  // namespace fa
