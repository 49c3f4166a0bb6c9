#pragma once
// Runs one job of a suite in a child process, so that a crash or a hang cannot take the suite
// down, a timeout can kill it, and its peak memory is its own.

#include <string>
#include <vector>

namespace fa::cli {

struct ChildOutcome {
  enum class Status { Exited, Signaled, TimedOut };
  Status status = Status::Exited;
  int exit_code = 0;          //!< for Exited
  int signal = 0;             //!< for Signaled
  double wall_seconds = 0;    //!< from fork to exit
  double peak_memory_mb = 0;  //!< the child's maximum resident set size (getrusage ru_maxrss)
};

//! Starts `argv` (argv[0] is the program path) with stdout and stderr redirected to the given
//! files, waits for it, and kills it (SIGKILL) once `timeout_seconds` have passed (0: no limit).
//! \throw std::runtime_error when the process cannot be started.
ChildOutcome run_child(const std::vector<std::string>& argv, double timeout_seconds,
                       const std::string& stdout_path, const std::string& stderr_path);

//! The path of the running executable (/proc/self/exe).
std::string current_executable();

}  // namespace fa::cli
