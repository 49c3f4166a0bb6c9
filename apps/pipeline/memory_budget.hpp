#pragma once
// Failing early, with a clear message, on a mesh too large for the machine, instead of being
// killed by the kernel's out-of-memory killer halfway through: after loading, the run's peak
// memory is estimated from the triangle count and compared with the memory the process can get.

#include <cstdint>
#include <optional>
#include <string>

namespace fa {

// Peak resident memory of `unwrap` with the default configuration (GNU time's maximum RSS, two
// threads, image error off): dragon 20k triangles 41.8 MB, dragon_100k 137.9 MB, kitten_106k
// 175.6 MB, i.e. 1.2 to 1.6 kB a triangle above ~17 MB. The defaults take the upper slope with a
// margin, so that a run let through does not run out on its own account.
struct MemoryBudgetOptions {
  //! Peak resident bytes of a whole unwrap per triangle; the estimate is this times the triangles.
  double bytes_per_triangle = 1700.0;
  //! Fixed part of the peak (program, configuration, thread stacks), bytes.
  double base_bytes = 16.0 * 1024 * 1024;
};

//! Memory this process can still get, bytes: the kernel's MemAvailable, bounded by the cgroup's
//! limit when one is set (containers); nullopt when neither can be read.
std::optional<std::uint64_t> available_memory_bytes();

//! Resident memory of this process now, bytes (/proc/self/statm); 0 when it cannot be read.
std::uint64_t resident_memory_bytes();

//! \throw ResourceLimitError naming `path` when a run over `triangles` would need more memory,
//! beyond what the process holds already, than available_memory_bytes() (nothing is checked
//! when that is unknown).
void check_memory_budget(const std::string& path, long long triangles,
                         const MemoryBudgetOptions& options = {});

}  // namespace fa
