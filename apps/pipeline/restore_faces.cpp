#include "apps/pipeline/restore_faces.hpp"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "core/errors.hpp"

namespace fa {
namespace {

// One corner of a face already in the atlas at a vertex of the file: the atlas face (kept faces
// by their index, put-back ones after them), its chart, and the corner's vertex and UV.
struct Corner {
  int face, chart, vertex, uv;
};

struct Placement {
  int chart = -1;
  Face vertices{};
  Face uv{};
};

class FaceRestorer {
 public:
  FaceRestorer(const ValidatedMesh& input, Atlas& atlas) : input_(input), atlas_(atlas) {
    for (const DroppedFace& d : input.dropped_faces)
      for (int u : d.vertices) corners_.try_emplace(u);
    // Only the file's vertices that dropped faces use need their corners listed.
    for (int f = 0; f < atlas.mesh.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int v = atlas.mesh.faces[f][k];
        if (auto it = corners_.find(input.vertex_source[v]); it != corners_.end())
          it->second.push_back({f, atlas.face_chart[f], v, atlas.uv_faces[f][k]});
      }
    for (int v = 0; v < atlas.mesh.num_vertices(); ++v)
      if (corners_.count(input.vertex_source[v])) first_copy_.try_emplace(input.vertex_source[v], v);
    restored_.resize(input.dropped_faces.size());
  }

  void run() {
    const std::vector<DroppedFace>& dropped = input_.dropped_faces;
    std::vector<Placement> placed(dropped.size());
    std::vector<char> done(dropped.size(), 0);
    // Duplicates whose twin was kept first; then the others, pass after pass, as long as one of
    // them finds a neighbour (placing one can give the next its neighbour).
    for (size_t d = 0; d < dropped.size(); ++d)
      if (dropped[d].twin >= 0) {
        placed[d] = from_twin(dropped[d]);
        done[d] = 1;
        add_corners(d, placed[d]);
      }
    for (bool progress = true; progress;) {
      progress = false;
      for (size_t d = 0; d < dropped.size(); ++d) {
        if (done[d]) continue;
        const Corner* neighbour = lowest_neighbour(dropped[d]);
        if (!neighbour) continue;
        placed[d] = beside(dropped[d], neighbour->face);
        done[d] = 1;
        progress = true;
        add_corners(d, placed[d]);
      }
    }
    for (size_t d = 0; d < dropped.size(); ++d)
      if (!done[d]) placed[d] = beside(dropped[d], 0);
    insert(placed);
  }

 private:
  Placement from_twin(const DroppedFace& d) const {
    const Face& twin = atlas_.mesh.faces[d.twin];
    Placement p;
    p.chart = atlas_.face_chart[d.twin];
    for (int k = 0; k < 3; ++k) {
      int j = 0;
      while (j < 3 && input_.vertex_source[twin[j]] != d.vertices[k]) ++j;
      if (j == 3) throw SolverError("input face " + std::to_string(d.record) + ": its twin has other vertices");
      p.vertices[k] = twin[j];
      p.uv[k] = atlas_.uv_faces[d.twin][j];
    }
    return p;
  }

  const Corner* lowest_neighbour(const DroppedFace& d) const {
    const Corner* best = nullptr;
    for (int u : d.vertices)
      for (const Corner& c : corners_.at(u))
        if (!best || c.face < best->face) best = &c;
    return best;
  }

  // The chart of atlas face `neighbour`; each corner at that chart's UV of its vertex (the
  // neighbour's own corner first), else at the centroid of the neighbour's UV triangle.
  Placement beside(const DroppedFace& d, int neighbour) {
    Placement p;
    p.chart = chart_of(neighbour);
    int centroid = -1;
    for (int k = 0; k < 3; ++k) {
      const int u = d.vertices[k];
      const Corner* on_chart = nullptr;
      for (const Corner& c : corners_.at(u))
        if (c.chart == p.chart && (!on_chart || (c.face == neighbour && on_chart->face != neighbour))) on_chart = &c;
      if (on_chart) {
        p.vertices[k] = on_chart->vertex;
        p.uv[k] = on_chart->uv;
        continue;
      }
      p.vertices[k] = vertex_for(u, d.positions[k]);
      if (centroid < 0) {
        const Face uv = uv_of(neighbour);
        centroid = static_cast<int>(atlas_.uv.size());
        atlas_.uv.push_back((atlas_.uv[uv[0]] + atlas_.uv[uv[1]] + atlas_.uv[uv[2]]) / 3.0);
      }
      p.uv[k] = centroid;
    }
    return p;
  }

  // An atlas vertex at file vertex u: a copy the kept faces use, else one added at its position.
  int vertex_for(int u, const Vec3& position) {
    if (auto it = first_copy_.find(u); it != first_copy_.end()) return it->second;
    const int v = atlas_.mesh.num_vertices();
    atlas_.mesh.positions.push_back(position);
    first_copy_.emplace(u, v);
    return v;
  }

  void add_corners(size_t d, const Placement& p) {
    const int face = num_kept() + static_cast<int>(d);
    restored_[d] = p;
    for (int k = 0; k < 3; ++k)
      corners_.at(input_.dropped_faces[d].vertices[k]).push_back({face, p.chart, p.vertices[k], p.uv[k]});
  }

  int num_kept() const { return static_cast<int>(input_.mesh.faces.size()); }
  int chart_of(int face) const { return face < num_kept() ? atlas_.face_chart[face] : restored_[face - num_kept()].chart; }
  Face uv_of(int face) const { return face < num_kept() ? atlas_.uv_faces[face] : restored_[face - num_kept()].uv; }

  // Merges the kept faces and the placed ones in input order.
  void insert(const std::vector<Placement>& placed) {
    const std::vector<DroppedFace>& dropped = input_.dropped_faces;
    const size_t total = atlas_.mesh.faces.size() + dropped.size();
    std::vector<Face> faces, uv_faces;
    std::vector<int> charts, sources;
    faces.reserve(total);
    uv_faces.reserve(total);
    charts.reserve(total);
    sources.reserve(total);
    size_t d = 0;
    for (int f = 0; f <= num_kept(); ++f) {
      for (; d < dropped.size() && dropped[d].kept_faces_before == f; ++d) {
        faces.push_back(placed[d].vertices);
        uv_faces.push_back(placed[d].uv);
        charts.push_back(placed[d].chart);
        sources.push_back(dropped[d].record);
      }
      if (f == num_kept()) break;
      faces.push_back(atlas_.mesh.faces[f]);
      uv_faces.push_back(atlas_.uv_faces[f]);
      charts.push_back(atlas_.face_chart[f]);
      sources.push_back(atlas_.input_face[f]);
    }
    atlas_.mesh.faces = std::move(faces);
    atlas_.uv_faces = std::move(uv_faces);
    atlas_.face_chart = std::move(charts);
    atlas_.input_face = std::move(sources);
  }

  const ValidatedMesh& input_;
  Atlas& atlas_;
  std::unordered_map<int, std::vector<Corner>> corners_;  // file vertex -> atlas corners at it
  std::unordered_map<int, int> first_copy_;               // file vertex -> lowest atlas vertex copying it
  std::vector<Placement> restored_;
};

}  // namespace

void restore_dropped_faces(const ValidatedMesh& input, Atlas& atlas) {
  if (input.dropped_faces.empty()) return;
  if (atlas.mesh.faces.size() != input.mesh.faces.size() || atlas.mesh.faces.empty())
    throw SolverError("restore_dropped_faces: the atlas does not hold the validated mesh's faces");
  FaceRestorer(input, atlas).run();
}

}  // namespace fa
