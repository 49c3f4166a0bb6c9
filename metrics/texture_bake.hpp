#pragma once
// Baking a surface signal into a square texture through an atlas: every UV triangle is
// rasterized, each covered texel centre is mapped back to its 3D point and the signal evaluated
// there; then the colours are dilated into the empty texels around the charts (the gutter), so
// that bilinear lookups near a chart's border do not mix in the background.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! The part of the uv plane a texture covers: uv maps to texture coordinates (uv - origin) / side.
struct UvFrame {
  Vec2 origin = Vec2::Zero();
  double side = 1.0;
  //! The unit square [0,1]^2, which is what a renderer uses.
  static UvFrame unit_square() { return {}; }
  //! The square with the lower-left corner of the bounding box of `uv` and its longer side (how
  //! PEERS.md bakes); the unit square when uv is empty or of zero extent.
  static UvFrame bounding_square(const std::vector<Vec2>& uv);
};

//! A size x size RGB texture; texel (x, y) covers [x, x+1] x [y, y+1] / size of the frame, row 0
//! at the bottom (v = 0).
struct Texture {
  int size = 0;
  UvFrame frame;
  std::vector<Eigen::Vector3f> texels;  //!< size * size, row-major from the bottom row
  std::vector<std::uint8_t> covered;    //!< size * size: 1 where a chart's triangle was baked

  Eigen::Vector3f& at(int x, int y) { return texels[static_cast<size_t>(y) * size + x]; }
  const Eigen::Vector3f& at(int x, int y) const { return texels[static_cast<size_t>(y) * size + x]; }
  //! Bilinear lookup between the four nearest texel centres, clamped at the texture's edge.
  Vec3 bilinear(const Vec2& uv) const;
};

//! A colour per 3D point.
using SurfaceSignal = std::function<Vec3(const Vec3&)>;

struct BakeOptions {
  int size = 256;  //!< texels per side
  //! Passes of 8-neighbour padding after baking: each pass gives every empty texel next to a
  //! filled one the mean of its filled neighbours (4, as the peers were scored, covers a gutter
  //! of 4 texels on each side of a chart).
  int padding_passes = 4;
  UvFrame frame;  //!< the unit square by default
};

//! Bakes `signal` through the atlas (positions and faces of `mesh`, texture corners
//! uv[uv_faces[f][k]], both #F). Texels no chart covers and no padding pass reaches are black.
Texture bake_texture(const Mesh& mesh, const std::vector<Vec2>& uv, const std::vector<Face>& uv_faces,
                     const SurfaceSignal& signal, const BakeOptions& options);

//! Fills empty texels next to filled ones with the mean of their filled 8-neighbours, `passes` times.
void pad_texture(Texture& texture, int passes);

}  // namespace fa
