#include "segmenters/chart_filler.hpp"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <unordered_map>
#include <utility>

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

Chart chart_of_faces(const Chart& chart, const std::vector<int>& faces) {
  return make_chart(extract_tracked_submesh(chart, faces), chart.profile, chart.region);
}

// An edge of an input face of a chart, from corner `corner` of `face` to the next corner.
struct InputEdgeSide {
  int face = -1;
  int corner = -1;
};

// Input vertex pair as one key, whichever way the edge runs.
std::uint64_t undirected_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// The boundary edges of `chart` that are edges of its input faces, keyed by their input vertices.
std::vector<std::pair<std::uint64_t, InputEdgeSide>> boundary_input_edges(const Chart& chart) {
  const Topology topology = build_topology(chart.mesh);
  std::vector<std::pair<std::uint64_t, InputEdgeSide>> edges;
  for (int f = 0; f < chart.mesh.num_faces(); ++f) {
    if (chart.is_filler(f)) continue;
    for (int k = 0; k < 3; ++k) {
      if (!topology.is_boundary_edge(topology.face_edges[f][k])) continue;
      const int a = chart.vertex_source[chart.mesh.faces[f][k]];
      const int b = chart.vertex_source[chart.mesh.faces[f][(k + 1) % 3]];
      if (a >= 0 && b >= 0) edges.push_back({undirected_key(a, b), {f, k}});
    }
  }
  return edges;
}

// `host` and `piece` glued along the input edges they share (host side, piece side), then trimmed
// of the filler the union does not need; nothing when the gluing is inconsistent (the edges run the
// same way, or a vertex would be glued to two), the union is not a disk, or trimming splits it.
std::optional<Chart> glue_charts(const Chart& host, const Chart& piece,
                                 const std::vector<std::pair<InputEdgeSide, InputEdgeSide>>& shared,
                                 FillerTrimReport& report) {
  std::vector<int> piece_to_host(piece.mesh.num_vertices(), -1), host_to_piece(host.mesh.num_vertices(), -1);
  auto glue = [&](int p, int h) {
    if (piece_to_host[p] >= 0 || host_to_piece[h] >= 0) return piece_to_host[p] == h && host_to_piece[h] == p;
    piece_to_host[p] = h;
    host_to_piece[h] = p;
    return true;
  };
  for (const auto& [host_side, piece_side] : shared) {
    const Face& h = host.mesh.faces[host_side.face];
    const Face& p = piece.mesh.faces[piece_side.face];
    const int h0 = h[host_side.corner], h1 = h[(host_side.corner + 1) % 3];
    const int p0 = p[piece_side.corner], p1 = p[(piece_side.corner + 1) % 3];
    // Oriented the same way, the piece's p0 -> p1 is the host's h1 -> h0.
    if (piece.vertex_source[p0] != host.vertex_source[h1]) return std::nullopt;
    if (!glue(p0, h1) || !glue(p1, h0)) return std::nullopt;
  }
  Chart merged = host;
  for (int v = 0; v < piece.mesh.num_vertices(); ++v) {
    if (piece_to_host[v] >= 0) continue;
    piece_to_host[v] = merged.mesh.num_vertices();
    merged.mesh.positions.push_back(piece.mesh.positions[v]);
    merged.vertex_source.push_back(piece.vertex_source[v]);
  }
  for (int f = 0; f < piece.mesh.num_faces(); ++f) {
    const Face& t = piece.mesh.faces[f];
    merged.mesh.faces.push_back({piece_to_host[t[0]], piece_to_host[t[1]], piece_to_host[t[2]]});
    merged.face_source.push_back(piece.face_source[f]);
  }
  if (!is_topological_disk(merged.mesh)) return std::nullopt;
  FillerTrimReport trim_report;
  std::vector<Chart> trimmed = trim_chart_filler(std::move(merged), &trim_report);
  if (trimmed.size() != 1) return std::nullopt;
  report.filler_faces_removed += trim_report.filler_faces_removed;
  return std::move(trimmed[0]);
}

}  // namespace

