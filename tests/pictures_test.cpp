#include "apps/pipeline/pictures.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "solvers/pack/grid_packer.hpp"
#include "tests/atlas_fixtures.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace fa {
namespace {

struct LoadedImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  Vec3 at(int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return Vec3(rgb[i], rgb[i + 1], rgb[i + 2]) / 255.0;
  }
};

//! A directory of this process alone: several checkouts run these tests at the same time.
std::filesystem::path scratch_directory(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("featureatlas_pictures_" + name + "_" + std::to_string(::getpid()));
}

LoadedImage load(const std::string& path) {
  LoadedImage image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (!data) return image;
  image.rgb.assign(data, data + static_cast<size_t>(image.width) * image.height * 3);
  stbi_image_free(data);
  return image;
}

TEST(Pictures, CubeAtlasPicturesShowTheNormalsAndCharts) {
  const Atlas atlas = fixtures::cube_atlas(6);
  const std::string dir = scratch_directory("cube").string();
  std::filesystem::remove_all(dir);
  PictureOptions options;
  options.texture_size = 256;
  options.view_size = 128;
  const std::vector<std::string> files = write_pictures(atlas, dir, options);
  ASSERT_EQ(files.size(), 5u);
  for (const std::string& file : files) ASSERT_TRUE(std::filesystem::exists(file)) << file;

  // Normal map: each covered texel shows one of the six axis normals, mapped to [0, 1].
  const LoadedImage normals = load(files[0]);
  ASSERT_EQ(normals.width, 256);
  int covered = 0;
  for (int y = 0; y < normals.height; ++y)
    for (int x = 0; x < normals.width; ++x) {
      const Vec3 c = normals.at(x, y);
      if ((c - Vec3::Constant(24.0 / 255)).norm() < 1e-9) continue;
      ++covered;
      const Vec3 n = 2.0 * c - Vec3::Ones();
      // Interpolated vertex normals bend near the cube's edges; inside a face they are the axis.
      if (n.cwiseAbs().maxCoeff() > 0.99) {
        EXPECT_NEAR(n.norm(), 1.0, 0.02);
      }
    }
  EXPECT_GT(covered, 0.3 * 256 * 256);

  // The chart picture uses more than one colour per view: the front view shows one cube face,
  // the diagonal view (last) three faces of three charts.
  const LoadedImage charts = load(files[2]);
  ASSERT_EQ(charts.width, 4 * 128);
  std::vector<Vec3> hues;
  for (int y = 0; y < 128; ++y)
    for (int x = 3 * 128; x < 4 * 128; ++x) {
      const Vec3 c = charts.at(x, y);
      if (c.minCoeff() > 0.99) continue;
      const Vec3 hue = c / c.maxCoeff();
      if (std::none_of(hues.begin(), hues.end(), [&](const Vec3& h) { return (h - hue).norm() < 0.05; }))
        hues.push_back(hue);
    }
  EXPECT_GE(hues.size(), 3u);
  std::filesystem::remove_all(dir);
}

TEST(Pictures, UnwrapWritesThemWithThePicturesFlag) {
  const std::filesystem::path dir = scratch_directory("cli");
  std::filesystem::remove_all(dir);
  const std::string command = std::string(FEATUREATLAS_CLI) + " --quiet unwrap " + FEATUREATLAS_DATA_DIR +
                              "/hemisphere.off -o " + (dir / "out.obj").string() + " --pictures " +
                              (dir / "pictures").string() + " --picture-size 128 --set quality.image_error.enabled=false";
  std::filesystem::create_directories(dir);
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::set<std::string> expected;
  for (const char* name : {"atlas_normal_map.png", "atlas_checker.png"}) {
    const LoadedImage image = load((dir / "pictures" / name).string());
    EXPECT_EQ(image.width, 128) << name;
    EXPECT_EQ(image.height, 128) << name;
    expected.insert(name);
  }
  for (const char* name : {"model_charts.png", "model_textured.png", "model_signal.png"}) {
    const LoadedImage image = load((dir / "pictures" / name).string());
    EXPECT_EQ(image.width, 4 * 64) << name;  // four views of half the texture's size
    EXPECT_EQ(image.height, 64) << name;
    expected.insert(name);
  }
  // Written through temporary files that are renamed into place: none of them is left behind.
  std::set<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "pictures"))
    found.insert(entry.path().filename().string());
  EXPECT_EQ(found, expected);
  std::filesystem::remove_all(dir);
}

TEST(Pictures, UnwritableDirectoryIsAnError) {
  const Atlas atlas = fixtures::cube_atlas(2);
  EXPECT_THROW(write_pictures(atlas, "/proc/featureatlas/not_here"), InputError);
}

}  // namespace
}  // namespace fa
