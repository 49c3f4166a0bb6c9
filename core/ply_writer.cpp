#include "core/ply_writer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace fa {
namespace {

static_assert(std::endian::native == std::endian::little, "binary PLY output assumes a little-endian host");

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

void write_ply(const std::string& path, const Mesh& mesh, const std::vector<PlyVertexScalar>& scalars,
               const std::vector<Rgb>& colors, const PlyOptions& options) {
  const size_t num_vertices = mesh.positions.size();
  for (const PlyVertexScalar& scalar : scalars)
    if (scalar.values.size() != num_vertices)
      throw InputError(path + ": vertex field '" + scalar.name + "' has " + std::to_string(scalar.values.size()) +
                       " values for " + std::to_string(num_vertices) + " vertices");
  if (!colors.empty() && colors.size() != num_vertices)
    throw InputError(path + ": " + std::to_string(colors.size()) + " colours for " + std::to_string(num_vertices) +
                     " vertices");
  std::ostringstream header;
  header << "ply\nformat " << (options.binary ? "binary_little_endian" : "ascii") << " 1.0\n"
         << "comment written by featureatlas\n"
         << "element vertex " << num_vertices << "\n"
         << "property double x\nproperty double y\nproperty double z\n";
  for (const PlyVertexScalar& scalar : scalars) header << "property double " << scalar.name << "\n";
  if (!colors.empty()) header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header << "element face " << mesh.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";

  std::string out = header.str();
  if (options.binary) {
    for (size_t v = 0; v < num_vertices; ++v) {
      for (int k = 0; k < 3; ++k) put(out, mesh.positions[v][k]);
      for (const PlyVertexScalar& scalar : scalars) put(out, scalar.values[v]);
      if (!colors.empty())
        for (const std::uint8_t c : colors[v]) put(out, c);
    }
    for (const Face& face : mesh.faces) {
      put(out, std::uint8_t{3});
      for (const int index : face) put(out, static_cast<std::int32_t>(index));
    }
  } else {
    std::ostringstream body;
    body.precision(std::numeric_limits<double>::max_digits10);
    for (size_t v = 0; v < num_vertices; ++v) {
      body << mesh.positions[v].x() << ' ' << mesh.positions[v].y() << ' ' << mesh.positions[v].z();
      for (const PlyVertexScalar& scalar : scalars) body << ' ' << scalar.values[v];
      if (!colors.empty())
        for (const std::uint8_t c : colors[v]) body << ' ' << static_cast<int>(c);
      body << '\n';
    }
    for (const Face& face : mesh.faces) body << "3 " << face[0] << ' ' << face[1] << ' ' << face[2] << '\n';
    out += body.str();
  }
  write_file_atomically(path, out);
}

std::vector<Rgb> repeating_band_colors(const std::vector<double>& values, int bands) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const double v : values)
    if (std::isfinite(v)) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  const double range = high > low ? high - low : 1.0;
  std::vector<Rgb> colors;
  colors.reserve(values.size());
  const Vec3 primaries[3] = {Vec3(255, 0, 0), Vec3(0, 255, 0), Vec3(0, 0, 255)};
  for (const double v : values) {
    if (!std::isfinite(v)) {
      colors.push_back({128, 128, 128});
      continue;
    }
    // Position within the band cycle: three segments red->green, green->blue, blue->red.
    const double cycle = (v - low) / range * std::max(1, bands);
    const double phase = 3.0 * (cycle - std::floor(cycle));
    const int segment = std::min(2, static_cast<int>(phase));
    const double t = phase - segment;
    const Vec3 c = (1.0 - t) * primaries[segment] + t * primaries[(segment + 1) % 3];
    colors.push_back({static_cast<std::uint8_t>(std::lround(c.x())), static_cast<std::uint8_t>(std::lround(c.y())),
                      static_cast<std::uint8_t>(std::lround(c.z()))});
  }
  return colors;
}

}  // namespace fa
