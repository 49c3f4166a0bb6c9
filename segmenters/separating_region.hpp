#pragma once
// Where a protrusion joins the rest of the surface (paper §3.3, eqs. 9-10 and Fig. 6): the areas of
// k equal bands of the normalized distance from the tip, low-pass filtered, and the maximum of their
// second derivative. Pure functions of a mesh and a distance field, so each step can be tested alone.

#include <vector>

#include "core/mesh.hpp"

namespace fa {

struct SeparatingRegionOptions {
  int bands = 100;           //!< k: equal sections of the normalized distance [0, 1]
  int smoothing_passes = 30;  //!< N: passes of the Gaussian low-pass filter over the band areas
  double half_width = 0.02;  //!< epsilon: R = { m - eps <= f_p <= m + eps }
};

//! A_i of eq. 10: the area of { (i-1)/k <= f <= i/k } for i = 1..k, with f linear over every
//! triangle (integrated exactly, so the bands do not depend on how triangles straddle a level).
//! \pre f is #V, every referenced value in [0, 1].
std::vector<double> band_areas(const Mesh& mesh, const std::vector<double>& f, int bands);

//! One pass of the Gaussian low-pass filter is the binomial kernel (1/4, 1/2, 1/4), whose repeated
//! application converges to a Gaussian (N passes: variance N/2 bands^2). Beyond both ends the
//! sequence is continued oddly (A(-x) = -A(x)): the band area vanishes at the tip and at the
//! farthest point, and the odd continuation keeps a linear (cone-like) start linear, where an even
//! one or zero padding would put a spurious peak of A'' right at the tip.
std::vector<double> gaussian_smooth(std::vector<double> values, int passes);

//! A'' by central differences in units of bands^-2 (#values; the two ends are 0).
std::vector<double> second_derivative(const std::vector<double>& values);

struct SeparatingLevel {
  //! m in [0, 1]: the centre of the band where A'' is largest, among the bands from ceil(eps k)
  //! on (so that R stays clear of the tip) to k - 2.
  double level = 0.0;
  int band = -1;           //!< its index i - 1 (0-based), or -1 when the surface is too small
  double curvature = 0.0;  //!< A''(m) divided by the largest smoothed band area (dimensionless)
  std::vector<double> areas;     //!< A_i
  std::vector<double> smoothed;  //!< A_i after N passes
};

//! Finds m for the normalized distance field f of a tip (f(p) = 0, max f = 1).
SeparatingLevel find_separating_level(const Mesh& mesh, const std::vector<double>& f,
                                      const SeparatingRegionOptions& options);

//! The faces of the separating region R: those whose range of f meets [m - eps, m + eps]. Because
//! f is continuous, R then contains the whole level set f = m and so separates the tip from every
//! point with f > m + eps. Sorted ascending.
std::vector<int> separating_region_faces(const Mesh& mesh, const std::vector<double>& f, double level,
                                         double half_width);

//! f normalized to [0, 1] by its largest finite value.
//! \throw TopologyError when some referenced vertex is unreachable (infinite distance) or all are 0.
std::vector<double> normalized_distances(const Mesh& mesh, std::vector<double> distances);

}  // namespace fa
