#pragma once
// Pictures of a segmentation for a person to look at: the input mesh with every face in the
// colour of its chart (or feature region), as a PNG of several orthographic views side by side and
// as a PLY with vertex colours (one vertex copy per label, so any viewer shows sharp borders).

#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! A well separated colour for label i >= 0 (hues stepped by the golden angle); grey for -1.
Vec3 label_colour(int label);

struct LabelledViewOptions {
  int view_size = 400;  //!< pixels per side of each view
  //! Directions from the model towards the camera, one view each, left to right.
  std::vector<Vec3> views = {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 0, -1), Vec3(-1, 0, 0), Vec3(0, 1, 0)};
};

//! Renders `mesh` (face_label: #F, -1 for unlabelled) with a headlight and writes a PNG.
//! \throw InputError when the file cannot be written, naming it.
void write_labelled_views_png(const Mesh& mesh, const std::vector<int>& face_label, const std::string& path,
                              const LabelledViewOptions& options = {});

//! Writes an ASCII PLY of `mesh` with per-vertex colours from face_label (#F).
//! \throw InputError when the file cannot be written, naming it.
void write_labelled_ply(const Mesh& mesh, const std::vector<int>& face_label, const std::string& path);

}  // namespace fa
