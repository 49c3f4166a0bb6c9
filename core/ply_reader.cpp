// PLY (Turk's polygon file format): ascii, binary_little_endian and binary_big_endian; every
// property type (char/int8, uchar/uint8, short/int16, ushort/uint16, int/int32, uint/uint32,
// float/float32, double/float64), list counts of any integer type. The `vertex` element gives the
// positions (x, y, z of any type), `face` elements their `vertex_indices` (or `vertex_index`)
// polygons, `tristrips` elements triangle strips whose -1 entries restart the strip; every other
// element and property is read past. Each triangle of a strip is a face record of its own (in
// file order after the faces before it); a strip triangle with a repeated index is the seam
// between two strip pieces some writers use instead of -1, not a face, and is left out.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>

#include "core/errors.hpp"
#include "core/mesh_readers.hpp"

namespace fa::io {
namespace {

enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<Type> parse_type(std::string_view name) {
  static const std::array<std::pair<std::string_view, Type>, 16> names = {{
      {"char", Type::int8},     {"int8", Type::int8},       {"uchar", Type::uint8},   {"uint8", Type::uint8},
      {"short", Type::int16},   {"int16", Type::int16},     {"ushort", Type::uint16}, {"uint16", Type::uint16},
      {"int", Type::int32},     {"int32", Type::int32},     {"uint", Type::uint32},   {"uint32", Type::uint32},
      {"float", Type::float32}, {"float32", Type::float32}, {"double", Type::float64}, {"float64", Type::float64},
  }};
  for (const auto& [n, t] : names)
    if (n == name) return t;
  return std::nullopt;
}

int type_size(Type t) {
  switch (t) {
    case Type::int8: case Type::uint8: return 1;
    case Type::int16: case Type::uint16: return 2;
    case Type::int32: case Type::uint32: case Type::float32: return 4;
    case Type::float64: return 8;
  }
  return 0;
}

bool is_integer(Type t) { return t != Type::float32 && t != Type::float64; }

//! True when `value` is in the range of the integer type `t`.
bool fits(Type t, long long value) {
  switch (t) {
    case Type::int8: return value >= INT8_MIN && value <= INT8_MAX;
    case Type::uint8: return value >= 0 && value <= UINT8_MAX;
    case Type::int16: return value >= INT16_MIN && value <= INT16_MAX;
    case Type::uint16: return value >= 0 && value <= UINT16_MAX;
    case Type::int32: return value >= INT32_MIN && value <= INT32_MAX;
    case Type::uint32: return value >= 0 && value <= UINT32_MAX;
    case Type::float32: case Type::float64: break;
  }
  return true;
}

struct Property {
  std::string name;
  Type type = Type::float32;
  bool list = false;
  Type count_type = Type::uint8;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, little_endian, big_endian };

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  size_t data_start = 0;  //!< offset of the first byte after end_header's line
};

Header parse_header(std::string_view raw, const std::string& path) {
  if (raw.substr(0, 3) != "ply") throw InputError(path + ": not a PLY file (no 'ply' magic line)");
  const size_t end = raw.find("end_header");
  if (end == std::string_view::npos) throw InputError(path + ": PLY header without 'end_header'");
  Header header;
  const size_t newline = raw.find('\n', end);
  header.data_start = newline == std::string_view::npos ? raw.size() : newline + 1;
  const std::vector<std::string_view> lines = split_lines(raw.substr(0, end));
  bool has_format = false;
  for (size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string_view> tokens = split_tokens(lines[l]);
    if (tokens.empty()) continue;
    const std::string where = path + ": PLY header line " + std::to_string(l + 1) + ": ";
    const std::string_view keyword = tokens[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      has_format = true;
      if (tokens.size() < 2) throw InputError(where + "'format' without a format");
      if (tokens[1] == "ascii") header.format = Format::ascii;
      else if (tokens[1] == "binary_little_endian") header.format = Format::little_endian;
      else if (tokens[1] == "binary_big_endian") header.format = Format::big_endian;
      else throw InputError(where + "unknown format '" + std::string(tokens[1]) + "'");
    } else if (keyword == "element") {
      long long count = 0;
      if (tokens.size() < 3 || !parse_integer(tokens[2], count) || count < 0)
        throw InputError(where + "an element needs a name and a count");
      header.elements.push_back({std::string(tokens[1]), count, {}});
    } else if (keyword == "property") {
      if (header.elements.empty()) throw InputError(where + "a property before any element");
      Property property;
      const bool list = tokens.size() >= 2 && tokens[1] == "list";
      const size_t name_at = list ? 4 : 2;
      if (tokens.size() <= name_at) throw InputError(where + "incomplete property");
      const std::optional<Type> type = parse_type(tokens[name_at - 1]);
      const std::optional<Type> count_type = list ? parse_type(tokens[2]) : Type::uint8;
      if (!type || !count_type) throw InputError(where + "unknown property type");
      if (list && !is_integer(*count_type)) throw InputError(where + "a list count must have an integer type");
      header.elements.back().properties.push_back({std::string(tokens[name_at]), *type, list, *count_type});
    } else {
      throw InputError(where + "unknown keyword '" + std::string(keyword) + "'");
    }
  }
  if (!has_format) throw InputError(path + ": PLY header without a 'format' line");
  return header;
}

// The values of the body one after the other, binary or ascii. In ascii every element instance
// is one line; a value that is missing or not of its type is a problem of that instance.
class BodyReader {
 public:
  BodyReader(std::string_view raw, const Header& header, const std::string& path)
      : raw_(raw), format_(header.format), offset_(header.data_start), path_(path) {
    if (format_ == Format::ascii) lines_ = split_lines(raw.substr(header.data_start));
    for (size_t i = 0; i < header.data_start; ++i) header_lines_ += raw[i] == '\n';
  }

