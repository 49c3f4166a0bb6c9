#include "solvers/unfold/scaffold_contact.hpp"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <yaml-cpp/yaml.h>

#include "core/errors.hpp"
#include "metrics/atlas_stats.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/optimize/optimizer.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/parameterizer.hpp"
#include "solvers/optimize/projected_newton.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

// Two parts of a chart's boundary: the edge a-b (y = 0) and the corner c just above its middle,
// with one scaffold triangle between them (and no chart triangle: the contact sees only these).
UnfoldingDomain contact_domain(double gap) {
  UnfoldingDomain domain;
  domain.uv = {{0, 0}, {2, 0}, {1, gap}, {5, 5}};
  domain.num_chart_vertices = 4;
  domain.triangles = {{0, 1, 2}};
  domain.num_chart_triangles = 0;
  domain.movable = {1, 1, 1, 1};
  domain.constraint_edges = {{0, 1}, {2, 3}};
  domain.update_connectivity();
  return domain;
}

double closing_speed(const std::vector<double>& d) {  // of c towards the edge's middle
  return d[5] - 0.5 * (d[1] + d[3]);
}

TEST(ScaffoldContact, ContactsSlideFreelyButCloseOnlyAFractionOfTheirGap) {
  const UnfoldingDomain domain = contact_domain(1e-3);
  // c moves down by 10 gaps and sideways by 0.3; the edge stays.
  std::vector<double> direction = {0, 0, 0, 0, 0.3, -1e-2, 0, 0};
  ContactOptions options;
  ASSERT_EQ(limit_contact_closing(domain, options, direction), 1);
  EXPECT_NEAR(closing_speed(direction), -options.max_closing * 1e-3, 1e-15);
  // The smallest change: along the normal only, c up by 2/3 of the excess, the edge's ends down by
  // 1/3 each.
  EXPECT_DOUBLE_EQ(direction[4], 0.3);
  EXPECT_DOUBLE_EQ(direction[0], 0.0);
  EXPECT_DOUBLE_EQ(direction[2], 0.0);
  EXPECT_NEAR(direction[5] - -1e-2, 2.0 / 3.0 * 9.5e-3, 1e-15);
  EXPECT_NEAR(direction[1], -1.0 / 3.0 * 9.5e-3, 1e-15);
  EXPECT_NEAR(direction[3], -1.0 / 3.0 * 9.5e-3, 1e-15);
  // Sliding, opening, or closing slowly enough: unchanged.
  for (const std::vector<double>& free :
       {std::vector<double>{0, 0, 0, 0, 1, 0, 0, 0}, std::vector<double>{0, 0, 0, 0, 0, 1, 0, 0},
        std::vector<double>{0, 0, 0, 0, 0, -4e-4, 0, 0}}) {
    std::vector<double> same = free;
    EXPECT_EQ(limit_contact_closing(domain, options, same), 0);
    EXPECT_EQ(same, free);
  }
}

TEST(ScaffoldContact, OnlyThinTrianglesBetweenBoundaryVerticesAreContacts) {
  const std::vector<double> closing = {0, 0, 0, 0, 0, -1, 0, 0};
  {  // not thin: a gap of a fifth of the edge
    std::vector<double> direction = closing;
    EXPECT_EQ(limit_contact_closing(contact_domain(0.4), ContactOptions{}, direction), 0);
  }
  {  // c is a free filler vertex, not a part of the boundary
    UnfoldingDomain domain = contact_domain(1e-3);
    domain.filler_only_vertices = {2};
    std::vector<double> direction = closing;
    EXPECT_EQ(limit_contact_closing(domain, ContactOptions{}, direction), 0);
  }
  {  // a fixed corner takes no share: the others move the whole way
    UnfoldingDomain domain = contact_domain(1e-3);
    domain.movable = {0, 0, 1, 1};
    std::vector<double> direction = closing;
    ASSERT_EQ(limit_contact_closing(domain, ContactOptions{}, direction), 1);
    EXPECT_EQ(direction[1], 0.0);
    EXPECT_NEAR(direction[5], -0.5e-3, 1e-15);
  }
}

