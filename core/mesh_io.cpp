#include "core/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/IO/reader/OBJReader.hh>
#include <OpenMesh/Core/IO/reader/OFFReader.hh>
#include <OpenMesh/Core/IO/reader/PLYReader.hh>
#include <OpenMesh/Core/IO/reader/STLReader.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "core/errors.hpp"

namespace fa {
namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::EdgeHandle;

// Receives what OpenMesh's parsers read, without building any connectivity: every polygon is
// kept as written, including the ones a half-edge mesh would refuse or alter.
class PolygonCollector : public OpenMesh::IO::BaseImporter {
 public:
  explicit PolygonCollector(PolygonSoup& soup) : soup_(soup) {}

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return add_vertex(OpenMesh::Vec3d(p)); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    soup_.positions.emplace_back(p[0], p[1], p[2]);
    return VertexHandle(static_cast<int>(soup_.positions.size()) - 1);
  }
  VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3d(0.0, 0.0, 0.0)); }
  void set_point(VertexHandle v, const OpenMesh::Vec3f& p) override {
    if (v.idx() >= 0 && v.idx() < static_cast<int>(soup_.positions.size()))
      soup_.positions[v.idx()] = Vec3(p[0], p[1], p[2]);
  }
  FaceHandle add_face(const VHandles& corners) override {
    std::vector<int>& polygon = soup_.polygons.emplace_back();
    polygon.reserve(corners.size());
    for (const VertexHandle& v : corners) polygon.push_back(v.idx());
    return FaceHandle(static_cast<int>(soup_.polygons.size()) - 1);
  }
  size_t n_vertices() const override { return soup_.positions.size(); }
  size_t n_faces() const override { return soup_.polygons.size(); }
  size_t n_edges() const override { return 0; }

  // Attributes (normals, colours, texture coordinates, status) and half-edge level input (only
  // the .om format uses it) are not needed: the atlas computes its own texture coordinates.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  PolygonSoup& soup_;
};

// While alive, OpenMesh's message streams go into a buffer instead of the terminal: library code
// must not print, and the parser's complaints become part of the error or the report.
class OpenMeshMessageCapture {
 public:
  OpenMeshMessageCapture() {
    for (OpenMesh::mostream* stream : streams()) {
      stream->disconnect(std::cerr);
      stream->disconnect(std::cout);
      stream->connect(buffer_);
    }
  }
  ~OpenMeshMessageCapture() {
    for (OpenMesh::mostream* stream : streams()) {
      stream->flush();
      stream->disconnect(buffer_);
    }
  }
  OpenMeshMessageCapture(const OpenMeshMessageCapture&) = delete;
  OpenMeshMessageCapture& operator=(const OpenMeshMessageCapture&) = delete;

  std::vector<std::string> lines() {
    for (OpenMesh::mostream* stream : streams()) stream->flush();
    std::vector<std::string> result;
    std::istringstream in(buffer_.str());
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) result.push_back(line);
    return result;
  }

 private:
  static std::array<OpenMesh::mostream*, 3> streams() {
    return {&omerr(), &omlog(), &omout()};
  }
  std::ostringstream buffer_;
};

// Twice the signed area of the 2D triangle (a, b, c): positive when counter-clockwise.
double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

bool inside_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return orient2d(a, b, p) >= 0.0 && orient2d(b, c, p) >= 0.0 && orient2d(c, a, p) >= 0.0;
}


// --- Normalization of quirks OpenMesh's parsers trip over -------------------------------------
// The parsers get the file through a stream after these fixes; face records they would drop
// silently (which would break the face → input face map) or misread are taken out here and
// listed as skipped.

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

