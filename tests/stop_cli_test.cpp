// Stopping a run: SIGINT and SIGTERM end `featureatlas unwrap` within about a second with exit
// code 130 / 143, --time-limit and --memory-limit with 3 and a clear message, and none of them
// leaves an output file (or a temporary one) behind; outputs appear whole or not at all.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/atomic_file.hpp"

extern char** environ;

namespace fa {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

class StopCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("featureatlas_stop_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out");
  }
  void TearDown() override { fs::remove_all(dir_); }

  struct Run {
    int exit_code = -1;
    double seconds_after_signal = 0.0;
    std::string stderr_text;
  };

  // Runs `featureatlas arguments...` (stderr to a file); sends `signal` after `delay` seconds
  // unless it is 0.
  Run run(std::vector<std::string> arguments, int signal = 0, double delay = 0.0) {
    arguments.insert(arguments.begin(), FEATUREATLAS_CLI);
    std::vector<char*> argv;
    for (std::string& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string err = (dir_ / "stderr.txt").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    Clock::time_point sent = Clock::now();
    if (signal != 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      sent = Clock::now();
      ::kill(pid, signal);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    Run result;
    result.seconds_after_signal = std::chrono::duration<double>(Clock::now() - sent).count();
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    result.stderr_text = text.str();
    return result;
  }

  // ~2 s on one thread of this machine with the image error, ~1 s without.
  std::vector<std::string> unwrap_bunny(bool image_error = false) const {
    return {"--threads", "1", "unwrap", std::string(FEATUREATLAS_DATA_DIR) + "/bunny.obj",
            "-o", (dir_ / "out" / "atlas.obj").string(), "--report", (dir_ / "out" / "atlas.json").string(),
            "--quiet", "--set", std::string("quality.image_error.enabled=") + (image_error ? "true" : "false")};
  }

  // Nothing at all in the output folder: no atlas, no report, no temporary file.
  void expect_no_output() const {
    for (const fs::directory_entry& entry : fs::directory_iterator(dir_ / "out"))
      ADD_FAILURE() << "left behind: " << entry.path();
  }

  fs::path dir_;
};

TEST_F(StopCli, SignalsStopTheRunWithinASecondAndLeaveNoOutput) {
  // Early (loading, segmenting) and later (flattening, where a chart reports only when it is
  // done) in a run long enough not to end before the signal on a faster machine.
  struct Case {
    int signal;
    double delay;
    int exit_code;
    const char* name;
  };
  for (const Case& c : {Case{SIGINT, 0.25, 130, "SIGINT"}, Case{SIGTERM, 1.0, 143, "SIGTERM"}}) {
    SCOPED_TRACE(c.name);
    const Run stopped = run(unwrap_bunny(true), c.signal, c.delay);
    EXPECT_EQ(stopped.exit_code, c.exit_code) << stopped.stderr_text;
    EXPECT_LT(stopped.seconds_after_signal, 1.5);
    EXPECT_NE(stopped.stderr_text.find(std::string("interrupted by ") + c.name), std::string::npos) << stopped.stderr_text;
    expect_no_output();
  }
}

TEST_F(StopCli, LimitsStopTheRunWithExitCodeThree) {
  std::vector<std::string> timed = unwrap_bunny();
  timed.insert(timed.end(), {"--time-limit", "0.3"});
  const Run late = run(timed);
  EXPECT_EQ(late.exit_code, 3) << late.stderr_text;
  EXPECT_NE(late.stderr_text.find("featureatlas: error: "), std::string::npos) << late.stderr_text;
  EXPECT_NE(late.stderr_text.find("time limit of 0.3 s exceeded"), std::string::npos) << late.stderr_text;
  expect_no_output();
  std::vector<std::string> small = unwrap_bunny();
  small.insert(small.end(), {"--memory-limit", "4"});
  const Run big = run(small);
  EXPECT_EQ(big.exit_code, 3) << big.stderr_text;
  EXPECT_NE(big.stderr_text.find("memory limit of 4 MB exceeded"), std::string::npos) << big.stderr_text;
  expect_no_output();
}

TEST_F(StopCli, OutputsAppearWholeOrNotAtAll) {
  const fs::path target = dir_ / "out" / "file.txt";
  {
    AtomicOutputFile unfinished(target.string());
    std::fputs("half", unfinished.file());
  }  // never committed
  expect_no_output();
  write_file_atomically(target.string(), "old");
  {
    AtomicOutputFile replacement(target.string());
    std::fputs("new contents", replacement.file());
    std::ifstream during(target);
    std::string seen;
    std::getline(during, seen);
    EXPECT_EQ(seen, "old");  // the target is untouched until commit
    replacement.commit();
  }
  std::ifstream after(target);
  std::string seen;
  std::getline(after, seen);
  EXPECT_EQ(seen, "new contents");
  int files = 0;
  for ([[maybe_unused]] const fs::directory_entry& entry : fs::directory_iterator(dir_ / "out")) ++files;
  EXPECT_EQ(files, 1);
  // A run that is not stopped writes both outputs.
  const Run whole = run(unwrap_bunny());
  EXPECT_EQ(whole.exit_code, 0) << whole.stderr_text;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "atlas.obj"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "atlas.json"));
}

}  // namespace
}  // namespace fa