  //! Starts the next instance of `element` (in ascii, the next non-empty line).
  void begin_instance(const Element& element, long long index) {
    problem_.clear();
    if (format_ != Format::ascii) return;
    while (line_ < lines_.size() && split_tokens(lines_[line_]).empty()) ++line_;
    if (line_ >= lines_.size())
      throw InputError(path_ + ": PLY ends inside element '" + element.name + "' (instance " + std::to_string(index) + ")");
    tokens_ = split_tokens(lines_[line_++]);
    token_ = 0;
  }
  //! The file's line number of the instance begun last (ascii).
  int line() const { return static_cast<int>(line_) + header_lines_; }
  const std::string& problem() const { return problem_; }

  //! The next value as a double (integers up to 32 bits are exact); 0 after a problem.
  double value(Type type, const Element& element) {
    if (format_ == Format::ascii) return ascii_value(type);
    const int size = type_size(type);
    if (offset_ + size > raw_.size()) throw InputError(path_ + ": PLY ends inside element '" + element.name + "'");
    std::uint64_t bits = 0;
    for (int k = 0; k < size; ++k) {
      const int byte = format_ == Format::little_endian ? size - 1 - k : k;
      bits = bits << 8 | static_cast<unsigned char>(raw_[offset_ + byte]);
    }
    offset_ += size;
    switch (type) {
      case Type::int8: return static_cast<std::int8_t>(bits);
      case Type::uint8: return static_cast<std::uint8_t>(bits);
      case Type::int16: return static_cast<std::int16_t>(bits);
      case Type::uint16: return static_cast<std::uint16_t>(bits);
      case Type::int32: return static_cast<std::int32_t>(bits);
      case Type::uint32: return static_cast<std::uint32_t>(bits);
      case Type::float32: return std::bit_cast<float>(static_cast<std::uint32_t>(bits));
      case Type::float64: return std::bit_cast<double>(bits);
    }
    return 0.0;
  }

  //! Bytes (binary) or tokens (ascii) left: a bound on how many values can still come.
  size_t remaining() const { return format_ == Format::ascii ? raw_.size() : raw_.size() - offset_; }

