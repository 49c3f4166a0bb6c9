#pragma once
// Coarse-to-fine unfolding (the paper's future work, §7): a large chart is first unfolded on a
// coarse triangulation of its own surface, and the result, carried over to every vertex, is
// where the optimization of the full chart starts.
//
// Why: from Floater's map, whose triangles near the boundary are strongly compressed, a Newton
// method on Green-Lagrange spends most of its iterations bounded by the first chart triangle that
// would flip, and their number grows with the resolution (30 at 10k faces, over 100 at 100k on
// the bench chart). On a coarse level those iterations are cheap; from the carried-over map the
// full chart needs only a few.
//
// The coarse level's map starts as the restriction of the initial map, which must have a convex
// outer boundary (Floater's circle; otherwise there is no coarse level), and is flip-free by
// construction. Two ways to build it (CoarseLevelKind):
// - edge collapse (default): half-edge collapses of the chart's own triangles, shortest 3D edge
//   first, each allowed only where it keeps a disk (link condition), flips no triangle of the
//   initial map and collapses none in 3D; the outer boundary's vertices collapse only along it, the
//   holes' boundaries stay. Coarse triangles are then pieces of the surface. The filler-only
//   vertices (inside the holes the coarse chart leaves) are located in a Delaunay triangulation of
//   the coarse vertices in the initial map's plane.
// - Delaunay: vertices sampled evenly on the 3D surface (every vertex at least a radius from the
//   ones taken before it, the outer boundary's vertices first), triangulated by Delaunay in the
//   initial map's plane and lifted to 3D. Near Floater's circle, where the initial map is
//   compressed, such triangles join vertices far apart on the surface and cut across it; the
//   segmentation's filler faces are coarsened with the rest and carry stretch on that level.
// Either way every coarse vertex is a fine vertex, and prolong() builds the fine map from the
// coarse optimum at those vertices (see there).
//
// The coarse level is built in coarse_level.cpp, the prolongation and its repairs are in
// prolongation.cpp.

#include <array>
#include <optional>
#include <vector>

#include "solvers/optimize/outlier_relaxation.hpp"
#include "solvers/unfold/unfolding_domain.hpp"
#include "solvers/unfold/unfolding_objective.hpp"

