#include "apps/pipeline/results_file.hpp"

#include <fstream>

#include "core/errors.hpp"

namespace fa {

ResultsFile read_results(const std::string& path, bool allow_truncated_end) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open results file");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ResultsFile file;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json record = nlohmann::json::parse(lines[i], nullptr, /*allow_exceptions=*/false);
    const bool last = i + 1 == lines.size();
    if (record.is_discarded()) {
      if (last && allow_truncated_end) {
        file.truncated_last_line = true;
        break;
      }
      throw InputError(path + ":" + std::to_string(i + 1) + ": not a JSON object");
    }
    if (!record.is_object() || !record.contains("run") || !record["run"].is_string())
      throw InputError(path + ":" + std::to_string(i + 1) + ": a result needs a string \"run\" id");
    file.records.push_back(std::move(record));
  }
  return file;
}

std::vector<nlohmann::json> read_results(const std::vector<std::string>& paths) {
  std::vector<nlohmann::json> records;
  for (const std::string& path : paths)
    for (nlohmann::json& record : read_results(path).records) records.push_back(std::move(record));
  return records;
}

}  // namespace fa
