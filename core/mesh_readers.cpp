#include "core/mesh_readers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/errors.hpp"

namespace fa::io {

bool LineScanner::next(std::string_view& line) {
  if (start_ > text_.size()) return false;
  size_t end = text_.find('\n', start_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(start_, end - start_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  start_ = end + 1;
  return true;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  LineScanner scanner(text);
  for (std::string_view line; scanner.next(line);) lines.push_back(line);
  return lines;
}

namespace {

// std::isspace in the "C" locale, inline: the call per character was a tenth of reading a large OBJ.
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

void split_tokens(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
}

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  split_tokens(line, tokens);
  return tokens;
}

bool parse_integer(std::string_view token, long long& value) {
  if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

double parse_coordinate(std::string_view token, size_t line, const std::string& path) {
  // from_chars gives the double nearest to the decimal text, so a number written back with the
  // shortest text that round-trips (to_chars) is the text that was read.
  std::string_view digits = token;
  if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  auto where = [&] { return path + ": line " + std::to_string(line) + ": "; };
  if (end != digits.data() + digits.size() || (error != std::errc() && error != std::errc::result_out_of_range))
    throw InputError(where() + "vertex coordinate '" + std::string(token) + "' is not a number");
  if (error == std::errc::result_out_of_range || !std::isfinite(value))
    throw InputError(where() + "vertex has a NaN or infinite coordinate ('" + std::string(token) + "')");
  return value;
}

int stored_index(long long index) { return static_cast<int>(std::clamp<long long>(index, -2, 1LL << 30)); }

void add_face_record(PolygonSoup& soup, int& record, int line, std::vector<int> polygon, const std::string& problem) {
  if (problem.empty()) {
    soup.polygons.push_back(std::move(polygon));
    soup.polygon_record.push_back(record);
  } else {
    soup.skipped_records.push_back({record, line, problem});
  }
  ++record;
}

}  // namespace fa::io