bool parse_integer(std::string_view token, long long& value) {
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

// Checks that tokens[first .. first+3) are three finite numbers; OpenMesh's parsers silently
// drop or garble a vertex whose coordinate does not parse (nan, inf, a word).
void check_coordinates(const std::vector<std::string_view>& tokens, size_t first, size_t line, const std::string& path) {
  if (tokens.size() < first + 3)
    throw InputError(path + ": line " + std::to_string(line) + ": a vertex needs three coordinates");
  for (size_t k = first; k < first + 3; ++k) {
    const std::string token(tokens[k]);
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size())
      throw InputError(path + ": line " + std::to_string(line) + ": vertex coordinate '" + token + "' is not a number");
    if (!std::isfinite(value))
      throw InputError(path + ": line " + std::to_string(line) + ": vertex has a NaN or infinite coordinate ('" +
                       token + "')");
  }
}

int count_distinct(std::vector<long long> values) {
  std::sort(values.begin(), values.end());
  return static_cast<int>(std::unique(values.begin(), values.end()) - values.begin());
}

// OBJ: joins backslash-continued lines; takes out face records with a non-integer vertex
// reference or fewer than three distinct vertices. Returns the text and the kept record numbers.
std::string normalize_obj(std::string_view raw, PolygonSoup& soup, std::vector<int>& kept_records) {
  std::string joined;
  joined.reserve(raw.size());
  std::vector<int> line_of_joined;  // 1-based source line of each joined line
  int source_line = 1;
  line_of_joined.push_back(1);
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == '\\' && (i + 1 < raw.size() && (raw[i + 1] == '\n' || (raw[i + 1] == '\r' && i + 2 < raw.size() && raw[i + 2] == '\n')))) {
      i += raw[i + 1] == '\r' ? 2 : 1;
      ++source_line;
      joined.push_back(' ');
      continue;
    }
    joined.push_back(raw[i]);
    if (raw[i] == '\n') {
      ++source_line;
      line_of_joined.push_back(source_line);
    }
  }
  std::string out;
  out.reserve(joined.size());
  long long vertices = 0;
  int record = 0;
  const std::vector<std::string_view> lines = split_lines(joined);
  for (size_t l = 0; l < lines.size(); ++l) {
    const std::vector<std::string_view> tokens = split_tokens(lines[l]);
    bool keep = true;
    if (!tokens.empty() && (tokens[0] == "mtllib" || tokens[0] == "usemtl")) {
      keep = false;  // materials do not matter for the atlas; OpenMesh would complain about them
    } else if (!tokens.empty() && tokens[0] == "v") {
      check_coordinates(tokens, 1, line_of_joined[std::min(l, line_of_joined.size() - 1)], soup.path);
      ++vertices;
    } else if (!tokens.empty() && tokens[0] == "f") {
      std::vector<long long> references;
      std::string problem;
      for (size_t t = 1; t < tokens.size() && problem.empty(); ++t) {
        const std::string_view index = tokens[t].substr(0, tokens[t].find('/'));
        long long value = 0;
        if (!parse_integer(index, value) || value == 0)
          problem = "vertex reference '" + std::string(tokens[t]) + "' is not a valid index";
        references.push_back(value < 0 ? vertices + value : value - 1);
      }
      if (problem.empty() && count_distinct(references) < 3)
        problem = "fewer than three distinct vertices (" + std::to_string(tokens.size() - 1) + " references)";
      if (!problem.empty()) {
        soup.skipped_records.push_back({record, line_of_joined[std::min(l, line_of_joined.size() - 1)], problem});
        keep = false;
      } else {
        kept_records.push_back(record);
      }
      ++record;
    }
    if (keep) out.append(lines[l]);
    out.push_back('\n');
  }
  return out;
}

