// `featureatlas bench` end to end, through the binary: runs in child processes, failures and
// timeouts recorded, shards that partition the suite, --resume.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/shapes.hpp"
#include "tests/harness_fixtures.hpp"

namespace fa {
namespace {

using nlohmann::json;
using testing::read_jsonl;
using testing::read_text;
using testing::run_cli;
using testing::write_text;

std::vector<std::string> ids_of(const std::vector<json>& records) {
  std::vector<std::string> ids;
  for (const json& r : records) ids.push_back(r.at("run").get<std::string>());
  return ids;
}

//! The ids printed by `bench --list`, in order.
std::vector<std::string> listed(const std::string& output) {
  std::vector<std::string> ids;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (const size_t tab = line.find('\t'); tab != std::string::npos) ids.push_back(line.substr(tab + 1));
  return ids;
}

class BenchCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::write_obj_file(shapes::icosphere(1), dir_ / "ball.obj");
    testing::write_obj_file(shapes::cube(2), dir_ / "box.obj");
    write_suite("suite.yaml", "meshes: [ball.obj, box.obj]\n");
  }

  void write_suite(const std::string& name, const std::string& meshes) {
    write_text(dir_ / name, "config: " + testing::configs_dir() + "/baseline.yaml\n" + meshes +
                                "set: {packer: grid, quality.image_error.enabled: false}\n"
                                "variants:\n"
                                "  - {name: gutter1, set: {packer.gutter: 1}}\n"
                                "  - {name: gutter4, set: {packer.gutter: 4}}\n");
  }

  testing::ScratchDir dir_;
};

TEST_F(BenchCommandTest, TwoMeshTwoVariantSuiteRunsEndToEnd) {
  const testing::CliResult result = run_cli("--quiet bench suite.yaml --out results.jsonl", dir_.path());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::vector<json> records = read_jsonl(dir_ / "results.jsonl");
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(ids_of(records), listed(run_cli("bench suite.yaml --list", dir_.path()).output));
  std::set<std::pair<std::string, std::string>> cells;
  for (const json& r : records) {
    EXPECT_EQ(r.at("status"), "ok") << r.dump();
    EXPECT_EQ(r.at("experiment"), "suite");
    EXPECT_GT(r.at("wall_seconds").get<double>(), 0.0);
    EXPECT_GT(r.at("peak_memory_mb").get<double>(), 1.0);  // the child's own resident set
    ASSERT_TRUE(r.contains("report")) << r.dump();
    EXPECT_GE(r["report"].at("charts").get<int>(), 1) << r.dump();
    cells.insert({r.at("model").get<std::string>(), r.at("variant").get<std::string>()});
  }
  EXPECT_EQ(cells.size(), 4u);
  EXPECT_EQ(records[1].at("overrides"), json({{"packer.gutter", 4}}));

  const testing::CliResult table = run_cli("table results.jsonl --format csv", dir_.path());
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("ball,gutter1,featureatlas,80,"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("box,gutter4,featureatlas,48,"), std::string::npos) << table.output;
}