// The free filler vertex v of a scaffold triangle and where it is, pressed towards the opposite
// edge's middle until that triangle's thinness is about `thinness`.
struct PressedFillerVertex {
  UnfoldingDomain domain;
  int v = -1;
};

PressedFillerVertex press_filler_vertex(double thinness_wanted, const ScaffoldOptions& options) {
  const Chart chart = fixtures::wavy_patch_with_filled_hole(12);
  PressedFillerVertex pressed{
      make_unfolding_domain(chart, floater_parameterization(chart.mesh, "chart"), options, "chart"), -1};
  UnfoldingDomain& domain = pressed.domain;
  pressed.v = domain.filler_only_vertices.front();
  const Face t = domain.triangles[domain.vertex_triangles.row(pressed.v)[0]];
  Vec2 middle = Vec2::Zero();
  for (int c : t)
    if (c != pressed.v) middle += 0.5 * domain.uv[c];
  const Vec2 from = domain.uv[pressed.v];
  const double start = thinness({domain.uv[t[0]], domain.uv[t[1]], domain.uv[t[2]]});
  domain.uv[pressed.v] = middle + (thinness_wanted / start) * (from - middle);  // thinness is linear in it
  return pressed;
}

// Rebuilt, the scaffold keeps a filler vertex whose triangles are thicker than
// trapped_filler_thinness and drops one whose triangle is thinner, for good.
TEST(ScaffoldContact, TheRebuildDropsFillerVerticesThinnerThanTheThreshold) {
  ScaffoldOptions options;
  for (const double threshold : {1e-3, 0.03}) {
    options.trapped_filler_thinness = threshold;
    for (const double pressed_to : {0.5 * threshold, 2.0 * threshold}) {
      SCOPED_TRACE(testing::Message() << "threshold " << threshold << ", pressed to " << pressed_to);
      PressedFillerVertex pressed = press_filler_vertex(pressed_to, options);
      ASSERT_TRUE(domain_is_embedded(pressed.domain));
      retriangulate_scaffold(pressed.domain);
      EXPECT_EQ(std::ranges::count(pressed.domain.filler_only_vertices, pressed.v), pressed_to < threshold ? 0 : 1);
      EXPECT_TRUE(domain_is_embedded(pressed.domain));
    }
  }
}

// A scaffold triangle with a free filler vertex that a step pressed almost onto the opposite
// edge: rebuilt there, the scaffold would drop the vertex from its hole for good, so the step does
// not slide on through the rebuilt scaffold but ends.
TEST(ScaffoldContact, StepsDoNotSlideThroughTrianglesWithAFreeFillerVertex) {
  const Chart chart = fixtures::wavy_patch_with_filled_hole(12);
  UnfoldingDomain domain = make_unfolding_domain(chart, floater_parameterization(chart.mesh, "chart"),
                                                 ScaffoldOptions{}, "chart");
  ASSERT_FALSE(domain.filler_only_vertices.empty());
  const int v = domain.filler_only_vertices.front();
  const int t = domain.vertex_triangles.row(v)[0];
  ASSERT_FALSE(domain.is_chart_triangle(t));
  // v moves across the middle of the opposite edge of t; nothing else moves.
  Vec2 middle = Vec2::Zero();
  for (int c : domain.triangles[t])
    if (c != v) middle += 0.5 * domain.uv[c];
  std::vector<double> direction(2 * domain.uv.size(), 0.0);
  direction[2 * v] = 2.0 * (middle.x() - domain.uv[v].x());
  direction[2 * v + 1] = 2.0 * (middle.y() - domain.uv[v].y());
  int first = -1;
  const double flip_limit = 0.9999 * flip_free_step(domain, direction, &first);
  ASSERT_LE(flip_limit, 1.0);
  ASSERT_TRUE(std::ranges::count(domain.triangles[first], v) == 1);
  domain.uv[v] += flip_limit * Vec2(direction[2 * v], direction[2 * v + 1]);
  {  // the premise: the rebuild drops v
    UnfoldingDomain rebuilt = domain;
    retriangulate_scaffold(rebuilt);
    EXPECT_EQ(std::ranges::count(rebuilt.filler_only_vertices, v), 0);
  }
  const std::vector<Face> triangles = domain.triangles;
  int searches = 0;
  EXPECT_EQ(slide_through_scaffold(domain, direction, flip_limit, flip_limit, 8, 0.9,
                                   [&](double limit) { return ++searches, limit; }),
            0);
  EXPECT_EQ(searches, 0);
  EXPECT_EQ(domain.triangles, triangles);
  EXPECT_EQ(std::ranges::count(domain.filler_only_vertices, v), 1);
}

