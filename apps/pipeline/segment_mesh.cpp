#include "apps/pipeline/segment_mesh.hpp"

#include <algorithm>

#include "apps/pipeline/run_seeds.hpp"
#include "core/errors.hpp"
#include "core/topology.hpp"

namespace fa {

MeshSegmentation segment_mesh(const Mesh& mesh, const Segmenter& segmenter, const std::string& name,
                              std::uint64_t seed, Progress& progress) {
  const ComponentLabels components = connected_components(mesh);
  std::vector<std::vector<int>> component_faces(components.count);
  for (int f = 0; f < mesh.num_faces(); ++f) component_faces[components.face_component[f]].push_back(f);

  MeshSegmentation result;
  result.components = components.count;
  result.face_chart.assign(mesh.num_faces(), -1);
  result.face_region.assign(mesh.num_faces(), -1);
  for (int c = 0; c < components.count; ++c) {
    const Submesh part = extract_submesh(mesh, component_faces[c]);
    Progress component_progress([&](std::string_view stage, double fraction) {
      progress.report(stage, (c + fraction) / components.count);
    });
    Segmentation segmentation;
    try {
      segmentation = segmenter.seeded_segment(part.mesh, component_seed(seed, c), component_progress);
    } catch (const CancelledError&) {
      throw;
    } catch (const Error& e) {
      throw TopologyError(name + ": component " + std::to_string(c) + ": " + e.what());
    }
    int component_regions = 0;
    for (const Chart& chart : segmentation.charts) {
      for (int f = 0; f < chart.mesh.num_faces(); ++f) {
        if (chart.is_filler(f)) continue;  // filler closes a hole; it is no face of the mesh
        const int face = part.face_source[chart.face_source[f]];
        result.face_chart[face] = result.charts;
        result.face_region[face] = chart.region >= 0 ? result.regions + chart.region : -1;
      }
      component_regions = std::max(component_regions, chart.region + 1);
      ++result.charts;
    }
    result.regions += component_regions;
    result.diagnostics.push_back(segmentation.diagnostics);
  }
  progress.report("segment", 1.0);
  return result;
}

}  // namespace fa
