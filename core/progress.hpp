#pragma once
// One callback through which every long stage reports how far it is. The CLI decides how to show
// it (a live bar on a terminal, plain lines otherwise, nothing with --quiet).

#include <functional>
#include <string_view>

namespace fa {

class Progress {
 public:
  //! Receives the stage name and the fraction done in [0, 1]. Must be thread-safe: stages may
  //! report from worker threads. A sink may throw CancelledError to stop the run: it leaves
  //! report() and the stage, and every stage reports often enough (per sweep, per source, per
  //! view) that a run stops within about a second of its first refused report.
  using Sink = std::function<void(std::string_view stage, double fraction)>;

  Progress() = default;  //!< reports nowhere
  explicit Progress(Sink sink) : sink_(std::move(sink)) {}

  void report(std::string_view stage, double fraction) const {
    if (sink_) sink_(stage, fraction);
  }

 private:
  Sink sink_;
};

}  // namespace fa
