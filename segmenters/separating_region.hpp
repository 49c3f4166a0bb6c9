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
  //! A junction must be a real jump of the band areas: A''(m) divided by the largest smoothed band
  //! area must reach this. A smooth convex shape (an ellipsoid, a capsule) has A'' <= 0 everywhere,
  //! so its AGD maxima are not features. (Not in the paper, which relies on the AGD threshold
  //! alone; 0 accepts any positive peak.)
  double min_jump = 0.001;
  //! true: m is the first peak of A'' from the tip (nearest junction); false: the paper's global
  //! maximum. Where several features join the body at one distance from the tip (the far side of
  //! a symmetric body), the global maximum lies beyond the tip's own junction and the cut would
  //! take part of the body with the feature.
  bool first_peak = true;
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
  //! m in [0, 1]: the centre of the band chosen. Candidates are the bands from ceil(eps k) on (so
  //! that R stays clear of the tip) to k - 2 where the smoothed area increases (a junction is a
  //! sudden increase; the far side of a body, where the area drops and then levels off, has
  //! positive A'' too but is no junction) and A'' is a local maximum of at least min_jump.
  double level = 0.0;
  int band = -1;           //!< its index i - 1 (0-based), or -1 when no band qualifies
  //! A''(m) divided by the largest smoothed band area (dimensionless); when no band qualifies, the
  //! largest value seen among the candidates' positions (for diagnostics).
  double curvature = 0.0;
  std::vector<double> areas;     //!< A_i
  std::vector<double> smoothed;  //!< A_i after N passes
};

//! Finds m for the normalized distance field f of a tip (f(p) = 0, max f = 1). Only levels with
//! m - eps > min_level qualify: pass the largest f on the tip's faces so that R never holds the
//! tip (on a coarse mesh the first ring of faces can reach past eps).
SeparatingLevel find_separating_level(const Mesh& mesh, const std::vector<double>& f,
                                      const SeparatingRegionOptions& options, double min_level = 0.0);

//! The faces of the separating region R: those whose range of f meets [m - eps, m + eps]. Because
//! f is continuous, R then contains the whole level set f = m and so separates the tip from every
//! point with f > m + eps. Sorted ascending.
std::vector<int> separating_region_faces(const Mesh& mesh, const std::vector<double>& f, double level,
                                         double half_width);

//! f normalized to [0, 1] by its largest finite value.
//! \throw TopologyError when some referenced vertex is unreachable (infinite distance) or all are 0.
std::vector<double> normalized_distances(const Mesh& mesh, std::vector<double> distances);

}  // namespace fa
