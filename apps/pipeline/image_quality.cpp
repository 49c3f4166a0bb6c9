#include "apps/pipeline/image_quality.hpp"

namespace fa {

ImageQualityOptions read_image_quality_options(OptionReader& reader) {
  ImageQualityOptions options;
  reader.read("enabled", options.enabled);
  reader.read("sizes", options.error.sizes);
  reader.read("views", options.error.views);
  reader.read("image_size", options.error.image_size);
  reader.read("samples", options.error.surface_samples);
  reader.read("padding", options.error.padding_passes);
  reader.read_choice("normalize", options.error.normalize,
                     {{"none", TexelBudget::None}, {"texel-density", TexelBudget::TexelDensity}});
  for (int size : options.error.sizes)
    if (size < 1 || size > 8192) throw ConfigError(reader.where() + ": texture sizes must be in [1, 8192]");
  if (options.error.views < 1 || options.error.image_size < 1 || options.error.image_size > 8192 ||
      options.error.surface_samples < 0 || options.error.padding_passes < 0)
    throw ConfigError(reader.where() + ": views and image_size must be positive, samples and padding >= 0");
  return options;
}

nlohmann::json measure_image_quality(const Atlas& atlas, const ImageQualityOptions& options,
                                     std::uint64_t seed, Progress& progress) {
  if (!options.enabled) return nlohmann::json::object();
  ImageErrorOptions error = options.error;
  error.seed = seed;
  return measure_image_error(atlas.mesh, atlas.uv, atlas.uv_faces, error, progress).to_json();
}

}  // namespace fa
