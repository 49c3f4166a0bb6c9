#pragma once
// The atlas as glTF 2.0, so that it opens textured in any viewer: one mesh of one triangle
// primitive with POSITION, TEXCOORD_0 and indices, every atlas face once, in order. glTF has one
// index per vertex, so a glTF vertex is made for each distinct (position, uv) pair of the atlas's
// corners. glTF stores positions as float32 (doubles are rounded to the nearest float) and puts
// the texture's origin at the top left, so TEXCOORD_0 is (u, 1 - v) of the atlas's uv.

#include <string>
#include <string_view>

#include "apps/pipeline/pipeline.hpp"

namespace fa {

//! True when `path` ends in .gltf or .glb (case ignored): the files write_gltf writes.
bool is_gltf_path(const std::string& path);

//! Writes `atlas` to `path`: JSON with the buffer embedded as a data URI for ".gltf", the binary
//! container for ".glb" (by the extension, case ignored). A non-empty `texture_png` (the bytes of
//! a PNG, as the pictures step writes them, row 0 at the top) is embedded as the base colour of an
//! unlit-looking material (no metal, full roughness). Parent folders are made; the file is
//! written atomically (core/atomic_file).
//! \throw InputError naming `path` when it cannot be written.
void write_gltf(const Atlas& atlas, const std::string& path, std::string_view texture_png = {});

}  // namespace fa
