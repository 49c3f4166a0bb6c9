// Every mesh of the shared set against its row in MANIFEST.md: the clean ones load with the
// listed vertex, face, component, boundary-loop and genus figures; the defective ones give their
// error or a repair report with the listed defect counts.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/errors.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

struct ManifestRow {
  std::string file;
  std::string vertices, faces, components, loops, genus, notes;
};

std::string trim(std::string s) {
  const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<ManifestRow> read_manifest(const fs::path& path) {
  std::vector<ManifestRow> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream cells_in(line.substr(1));
    for (std::string cell; std::getline(cells_in, cell, '|');) cells.push_back(trim(cell));
    if (cells.size() < 11 || !std::regex_search(cells[0], std::regex(R"(\.(obj|off|ply|stl)$)"))) continue;
    rows.push_back({cells[0], cells[5], cells[6], cells[7], cells[8], cells[9], cells[10]});
  }
  return rows;
}

// The number after "<label>: " in the notes, or -1.
int note_count(const std::string& notes, const std::string& label) {
  std::smatch match;
  if (std::regex_search(notes, match, std::regex(label + ": ([0-9]+)"))) return std::stoi(match[1]);
  return -1;
}

// Files that must be rejected, and a part of their message.
const std::map<std::string, std::string> kRejected = {
    {"dinosaur_bad_indices.obj", "face index out of range"},
    {"zero_area_face.obj", "no faces left after dropping 1 zero-area"},
    {"all_degen.off", "no faces left after dropping 7 zero-area"},
};

TEST(SharedMeshes, MatchTheManifest) {
  const fs::path dir = FEATUREATLAS_SHARED_MESHES_DIR;
  if (!fs::exists(dir / "MANIFEST.md")) GTEST_SKIP() << "no shared meshes at " << dir;
  const std::vector<ManifestRow> rows = read_manifest(dir / "MANIFEST.md");
  ASSERT_GE(rows.size(), 60u);
  int clean = 0, repaired = 0;
  for (const ManifestRow& row : rows) {
    SCOPED_TRACE(row.file);
    const std::string path = (dir / row.file).string();
    if (kRejected.count(row.file)) {
      try {
        load_mesh(path);
        ADD_FAILURE() << "loaded without error";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(kRejected.at(row.file)), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      }
      continue;
    }
    const ValidatedMesh loaded = load_mesh(path);
    const RepairReport& report = loaded.report;
    // Defect counts the manifest lists are what validation finds.
    const int duplicates = note_count(row.notes, "duplicated faces");
    EXPECT_EQ(static_cast<int>(report.duplicate_faces.size()), std::max(duplicates, 0));
    EXPECT_EQ(static_cast<int>(report.zero_area_faces.size()), std::max(note_count(row.notes, "zero-area faces"), 0));
    // A face record with fewer than three references is skipped, one with three or more but a
    // repeated one is a repeated-index face; the manifest counts both as repeated.
    EXPECT_EQ(static_cast<int>(report.skipped_records.size() + report.repeated_index_faces.size()),
              std::max(note_count(row.notes, "malformed face lines"), 0) +
                  std::max(note_count(row.notes, "faces with repeated index"), 0));
    const int non_manifold_edges = note_count(row.notes, "non-manifold edges");
    // meshstats counts the edges of faces with a repeated index too, and of both copies of a
    // duplicated face, which validation has dropped before it looks at edges.
    if (duplicates <= 0 && report.skipped_records.empty() && report.repeated_index_faces.empty()) {
      EXPECT_EQ(report.non_manifold_edges, std::max(non_manifold_edges, 0));
    }
    if (row.notes.find("inconsistently oriented") != std::string::npos) {
      EXPECT_GT(report.flipped_faces, 0);
    }
    if (row.notes.find("non-orientable") != std::string::npos) {
      EXPECT_EQ(report.non_orientable_components, 1);
    }
    if (report.zero_area_faces.empty() && report.skipped_records.empty() && report.repeated_index_faces.empty()) {
      EXPECT_EQ(report.unreferenced_vertices, std::max(note_count(row.notes, "unreferenced vertices"), 0));
    }
    // meshstats does not count the malformed face lines it skips.
    EXPECT_EQ(report.input_faces - std::max(note_count(row.notes, "malformed face lines"), 0), std::stoi(row.faces));
    EXPECT_EQ(report.input_vertices, std::stoi(row.vertices));

    // Every input face appears (the triangles of a polygon one after the other), or was dropped.
    std::vector<int> sources = loaded.face_source;
    EXPECT_TRUE(std::is_sorted(sources.begin(), sources.end()));
    sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
    EXPECT_EQ(sources.size() + report.skipped_records.size() + report.duplicate_faces.size() +
                  report.zero_area_faces.size() + report.repeated_index_faces.size(),
              static_cast<size_t>(report.input_faces));

    // The result is manifold: at most two faces per edge.
    const Topology topology = build_topology(loaded.mesh);
    for (int e = 0; e < topology.num_edges(); ++e) ASSERT_LE(topology.edge_faces.row_size(e), 2);

    // Flipping faces keeps the topology; dropping or splitting changes what the manifest lists.
    if (report.vertex_copies_added > 0 || report.non_orientable_components > 0 || !report.duplicate_faces.empty() ||
        !report.zero_area_faces.empty() || !report.skipped_records.empty() || !report.repeated_index_faces.empty()) {
      ++repaired;
      EXPECT_FALSE(report.warnings.empty());
      continue;
    }
    ++clean;
    const std::vector<ComponentInfo> info = component_info(loaded.mesh);
    EXPECT_EQ(std::to_string(info.size()), row.components);
    int loops = 0;
    for (const ComponentInfo& c : info) loops += c.boundary_loops;
    EXPECT_EQ(std::to_string(loops), row.loops);
    EXPECT_EQ(loaded.mesh.num_vertices() + report.unreferenced_vertices, std::stoi(row.vertices));
    // Genus per component, largest first, as "g" or "g(b)"; long lists end in "...".
    std::vector<ComponentInfo> sorted = info;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const ComponentInfo& a, const ComponentInfo& b) { return a.faces > b.faces; });
    std::stringstream genus_in(row.genus);
    size_t c = 0;
    for (std::string item; std::getline(genus_in, item, ',') && c < sorted.size(); ++c) {
      item = trim(item);
      if (item.find("...") != std::string::npos) break;
      const std::string expected = std::to_string(sorted[c].genus) + (sorted[c].closed() ? "" : "(b)");
      EXPECT_EQ(item, expected) << "component " << c;
    }
  }
  EXPECT_GE(clean, 40);
  EXPECT_GE(repaired, 10);
}

}  // namespace
}  // namespace fa
