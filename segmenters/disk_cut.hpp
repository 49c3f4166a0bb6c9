#pragma once
// The baseline segmenter `disk-cut`: every connected component becomes one chart, cut open into
// a topological disk along shortest paths (Erickson & Whittlesey's greedy tree-cotree cut graph,
// "Greedy optimal homotopy and homology generators", SODA 2005). No feature analysis: it stays
// as the comparison for the paper's feature-based segmenter.

#include <array>
#include <vector>

#include "core/chart.hpp"
#include "segmenters/segmenter.hpp"

namespace fa {

//! The edges (vertex pairs, no boundary edges) to cut so that `mesh` — connected, manifold,
//! oriented — becomes a disk. Empty when it already is one.
//!
//! T is the shortest-path tree (Dijkstra along edges) from a root at one end of an approximate
//! diameter; the faces are joined by a maximum spanning tree C of the dual graph, each dual edge
//! weighted by the length of the loop it closes with T, edges of T last (on a closed surface C
//! never crosses T). Cutting along every edge C does not cross gives a disk; dangling branches of
//! that cut graph are pruned (edges with an end of degree one), which keeps it a disk and leaves
//! the 2g shortest-path loops through the root plus the paths joining the boundary loops. On a
//! closed sphere the cut is the diameter path. \throw TopologyError when the mesh is not a
//! connected oriented manifold.
std::vector<std::array<int, 2>> disk_cut_graph(const Mesh& mesh);

//! The Segmenter plug-in `disk-cut`: one chart per component, cut along disk_cut_graph.
class DiskCutSegmenter : public Segmenter {
 public:
  std::string name() const override { return "disk-cut"; }
  Segmentation segment(const Mesh& component, Progress& progress) const override;
};

}  // namespace fa
