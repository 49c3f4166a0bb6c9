#include "segmenters/chart_filler.hpp"

#include <algorithm>
#include <deque>

#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "core/union_find.hpp"

namespace fa {
namespace {

// The faces left after peeling filler faces off the boundary of `chart` while it stays a disk.
std::vector<char> peel_boundary_filler(const TrackedMesh& chart, const Topology& topology) {
  const int num_faces = chart.mesh.num_faces();
  std::vector<char> alive(num_faces, 1);
  std::vector<int> edge_faces(topology.num_edges());
  for (int e = 0; e < topology.num_edges(); ++e) edge_faces[e] = topology.edge_faces.row_size(e);
  std::vector<int> boundary_edges_at(chart.mesh.num_vertices(), 0);
  for (int e = 0; e < topology.num_edges(); ++e)
    if (edge_faces[e] == 1)
      for (int v : topology.edges[e]) ++boundary_edges_at[v];
  std::deque<int> queue;
  for (int f = 0; f < num_faces; ++f)
    if (chart.is_filler(f)) queue.push_back(f);
  int remaining = num_faces;
  while (!queue.empty() && remaining > 1) {
    const int f = queue.front();
    queue.pop_front();
    if (!alive[f]) continue;
    int on_boundary = 0, boundary_edge = -1;
    for (int k = 0; k < 3; ++k)
      if (edge_faces[topology.face_edges[f][k]] == 1) {
        ++on_boundary;
        boundary_edge = k;
      }
    // One boundary edge: removing the face keeps a disk only if the opposite corner is interior
    // (else the disk would split there). Two: an ear, always removable. Three: the last face.
    if (on_boundary == 0 || on_boundary == 3) continue;
    if (on_boundary == 1 && boundary_edges_at[chart.mesh.faces[f][(boundary_edge + 2) % 3]] > 0) continue;
    alive[f] = 0;
    --remaining;
    for (int k = 0; k < 3; ++k) {
      const int e = topology.face_edges[f][k];
      const int change = edge_faces[e] == 1 ? -1 : (edge_faces[e] == 2 ? 1 : 0);
      --edge_faces[e];
      for (int v : topology.edges[e]) boundary_edges_at[v] += change;
      for (int g : topology.edge_faces.row(e))
        if (alive[g] && chart.is_filler(g)) queue.push_back(g);
    }
  }
  return alive;
}

// Labels of the edge-connected components of the faces with `member[f]`, -1 elsewhere.
std::vector<int> edge_components(const Topology& topology, const std::vector<char>& member, int& count) {
  const int num_faces = static_cast<int>(member.size());
  UnionFind sets(num_faces);
  for (int e = 0; e < topology.num_edges(); ++e) {
    const auto faces = topology.edge_faces.row(e);
    for (size_t i = 1; i < faces.size(); ++i)
      if (member[faces[0]] && member[faces[i]]) sets.unite(faces[0], faces[i]);
  }
  std::vector<int> label(num_faces, -1), root_label(num_faces, -1);
  count = 0;
  for (int f = 0; f < num_faces; ++f) {
    if (!member[f]) continue;
    const int root = sets.find(f);
    if (root_label[root] < 0) root_label[root] = count++;
    label[f] = root_label[root];
  }
  return label;
}

// A connected manifold disk: Euler characteristic 1 and one boundary loop through distinct vertices.
bool is_disk(const Mesh& mesh) {
  const Topology topology = build_topology(mesh);
  for (int e = 0; e < topology.num_edges(); ++e)
    if (!topology.is_manifold_edge(e)) return false;
  if (connected_components(mesh).count != 1 || euler_characteristic(mesh) != 1) return false;
  const std::vector<std::vector<int>> loops = boundary_loops(mesh, topology);
  if (loops.size() != 1) return false;
  std::vector<int> loop = loops[0];
  std::sort(loop.begin(), loop.end());
  return std::adjacent_find(loop.begin(), loop.end()) == loop.end();
}

Chart chart_of_faces(const Chart& chart, const std::vector<int>& faces) {
  Chart piece;
  static_cast<TrackedMesh&>(piece) = extract_tracked_submesh(chart, faces);
  piece.profile = chart.profile;
  piece.region = chart.region;
  return piece;
}

}  // namespace

std::vector<Chart> trim_chart_filler(const Chart& chart, FillerTrimReport* report) {
  const int num_faces = chart.mesh.num_faces();
  const int input_faces = chart.num_input_faces();
  if (input_faces == 0) return {};
  if (input_faces == num_faces) return {chart};
  const Topology topology = build_topology(chart.mesh);
  const std::vector<char> alive = peel_boundary_filler(chart, topology);

  // Input pieces, and the filler components between them.
  std::vector<char> is_input(num_faces, 0), is_filler(num_faces, 0);
  for (int f = 0; f < num_faces; ++f) {
    is_input[f] = alive[f] && !chart.is_filler(f);
    is_filler[f] = alive[f] && chart.is_filler(f);
  }
  int num_pieces = 0, num_fillers = 0;
  const std::vector<int> piece = edge_components(topology, is_input, num_pieces);
  const std::vector<int> filler = edge_components(topology, is_filler, num_fillers);

  std::vector<int> keep;
  for (int f = 0; f < num_faces; ++f)
    if (alive[f]) keep.push_back(f);
  std::vector<Chart> result{chart_of_faces(chart, keep)};
  if (num_pieces > 1) {
    // The one piece each filler component borders, -1 when it borders several or the boundary.
    constexpr int kUnseen = -2;
    std::vector<int> owner(num_fillers, kUnseen);
    for (int e = 0; e < topology.num_edges(); ++e) {
      int filler_component = -1, piece_label = -1, alive_faces = 0;
      for (int f : topology.edge_faces.row(e)) {
        if (!alive[f]) continue;
        ++alive_faces;
        if (filler[f] >= 0) filler_component = filler[f];
        if (piece[f] >= 0) piece_label = piece[f];
      }
      if (filler_component < 0) continue;
      int& o = owner[filler_component];
      if (alive_faces == 1)
        o = -1;  // reaches the chart's boundary
      else if (piece_label >= 0)
        o = (o == kUnseen || o == piece_label) ? piece_label : -1;
    }
    std::vector<std::vector<int>> piece_faces(num_pieces);
    for (int f = 0; f < num_faces; ++f) {
      if (piece[f] >= 0) piece_faces[piece[f]].push_back(f);
      if (filler[f] >= 0 && owner[filler[f]] >= 0) piece_faces[owner[filler[f]]].push_back(f);
    }
    std::vector<Chart> pieces;
    for (std::vector<int>& faces : piece_faces) {
      std::sort(faces.begin(), faces.end());
      pieces.push_back(chart_of_faces(chart, faces));
    }
    if (std::all_of(pieces.begin(), pieces.end(), [](const Chart& c) { return is_disk(c.mesh); })) {
      result = std::move(pieces);
      if (report) ++report->charts_split;
    }
  }
  if (report) {
    int kept = 0;
    for (const Chart& c : result) kept += c.mesh.num_faces() - c.num_input_faces();
    report->filler_faces_removed += (num_faces - input_faces) - kept;
  }
  return result;
}

}  // namespace fa