namespace fa {

//! How prolong() places the fine vertices that are not coarse ones.
enum class ProlongationKind {
  //! By the coarse optimum's piecewise-affine map: at the barycentric coordinates the vertex has
  //! in its coarse triangle in the initial map (the map the coarse level started from, composed
  //! with the coarse optimum); flips mended by untangle(), the mean-value prolongation where it
  //! cannot. The start keeps the coarse optimum's quality (kitten_106k: within 1.3–2 times the
  //! fine optimum after the local sweeps on three of four charts, against 10–30 times) and the
  //! fine iterations fall (kitten_106k 150 → 93, armadillo_86k 400 → 292), but the fine
  //! optimization then also stays in the coarse optimum's basin: on some charts it ends 3–6 %
  //! higher whatever the tolerance (armadillo_86k GL +1.6 %; bench/README.md, session 8).
  Affine,
  //! As the convex combination of their neighbours with mean value weights of the 3D one-ring,
  //! between the coarse vertices held (default): point constraints of a harmonic-like map, which
  //! strain the rings around each coarse vertex (kitten_106k's charts start 10–30 times above the
  //! fine optimum even after the ARAP relaxation and the local sweeps); flips mended by
  //! repair_flips.
  MeanValue,
};

enum class CoarseLevelKind {
  //! Half-edge collapses of the chart's own triangles (shortest 3D edge first, never flipping the
  //! initial map): coarse triangles follow the surface.
  EdgeCollapse,
  //! Evenly sampled vertices, triangulated by Delaunay in the initial map's plane.
  Delaunay,
};

//! Charts far larger than the paper's (a 100k scan gives charts of 20k–35k triangles, a subdivided
//! model at 425k–1.7M faces charts of 100k–560k), where one global iteration factors a system of
//! 40k–1.1M unknowns: their coarse optimum is carried over by the affine prolongation (which keeps
//! its quality), relaxed around its outlier triangles, and then, from `capped_triangles` on,
//! improved by at most `max_sweeps` global iterations, where the 90–150 iterations of a smaller
//! chart would take many minutes. Where neither untangle(), untangle_patches() nor repair_flips()
//! can mend the affine map's flips, the chart starts from the mean-value prolongation and takes
//! its full iterations, as below `min_triangles`; so it does where the affine start is far above
//! the coarse optimum (`max_start_ratio`).
struct LargeChartOptions {
  //! Charts with at least this many triangles (default 15000; 0 never). From the affine start
  //! their full iterations are fewer than from the mean-value one: the parameterize stage of
  //! kitten_106k (four charts of 18k–35k) 13.7 → 8.2 s, of armadillo_86k and dragon_100k (one
  //! each) 8.8 → 7.2 s and 7.4 → 6.1 s, at image RMS within 1.2 % (bench/RESULTS.md, "Medium
  //! charts from the affine start"); dragon's and Buddha's 4k–6k charts took three times longer.
  int min_triangles = 15000;
  //! The iterations are capped at `max_sweeps` on charts of at least this many triangles (default
  //! 50000; option `large_chart_capped_triangles`). Capped from 15k, kitten_106k's charts ended 4–9 %
  //! above their full iterations (GL +3 %).
  int capped_triangles = 50000;
  //! Global iterations on such a chart after the prolongation (default 5).
  int max_sweeps = 5;
  //! Rounds of relax_outlier_triangles after the prolongation's local sweeps (default 20).
  int outlier_rounds = 20;
  //! On a chart of at least `capped_triangles`, relax_outlier_triangles is also run before the
  //! local sweeps, in up to this many passes (option `large_chart_outlier_passes`, default 16; 0
  //! never), each with `outlier_rounds` rounds and its outliers taken afresh. Where untangle()
  //! mended the affine map's folds, the vertices it placed can leave nearly degenerate triangles
  //! (kitten x4's chart 2: 3·10^18 against a coarse optimum of 0.30). The local sweeps shrink such
  //! energy about five-fold each (12 sweeps to reach 1.5, 0.19 s each there), and after four it
  //! was 68, far outside the cap's guard (27 full iterations, 16 s); five passes of 0.01-0.13 s
  //! brought it to 0.52, and the chart now starts below its coarse optimum and is capped.
  int outlier_passes = 16;
  //! Another pass follows only while the last one lowered the objective by more than this fraction
  //! (option `large_chart_outlier_pass_gain`, default 0.05).
  double outlier_pass_gain = 0.05;
  //! The iterations are capped only when the start's energy is at most this many times the
  //! coarse optimum's (default 2). The affine map can be strained far from its folds: kitten x4's
  //! chart 2 started at 666 times its coarse optimum, 5 iterations left it at 97 times the energy
  //! full iterations reach, and kitten x16's 408k-triangle chart ended at 20 times; the charts
  //! whose start keeps the coarse optimum's quality start at 0.78-0.92 times it.
  double max_start_ratio = 2.0;
  //! Whether such a chart's coarse level (10 times smaller, 30k-45k triangles at 1.7M faces), when
  //! it is below min_triangles itself, is unfolded from a coarse level of its own (default false;
  //! option `large_chart_nested_levels`). Without, it starts from its restriction of the initial map:
  //! from the mean-value prolongation of a third level its iterations stop in a higher basin, and
  //! the capped fine iterations inherit it (kitten x16's 298k-triangle chart: coarse optimum 0.0133
  //! against 0.0120, after 5 fine iterations 0.0149 against 0.0100; kitten x4's 73k one 0.0123
  //! against 0.0113, what the full iterations reach), for about the same coarse time.
  bool nested_levels = false;
  //! The relative tolerance of the iterations on such a chart, where above the optimizer's own
  //! (option `large_chart_tolerance`, default 3e-3; 0: the optimizer's). A large chart's last
  //! iterations lower its energy by 0.1-0.3 % each (kitten_106k's 35k chart, whose start and 24
  //! iterations take 4.1 s): at 3e-3 kitten_106k and nefertiti_70k take 14 % and 19 % less wall time, GL mean +0.8 % and
  //! +1.2 %, image RMS within 1.8 %; at 1e-2 nefertiti_70k's image RMS rose 2.9 % (bench/RESULTS.md,
  //! "Large charts' tolerance"). A large chart's coarse level keeps the optimizer's tolerance.
  double tolerance = 3e-3;
  //! Whether the local sweeps after such a chart's prolongation model each vertex's Hessian by
  //! Gauss-Newton instead of finite differences of its gradient (option
  //! `large_chart_local_hessian`: exact (default) | gauss-newton): each triangle's residuals once
  //! instead of its gradient five times. kitten_106k 0.87 times the wall time, but the charts end
  //! elsewhere: armadillo_86k's pack at 0.62 instead of 0.68 and kitten x4's 105k chart is capped
  //! 38 % above its full iterations (image RMS +6 % on both), so it is not the default
  //! (bench/RESULTS.md, "Local sweeps by Gauss-Newton").
  bool local_gauss_newton = false;
};

struct CoarseToFineOptions {
  //! Charts with at least this many triangles are first unfolded on a coarse level (default
  //! 4000; 0 never). Below it a chart's iterations cost a few milliseconds each.
  int min_triangles = 4000;
  //! About this many vertices of the chart per vertex of the coarse level (default 10).
  double coarsening = 10.0;
  //! Sweeps of vertex-local Newton moves (solvers/optimize/parallel_newton.hpp) on the full chart right
  //! after the coarse map is carried over (default 4): they cost a few global iterations' time
  //! in all and remove most of what the coarse level cannot represent, the strain of fine
  //! triangles that straddle coarse edges, which would otherwise take the global iterations
  //! many steps that each halve it.
  int local_sweeps = 4;
  //! After the local sweeps, vertex-local moves around the triangles that still hold far more than
  //! their share of the energy (solvers/optimize/outlier_relaxation.hpp; options
  //! `prolongation_outlier_factor` (default 20), `prolongation_outlier_rounds` (default 0: off)).
  //! Off by default: with the affine prolongation 20 rounds cut kitten_106k's fine iterations by a
  //! third at lower stretch, but armadillo_86k's new chart shapes pack worse (image error +9 %),
  //! and with the mean-value one they lower the stretch but add iterations (bench/README.md).
  OutlierRelaxationOptions outliers = {.factor = 20.0, .rings = 2, .rounds = 0};
  //! Local/global iterations of ARAP (solvers/unfold/arap.hpp) over the chart's inside, its boundaries
  //! held, from the carried-over map, before the local sweeps (relax_inside_by_arap; default 10,
  //! option `prolongation_arap_iterations`; 0 never). Only after the mean-value prolongation (also
  //! the affine one's fallback): it removes part of that map's strain, but after the affine one it
  //! replaces the coarse optimum's interior by ARAP's whenever that lowers the energy at all
  //! (kitten_106k chart 3: 12 → 27 fine iterations, GL 0.3797 → 0.3820).
  int arap_iterations = 10;
  //! Where the carried-over map flips triangles, their corners and this many rings of vertices
  //! around them are placed anew (repair_flips; default 2).
  int repair_rings = 2;
  //! How the fine vertices are placed (option `prolongation`: mean-value (default) | affine).
  ProlongationKind prolongation = ProlongationKind::MeanValue;
  //! How the coarse level is built (option `coarse_level`: edge-collapse (default) | delaunay).
  CoarseLevelKind level = CoarseLevelKind::EdgeCollapse;
  //! Options `large_chart_triangles`, `large_chart_capped_triangles`, `large_chart_sweeps`, `large_chart_outlier_rounds`,
  //! `large_chart_outlier_passes`, `large_chart_outlier_pass_gain`, `large_chart_start_ratio`,
  //! `large_chart_nested_levels`.
  LargeChartOptions large;
};

struct CoarseLevel {
  UnfoldingDomain domain;  //!< the coarse problem, starting from the restriction of the initial map
  //! Per vertex of the fine chart that is not a coarse one: the coarse triangle it lies in in the
  //! initial map (three coarse vertices) and its barycentric coordinates there (summing to 1).
  //! Filler-only vertices (and with the Delaunay level every vertex) are located in a Delaunay
  //! triangulation of the coarse vertices, which covers the holes; with the edge-collapse level the
  //! others in the coarse triangles themselves, corners −1 for those outside all of them (between
  //! a coarse boundary edge and the outer boundary).
  std::vector<std::array<int, 3>> corners;
  std::vector<std::array<double, 3>> weights;
  //! Per coarse vertex: the fine vertex it is.
  std::vector<int> fine_vertex;
};

//! The coarse level of `fine` at its current UVs, or nothing when the chart is below
//! options.min_triangles, its outer boundary is not convex in the current map, or the coarse
//! level would not be much smaller. Deterministic (no threads).
std::optional<CoarseLevel> make_coarse_level(const UnfoldingDomain& fine, const CoarseToFineOptions& options);

//! Moves the fine chart's vertices to a map that follows the coarse level's current one: the
//! sampled vertices where the coarse level has them, the outer boundary's other vertices spread
//! between them by 3D arc length (so the boundary is the coarse level's polygon, which is simple),
//! the holes' boundaries and the filler-only vertices by their barycentric coordinates, the
//! others as options.prolongation says (ProlongationKind; with Affine, those outside every coarse
//! triangle as with MeanValue). Where fine triangles come out flipped, after the affine placement
//! untangle() mends them, which moves only vertices near them, then untangle_patches, then
//! repair_flips without rings (when all three fail, prolong fails and the caller tries
//! MeanValue); after the mean-value one, repair_flips with options.repair_rings.
//! Returns whether the result is flip-free (its scaffold rebuilt); otherwise the fine map is left
//! anywhere.
bool prolong(const CoarseLevel& coarse, UnfoldingDomain& fine, const StretchMetric& metric,
             const CoarseToFineOptions& options);

//! Gives every chart triangle with two boundary edges (an ear: its tip is in no other chart
//! triangle) its 3D shape over its third edge, as prolong() does after placing the boundary. On a
//! stretch of the boundary curve that bends inwards the tip would lie inside that edge, the ear
//! flipped, and the scaffold, built from the boundary polygon, would fill the notch with a
//! triangle on the ear's own three corners, which no convex-combination map can open again. A tip
//! so placed that an edge of the boundary through it crosses another boundary edge goes back
//! where it was (and so does the other edge's, if a tip): where the curve bends sharply, or between
//! holes close together, the ear's 3D shape can reach over a neighbouring stretch, and one crossing
//! fails the whole prolongation (kitten_cracked's four largest charts then started from Floater's
//! map, and ended at GL 1.23 against 0.51).
void shape_ears(UnfoldingDomain& fine);

//! Moves the corners of the domain's triangles that are not is_robustly_oriented, one vertex at a
//! time and for at most `rounds` rounds, into the kernel of their link (the convex region where
//! all their triangles are positively oriented): to the point of least `metric` energy around
//! them (the layout measured at the chart's 3D area) among points from where their 3D one-ring's
//! mean value weights put them towards the kernel's centre. A vertex whose kernel is empty has its
//! neighbours join, which move towards their own mean value position as far as their triangles
//! stay robust, so that the kernels open. Nothing else moves: unlike repair_flips, the map away
//! from the flips (the coarse optimum's) is kept exactly. Returns whether every triangle is then
//! robustly oriented and the domain embedded; otherwise the map is left part-way.
bool untangle(UnfoldingDomain& domain, const StretchMetric& metric, int rounds);

//! Moves the chart's inner vertices to the map that `iterations` ARAP iterations reach from the
//! current one with every boundary vertex (outer boundary and holes) held where it is, mends
//! what that flips (repair_flips with `repair_rings`, which may move boundary vertices near the
//! flips) and keeps the result when the objective is lower; otherwise leaves the map as it was.
//! Why: the carried-over map follows the coarse optimum at the coarse vertices but between them
//! only the 3D one-rings' shape, an error spread over the whole chart (kitten_106k's charts start
//! 10–30 times above their fine optimum) that Newton steps, cut short by triangles about to flip,
//! remove over tens of iterations; one factorization of the chart's Laplacian removes part of it
//! at once. Held, the boundary cannot cross itself (with a free boundary ARAP's does on kitten's
//! charts). Returns whether the map changed; the domain stays embedded either way.
bool relax_inside_by_arap(UnfoldingDomain& domain, const UnfoldingObjective& objective, int iterations,
                          int repair_rings);

//! Makes a domain whose scaffold is built (its chart's boundary simple) but some of whose
//! triangles are flipped or nearly so flip-free again, changing the map little elsewhere: every
//! movable vertex becomes the convex combination of its neighbours, with the square fixed —
//! around a vertex whose triangles are all (robustly) well oriented, with its mean value
//! coordinates in the current map, which give it back; at the corners of bad triangles and up to
//! `rings` rings around them, with mean value weights of the 3D one-ring (inside the chart) or
//! Tutte's uniform weights (on the boundary). All weights are positive and the square is convex,
//! so by Tutte's and Floater's theorem the solution is an embedding. Returns whether the domain
//! is then embedded (domain_is_embedded; false also if the solve fails); the scaffold keeps its
//! connectivity.
bool repair_flips(UnfoldingDomain& domain, int rings);

}  // namespace fa
