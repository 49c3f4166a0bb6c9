#include "segmenters/piece_agd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"
#include "core/farthest_point_sampling.hpp"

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
  const int first = static_cast<int>(std::find(referenced.begin(), referenced.end(), 1) - referenced.begin());
  const int size = static_cast<int>(std::count(referenced.begin(), referenced.end(), 1));

  std::vector<int> samples;
  cell_.assign(nv, -1);
  if (options.sources == 0 || options.sources >= size) {
    for (int v = 0; v < nv; ++v)
      if (referenced[v]) {
        cell_[v] = static_cast<int>(samples.size());
        samples.push_back(v);
      }
  } else {
    FarthestPointSamples sampling = farthest_point_samples(solver, options.sources, first);
    samples = std::move(sampling.samples);
    cell_ = std::move(sampling.nearest_sample);
  }
  num_samples_ = static_cast<int>(samples.size());
  const long long stored = static_cast<long long>(num_samples_) * nv;
  if (stored > kMaxStoredDistances)
    throw ConfigError("AGD of pieces: " + std::to_string(num_samples_) + " sources x " + std::to_string(nv) +
                      " vertices is too many distances to store; use fewer AGD sources");
  distances_.assign(static_cast<size_t>(stored), 0.0f);
  tbb::parallel_for(0, num_samples_, [&](int k) {
    const int source[] = {samples[k]};
    const std::vector<double> field = solver.distances(source);
    for (int v = 0; v < nv; ++v) distances_[static_cast<size_t>(v) * num_samples_ + k] = static_cast<float>(field[v]);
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

std::vector<double> PieceAgd::piece_agd(const TrackedMesh& piece) const {
  const std::vector<int> base = base_vertices(piece);
  if (std::all_of(base.begin(), base.end(), [](int b) { return b < 0; })) return {};
  return evaluate(piece.mesh, base);
}

int PieceAgd::cells_on(const TrackedMesh& piece) const {
  std::vector<char> met(num_samples_, 0);
  for (int b : base_vertices(piece))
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
  std::vector<int> order;  // created vertices by layer
  for (int current = 1;; ++current) {
    const size_t reached = order.size();
    for (size_t i = 0; i < created.size(); ++i) {
      const int v = created[i];
      if (layer[v] >= 0) continue;
      for (int w : neighbors[i])
        if (layer[w] >= 0 && layer[w] < current) {
          origin[v] = origin[w];
          layer[v] = current;
          order.push_back(v);
          break;
        }
    }
    if (order.size() == reached) break;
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
      const float* d = &distances_[static_cast<size_t>(base[v]) * k_count];
      double sum = 0.0;
      for (int k = 0; k < k_count; ++k) {
        if (!(cell_area[k] > 0.0)) continue;
        const double g = d[k];
        if (exponent == 0)
          sum = std::max(sum, g);
        else
          sum += cell_area[k] * (exponent == 1 ? g : g * g);
      }
      if (exponent == 0)
        agd[v] = sum;
      else if (total_area > 0.0)
        agd[v] = exponent == 1 ? sum / total_area : std::sqrt(sum / total_area);
      else
        agd[v] = 0.0;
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

  double minimum = std::numeric_limits<double>::infinity();
  for (double a : agd)
    if (!std::isnan(a)) minimum = std::min(minimum, a);
  for (double& a : agd)
    if (!std::isnan(a)) a = minimum > 0.0 ? a / minimum : 1.0;
  return agd;
}

}  // namespace fa
