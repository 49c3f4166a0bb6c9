#include "apps/pipeline/image_quality.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/atlas_fixtures.hpp"

namespace fa {
namespace {

TEST(ImageQuality, SectionIsReadStrictly) {
  OptionReader reader(YAML::Load("{sizes: [32, 64], views: 12, image_size: 128, samples: 1000}"),
                      "quality.image_error");
  const ImageQualityOptions options = read_image_quality_options(reader);
  reader.finish();
  EXPECT_EQ(options.error.sizes, (std::vector<int>{32, 64}));
  EXPECT_EQ(options.error.views, 12);
  EXPECT_EQ(options.error.image_size, 128);
  EXPECT_EQ(options.error.surface_samples, 1000);
  OptionReader typo(YAML::Load("{sizez: [32]}"), "quality.image_error");
  read_image_quality_options(typo);
  EXPECT_THROW(typo.finish(), ConfigError);
  OptionReader normalized(YAML::Load("{normalize: texel-density}"), "quality.image_error");
  EXPECT_EQ(read_image_quality_options(normalized).error.normalize, TexelBudget::TexelDensity);
  OptionReader unknown(YAML::Load("{normalize: texels}"), "quality.image_error");
  EXPECT_THROW(read_image_quality_options(unknown), ConfigError);
  OptionReader zero(YAML::Load("{views: 0}"), "quality.image_error");
  EXPECT_THROW(read_image_quality_options(zero), ConfigError);
}

TEST(ImageQuality, CubeAtlasReportHasEverySize) {
  const Atlas atlas = fixtures::cube_atlas(8, 512);
  ImageQualityOptions options;
  options.error.image_size = 128;
  options.error.surface_samples = 20000;
  Progress quiet;
  const nlohmann::json report = measure_image_quality(atlas, options, 3, quiet);
  EXPECT_EQ(report["views"], 20);
  double previous = 1.0;
  for (const char* size : {"64", "128", "256", "512"}) {
    const double rms = report["sizes"][size]["rendered_rms"].get<double>();
    EXPECT_LT(rms, previous) << size;
    previous = rms;
  }
  options.enabled = false;
  EXPECT_TRUE(measure_image_quality(atlas, options, 3, quiet).empty());
}

}  // namespace
}  // namespace fa
