// What the run's seed reaches: a seed change changes the random choices the report lists under
// `seed_reaches`, and nothing else.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "apps/pipeline/configuration.hpp"
#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "apps/pipeline/segment_mesh.hpp"
#include "core/agd.hpp"
#include "core/shapes.hpp"
#include "core/validation.hpp"

namespace fa {
namespace {

const std::string kRabbit = std::string(FEATUREATLAS_DATA_DIR) + "/rabbit_lowpoly.off";

// Small settings for speed: few AGD sources, a coarse image error.
UnwrapOptions small_options(std::uint64_t seed, std::vector<std::string> overrides) {
  for (const char* small : {"segmenter.agd.sources=16", "quality.image_error.sizes=[32]",
                            "quality.image_error.image_size=64", "quality.image_error.samples=2000",
                            "quality.image_error.views=4"})
    overrides.emplace_back(small);
  ConfigurationSource source;
  source.overrides = std::move(overrides);
  return make_unwrap_options(source, seed, false);
}

Atlas unwrap(std::uint64_t seed, std::vector<std::string> overrides) {
  Progress quiet;
  return unwrap_file(kRabbit, small_options(seed, std::move(overrides)), quiet);
}

std::vector<std::string> reaches(const Atlas& atlas) {
  return atlas.report.at("seed_reaches").get<std::vector<std::string>>();
}

bool same_layout(const Atlas& a, const Atlas& b) {
  return a.uv == b.uv && a.uv_faces == b.uv_faces && a.face_chart == b.face_chart;
}

TEST(Seeds, DefaultsReachOnlyTheImageErrorSamples) {
  const Atlas one = unwrap(1, {}), two = unwrap(2, {});
  EXPECT_EQ(reaches(one), std::vector<std::string>{"image error samples"});
  EXPECT_TRUE(same_layout(one, two));
  EXPECT_EQ(one.report["stretch"], two.report["stretch"]);
  EXPECT_EQ(one.report["packing"], two.report["packing"]);
  EXPECT_NE(one.report["image_error"]["sizes"]["32"]["surface_rms"],
            two.report["image_error"]["sizes"]["32"]["surface_rms"]);
  const Atlas unmeasured = unwrap(1, {"quality.image_error.enabled=false"});
  EXPECT_TRUE(reaches(unmeasured).empty());
}

TEST(Seeds, RandomLineSearchDirectionsChangeTheLayoutOnly) {
  const std::vector<std::string> search = {"parameterizer.optimizer.name=random-line-search",
                                           "parameterizer.optimizer.max_sweeps=3", "quality.image_error.enabled=false"};
  const Atlas one = unwrap(1, search), again = unwrap(1, search), two = unwrap(2, search);
  EXPECT_EQ(reaches(one), std::vector<std::string>{"random line search directions"});
  EXPECT_TRUE(same_layout(one, again));
  EXPECT_FALSE(same_layout(one, two));
  EXPECT_EQ(one.face_chart, two.face_chart);  // the same charts, unfolded differently
  EXPECT_EQ(one.report["charts"], two.report["charts"]);
}

TEST(Seeds, SeededAgdStartMovesTheSourcesOnly) {
  const Mesh capsule = shapes::ellipsoid(1.0, 1.0, 3.0, 3);
  AgdOptions options;
  options.sources = 12;
  const std::vector<double> first = average_geodesic_distance(capsule, options);
  options.start = AgdStart::Seeded;
  options.seed = 0;  // position 0: the first vertex, as without a seed
  EXPECT_EQ(average_geodesic_distance(capsule, options), first);
  options.seed = 77;
  const std::vector<double> moved = average_geodesic_distance(capsule, options);
  EXPECT_NE(moved, first);
  // Another quadrature of the same integral: close, not equal.
  for (size_t v = 0; v < first.size(); ++v) EXPECT_NEAR(moved[v], first[v], 0.05 * first[v]) << v;

  const std::vector<std::string> seeded = {"segmenter.agd.start=seeded", "quality.image_error.enabled=false"};
  const Atlas one = unwrap(1, seeded), again = unwrap(1, seeded);
  EXPECT_EQ(reaches(one), std::vector<std::string>{"agd start"});
  EXPECT_TRUE(same_layout(one, again));

  // `featureatlas segment` and fa::segment give the charts unwrap cut with the same seed.
  register_builtin_plugins();
  const UnwrapOptions run = small_options(1, seeded);
  const auto segmenter = SegmenterRegistry::instance().create(run.config["segmenter"], "segmenter");
  const ValidatedMesh input = validate_and_repair(read_polygon_soup(kRabbit), {});
  Progress quiet;
  EXPECT_EQ(segment_mesh(input.mesh, *segmenter, kRabbit, 1, quiet).face_chart, one.face_chart);
}

}  // namespace
}  // namespace fa
