#include "apps/pipeline/unfold_charts.hpp"

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <numeric>
#include <utility>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "apps/pipeline/run_seeds.hpp"
#include "apps/pipeline/wall_clock.hpp"
#include "core/errors.hpp"

namespace fa {

std::vector<UnfoldedChart> unfold_charts(const std::vector<UnfoldRequest>& requests, const Parameterizer& parameterizer,
                                         const std::string& path, std::uint64_t seed, std::string_view stage,
                                         Progress& progress) {
  const int count = static_cast<int>(requests.size());
  std::vector<UnfoldedChart> unfolded(count);
  std::atomic<long long> faces_done{0};
  long long total_faces = 0;
  for (const UnfoldRequest& request : requests) total_faces += request.chart->mesh.num_faces();
  // A chart's own reports (its optimizer's sweeps) are not shown, but passed on as the stage's
  // fraction so far: a caller's sink hears from a long chart and may cancel it (CancelledError).
  // By faces, not charts: one large chart is most of the work on a scan.
  std::atomic<int> charts_done{0};
  const Clock::time_point batch_start = Clock::now();
  auto report_faces_done = [&](long long more) {
    const long long faces = faces_done += more;
    const double fraction = static_cast<double>(faces) / total_faces;
    if (!progress.counts_wanted()) {
      progress.report(stage, fraction);
      return;
    }
    const double seconds = seconds_since(batch_start);
    const std::string counts = std::to_string(charts_done.load()) + " of " + std::to_string(count) + " charts, " +
                               short_count(static_cast<double>(faces)) + " of " +
                               short_count(static_cast<double>(total_faces)) + " faces" +
                               (faces > 0 && seconds > 0.0 ? ", " + short_count(faces / seconds) + " faces/s" : "");
    progress.report(stage, fraction, counts);
  };
  Progress chart_progress([&](std::string_view, double) { report_faces_done(0); });
  // Every chart's start first, largest first, each to whichever thread is free; a thread with
  // no start left takes the rest of the costliest chart started, as the starts tell. Largest
  // first as a whole left a mesh of a few large charts bound by the one whose start showed it
  // needs many iterations, begun last (kitten x4's chart 2). A thread that finds neither leaves:
  // what is left is the rest of the charts being started, each for the thread starting it.
  std::vector<int> by_size(count);
  std::iota(by_size.begin(), by_size.end(), 0);
  std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) {
    return requests[a].chart->mesh.num_faces() > requests[b].chart->mesh.num_faces();
  });
  std::vector<std::unique_ptr<PendingChart>> pending(count);
  std::mutex queue;
  int started = 0;                            // charts of by_size begun
  std::vector<std::pair<double, int>> ready;  // (expected cost, chart) of the charts begun, not yet taken
  auto begin_chart = [&](int c) {
    const UnfoldRequest& request = requests[c];
    unfolded[c].number = request.number;
    unfolded[c].component = request.component;
    const std::string name = path + ": component " + std::to_string(request.component) + ", chart " +
                             std::to_string(request.number);
    pending[c] = parameterizer.begin(*request.chart, name, chart_seed(seed, request.number), chart_progress);
    const double cost = pending[c]->expected_cost();
    const std::lock_guard lock(queue);
    ready.emplace_back(cost, c);
  };
  auto finish_chart = [&](int c) {
    unfolded[c].uv = pending[c]->finish(chart_progress);
    pending[c].reset();
    ++charts_done;
    report_faces_done(requests[c].chart->mesh.num_faces());
  };
  auto worker = [&] {
    while (!tbb::is_current_task_group_canceling()) {
      int c = -1;
      bool begins = false;
      {
        const std::lock_guard lock(queue);
        if (started < count) {
          c = by_size[started++];
          begins = true;
        } else if (!ready.empty()) {
          // The costliest, the first chart among equals.
          auto costliest = std::min_element(ready.begin(), ready.end(), [](const auto& x, const auto& y) {
            return x.first > y.first || (x.first == y.first && x.second < y.second);
          });
          c = costliest->second;
          ready.erase(costliest);
        }
      }
      if (c < 0) return;
      const Clock::time_point step_start = Clock::now();
      try {
        if (begins)
          begin_chart(c);
        else
          finish_chart(c);
      } catch (const CancelledError&) {
        throw;
      } catch (const Error& e) {
        unfolded[c].failure = e.what();  // for the caller to decide about; the chart is not continued
        pending[c].reset();
      }
      unfolded[c].seconds += seconds_since(step_start);
    }
  };
  tbb::task_group workers;
  for (int w = 0; w < std::min(count, tbb::this_task_arena::max_concurrency()); ++w) workers.run(worker);
  workers.wait();
  return unfolded;
}

}  // namespace fa
