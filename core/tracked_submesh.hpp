#pragma once
// Pieces of a TrackedMesh that keep their tracking: the faces of a chart or of a feature region,
// with vertex_source and face_source still naming the input mesh.

#include <span>
#include <vector>

#include "core/chart.hpp"

namespace fa {

//! The listed faces (in that order) with the vertices they use, renumbered compactly; the sources
//! of every vertex and face are those of `mesh`.
TrackedMesh extract_tracked_submesh(const TrackedMesh& mesh, std::span<const int> faces);

//! The connected components (faces sharing a vertex) of `mesh`, in the order of their lowest face.
std::vector<TrackedMesh> split_tracked_components(const TrackedMesh& mesh);

}  // namespace fa
