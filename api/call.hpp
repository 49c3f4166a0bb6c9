#pragma once
// How every façade call runs (internal to api/): with the caller's configuration, in a oneTBB
// arena of its own with the caller's thread count, and with the caller's progress callback behind a sink that asks it one call at a
// time (workers report concurrently) and, once it has said no, throws CancelledError at every
// later report, so that each worker leaves its task at its next report.

#include <mutex>
#include <string>
#include <string_view>

#include <tbb/task_arena.h>

#include "apps/pipeline/configuration.hpp"
#include "core/progress.hpp"
#include "featureatlas/featureatlas.hpp"

namespace fa::api {

//! The façade's ConfigSource as the pipeline's (apps/pipeline/configuration.hpp).
inline ConfigurationSource configuration_source(const ConfigSource& source) {
  return {source.yaml, source.file, source.overrides};
}

class CancellableSink {
 public:
  CancellableSink(const ProgressCallback& callback, std::string name) : callback_(callback), name_(std::move(name)) {}

  void operator()(std::string_view stage, double fraction) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!cancelled_ && !callback_(stage, fraction)) cancelled_ = true;
    if (cancelled_) throw CancelledError(name_ + ": cancelled by the progress callback (at " + std::string(stage) + ")");
  }

 private:
  const ProgressCallback& callback_;
  std::string name_;
  std::mutex mutex_;
  bool cancelled_ = false;
};

//! \throw ConfigError for threads < 0.
inline void check_threads(int threads) {
  if (threads < 0) throw ConfigError("threads must be >= 0 (0: all cores), not " + std::to_string(threads));
}

//! `work(progress)` in an arena of `threads` threads (0: all cores), reporting to `callback`
//! (none when empty); `name` names the call in the cancellation message.
//! \throw ConfigError for threads < 0; whatever `work` throws.
template <class Work>
auto run_in_arena(int threads, const ProgressCallback& callback, const std::string& name, const Work& work) {
  check_threads(threads);
  CancellableSink sink(callback, name);
  Progress progress;
  if (callback) progress = Progress([&](std::string_view stage, double fraction) { sink(stage, fraction); });
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  return arena.execute([&] { return work(progress); });
}

}  // namespace fa::api