// ASCII OFF: rewrites the file as plain "OFF" with positions and indices only (OpenMesh's OFF
// parser misreads comments, a keyword glued to the counts as in "OFF8 6 12", and per-face
// colours), taking out face records that do not hold a count followed by that many integers.
std::string normalize_ascii_off(std::string_view raw, PolygonSoup& soup, std::vector<int>& kept_records) {
  const std::vector<std::string_view> lines = split_lines(raw);
  bool header_seen = false;
  std::vector<long long> counts;
  std::vector<std::string> vertex_lines, face_lines;
  for (size_t l = 0; l < lines.size(); ++l) {
    std::string_view line = lines[l];
    line = line.substr(0, line.find('#'));
    std::vector<std::string_view> tokens = split_tokens(line);
    if (tokens.empty()) continue;
    if (!header_seen) {
      header_seen = true;
      std::string_view first = tokens[0];
      size_t letters = 0;
      while (letters < first.size() && std::isalpha(static_cast<unsigned char>(first[letters]))) ++letters;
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
          throw InputError(soup.path + ": line " + std::to_string(l + 1) + ": bad OFF header count '" +
                           std::string(token) + "'");
        counts.push_back(value);
      }
      continue;
    }
    if (static_cast<long long>(vertex_lines.size()) < counts[0]) {
      check_coordinates(tokens, 0, l + 1, soup.path);
      std::string vertex_line(tokens[0]);
      for (int k = 1; k < 3; ++k) {
        vertex_line.push_back(' ');
        vertex_line.append(tokens[k]);
      }
      vertex_lines.push_back(std::move(vertex_line));
      continue;
    }
    if (static_cast<long long>(face_lines.size() + soup.skipped_records.size()) >= counts[1]) break;
    const int record = static_cast<int>(face_lines.size() + soup.skipped_records.size());
    long long size = 0;
    std::string problem;
    std::vector<long long> indices;
    if (!parse_integer(tokens[0], size) || size < 0) {
      problem = "face size '" + std::string(tokens[0]) + "' is not a count";
    } else if (static_cast<long long>(tokens.size()) < size + 1) {
      problem = "face of size " + std::to_string(size) + " lists only " + std::to_string(tokens.size() - 1) + " values";
    } else {
      for (long long k = 1; k <= size && problem.empty(); ++k) {
        long long index = 0;
        if (!parse_integer(tokens[k], index)) problem = "vertex index '" + std::string(tokens[k]) + "' is not an integer";
        indices.push_back(index);
      }
      if (problem.empty() && count_distinct(indices) < 3)
        problem = "fewer than three distinct vertices (" + std::to_string(size) + " indices)";
    }
    if (!problem.empty()) {
      soup.skipped_records.push_back({record, static_cast<int>(l + 1), problem});
    } else {
      kept_records.push_back(record);
      std::string face_line(tokens[0]);
      for (long long k = 1; k <= size; ++k) {
        face_line.push_back(' ');
        face_line.append(tokens[k]);
      }
      face_lines.push_back(std::move(face_line));
    }
  }
  if (counts.size() < 2) throw InputError(soup.path + ": the OFF header lacks the vertex and face counts");
  std::string out = "OFF\n" + std::to_string(counts[0]) + " " + std::to_string(face_lines.size()) + " 0\n";
  for (const std::string& line : vertex_lines) out += line + "\n";
  for (const std::string& line : face_lines) out += line + "\n";
  return out;
}

// PLY: checks the header (OpenMesh's parser loops forever on a truncated one) and moves the
// 'format' line right after 'ply', where OpenMesh wants it (some writers put comments first).
std::string normalize_ply(std::string raw, const std::string& path) {
  const size_t header_end = raw.find("end_header");
  if (raw.compare(0, 3, "ply") != 0) throw InputError(path + ": not a PLY file (no 'ply' magic line)");
  if (header_end == std::string::npos) throw InputError(path + ": PLY header without 'end_header'");
  const std::vector<std::string_view> header = split_lines(std::string_view(raw).substr(0, header_end));
  bool has_format = false;
  for (size_t l = 1; l < header.size(); ++l) {
    const std::vector<std::string_view> tokens = split_tokens(header[l]);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    has_format |= keyword == "format";
    if (keyword != "format" && keyword != "comment" && keyword != "obj_info" && keyword != "element" &&
        keyword != "property")
      throw InputError(path + ": PLY header line " + std::to_string(l + 1) + ": unknown keyword '" +
                       std::string(keyword) + "'");
  }
  if (!has_format) throw InputError(path + ": PLY header without a 'format' line");
  const size_t format_start = raw.find("\nformat");
  const size_t first_line_end = raw.find('\n');
  if (format_start == first_line_end) return raw;
  const size_t format_end = raw.find('\n', format_start + 1);
  std::string format_line = raw.substr(format_start, format_end - format_start);
  raw.erase(format_start, format_end - format_start);
  raw.insert(first_line_end, format_line);
  return raw;
}

}  // namespace

