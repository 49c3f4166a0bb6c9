#pragma once
// A chart's outline in uv, and the grid packer's conservative raster drawn from it. When the
// input triangles all have one orientation, the number of them covering a point equals the
// winding number of their boundary chain around it (interior edges cancel), so their union is the
// set of nonzero winding: the cells it touches are those an outline edge touches plus those whose
// centre has nonzero winding. Drawing that costs O(outline length in cells + filled runs) per
// scale instead of O(#F) triangle rasterizations, which the packer's scale and layout search
// repeats for every frame at every scale it tries. Charts with triangles of both orientations
// (folded maps) are rasterized triangle by triangle.

#include <cstdint>
#include <vector>

#include "core/chart.hpp"

namespace fa {

//! The boundary chain of a chart's input triangles in uv: each edge directed as its triangles
//! run it, with the multiplicity left after opposite copies cancel.
struct ChartOutline {
  struct Edge {
    int from, to, multiplicity;
  };
  std::vector<Edge> edges;
  //! Triangles of zero uv area: they cover no point but touch cells, so they are drawn on their own.
  std::vector<int> degenerate_faces;
  //! Whether all other input triangles have one orientation (else `edges` is empty and the
  //! outline is not used).
  bool oriented = false;
  //! 3D length of the edges that only one input triangle has, degenerate ones included.
  double boundary_length = 0.0;
};

//! The outline of the faces `input_faces` of `chart`. O(#V + #F).
ChartOutline chart_outline(const ChartUV& chart, const std::vector<int>& input_faces);

//! Marks in `cells` (row-major, width x height) every cell that the closed union of the outlined
//! triangles touches, their vertices at `points` (per chart vertex, in cells). \pre outline.oriented.
void rasterize_outline(const ChartOutline& outline, const Mesh& mesh, const std::vector<Vec2>& points, int width,
                       int height, std::vector<std::uint8_t>& cells);

}  // namespace fa
