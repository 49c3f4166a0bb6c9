#include "segmenters/disk_growing.hpp"

#include <functional>
#include <queue>
#include <tuple>

#include "core/errors.hpp"

namespace fa {
namespace {

class DiskGrower {
 public:
  DiskGrower(const Mesh& mesh, const Topology& topology)
      : mesh_(mesh), topology_(topology), label_(mesh.num_faces(), -1) {}

  // Whether f can join region r and keep it a disk (see the header).
  bool keeps_disk(int f, int r) const {
    int shared = 0;
    int opposite = -1;  // with one shared edge k (corners k, k+1), the vertex at corner k+2
    for (int k = 0; k < 3; ++k) {
      const int g = topology_.face_neighbors[f][k];
      if (g >= 0 && label_[g] == r) {
        ++shared;
        opposite = mesh_.faces[f][(k + 2) % 3];
      }
    }
    if (shared == 2) return true;
    if (shared != 1) return false;
    // The vertex not on the shared edge must not touch the region yet.
    for (int g : topology_.vertex_faces.row(opposite))
      if (label_[g] == r) return false;
    return true;
  }

  using Entry = std::tuple<double, int, int>;  // key, region, face: smallest first
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

  //! Grows region first_label + r from seeds[r], all at once; only faces with allowed[f] (all when
  //! null) may join. Returns the faces assigned, in order.
  std::vector<int> grow(const std::vector<int>& seeds, int first_label, const std::function<double(int, int)>& key,
                        const std::vector<char>* allowed) {
    Queue queue;
    std::vector<int> assigned;
    auto assign = [&](int f, int r) {
      label_[f] = r;
      assigned.push_back(f);
      for (int g : topology_.face_neighbors[f])
        if (g >= 0 && label_[g] < 0 && (!allowed || (*allowed)[g])) queue.emplace(key(g, r), r, g);
    };
    for (int r = 0; r < static_cast<int>(seeds.size()); ++r) assign(seeds[r], first_label + r);
    while (!queue.empty()) {
      const auto [k, r, f] = queue.top();
      queue.pop();
      if (label_[f] >= 0 || !keeps_disk(f, r)) continue;
      assign(f, r);
    }
    return assigned;
  }

  std::vector<int>& labels() { return label_; }

 private:
  const Mesh& mesh_;
  const Topology& topology_;
  std::vector<int> label_;
};

}  // namespace

DiskRegions grow_disk_regions(const Mesh& mesh, const Topology& topology, std::span<const int> seed_faces,
                              const std::vector<std::vector<double>>& distances) {
  if (seed_faces.size() != distances.size())
    throw InputError("disk growing: one distance field per seed face is required");
  DiskGrower grower(mesh, topology);
  const int seeded = static_cast<int>(seed_faces.size());
  auto site_key = [&](int f, int r) {
    const Face& t = mesh.faces[f];
    return (distances[r][t[0]] + distances[r][t[1]] + distances[r][t[2]]) / 3.0;
  };
  grower.grow(std::vector<int>(seed_faces.begin(), seed_faces.end()), 0, site_key, nullptr);
  DiskRegions result;
  result.count = seeded;
  std::vector<int>& labels = grower.labels();
  std::vector<char> free(mesh.num_faces(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f) free[f] = labels[f] < 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (labels[f] >= 0) continue;
    // A new region over the leftover faces only, grown by distance from its first face.
    const Vec3 origin = (mesh.positions[mesh.faces[f][0]] + mesh.positions[mesh.faces[f][1]] +
                         mesh.positions[mesh.faces[f][2]]) / 3.0;
    auto key = [&](int g, int) {
      const Face& t = mesh.faces[g];
      return ((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0 - origin).norm();
    };
    for (int g : grower.grow({f}, result.count, key, &free)) free[g] = 0;
    ++result.count;
    ++result.extra_regions;
  }
  result.face_region = std::move(labels);
  return result;
}

}  // namespace fa