 private:
  double ascii_value(Type type) {
    if (!problem_.empty()) return 0.0;
    if (token_ >= tokens_.size()) {
      problem_ = "the line ends before the element's properties do";
      return 0.0;
    }
    const std::string_view token = tokens_[token_++];
    if (is_integer(type)) {
      long long v = 0;
      if (!parse_integer(token, v)) {
        problem_ = "'" + std::string(token) + "' is not an integer";
        return 0.0;
      }
      // As in a binary file, a value is one of its type: a larger one would also not convert
      // back from double exactly (or at all, past 2^63).
      if (!fits(type, v)) {
        problem_ = "'" + std::string(token) + "' is out of the range of its property's type";
        return 0.0;
      }
      return static_cast<double>(v);
    }
    return parse_coordinate(token, line(), path_);
  }
  std::string_view raw_;
  Format format_;
  size_t offset_;
  const std::string& path_;
  std::vector<std::string_view> lines_;
  int header_lines_ = 0;
  size_t line_ = 0;
  std::vector<std::string_view> tokens_;
  size_t token_ = 0;
  std::string problem_;
};

bool is_index_list(const Property& p) { return p.list && (p.name == "vertex_indices" || p.name == "vertex_index"); }

// Appends the triangles of one strip (-1 restarts it), alternating the winding as strips do.
void add_strip(const std::vector<int>& strip, PolygonSoup& soup, int& record) {
  size_t start = 0;
  while (start < strip.size()) {
    size_t end = start;
    while (end < strip.size() && strip[end] != -1) ++end;
    for (size_t i = start; i + 2 < end; ++i) {
      const bool odd = (i - start) % 2 == 1;
      const int a = strip[odd ? i + 1 : i], b = strip[odd ? i : i + 1], c = strip[i + 2];
      if (a == b || b == c || a == c) continue;  // a seam between two pieces of the strip
      soup.polygons.push_back({a, b, c});
      soup.polygon_record.push_back(record++);
    }
    start = end + 1;
  }
}

}  // namespace

void read_ply(std::string_view raw, PolygonSoup& soup) {
  const Header header = parse_header(raw, soup.path);
  BodyReader body(raw, header, soup.path);
  int record = 0;
  for (const Element& element : header.elements) {
    const bool vertices = element.name == "vertex", faces = element.name == "face", strips = element.name == "tristrips";
    std::array<int, 3> axis = {-1, -1, -1};
    for (size_t p = 0; p < element.properties.size(); ++p)
      for (int k = 0; k < 3; ++k)
        if (!element.properties[p].list && element.properties[p].name == std::string(1, static_cast<char>('x' + k)))
          axis[k] = static_cast<int>(p);
    if (vertices && (axis[0] < 0 || axis[1] < 0 || axis[2] < 0))
      throw InputError(soup.path + ": the PLY vertex element lacks an x, y or z property");
    // Every instance takes at least one byte or token: a larger count cannot be right.
    if (static_cast<unsigned long long>(element.count) > body.remaining())
      throw InputError(soup.path + ": PLY element '" + element.name + "' announces " + std::to_string(element.count) +
                       " instances, more than the file can hold");
    if (vertices) soup.positions.reserve(soup.positions.size() + element.count);
    for (long long i = 0; i < element.count; ++i) {
      body.begin_instance(element, i);
      Vec3 position = Vec3::Zero();
      std::vector<int> indices;
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.list) {
          const double v = body.value(property.type, element);
          for (int k = 0; k < 3; ++k)
            if (axis[k] == static_cast<int>(p)) position[k] = v;
          continue;
        }
        const double count = body.value(property.count_type, element);
        if (count < 0 || count > static_cast<double>(body.remaining()))
          throw InputError(soup.path + ": PLY element '" + element.name + "' " + std::to_string(i) +
                           ": bad list count " + std::to_string(count));
        const bool wanted = (faces || strips) && is_index_list(property);
        if (wanted && !is_integer(property.type))
          throw InputError(soup.path + ": PLY " + property.name + " must be a list of an integer type");
        for (long long k = 0; k < static_cast<long long>(count); ++k) {
          const double v = body.value(property.type, element);
          if (wanted) indices.push_back(stored_index(static_cast<long long>(v)));
        }
      }
      if (vertices) {
        if (!body.problem().empty())
          throw InputError(soup.path + ": line " + std::to_string(body.line()) + ": bad PLY vertex: " + body.problem());
        soup.positions.push_back(position);
      } else if (faces) {
        const std::string problem = !body.problem().empty() ? body.problem()
                                    : indices.size() < 3
                                        ? "a face needs three vertices (" + std::to_string(indices.size()) + " given)"
                                        : "";
        add_face_record(soup, record, header.format == Format::ascii ? body.line() : -1, std::move(indices), problem);
      } else if (strips) {
        if (!body.problem().empty())
          throw InputError(soup.path + ": line " + std::to_string(body.line()) + ": bad PLY triangle strip: " + body.problem());
        add_strip(indices, soup, record);
      }
    }
  }
}

}  // namespace fa::io
