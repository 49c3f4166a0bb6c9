#pragma once
// Slicing long charts before packing. A chart whose minimum-area bounding rectangle is several
// times longer than wide (an unrolled torus or limb, a face unfolded in one piece) fills at most
// that rectangle's share of the square it is packed into: the torus's single chart covers a third
// of its atlas. Cut across its long side into pieces of about square outline, the same map packs
// far denser, at the price of the new seams. The map itself is kept: every piece has its chart's
// uv, so no stretch changes, and the pieces are only moved by the packer.

#include <nlohmann/json.hpp>
#include <vector>

#include "core/chart.hpp"
#include "core/progress.hpp"
#include "solvers/pack/packer.hpp"

namespace fa {

struct ChartSlicingOptions {
  //! Charts whose minimum-area bounding rectangle is at least this many times longer than wide
  //! are sliced (default 1.5; 0 never, and no end strips either).
  double min_aspect = 1.5;
  //! ... and that hold at least this share of the atlas's surface area (default 0.03): a small
  //! long chart fits between the large ones and costs the packing nothing.
  double min_area_share = 0.03;
  //! At most this many pieces per chart (default 8).
  int max_pieces = 8;
  //! At least this many faces per piece (default 100): through a chart of a few large triangles
  //! (a CAD part's flat faces) the cut is a zigzag along their edges, whose seams cost more image
  //! error than the denser packing gains (multibody: packing 0.50 → 0.87, image RMS 128 +9 %).
  int min_piece_faces = 100;
  //! The sliced charts are kept only when they pack at least this much denser, relative to the
  //! charts whole (default 0.05): each cut is a seam, and below it the seams cost more image
  //! error than the texels gained (bunny: packing +0.4 %, image RMS 128 +3.7 %; the dinosaur +2 %
  //! and +2.5 %; Buddha +9 % and −7.5 %).
  double min_gain = 0.05;
  //! A chart that holds at least `strip_area_share` of the surface (default 0.5; 0 never) and whose
  //! minimum-area rectangle is at least `strip_aspect` times longer than wide (default 1.2) is also
  //! tried with one strip cut off an end (cut_end_strips), kept under the same min_gain. Such a
  //! chart sets the size of the square on its own, and a face scan unfolded in one piece (aspect
  //! 1.47) is too short for slabs: packing 0.54 → 0.76, image RMS −21 % at 128 and 256. On charts
  //! that share the square with others as large the strip was a loss or no gain (eight.off: packing
  //! +9 %, image RMS +0.4 %), for one more layout each.
  double strip_area_share = 0.5;
  double strip_aspect = 1.2;
};

//! The packer section's keys slice_aspect, slice_area_share, slice_max_pieces,
//! slice_min_piece_faces, slice_min_gain, slice_strip_area_share and slice_strip_aspect
//! (ChartSlicingOptions' fields), removed from `packer_section` so that the packer plug-in does not
//! see them. \throw ConfigError for a value out of range or of the wrong type.
ChartSlicingOptions take_chart_slicing_options(YAML::Node& packer_section);

//! The result of slice_long_charts: the charts after slicing and, per chart, the index of the
//! input chart it came from.
struct SlicedCharts {
  std::vector<ChartUV> charts;
  std::vector<int> parent;
  int sliced = 0;  //!< input charts that were cut
  std::vector<int> pieces;  //!< per input chart, the slabs it was cut into (1: kept whole)
};

//! Cuts every chart that options select into round(aspect / piece_aspect) slabs (at least 2, at
//! most max_pieces and one per min_piece_faces faces) by straight lines across the long side of its minimum-area rectangle, each
//! face going to the slab its uv centroid lies in; a slab that falls apart gives several pieces. A
//! chart is kept whole when a piece (with its filler faces) would not be a topological disk or
//! would hold no input face. Pieces keep the chart's uv, profile, region and tracking.
//! Deterministic.
SlicedCharts slice_long_charts(const std::vector<ChartUV>& charts, const ChartSlicingOptions& options,
                               double piece_aspect = 1.0);

//! Cuts one strip off an end of every chart that the strip options select, across the long side of
//! its minimum-area rectangle, of the width w = (W − H) / 2 that lets the strip, turned, lie along
//! the rest's long side with the two filling a square (for a W × H rectangle); off the end whose
//! strip holds more of the chart's uv area. Each face goes to the side of its uv centroid; as in
//! slice_long_charts a side that falls apart gives several pieces and a chart whose pieces are not
//! all disks with an input face stays whole. Deterministic.
SlicedCharts cut_end_strips(const std::vector<ChartUV>& charts, const ChartSlicingOptions& options);
//! Packs `charts` with `packer`, and when slicing cuts any of them, packs the sliced charts as well,
//! with pieces aiming at aspects 1, 1.5 and 2 (a strip three times longer than wide packs densest
//! in two pieces, stacked, not in three squares in a row), and with an end strip off each chart
//! cut_end_strips selects, and keeps the densest of those if it
//! is min_gain denser than the whole charts (efficiency, the packer's figure): then `charts` and
//! `chart_component` (one entry per chart, carried to its pieces) are replaced. Returns the
//! packer's figures of the layout kept, with `sliced_charts` (input charts cut, 0 if none).
nlohmann::json pack_slicing_long_charts(const Packer& packer, const ChartSlicingOptions& options,
                                        std::vector<ChartUV>& charts, std::vector<int>& chart_component,
                                        Progress& progress);

}  // namespace fa
