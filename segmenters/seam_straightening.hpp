#pragma once
// Seam straightening: the borders between charts that region growing made (the flat and baseball
// Voronoi splits of §3.5, the budget's splits, merged crumbs) follow triangle edges in staircases,
// because a face joins the region that reaches it first. The paper smooths its separating cycles
// by replacing them with a shortest path inside a region around them (§3.3, step 3); this pass does
// the same for every border between two charts: each border curve, between the vertices where it
// meets a third chart, the surface's boundary or a filled hole, is replaced by the shortest edge
// path between its two ends within a band of faces around it, and the faces between the old and
// the new curve change chart. A closed border (two charts sharing one loop) is straightened as two
// halves between two of its vertices, which change from round to round.
// A replacement is kept only when it is strictly shorter, both charts are still topological disks
// and every input face stays in exactly one chart. Only faces whose corners are free (no filler,
// cut inside a chart, third chart or surface boundary at them), or are the curve's two ends, may
// change chart, so a chart's filler stays as it is and the borders with other charts too. Seams inside one chart (a linear
// ellipsoid's cut, already a shortest path) are left as they are.
// Cost per round: one Dijkstra restricted to the band per border curve, and for each kept
// replacement a rebuild and disk check of the two charts: O(#curves * #F log #F) at worst.

#include <vector>

#include <nlohmann/json.hpp>

#include "core/chart.hpp"
#include "core/options.hpp"

namespace fa {

struct SeamStraighteningOptions {
  //! Whether the pass runs (segmenter.seams.straighten; default false). On the five paper models it
  //! shortens the seams by 2-24% with the image error about the same, but the shorter borders
  //! raise the GL stretch of some charts (dragon 0.65 -> 0.90): bench/RESULTS.md, "Seams (issue
  //! 18)". Not in the paper.
  bool straighten = false;
  //! Width of the band: faces whose corners are at most this many edges from the border curve may
  //! change chart (default 4). Wider bands straighten over longer stretches and move more faces.
  int band_rings = 4;
  //! Passes over all borders (default 3); a pass that shortens nothing ends the pass early.
  int rounds = 3;

  //! Reads the `seams` map of a segmenter section (straighten, band_rings, rounds), when present.
  //! \throw ConfigError for a bad value or an unknown key, naming `<where>.seams.<key>`.
  static SeamStraighteningOptions read(OptionReader& segmenter);
};

struct SeamStraighteningReport {
  int rounds = 0;          //!< passes made
  int curves = 0;          //!< border curves examined (over all rounds)
  int straightened = 0;    //!< replacements kept
  int not_disk = 0;        //!< shorter paths refused because a chart would not stay a disk
  double length_before = 0.0;  //!< total 3D length of the borders between charts
  double length_after = 0.0;
  nlohmann::json to_json() const;
};

//! Straightens the borders between `charts` (see the file comment). The charts are those of one
//! connected component, or pieces of one chart: their vertex_source and face_source name the same
//! input mesh, and together they hold each of its faces at most once. Charts keep their order,
//! profile and region; vertex and face order inside a changed chart is not kept.
//! \pre every chart is a topological disk. \post every chart is a topological disk, each input
//! face is in the same number of charts as before (one), and no border is longer than before.
SeamStraighteningReport straighten_seams(std::vector<Chart>& charts, const SeamStraighteningOptions& options = {});

}  // namespace fa
