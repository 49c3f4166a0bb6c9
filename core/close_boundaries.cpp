#include "core/close_boundaries.hpp"

#include <string>

#include "core/errors.hpp"
#include "core/topology.hpp"

namespace fa {

std::vector<FilledHole> close_boundaries(TrackedMesh& mesh, const HoleFillingOptions& options) {
  return close_boundaries(mesh, boundary_loops(mesh.mesh, build_topology(mesh.mesh)), options);
}

std::vector<FilledHole> close_boundaries(TrackedMesh& mesh, const std::vector<std::vector<int>>& loops,
                                         const HoleFillingOptions& options) {
  std::vector<int> passes(mesh.mesh.num_vertices(), 0);
  for (const std::vector<int>& loop : loops)
    for (int v : loop)
      if (++passes[v] > 1)
        throw TopologyError("close boundaries: the boundary touches itself at vertex " + std::to_string(v) +
                            " (non-manifold vertex); cannot fill it with disks");
  std::vector<FilledHole> holes;
  for (const std::vector<int>& loop : loops) holes.push_back(fill_hole(mesh, loop, options));
  return holes;
}

}  // namespace fa
