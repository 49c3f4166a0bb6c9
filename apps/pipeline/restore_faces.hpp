#pragma once
// Putting the triangles validation set aside (repeated index, zero area, duplicates) back into an
// atlas, so that its faces are every triangle of the input in the input's order and per-face data a
// user carries alongside still lines up. They take no part in segmenting, flattening, packing or
// measuring: a duplicate takes its twin's chart and UVs; a zero-area or repeated-index triangle
// takes the chart of the lowest-numbered face that shares a vertex with it (a kept face first,
// else one put back before it, so chains of degenerate faces follow), its corners' UVs on that
// chart where the chart has them, else the centroid of that neighbour's UV triangle. A triangle
// that touches no face at all (a degenerate island) goes to the chart of face 0, at its centroid.

#include "apps/pipeline/pipeline.hpp"
#include "core/validation.hpp"

namespace fa {

//! Inserts `input.dropped_faces` into `atlas` (whose faces are `input.mesh`'s, in order), adding
//! vertices for corners no kept face uses (at the positions read) and UVs for the points inside
//! neighbours. Faces of `atlas.mesh` keep their UVs; atlas.input_face and face_chart grow with it.
//! \pre atlas.mesh.faces == input.mesh.faces (more vertices are allowed), every face has a chart.
void restore_dropped_faces(const ValidatedMesh& input, Atlas& atlas);

}  // namespace fa
