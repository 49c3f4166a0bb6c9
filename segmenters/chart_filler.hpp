#pragma once
// Keeping only the filler a chart needs. Hole filling closes every boundary before segmentation,
// so a chart's cut may run through filled holes, and a chart can end up mostly filler, with its
// input faces in pieces joined only through filler. Filler carries no stretch, but Floater's map
// spreads the chart over its whole area: input triangles at the end of a long filler region are
// crowded together (harmonic maps shrink exponentially along a narrow strip) until their UV area
// is below rounding (inverted_triangles.obj: 9 input faces among 2735 filler faces, four of them
// at relative area 1e-12). The filler a chart needs is what closes the holes of its input faces.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/chart.hpp"

namespace fa {

//! What trim_chart_filler did, for the segmenter's diagnostics.
struct FillerTrimReport {
  int filler_faces_removed = 0;  //!< peeled from the boundary, or joining pieces
  int charts_split = 0;          //!< charts whose input faces became several charts
  int charts_merged = 0;         //!< small charts glued to a neighbour by merge_small_charts
};

//! Removes the filler faces a chart does not need and splits it by its input faces:
//!  1. peels filler faces off the boundary, one at a time, as long as the chart stays a disk (a face
//!     with one boundary edge whose opposite vertex is interior, or with two boundary edges);
//!  2. if the input faces then fall into several edge-connected pieces, each piece becomes a
//!     chart together with the filler components that only it surrounds (holes of that piece);
//!     filler joining pieces or reaching the boundary is dropped. This is done only if every
//!     piece so formed is a disk; otherwise the peeled chart is kept whole.
//! The charts keep the chart's profile, region and tracking. A chart without filler comes back
//! unchanged; a chart without input faces gives no chart (nothing to parameterize).
std::vector<Chart> trim_chart_filler(Chart chart, FillerTrimReport* report = nullptr);

//! Glues every chart with fewer than `min_input_faces` input faces (the pieces of one or two
//! triangles that trim_chart_filler splits off where input faces met only through filler) to a
//! neighbouring chart along the input edges they share, when the union is a topological disk that
//! trim_chart_filler keeps whole (so its filler is still only what it needs). Neighbours are tried
//! by the length of the shared boundary; the smallest charts go first, and merging repeats until
//! nothing changes. A chart no neighbour takes stays as it is. The host keeps its profile and region.
void merge_small_charts(std::vector<Chart>& charts, int min_input_faces, FillerTrimReport* report = nullptr);

//! The input edges on the boundary of `chart`, each as one key of its two input vertices (either
//! order gives the same key), sorted and without repeats: two charts of one component are
//! neighbours when their lists meet.
std::vector<std::uint64_t> boundary_input_edge_keys(const Chart& chart);

//! `host` and `piece` glued along every input edge they share, as merge_small_charts glues them
//! (trimmed of the filler the union does not need; the host's profile and region); nothing when
//! they share no edge, the gluing is inconsistent, the union is not a disk, or trimming splits it.
//! \pre both are charts of one component (their vertex_source names the same mesh).
std::optional<Chart> glue_neighbour_charts(const Chart& host, const Chart& piece);

}  // namespace fa
