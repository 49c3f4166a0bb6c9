#pragma once
// Charts of a small component bounded by its sharp creases (issue 21). Components too small for
// the paper's features (a soup's pieces, the parts of an assembly: boxes, plates, brackets) used
// to become one chart each, cut open by the disk-cut baseline: a box slit along one path unfolds
// with GL stretch in the units, where its six flat faces unfold with none. Here faces are grown
// into regions across edges that are not sharp, each region's normals within a cone of its first
// face's; neighbouring regions are joined where the union still unfolds without stretch, and
// every region is cut into a disk where it is not one. A box gives two strips of three faces, a
// capped cylinder its caps and its side. Regions under a small share of the area (fillets,
// chamfers, the slivers of a coarse tessellation) then join a neighbour within a normal cone. The
// feature segmenter uses it for large man-made components too with `man_made_charts: creases`
// (segmenters/crease_profile.hpp).

#include <optional>

#include "core/chart.hpp"

namespace fa {

struct CreaseChartOptions {
  //! Edges whose dihedral angle (between the two faces' normals) exceeds this many degrees are
  //! sharp: charts never grow across them (default 40: a box's 90° and a hexagonal prism's 60°
  //! are creases; a cylinder of 16 or more segments has 22.5° or less between its faces).
  double crease_degrees = 40.0;
  //! A region takes a face only when its normal is within this many degrees of the region's
  //! first face's (default 60), so that a smooth part is cut into pieces of bounded curvature
  //! rather than unfolded whole.
  double cone_degrees = 60.0;
  //! Neighbouring regions are then joined where the union is a disk whose inner vertices all have
  //! 360° of surface angle within this many degrees (default 1; 0 never): such a union unfolds
  //! without stretch, so the join saves a chart and its seam for nothing.
  double developable_degrees = 1.0;
  //! Regions under this share of the component's area are then joined to a neighbour (default
  //! 0.02; 0 never) ...
  double small_region_share = 0.02;
  //! ... where the union keeps the larger region's Euler characteristic and all its normals stay
  //! within this many degrees of their mean (default 60).
  double merge_cone_degrees = 60.0;
};

//! The charts of `component` (connected, oriented, manifold), grown region by region from the
//! largest face not yet taken (ties by index: deterministic), every input face in exactly one
//! chart, each chart a disk; `cut_edges` holds the region borders and the cuts that made a region
//! a disk, as vertex pairs of `component`. Nothing when a region cannot be made a disk (for
//! example one whose boundary touches itself at a vertex): the caller keeps its own charts then.
std::optional<Segmentation> segment_by_creases(const Mesh& component, const CreaseChartOptions& options);

}  // namespace fa
