#pragma once
// How the grid packer sets a chart up before rasterizing it: one scale for the chart (its UV area
// made equal to its 3D area, bounded for nearly collapsed maps) and one or more base frames, each
// a rotation of the chart with its bounding box moved to the origin. The first base angle aligns
// the minimum-area bounding rectangle with the axes (one of its sides lies along a convex hull
// edge); further ones split the quarter turn after it evenly, since the grid's own quarter turns
// give the rest. Cost: O(#F + h^2) per chart, h the hull size.

#include <vector>

#include "core/chart.hpp"
#include "solvers/pack/chart_outline.hpp"

namespace fa {

//! How a chart may be turned before it is placed.
enum class ChartRotation {
  Free,     //!< turned to its base angles (the first aligns its minimum-area rectangle), then 90° steps
  Quarter,  //!< only multiples of 90° (the grid's own symmetries)
  None,     //!< kept as the parameterizer laid it out
};

//! How the charts are scaled relative to each other before packing.
enum class ChartScale {
  Uniform,  //!< every chart's UV area is made equal to its 3D area: one texel density everywhere
  Keep,     //!< the relative sizes the parameterizer produced are kept
};

//! One base frame of a chart: local = linear * uv - origin, inside [0, extent].
struct ChartFrame {
  Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
  Vec2 origin = Vec2::Zero();
  Vec2 extent = Vec2::Zero();
};

struct PreparedChart {
  int index = 0;                   //!< in the packer's input
  std::vector<ChartFrame> frames;  //!< one per base angle; frames[0] is the default turn
  double area = 0.0;               //!< of the input triangles, in local units
  bool rotated = false;            //!< frames[0] turns the chart
  int square_frame = -1;           //!< the frame turned to the smallest bounding square (box), if any
  std::vector<int> input_faces;
  ChartOutline outline;  //!< of the input faces, for rasterizing them at each scale
};

//! Most base frames a chart gets (variation / 8 indexes them, cell_canvas's kMaxVariations).
constexpr int kMaxBaseAngles = 8;

//! Sets `chart` up with `angles` base frames (1 without rotation: Quarter and None keep the
//! parameterizer's turn), and with 1 < angles < kMaxBaseAngles one more, turned to the smallest
//! bounding box of the texture's shape (`aspect` = width / height; a square for 1), unless that
//! is within a degree of one of them (`square_frame`). A chart without input faces gets no frame.
PreparedChart prepare_chart(const ChartUV& chart, int index, ChartScale chart_scale, ChartRotation rotation,
                            int angles, double aspect);

//! The cells (row-major, width x height) that the input triangles of `chart` touch in `frame` at
//! `scale` cells per local unit (conservative rasterization; from the outline when it is oriented).
std::vector<std::uint8_t> rasterize_frame(const ChartUV& chart, const PreparedChart& prepared,
                                          const ChartFrame& frame, double scale, int& width, int& height);

}  // namespace fa
