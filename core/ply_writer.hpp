#pragma once
// Writing a mesh with per-vertex scalar fields and colours as PLY, so a person can look at a
// per-vertex function (AGD, distances, ...) in any viewer (MeshLab, Blender, CloudCompare).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

using Rgb = std::array<std::uint8_t, 3>;

struct PlyVertexScalar {
  std::string name;            //!< PLY property name, e.g. "agd"
  std::vector<double> values;  //!< #V
};

struct PlyOptions {
  bool binary = true;  //!< binary_little_endian (compact, exact) or ascii (readable)
};

//! Writes positions (double), every scalar (double) and, when `colors` is not empty, per-vertex
//! red/green/blue (uchar) of `mesh`. \throw InputError if a field does not have #V entries or the
//! file cannot be written (naming it).
void write_ply(const std::string& path, const Mesh& mesh, const std::vector<PlyVertexScalar>& scalars,
               const std::vector<Rgb>& colors, const PlyOptions& options = {});

//! Colours that cycle red -> green -> blue -> red `bands` times between the minimum and maximum of
//! the finite values, so that level sets show as repeated bands (the paper's Fig. 2). Non-finite
//! values are grey.
std::vector<Rgb> repeating_band_colors(const std::vector<double>& values, int bands);

}  // namespace fa
