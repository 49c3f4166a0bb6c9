#include "apps/pipeline/png_file.hpp"

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

// The program's one copy of the writer.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace fa {

void write_png_file(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb) {
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, width, height, 3, rgb.data(), width * 3))
    throw InputError(path + ": cannot encode the picture as PNG");
  write_file_atomically(path, png);
}

}  // namespace fa
