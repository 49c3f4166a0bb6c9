#include "metrics/image_error.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "metrics/checker_signal.hpp"
#include "metrics/texture_bake.hpp"
#include "metrics/view_render.hpp"
#include "tests/atlas_fixtures.hpp"

namespace fa {
namespace {

TEST(CheckerSignal, HatsOfOneSixteenthOfTheLongestSide) {
  EXPECT_DOUBLE_EQ(checker_hat(0.0), 0.0);
  EXPECT_DOUBLE_EQ(checker_hat(0.25), 0.5);
  EXPECT_DOUBLE_EQ(checker_hat(0.5), 1.0);
  EXPECT_DOUBLE_EQ(checker_hat(3.75), 0.5);
  EXPECT_DOUBLE_EQ(checker_hat(-0.25), 0.5);
  BoundingBox box;
  box.min = Vec3(1, 2, 3);
  box.max = Vec3(9, 4, 3);  // longest side 8: period 0.5
  const CheckerSignal signal(box);
  EXPECT_DOUBLE_EQ(signal.period(), 0.5);
  const Vec3 c = signal(Vec3(1.25, 2.125, 3.0));
  EXPECT_NEAR(c.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.y(), 0.5, 1e-12);
  EXPECT_NEAR(c.z(), 0.0, 1e-12);
  // Continuous: a step of 1e-9 changes no channel by more than 2 / period * 1e-9.
  const Vec3 p(4.0, 3.0, 3.0);
  EXPECT_LT((signal(p + Vec3::Constant(1e-9)) - signal(p)).cwiseAbs().maxCoeff(), 5e-9);
}

TEST(ImageError, ColourDistanceAndPercentDifference) {
  EXPECT_DOUBLE_EQ(colour_distance(Vec3(0, 0, 0), Vec3(1, 1, 1)), 1.0);
  EXPECT_DOUBLE_EQ(colour_distance(Vec3(0, 0, 0), Vec3(0, 0, std::sqrt(3.0))), 1.0);
  EXPECT_DOUBLE_EQ(percent_difference(1.1, 1.0), 10.000000000000009);
  EXPECT_NEAR(percent_difference(0.9, 1.0), -10.0, 1e-12);
}

TEST(ViewRender, TwentyDistinctDodecahedronDirections) {
  const std::vector<Vec3> directions = dodecahedron_directions();
  ASSERT_EQ(directions.size(), 20u);
  Vec3 sum = Vec3::Zero();
  double nearest_seen = 0.0;
  for (size_t i = 0; i < directions.size(); ++i) {
    EXPECT_NEAR(directions[i].norm(), 1.0, 1e-12);
    sum += directions[i];
    // Every vertex of a dodecahedron has exactly three nearest neighbours, all at the edge angle.
    std::vector<double> angles;
    for (size_t j = 0; j < directions.size(); ++j)
      if (j != i) angles.push_back(std::acos(std::clamp(directions[i].dot(directions[j]), -1.0, 1.0)));
    std::sort(angles.begin(), angles.end());
    EXPECT_GT(angles[0], 0.7);
    EXPECT_NEAR(angles[0], angles[2], 1e-9);
    EXPECT_GT(angles[3] - angles[2], 0.1);
    if (i == 0) nearest_seen = angles[0];
    EXPECT_NEAR(angles[0], nearest_seen, 1e-9);
  }
  EXPECT_LT(sum.norm(), 1e-12);
  EXPECT_EQ(view_directions(20), directions);
  EXPECT_EQ(view_directions(7).size(), 7u);
}

TEST(TextureBake, TexelCentresCarryTheSignalAndPaddingFillsTheGutter) {
  // A plane over [0,1]^2 mapped by its own x, y: every texel centre is covered.
  const Mesh plane = shapes::grid(8, 8);
  std::vector<Vec2> uv;
  for (const Vec3& p : plane.positions) uv.emplace_back(p.x(), p.y());
  const CheckerSignal checker(bounding_box(plane));
  BakeOptions options;
  options.size = 32;
  const Texture texture = bake_texture(
      plane, uv, plane.faces, [&](const Vec3& p) { return checker(p); }, options);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      ASSERT_TRUE(texture.covered[y * 32 + x]);
      const Vec3 expected = checker(Vec3((x + 0.5) / 32, (y + 0.5) / 32, 0.0));
      ASSERT_LT((texture.at(x, y).cast<double>() - expected).norm(), 1e-6);
    }
  // Only the lower-left quarter mapped: 4 padding passes reach exactly 4 texels further.
  std::vector<Vec2> quarter;
  for (const Vec2& t : uv) quarter.push_back(0.5 * t);
  const Texture padded = bake_texture(
      plane, quarter, plane.faces, [](const Vec3&) { return Vec3(1, 1, 1); }, options);
  EXPECT_FLOAT_EQ(padded.at(19, 5).x(), 1.0f);
  EXPECT_FLOAT_EQ(padded.at(20, 5).x(), 0.0f);
  EXPECT_FLOAT_EQ(padded.at(19, 19).x(), 1.0f);
}

TEST(ImageError, IsometricPlaneAt512IsNearlyExact) {
  const Mesh plane = shapes::grid(32, 32);
  std::vector<Vec2> uv;
  for (const Vec3& p : plane.positions) uv.emplace_back(p.x(), p.y());
  ImageErrorOptions options;
  options.sizes = {64, 512};
  options.surface_samples = 20000;
  Progress quiet;
  const ImageErrorReport report = measure_image_error(plane, uv, plane.faces, options, quiet);
  ASSERT_EQ(report.sizes.size(), 2u);
  const ImageErrorAtSize& fine = report.sizes[1];
  EXPECT_LT(fine.rendered_rms, 0.005);
  EXPECT_LT(fine.visibility_weighted, 0.005);
  EXPECT_LT(fine.surface_rms, 0.005);
  EXPECT_GT(report.sizes[0].rendered_rms, 2.0 * fine.rendered_rms);
  EXPECT_EQ(report.views, 20);
}

class SphereAtlas : public ::testing::Test {
 protected:
  void SetUp() override {
    sphere = shapes::uv_sphere(48, 96);
    fixtures::latitude_longitude_atlas(sphere, uv, uv_faces);
    options.image_size = 256;
    options.surface_samples = 50000;
  }
  Mesh sphere;
  std::vector<Vec2> uv;
  std::vector<Face> uv_faces;
  ImageErrorOptions options;
  Progress quiet;
};

TEST_F(SphereAtlas, ErrorFallsAsTheTextureGrows) {
  const ImageErrorReport report = measure_image_error(sphere, uv, uv_faces, options, quiet);
  ASSERT_EQ(report.sizes.size(), 4u);
  for (size_t i = 1; i < report.sizes.size(); ++i) {
    EXPECT_LT(report.sizes[i].rendered_rms, 0.8 * report.sizes[i - 1].rendered_rms) << report.sizes[i].size;
    EXPECT_LT(report.sizes[i].visibility_weighted, 0.8 * report.sizes[i - 1].visibility_weighted);
    EXPECT_LT(report.sizes[i].surface_rms, 0.8 * report.sizes[i - 1].surface_rms);
  }
  // A convex closed surface: each point is seen from exactly the half of the 20 directions (they
  // come in opposite pairs) on its side, except where a direction grazes it.
  EXPECT_NEAR(report.mean_visibility, 0.5, 0.01);
}

TEST_F(SphereAtlas, SameFiguresForOneAndTwoThreads) {
  options.sizes = {64, 128};
  ImageErrorReport one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = measure_image_error(sphere, uv, uv_faces, options, quiet);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = measure_image_error(sphere, uv, uv_faces, options, quiet);
  }
  EXPECT_EQ(one.to_json().dump(), two.to_json().dump());
}