TEST_F(BenchCommandTest, FailedAndTimedOutRunsAreRecordedAndTheSuiteGoesOn) {
  write_text(dir_ / "broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n");
  write_suite("with_broken.yaml", "meshes: [ball.obj, broken.obj, box.obj]\n");
  const testing::CliResult result = run_cli("--quiet bench with_broken.yaml --out r.jsonl", dir_.path());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::vector<json> records = read_jsonl(dir_ / "r.jsonl");
  ASSERT_EQ(records.size(), 6u);
  for (const json& r : records) {
    if (r.at("model") == "broken") {
      EXPECT_EQ(r.at("status"), "failed");
      EXPECT_EQ(r.at("exit_code"), 2);
      EXPECT_NE(r.at("error").get<std::string>().find("broken.obj"), std::string::npos) << r.dump();
    } else {
      EXPECT_EQ(r.at("status"), "ok") << r.dump();
    }
  }

  // A mesh big enough that its run cannot finish in 50 ms stops at its --time-limit by itself
  // (exit 3, within a second; the parent would kill it only 5 s past the timeout) and is recorded.
  testing::write_obj_file(shapes::icosphere(6), dir_ / "large.obj");
  write_suite("slow.yaml", "meshes: [large.obj]\n");
  const testing::CliResult slow =
      run_cli("--quiet bench slow.yaml --out slow.jsonl --timeout 0.05", dir_.path());
  ASSERT_EQ(slow.exit_code, 0) << slow.output;
  const std::vector<json> timed_out = read_jsonl(dir_ / "slow.jsonl");
  ASSERT_EQ(timed_out.size(), 2u);
  for (const json& r : timed_out) {
    EXPECT_EQ(r.at("status"), "timeout") << r.dump();
    EXPECT_EQ(r.value("exit_code", -1), 3) << r.dump();
    EXPECT_NE(r.at("error").get<std::string>().find("time limit of 0.05 s exceeded"), std::string::npos) << r.dump();
    EXPECT_LT(r.at("wall_seconds").get<double>(), 5.0);
    EXPECT_FALSE(r.contains("report"));
  }

  // --memory-limit reaches every run the same way: 1 MB is less than any process holds (the large
  // mesh, so that the run is still going at the limit's first check).
  const testing::CliResult small =
      run_cli("--quiet bench slow.yaml --out small.jsonl --timeout 0 --memory-limit 1", dir_.path());
  ASSERT_EQ(small.exit_code, 0) << small.output;
  const std::vector<json> over_memory = read_jsonl(dir_ / "small.jsonl");
  ASSERT_EQ(over_memory.size(), 2u);
  for (const json& r : over_memory) {
    EXPECT_EQ(r.at("status"), "failed") << r.dump();
    EXPECT_EQ(r.value("exit_code", -1), 3) << r.dump();
    EXPECT_NE(r.at("error").get<std::string>().find("memory limit of 1 MB exceeded"), std::string::npos) << r.dump();
  }
}

TEST_F(BenchCommandTest, ShardsPartitionTheSuite) {
  const std::vector<std::string> all = listed(run_cli("bench suite.yaml --list", dir_.path()).output);
  ASSERT_EQ(all.size(), 4u);
  for (int count : {1, 2, 3, 5}) {
    std::multiset<std::string> union_of_shards;
    for (int shard = 0; shard < count; ++shard) {
      const std::string args =
          "bench suite.yaml --list --shard " + std::to_string(shard) + "/" + std::to_string(count);
      for (const std::string& id : listed(run_cli(args, dir_.path()).output)) union_of_shards.insert(id);
    }
    EXPECT_EQ(union_of_shards, std::multiset<std::string>(all.begin(), all.end())) << count << " shards";
  }
  EXPECT_EQ(run_cli("bench suite.yaml --list --shard 2/2", dir_.path()).exit_code, 2);
  EXPECT_EQ(run_cli("bench suite.yaml --list --shard 1", dir_.path()).exit_code, 2);
}

TEST_F(BenchCommandTest, ResumeSkipsFinishedRuns) {
  ASSERT_EQ(run_cli("--quiet bench suite.yaml --out r.jsonl --shard 1/2", dir_.path()).exit_code, 0);
  const std::vector<std::string> shard1 =
      listed(run_cli("bench suite.yaml --list --shard 1/2", dir_.path()).output);
  EXPECT_EQ(ids_of(read_jsonl(dir_ / "r.jsonl")), shard1);
  const std::string first_part = read_text(dir_ / "r.jsonl");

  const testing::CliResult again = run_cli("--quiet bench suite.yaml --out r.jsonl", dir_.path());
  EXPECT_EQ(again.exit_code, 2) << "an existing results file was overwritten without --resume";
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;

  // An interrupted write leaves half a line: resume drops it and runs that run again.
  write_text(dir_ / "r.jsonl", first_part + "{\"run\": \"box.obj|gutt");
  const testing::CliResult resumed = run_cli("bench suite.yaml --out r.jsonl --resume", dir_.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("2 runs, 2 ok"), std::string::npos) << resumed.output;
  const std::string full = read_text(dir_ / "r.jsonl");
  EXPECT_EQ(full.substr(0, first_part.size()), first_part);  // finished runs untouched
  std::vector<std::string> ids = ids_of(read_jsonl(dir_ / "r.jsonl"));
  std::vector<std::string> all = listed(run_cli("bench suite.yaml --list", dir_.path()).output);
  std::sort(ids.begin(), ids.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(ids, all);  // every run exactly once

  const testing::CliResult nothing_left = run_cli("bench suite.yaml --out r.jsonl --resume", dir_.path());
  ASSERT_EQ(nothing_left.exit_code, 0) << nothing_left.output;
  EXPECT_NE(nothing_left.output.find("0 runs"), std::string::npos) << nothing_left.output;
  EXPECT_EQ(read_text(dir_ / "r.jsonl"), full);
}

}  // namespace
}  // namespace fa
