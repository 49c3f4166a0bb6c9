// libFuzzer entry: the whole unwrap of a tiny OBJ (fuzz_targets.hpp).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "bench/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fa::fuzz::unwrap_tiny(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
