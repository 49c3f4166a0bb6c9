#pragma once
// Seam straightening: the borders between charts that region growing made (the flat and baseball
// Voronoi splits of §3.5, the budget's splits, merged crumbs) follow triangle edges in staircases,
// because a face joins the region that reaches it first. The paper smooths its separating cycles
// by replacing them with a shortest path inside a region around them (§3.3, step 3); this pass does
// the same for the borders between two charts of one feature region: each border curve, between
// the vertices where it meets a third chart, the surface's boundary or a filled hole, is replaced
// by the shortest edge path between its two ends within a band around it, and the faces between
// the old and the new curve change chart. A closed border (two charts sharing one loop) is
// straightened as two halves between two of its vertices, which change from round to round.
// Borders between feature regions (separating cycles, genus cuts) were shortened when they were
// made and are left alone, and so are seams inside one chart (a linear ellipsoid's cut, a shortest
// path already). A replacement is kept only when it is strictly shorter, both charts are still
// topological disks and every input face stays in exactly one chart. Only faces whose corners are
// free (no filler, cut inside a chart, third chart or surface boundary at them), or are the
// curve's two ends, change chart, so a chart's filler and its borders with other charts stay.
// Cost per round: one Dijkstra restricted to the band per border curve, and for each kept
// replacement a rebuild and disk check of the two charts: O(#curves * #F log #F) at worst.

#include <vector>

#include <nlohmann/json.hpp>

#include "core/chart.hpp"
#include "core/options.hpp"

namespace fa {

struct SeamStraighteningOptions {
  //! Whether the pass runs (segmenter.seams.straighten; default false). On the five paper models it
  //! shortens the seams by 3-31% with the image error no worse, but a jagged border was also a
  //! longer cut, and without it some charts stretch more (GL mean dragon 0.65 -> 0.83, bunny
  //! 0.32 -> 0.36): bench/RESULTS.md, "Seams (issue 18)". Not in the paper.
  bool straighten = false;
  //! Width of the band: only vertices at most this many edges from a border as the segmenter made
  //! it may move (default 2), so that repeated rounds refine a border instead of carrying it away.
  //! Wider bands cut longer corners: shorter seams, more stretch.
  int band_rings = 2;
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
