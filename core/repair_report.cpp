// What validation reports: the figures as JSON and the warnings a user reads.

#include <sstream>

#include "core/repair_report.hpp"

namespace fa {
namespace {

std::string list_preview(const std::vector<int>& items) {
  std::ostringstream out;
  for (size_t i = 0; i < items.size() && i < 8; ++i) out << (i ? ", " : "") << items[i];
  if (items.size() > 8) out << ", ...";
  return out.str();
}

}  // namespace

bool RepairReport::repaired() const {
  return !skipped_records.empty() || !repeated_index_faces.empty() || !zero_area_faces.empty() ||
         !duplicate_faces.empty() || collapsed_edges > 0 || non_manifold_edges > 0 || non_manifold_vertices > 0 || faces_cut_loose > 0 ||
         vertex_copies_added > 0 || flipped_faces > 0 || non_orientable_components > 0;
}

nlohmann::json RepairReport::to_json() const {
  nlohmann::json skipped = nlohmann::json::array();
  for (const auto& s : skipped_records) skipped.push_back({{"face", s.record}, {"line", s.line}, {"reason", s.reason}});
  return {{"input_vertices", input_vertices},
          {"input_faces", input_faces},
          {"skipped_face_records", skipped},
          {"triangulated_polygons", triangulated_polygons},
          {"dropped_repeated_index_faces", repeated_index_faces},
          {"dropped_zero_area_faces", zero_area_faces},
          {"collapsed_zero_length_edges", collapsed_edges},
          {"dropped_duplicate_faces", duplicate_faces},
          {"non_manifold_edges", non_manifold_edges},
          {"non_manifold_vertices", non_manifold_vertices},
          {"faces_cut_loose", faces_cut_loose},
          {"vertex_copies_added", vertex_copies_added},
          {"flipped_faces", flipped_faces},
          {"non_orientable_components", non_orientable_components},
          {"orientation_cut_edges", orientation_cut_edges},
          {"unreferenced_vertices", unreferenced_vertices},
          {"warnings", warnings}};
}

void RepairReport::write_warnings() {
  auto& w = warnings;
  w.clear();
  if (!skipped_records.empty())
    w.push_back(std::to_string(skipped_records.size()) + " malformed face record(s) skipped (line " +
                std::to_string(skipped_records[0].line) + ": " + skipped_records[0].reason + ")");
  if (!repeated_index_faces.empty())
    w.push_back(std::to_string(repeated_index_faces.size()) + " face(s) with a repeated vertex left out of the surface (faces " +
                list_preview(repeated_index_faces) + "; the atlas gives them UVs on a neighbouring chart)");
  if (!zero_area_faces.empty())
    w.push_back(std::to_string(zero_area_faces.size()) + " zero-area face(s) left out of the surface (faces " +
                list_preview(zero_area_faces) + "; the atlas gives them UVs on a neighbouring chart)");
  if (collapsed_edges > 0)
    w.push_back(std::to_string(collapsed_edges) +
                " zero-length edge(s) collapsed (their coincident ends welded), so that their zero-area faces "
                "leave no slit");
  if (!duplicate_faces.empty())
    w.push_back(std::to_string(duplicate_faces.size()) + " duplicate face(s) left out of the surface (faces " +
                list_preview(duplicate_faces) + "; the atlas gives them their twin's UVs)");
  if (non_manifold_edges > 0 || non_manifold_vertices > 0)
    w.push_back(std::to_string(non_manifold_edges) + " non-manifold edge(s) and " +
                std::to_string(non_manifold_vertices) + " non-manifold vertex(es) split (" +
                std::to_string(vertex_copies_added) + " vertex copies, " + std::to_string(faces_cut_loose) +
                " face(s) cut loose)");
  if (flipped_faces > 0)
    w.push_back(std::to_string(flipped_faces) + " face(s) flipped to make the orientation consistent");
  if (non_orientable_components > 0)
    w.push_back(std::to_string(non_orientable_components) +
                " non-orientable component(s) (e.g. a Moebius strip) cut open along " +
                std::to_string(orientation_cut_edges) + " edge(s)");
}

}  // namespace fa