TEST_F(SphereAtlas, ScrambledAtlasIsWorse) {
  // Swapping the texture corners of half the faces breaks the map: the error must grow a lot.
  const ImageErrorReport good = measure_image_error(sphere, uv, uv_faces, options, quiet);
  std::vector<Face> scrambled = uv_faces;
  for (size_t f = 0; f + 1 < scrambled.size(); f += 2) std::swap(scrambled[f], scrambled[f + 1]);
  for (size_t f = 0; f < scrambled.size(); f += 7)
    std::swap(scrambled[f], scrambled[scrambled.size() - 1 - f]);
  const ImageErrorReport bad = measure_image_error(sphere, uv, scrambled, options, quiet);
  EXPECT_GT(bad.sizes[3].rendered_rms, 3.0 * good.sizes[3].rendered_rms);
  EXPECT_GT(percent_difference(bad.sizes[3].surface_rms, good.sizes[3].surface_rms), 100.0);
}

// The same cube atlas packed twice, once at 0.55 of its size and moved: at equal texel density the
// texture follows the charts, so every figure is the same up to rounding (measured: 3e-15
// relative; the tolerance is 1e-9), while the paper's fixed texture loses much of its sampling
// (rendered_rms 0.113 -> 0.271 at 128).
TEST(ImageError, TexelDensityIgnoresHowLargeThePackingIs) {
  const Atlas atlas = fixtures::cube_atlas(6, 256);
  std::vector<Vec2> shrunk = atlas.uv;
  for (Vec2& t : shrunk) t = 0.55 * t + Vec2(0.3, 0.17);
  ImageErrorOptions options;
  options.sizes = {128, 256};
  options.image_size = 128;
  options.surface_samples = 20000;
  Progress quiet;
  const ImageErrorReport plain = measure_image_error(atlas.mesh, atlas.uv, atlas.uv_faces, options, quiet);
  const ImageErrorReport plain_shrunk = measure_image_error(atlas.mesh, shrunk, atlas.uv_faces, options, quiet);
  options.normalize = TexelBudget::TexelDensity;
  const ImageErrorReport fixed = measure_image_error(atlas.mesh, atlas.uv, atlas.uv_faces, options, quiet);
  const ImageErrorReport fixed_shrunk = measure_image_error(atlas.mesh, shrunk, atlas.uv_faces, options, quiet);
  for (size_t i = 0; i < options.sizes.size(); ++i) {
    const ImageErrorAtSize &a = fixed.sizes[i], &b = fixed_shrunk.sizes[i];
    EXPECT_GT(plain_shrunk.sizes[i].rendered_rms, 1.2 * plain.sizes[i].rendered_rms);
    EXPECT_EQ(a.texture_size, b.texture_size);
    // The charts cover less than their bounding square: more than size texels per side.
    EXPECT_GT(a.texture_size, options.sizes[i]);
    EXPECT_NEAR(a.rendered_rms, b.rendered_rms, 1e-9 * a.rendered_rms);
    EXPECT_NEAR(a.visibility_weighted, b.visibility_weighted, 1e-9 * a.visibility_weighted);
    EXPECT_NEAR(a.surface_rms, b.surface_rms, 1e-9 * a.surface_rms);
    EXPECT_LT(a.rendered_rms, plain_shrunk.sizes[i].rendered_rms);
  }
  EXPECT_EQ(fixed.to_json()["normalize"], "texel-density");
  EXPECT_FALSE(plain.to_json().contains("normalize"));
}

TEST(ImageError, BadInputIsAnError) {
  const Mesh plane = shapes::grid(2, 2);
  std::vector<Vec2> uv(plane.positions.size(), Vec2::Zero());
  Progress quiet;
  EXPECT_THROW(measure_image_error(Mesh{}, uv, {}, {}, quiet), InputError);
  std::vector<Face> short_faces(plane.faces.begin(), plane.faces.end() - 1);
  EXPECT_THROW(measure_image_error(plane, uv, short_faces, {}, quiet), InputError);
  std::vector<Face> out_of_range = plane.faces;
  out_of_range[0][0] = 1000;
  EXPECT_THROW(measure_image_error(plane, uv, out_of_range, {}, quiet), InputError);
  ImageErrorOptions options;
  options.sizes = {0};
  EXPECT_THROW(measure_image_error(plane, uv, plane.faces, options, quiet), ConfigError);
  options.sizes = {64};
  options.normalize = TexelBudget::TexelDensity;  // every uv at the origin: no chart area
  EXPECT_THROW(measure_image_error(plane, uv, plane.faces, options, quiet), InputError);
}

}  // namespace
}  // namespace fa
