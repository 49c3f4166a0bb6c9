#include "solvers/optimize/serial_openmp.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <thread>

// The entry point GCC compiles `#pragma omp parallel` into (libgomp's ABI).
extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned num_threads, unsigned flags);

namespace fa {
namespace {

struct RegionRecord {
  std::atomic<int> calls{0};
  std::atomic<int> largest_team{0};
  std::atomic<int> calls_off_caller{0};
  std::thread::id caller = std::this_thread::get_id();
};

void record(void* data) {
  auto& record = *static_cast<RegionRecord*>(data);
  ++record.calls;
  record.largest_team = std::max(record.largest_team.load(), omp_get_num_threads());
  if (std::this_thread::get_id() != record.caller) ++record.calls_off_caller;
}

TEST(SerialOpenMp, EveryLibrarysParallelRegionsComeToTheProjectsEntryPoint) {
  // The dynamic linker resolves CHOLMOD's reference to GOMP_parallel as this lookup does.
  EXPECT_EQ(dlsym(RTLD_DEFAULT, "GOMP_parallel"), reinterpret_cast<void*>(&GOMP_parallel));
}

TEST(SerialOpenMp, InsideTheScopeARegionRunsOnceOnTheCallingThreadAsATeamOfOne) {
  RegionRecord region;
  {
    const SerialOpenMpScope serial;
    EXPECT_TRUE(SerialOpenMpScope::active());
    EXPECT_EQ(omp_get_max_active_levels(), 0);
    GOMP_parallel(record, &region, 4, 0);
  }
  EXPECT_EQ(region.calls, 1);
  EXPECT_EQ(region.largest_team, 1);
  EXPECT_EQ(region.calls_off_caller, 0);
}

TEST(SerialOpenMp, OutsideTheScopeARegionGetsItsTeamAndTheLimitIsBack) {
  omp_set_max_active_levels(2);
  { const SerialOpenMpScope serial; }
  EXPECT_FALSE(SerialOpenMpScope::active());
  EXPECT_EQ(omp_get_max_active_levels(), 2);
  RegionRecord region;
  GOMP_parallel(record, &region, 2, 0);
  EXPECT_EQ(region.calls, 2);
  EXPECT_EQ(region.largest_team, 2);
  EXPECT_EQ(region.calls_off_caller, 1);
}

TEST(SerialOpenMp, TheScopeIsPerThread) {
  const SerialOpenMpScope serial;
  bool active_elsewhere = true;
  std::thread([&] { active_elsewhere = SerialOpenMpScope::active(); }).join();
  EXPECT_FALSE(active_elsewhere);
  {
    const SerialOpenMpScope nested;
  }
  EXPECT_TRUE(SerialOpenMpScope::active());
}

}  // namespace
}  // namespace fa
