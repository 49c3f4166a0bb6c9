#pragma once
// PNG pictures (the atlas pictures of --pictures, the segmentation views) written through
// core/atomic_file: encoded in memory, then renamed into place, so that a stopped run never leaves
// a truncated picture.

#include <string>
#include <vector>

namespace fa {

//! Writes an 8-bit RGB image, row 0 at the top, `rgb` #width·height·3.
//! \throw InputError naming `path` when it cannot be encoded or written.
void write_png_file(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace fa
