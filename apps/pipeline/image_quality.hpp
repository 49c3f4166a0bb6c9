#pragma once
// The image-based error of an atlas as the pipeline reports it, configured by the
// `quality.image_error` section: {sizes: [64, 128, 256, 512], views: 20, image_size: 512,
// samples: 200000, padding: 4, normalize: none} (the defaults of ImageErrorOptions; `normalize:
// texel-density` bakes size² texels onto the charts, docs/image_error.md; `enabled: false` skips it).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <nlohmann/json.hpp>

#include "apps/pipeline/pipeline.hpp"
#include "core/options.hpp"
#include "metrics/image_error.hpp"

namespace fa {

struct ImageQualityOptions {
  bool enabled = true;
  ImageErrorOptions error;
};

//! Reads the keys above strictly. \throw ConfigError for an unknown key or a value below 1.
ImageQualityOptions read_image_quality_options(OptionReader& reader);

//! The report section: ImageErrorReport::to_json() of the atlas, the surface samples seeded by
//! `seed`; empty when disabled.
nlohmann::json measure_image_quality(const Atlas& atlas, const ImageQualityOptions& options,
                                     std::uint64_t seed, Progress& progress);

}  // namespace fa
