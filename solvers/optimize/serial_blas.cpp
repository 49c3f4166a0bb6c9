#include "solvers/optimize/serial_blas.hpp"

#include <dlfcn.h>

#include <climits>
#include <cstdlib>
#include <mutex>

namespace fa {

void make_blas_serial() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Looked up rather than linked: which BLAS is loaded is the system's choice, not the build's.
    using SetThreads = void (*)(int);
    if (void* set_threads = dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))
      reinterpret_cast<SetThreads>(set_threads)(1);
  });
}

std::string blas_library() {
  void* dgemm = dlsym(RTLD_DEFAULT, "dgemm_");
  Dl_info info;
  if (!dgemm || !dladdr(dgemm, &info) || !info.dli_fname) return "unknown";
  char resolved[PATH_MAX];
  return realpath(info.dli_fname, resolved) ? std::string(resolved) : std::string(info.dli_fname);
}

}  // namespace fa