TEST(ScaffoldContact, BadContactOptionsAreConfigErrors) {
  register_solvers();
  for (const char* bad :
       {"{name: projected-newton, contact_thinness: -0.1}", "{name: projected-newton, contact_thinness: 1}",
        "{name: projected-newton, contact_closing: 0}", "{name: projected-newton, contact_closing: 1}",
        "{name: projected-newton, scaffold_slides: -1}"})
    EXPECT_THROW(OptimizerRegistry::instance().create(YAML::Load(bad), "optimizer"), ConfigError) << bad;
  EXPECT_NO_THROW(OptimizerRegistry::instance().create(
      YAML::Load("{name: projected-newton, contact_thinness: 0, scaffold_slides: 0}"), "optimizer"));
}

// kitten_cracked.off: its cracks are real gaps, which segmentation fills. Where the optimum presses
// one part of a chart's boundary onto another (a crack's sides, a hole shut by the compressed
// region around it expanding), the scaffold triangle between them flattened, the first step that
// would flip it bounded every projected-Newton step, and the largest charts stopped with their
// Floater circle for a boundary: atlas GL mean 28 (one chart 113). With contacts closing only a
// fraction of their gap per step and slivers of the scaffold rebuilt away within the step, the
// atlas reaches the stretch of the clean meshes'.
TEST(ScaffoldContact, KittenCrackedChartsUnfoldDespiteBoundaryContact) {
  const std::optional<Submesh> part = fixtures::first_component_of_shared_mesh("kitten_cracked.off");
  if (!part) GTEST_SKIP() << "no shared meshes at " << FEATUREATLAS_SHARED_MESHES_DIR;
  Progress quiet;
  register_segmenters();
  const YAML::Node config = YAML::LoadFile(FEATUREATLAS_SOURCE_DIR "/configs/paper.yaml");
  const Segmentation segmentation =
      SegmenterRegistry::instance().create(config["segmenter"], "segmenter")->segment(part->mesh, quiet);
  register_solvers();
  const auto parameterizer =
      ParameterizerRegistry::instance().create(config["parameterizer"], "parameterizer");
  std::vector<ChartUV> charts(segmentation.charts.size());
  tbb::parallel_for(0, static_cast<int>(charts.size()), [&](int c) {
    Progress silent;
    charts[c] = parameterizer->parameterize(segmentation.charts[c], "chart " + std::to_string(c), 1, silent);
  });
  for (const ChartUV& chart : charts) {
    EXPECT_TRUE(chart.warnings.empty()) << chart.warnings.front();
    const EmbeddingCheck check = check_embedding(chart.chart, chart.uv);
    EXPECT_TRUE(check.ok()) << check.describe();
  }
  const AtlasStretchStats stats = measure_stretch(charts);
  EXPECT_EQ(stats.flipped, 0);
  EXPECT_EQ(stats.degenerate, 0);
  EXPECT_LT(stats.gl_mean_e, 2.0);
}

}  // namespace
}  // namespace fa
