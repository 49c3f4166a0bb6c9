#include "apps/pipeline/memory_budget.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace fa {
namespace {

// A number from a one-value file such as /sys/fs/cgroup/memory.max ("max" when unlimited).
std::optional<std::uint64_t> read_number(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return std::nullopt;
  try {
    return static_cast<std::uint64_t>(std::stoull(text));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string megabytes(double bytes) {
  std::ostringstream out;
  out << std::llround(bytes / (1024.0 * 1024.0)) << " MB";
  return out.str();
}

}  // namespace

std::optional<std::uint64_t> available_memory_bytes() {
  std::optional<std::uint64_t> available;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    std::uint64_t kilobytes = 0;
    std::string unit;
    meminfo >> kilobytes >> unit;
    if (key == "MemAvailable:") available = kilobytes * 1024;
  }
  // cgroup v2, then v1: what the container still allows beyond what is in use.
  for (const auto& [limit_file, usage_file] :
       {std::pair<const char*, const char*>{"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"},
        {"/sys/fs/cgroup/memory/memory.limit_in_bytes", "/sys/fs/cgroup/memory/memory.usage_in_bytes"}}) {
    const std::optional<std::uint64_t> limit = read_number(limit_file), usage = read_number(usage_file);
    if (!limit || !usage || *limit >= (1ULL << 60)) continue;  // v1 says "unlimited" with a huge number
    const std::uint64_t left = *limit > *usage ? *limit - *usage : 0;
    available = available ? std::min(*available, left) : left;
    break;
  }
  return available;
}

std::uint64_t resident_memory_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

void check_memory_budget(const std::string& path, long long triangles, const MemoryBudgetOptions& options) {
  const std::optional<std::uint64_t> available = available_memory_bytes();
  if (!available) return;
  const double needed = options.base_bytes + options.bytes_per_triangle * static_cast<double>(triangles);
  if (needed - static_cast<double>(resident_memory_bytes()) > static_cast<double>(*available))
    throw ResourceLimitError(path + ": " + std::to_string(triangles) + " triangles need about " + megabytes(needed) +
                             " of memory, " + megabytes(static_cast<double>(*available)) +
                             " are available; stopped before running out");
}

}  // namespace fa
