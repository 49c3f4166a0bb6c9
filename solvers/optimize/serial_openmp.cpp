#include "solvers/optimize/serial_openmp.hpp"

#include <dlfcn.h>
#include <omp.h>

namespace fa {

namespace {
thread_local bool scope_active = false;
}  // namespace

SerialOpenMpScope::SerialOpenMpScope()
    : previous_levels_(omp_get_max_active_levels()), previously_active_(scope_active) {
  omp_set_max_active_levels(0);
  scope_active = true;
}

SerialOpenMpScope::~SerialOpenMpScope() {
  scope_active = previously_active_;
  omp_set_max_active_levels(previous_levels_);
}

bool SerialOpenMpScope::active() { return scope_active; }

}  // namespace fa

// GCC compiles `#pragma omp parallel` into a call of GOMP_parallel with the region's body as a
// function. This definition, in the executable, comes before libgomp's in the dynamic linker's
// search order, so it receives the calls of every library. Inside a SerialOpenMpScope it runs the
// body on the calling thread: with no team, omp_get_num_threads() is 1 and omp_get_thread_num()
// 0, and worksharing constructs in the body run as orphaned ones, over their whole range, which
// is the result of a region that max-active-levels 0 makes inactive, without its team set-up and
// barrier. Everywhere else the call goes on to the runtime's own GOMP_parallel unchanged (and,
// should no runtime be loaded after all, the body runs as a team of one, which every OpenMP
// region must allow).
extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned num_threads, unsigned flags) {
  using Parallel = void (*)(void (*)(void*), void*, unsigned, unsigned);
  static const auto runtime = reinterpret_cast<Parallel>(dlsym(RTLD_NEXT, "GOMP_parallel"));
  if (fa::SerialOpenMpScope::active() || !runtime) {
    body(data);
    return;
  }
  runtime(body, data, num_threads, flags);
}