std::string file_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool is_supported_mesh_extension(const std::string& extension) {
  return extension == "obj" || extension == "off" || extension == "ply" || extension == "stl";
}

PolygonSoup read_polygon_soup(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(path, error)) throw InputError(path + ": no such file");
  if (fs::is_directory(path, error)) throw InputError(path + ": is a directory, not a mesh file");
  const std::string extension = file_extension(path);
  if (!is_supported_mesh_extension(extension))
    throw InputError(path + ": unknown extension '" + (extension.empty() ? "" : "." + extension) +
                     "' (supported: .obj, .off, .ply, .stl)");
  if (!std::ifstream(path, std::ios::binary).good()) throw InputError(path + ": cannot open the file for reading");
  if (fs::file_size(path, error) == 0) throw InputError(path + ": the file is empty");

  PolygonSoup soup;
  soup.path = path;
  soup.format = extension;
  std::string bytes;
  {
    std::ifstream file(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    if (file.bad()) throw InputError(path + ": read error");
  }
  std::vector<int> kept_records;
  bool records_known = false;
  if (extension == "obj") {
    bytes = normalize_obj(bytes, soup, kept_records);
    records_known = true;
  } else if (extension == "off" && bytes.substr(0, std::min<size_t>(bytes.size(), 64)).find("BINARY") == std::string::npos) {
    bytes = normalize_ascii_off(bytes, soup, kept_records);
    records_known = true;
  } else if (extension == "ply") {
    bytes = normalize_ply(std::move(bytes), path);
  }

  PolygonCollector collector(soup);
  // OpenMesh's readers are process-wide objects with per-read state (the OBJ reader's path and
  // materials), and its message streams are global: one file is parsed at a time.
  static std::mutex parser_mutex;
  const std::lock_guard<std::mutex> parser_lock(parser_mutex);
  OpenMeshMessageCapture capture;
  OpenMesh::IO::Options options;
  // Referencing the readers makes sure they are registered with the IOManager.
  OpenMesh::IO::OBJReader();
  OpenMesh::IO::OFFReader();
  OpenMesh::IO::PLYReader();
  OpenMesh::IO::STLReader();
  std::istringstream stream(std::move(bytes));
  // Binary STL is only recognized from a file name (the reader checks the file size).
  const bool parsed = extension == "stl" ? OpenMesh::IO::IOManager().read(path, collector, options)
                                         : OpenMesh::IO::IOManager().read(stream, extension, collector, options);
  soup.parser_messages = capture.lines();
  if (!parsed) {
    std::string reason = soup.parser_messages.empty() ? "the " + extension + " parser rejected it"
                                                       : soup.parser_messages.front();
    throw InputError(path + ": cannot parse as " + extension + " (" + reason + ")");
  }
  if (!records_known) {
    kept_records.resize(soup.polygons.size());
    for (size_t i = 0; i < kept_records.size(); ++i) kept_records[i] = static_cast<int>(i);
  }
  if (kept_records.size() != soup.polygons.size())
    throw InputError(path + ": the parser returned " + std::to_string(soup.polygons.size()) + " faces for " +
                     std::to_string(kept_records.size()) + " face records (malformed face data)");
  soup.polygon_record = std::move(kept_records);
  if (extension == "stl") {
    const std::vector<int> new_index = weld_identical_positions(soup.positions);
    for (std::vector<int>& polygon : soup.polygons)
      for (int& v : polygon)
        if (v >= 0 && v < static_cast<int>(new_index.size())) v = new_index[v];
  }
  return soup;
}