std::vector<Chart> trim_chart_filler(Chart chart, FillerTrimReport* report) {
  const int num_faces = chart.mesh.num_faces();
  const int input_faces = chart.num_input_faces();
  if (input_faces == 0) return {};
  if (input_faces == num_faces) {
    std::vector<Chart> unchanged;
    unchanged.push_back(std::move(chart));
    return unchanged;
  }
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
    if (std::all_of(pieces.begin(), pieces.end(), [](const Chart& c) { return is_topological_disk(c.mesh); })) {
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

void merge_small_charts(std::vector<Chart>& charts, int min_input_faces, FillerTrimReport* report) {
  const auto small_chart = [&](const Chart& c) {
    const int faces = c.num_input_faces();
    return faces > 0 && faces < min_input_faces;
  };
  if (std::none_of(charts.begin(), charts.end(), small_chart)) return;
  FillerTrimReport local;
  FillerTrimReport& counts = report ? *report : local;
  const int num_charts = static_cast<int>(charts.size());
  std::vector<std::vector<std::pair<std::uint64_t, InputEdgeSide>>> edges(num_charts);
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, InputEdgeSide>>> sides;  // key -> (chart, side)
  auto index = [&](int c) {
    edges[c] = boundary_input_edges(charts[c]);
    for (const auto& [key, side] : edges[c]) sides[key].push_back({c, side});
  };
  auto unindex = [&](int c) {
    for (const auto& [key, side] : edges[c]) std::erase_if(sides[key], [c](const auto& entry) { return entry.first == c; });
    edges[c].clear();
  };
  std::vector<int> input_faces(num_charts);
  for (int c = 0; c < num_charts; ++c) {
    input_faces[c] = charts[c].num_input_faces();
    if (input_faces[c] > 0) index(c);
  }
  std::vector<char> alive(num_charts, 1);
  for (bool merged_any = true; merged_any;) {
    merged_any = false;
    std::vector<int> small;
    for (int c = 0; c < num_charts; ++c)
      if (alive[c] && input_faces[c] > 0 && input_faces[c] < min_input_faces) small.push_back(c);
    std::stable_sort(small.begin(), small.end(), [&](int a, int b) { return input_faces[a] < input_faces[b]; });
    for (int piece : small) {
      if (!alive[piece] || input_faces[piece] >= min_input_faces) continue;
      std::map<int, std::vector<std::pair<InputEdgeSide, InputEdgeSide>>> shared;  // host -> (host side, piece side)
      for (const auto& [key, side] : edges[piece])
        for (const auto& [c, other] : sides[key])
          if (c != piece) shared[c].push_back({other, side});
      // The neighbour with the longest common boundary first.
      std::vector<int> hosts;
      for (const auto& entry : shared) hosts.push_back(entry.first);
      std::stable_sort(hosts.begin(), hosts.end(), [&](int a, int b) { return shared[a].size() > shared[b].size(); });
      for (int host : hosts) {
        std::optional<Chart> merged = glue_charts(charts[host], charts[piece], shared[host], counts);
        if (!merged) continue;
        unindex(host);
        unindex(piece);
        charts[host] = std::move(*merged);
        input_faces[host] += input_faces[piece];
        alive[piece] = 0;
        index(host);
        ++counts.charts_merged;
        merged_any = true;
        break;
      }
    }
  }
  int kept = 0;
  for (int c = 0; c < num_charts; ++c) {
    if (!alive[c]) continue;
    if (kept != c) charts[kept] = std::move(charts[c]);
    ++kept;
  }
  charts.resize(kept);
}

std::vector<std::uint64_t> boundary_input_edge_keys(const Chart& chart) {
  std::vector<std::uint64_t> keys;
  for (const auto& [key, side] : boundary_input_edges(chart)) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

std::optional<Chart> glue_neighbour_charts(const Chart& host, const Chart& piece) {
  std::unordered_map<std::uint64_t, InputEdgeSide> host_sides;
  for (const auto& [key, side] : boundary_input_edges(host)) host_sides.emplace(key, side);
  std::vector<std::pair<InputEdgeSide, InputEdgeSide>> shared;
  for (const auto& [key, side] : boundary_input_edges(piece)) {
    const auto it = host_sides.find(key);
    if (it != host_sides.end()) shared.push_back({it->second, side});
  }
  if (shared.empty()) return std::nullopt;
  FillerTrimReport ignored;
  return glue_charts(host, piece, shared, ignored);
}

}  // namespace fa
