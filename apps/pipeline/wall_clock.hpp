#pragma once
// The wall clock the pipeline times its stages and charts with.

#include <chrono>

namespace fa {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace fa