std::vector<int> weld_identical_positions(std::vector<Vec3>& positions) {
  // Bit-identical comparison on purpose: STL repeats each corner exactly, and welding by a
  // tolerance would merge distinct nearby vertices of fine meshes.
  auto less = [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::map<Vec3, int, decltype(less)> first_index(less);
  std::vector<int> new_index(positions.size());
  std::vector<Vec3> distinct;
  for (size_t v = 0; v < positions.size(); ++v) {
    const auto [it, inserted] = first_index.emplace(positions[v], static_cast<int>(distinct.size()));
    if (inserted) distinct.push_back(positions[v]);
    new_index[v] = it->second;
  }
  positions = std::move(distinct);
  return new_index;
}

std::vector<Face> triangulate_polygon(std::span<const Vec3> positions, std::span<const int> polygon) {
  const int n = static_cast<int>(polygon.size());
  if (n == 3) return {Face{polygon[0], polygon[1], polygon[2]}};

  // Best-fit plane through Newell's normal, which is robust for non-planar and non-convex loops.
  Vec3 normal = Vec3::Zero();
  Vec3 centroid = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3& p = positions[polygon[i]];
    const Vec3& q = positions[polygon[(i + 1) % n]];
    normal += Vec3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                   (p.x() - q.x()) * (p.y() + q.y()));
    centroid += p;
  }
  centroid /= n;
  if (normal.norm() == 0.0) normal = Vec3::UnitZ();
  normal.normalize();
  const Vec3 axis_u = normal.unitOrthogonal();
  const Vec3 axis_v = normal.cross(axis_u);
  std::vector<Vec2> projected(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 d = positions[polygon[i]] - centroid;
    projected[i] = Vec2(d.dot(axis_u), d.dot(axis_v));
  }

  // Ear clipping on the polygon's remaining corners; the Newell normal makes the projected loop
  // counter-clockwise, so an ear is a convex corner with no other corner inside its triangle.
  std::vector<int> remaining(n);
  for (int i = 0; i < n; ++i) remaining[i] = i;
  std::vector<Face> triangles;
  triangles.reserve(n - 2);
  while (remaining.size() > 3) {
    const int m = static_cast<int>(remaining.size());
    int best = -1;
    std::pair<bool, double> best_quality{false, -std::numeric_limits<double>::infinity()};
    for (int i = 0; i < m; ++i) {
      const int a = remaining[(i + m - 1) % m], b = remaining[i], c = remaining[(i + 1) % m];
      const double turn = orient2d(projected[a], projected[b], projected[c]);
      bool is_ear = turn > 0.0;
      for (int j = 0; is_ear && j < m; ++j) {
        const int other = remaining[j];
        if (other == a || other == b || other == c) continue;
        if (inside_triangle(projected[other], projected[a], projected[b], projected[c])) is_ear = false;
      }
      // Among proper ears take the fattest one (avoids slivers); without any proper ear (a
      // self-intersecting loop) take the corner that turns most to the left.
      const double scale = (projected[a] - projected[b]).squaredNorm() + (projected[c] - projected[b]).squaredNorm();
      const std::pair<bool, double> quality{is_ear, scale > 0.0 ? turn / scale : 0.0};
      if (best < 0 || quality > best_quality) {
        best_quality = quality;
        best = i;
      }
    }
    const int a = remaining[(best + m - 1) % m], b = remaining[best], c = remaining[(best + 1) % m];
    triangles.push_back({polygon[a], polygon[b], polygon[c]});
    remaining.erase(remaining.begin() + best);
  }
  triangles.push_back({polygon[remaining[0]], polygon[remaining[1]], polygon[remaining[2]]});
  return triangles;
}

}  // namespace fa
