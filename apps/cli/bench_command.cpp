// `featureatlas bench EXPERIMENT.yaml [--out results.jsonl] [--shard i/n] [--resume] [--timeout S]
//                                    [--memory-limit MB]`:
// runs every (mesh, variant, seed, repetition) of an experiment, each in a child process, and
// appends one JSON line per run with the run's report, its status, wall time and peak memory.
// A failed, crashed or timed-out run is recorded as such and the suite goes on. The child gets the
// timeout and the memory limit as its --time-limit and --memory-limit, so that it stops by itself
// (exit 3, no partial output); the parent kills it only if it is still there a few seconds later.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <set>
#include <sstream>

#include "apps/cli/child_process.hpp"
#include "apps/cli/command.hpp"
#include "apps/pipeline/experiment.hpp"
#include "apps/pipeline/results_file.hpp"
#include "core/errors.hpp"

namespace fa::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct BenchArguments {
  std::string experiment;
  std::string out;
  std::string shard;    //!< "i/n"
  std::string match;    //!< regex on the mesh file name
  double timeout = -1;  //!< < 0: the experiment's `timeout`
  double memory_limit_mb = 0;  //!< per run; 0: none
  bool resume = false;
  bool retry_failed = false;
  bool overwrite = false;
  bool list = false;
};

std::pair<int, int> parse_shard(const std::string& text) {
  int shard = 0, count = 0;
  char slash = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> shard >> slash >> count) || slash != '/' || (in >> rest))
    throw ConfigError("--shard '" + text + "': expected i/n, e.g. 0/4");
  if (count < 1 || shard < 0 || shard >= count)
    throw ConfigError("--shard '" + text + "': expected 0 <= i < n");
  return {shard, count};
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string host_name() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

//! The end of a child's stderr: where its error message is.
std::string tail(std::string text, size_t max_chars) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.size() <= max_chars ? text : "..." + text.substr(text.size() - max_chars);
}

//! Progress over runs on stderr: a live bar on a terminal, one line per finished run otherwise.
class RunProgress {
 public:
  RunProgress(size_t total, bool quiet) : total_(total), quiet_(quiet), live_(isatty(STDERR_FILENO)) {}

  void start(const std::string& id) {
    if (quiet_ || !live_) return;
    draw(id);
  }

  void finish(const std::string& id, const std::string& status, double seconds) {
    ++done_;
    if (status == "ok") ++ok_;
    if (quiet_) return;
    if (live_) {
      draw(id + " " + status);
      if (done_ == total_) std::cerr << "\n";
    } else {
      char elapsed[32];
      std::snprintf(elapsed, sizeof elapsed, "%.2f s", seconds);
      std::cerr << "bench: [" << done_ << "/" << total_ << "] " << status << " " << id << " (" << elapsed
                << ")\n";
    }
  }

  size_t ok() const { return ok_; }
  size_t done() const { return done_; }

 private:
  void draw(const std::string& label) {
    constexpr int width = 30;
    const int filled = total_ == 0 ? width : static_cast<int>(width * done_ / total_);
    std::cerr << "\r\033[K[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done_
              << "/" << total_ << " ok " << ok_ << "  " << label.substr(0, 60) << std::flush;
  }

  size_t total_, done_ = 0, ok_ = 0;
  bool quiet_, live_;
};

//! The run ids already in `path`; rewrites it without a cut-off last line and, when
//! `keep_only_ok`, without the failed runs (so they run again).
std::set<std::string> resume_from(const std::string& path, bool keep_only_ok) {
  std::set<std::string> done;
  if (!fs::exists(path)) return done;
  ResultsFile file = read_results(path, /*allow_truncated_end=*/true);
  std::vector<json> kept;
  for (json& record : file.records) {
    if (keep_only_ok && record.value("status", "") != "ok") continue;
    done.insert(record["run"].get<std::string>());
    kept.push_back(std::move(record));
  }
  if (file.truncated_last_line || kept.size() != file.records.size()) {
    std::ofstream out(path, std::ios::trunc);
    for (const json& record : kept) out << record.dump() << "\n";
    if (!out) throw InputError(path + ": cannot rewrite the results file");
  }
  return done;
}

