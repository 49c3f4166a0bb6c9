#pragma once
// Pictures of an atlas for a person to look at (PNG): the atlas as a normal map (R, G, B encode
// the unit normal (x, y, z) mapped from [-1, 1] to [0, 255], as in the paper's Figs. 1 and 15),
// the baked checker texture of §6.1, the model coloured by chart, the model textured with the
// checker texture and, to compare with, the model with the exact signal; each model picture shows
// four views side by side.

#include <string>
#include <vector>

#include "apps/pipeline/pipeline.hpp"

namespace fa {

struct PictureOptions {
  int texture_size = 1024;  //!< texels per side of the normal map and the checker texture
  int view_size = 512;      //!< pixels per side of each view of the model
  //! Directions from the model towards the camera (y is up in every view unless looking along y).
  std::vector<Vec3> views = {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 0, -1), Vec3(1, 1, 1)};
};

//! Writes atlas_normal_map.png, atlas_checker.png, model_charts.png, model_textured.png and
//! model_signal.png into
//! `directory` (created if missing) and returns their paths.
//! \throw InputError if the directory or a file cannot be written, naming it.
std::vector<std::string> write_pictures(const Atlas& atlas, const std::string& directory,
                                        const PictureOptions& options = {});

}  // namespace fa
