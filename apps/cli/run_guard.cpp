#include "apps/cli/run_guard.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <sstream>

#include "apps/pipeline/memory_budget.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace fa::cli {
namespace {

// Written by the signal handler, read by the watcher: a lock-free atomic is async-signal-safe.
std::atomic<int> received_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signal) { received_signal.store(signal); }

struct sigaction previous_int, previous_term;

double resident_mb() { return static_cast<double>(resident_memory_bytes()) / (1024.0 * 1024.0); }

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

RunGuard::RunGuard(const RunLimits& limits, std::string input)
    : limits_(limits), input_(std::move(input)), start_(std::chrono::steady_clock::now()) {
  received_signal.store(0);
  struct sigaction action = {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
  watcher_ = std::thread([this] { watch(); });
}

RunGuard::~RunGuard() {
  finished_.store(true);
  watcher_.join();
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

void RunGuard::check(std::string_view stage) {
  {
    const std::lock_guard<std::mutex> lock(stage_mutex_);
    if (stage != stage_) stage_ = std::string(stage);
  }
  if (stopping()) throw CancelledError(input_ + ": " + message());
}

void RunGuard::watch() {
  using namespace std::chrono;
  steady_clock::time_point asked{};
  while (!finished_.load()) {
    std::this_thread::sleep_for(milliseconds(20));
    if (reason_.load() == Reason::none) {
      const double elapsed = duration<double>(steady_clock::now() - start_).count();
      if (const int signal = received_signal.load(); signal != 0) {
        signal_.store(signal);
        reason_.store(Reason::signal);
      } else if (limits_.time_limit_seconds > 0.0 && elapsed > limits_.time_limit_seconds) {
        reason_.store(Reason::time);
      } else if (limits_.memory_limit_mb > 0.0) {
        peak_mb_ = std::max(peak_mb_, resident_mb());
        if (peak_mb_ > limits_.memory_limit_mb) reason_.store(Reason::memory);
      }
      if (reason_.load() != Reason::none) asked = steady_clock::now();
    } else if (duration<double>(steady_clock::now() - asked).count() > limits_.grace_seconds) {
      exit_mutex_.lock();  // held until _exit: stopped() cannot hand the exit to main meanwhile
      if (finished_.load()) {
        exit_mutex_.unlock();
        return;
      }
      exit_now();
    }
  }
}

std::string RunGuard::message() const {
  std::string stage;
  {
    const std::lock_guard<std::mutex> lock(stage_mutex_);
    stage = stage_;
  }
  switch (reason_.load()) {
    case Reason::time:
      return "time limit of " + format_number(limits_.time_limit_seconds) + " s exceeded (stage " + stage +
             "); no output written";
    case Reason::memory:
      return "memory limit of " + format_number(limits_.memory_limit_mb) + " MB exceeded (resident " +
             format_number(std::round(peak_mb_)) + " MB, stage " + stage + "); no output written";
    case Reason::signal:
      return std::string("interrupted by ") + (signal_.load() == SIGTERM ? "SIGTERM" : "SIGINT") + " (stage " + stage +
             "); no output written";
    case Reason::none:
      break;
  }
  return "stopped";
}

void RunGuard::exit_now() {
  remove_pending_outputs_for_exit();
  {
    const std::string line = "featureatlas: " + std::string(reason_.load() == Reason::signal ? "" : "error: ") +
                             input_ + ": " + message() + "\n";
    // write(2): the main thread may hold std::cerr's lock or be in the middle of its buffer.
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line.data(), line.size());
  }
  ::_exit(reason_.load() == Reason::signal ? 128 + signal_.load() : 3);
}

void RunGuard::stopped() {
  // Blocks for good when the watcher is already ending the process.
  exit_mutex_.lock();
  if (reason_.load() == Reason::signal) exit_now();
  finished_.store(true);  // the watcher leaves the exit to the error below
  exit_mutex_.unlock();
  throw ResourceLimitError(input_ + ": " + message());
}

}  // namespace fa::cli