//! A child past its --time-limit ends itself within about a second (run_guard.hpp); this is how
//! much longer the parent waits before it kills one that did not.
constexpr double kKillMarginSeconds = 5.0;

json run_record(const Experiment& experiment, const ExperimentRun& run, double timeout, double memory_limit_mb,
                const fs::path& scratch) {
  json record = run_description(experiment, run);
  record["started"] = utc_now();
  record["host"] = host_name();

  const std::string report_path = (scratch / "report.json").string();
  const std::string stdout_path = (scratch / "stdout.txt").string();
  const std::string stderr_path = (scratch / "stderr.txt").string();
  fs::remove(report_path);
  std::vector<std::string> argv{current_executable(), "--quiet"};
  if (global_options().threads > 0) {
    argv.push_back("--threads");
    argv.push_back(std::to_string(global_options().threads));
  }
  for (const std::string& arg : {std::string("run-one"), fs::absolute(experiment.path).string(), run.id,
                                 std::string("--out"), report_path, std::string("--time-limit"),
                                 std::to_string(timeout), std::string("--memory-limit"),
                                 std::to_string(memory_limit_mb)})
    argv.push_back(arg);
  const ChildOutcome outcome =
      run_child(argv, timeout > 0 ? timeout + kKillMarginSeconds : 0.0, stdout_path, stderr_path);

  record["wall_seconds"] = outcome.wall_seconds;
  record["peak_memory_mb"] = outcome.peak_memory_mb;
  record["timeout_seconds"] = timeout;
  const std::string child_stderr = tail(file_text(stderr_path), 2000);
  // Exit code 3: the child stopped itself at a limit; its message says which.
  const bool time_limit = outcome.status == ChildOutcome::Status::Exited && outcome.exit_code == 3 &&
                          child_stderr.find("time limit") != std::string::npos;
  if (outcome.status == ChildOutcome::Status::TimedOut) {
    record["status"] = "timeout";
    record["error"] = "killed after " + std::to_string(timeout + kKillMarginSeconds) + " s";
  } else if (time_limit) {
    record["status"] = "timeout";
    record["exit_code"] = outcome.exit_code;
    record["error"] = child_stderr;
  } else if (outcome.status == ChildOutcome::Status::Signaled) {
    record["status"] = "failed";
    record["error"] = "killed by signal " + std::to_string(outcome.signal) + " (" +
                      strsignal(outcome.signal) + ")" + (child_stderr.empty() ? "" : ": " + child_stderr);
  } else if (outcome.exit_code != 0) {
    record["status"] = "failed";
    record["exit_code"] = outcome.exit_code;
    record["error"] = child_stderr.empty() ? "exit code " + std::to_string(outcome.exit_code) : child_stderr;
  } else {
    const json report = json::parse(file_text(report_path), nullptr, /*allow_exceptions=*/false);
    if (report.is_discarded() || !report.contains("report")) {
      record["status"] = "failed";
      record["error"] = "the run exited normally but wrote no report";
    } else {
      record["status"] = "ok";
      record["report"] = report["report"];
      if (!child_stderr.empty()) record["warnings"] = child_stderr;
    }
  }
  return record;
}

