#pragma once
// The published figures of Zhang, Mischaikow & Turk 2005, Tables I and II, transcribed from the
// paper (../shared/paper), so that `featureatlas table` can put them beside ours.

#include <optional>
#include <string>
#include <vector>

namespace fa {

//! A row of Table I: average stretch (Green-Lagrange) and times on a 2.4 GHz PC.
struct PaperTable1Row {
  std::string model;  //!< as printed, e.g. "Buddha (large)"
  int polygons;
  int patches;
  double stretch_green_lagrange;
  int patch_creation_seconds;   //!< printed as minutes:seconds
  int patch_unfolding_seconds;  //!< printed as minutes:seconds
};

//! A row of Table II: optimization guided by Sander's metric against Green-Lagrange.
struct PaperTable2Row {
  std::string model;
  double sander_stretch_sander, sander_stretch_green_lagrange;  //!< Sander's L2 after each optimization
  double gl_stretch_sander, gl_stretch_green_lagrange;          //!< Green-Lagrange after each
  double packing_sander, packing_green_lagrange;
  double image_error_percent_128, image_error_percent_256;  //!< 100 (E_Sander - E_GL) / E_GL
};

const std::vector<PaperTable1Row>& paper_table1();
const std::vector<PaperTable2Row>& paper_table2();

//! The paper's model for one of our mesh files, by file stem: "bunny", "cow", "dinosaur",
//! "dragon" or "Buddha" when the stem starts with it (or "dino"); nullopt for a model the paper
//! does not have (the shared rabbit is a stand-in, not the paper's Cyberware rabbit).
std::optional<std::string> paper_model_of(const std::string& file_stem);

//! The Table I row of `model` whose polygon count is nearest `polygons` (the paper has a normal
//! and a large Buddha and dragon); nullptr when the model is not in the table.
const PaperTable1Row* paper_table1_row(const std::string& model, int polygons);
const PaperTable2Row* paper_table2_row(const std::string& model);

}  // namespace fa
