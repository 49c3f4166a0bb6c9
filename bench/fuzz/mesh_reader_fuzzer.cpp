// libFuzzer entry: the mesh reader of FEATUREATLAS_FUZZ_FORMAT (obj, off, ply, stl, gltf, glb; one executable
// per format, from CMakeLists.txt), then validation and repair (fuzz_targets.hpp).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "bench/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fa::fuzz::mesh_reader(FEATUREATLAS_FUZZ_FORMAT, std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
