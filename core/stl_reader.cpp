// STL: binary (an 80-byte header, a little-endian uint32 triangle count, 50 bytes a triangle:
// normal, three float32 corners, attribute) when the file size says so, even if the header
// begins with "solid" as some writers make it; ASCII ("solid ... facet ... vertex x y z ...
// endfacet ... endsolid", several solids allowed) otherwise. Every corner is a vertex of its
// own here; read_polygon_soup welds them by position.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

#include "core/errors.hpp"
#include "core/mesh_readers.hpp"

namespace fa::io {
namespace {

std::uint32_t little_endian_word(std::string_view bytes, size_t offset) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k) value = value << 8 | static_cast<unsigned char>(bytes[offset + k]);
  return value;
}

void read_binary_stl(std::string_view bytes, PolygonSoup& soup) {
  const std::uint32_t count = little_endian_word(bytes, 80);
  soup.positions.reserve(3 * static_cast<size_t>(count));
  for (std::uint32_t t = 0; t < count; ++t) {
    const size_t facet = 84 + 50 * static_cast<size_t>(t);
    std::vector<int>& polygon = soup.polygons.emplace_back();
    for (int k = 0; k < 3; ++k) {
      const size_t corner = facet + 12 + 12 * k;
      soup.positions.emplace_back(std::bit_cast<float>(little_endian_word(bytes, corner)),
                                  std::bit_cast<float>(little_endian_word(bytes, corner + 4)),
                                  std::bit_cast<float>(little_endian_word(bytes, corner + 8)));
      polygon.push_back(static_cast<int>(soup.positions.size()) - 1);
    }
    soup.polygon_record.push_back(static_cast<int>(t));
  }
}

void read_ascii_stl(std::string_view bytes, PolygonSoup& soup) {
  const std::vector<std::string_view> lines = split_lines(bytes);
  int record = 0, facet_line = 0;
  std::vector<int> corners;
  bool in_facet = false;
  for (size_t l = 0; l < lines.size(); ++l) {
    const int line = static_cast<int>(l + 1);
    const std::vector<std::string_view> tokens = split_tokens(lines[l]);
    if (tokens.empty()) continue;
    if (tokens[0] == "facet") {
      in_facet = true;
      facet_line = line;
      corners.clear();
    } else if (tokens[0] == "vertex") {
      if (!in_facet) throw InputError(soup.path + ": line " + std::to_string(line) + ": 'vertex' outside a facet");
      if (tokens.size() < 4)
        throw InputError(soup.path + ": line " + std::to_string(line) + ": a vertex needs three coordinates");
      soup.positions.emplace_back(parse_coordinate(tokens[1], line, soup.path), parse_coordinate(tokens[2], line, soup.path),
                                  parse_coordinate(tokens[3], line, soup.path));
      corners.push_back(static_cast<int>(soup.positions.size()) - 1);
    } else if (tokens[0] == "endfacet") {
      add_face_record(soup, record, facet_line, corners,
                      corners.size() < 3 ? "a facet needs three vertices (" + std::to_string(corners.size()) + " given)" : "");
      in_facet = false;
    } else if (tokens[0] != "solid" && tokens[0] != "endsolid" && tokens[0] != "outer" && tokens[0] != "endloop") {
      throw InputError(soup.path + ": line " + std::to_string(line) + ": unknown ASCII STL keyword '" +
                       std::string(tokens[0]) + "'");
    }
  }
  if (in_facet) throw InputError(soup.path + ": the ASCII STL ends inside a facet (line " + std::to_string(facet_line) + ")");
}

}  // namespace

void read_stl(std::string_view bytes, PolygonSoup& soup) {
  const bool sized_as_binary = bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<size_t>(little_endian_word(bytes, 80));
  if (sized_as_binary) return read_binary_stl(bytes, soup);
  const size_t text_start = std::min(bytes.size(), bytes.find_first_not_of(" \t\r\n"));
  if (bytes.substr(text_start, 5) == "solid") return read_ascii_stl(bytes, soup);
  if (bytes.size() < 84) throw InputError(soup.path + ": too short for a binary STL (" + std::to_string(bytes.size()) + " bytes)");
  throw InputError(soup.path + ": a binary STL of " + std::to_string(little_endian_word(bytes, 80)) + " triangles takes " +
                   std::to_string(84 + 50 * static_cast<size_t>(little_endian_word(bytes, 80))) + " bytes, the file has " +
                   std::to_string(bytes.size()));
}

}  // namespace fa::io
