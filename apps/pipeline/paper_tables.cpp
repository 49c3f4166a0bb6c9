#include "apps/pipeline/paper_tables.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace fa {
namespace {

constexpr int mmss(int minutes, int seconds) {
  return 60 * minutes + seconds;
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

//! "Buddha (large)" -> "buddha".
std::string base_model(const std::string& printed) {
  return lower(printed.substr(0, printed.find(' ')));
}

}  // namespace

const std::vector<PaperTable1Row>& paper_table1() {
  static const std::vector<PaperTable1Row> rows = {
      {"Buddha", 20000, 28, 1.56, mmss(6, 32), mmss(27, 29)},
      {"Buddha (large)", 100000, 16, 1.27, mmss(39, 25), mmss(168, 43)},
      {"bunny", 10000, 6, 0.23, mmss(1, 7), mmss(8, 28)},
      {"cow", 10524, 29, 0.28, mmss(2, 15), mmss(4, 1)},
      {"dinosaur", 10636, 14, 0.25, mmss(1, 37), mmss(5, 53)},
      {"dragon", 20000, 24, 0.83, mmss(3, 0), mmss(16, 23)},
      {"dragon (large)", 100000, 39, 0.49, mmss(38, 0), mmss(124, 32)},
      {"feline", 10000, 41, 0.22, mmss(2, 31), mmss(2, 32)},
      {"feline (large)", 10000, 46, 0.29, mmss(32, 57), mmss(109, 27)},
      {"horse", 10000, 27, 0.22, mmss(1, 30), mmss(3, 21)},
      {"Venus", 10000, 2, 0.17, mmss(0, 11), mmss(11, 38)},
      {"rabbit", 10000, 8, 0.24, mmss(0, 53), mmss(4, 50)},
  };
  return rows;
}

const std::vector<PaperTable2Row>& paper_table2() {
  static const std::vector<PaperTable2Row> rows = {
      {"Buddha", 1.27, 1.18, 26.80, 1.56, 0.67, 0.68, 8.28, 10.77},
      {"bunny", 1.13, 1.02, 3.92, 0.23, 0.60, 0.65, 14.46, 10.93},
      {"cow", 1.11, 1.03, 3.07, 0.28, 0.73, 0.65, 1.89, 1.62},
      {"dinosaur", 1.07, 1.03, 1.55, 0.25, 0.59, 0.66, 13.22, 5.16},
      {"dragon", 1.26, 1.13, 13.78, 0.83, 0.67, 0.67, 11.14, 12.84},
      {"feline", 1.10, 1.02, 1.73, 0.22, 0.66, 0.64, 7.25, 3.46},
      {"horse", 1.09, 1.03, 1.65, 0.22, 0.67, 0.66, 5.57, 0.93},
      {"Venus", 1.10, 1.02, 2.99, 0.17, 0.59, 0.66, 16.29, 15.26},
      {"rabbit", 1.12, 1.03, 3.00, 0.24, 0.68, 0.65, 8.73, 4.54},
  };
  return rows;
}

std::optional<std::string> paper_model_of(const std::string& file_stem) {
  const std::string stem = lower(file_stem);
  for (const char* model : {"bunny", "cow", "dinosaur", "dragon", "buddha"})
    if (stem.rfind(model, 0) == 0) return model;
  if (stem.rfind("dino", 0) == 0) return "dinosaur";
  return std::nullopt;
}

const PaperTable1Row* paper_table1_row(const std::string& model, int polygons) {
  const PaperTable1Row* best = nullptr;
  for (const PaperTable1Row& row : paper_table1()) {
    if (base_model(row.model) != lower(model)) continue;
    if (!best || std::abs(row.polygons - polygons) < std::abs(best->polygons - polygons)) best = &row;
  }
  return best;
}

const PaperTable2Row* paper_table2_row(const std::string& model) {
  for (const PaperTable2Row& row : paper_table2())
    if (base_model(row.model) == lower(model)) return &row;
  return nullptr;
}

}  // namespace fa