void bench(const BenchArguments& arguments) {
  const Experiment experiment = load_experiment(arguments.experiment);
  std::vector<ExperimentRun> runs = expand_runs(experiment);
  if (!arguments.match.empty()) {
    std::regex pattern;
    try {
      pattern = std::regex(arguments.match);
    } catch (const std::regex_error&) {
      throw ConfigError("--match '" + arguments.match + "': not a regular expression");
    }
    std::erase_if(runs, [&](const ExperimentRun& run) {
      return !std::regex_search(fs::path(run.mesh).filename().string(), pattern);
    });
  }
  if (!arguments.shard.empty()) {
    const auto [shard, count] = parse_shard(arguments.shard);
    runs = select_shard(runs, shard, count);
  }
  if (arguments.list) {
    for (const ExperimentRun& run : runs) std::cout << run.index << "\t" << run.id << "\n";
    return;
  }

  const std::string out = arguments.out.empty() ? experiment.name + ".jsonl" : arguments.out;
  if (fs::exists(out) && !arguments.resume && !arguments.overwrite)
    throw ConfigError(out + ": exists; pass --resume to continue it or --overwrite to start over");
  std::set<std::string> done;
  if (arguments.resume) done = resume_from(out, arguments.retry_failed);
  std::erase_if(runs, [&](const ExperimentRun& run) { return done.count(run.id) > 0; });

  if (!fs::path(out).parent_path().empty()) fs::create_directories(fs::path(out).parent_path());
  std::ofstream results(out, arguments.resume ? std::ios::app : std::ios::trunc);
  if (!results) throw InputError(out + ": cannot open for writing");

  std::string scratch_template = (fs::temp_directory_path() / "featureatlas-bench-XXXXXX").string();
  if (!mkdtemp(scratch_template.data()))
    throw InputError("cannot create a scratch folder in " + fs::temp_directory_path().string());
  const fs::path scratch(scratch_template);

  const double timeout = arguments.timeout >= 0 ? arguments.timeout : experiment.timeout_seconds;
  RunProgress progress(runs.size(), global_options().quiet);
  for (const ExperimentRun& run : runs) {
    progress.start(run.id);
    const json record = run_record(experiment, run, timeout, arguments.memory_limit_mb, scratch);
    // One flushed line per run: an interrupted suite loses at most the run in flight.
    results << record.dump() << "\n" << std::flush;
    if (!results) throw InputError(out + ": write failed");
    progress.finish(run.id, record["status"].get<std::string>(), record["wall_seconds"].get<double>());
  }
  fs::remove_all(scratch);
  if (!global_options().quiet)
    std::cerr << "bench: " << progress.done() << " runs, " << progress.ok() << " ok, "
              << progress.done() - progress.ok() << " failed or timed out"
              << (done.empty() ? "" : ", " + std::to_string(done.size()) + " already done") << "; results in "
              << out << "\n";
}

const CommandRegistrar registrar([](CLI::App& program) {
  auto arguments = std::make_shared<BenchArguments>();
  Command command;
  command.app = program.add_subcommand(
      "bench", "Run an experiment suite (meshes x variants x seeds x repetitions), one JSON line per run");
  CLI::App& app = *command.app;
  app.add_option("experiment", arguments->experiment, "experiment YAML file (see configs/table1.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", arguments->out, "results file (JSON Lines); default: <experiment name>.jsonl");
  app.add_option("--shard", arguments->shard, "run only shard i of n (0-based): runs k with k mod n = i");
  app.add_option("--timeout", arguments->timeout,
                 "seconds per run before it stops (exit 3, recorded as timeout; 0: none); default: "
                 "the experiment's 'timeout'")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--memory-limit", arguments->memory_limit_mb,
                 "resident memory per run in MB past which it stops (exit 3, recorded as failed; 0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--match", arguments->match, "only meshes whose file name matches this regular expression");
  app.add_flag("--resume", arguments->resume, "skip the runs already in the results file and append");
  app.add_flag("--retry-failed", arguments->retry_failed,
               "with --resume: run failed and timed-out runs again");
  app.add_flag("--overwrite", arguments->overwrite, "start the results file over");
  app.add_flag("--list", arguments->list, "print the runs (index and id) instead of running them");
  command.run = [arguments] {
    if (arguments->retry_failed && !arguments->resume) throw ConfigError("--retry-failed needs --resume");
    bench(*arguments);
  };
  return command;
});

}  // namespace
}  // namespace fa::cli
