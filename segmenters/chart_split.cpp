#include "segmenters/chart_split.hpp"

#include <algorithm>

#include "core/covariance.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "segmenters/chart_filler.hpp"
#include "segmenters/disk_growing.hpp"

namespace fa {

std::vector<Chart> split_chart(const Chart& chart, const ChartSplitOptions& options) {
  const Mesh& mesh = chart.mesh;
  std::vector<Chart> unsplit{chart};
  if (mesh.num_faces() < 2) return unsplit;
  const SurfaceCovariance covariance = surface_covariance(mesh);
  const Vec3 axis = covariance.axes.col(std::clamp(options.axis, 0, 2));
  const Topology topology = build_topology(mesh);
  // The extreme vertices along the axis; the lowest index wins ties, so the split is reproducible.
  int low = -1, high = -1;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (topology.vertex_faces.row_size(v) == 0) continue;
    const double t = axis.dot(mesh.positions[v]);
    if (low < 0 || t < axis.dot(mesh.positions[low])) low = v;
    if (high < 0 || t > axis.dot(mesh.positions[high])) high = v;
  }
  const std::vector<int> seeds{topology.vertex_faces.row(low)[0], topology.vertex_faces.row(high)[0]};
  if (seeds[0] == seeds[1]) return unsplit;
  const std::unique_ptr<GeodesicSolver> solver = make_geodesic_solver(mesh, topology, options.backend);
  const std::vector<std::vector<double>> distances{solver->distances(std::vector<int>{low}),
                                                   solver->distances(std::vector<int>{high})};
  const DiskRegions regions = grow_disk_regions(mesh, topology, seeds, distances);
  std::vector<std::vector<int>> faces(regions.count);
  for (int f = 0; f < mesh.num_faces(); ++f) faces[regions.face_region[f]].push_back(f);
  std::vector<Chart> pieces;
  for (const std::vector<int>& list : faces) {
    if (list.empty()) continue;
    Chart piece = make_chart(extract_tracked_submesh(chart, list), chart.profile, chart.region);
    for (Chart& trimmed : trim_chart_filler(std::move(piece))) pieces.push_back(std::move(trimmed));
  }
  merge_small_charts(pieces, options.min_piece_faces);
  if (pieces.size() < 2) return unsplit;
  straighten_seams(pieces, options.seams);
  return pieces;
}

}  // namespace fa
