#pragma once
// The invariants every chart map must satisfy after unfolding: finite coordinates, no flipped
// (or degenerate, or nearly collapsed) chart triangle, and a boundary that does not cross itself.
// Together these mean the map is an embedding of the chart (no overlap inside a chart) that
// survives rounding.

#include <array>
#include <string>
#include <vector>

#include "core/chart.hpp"

namespace fa {

struct EmbeddingCheckOptions {
  //! An input face whose UV area, at the chart's own scale, is at most this fraction of its 3D
  //! area is negligible: ρ_c²·A_UV ≤ min_area_ratio·A_3D, with ρ_c² = ΣA_3D / Σ|A_UV| over the
  //! chart's input faces (eq. 16 for one chart). Default 1e-10: a chart the check accepts stays
  //! above the atlas statistics' degenerate ratio (1e-12, metrics/atlas_stats.hpp) once the packer
  //! gives all charts one scale, and such a triangle (squeezed 1e-5 times in one direction at
  //! least) is far above the rounding of coordinates in [0,1] (1e-16), which would collapse it.
  double min_area_ratio = 1e-10;
};

struct EmbeddingCheck {
  int non_finite_vertices = 0;   //!< vertices with a NaN or infinite coordinate
  int flipped_triangles = 0;     //!< input (non-filler) faces turning clockwise in UV (exact test)
  int degenerate_triangles = 0;  //!< input faces with collinear UV corners (exact test)
  int negligible_triangles = 0;  //!< positively oriented input faces of negligible UV area (options)
  int boundary_crossings = 0;    //!< pairs of non-adjacent boundary edges that intersect
  bool ok() const {
    return non_finite_vertices == 0 && flipped_triangles == 0 && degenerate_triangles == 0 &&
           negligible_triangles == 0 && boundary_crossings == 0;
  }
  std::string describe() const;
};

//! Signed area of the UV triangle of face t (positive = counter-clockwise).
double signed_uv_area(const std::vector<Vec2>& uv, const Face& t);

//! Checks the map of `chart` (one UV per vertex). Filler faces are scaffold and are not checked;
//! the boundary tested is that of the input faces (outer loop and the loops around holes).
EmbeddingCheck check_embedding(const TrackedMesh& chart, const std::vector<Vec2>& uv,
                               const EmbeddingCheckOptions& options = {});

//! Pairs of non-adjacent segments that intersect (touching counts), among `segments` given as
//! vertex pairs into `points`, by exact predicates. O(n log n + k) by a sweep over x.
int count_segment_crossings(const std::vector<Vec2>& points, const std::vector<std::array<int, 2>>& segments);

//! The pairs of indices into `segments` (smaller first, sorted) that count_segment_crossings counts.
std::vector<std::array<int, 2>> crossing_segment_pairs(const std::vector<Vec2>& points,
                                                       const std::vector<std::array<int, 2>>& segments);

}  // namespace fa
