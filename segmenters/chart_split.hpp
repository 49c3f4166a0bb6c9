#pragma once
// One chart cut in two, for the distortion budget (apps/pipeline/chart_budget.hpp): the
// flat-ellipsoid split of §3.5 applied to a disk instead of a closed feature region. The sites are
// the chart's two extreme vertices along one of its principal axes (surface covariance; by default
// the axis of largest extent), and every face goes to the geodesic Voronoi region of the nearer
// site, grown as disks (grow_disk_regions). A flattening stretches a chart most where it is longest
// or most curved across, so the cut runs across the chart's length. Cost: two fast marchings and
// one region growing, O(#F log #F).

#include <vector>

#include "core/chart.hpp"
#include "core/geodesic_solver.hpp"
#include "segmenters/seam_straightening.hpp"

namespace fa {

struct ChartSplitOptions {
  //! The principal axis the sites are extreme along: 0 the one of largest extent (default), 1 the
  //! second, 2 the third.
  int axis = 0;
  GeodesicBackend backend = GeodesicBackend::FastMarching;  //!< for the Voronoi regions
  //! Pieces with fewer input faces (crumbs of the disk-preserving growth) are glued to a
  //! neighbouring piece (merge_small_charts); default 3, as the feature segmenter's min_chart_faces.
  int min_piece_faces = 3;
  //! The border between the pieces straightened within a band (segmenters/seam_straightening.hpp;
  //! off by default, as in the feature segmenter): the Voronoi border is a staircase of edges.
  SeamStraighteningOptions seams;
};

//! The pieces of `chart` (see the file comment), each a topological disk with only the filler it
//! needs (trim_chart_filler), holding the chart's input faces exactly once and keeping its profile
//! and region. The chart alone when it cannot be split: its two sites share a face, or every input
//! face falls into one piece. \pre chart.mesh is a topological disk.
std::vector<Chart> split_chart(const Chart& chart, const ChartSplitOptions& options = {});

}  // namespace fa
