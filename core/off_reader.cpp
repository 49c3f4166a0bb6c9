// OFF (Geomview): ASCII with the keyword variants (OFF, COFF, NOFF, STOFF, ... and a keyword
// glued to the counts as in "OFF8 6 12"), '#' comments and per-vertex or per-face extras
// (colours, normals: ignored); and "OFF BINARY", whose counts, float32 coordinates and int32
// faces are big-endian.

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>

#include "core/errors.hpp"
#include "core/mesh_readers.hpp"

namespace fa::io {
namespace {

// Big-endian 32-bit words from `bytes`, with the file named when it ends too early.
class BigEndianReader {
 public:
  BigEndianReader(std::string_view bytes, size_t offset, const std::string& path)
      : bytes_(bytes), offset_(offset), path_(path) {}
  std::uint32_t word() {
    if (offset_ + 4 > bytes_.size()) throw InputError(path_ + ": binary OFF ends before its data does");
    std::uint32_t value = 0;
    for (int k = 0; k < 4; ++k) value = value << 8 | static_cast<unsigned char>(bytes_[offset_ + k]);
    offset_ += 4;
    return value;
  }
  std::int32_t integer() { return static_cast<std::int32_t>(word()); }
  double real() { return static_cast<double>(std::bit_cast<float>(word())); }
  size_t remaining() const { return bytes_.size() - offset_; }

 private:
  std::string_view bytes_;
  size_t offset_;
  const std::string& path_;
};

void read_binary_off(std::string_view bytes, size_t data_start, PolygonSoup& soup) {
  BigEndianReader in(bytes, data_start, soup.path);
  const std::int32_t nv = in.integer(), nf = in.integer();
  in.integer();  // edges
  if (nv < 0 || nf < 0 || static_cast<size_t>(nv) > in.remaining() / 12 || static_cast<size_t>(nf) > in.remaining() / 4)
    throw InputError(soup.path + ": binary OFF counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
                     " faces) do not fit the file");
  soup.positions.reserve(nv);
  for (std::int32_t v = 0; v < nv; ++v) {
    const double x = in.real(), y = in.real(), z = in.real();
    soup.positions.emplace_back(x, y, z);
  }
  for (std::int32_t f = 0; f < nf; ++f) {
    const std::int32_t size = in.integer();
    if (size < 0 || static_cast<size_t>(size) > in.remaining() / 4)
      throw InputError(soup.path + ": binary OFF face " + std::to_string(f) + " has a bad size " + std::to_string(size));
    std::vector<int> polygon(size);
    for (int& v : polygon) v = in.integer();
    const std::int32_t colours = in.integer();
    if (colours < 0 || colours > 4) throw InputError(soup.path + ": binary OFF face " + std::to_string(f) + " has a bad colour count");
    for (std::int32_t c = 0; c < colours; ++c) in.word();
    int record = f;
    add_face_record(soup, record, -1, std::move(polygon),
                    size < 3 ? "a face needs three vertices (" + std::to_string(size) + " given)" : "");
  }
}

}  // namespace

void read_off(std::string_view raw, PolygonSoup& soup) {
  const std::vector<std::string_view> lines = split_lines(raw);
  bool header_seen = false;
  std::vector<long long> counts;
  int record = 0;
  for (size_t l = 0; l < lines.size(); ++l) {
    const int line = static_cast<int>(l + 1);
    std::vector<std::string_view> tokens = split_tokens(lines[l].substr(0, lines[l].find('#')));
    if (tokens.empty()) continue;
    if (!header_seen) {
      header_seen = true;
      const std::string_view first = tokens[0];
      size_t letters = 0;
      while (letters < first.size() && std::isalpha(static_cast<unsigned char>(first[letters]))) ++letters;
      if (letters > 0 && tokens.size() > 1 && tokens[1] == "BINARY") {
        // The binary data starts right after the header line's newline.
        const size_t line_start = static_cast<size_t>(lines[l].data() - raw.data());
        read_binary_off(raw, raw.find('\n', line_start) + 1, soup);
        return;
      }
      std::vector<std::string_view> rest;
      if (letters < first.size()) rest.push_back(first.substr(letters));
      rest.insert(rest.end(), tokens.begin() + 1, tokens.end());
      tokens = rest;
      if (tokens.empty()) continue;
    }
    if (counts.size() < 2) {
      for (std::string_view token : tokens) {
        long long value = 0;
        if (!parse_integer(token, value) || value < 0)
          throw InputError(soup.path + ": line " + std::to_string(line) + ": bad OFF header count '" +
                           std::string(token) + "'");
        counts.push_back(value);
      }
      continue;
    }
    if (static_cast<long long>(soup.positions.size()) < counts[0]) {
      if (tokens.size() < 3)
        throw InputError(soup.path + ": line " + std::to_string(line) + ": a vertex needs three coordinates");
      soup.positions.emplace_back(parse_coordinate(tokens[0], line, soup.path), parse_coordinate(tokens[1], line, soup.path),
                                  parse_coordinate(tokens[2], line, soup.path));
      continue;
    }
    if (record >= counts[1]) break;
    long long size = 0;
    std::string problem;
    std::vector<int> polygon;
    if (!parse_integer(tokens[0], size) || size < 0) {
      problem = "face size '" + std::string(tokens[0]) + "' is not a count";
    } else if (static_cast<long long>(tokens.size()) - 1 < size) {  // not size + 1: size may be LLONG_MAX
      problem = "face of size " + std::to_string(size) + " lists only " + std::to_string(tokens.size() - 1) + " values";
    } else if (size < 3) {
      problem = "a face needs three vertices (" + std::to_string(size) + " given)";
    } else {
      for (long long k = 1; k <= size && problem.empty(); ++k) {
        long long index = 0;
        if (!parse_integer(tokens[k], index)) problem = "vertex index '" + std::string(tokens[k]) + "' is not an integer";
        polygon.push_back(stored_index(index));
      }
    }
    add_face_record(soup, record, line, std::move(polygon), problem);
  }
  if (counts.size() < 2) throw InputError(soup.path + ": the OFF header lacks the vertex and face counts");
  if (static_cast<long long>(soup.positions.size()) < counts[0])
    throw InputError(soup.path + ": the OFF header announces " + std::to_string(counts[0]) + " vertices, the file has " +
                     std::to_string(soup.positions.size()));
}

}  // namespace fa::io
