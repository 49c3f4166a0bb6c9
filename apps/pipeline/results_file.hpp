#pragma once
// The results of a suite: one JSON object per line (JSON Lines), one line per run, written by
// `featureatlas bench` and read by `featureatlas table`, `--resume` and bench/Snakefile.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fa {

struct ResultsFile {
  std::vector<nlohmann::json> records;  //!< one per valid line, in file order
  bool truncated_last_line = false;     //!< the last line was cut off (an interrupted write)
};

//! Reads a results file. A last line that does not parse is reported as truncated only when
//! `allow_truncated_end` is set (a run killed while writing); any other bad line, or a record
//! without a string "run" id, is an InputError naming the file and the line number.
ResultsFile read_results(const std::string& path, bool allow_truncated_end = false);

//! Reads and concatenates several results files (shards), in the order given.
std::vector<nlohmann::json> read_results(const std::vector<std::string>& paths);

}  // namespace fa
