#pragma once
// Stopping a run cleanly: SIGINT and SIGTERM, and the limits --time-limit and --memory-limit.
// A watcher thread notices a signal or a limit within ~20 ms and asks the run to stop; the run's
// progress callback then throws CancelledError at its next report (check()), and the command
// turns that into its exit (stopped()). A stage that reports rarely (one large chart being
// optimized) is not waited for: after a grace period the watcher removes the outputs not yet
// complete (atomic_file.hpp) and ends the process itself with the same message and exit code.
// Either way the run ends within about a second and leaves no partial output.

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace fa::cli {

struct RunLimits {
  double time_limit_seconds = 0.0;  //!< wall time from the guard's start; 0: no limit
  double memory_limit_mb = 0.0;     //!< resident set size of the process, MiB; 0: no limit
  //! How long a requested stop waits for the run to stop by itself before the watcher ends the
  //! process (seconds).
  double grace_seconds = 0.5;
};

class RunGuard {
 public:
  //! Installs the signal handlers and starts the watcher; `input` names the run in messages.
  RunGuard(const RunLimits& limits, std::string input);
  //! Stops the watcher and restores the previous signal handlers.
  ~RunGuard();
  RunGuard(const RunGuard&) = delete;
  RunGuard& operator=(const RunGuard&) = delete;

  //! Called from the progress callback (any thread): remembers the stage and throws
  //! CancelledError once a stop was asked for.
  void check(std::string_view stage);
  //! True once a stop was asked for.
  bool stopping() const { return reason_.load() != Reason::none; }
  //! After a CancelledError: ends the run the way its reason says — throws ResourceLimitError
  //! for a limit (exit 3), or prints the interruption and exits with 128 + the signal number.
  [[noreturn]] void stopped();

 private:
  enum class Reason { none, signal, time, memory };
  void watch();
  std::string message() const;
  [[noreturn]] void exit_now();

  RunLimits limits_;
  std::string input_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<Reason> reason_{Reason::none};
  std::atomic<int> signal_{0};
  std::atomic<bool> finished_{false};
  std::mutex exit_mutex_;  // whoever holds it ends the run: the watcher (_exit) or stopped()
  double peak_mb_ = 0.0;
  mutable std::mutex stage_mutex_;
  std::string stage_ = "start";
  std::thread watcher_;
};

}  // namespace fa::cli
