#pragma once
// The format readers behind read_polygon_soup (mesh_io.hpp), and the text scanning they share.
// They are the project's own rather than a library's so that nothing passes through float:
// coordinates written as text are read to the nearest double (std::from_chars), binary ones are
// widened exactly, and every face record reaches the soup or the list of skipped records (a
// generic reader drops faces silently, which would break the face → input face map).

#include <string>
#include <string_view>
#include <vector>

#include "core/mesh_io.hpp"

namespace fa::io {

//! The lines of `text` one at a time, without their '\n' (and '\r'); the last line may be empty.
//! For files too large to hold a list of their lines beside them.
class LineScanner {
 public:
  explicit LineScanner(std::string_view text) : text_(text) {}
  //! The next line into `line`; false once every line was given.
  bool next(std::string_view& line);

 private:
  std::string_view text_;
  size_t start_ = 0;
};
//! Every line of `text`, as LineScanner gives them.
std::vector<std::string_view> split_lines(std::string_view text);
//! The whitespace-separated words of `line`.
std::vector<std::string_view> split_tokens(std::string_view line);
//! The same into `tokens` (cleared first), whose storage a reader reuses from line to line.
void split_tokens(std::string_view line, std::vector<std::string_view>& tokens);
//! True when the whole token is a decimal integer (a leading '+' allowed); sets `value`.
bool parse_integer(std::string_view token, long long& value);
//! A coordinate: the whole token a decimal number, to the nearest double.
//! \throw InputError naming `path` and `line` when it is not a number or not finite.
double parse_coordinate(std::string_view token, size_t line, const std::string& path);

//! A vertex index of the file as the soup stores it: out of range stays out of range (validation
//! reports it), only what int cannot hold is capped.
int stored_index(long long index);
//! One face record: its polygon when `problem` is empty, else a skipped record with the problem
//! and `line`; either way `record` (the face record number) advances.
void add_face_record(PolygonSoup& soup, int& record, int line, std::vector<int> polygon, const std::string& problem);

//! Each reader fills soup.positions, polygons, polygon_record and skipped_records from the
//! file's bytes. \throw InputError naming soup.path for what cannot be read at all.
void read_obj(std::string_view bytes, PolygonSoup& soup);
void read_off(std::string_view bytes, PolygonSoup& soup);
void read_ply(std::string_view bytes, PolygonSoup& soup);
void read_stl(std::string_view bytes, PolygonSoup& soup);
//! glTF 2.0, JSON or binary (told apart by the bytes); soup.path's folder holds external buffers.
void read_gltf(std::string_view bytes, PolygonSoup& soup);

}  // namespace fa::io

namespace fa {

//! What read_polygon_soup does with a file's bytes once read: parses `bytes` as `format` ("obj",
//! "off", "ply", "stl", "gltf" or "glb"; STL and glTF welded), naming `path` in errors. For callers that hold the bytes
//! already (the fuzzers of bench/fuzz).
//! \throw InputError naming `path` when the format is unknown or the parser rejects the bytes.
PolygonSoup parse_polygon_soup(std::string_view bytes, const std::string& format, const std::string& path);

}  // namespace fa
