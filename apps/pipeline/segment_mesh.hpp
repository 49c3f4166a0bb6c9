#pragma once
// The segmentation of a whole mesh as face labels, for a person or a program to look at without
// flattening anything (`featureatlas segment`, the library's fa::segment): every connected
// component is segmented on its own, as the pipeline does, and the charts are numbered component
// after component in the segmenter's order, as the pipeline numbers them.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mesh.hpp"
#include "core/progress.hpp"
#include "segmenters/segmenter.hpp"

namespace fa {

struct MeshSegmentation {
  std::vector<int> face_chart;   //!< #F: the chart of each face
  std::vector<int> face_region;  //!< #F: the feature region, numbered across components; -1: none
  int charts = 0, regions = 0, components = 0;
  nlohmann::json diagnostics = nlohmann::json::array();  //!< the segmenter's, per component
};

//! Segments every connected component of `mesh` (a validated mesh) with `segmenter`, component c
//! with component_seed(seed, c) as unwrap does (run_seeds.hpp); progress goes to `progress` as
//! the fraction of components done. `name` names the mesh in messages.
//! \post every face has a chart. \throw TopologyError naming `name` and the component;
//! CancelledError from `progress`.
MeshSegmentation segment_mesh(const Mesh& mesh, const Segmenter& segmenter, const std::string& name,
                              std::uint64_t seed, Progress& progress);

}  // namespace fa
