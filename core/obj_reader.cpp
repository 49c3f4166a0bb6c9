// Wavefront OBJ: `v` lines (x y z, anything after ignored) and `f` lines (vertex references
// `i`, `i/t`, `i//n`, `i/t/n`; negative ones count back from the last vertex or normal read);
// `vn`, `mtllib` and `usemtl` are kept in PolygonSoup::obj for the atlas to carry over. Other
// statements (vt, groups, smoothing, lines, points) do not matter for the atlas.

#include <algorithm>

#include "core/errors.hpp"
#include "core/mesh_readers.hpp"

namespace fa::io {

void read_obj(std::string_view raw, PolygonSoup& soup) {
  // A backslash at the end of a line continues it on the next. Most files have none, and they
  // are read in place (a copy of a large file would double what reading it costs).
  const bool continued = raw.find("\\\n") != std::string_view::npos || raw.find("\\\r\n") != std::string_view::npos;
  std::string joined;
  std::vector<int> line_of_joined{1};  // 1-based source line of each joined line
  if (continued) {
    joined.reserve(raw.size());
    int source_line = 1;
    for (size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '\\' && i + 1 < raw.size() &&
          (raw[i + 1] == '\n' || (raw[i + 1] == '\r' && i + 2 < raw.size() && raw[i + 2] == '\n'))) {
        i += raw[i + 1] == '\r' ? 2 : 1;
        ++source_line;
        joined.push_back(' ');
        continue;
      }
      joined.push_back(raw[i]);
      if (raw[i] == '\n') line_of_joined.push_back(++source_line);
    }
  }
  // Line by line: a list of a large file's lines would cost what its faces do.
  LineScanner lines(continued ? std::string_view(joined) : raw);
  int record = 0;
  int material = -1;
  PolygonSoup::ObjAttributes& obj = soup.obj;
  std::vector<std::string_view> tokens;
  std::vector<int> normals;  // of the face being read; reused, as most faces have none
  std::string_view text;
  for (size_t l = 0; lines.next(text); ++l) {
    split_tokens(text, tokens);
    if (tokens.empty()) continue;
    const int line = continued ? line_of_joined[std::min(l, line_of_joined.size() - 1)] : static_cast<int>(l + 1);
    if (tokens[0] == "v") {
      if (tokens.size() < 4)
        throw InputError(soup.path + ": line " + std::to_string(line) + ": a vertex needs three coordinates");
      soup.positions.emplace_back(parse_coordinate(tokens[1], line, soup.path), parse_coordinate(tokens[2], line, soup.path),
                                  parse_coordinate(tokens[3], line, soup.path));
    } else if (tokens[0] == "vn") {
      if (tokens.size() < 4)
        throw InputError(soup.path + ": line " + std::to_string(line) + ": a normal needs three coordinates");
      obj.normals.emplace_back(parse_coordinate(tokens[1], line, soup.path), parse_coordinate(tokens[2], line, soup.path),
                               parse_coordinate(tokens[3], line, soup.path));
    } else if (tokens[0] == "mtllib") {
      if (tokens.size() > 1) {
        // The rest of the line: a file name may hold spaces.
        const std::string_view rest = text.substr(static_cast<size_t>(tokens[1].data() - text.data()));
        obj.material_libraries.emplace_back(rest.substr(0, rest.find_last_not_of(" \t") + 1));
      }
    } else if (tokens[0] == "usemtl") {
      const std::string name = tokens.size() > 1 ? std::string(tokens[1]) : std::string();
      const auto known = std::find(obj.materials.begin(), obj.materials.end(), name);
      material = static_cast<int>(known - obj.materials.begin());
      if (known == obj.materials.end()) obj.materials.push_back(name);
    } else if (tokens[0] == "f") {
      std::vector<int> polygon;
      polygon.reserve(tokens.size() - 1);
      normals.clear();
      std::string problem;
      const long long vertices = static_cast<long long>(soup.positions.size());
      const long long normal_count = static_cast<long long>(obj.normals.size());
      for (size_t t = 1; t < tokens.size() && problem.empty(); ++t) {
        const std::string_view index = tokens[t].substr(0, tokens[t].find('/'));
        long long value = 0;
        if (!parse_integer(index, value) || value == 0) {
          problem = "vertex reference '" + std::string(tokens[t]) + "' is not a valid index";
          break;
        }
        polygon.push_back(stored_index(value < 0 ? vertices + value : value - 1));
        // i//n or i/t/n: a normal that does not exist is left out rather than an error (the
        // atlas does not need it).
        const size_t second_slash = tokens[t].find('/', index.size() + 1);
        long long n = 0;
        const bool has_normal = second_slash != std::string_view::npos && parse_integer(tokens[t].substr(second_slash + 1), n);
        const long long normal = n < 0 ? normal_count + n : n - 1;
        normals.push_back(has_normal && normal >= 0 && normal < normal_count ? static_cast<int>(normal) : -1);
      }
      if (problem.empty() && polygon.size() < 3)
        problem = "a face needs three vertex references (" + std::to_string(polygon.size()) + " given)";
      if (problem.empty()) {
        obj.polygon_material.push_back(material);
        const bool any_normal = std::any_of(normals.begin(), normals.end(), [](int n) { return n >= 0; });
        obj.polygon_normals.push_back(any_normal ? normals : std::vector<int>{});
      }
      add_face_record(soup, record, line, std::move(polygon), problem);
    }
  }
}

}  // namespace fa::io
