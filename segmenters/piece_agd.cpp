#include "segmenters/piece_agd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"

namespace fa {
namespace {

// Stored distances beyond this (1 GiB of floats) are refused: K sources x #V.
constexpr long long kMaxStoredDistances = 1LL << 28;

// Gauss-Seidel passes of the harmonic interpolation over the created vertices. A filled hole is a
// fan subdivided twice (four rings from the rim to the centre), so this is well converged.
constexpr int kInterpolationPasses = 30;

}  // namespace

PieceAgd::PieceAgd(const TrackedMesh& surface, const GeodesicSolver& solver, const AgdOptions& options,
                   const Progress& progress)
    : exponent_(options.n), surface_faces_(surface.mesh.faces) {
  check_agd_options(options);
  const Mesh& mesh = surface.mesh;
  if (mesh.num_faces() == 0) throw InputError("AGD: the mesh has no faces");
  const int nv = mesh.num_vertices();
  std::vector<char> referenced(nv, 0);
  for (const Face& face : mesh.faces)
    for (int v : face) referenced[v] = 1;
  std::vector<int> component;
  for (int v = 0; v < nv; ++v)
    if (referenced[v]) component.push_back(v);
  const AgdSources chosen = agd_sources(solver, component, options);
  const std::vector<int>& samples = chosen.vertices;
  cell_.assign(nv, -1);
  for (size_t i = 0; i < component.size(); ++i) cell_[component[i]] = chosen.cell[i];
  num_samples_ = static_cast<int>(samples.size());
  const auto* proxy = dynamic_cast<const ProxyGeodesicSolver*>(&solver);
  const int field_vertices = proxy ? proxy->proxy().mesh.num_vertices() : nv;
  const long long stored = static_cast<long long>(num_samples_) * field_vertices;
  if (stored > kMaxStoredDistances)
    throw ConfigError("AGD of pieces: " + std::to_string(num_samples_) + " sources x " +
                      std::to_string(field_vertices) + " vertices is too many distances to store; use fewer AGD sources");
  distances_.assign(static_cast<size_t>(stored), 0.0f);
  if (proxy) {
    carriers_ = proxy->proxy().carriers;
    proxy_vertex_.assign(nv, 0);
    for (int v : proxy->proxy().fine_vertex) proxy_vertex_[v] = 1;
  }
  tbb::parallel_for(0, num_samples_, [&](int k) {
    const int source[] = {samples[k]};
    const std::vector<double> field = proxy ? proxy->proxy_distances(source) : solver.distances(source);
    for (int v = 0; v < field_vertices; ++v)
      distances_[static_cast<size_t>(v) * num_samples_ + k] = static_cast<float>(field[v]);
  });
  progress.report("average geodesic distance", 1.0);

  // Input faces are never duplicated, so an input face names one face of the sampled surface, and
  // its corners name the copies of vertices that cuts duplicated.
  int largest_source = -1;
  for (int f : surface.face_source) largest_source = std::max(largest_source, f);
  base_face_of_input_.assign(largest_source + 1, -1);
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (surface.face_source[f] >= 0) base_face_of_input_[surface.face_source[f]] = f;
  base_vertex_source_ = surface.vertex_source;
}

std::vector<double> PieceAgd::piece_agd(const TrackedMesh& piece, int min_cells) const {
  const std::vector<int> base = base_vertices(piece);
  if (cells_met(base) < std::max(min_cells, 1)) return {};
  return evaluate(piece.mesh, base);
}

std::vector<char> PieceAgd::tip_candidates(const TrackedMesh& piece) const {
  if (proxy_vertex_.empty()) return std::vector<char>(piece.mesh.num_vertices(), 1);
  const std::vector<int> base = base_vertices(piece);
  std::vector<char> candidates(base.size(), 0);
  for (size_t v = 0; v < base.size(); ++v) candidates[v] = base[v] >= 0 && proxy_vertex_[base[v]];
  return candidates;
}

int PieceAgd::cells_on(const TrackedMesh& piece) const { return cells_met(base_vertices(piece)); }

int PieceAgd::cells_met(const std::vector<int>& base) const {
  std::vector<char> met(num_samples_, 0);
  for (int b : base)
    if (b >= 0) met[cell_[b]] = 1;
  return static_cast<int>(std::count(met.begin(), met.end(), 1));
}

std::vector<int> PieceAgd::base_vertices(const TrackedMesh& piece) const {
  // Each corner of an input face of the piece is the same input vertex as one corner of that
  // face on the sampled surface (cuts keep the corner order; the search only guards that).
  std::vector<int> base(piece.mesh.num_vertices(), -1);
  for (int f = 0; f < piece.mesh.num_faces(); ++f) {
    const int source = piece.face_source[f];
    if (source < 0 || source >= static_cast<int>(base_face_of_input_.size())) continue;
    const int base_face = base_face_of_input_[source];
    if (base_face < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = piece.mesh.faces[f][k];
      if (base[v] >= 0 || piece.vertex_source[v] < 0) continue;
      for (int j = 0; j < 3; ++j) {
        const int b = surface_faces_[base_face][(k + j) % 3];
        if (base_vertex_source_[b] == piece.vertex_source[v]) {
          if (cell_[b] >= 0) base[v] = b;
          break;
        }
      }
    }
  }
  return base;
}

std::vector<double> PieceAgd::evaluate(const Mesh& mesh, const std::vector<int>& base) const {
  const int nv = mesh.num_vertices();
  const int k_count = num_samples_;
  // The created vertices (no sampled vertex) and their neighbours.
  std::vector<int> created_index(nv, -1);
  std::vector<int> created;
  for (int v = 0; v < nv; ++v)
    if (base[v] < 0) {
      created_index[v] = static_cast<int>(created.size());
      created.push_back(v);
    }
  std::vector<std::vector<int>> neighbors(created.size());
  for (const Face& face : mesh.faces)
    for (int k = 0; k < 3; ++k)
      if (created_index[face[k]] >= 0) {
        neighbors[created_index[face[k]]].push_back(face[(k + 1) % 3]);
        neighbors[created_index[face[k]]].push_back(face[(k + 2) % 3]);
      }
  // Breadth-first layers from the sampled vertices: every created vertex takes the nearest
  // sampled one (in edges) as its origin, whose cell its area counts for.
  std::vector<int> origin(nv, -1), layer(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (base[v] >= 0) origin[v] = v, layer[v] = 0;
  std::vector<int> order;  // created vertices by layer, in `created` order within a layer
  std::vector<int> candidates;  // created indices next to the layer before, ascending
  std::vector<char> queued(created.size(), 0);
  for (size_t i = 0; i < created.size(); ++i)
    for (int w : neighbors[i])
      if (layer[w] == 0) {
        candidates.push_back(static_cast<int>(i));
        break;
      }
  for (int current = 1; !candidates.empty(); ++current) {
    const size_t layer_begin = order.size();
    for (int i : candidates) {
      const int v = created[i];
      for (int w : neighbors[i])
        if (layer[w] >= 0 && layer[w] < current) {
          origin[v] = origin[w];
          layer[v] = current;
          order.push_back(v);
          break;
        }
    }
    candidates.clear();
    for (size_t j = layer_begin; j < order.size(); ++j)
      for (int w : neighbors[created_index[order[j]]])
        if (created_index[w] >= 0 && layer[w] < 0 && !queued[created_index[w]]) {
          queued[created_index[w]] = 1;
          candidates.push_back(created_index[w]);
        }
    std::sort(candidates.begin(), candidates.end());
  }
  const std::vector<double> areas = vertex_areas(mesh);
  std::vector<double> cell_area(k_count, 0.0);
  for (int v = 0; v < nv; ++v)
    if (origin[v] >= 0) cell_area[cell_[base[origin[v]]]] += areas[v];
  double total_area = 0.0;
  for (double a : cell_area) total_area += a;

  std::vector<double> agd(nv, std::numeric_limits<double>::quiet_NaN());
  const int exponent = exponent_;
  tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& range) {
    for (int v = range.begin(); v < range.end(); ++v) {
      if (base[v] < 0) continue;
      double sum = 0.0;
      if (carriers_.empty()) {
        const float* d = &distances_[static_cast<size_t>(base[v]) * k_count];
        for (int k = 0; k < k_count; ++k)
          if (cell_area[k] > 0.0) sum = add_agd_term(sum, cell_area[k], d[k], exponent);
      } else {
        const ProxyCarrier& carrier = carriers_[base[v]];
        const float* d[3];
        for (int j = 0; j < 3; ++j) d[j] = &distances_[static_cast<size_t>(carrier.corner[j]) * k_count];
        for (int k = 0; k < k_count; ++k)
          if (cell_area[k] > 0.0) {
            const double g = carrier.weight[0] * d[0][k] + carrier.weight[1] * d[1][k] + carrier.weight[2] * d[2][k];
            sum = add_agd_term(sum, cell_area[k], g, exponent);
          }
      }
      agd[v] = agd_from_sum(sum, total_area, exponent);
    }
  });

  // Created vertices: the harmonic interpolation of the values around them (Gauss-Seidel in layer
  // order from their origin's value). It has no maxima of its own, so the fillers add no tips:
  // continuing the distances instead (along edges) leaves ridges of spurious maxima on them.
  for (int v : order) agd[v] = agd[origin[v]];
  for (int pass = 0; pass < kInterpolationPasses; ++pass)
    for (int v : order) {
      double sum = 0.0;
      int count = 0;
      for (int w : neighbors[created_index[v]])
        if (origin[w] >= 0) sum += agd[w], ++count;
      agd[v] = sum / count;
    }

  std::vector<int> valued;
  for (int v = 0; v < nv; ++v)
    if (!std::isnan(agd[v])) valued.push_back(v);
  normalize_agd(agd, valued);
  return agd;
}

}  // namespace fa
