#pragma once
// Procedural closed surfaces of genus > 0 beyond the torus of shapes.hpp: thickened plates with
// through-holes. Every shape is a consistently oriented closed manifold with outward normals.

#include <array>
#include <span>

#include "core/mesh.hpp"

namespace fa::shapes {

//! A rectangle of removed cells [x0, x1) x [y0, y1) in a holed plate's cell grid.
using CellRect = std::array<int, 4>;

//! A plate over [0, nx] x [0, ny] (unit cells, z in [-thickness/2, thickness/2]) with the given
//! rectangular through-holes, its side walls split into `wall_layers` rows. Genus = #holes.
//! \pre holes lie strictly inside the grid and are at least one cell apart from each other and
//! from the border (so the surface is a manifold). \throw InputError otherwise.
Mesh holed_plate(int nx, int ny, std::span<const CellRect> holes, double thickness, int wall_layers);

//! A genus-2 surface: a two-hole plate, `resolution` cells per hole side, rounded by Taubin
//! smoothing so that no edge is sharp. Roughly 4 x 2 x 0.6 in size.
Mesh double_torus(int resolution = 4);

//! A genus-3 thickened plate with three square holes in a row, `resolution` cells per hole side.
Mesh genus3_plate(int resolution = 3);

}  // namespace fa::shapes
