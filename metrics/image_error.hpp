#pragma once
// The image-based quality measure of Zhang et al. 2005, §6.1: bake the hat checkerboard
// (checker_signal.hpp) into 2^i x 2^i textures through the atlas, render the model from the 20
// vertices of a surrounding dodecahedron with orthographic cameras, once with the signal computed
// directly (M0) and once through the texture with bilinear filtering (Mi), and compare with the
// colour distance of eq. 23. README.md, section "Image error", writes down every figure.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/mesh.hpp"
#include "core/progress.hpp"

namespace fa {

//! How many texels the texture of each size puts on the charts (docs/image_error.md).
enum class TexelBudget {
  //! The paper's: a size x size texture over the unit square (rendered figures, eq. 22) or over
  //! the UV bounding square (surface_rms); the texels on the charts grow with the packing.
  None,
  //! size² texels on the charts whatever the packing: texel side h = sqrt(Σ |A_UV|) / size, the
  //! texture ceil(S / h) texels wide over the UV bounding square (S its side), so every atlas of
  //! one mesh is sampled at size² / A_3D texels per unit of surface area.
  TexelDensity,
};

//! The largest texture TexelBudget::TexelDensity may need (texels per side); a sparser packing
//! is an error rather than gigabytes of texels.
inline constexpr int kMaxNormalizedTextureSize = 8192;

struct ImageErrorOptions {
  std::vector<int> sizes = {64, 128, 256, 512};  //!< texture sizes (texels per side)
  int views = 20;                //!< 20: the dodecahedron's vertices; otherwise a Fibonacci spiral
  int image_size = 512;          //!< pixels per side of every rendered view
  int padding_passes = 4;        //!< 8-neighbour padding passes after baking (texture_bake.hpp)
  int surface_samples = 200000;  //!< area-uniform samples for eq. 22 and the PEERS figure
  int periods = 16;              //!< hats along the longest side of the bounding box
  std::uint64_t seed = 1;        //!< of the surface samples
  TexelBudget normalize = TexelBudget::None;  //!< the texels each size stands for
};

//! The figures for one texture size.
struct ImageErrorAtSize {
  int size = 0;
  int texture_size = 0;  //!< texels per side of the texture baked: `size`, unless normalized
  //! Eq. 21 per pixel: sqrt(Σ_n D_n / Σ_n P_n), D_n the sum over the P_n surface pixels of view n
  //! of D²(M0, Mi) (eq. 23). Eq. 21 itself, sqrt(Σ_n D_n), grows with the image size; it is
  //! `rendered_sum`.
  double rendered_rms = 0.0;
  double rendered_sum = 0.0;
  //! Eq. 22: sqrt(∫ D² V dA / ∫ V dA) over the surface samples, V(p) the fraction of the view
  //! directions from which p is visible; texture over the unit square, as rendered.
  double visibility_weighted = 0.0;
  //! PEERS.md's "image RMS N": eq. 22 with V = 1, texture over the UV bounding square.
  double surface_rms = 0.0;
};

struct ImageErrorReport {
  std::vector<ImageErrorAtSize> sizes;
  int views = 0;
  int image_size = 0;
  int surface_samples = 0;
  double mean_visibility = 0.0;  //!< area-weighted mean of V(p)
  TexelBudget normalize = TexelBudget::None;  //!< reported (with texture_size) unless None
  nlohmann::json to_json() const;
};

//! Eq. 23: sqrt(((r2 - r1)² + (g2 - g1)² + (b2 - b1)²) / 3).
double colour_distance(const Vec3& a, const Vec3& b);

//! Table II's "percentage of error difference": 100 (error - reference) / reference, e.g. the
//! image error of an atlas optimized with Sander's metric against the Green-Lagrange one.
double percent_difference(double error, double reference);

//! All figures for the atlas given by positions and faces of `mesh` and the texture corners
//! uv[uv_faces[f][k]] (#F). Parallel over views and samples, deterministic for any thread count.
//! \throw InputError for a mesh without faces or uv_faces that do not match it, and, when
//! normalized, for charts of zero UV area or a texture above kMaxNormalizedTextureSize;
//! ConfigError for a size, view count or image size below 1.
ImageErrorReport measure_image_error(const Mesh& mesh, const std::vector<Vec2>& uv,
                                     const std::vector<Face>& uv_faces, const ImageErrorOptions& options,
                                     Progress& progress);

}  // namespace fa
