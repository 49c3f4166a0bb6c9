#pragma once
// What flows between the stages: a Segmentation (charts cut from one connected component), a
// ChartUV (a chart with texture coordinates) and, after packing, the atlas.

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mesh.hpp"

namespace fa {

//! A mesh that remembers where its elements came from while segmentation cuts it open and fills
//! holes: the working surface of a segmenter, and the surface of every chart.
struct TrackedMesh {
  Mesh mesh;  //!< input faces and filler faces alike
  //! #V of mesh: the vertex of the segmented (input) mesh this vertex copies, or -1 for a vertex
  //! that segmentation created (the centre and subdivision vertices of a hole filling).
  std::vector<int> vertex_source;
  //! #F of mesh: the face of the segmented (input) mesh, or -1 for a filler face. Filler faces
  //! are scaffold: they carry no stretch and never reach the output atlas.
  std::vector<int> face_source;

  bool is_filler(int f) const { return face_source[f] < 0; }
  int num_input_faces() const;
  //! The identity tracking of an input mesh.
  static TrackedMesh from_input(Mesh mesh);
};

//! One chart: a topological disk (chi = 1, one boundary loop) once its filler faces are counted.
//! It has its own vertices, so vertices on a cut appear once per chart they border.
struct Chart : TrackedMesh {
  std::string profile = "disk";  //!< "linear", "flat", "sphere", or the baseline's "disk"
  int region = -1;               //!< feature region id, -1 when the segmenter has none
};

//! `mesh` as a chart of the given profile and feature region.
Chart make_chart(TrackedMesh mesh, std::string profile, int region);

//! The result of segmenting one connected component.
struct Segmentation {
  std::vector<Chart> charts;
  std::vector<std::array<int, 2>> cut_edges;  //!< vertex pairs of the segmented mesh
  //! A distortion budget the segmenter asks for these charts (apps/pipeline/chart_budget.hpp: a
  //! chart above it is split once unfolded; the smaller of this and `segmenter.max_stretch` holds
  //! where both are set). 0: none (the feature segmenter sets it for man-made components).
  double max_stretch = 0.0;
  nlohmann::json diagnostics = nlohmann::json::object();  //!< counts, warnings, per-stage figures
};

//! A chart with one texture coordinate per chart vertex (filler vertices included).
struct ChartUV {
  Chart chart;
  std::vector<Vec2> uv;  //!< #V of chart.mesh
  std::vector<std::string> warnings;  //!< what the parameterizer had to give up on, for the report
  //! How the parameterizer reached the map (initializer, optimizer, its sweeps and energies), for
  //! the report; empty when it has nothing to say.
  nlohmann::json unfolding = nlohmann::json::object();
};

}  // namespace fa
